"""Exercise checks of notebook 05 (axis-angle): solutions pass, typical mistakes get a message naming the
defect, and no wrong answer is told the expected one."""

import numpy as np
import pytest

import rotlib as rl
from helpers import assert_no_leak
from rotlib.exercises import nb05


def test_placeholders_ask_to_be_replaced():
    for check in (
        nb05.check_composition,
        nb05.check_rodrigues,
        nb05.check_lecture_interp,
        nb05.check_antiparallel,
        nb05.check_half_turn_singular,
    ):
        fb = check(...)
        assert not fb and "placeholder" in fb.message


def test_an_unfilled_lab_function_asks_for_its_body():
    def rodrigues(axis, angle): ...

    def lecture_interp(A1, theta1, A2, theta2, k): ...

    for check, fn in ((nb05.check_rodrigues, rodrigues), (nb05.check_lecture_interp, lecture_interp)):
        fb = check(fn)
        assert not fb and "placeholder" in fb.message


def test_every_solution_is_shown_on_request():
    for name in ("composition", "rodrigues", "lecture_interp", "antiparallel", "half_turn_singular"):
        assert "Solution" in repr(nb05.solution(name))
    assert "def solution_rodrigues" in repr(nb05.solution("rodrigues"))


# --- exercise 1: composition -----------------------------------------------------------------


def _composition():
    sol = nb05.solution_composition()
    return np.array(sol["axis"]), sol["angle_deg"]


def test_composition_solution_passes_and_is_120_deg_about_the_diagonal():
    assert nb05.check_composition(nb05.solution_composition())
    axis, angle = _composition()
    assert nb05.check_composition((axis, angle))
    # first 90 about z, then 90 about x: x -> z -> -y -> x, 120 deg about (1, -1, 1)/sqrt(3)
    np.testing.assert_allclose(axis, np.array([1, -1, 1]) / np.sqrt(3), atol=1e-12)
    assert np.isclose(angle, 120.0)


def test_composition_accepts_the_flipped_pair_any_axis_length_and_text():
    axis, angle = _composition()
    assert nb05.check_composition((-axis, -angle))
    assert nb05.check_composition((2 * axis, angle))
    assert nb05.check_composition(("[1, -1, 1]", "120°"))
    assert nb05.check_composition(([1, -1, 1], "120"))


def test_composition_wrong_order_is_named_without_the_answer():
    fb = nb05.check_composition(([1, 1, 1], 120.0))  # first x, then z
    assert not fb and "other order" in fb.message
    assert_no_leak(fb, [1 / np.sqrt(3), 120.0])


def test_composition_adding_rotation_vectors_or_angles_is_named():
    fb = nb05.check_composition(([1, 0, 1], np.degrees(np.hypot(np.pi / 2, np.pi / 2))))
    assert not fb and "adds the two rotation vectors" in fb.message
    fb = nb05.check_composition(([1, 0, 1], 180.0))
    assert not fb and "do not simply add" in fb.message
    assert_no_leak(fb, [1 / np.sqrt(3), 120.0])


def test_composition_repeated_wrong_answers_get_stronger_hints():
    assert nb05.check_composition(nb05.solution_composition())  # a right answer starts the hints over
    msgs = [nb05.check_composition(([0, 1, 0], 33.0)).message for _ in range(3)]
    assert len(set(msgs)) == 3 and "follow the x axis" in msgs[2]
    assert_no_leak(nb05.check_composition(([0, 1, 0], 33.0)), [1 / np.sqrt(3), 120.0])


def test_composition_bad_input_is_explained():
    assert "pair" in nb05.check_composition([0, 0, 1]).message
    assert "zero vector" in nb05.check_composition(([0, 0, 0], 10)).message
    assert "shape" in nb05.check_composition(([0, 1], 10)).message


def test_angles_in_radians_are_named():
    axis, angle = _composition()
    fb = nb05.check_composition((axis, np.radians(angle)))
    assert not fb and "radians" in fb.message


# --- exercise 2: the Rodrigues lab ------------------------------------------------------------


def test_rodrigues_lab_accepts_the_solution_on_40_inputs_with_edge_cases():
    fb = nb05.check_rodrigues(nb05.solution_rodrigues)
    assert fb and "40 inputs" in fb.message
    inputs = nb05.rodrigues_inputs()
    angles = [a for _, a in inputs]
    assert len(inputs) >= 30 and 0.0 in angles and np.pi in angles
    assert any(not np.isclose(np.linalg.norm(ax), 1) for ax, _ in inputs)  # axes of any length


def test_rodrigues_lab_names_an_unnormalized_axis():
    def rodrigues(axis, angle):
        x, y, z = axis
        K = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
        return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K

    fb = nb05.check_rodrigues(rodrigues)
    assert not fb and "not normalized" in fb.message


def test_rodrigues_lab_names_the_sign_of_the_cross_product_term_as_a_transpose():
    def rodrigues(axis, angle):
        x, y, z = np.asarray(axis) / np.linalg.norm(axis)
        K = np.array([[0, z, -y], [-z, 0, x], [y, -x, 0]])  # [r]x transposed
        return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K

    fb = nb05.check_rodrigues(rodrigues)
    assert not fb and "-theta" in fb.message and "transpose" in fb.message


def test_rodrigues_lab_names_degrees_the_half_angle_and_mixed_forms():
    def degrees(axis, angle):
        return nb05.solution_rodrigues(axis, np.radians(angle))

    def half(axis, angle):
        return nb05.solution_rodrigues(axis, angle / 2)

    def mixed(axis, angle):
        r = np.asarray(axis) / np.linalg.norm(axis)
        K = np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
        return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * np.outer(r, r)

    assert "already in radians" in nb05.check_rodrigues(degrees).message
    assert "full angle" in nb05.check_rodrigues(half).message
    assert "two forms are mixed" in nb05.check_rodrigues(mixed).message


def test_rodrigues_lab_rejects_rotlibs_conversion_and_never_prints_the_reference():
    def rodrigues(axis, angle):
        return rl.axis_angle_to_matrix(axis, angle)

    fb = nb05.check_rodrigues(rodrigues)
    assert not fb and "formula itself" in fb.message

    def rodrigues(axis, angle):  # right on the unit-axis edge cases, 10% too far on the others
        unit = np.isclose(np.linalg.norm(axis), 1)
        return nb05.solution_rodrigues(axis, angle if unit else 1.1 * angle)

    fb = nb05.check_rodrigues(rodrigues)
    assert not fb and "input 6 of 40" in fb.message and "it returned" in fb.message
    ax, a = nb05.rodrigues_inputs()[5]
    assert_no_leak(fb, rl.axis_angle_to_matrix(ax, a))


def test_rodrigues_lab_reports_a_crash_with_its_input():
    def rodrigues(axis, angle):
        return np.eye(3) * (1 / angle)

    fb = nb05.check_rodrigues(rodrigues)
    assert not fb and "ZeroDivisionError" in fb.message


# --- exercise 3: the lecture's interpolation lab ------------------------------------------------


def test_lecture_interp_lab_accepts_the_solution_and_matches_rotlib():
    fb = nb05.check_lecture_interp(nb05.solution_lecture_interp)
    assert fb and "36 inputs" in fb.message
    for args in nb05.lecture_interp_inputs():
        axis, theta = nb05.solution_lecture_interp(*args)
        ref_axis, ref_theta = rl.axis_angle_interp(*args)
        np.testing.assert_allclose(axis, ref_axis, atol=1e-9)
        assert np.isclose(theta, ref_theta)


def test_lecture_interp_inputs_have_parallel_axes_and_no_antiparallel_ones():
    inputs = nb05.lecture_interp_inputs()
    cos = [a1 @ a2 / np.linalg.norm(a1) / np.linalg.norm(a2) for a1, _, a2, _, _ in inputs]
    assert len(inputs) >= 30 and any(np.isclose(c, 1) for c in cos) and min(cos) > -0.99
    assert {0.0, 1.0} <= {k for *_, k in inputs}


def _lecture(A1, t1, A2, t2, k, B_order=1, k_axis=None, unit=True, theta=None):
    A1n, A2n = np.asarray(A1) / np.linalg.norm(A1), np.asarray(A2) / np.linalg.norm(A2)
    B = np.cross(A1n, A2n) * B_order
    th = (1 - k) * t1 + k * t2 if theta is None else theta
    if np.linalg.norm(B) < 1e-12:
        return A1n, th
    phi = np.arccos(np.clip(A1n @ A2n, -1, 1))
    Ak = rl.axis_angle_to_matrix(B, (k if k_axis is None else k_axis) * phi) @ (
        A1n if unit else np.asarray(A1)
    )
    return (Ak / np.linalg.norm(Ak) * (1 if unit else np.linalg.norm(A1))), th


def test_lecture_interp_lab_names_slerp_and_a_linearly_interpolated_axis():
    def _slerp(A1, t1, A2, t2, k):
        q1, q2 = rl.axis_angle_to_quat(A1, t1), rl.axis_angle_to_quat(A2, t2)
        q2 = q2 if q1 @ q2 >= 0 else -q2
        w = np.arccos(np.clip(q1 @ q2, -1, 1))
        q = (np.sin((1 - k) * w) * q1 + np.sin(k * w) * q2) / np.sin(w) if w > 1e-9 else q1
        return q

    def with_slerp(A1, t1, A2, t2, k):
        return rl.quat_to_axis_angle(_slerp(A1, t1, A2, t2, k))

    fb = nb05.check_lecture_interp(with_slerp)
    assert not fb and "slerp" in fb.message

    def lerp_axis(A1, t1, A2, t2, k):
        a = (1 - k) * np.asarray(A1) / np.linalg.norm(A1) + k * np.asarray(A2) / np.linalg.norm(A2)
        return a / np.linalg.norm(a), (1 - k) * t1 + k * t2

    fb = nb05.check_lecture_interp(lerp_axis)
    assert not fb and "linearly" in fb.message


def test_lecture_interp_lab_names_the_wrong_direction_swapped_k_and_a_non_unit_axis():
    fb = nb05.check_lecture_interp(lambda *a: _lecture(*a, B_order=-1))
    assert not fb and "turns away from A_2" in fb.message
    fb = nb05.check_lecture_interp(
        lambda A1, t1, A2, t2, k: _lecture(A1, t1, A2, t2, k, theta=k * t1 + (1 - k) * t2)
    )
    assert not fb and "runs backwards" in fb.message
    fb = nb05.check_lecture_interp(lambda *a: _lecture(*a, unit=False))
    assert not fb and "unit axis" in fb.message
    fb = nb05.check_lecture_interp(lambda A1, t1, A2, t2, k: _lecture(A1, t1, A2, t2, k, k_axis=1.0))
    assert not fb and "not by phi" in fb.message


def test_lecture_interp_lab_reports_the_parallel_axes_crash_and_a_wrong_return_type():
    def no_parallel_case(A1, t1, A2, t2, k):
        B = np.cross(A1, A2)
        phi = np.arccos(A1 @ A2 / np.linalg.norm(A1) / np.linalg.norm(A2))
        Ak = rl.axis_angle_to_matrix(B, k * phi) @ A1
        return Ak / np.linalg.norm(Ak), (1 - k) * t1 + k * t2

    fb = nb05.check_lecture_interp(no_parallel_case)
    assert not fb and "ValueError" in fb.message and "input (" in fb.message
    fb = nb05.check_lecture_interp(lambda *a: np.zeros(4))
    assert not fb and "pair (A_k, theta_k)" in fb.message


def test_lecture_interp_lab_rejects_rotlibs_interpolation():
    def shortcut(A1, t1, A2, t2, k):
        return rl.axis_angle_interp(A1, t1, A2, t2, k)

    fb = nb05.check_lecture_interp(shortcut)
    assert not fb and "formulas yourself" in fb.message


def test_lecture_interp_lab_never_prints_the_reference():
    def wrong_at_a_quarter(A1, t1, A2, t2, k):
        return (
            (np.array([0.0, 0, 1]), 0.123) if k == 0.25 else nb05.solution_lecture_interp(A1, t1, A2, t2, k)
        )

    fb = nb05.check_lecture_interp(wrong_at_a_quarter)
    assert not fb and "input 3 of 36" in fb.message
    A_k, theta_k = rl.axis_angle_interp(*nb05.lecture_interp_inputs()[2])
    assert_no_leak(fb, np.append(A_k, theta_k))


# --- exercise 4: antiparallel ------------------------------------------------------------------------


def test_antiparallel_solution_its_wrap_and_text_pass():
    assert nb05.check_antiparallel(nb05.solution_antiparallel())
    assert nb05.check_antiparallel(300.0)
    assert nb05.check_antiparallel("-60°")
    assert nb05.check_antiparallel("300")
    R = rl.axis_angle_to_matrix([0, 0, 1], np.radians(nb05.solution_antiparallel()))
    np.testing.assert_allclose(R, rl.axis_angle_to_matrix([0, 0, -1], np.radians(60)), atol=1e-12)


def test_antiparallel_typical_mistakes_are_named_without_the_answer():
    fb = nb05.check_antiparallel(60)
    assert not fb and "reverses the direction" in fb.message
    assert_no_leak(fb, -60.0)
    assert_no_leak(fb, 300.0)
    fb = nb05.check_antiparallel(-np.pi / 3)
    assert not fb and "degrees" in fb.message
    fb = nb05.check_antiparallel(120)
    assert not fb and "different rotation" in fb.message
    assert_no_leak(fb, -60.0)
    assert "one angle" in nb05.check_antiparallel("minus sixty").message


# --- exercise 5: ambiguity is not singularity ----------------------------------------------------------


def _singular_values(az, el, th, h=1e-6):
    def R(x):
        a, e, t = x
        return rl.axis_angle_to_matrix([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)], t)

    x = np.radians([az, el, th])
    J = np.array([rl.matrix_to_expmap(R(x + d) @ R(x - d).T) / (2 * h) for d in h * np.eye(3)]).T
    return np.linalg.svd(J, compute_uv=False)


def test_half_turn_is_regular_and_the_checker_says_so():
    assert _singular_values(30, 30, 180).min() > 0.5  # the fact the exercise rests on
    assert _singular_values(30, 90, 90).min() < 1e-8  # the pole: singular
    assert _singular_values(30, 30, 0)[1:].max() < 1e-8  # theta = 0: rank 1
    assert nb05.check_half_turn_singular(nb05.solution_half_turn_singular())
    assert nb05.check_half_turn_singular("No")


@pytest.mark.parametrize("answer", ["yes", "Yes"])
def test_half_turn_wrong_choice_is_explained_without_naming_the_right_one(answer):
    fb = nb05.check_half_turn_singular(answer)
    assert not fb and "same rotation" in fb.message
    assert_no_leak(fb, "no")
    assert "options" in nb05.check_half_turn_singular("maybe").message
