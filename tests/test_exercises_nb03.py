"""Notebook 03's exercise checks: solutions pass, placeholders ask for an answer, wrong answers get a
diagnosis (never the expected value), the labs name the typical wrong implementations, and the notebook's
claims hold."""

import numpy as np
import pytest
from helpers import assert_no_leak

import rotlib as rl
from rotlib.exercises import nb03

CHECKS = [
    nb03.check_is_rotation,
    nb03.check_elementary,
    nb03.check_quarter_matrix,
    nb03.check_det_half_general,
    nb03.check_gram_schmidt,
    nb03.check_travelled_third,
]


def test_solutions_pass_their_checks():
    assert nb03.check_is_rotation(nb03.solution_is_rotation)
    assert nb03.check_elementary(nb03.solution_elementary)
    assert nb03.check_quarter_matrix(nb03.solution_quarter_matrix())
    assert nb03.check_det_half_general(nb03.solution_det_half_general())
    assert nb03.check_gram_schmidt(nb03.solution_gram_schmidt)
    assert nb03.check_travelled_third(nb03.solution_travelled_third())


@pytest.mark.parametrize("check", CHECKS, ids=lambda c: c.__name__)
@pytest.mark.parametrize("placeholder", [..., None])
def test_placeholder_asks_to_replace_it(check, placeholder):
    fb = check(placeholder)
    assert not fb and "replace the placeholder" in fb.message


def test_solution_on_request_lists_and_shows_every_exercise():
    listing = nb03.solution().message
    for name in (
        "is_rotation",
        "elementary",
        "quarter_matrix",
        "det_half_general",
        "gram_schmidt",
        "travelled_third",
    ):
        assert repr(name) in listing
    assert "np.cross" in nb03.solution("gram_schmidt").code


# --- is_rotation ---------------------------------------------------------------


def test_is_rotation_that_ignores_det_is_caught_by_the_mirror():
    fb = nb03.check_is_rotation(lambda M: np.allclose(M.T @ M, np.eye(3)))
    assert not fb and "mirror" in fb.message and "det" in fb.message
    assert_no_leak(fb, "np.linalg.det")


def test_is_rotation_that_checks_only_det_is_caught_by_the_shear():
    fb = nb03.check_is_rotation(lambda M: abs(np.linalg.det(M) - 1) < 1e-6)
    assert not fb and "shear" in fb.message and "perpendicular" in fb.message


def test_is_rotation_with_exact_equality_is_caught_by_round_off():
    fb = nb03.check_is_rotation(lambda M: bool((M.T @ M == np.eye(3)).all() and np.linalg.det(M) == 1))
    assert not fb and "round-off" in fb.message


def test_is_rotation_reports_an_exception_and_a_non_function():
    assert "AttributeError" in nb03.check_is_rotation(lambda M: M.nonexistent).message
    assert "function" in nb03.check_is_rotation(True).message


# --- lab 1: the elementary rotations ---------------------------------------------------


def test_elementary_reference_solution_is_rotlibs_rot_xyz():
    for axis, rot in (("x", rl.rot_x), ("y", rl.rot_y), ("z", rl.rot_z)):
        for theta in (0.0, 0.3, -2.0, np.pi):
            assert np.allclose(nb03.solution_elementary(axis, theta), rot(theta))


def test_elementary_lab_runs_at_least_30_inputs_with_the_edges():
    inputs = nb03._elementary_inputs()
    angles = {a for _, a in inputs}
    assert (
        len(inputs) >= 30
        and {0.0, np.pi / 2, -np.pi / 2, np.pi} <= angles
        and min(map(abs, angles - {0.0})) < 1e-6
    )


def test_elementary_lab_names_the_y_axis_sign_mistake():
    def elementary(axis, theta):
        R = nb03.solution_elementary(axis, theta)
        return R.T if axis == "y" else R

    fb = nb03.check_elementary(elementary)
    assert not fb and "R_y has the signs of its sines swapped" in fb.message and "'y'" in fb.message


def test_elementary_lab_names_the_transpose():
    fb = nb03.check_elementary(lambda axis, theta: nb03.solution_elementary(axis, theta).T)
    assert not fb and "transpose" in fb.message and "−θ" in fb.message


def test_elementary_lab_names_degrees_for_radians():
    fb = nb03.check_elementary(lambda axis, theta: nb03.solution_elementary(axis, np.radians(theta)))
    assert not fb and "degrees" in fb.message


def test_elementary_lab_names_cos_and_sin_swapped_and_the_wrong_axis():
    fb = nb03.check_elementary(nb03._swap)
    assert not fb and "cos and sin are swapped" in fb.message
    fb = nb03.check_elementary(
        lambda axis, theta: nb03.solution_elementary({"x": "y", "y": "z", "z": "x"}[axis], theta)
    )
    assert not fb and "another axis" in fb.message


def test_elementary_lab_rejects_calling_rotlib():
    def elementary(axis, theta):
        return {"x": rl.rot_x, "y": rl.rot_y, "z": rl.rot_z}[axis](theta)

    fb = nb03.check_elementary(elementary)
    assert not fb and "yourself" in fb.message


def test_elementary_lab_wrong_4x4_is_told_the_shape():
    fb = nb03.check_elementary(lambda axis, theta: rl.homogeneous(nb03.solution_elementary(axis, theta)))
    assert not fb and "shape (4, 4)" in fb.message


# --- M(1/4) for the x pair -----------------------------------------------------------------


def test_quarter_matrix_is_rx90_with_the_other_columns_halved():
    assert np.allclose(nb03.solution_quarter_matrix(), rl.rot_x(np.pi / 2) @ np.diag([1, 0.5, 0.5]))
    assert np.isclose(np.linalg.det(nb03.solution_quarter_matrix()), 0.25)


def test_quarter_matrix_parses_lists_and_text():
    assert nb03.check_quarter_matrix(nb03.solution_quarter_matrix().tolist())
    assert nb03.check_quarter_matrix("[[1, 0, 0], [0, 0, -0.5], [0, 0.5, 0]]")


@pytest.mark.parametrize(
    "wrong, words",
    [
        (0.25 * rl.rot_x(np.pi / 2) + 0.75 * rl.rot_x(-np.pi / 2), "M(3/4)"),
        (rl.rot_x(np.pi / 4), "slerp"),
        (np.diag([1.0, 0, 0]), "M(1/2)"),
        (0.75 * rl.rot_y(np.pi / 2) + 0.25 * rl.rot_y(-np.pi / 2), "about x"),
    ],
)
def test_quarter_matrix_typical_mistakes_are_named_without_the_answer(wrong, words):
    fb = nb03.check_quarter_matrix(wrong)
    assert not fb and words in fb.message
    assert_no_leak(fb, nb03.solution_quarter_matrix())


def test_quarter_matrix_4x4_asks_for_the_3x3_block():
    fb = nb03.check_quarter_matrix(rl.homogeneous(rl.rot_x(np.pi / 2)))
    assert not fb and "3x3" in fb.message


def test_quarter_matrix_other_wrong_matrix_gets_which_entries_are_off():
    fb = nb03.check_quarter_matrix(np.eye(3))
    assert not fb and "rows" in fb.message and "Hint" in fb.message
    assert_no_leak(fb, nb03.solution_quarter_matrix())


# --- det M(1/2), general pair --------------------------------------------------------------------


def test_det_half_general_is_cos_squared_of_half_the_angle_and_three_sixteenths():
    Ra, Rb = nb03.GENERAL_PAIR
    assert np.isclose(nb03.solution_det_half_general(), np.linalg.det(rl.matrix_lerp(Ra, Rb, 0.5)))
    assert np.isclose(nb03.solution_det_half_general(), 3 / 16)


def test_det_half_general_accepts_a_fraction_and_a_string():
    assert nb03.check_det_half_general("3/16") and nb03.check_det_half_general("0.1875")


@pytest.mark.parametrize(
    "wrong, words",
    [(1.0, "not a rotation"), (0, "half turn"), ("0.433", "squeeze factor"), (0.5, "too large")],
)
def test_det_half_general_mistakes_are_diagnosed_without_the_value(wrong, words):
    fb = nb03.check_det_half_general(wrong)
    assert not fb and words in fb.message
    assert_no_leak(fb, nb03.solution_det_half_general())


def test_det_half_general_repeated_wrong_answer_gets_a_stronger_hint():
    assert nb03.check_det_half_general(nb03.solution_det_half_general())  # a right answer resets the hints
    first = nb03.check_det_half_general(0.9).message
    second = nb03.check_det_half_general(0.9).message
    assert first != second and "matrix_to_axis_angle" in second


# --- lab 2: Gram-Schmidt --------------------------------------------------------------------------


def test_gram_schmidt_reference_returns_rotations_keeping_the_first_column():
    for (M,) in nb03._gram_schmidt_inputs():
        R = nb03.solution_gram_schmidt(M)
        assert rl.orthonormality_error(R) < 1e-12 and np.isclose(np.linalg.det(R), 1)
        assert np.allclose(R[:, 0], M[:, 0] / np.linalg.norm(M[:, 0]))
    assert len(nb03._gram_schmidt_inputs()) >= 30


def test_gram_schmidt_lab_names_normalizing_only():
    fb = nb03.check_gram_schmidt(lambda M: M / np.linalg.norm(M, axis=0))
    assert not fb and "not perpendicular" in fb.message


def test_gram_schmidt_lab_names_the_missing_second_normalization():
    def gram_schmidt(M):
        x = M[:, 0] / np.linalg.norm(M[:, 0])
        y = M[:, 1] - (x @ M[:, 1]) * x
        return np.column_stack([x, y, np.cross(x, y)])

    fb = nb03.check_gram_schmidt(gram_schmidt)
    assert not fb and "not of length 1" in fb.message


def test_gram_schmidt_lab_names_rows_instead_of_columns():
    fb = nb03.check_gram_schmidt(lambda M: nb03.solution_gram_schmidt(M.T).T)
    assert not fb and "rows" in fb.message


def test_gram_schmidt_lab_names_a_mirror_from_the_third_column():
    fb = nb03.check_gram_schmidt(nb03._gs_third_by_projection)
    assert not fb and "reflection" in fb.message and "det M < 0" in fb.message


def test_gram_schmidt_lab_names_squared_norms():
    fb = nb03.check_gram_schmidt(nb03._squared_norms)
    assert not fb and "|v|²" in fb.message


def test_gram_schmidt_lab_rejects_the_svd_and_qr_shortcuts():
    assert "no SVD" in nb03.check_gram_schmidt(rl.orthonormalize).message
    fb = nb03.check_gram_schmidt(lambda M: np.linalg.qr(M)[0])
    assert not fb and "qr" in fb.message


def test_gram_schmidt_to_use_falls_back_to_the_reference_quietly():
    def unfinished(M):
        return ...

    assert nb03.gram_schmidt_to_use(unfinished) is nb03.solution_gram_schmidt
    assert nb03.gram_schmidt_to_use(nb03.solution_gram_schmidt) is nb03.solution_gram_schmidt


def test_notebook_claim_svd_is_nearer_but_gram_schmidt_keeps_the_first_column():
    rng = np.random.default_rng(0)
    for _ in range(20):
        M = rl.rot_z(rng.uniform(-3, 3)) @ rl.rot_x(rng.uniform(-3, 3)) + 0.05 * rng.normal(size=(3, 3))
        G, S = nb03.solution_gram_schmidt(M), rl.orthonormalize(M)
        assert np.linalg.norm(S - M) <= np.linalg.norm(G - M) + 1e-12
        assert np.allclose(G[:, 0], M[:, 0] / np.linalg.norm(M[:, 0]))


# --- the repaired lerp at t = 1/3 -------------------------------------------------------------------


def test_travelled_third_is_the_argument_of_the_chord_point():
    _, theta = rl.matrix_to_axis_angle(nb03.GENERAL_PAIR[1])
    t = 1 / 3
    assert np.isclose(nb03.solution_travelled_third(), np.degrees(np.angle((1 - t) + t * np.exp(1j * theta))))


@pytest.mark.parametrize(
    "wrong, words", [("slerp", "slerp's value"), ("radians", "radians"), (10.0, "too small")]
)
def test_travelled_third_mistakes_are_named_without_the_value(wrong, words):
    e = nb03.solution_travelled_third()
    _, theta = rl.matrix_to_axis_angle(nb03.GENERAL_PAIR[1])
    answer = {"slerp": np.degrees(theta) / 3, "radians": np.radians(e)}.get(wrong, wrong)
    fb = nb03.check_travelled_third(answer)
    assert not fb and words in fb.message
    assert_no_leak(fb, e)


def test_travelled_third_accepts_a_string_with_a_degree_sign():
    assert nb03.check_travelled_third(f"{nb03.solution_travelled_third():.2f}°")


# --- claims the notebook makes -------------------------------------------------------------------------


def test_orthonormalized_slide_lerp_is_R0_before_half_and_R1_after():
    R0, R1 = rl.rot_y(np.pi / 2), rl.rot_y(-np.pi / 2)
    for t in (0.01, 0.25, 0.4, 0.499):
        assert np.allclose(rl.orthonormalize(rl.matrix_lerp(R0, R1, t)), R0)
        assert np.allclose(nb03.solution_gram_schmidt(rl.matrix_lerp(R0, R1, t)), R0)
    for t in (0.501, 0.75, 0.99):
        assert np.allclose(rl.orthonormalize(rl.matrix_lerp(R0, R1, t)), R1)
        assert np.allclose(nb03.solution_gram_schmidt(rl.matrix_lerp(R0, R1, t)), R1)


@pytest.mark.parametrize("t", [0.1, 0.25, 0.5, 0.8])
def test_notebook_claim_lerp_singular_values_are_1_s_s_with_det_s_squared(t):
    # notebook 03 explains M(t) = R0[(1-t) I + t R0^T R1]: singular values (1, s, s),
    # s = |(1-t) + t e^{i theta}|
    Ra, Rb = rl.rot_x(0.3), rl.rot_z(np.radians(120)) @ rl.rot_x(np.radians(60))
    _, theta = rl.matrix_to_axis_angle(Ra.T @ Rb)
    s = abs((1 - t) + t * np.exp(1j * theta))
    M = rl.matrix_lerp(Ra, Rb, t)
    assert np.allclose(np.linalg.svd(M, compute_uv=False), [1, s, s])
    assert np.isclose(np.linalg.det(M), s**2)
    phi = np.angle((1 - t) + t * np.exp(1j * theta))
    assert np.isclose(rl.matrix_to_axis_angle(Ra.T @ rl.orthonormalize(M))[1], phi)
