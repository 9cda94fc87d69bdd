"""Notebook 03's exercise checks: the solutions pass, placeholders and typical mistakes get a useful message."""

import numpy as np
import pytest

import rotlib as rl
from rotlib.exercises import nb03


def test_solutions_pass_their_checks():
    assert nb03.check_halfway_matrix(nb03.solution_halfway_matrix())
    assert nb03.check_det_quarter(nb03.solution_det_quarter())
    assert nb03.check_is_rotation(nb03.solution_is_rotation)
    assert nb03.check_orthonormalized_before_half(nb03.solution_orthonormalized_before_half())


def test_halfway_solution_is_the_slides_diag_0_1_0():
    assert np.allclose(nb03.solution_halfway_matrix(), np.diag([0.0, 1.0, 0.0]))


@pytest.mark.parametrize("check", [nb03.check_halfway_matrix, nb03.check_det_quarter, nb03.check_is_rotation,
                                   nb03.check_orthonormalized_before_half])
@pytest.mark.parametrize("placeholder", [..., None])
def test_placeholder_asks_to_replace_it(check, placeholder):
    fb = check(placeholder)
    assert not fb and "replace the placeholder" in fb.message


def test_halfway_identity_is_explained_as_the_wanted_rotation():
    fb = nb03.check_halfway_matrix(np.eye(3))
    assert not fb and "R_y(0)" in fb.message and "slerp" in fb.message


def test_halfway_4x4_asks_for_the_3x3_block():
    fb = nb03.check_halfway_matrix(np.diag([0.0, 1.0, 0.0, 1.0]))
    assert not fb and "3x3" in fb.message


def test_halfway_wrong_entries_show_expected_and_got():
    fb = nb03.check_halfway_matrix(rl.rot_y(np.pi / 2))
    assert not fb and "off by" in fb.message and "Average each entry" in fb.message


def test_det_of_a_rotation_is_not_the_answer_for_the_lerp():
    fb = nb03.check_det_quarter(1.0)
    assert not fb and "not a rotation" in fb.message


def test_det_linear_guess_is_told_it_is_quadratic():
    fb = nb03.check_det_quarter(0.5)
    assert not fb and "(1 - 2t)^2" in fb.message


def test_det_quarter_is_a_quarter():
    assert abs(nb03.solution_det_quarter() - 0.25) < 1e-12


def test_is_rotation_that_ignores_det_is_caught_by_the_mirror():
    fb = nb03.check_is_rotation(lambda M: np.allclose(M.T @ M, np.eye(3)))
    assert not fb and "mirror" in fb.message and "det" in fb.message


def test_is_rotation_that_checks_only_det_is_caught_by_the_shear():
    fb = nb03.check_is_rotation(lambda M: abs(np.linalg.det(M) - 1) < 1e-6)
    assert not fb and "shear" in fb.message and "perpendicular" in fb.message


def test_is_rotation_with_exact_equality_is_caught_by_round_off():
    fb = nb03.check_is_rotation(lambda M: bool((M.T @ M == np.eye(3)).all() and np.linalg.det(M) == 1))
    assert not fb and "round-off" in fb.message


def test_is_rotation_reports_an_exception_instead_of_raising():
    fb = nb03.check_is_rotation(lambda M: M.nonexistent)
    assert not fb and "AttributeError" in fb.message


def test_is_rotation_given_a_result_instead_of_a_function():
    fb = nb03.check_is_rotation(True)
    assert not fb and "function" in fb.message


def test_is_rotation_with_an_unfinished_body_asks_to_finish_it():
    def is_rotation(M):
        return ...
    fb = nb03.check_is_rotation(is_rotation)
    assert not fb and "replace the placeholder" in fb.message


def test_orthonormalized_lerp_before_half_really_is_R0():
    # the check's claim, verified with rotlib: the polar factor of M(t) is R_0 for every t < 1/2
    R0, R1 = rl.rot_y(np.pi / 2), rl.rot_y(-np.pi / 2)
    for t in (0.01, 0.25, 0.4, 0.499):
        assert np.allclose(rl.orthonormalize(rl.matrix_lerp(R0, R1, t)), R0)
    for t in (0.501, 0.75, 0.99):
        assert np.allclose(rl.orthonormalize(rl.matrix_lerp(R0, R1, t)), R1)


def test_orthonormalized_wrong_choice_explains_the_jump():
    fb = nb03.check_orthonormalized_before_half("halfway")
    assert not fb and "jumps" in fb.message
    assert nb03.check_orthonormalized_before_half(" r_0 ")


@pytest.mark.parametrize("t", [0.1, 0.25, 0.5, 0.8])
def test_notebook_claim_lerp_singular_values_are_1_s_s_with_det_s_squared(t):
    # notebook 03 explains M(t) = R0[(1-t) I + t R0^T R1]: singular values (1, s, s), s = |(1-t) + t e^{i theta}|
    Ra, Rb = rl.rot_x(0.3), rl.rot_z(np.radians(120)) @ rl.rot_x(np.radians(60))
    _, theta = rl.matrix_to_axis_angle(Ra.T @ Rb)
    s = abs((1 - t) + t * np.exp(1j * theta))
    M = rl.matrix_lerp(Ra, Rb, t)
    assert np.allclose(np.linalg.svd(M, compute_uv=False), [1, s, s])
    assert np.isclose(np.linalg.det(M), s**2)
