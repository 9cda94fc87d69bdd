"""Exercise checks of notebook 04 (Euler angles): solutions pass, placeholders ask for an answer, wrong
answers get a diagnosis and never the expected answer, the lab names each typical wrong implementation, and
the notebook's claims hold."""

import warnings

import numpy as np
import pytest
from helpers import assert_no_leak

import rotlib as rl
from rotlib.exercises import nb04

CHECKS = [nb04.check_moving_equivalent, nb04.check_lost_dof, nb04.check_euler_zyx, nb04.check_lock_angles]


@pytest.mark.parametrize("check", CHECKS, ids=lambda c: c.__name__)
@pytest.mark.parametrize("placeholder", [..., None])
def test_placeholders_ask_to_be_replaced(check, placeholder):
    fb = check(placeholder)
    assert not fb and "replace the placeholder" in fb.message


def test_solutions_pass_their_checks():
    assert nb04.check_moving_equivalent(nb04.solution_moving_equivalent())
    assert nb04.check_lost_dof(nb04.solution_lost_dof())
    assert nb04.check_euler_zyx(nb04.solution_euler_zyx)
    assert nb04.check_lock_angles(nb04.solution_lock_angles())


def test_solution_on_request_lists_every_exercise():
    listing = nb04.solution().message
    for name in ("moving_equivalent", "lost_dof", "euler_zyx", "lock_angles"):
        assert repr(name) in listing


# --- exercise 1: moving axes equal to fixed 'zxy' -----------------------------------------------


def test_moving_equivalent_solution_is_the_same_matrix():
    seq, angles = nb04.solution_moving_equivalent()
    R_fixed = rl.euler_to_matrix(np.radians(nb04.FIXED_ANGLES), nb04.FIXED_SEQ)
    np.testing.assert_allclose(rl.euler_to_matrix(np.radians(angles), seq), R_fixed, atol=1e-12)


def test_moving_equivalent_same_order_mistake_mentions_reverse_order_without_the_answer():
    fb = nb04.check_moving_equivalent(("ZXY", [10, 20, 30]))
    assert not fb and "REVERSE" in fb.message
    assert_no_leak(fb, nb04.solution_moving_equivalent()[0])


def test_moving_equivalent_letters_reversed_but_not_angles():
    fb = nb04.check_moving_equivalent(("YXZ", [10, 20, 30]))
    assert not fb and "angles" in fb.message and "reversed" in fb.message
    assert_no_leak(fb, nb04.solution_moving_equivalent()[0])


def test_moving_equivalent_other_wrong_answer_gets_growing_hints_without_the_answer():
    nb04.check_moving_equivalent(nb04.solution_moving_equivalent())  # resets the hints
    first = nb04.check_moving_equivalent(("XYZ", [30, 20, 10]))
    second = nb04.check_moving_equivalent(("XYZ", [30, 20, 10]))
    assert not first and not second and first.message != second.message
    for fb in (first, second):
        assert_no_leak(fb, nb04.solution_moving_equivalent()[0])


def test_moving_equivalent_radians_and_text_angles():
    seq, angles = nb04.solution_moving_equivalent()
    fb = nb04.check_moving_equivalent((seq, np.radians(angles)))
    assert not fb and "radians" in fb.message
    assert nb04.check_moving_equivalent((seq, "[30, 20, 10]"))
    assert nb04.check_moving_equivalent((seq.lower().upper(), ["30°", "20", 10]))


def test_moving_equivalent_rejects_fixed_axes_and_bad_sequences():
    fb = nb04.check_moving_equivalent(("yxz", [30, 20, 10]))
    assert not fb and "lowercase" in fb.message
    assert "twice" in nb04.check_moving_equivalent(("XXY", [1, 2, 3])).message
    assert "mixes" in nb04.check_moving_equivalent(("XyZ", [1, 2, 3])).message
    assert "pair" in nb04.check_moving_equivalent([1, 2, 3]).message
    assert "three finite angles" in nb04.check_moving_equivalent(("YXZ", [1, 2])).message


@pytest.mark.parametrize("seq", [s for s in rl.EULER_SEQUENCES if s.islower()])
def test_reverse_order_rule_holds_for_all_12_orders(seq):
    """The fact exercise 1 teaches, for every order: fixed seq == moving reversed seq with reversed angles."""
    a = np.radians([10.0, 20.0, 30.0])
    np.testing.assert_allclose(
        rl.euler_to_matrix(a, seq), rl.euler_to_matrix(a[::-1], seq[::-1].upper()), atol=1e-12
    )


# --- exercise 2: the lost degree of freedom ---------------------------------------------------------


def test_lost_dof_solution_is_different_but_same_matrix():
    ans = nb04.solution_lost_dof()
    assert not np.allclose(ans, nb04.LOCKED_ANGLES)
    assert nb04.check_lost_dof([30 - 70, 90, 10 - 70])  # any common shift of alpha and gamma works
    assert nb04.check_lost_dof("[0, 90, -20]")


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


def test_lost_dof_wrong_difference_does_not_give_the_target_difference():
    fb = nb04.check_lost_dof([50, 90, 0])
    assert not fb and "combination" in fb.message
    assert_no_leak(fb, nb04.LOCKED_ANGLES[0] - nb04.LOCKED_ANGLES[2])


def test_lost_dof_angles_in_radians_are_named():
    fb = nb04.check_lost_dof(np.radians(nb04.solution_lost_dof()))
    assert not fb and "radians" in fb.message


# --- lab: Euler angles from a matrix ------------------------------------------------------------------


def _xyz_by_hand(R):
    """A student's formulas for R_x(a) R_y(b) R_z(c), the other order."""
    b = np.arcsin(np.clip(R[0, 2], -1, 1))
    return np.array([np.arctan2(-R[1, 2], R[2, 2]), b, np.arctan2(-R[0, 1], R[0, 0])])


def _zyx_without_lock(R):
    b = np.arcsin(np.clip(-R[2, 0], -1, 1))
    return np.array([np.arctan2(R[1, 0], R[0, 0]), b, np.arctan2(R[2, 1], R[2, 2])])


def test_euler_zyx_reference_agrees_with_rotlib_on_every_input_and_reproduces_R():
    inputs = nb04._euler_zyx_inputs()
    assert len(inputs) >= 30
    for (R,) in inputs:
        a = nb04.solution_euler_zyx(R)
        assert np.allclose(rl.euler_to_matrix(a, "ZYX"), R, atol=1e-9)
        assert -np.pi / 2 <= a[1] <= np.pi / 2


def test_euler_zyx_inputs_include_exact_gimbal_locks():
    locks = [R for (R,) in nb04._euler_zyx_inputs() if abs(R[2, 0]) == 1.0 and R[0, 0] == 0 and R[1, 0] == 0]
    assert len(locks) >= 4


def test_euler_zyx_lab_names_the_unhandled_gimbal_lock():
    fb = nb04.check_euler_zyx(_zyx_without_lock)
    assert not fb and "gimbal lock" in fb.message and "arctan2(0, 0)" in fb.message


def test_euler_zyx_lab_names_the_other_order():
    fb = nb04.check_euler_zyx(_xyz_by_hand)
    assert not fb and "'XYZ'" in fb.message


def test_euler_zyx_lab_names_reversed_angles():
    fb = nb04.check_euler_zyx(lambda R: nb04.solution_euler_zyx(R)[::-1])
    assert not fb and "reverse order" in fb.message


def test_euler_zyx_lab_names_the_transpose():
    fb = nb04.check_euler_zyx(lambda R: nb04.solution_euler_zyx(R.T))
    assert not fb and "R^T" in fb.message


def test_euler_zyx_lab_names_degrees():
    fb = nb04.check_euler_zyx(lambda R: np.degrees(nb04.solution_euler_zyx(R)))
    assert not fb and "degrees" in fb.message


def test_euler_zyx_lab_names_arctan_for_arctan2():
    def euler_zyx(R):
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.array([np.arctan(R[1, 0] / R[0, 0]), np.arcsin(-R[2, 0]), np.arctan(R[2, 1] / R[2, 2])])

    fb = nb04.check_euler_zyx(euler_zyx)
    assert not fb and "arctan2" in fb.message


def test_euler_zyx_lab_names_the_sign_of_beta_and_the_other_triple():
    fb = nb04.check_euler_zyx(lambda R: nb04.solution_euler_zyx(R) * [1, -1, 1])
    assert not fb and "wrong sign" in fb.message
    fb = nb04.check_euler_zyx(lambda R: nb04.solution_euler_zyx(R) * [1, -1, 1] + [np.pi, np.pi, np.pi])
    assert not fb and "other triple" in fb.message


def test_euler_zyx_lab_rejects_rotlibs_conversion_and_reports_crashes():
    fb = nb04.check_euler_zyx(lambda R: rl.matrix_to_euler(R, "ZYX"))
    assert not fb and "yourself" in fb.message
    fb = nb04.check_euler_zyx(lambda R: R.nonexistent)
    assert not fb and "AttributeError" in fb.message
    assert "function" in nb04.check_euler_zyx([0, 0, 0]).message


def test_euler_zyx_lab_accepts_any_triple_at_a_rounded_lock():
    # euler_to_matrix([a, pi/2, c]) is locked up to 6e-17: (a, pi/2, c) and (a - c, pi/2, 0) are both right
    R = rl.euler_to_matrix([0.7, np.pi / 2, 0.3], "ZYX")
    assert np.allclose(nb04._canonical([0.7, np.pi / 2, 0.3]), nb04._canonical([0.4, np.pi / 2, 0.0]))
    assert np.allclose(nb04._canonical(_zyx_without_lock(R)), nb04._ref_euler_zyx(R))


def test_euler_zyx_lab_emits_no_gimbal_lock_warning():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert nb04.check_euler_zyx(nb04.solution_euler_zyx)


# --- exercise 3: the lock angles of the 12 orders ----------------------------------------------------------


def test_lock_angles_solution_is_where_sigma_min_vanishes():
    for seq, betas in nb04.solution_lock_angles().items():
        for b in betas:
            assert rl.euler_singular_values(np.radians([20, b, 30]), seq)[-1] < 1e-12
        assert rl.euler_singular_values(np.radians([20, 45, 30]), seq)[-1] > 0.1
    assert len(nb04.solution_lock_angles()) == 12


def test_lock_angles_tait_bryan_rule_applied_to_proper_euler_is_diagnosed_without_the_answer():
    fb = nb04.check_lock_angles({s: [-90, 90] for s in nb04.ORDERS})
    assert not fb and "proper Euler" in fb.message and "perpendicular" in fb.message
    assert_no_leak(fb, [0.0, 180.0])


def test_lock_angles_proper_rule_applied_to_tait_bryan_is_diagnosed_without_the_answer():
    fb = nb04.check_lock_angles({s: [0, 180] for s in nb04.ORDERS})
    assert not fb and "Tait–Bryan" in fb.message
    assert_no_leak(fb, [90.0, -90.0])


def test_lock_angles_in_radians_are_named():
    fb = nb04.check_lock_angles({s: np.radians(v).tolist() for s, v in nb04.solution_lock_angles().items()})
    assert not fb and "radians" in fb.message


def test_lock_angles_only_one_of_two_is_told_there_are_more():
    fb = nb04.check_lock_angles({s: v[1:] for s, v in nb04.solution_lock_angles().items()})
    assert not fb and "more" in fb.message
    assert_no_leak(fb, [-90.0, 180.0])


def test_lock_angles_a_wrong_value_gets_its_singular_value():
    fb = nb04.check_lock_angles({s: [45, 90] for s in nb04.ORDERS})
    assert not fb and "singular value" in fb.message and "45" in fb.message


def test_lock_angles_forgiving_keys_values_and_wraps():
    answer = {s.upper(): ["-90°", "90"] if len(set(s)) == 3 else "0, -180" for s in nb04.ORDERS}
    assert nb04.check_lock_angles(answer)
    assert nb04.check_lock_angles({s: [90, 270] if len(set(s)) == 3 else {0, 540} for s in nb04.ORDERS})


def test_lock_angles_missing_and_unknown_orders():
    fb = nb04.check_lock_angles({"xyz": [-90, 90]})
    assert not fb and "11 of the 12" in fb.message
    assert "not one of the 12" in nb04.check_lock_angles({"xxy": [0]}).message
    assert "dict" in nb04.check_lock_angles([90, -90]).message


# --- claims the notebook makes ------------------------------------------------------------------------------


def test_zyx_singular_values_are_sqrt_1_plus_sin_1_sqrt_1_minus_sin():
    for b in np.radians([-80, -10, 0, 35, 89]):
        for a in (0.0, 1.3):
            s = abs(np.sin(b))
            np.testing.assert_allclose(
                rl.euler_singular_values([a, b, 0.4], "ZYX"), [np.sqrt(1 + s), 1, np.sqrt(1 - s)], atol=1e-12
            )


def test_clamping_is_not_the_nearest_allowed_pose_for_the_notebooks_request():
    requested = np.radians([60.0, 70.0, -50.0])
    clamped = np.radians(np.clip(np.degrees(requested), nb04.LIMITS_LO, nb04.LIMITS_HI))
    better = np.radians([75.0, 45.0, -30.0])
    q = rl.euler_to_quat(requested, "ZYX")
    assert rl.angular_distance(rl.euler_to_quat(better, "ZYX"), q) < rl.angular_distance(
        rl.euler_to_quat(clamped, "ZYX"), q
    ) - np.radians(3)


def test_tait_bryan_second_triple_is_the_same_pose():
    a = np.radians([30.0, 20.0, 40.0])
    twin = np.array([a[0] + np.pi, np.pi - a[1], a[2] + np.pi])
    np.testing.assert_allclose(rl.euler_to_matrix(a, "ZYX"), rl.euler_to_matrix(twin, "ZYX"), atol=1e-12)
