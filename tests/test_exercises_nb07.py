"""Notebook 07's exercises: the solutions pass, wrong answers are diagnosed without giving the answer away."""

import re

import numpy as np
import pytest

import rotlib as rl
from helpers import assert_no_leak, assert_quat_close
from rotlib.exercises import nb07

CHECKS = ["fastest_part", "nlerp_time", "slerp_quarter"]


@pytest.mark.parametrize("name", CHECKS)
def test_solution_passes_and_placeholder_asks_for_an_answer(name):
    check, solution = getattr(nb07, f"check_{name}"), getattr(nb07, f"solution_{name}")
    assert check(solution())
    fb = check(...)
    assert not fb and "placeholder" in fb.message


def test_solutions_show_only_on_request():
    assert "Solution of 'slerp'" in repr(nb07.solution("slerp")) and "def solution_slerp" in repr(
        nb07.solution("slerp")
    )
    assert "slerp_quarter" in repr(nb07.solution())


# --- the prediction: where equal chord pieces cover the most arc -----------------------------


def test_fastest_part_is_the_middle_as_the_angular_velocity_shows():
    t = np.linspace(0, 1, 201)
    qs = rl.nlerp(nb07.Q0, nb07.Q1, t)
    step = 2 * np.arccos(np.clip(np.abs(np.sum(qs[1:] * qs[:-1], axis=-1)), 0, 1))
    assert abs(int(np.argmax(step)) - 100) <= 1
    assert nb07.check_fastest_part("Middle") and nb07.check_fastest_part("centre")


@pytest.mark.parametrize("wrong", ["start", "end", "the ends", "same"])
def test_fastest_part_wrong_choice_is_explained_without_naming_the_middle(wrong):
    fb = nb07.check_fastest_part(wrong)
    assert_no_leak(fb, "middle")
    assert_no_leak(fb, "t = 0.5")
    assert "0.5" not in fb.message and "half way" not in fb.message


def test_fastest_part_names_the_options_for_an_unknown_answer():
    assert "options" in nb07.check_fastest_part("banana").message


# --- exercise 1: the nlerp time that matches slerp at 1/4 ------------------------------------


def test_nlerp_time_solution_really_makes_nlerp_hit_slerp():
    t = nb07.solution_nlerp_time()
    assert_quat_close(rl.nlerp(nb07.Q0, nb07.Q1, t), rl.slerp(nb07.Q0, nb07.Q1, nb07.U), atol=1e-12)
    assert t != pytest.approx(nb07.U)


def test_nlerp_time_parses_a_string_and_a_fraction():
    t = nb07.solution_nlerp_time()
    assert nb07.check_nlerp_time(f"{t:.6f}")
    fb = nb07.check_nlerp_time("1/3")  # read as a number: the rotation angle mistake
    assert not fb and "rotation angle" in fb.message
    assert "one number" in nb07.check_nlerp_time("abc").message
    assert "one number" in nb07.check_nlerp_time([0.2, 0.3]).message


@pytest.mark.parametrize(
    "wrong, words",
    [
        (0.25, "constant speed"),
        (1 / 3, "4D angle"),
        (0.7320508, "swapped"),
        (15.35, "between 0 and 1"),
        (0.3, "too large"),
    ],
)
def test_nlerp_time_names_the_mistake_without_the_answer(wrong, words):
    fb = nb07.check_nlerp_time(wrong)
    assert not fb and words in fb.message
    assert_no_leak(fb, nb07.solution_nlerp_time())


def test_nlerp_time_hints_grow_on_repeated_wrong_answers():
    assert nb07.check_nlerp_time(nb07.solution_nlerp_time())  # a right answer resets the count
    first = nb07.check_nlerp_time(0.2).message
    second = nb07.check_nlerp_time(0.2).message
    assert first != second and "Solve" in second
    assert nb07.check_nlerp_time(nb07.solution_nlerp_time())


# --- exercise 2: a quarter of the short way ----------------------------------------------------


def test_slerp_quarter_is_a_quarter_of_the_short_arc():
    q = nb07.solution_slerp_quarter()
    assert nb07.Q0 @ nb07.Q_NEG < 0
    assert np.degrees(rl.angular_distance(nb07.Q0, q)) == pytest.approx(150 / 4)
    assert_quat_close(q, rl.slerp(nb07.Q0, nb07.Q_NEG, 0.25), atol=1e-12)


def test_slerp_quarter_accepts_minus_q_and_a_string():
    q = nb07.solution_slerp_quarter()
    assert nb07.check_slerp_quarter(-q)
    assert nb07.check_slerp_quarter("[" + ", ".join(f"{v:.9f}" for v in q) + "]")


@pytest.mark.parametrize(
    "make, words",
    [
        (lambda: rl.slerp(nb07.Q0, nb07.Q_NEG, 0.25, shortest=False), "long"),
        (lambda: rl.nlerp(nb07.Q0, nb07.Q_NEG, 0.25), "nlerp"),
        (lambda: rl.quat_lerp(nb07.Q0, -nb07.Q_NEG, 0.25), "norm"),
        (lambda: nb07._formula(nb07.Q0, nb07.Q_NEG, 0.25, angle="rotation"), "4D angle"),
        (lambda: [1.0, 0, 0, 0], "off"),
    ],
)
def test_slerp_quarter_names_the_mistake_without_the_answer(make, words):
    fb = nb07.check_slerp_quarter(make())
    assert not fb and words in fb.message
    assert_no_leak(fb, nb07.solution_slerp_quarter())
    assert_no_leak(fb, 37.5)


def test_slerp_quarter_names_a_wrong_shape():
    fb = nb07.check_slerp_quarter([1, 0, 0])
    assert not fb and "(3,)" in fb.message


# --- the lab: slerp from the formula ------------------------------------------------------------


def _flip_clip_formula(q0, q1, t):
    """The formula with the flip and the clip but no small-angle fallback."""
    d = q0 @ q1
    if d < 0:
        q1, d = -q1, -d
    th = np.arccos(min(d, 1.0))
    return (np.sin((1 - t) * th) * q0 + np.sin(t * th) * q1) / np.sin(th)


def _no_clip(q0, q1, t):
    d = q0 @ q1
    if d < 0:
        q1, d = -q1, -d
    th = np.arccos(d)
    if th < 1e-12:
        return q0
    return (np.sin((1 - t) * th) * q0 + np.sin(t * th) * q1) / np.sin(th)


def test_slerp_lab_accepts_the_solution_and_has_enough_inputs_with_edge_cases():
    inputs = nb07.slerp_inputs()
    assert len(inputs) >= 30
    assert sum(q0 @ q1 < 0 for q0, q1, _ in inputs) >= 10
    assert any(np.array_equal(q0, q1) for q0, q1, _ in inputs)
    assert any(np.allclose(q0, -q1) for q0, q1, _ in inputs)
    assert any(q0 @ q1 > 1.0 for q0, q1, _ in inputs)
    assert nb07.check_slerp(nb07.solution_slerp)
    fb = nb07.check_slerp(lambda q0, q1, t: ...)
    assert not fb and "placeholder" in fb.message


def test_slerp_lab_names_a_missing_short_arc_flip():
    fb = nb07.check_slerp(lambda q0, q1, t: nb07._formula(q0, q1, t, flip=False))
    assert not fb and "short-arc flip" in fb.message and "long way" in fb.message


def test_slerp_lab_names_nlerp():
    fb = nb07.check_slerp(
        lambda q0, q1, t: rl.quat_normalize((1 - t) * q0 + t * (q1 if q0 @ q1 >= 0 else -q1))
    )
    assert not fb and "nlerp" in fb.message and "constant" in fb.message


def test_slerp_lab_names_the_rotation_angle_taken_for_the_4d_angle():
    fb = nb07.check_slerp(lambda q0, q1, t: nb07._formula(q0, q1, t, angle="rotation"))
    assert not fb and "4D angle" in fb.message


def test_slerp_lab_names_plain_lerp():
    fb = nb07.check_slerp(lambda q0, q1, t: (1 - t) * q0 + t * q1)
    assert not fb and "plain lerp" in fb.message and "unit length" in fb.message


def test_slerp_lab_names_the_nan_of_nearly_equal_end_points():
    fb = nb07.check_slerp(_flip_clip_formula)
    assert not fb and "nan" in fb.message and "sin θ" in fb.message and "fall back" in fb.message


def test_slerp_lab_names_arccos_without_clipping():
    fb = nb07.check_slerp(_no_clip)
    assert not fb and "arccos" in fb.message and "Clip" in fb.message


def test_slerp_lab_rejects_rotlibs_slerp_as_a_shortcut():
    def uses_rotlib(q0, q1, t):
        return rl.slerp(q0, q1, t)

    fb = nb07.check_slerp(uses_rotlib)
    assert not fb and "without rotlib" in fb.message


def test_slerp_lab_reports_the_students_output_not_rotlibs():
    def off(q0, q1, t):
        return nb07.solution_slerp(q0, q1, t) + np.array([0, 0, 0, 0.01])

    fb = nb07.check_slerp(off)
    assert not fb and "input 1 of" in fb.message
    expected = rl.slerp(nb07.Q0, nb07.Q1, 0.5)
    shown = set(re.findall(r"-?\d+\.\d+", fb.message))
    assert f"{expected[3]:.4f}" not in shown  # the student's z (off by 0.01) is shown, not rotlib's


# --- the belt trick: the body end's quaternion, lifted along the ribbon -------------------------------


def test_ribbon_end_is_the_continuous_lift_past_minus_one():
    alpha = np.radians(nb07.RIBBON_TURN_DEG)
    s = np.linspace(0, 1, 401)
    path = np.stack([np.cos(alpha * s / 2), np.sin(alpha * s / 2), 0 * s, 0 * s], axis=1)
    assert np.sum(path[1:] * path[:-1], axis=1).min() > 0.99  # no sign jump along the ribbon
    assert np.allclose(path[-1], nb07.solution_ribbon_end())
    assert_quat_close(nb07.solution_ribbon_end(), rl.axis_angle_to_quat([1, 0, 0], np.radians(90)))
    assert nb07.check_ribbon_end(nb07.solution_ribbon_end())
    assert nb07.check_ribbon_end(
        str(np.round(nb07.solution_ribbon_end(), 6).tolist())
    )  # a string with a list
    fb = nb07.check_ribbon_end(...)
    assert not fb and "placeholder" in fb.message


@pytest.mark.parametrize(
    "wrong, words",
    [
        ("minus", "other quaternion of it"),
        ("full", "full angle"),
        ("sign", "one sign is off"),
        ([2.0, 0.0, 0.0, 0.0], "length 1"),
    ],
)
def test_ribbon_end_names_the_mistake_without_the_answer(wrong, words):
    e = nb07.solution_ribbon_end()
    a = (
        {"minus": -e, "full": [np.cos(2 * np.arccos(e[0]) * 1.0 + 0), 0, 0, 0]}.get(wrong)
        if isinstance(wrong, str)
        else wrong
    )
    if wrong == "full":
        alpha = np.radians(nb07.RIBBON_TURN_DEG)
        a = [np.cos(alpha), np.sin(alpha), 0.0, 0.0]
    if wrong == "sign":
        a = [e[0], -e[1], 0.0, 0.0]
    fb = nb07.check_ribbon_end(list(a))
    assert not fb and words in fb.message, fb.message
    assert_no_leak(fb, e)


# --- the picture of S^3: the inverse of the stereographic projection -----------------------------------


def test_unproject_solution_projects_back_to_the_point():
    q = nb07.solution_unproject()
    assert np.isclose(np.linalg.norm(q), 1)
    assert np.allclose(q[1:] / (1 + q[0]), nb07.S3_POINT)
    assert nb07.check_unproject(q) and nb07.check_unproject("[-0.6, 0, 0, 0.8]")
    fb = nb07.check_unproject(...)
    assert not fb and "placeholder" in fb.message
    assert "4 numbers" in nb07.check_unproject("abc").message


@pytest.mark.parametrize(
    "wrong, words",
    [
        ("neg", "that is -q"),
        ("w", "sign of w"),
        ("central", "central projection"),
        ([-3.0, 0.0, 0.0, 4.0], "length 1"),
        ([-0.6, 0.0, 0.8, 0.0], "does not point along x"),
    ],
)
def test_unproject_names_the_mistake_without_the_answer(wrong, words):
    e = nb07.solution_unproject()
    x = np.asarray(nb07.S3_POINT)
    a = (
        {"neg": -e, "w": np.r_[-e[0], e[1:]], "central": np.r_[1.0, x] / np.sqrt(1 + x @ x)}.get(wrong, wrong)
        if isinstance(wrong, str)
        else wrong
    )
    fb = nb07.check_unproject(list(a))
    assert not fb and words in fb.message, fb.message
    assert_no_leak(fb, e)


def test_new_solutions_show_on_request():
    assert "def solution_ribbon_end" in repr(nb07.solution("ribbon_end"))
    assert "def solution_unproject" in repr(nb07.solution("unproject"))
