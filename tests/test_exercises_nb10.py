"""Notebook 10's exercises: the solutions pass, typical mistakes get a message naming the mistake."""

import numpy as np
import pytest

import rotlib as rl
from rotlib.exercises import nb10

NAMES = ["gimbal_lock", "gimbal_lock_representations", "interpolation_schemes", "best_for"]


@pytest.mark.parametrize("name", NAMES)
def test_solution_passes_and_placeholder_asks_for_an_answer(name):
    check, solution = getattr(nb10, f"check_{name}"), getattr(nb10, f"solution_{name}")
    assert check(solution())
    fb = check(...)
    assert not fb and "placeholder" in fb.message


def test_gimbal_lock_wrong_option_is_explained():
    fb = nb10.check_gimbal_lock("d")
    assert not fb and "still reached" in fb.message
    assert "one of" in nb10.check_gimbal_lock("z").message


def test_gimbal_lock_answer_matches_a_singular_jacobian():
    sv = rl.euler_singular_values([0.3, np.pi / 2, -0.2], "ZYX")
    assert float(np.min(sv)) < 1e-9


def test_representations_missing_and_extra_names_are_explained():
    fb = nb10.check_gimbal_lock_representations({"euler", "expmap"})
    assert not fb and "missing ['fixed']" in fb.message and "2π" in fb.message
    assert "unknown names" in nb10.check_gimbal_lock_representations(["euler angles"]).message
    assert nb10.check_gimbal_lock_representations(["Euler", "fixed"])


def test_interpolation_schemes_wrong_letter_is_shown_with_its_meaning():
    answer = dict(nb10.solution_interpolation_schemes(), matrix="A")
    fb = nb10.check_interpolation_schemes(answer)
    assert not fb and "matrix: you said A" in fb.message and "great circle" in fb.message
    assert "missing" in nb10.check_interpolation_schemes({"matrix": "D"}).message


def test_best_for_accepts_the_lectures_alternatives_and_names_a_wrong_task():
    assert nb10.check_best_for(dict(nb10.solution_best_for(), interpolation="expmap", compositing="matrix"))
    fb = nb10.check_best_for(dict(nb10.solution_best_for(), rendering="euler"))
    assert not fb and "rendering" in fb.message and "matrix" in fb.message
