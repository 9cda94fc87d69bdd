"""Notebook 10's exercises: solutions pass, placeholders ask,
wrong answers are diagnosed without the answer."""

import numpy as np
import pytest

import rotlib as rl
from helpers import assert_is_rotation, assert_no_leak
from rotlib.exercises import nb10

NAMES = ["gram_schmidt_lab", "gimbal_lock", "singular_representations", "interpolation_schemes", "best_for"]


@pytest.mark.parametrize("name", NAMES)
def test_placeholder_asks_for_an_answer_and_solution_is_shown_on_request(name):
    fb = getattr(nb10, f"check_{name}")(...)
    assert not fb and "placeholder" in fb.message
    assert "Solution" in repr(nb10.solution(name))


@pytest.mark.parametrize("name", NAMES[1:])
def test_value_solutions_pass(name):
    assert getattr(nb10, f"check_{name}")(getattr(nb10, f"solution_{name}")())


# --- the Gram–Schmidt lab -------------------------------------------------------------------------


def _placeholder_body(M):
    return ...


def _no_normalization(M):
    m1, m2 = M[:, 0], M[:, 1]
    u2 = m2 - (m1 @ m2) / (m1 @ m1) * m1
    return np.column_stack([m1, u2, np.cross(m1, u2)])


def _no_projection(M):
    c1, c2 = M[:, 0] / np.linalg.norm(M[:, 0]), M[:, 1] / np.linalg.norm(M[:, 1])
    return np.column_stack([c1, c2, np.cross(c1, c2)])


def _wrong_cross_order(M):
    c1 = M[:, 0] / np.linalg.norm(M[:, 0])
    u2 = M[:, 1] - (c1 @ M[:, 1]) * c1
    c2 = u2 / np.linalg.norm(u2)
    return np.column_stack([c1, c2, np.cross(c2, c1)])


def _third_by_projection(M):
    c1 = M[:, 0] / np.linalg.norm(M[:, 0])
    u2 = M[:, 1] - (c1 @ M[:, 1]) * c1
    c2 = u2 / np.linalg.norm(u2)
    u3 = M[:, 2] - (c1 @ M[:, 2]) * c1 - (c2 @ M[:, 2]) * c2
    return np.column_stack([c1, c2, u3 / np.linalg.norm(u3)])


def _rows(M):
    return _columns_gs(M.T).T


def _columns_gs(M):
    c1 = M[:, 0] / np.linalg.norm(M[:, 0])
    u2 = M[:, 1] - (c1 @ M[:, 1]) * c1
    c2 = u2 / np.linalg.norm(u2)
    return np.column_stack([c1, c2, np.cross(c1, c2)])


def _svd(M):
    U, _, Vt = np.linalg.svd(M)
    return U @ Vt


def test_gram_schmidt_lab_accepts_the_solution_and_its_results_are_rotations():
    assert nb10.check_gram_schmidt_lab(nb10.solution_gram_schmidt_lab)
    inputs = [M for (M,) in nb10.gram_schmidt_lab_inputs()]
    assert len(inputs) >= 30 and sum(np.linalg.det(M) < 0 for M in inputs) >= 2
    for M in inputs:
        R = nb10.solution_gram_schmidt_lab(M)
        assert_is_rotation(R, atol=1e-9)
        assert np.allclose(np.cross(R[:, 0], M[:, 0]), 0, atol=1e-9) and R[:, 0] @ M[:, 0] > 0


def test_gram_schmidt_equals_qr_with_positive_diagonal_as_the_notebook_says():
    R = rl.rot_z(0.5) @ np.array([[1.0, 0.3, 0.1], [0.0, 1.2, -0.2], [0.1, 0.0, 0.9]])
    Q, T = np.linalg.qr(R)
    np.testing.assert_allclose(Q * np.sign(np.diag(T)), nb10.solution_gram_schmidt_lab(R), atol=1e-12)


@pytest.mark.parametrize(
    "impl, words",
    [
        (_no_normalization, "not unit length"),
        (_no_projection, "not perpendicular"),
        (_wrong_cross_order, "c2 x c1"),
        (_third_by_projection, "det M < 0"),
        (_rows, "ROWS"),
    ],
)
def test_gram_schmidt_lab_names_each_typical_mistake(impl, words):
    with np.errstate(all="ignore"):
        fb = nb10.check_gram_schmidt_lab(impl)
    assert not fb and words in fb.message


def test_gram_schmidt_lab_rejects_the_svd_and_asks_for_a_body():
    fb = nb10.check_gram_schmidt_lab(_svd)
    assert not fb and "no SVD" in fb.message
    assert "placeholder" in nb10.check_gram_schmidt_lab(_placeholder_body).message


def test_gram_schmidt_lab_reports_a_failing_property():
    fb = nb10.check_gram_schmidt_lab(lambda M: np.eye(3))
    assert not fb and "first column" in fb.message


# --- gimbal lock -----------------------------------------------------------------------------


def test_gimbal_lock_wrong_option_is_explained_without_naming_the_right_one():
    fb = nb10.check_gimbal_lock("d")
    assert not fb and "still reached" in fb.message
    assert_no_leak(fb, nb10.GIMBAL_LOCK_OPTIONS["a"])
    assert "options" in nb10.check_gimbal_lock("z").message
    assert nb10.check_gimbal_lock(" A ")


def test_gimbal_lock_answer_matches_a_singular_jacobian():
    sv = rl.euler_singular_values([0.3, np.pi / 2, -0.2], "ZYX")
    assert float(np.min(sv)) < 1e-9


# --- singular points ----------------------------------------------------------------------------


def test_singular_representations_accepts_the_lectures_words_and_text():
    assert nb10.check_singular_representations(
        ["Euler angles", "fixed angles", "axis angle", "exponential map"]
    )
    assert nb10.check_singular_representations("Euler angles, fixed angles, axis-angle and exp map")
    assert nb10.check_singular_representations({"euler", "fixed", "axis_angle", "expmap"})


@pytest.mark.parametrize("left_out", ["expmap", "axis_angle", "euler", "fixed"])
def test_singular_representations_missing_one_is_not_named(left_out):
    fb = nb10.check_singular_representations({"euler", "fixed", "axis_angle", "expmap"} - {left_out})
    assert not fb and "missing" in fb.message
    assert_no_leak(fb, left_out)
    assert_no_leak(fb, left_out.replace("_", "-"))


def test_singular_representations_an_extra_matrix_is_explained():
    fb = nb10.check_singular_representations({"euler", "fixed", "axis_angle", "expmap", "orientation matrix"})
    assert not fb and "matrix" in fb.message and "constraints" in fb.message
    assert "unknown names" in nb10.check_singular_representations(["banana"]).message


def test_singular_points_claimed_exist():
    # axis-angle at θ = 0: the axis does nothing; expmap at |v| = 2π: every direction is the identity
    assert np.allclose(rl.axis_angle_to_matrix([1, 0, 0], 0.0), rl.axis_angle_to_matrix([0, 1, 0], 0.0))
    assert np.allclose(rl.expmap_to_matrix([2 * np.pi, 0, 0]), rl.expmap_to_matrix([0, 0, 2 * np.pi]))


# --- interpolation schemes ---------------------------------------------------------------------------


def test_interpolation_schemes_wrong_letter_is_shown_with_its_own_meaning_only():
    answer = dict(nb10.solution_interpolation_schemes(), matrix="A")
    fb = nb10.check_interpolation_schemes(answer)
    assert not fb and "matrix: you said A" in fb.message and "great circle" in fb.message
    assert_no_leak(fb, nb10.SCHEMES["D"])
    assert "missing" in nb10.check_interpolation_schemes({"matrix": "D"}).message


def test_interpolation_schemes_reads_the_lectures_words_as_keys():
    answer = {
        "orientation matrix": "d",
        "fixed angles": "B",
        "Euler angles": "B",
        "axis angle": "C",
        "quaternion": "A",
        "exponential map": "E",
    }
    assert nb10.check_interpolation_schemes(answer)


# --- which representation for the job ------------------------------------------------------------------


def test_best_for_accepts_the_lectures_words_orientation_matrix_included():
    answer = {
        "typing": "Euler angles",
        "limits": "fixed angles",
        "blending": "unit quaternion",
        "accumulating": "orientation matrix",
        "drawing": "Orientation Matrix",
    }
    assert nb10.check_best_for(answer)


@pytest.mark.parametrize(
    "job, given, right_one",
    [
        ("drawing", "quaternion", "matrix"),
        ("blending", "expmap", "quaternion"),
        ("blending", "axis angle", "quaternion"),
        ("typing", "matrix", "euler"),
        ("limits", "quaternion", "euler"),
        ("accumulating", "euler angles", "quaternion"),
    ],
)
def test_best_for_wrong_choice_is_explained_without_naming_the_right_one(job, given, right_one):
    fb = nb10.check_best_for(dict(nb10.solution_best_for(), **{job: given}))
    assert not fb and job in fb.message
    assert_no_leak(fb, right_one)


def test_best_for_names_unknown_words_and_missing_jobs():
    assert "unknown" in nb10.check_best_for(dict(nb10.solution_best_for(), drawing="banana")).message
    assert "missing" in nb10.check_best_for({"typing": "euler"}).message
