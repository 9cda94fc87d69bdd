"""Exercise checks of notebook 04 (Euler angles): solutions pass, typical mistakes get a message naming the defect."""

import numpy as np
import pytest

import rotlib as rl
from rotlib.exercises import nb04


def test_placeholders_ask_to_be_replaced():
    for check in (nb04.check_moving_equivalent, nb04.check_lost_dof, nb04.check_clamp):
        fb = check(...)
        assert not fb and "placeholder" in fb.message
        assert not check(None)
    fb = nb04.check_clamp(lambda angles: ...)  # the shipped cell: a function returning the placeholder
    assert not fb and "placeholder" in fb.message


def test_moving_equivalent_solution_passes_and_is_the_same_matrix():
    seq, angles = nb04.solution_moving_equivalent()
    assert nb04.check_moving_equivalent((seq, angles))
    R_fixed = rl.euler_to_matrix(np.radians(nb04.FIXED_ANGLES), nb04.FIXED_SEQ)
    np.testing.assert_allclose(rl.euler_to_matrix(np.radians(angles), seq), R_fixed, atol=1e-12)


def test_moving_equivalent_same_order_mistake_mentions_reverse_order():
    fb = nb04.check_moving_equivalent(("ZXY", [10, 20, 30]))
    assert not fb and "REVERSE" in fb.message


def test_moving_equivalent_letters_reversed_but_not_angles():
    fb = nb04.check_moving_equivalent(("YXZ", [10, 20, 30]))
    assert not fb and "angles" in fb.message and "reverse" in fb.message


def test_moving_equivalent_rejects_fixed_axes_and_bad_sequences():
    fb = nb04.check_moving_equivalent(("yxz", [30, 20, 10]))
    assert not fb and "lowercase" in fb.message
    assert "twice" in nb04.check_moving_equivalent(("XXY", [1, 2, 3])).message
    assert "mixes" in nb04.check_moving_equivalent(("XyZ", [1, 2, 3])).message
    assert "pair" in nb04.check_moving_equivalent([1, 2, 3]).message
    assert "shape" in nb04.check_moving_equivalent(("YXZ", [1, 2])).message


def test_lost_dof_solution_is_different_but_same_matrix():
    ans = nb04.solution_lost_dof()
    assert nb04.check_lost_dof(ans)
    assert not np.allclose(ans, nb04.LOCKED_ANGLES)
    # Any shift of alpha and gamma by the same amount works at beta = +90 deg.
    assert nb04.check_lost_dof([30 - 70, 90, 10 - 70])


def test_lost_dof_rejects_the_original_triple_and_its_360_wraps():
    fb = nb04.check_lost_dof(list(nb04.LOCKED_ANGLES))
    assert not fb and "original" in fb.message
    assert not nb04.check_lost_dof([30 + 360, 90, 10 - 360])


def test_lost_dof_keeping_the_sum_is_explained():
    fb = nb04.check_lost_dof([20, 90, 20])  # alpha + gamma = 40, the wrong invariant
    assert not fb and "difference" in fb.message


def test_lost_dof_changing_beta_is_explained():
    fb = nb04.check_lost_dof([30, 80, 10])
    assert not fb and "beta" in fb.message


def test_clamp_solution_passes_and_typical_mistakes_fail():
    assert nb04.check_clamp(nb04.solution_clamp())
    assert nb04.check_clamp(lambda a: np.minimum(np.maximum(a, nb04.LIMITS_LO), nb04.LIMITS_HI))
    fb = nb04.check_clamp(lambda a: np.clip(a, -90, 90))  # one range for all three angles
    assert not fb and "outside" in fb.message
    fb = nb04.check_clamp(lambda a: np.clip(a, nb04.LIMITS_HI, nb04.LIMITS_LO))  # bounds swapped
    assert not fb
    fb = nb04.check_clamp(lambda a: a[:2])
    assert not fb and "shape" in fb.message


def test_clamp_reports_a_crashing_function():
    def broken(angles):
        raise RuntimeError("oops")

    fb = nb04.check_clamp(broken)
    assert not fb and "RuntimeError" in fb.message and "oops" in fb.message
    assert "function" in nb04.check_clamp([1, 2, 3]).message


@pytest.mark.parametrize("seq", [s for s in rl.EULER_SEQUENCES if s.islower()])
def test_reverse_order_rule_holds_for_all_12_orders(seq):
    """The fact exercise 1 teaches, for every order: fixed seq == moving reversed seq with reversed angles."""
    a = np.radians([10.0, 20.0, 30.0])
    np.testing.assert_allclose(rl.euler_to_matrix(a, seq), rl.euler_to_matrix(a[::-1], seq[::-1].upper()), atol=1e-12)


def test_lost_dof_angles_in_radians_are_named():
    fb = nb04.check_lost_dof(np.radians(nb04.solution_lost_dof()))
    assert not fb and "radians" in fb.message
