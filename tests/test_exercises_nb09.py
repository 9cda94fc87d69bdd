"""Notebook 09's exercises: solutions pass, placeholders ask,
wrong answers are diagnosed without the answer."""

import numpy as np
import pytest

import rotlib as rl
from helpers import assert_no_leak
from rotlib.exercises import nb09

NAMES = ["expmap_lab", "log_vector", "outer_representative", "safe_radius"]


@pytest.mark.parametrize("name", NAMES)
def test_placeholder_asks_for_an_answer_and_solution_is_shown_on_request(name):
    fb = getattr(nb09, f"check_{name}")(...)
    assert not fb and "placeholder" in fb.message
    assert "Solution" in repr(nb09.solution(name))


@pytest.mark.parametrize("name", ["log_vector", "outer_representative", "safe_radius"])
def test_value_solutions_pass(name):
    assert getattr(nb09, f"check_{name}")(getattr(nb09, f"solution_{name}")())


# --- the lab ------------------------------------------------------------------------------


def _naive(v):
    t = np.linalg.norm(v)
    return np.concatenate([[np.cos(t / 2)], np.sin(t / 2) * np.asarray(v) / t])


def _no_half_angle(v):
    t = np.linalg.norm(v)
    return np.concatenate([[np.cos(t)], np.sin(t) * np.asarray(v) / t]) if t else np.array([1.0, 0, 0, 0])


def _axis_not_normalized(v):
    t = np.linalg.norm(v)
    return np.concatenate([[np.cos(t / 2)], np.sin(t / 2) * np.asarray(v)])


def _degrees(v):
    t = np.radians(np.linalg.norm(v))
    return np.concatenate([[np.cos(t / 2)], np.sin(t / 2) * np.asarray(v) / np.linalg.norm(v)])


def _identity_below_1e_3(v):
    return np.array([1.0, 0, 0, 0]) if np.linalg.norm(v) < 1e-3 else _naive(v)


def _series_at_zero(v):
    t = np.linalg.norm(v)
    k = 0.5 - t * t / 48 if t < 1e-6 else np.sin(t / 2) / t
    return np.concatenate([[np.cos(t / 2)], k * np.asarray(v)])


def _cheat(v):
    return rl.expmap_to_quat(v)


def test_expmap_lab_accepts_the_solution_and_a_student_series_and_has_30_inputs_with_edge_cases():
    assert nb09.check_expmap_lab(nb09.solution_expmap_lab)
    assert nb09.check_expmap_lab(_series_at_zero)
    inputs = [x[0] for x in nb09.expmap_lab_inputs()]
    norms = [np.linalg.norm(v) for v in inputs]
    assert len(inputs) >= 30 and 0.0 in norms and min(n for n in norms if n) < 1e-9
    assert any(abs(n - np.pi) < 1e-12 for n in norms) and any(abs(n - 2 * np.pi) < 1e-12 for n in norms)


@pytest.mark.parametrize(
    "impl, words",
    [
        (_naive, "returns nan for v = 0"),
        (_no_half_angle, "HALF angle"),
        (_axis_not_normalized, "axis is r = v/θ"),
        (_degrees, "treats |v| as degrees"),
        (_identity_below_1e_3, "tiny rotation is not the identity"),
    ],
)
def test_expmap_lab_names_each_typical_mistake(impl, words):
    with np.errstate(all="ignore"):
        fb = nb09.check_expmap_lab(impl)
    assert not fb and words in fb.message


def test_expmap_lab_rejects_calling_rotlib():
    fb = nb09.check_expmap_lab(_cheat)
    assert not fb and "may not call rotlib" in fb.message


def test_expmap_lab_reports_a_crash_at_zero():
    import math

    def pure_python(v):
        t = math.sqrt(sum(x * x for x in v))
        return [math.cos(t / 2)] + [math.sin(t / 2) / t * x for x in v]

    fb = nb09.check_expmap_lab(pure_python)
    assert not fb and "ZeroDivisionError" in fb.message and "v = 0" in fb.message


# --- 1. log of Q ----------------------------------------------------------------------------


def test_log_vector_solution_is_rotlibs_log():
    np.testing.assert_allclose(nb09.solution_log_vector(), rl.quat_to_expmap(nb09.Q), atol=1e-12)
    assert nb09.Q[0] < 0


def test_log_vector_outside_the_ball_is_named_without_the_answer():
    e = nb09.solution_log_vector()
    outside = e * (np.linalg.norm(e) - 2 * np.pi) / np.linalg.norm(e)  # 240 deg about the other way
    fb = nb09.check_log_vector(outside)
    assert "same rotation" in fb.message and "> π" in fb.message
    assert_no_leak(fb, e)


@pytest.mark.parametrize(
    "answer, words",
    [
        ("neg", "opposite axis"),
        ("deg", "degrees"),
        ("unit", "length of v is the angle"),
        ("half", "not the angle"),
    ],
)
def test_log_vector_mistakes_are_named_without_the_answer(answer, words):
    e = nb09.solution_log_vector()
    a = {"neg": -e, "deg": np.degrees(e), "unit": e / np.linalg.norm(e), "half": e / 2}[answer]
    fb = nb09.check_log_vector(a)
    assert words in fb.message
    assert_no_leak(fb, e)


def test_log_vector_reads_text_and_names_a_wrong_shape():
    e = nb09.solution_log_vector()
    assert nb09.check_log_vector("[" + ", ".join(f"{x:.9f}" for x in e) + "]")
    fb = nb09.check_log_vector([1.0, 2.0])
    assert not fb and "3 finite numbers" in fb.message


# --- 2. the next layer out ---------------------------------------------------------------------


def test_outer_representative_is_the_same_rotation_between_2pi_and_3pi():
    v = nb09.solution_outer_representative()
    assert 2 * np.pi < np.linalg.norm(v) <= 3 * np.pi
    np.testing.assert_allclose(rl.expmap_to_matrix(v), rl.expmap_to_matrix(nb09.V_LONG), atol=1e-12)


@pytest.mark.parametrize(
    "answer, words",
    [
        ([0, 0, 2.5 * np.pi], "different rotation"),
        (nb09.V_LONG, "not between 2π and 3π"),
        ([0, 0, -0.5 * np.pi], "not between 2π and 3π"),
        ([0, 0, 3.5 * np.pi], "one full turn too far"),
        ([0, 0, -450.0], "degrees"),
    ],
)
def test_outer_representative_mistakes_are_named_without_the_answer(answer, words):
    fb = nb09.check_outer_representative(answer)
    assert words in fb.message
    assert_no_leak(fb, nb09.solution_outer_representative())


def test_outer_representative_reads_a_string():
    assert nb09.check_outer_representative("[0, 0, -2.5pi]")


# --- 3. the safe radius ---------------------------------------------------------------------------


def test_safe_radius_solves_the_singular_value_formula():
    r = nb09.solution_safe_radius()
    assert np.pi < r < 2 * np.pi and abs(2 * np.sin(r / 2) / r - 0.5) < 1e-12


@pytest.mark.parametrize(
    "answer, words",
    [
        (217.2, "degrees"),
        (np.pi, "2/π"),
        (1.8955, "half angle"),
        (5.0, "already below 1/2"),
        (2.0, "larger |v|"),
        (2 * np.pi - 3.790988534, "distance from the shell"),
    ],
)
def test_safe_radius_mistakes_are_named_without_the_answer(answer, words):
    fb = nb09.check_safe_radius(answer)
    assert words in fb.message
    assert_no_leak(fb, nb09.solution_safe_radius())


def test_safe_radius_reads_a_string():
    assert nb09.check_safe_radius("3.791")
    assert not nb09.check_safe_radius("abc")
