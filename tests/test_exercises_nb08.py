"""Notebook 08's exercises: the solutions pass, wrong answers are diagnosed without giving the answer away."""

import numpy as np
import pytest

import rotlib as rl
from helpers import assert_no_leak, assert_quat_close
from rotlib.exercises import nb08

CHECKS = ["swing_angle", "twist_angle", "inside_limits"]


@pytest.mark.parametrize("name", CHECKS)
def test_solution_passes_and_placeholder_asks_for_an_answer(name):
    check, solution = getattr(nb08, f"check_{name}"), getattr(nb08, f"solution_{name}")
    assert check(solution())
    fb = check(None)
    assert not fb and "placeholder" in fb.message


def test_the_exercise_bone_is_not_a_coordinate_axis_and_q_has_w_below_zero():
    assert np.linalg.norm(nb08.BONE_EX) == pytest.approx(1.0)
    assert np.count_nonzero(nb08.BONE_EX) == 3
    assert nb08.Q_EX[0] < 0


def test_solutions_use_the_adapted_lecture_formulas_and_agree_with_rotlib():
    assert nb08.solution_swing_angle() == pytest.approx(np.radians(50), abs=1e-12)
    assert nb08.solution_twist_angle() == pytest.approx(np.radians(40), abs=1e-12)
    assert nb08.solution_swing_angle() == pytest.approx(
        float(rl.cone_angle(nb08.Q_EX, nb08.BONE_EX)), abs=1e-12
    )
    assert nb08.solution_twist_angle() == pytest.approx(
        float(rl.twist_angle(nb08.Q_EX, nb08.BONE_EX)), abs=1e-12
    )


def test_swing_angle_accepts_a_string():
    assert nb08.check_swing_angle(f"{nb08.solution_swing_angle():.6f}")


def _bone_x_cone():
    w, x, y, z = nb08.Q_EX
    return np.arccos(1 - 2 * (y * y + z * z))


@pytest.mark.parametrize(
    "make, words",
    [
        (lambda: 2 * np.arccos(abs(nb08.Q_EX[0])), "includes the twist"),
        (lambda: np.degrees(nb08.solution_swing_angle()), "degrees"),
        (_bone_x_cone, "bone along x"),
        (lambda: nb08.solution_swing_angle() / 2, "θ/2"),
        (lambda: 1.2, "too large"),
    ],
)
def test_swing_angle_names_the_mistake_without_the_answer(make, words):
    fb = nb08.check_swing_angle(make())
    assert not fb and words in fb.message
    assert_no_leak(fb, nb08.solution_swing_angle())
    assert_no_leak(fb, 50.0)


def _atan2_with_w_below_zero():
    p = nb08.Q_EX[1:] @ nb08.BONE_EX
    return 2 * np.arctan2(p, nb08.Q_EX[0])


@pytest.mark.parametrize(
    "make, words",
    [
        (lambda: 2 * np.arccos(abs(nb08.Q_EX[0])), "whole rotation angle"),
        (lambda: np.degrees(nb08.solution_twist_angle()), "degrees"),
        (lambda: nb08.solution_twist_angle() / 2, "ψ/2"),
        (_atan2_with_w_below_zero, "full turn"),
        (lambda: 2 * np.arctan(nb08.Q_EX[1] / nb08.Q_EX[0]), "along the bone"),
    ],
)
def test_twist_angle_names_the_mistake_without_the_answer(make, words):
    fb = nb08.check_twist_angle(make())
    assert not fb and words in fb.message
    assert_no_leak(fb, nb08.solution_twist_angle())
    assert_no_leak(fb, 40.0)


def test_angles_explain_a_non_numeric_answer():
    assert "one number" in nb08.check_swing_angle("abc").message
    assert "one number" in nb08.check_twist_angle([1, 2]).message


def test_inside_limits_is_the_twist_and_wrong_choices_do_not_name_it():
    assert nb08.solution_inside_limits() == "twist only"  # twist 40 > 30, swing 50 < 60
    assert nb08.check_inside_limits("Twist Only")
    for wrong in ("both", "cone only", "neither"):
        fb = nb08.check_inside_limits(wrong)
        assert_no_leak(fb, "twist only")
    assert "swing alone" in nb08.check_inside_limits("both").message  # the rotation-angle misconception
    assert "options" in nb08.check_inside_limits("maybe").message


# --- the lab: swing-twist ------------------------------------------------------------------------


def test_swing_twist_lab_accepts_the_solution_on_enough_inputs_with_edge_cases():
    inputs = nb08.swing_twist_inputs()
    assert len(inputs) >= 30
    assert any(np.hypot(q[0], q[1:] @ (a / np.linalg.norm(a))) < 1e-12 for q, a in inputs)  # a 180° swing
    assert any(q[0] < 0 for q, _ in inputs)
    assert any(abs(np.linalg.norm(a) - 1) > 0.1 for _, a in inputs)
    assert any(abs(a[0]) < 0.99 * np.linalg.norm(a) for _, a in inputs)  # not along x
    assert nb08.check_swing_twist(nb08.solution_swing_twist)
    fb = nb08.check_swing_twist(lambda q, a: ...)
    assert not fb and "placeholder" in fb.message


def test_swing_twist_solution_matches_rotlib_as_rotations():
    for q, a in nb08.swing_twist_inputs():
        s, t = nb08.solution_swing_twist(q, a)
        rs, rt = rl.swing_twist(q, a)
        assert_quat_close(s, rs, atol=1e-9)
        assert_quat_close(t, rt, atol=1e-9)
        assert_quat_close(rl.quat_multiply(s, t), q, atol=1e-9)


def test_swing_twist_lab_accepts_each_part_up_to_its_sign():
    def flipped(q, a):
        s, t = nb08.solution_swing_twist(q, a)
        return -s, t

    assert nb08.check_swing_twist(flipped)


@pytest.mark.parametrize(
    "variant, words",
    [
        (dict(normalize_twist=False), "not normalized"),
        (dict(order="twist*swing"), "q = twist * swing"),
        (dict(use_x=True), "projected onto x"),
        (dict(normalize_axis=False), "axis is not normalized"),
        (dict(sign="abs w"), "the sign"),
        (dict(inverse=False), "inverse of the twist"),
        (dict(swap=True), "swapped"),
    ],
)
def test_swing_twist_lab_names_each_typical_mistake(variant, words):
    fb = nb08.check_swing_twist(lambda q, a: nb08._variant(q, a, **variant))
    assert not fb and words in fb.message


def test_swing_twist_lab_names_the_180_degree_swing():
    def naive(q, axis):
        a = axis / np.linalg.norm(axis)
        p = q[1:] @ a
        t = np.r_[q[0], p * a] / np.hypot(q[0], p)
        return rl.quat_multiply(q, rl.quat_conjugate(t)), t

    fb = nb08.check_swing_twist(naive)
    assert not fb and "180° swing" in fb.message and "identity twist" in fb.message


def test_swing_twist_lab_rejects_rotlibs_swing_twist_as_a_shortcut():
    def uses_rotlib(q, axis):
        return rl.swing_twist(q, axis)

    fb = nb08.check_swing_twist(uses_rotlib)
    assert not fb and "without rotlib" in fb.message


def test_swing_twist_lab_does_not_show_rotlibs_answer():
    def off(q, a):
        s, t = nb08.solution_swing_twist(q, a)
        return s, t * 0.5

    fb = nb08.check_swing_twist(off)
    assert not fb and "input 1 of" in fb.message and "returned" in fb.message
