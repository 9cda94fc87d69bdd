"""Notebook 07's exercises: the solutions pass, typical mistakes get a message naming the mistake."""

import numpy as np
import pytest

import rotlib as rl
from helpers import assert_quat_close
from rotlib.exercises import nb07


@pytest.mark.parametrize("name", ["slerp_quarter", "short_arc", "fastest_part"])
def test_solution_passes_and_placeholder_asks_for_an_answer(name):
    check, solution = getattr(nb07, f"check_{name}"), getattr(nb07, f"solution_{name}")
    assert check(solution())
    fb = check(...)
    assert not fb and "placeholder" in fb.message


def test_slerp_quarter_solution_is_30_degrees_about_z():
    assert_quat_close(nb07.solution_slerp_quarter(), rl.axis_angle_to_quat([0, 0, 1], np.radians(30)), atol=1e-12)


def test_slerp_quarter_accepts_minus_q():
    assert nb07.check_slerp_quarter(-nb07.solution_slerp_quarter())


def test_slerp_quarter_names_plain_lerp_and_its_norm():
    fb = nb07.check_slerp_quarter(rl.quat_lerp(nb07.Q0, nb07.Q1, 0.25))
    assert not fb and "lerp" in fb.message and "norm" in fb.message


def test_slerp_quarter_names_nlerp_and_the_wrong_angle():
    fb = nb07.check_slerp_quarter(rl.nlerp(nb07.Q0, nb07.Q1, 0.25))
    assert not fb and "nlerp" in fb.message and "27.80 degrees" in fb.message


def test_slerp_quarter_reports_wrong_angle_and_bad_shape():
    fb = nb07.check_slerp_quarter(rl.axis_angle_to_quat([0, 0, 1], np.radians(60)))
    assert not fb and "60.00 degrees" in fb.message
    fb = nb07.check_slerp_quarter([1, 0, 0])
    assert not fb and "shape (3,)" in fb.message


def test_short_arc_end_point_has_positive_dot_and_same_rotation():
    q = nb07.solution_short_arc()
    assert np.dot(nb07.Q0, nb07.Q_NEG) < 0 < np.dot(nb07.Q0, q)
    np.testing.assert_allclose(rl.quat_to_matrix(q), rl.quat_to_matrix(nb07.Q_NEG), atol=1e-12)


def test_short_arc_unflipped_end_point_is_called_the_long_way():
    fb = nb07.check_short_arc(nb07.Q_NEG)
    assert not fb and "long way" in fb.message and "210" in fb.message


def test_fastest_part_is_the_middle_as_the_angular_velocity_shows():
    t = np.linspace(0, 1, 201)
    qs = rl.nlerp(nb07.Q0, nb07.Q1, t)
    step = 2 * np.arccos(np.clip(np.abs(np.sum(qs[1:] * qs[:-1], axis=-1)), 0, 1))
    assert abs(int(np.argmax(step)) - 100) <= 1
    assert not nb07.check_fastest_part("start") and "t = 0.5" in nb07.check_fastest_part("start").message
