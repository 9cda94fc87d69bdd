"""Notebook 08's exercises: the solutions pass, typical mistakes get a message naming the mistake."""

import numpy as np
import pytest

import rotlib as rl
from rotlib.exercises import nb08


@pytest.mark.parametrize("name", ["swing_angle", "twist_angle", "inside_limits"])
def test_solution_passes_and_placeholder_asks_for_an_answer(name):
    check, solution = getattr(nb08, f"check_{name}"), getattr(nb08, f"solution_{name}")
    assert check(solution())
    fb = check(None)
    assert not fb and "placeholder" in fb.message


def test_solutions_use_the_lecture_formulas_and_agree_with_rotlib():
    assert nb08.solution_swing_angle() == pytest.approx(np.radians(50), abs=1e-12)
    assert nb08.solution_twist_angle() == pytest.approx(np.radians(40), abs=1e-12)
    assert nb08.solution_swing_angle() == pytest.approx(float(rl.cone_angle(nb08.Q_EX, nb08.BONE)), abs=1e-12)


def test_total_rotation_angle_is_named_as_including_the_twist():
    total = 2 * np.arccos(nb08.Q_EX[0])
    fb = nb08.check_swing_angle(total)
    assert not fb and "includes the twist" in fb.message
    fb = nb08.check_twist_angle(total)
    assert not fb and "whole rotation angle" in fb.message


def test_degrees_and_half_angle_and_wrong_component_are_named():
    assert "degrees" in nb08.check_swing_angle(50.0).message
    assert "ψ/2" in nb08.check_twist_angle(np.radians(20)).message
    w, x, y, z = nb08.Q_EX
    assert "not y or z" in nb08.check_twist_angle(2 * np.arctan2(y, w)).message


def test_inside_limits_explains_which_limit_fails():
    assert nb08.solution_inside_limits() is False  # 40 degree twist > 30
    fb = nb08.check_inside_limits(True)
    assert not fb and "twist 40.0 degrees" in fb.message and "outside" in fb.message
    assert "True or False" in nb08.check_inside_limits("no").message


def test_swing_angle_explains_a_non_numeric_answer():
    fb = nb08.check_swing_angle("abc")
    assert not fb and "one number" in fb.message
