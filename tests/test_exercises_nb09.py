"""Notebook 09's exercises: the solutions pass, typical mistakes get a message naming the mistake."""

import numpy as np
import pytest

import rotlib as rl
from rotlib.exercises import nb09


@pytest.mark.parametrize("name", ["rotation_vector", "reparameterized", "shell_radius"])
def test_solution_passes_and_placeholder_asks_for_an_answer(name):
    check, solution = getattr(nb09, f"check_{name}"), getattr(nb09, f"solution_{name}")
    assert check(solution())
    fb = check(...)
    assert not fb and "placeholder" in fb.message


def test_rotation_vector_solution_is_the_log_of_the_rotation():
    R = rl.axis_angle_to_matrix(nb09.AXIS, nb09.ANGLE)
    np.testing.assert_allclose(nb09.solution_rotation_vector(), rl.matrix_to_expmap(R), atol=1e-12)


def test_rotation_vector_unit_axis_and_degrees_are_named():
    assert "length of v is the angle" in nb09.check_rotation_vector(nb09.AXIS).message
    assert "degrees" in nb09.check_rotation_vector(120 * nb09.AXIS).message
    assert "direction" in nb09.check_rotation_vector(nb09.ANGLE * np.array([0, 0, 1.0])).message


def test_reparameterized_is_the_same_rotation_inside_the_ball():
    v = nb09.solution_reparameterized()
    assert np.linalg.norm(v) <= np.pi
    np.testing.assert_allclose(rl.expmap_to_matrix(v), rl.expmap_to_matrix(nb09.V_LONG), atol=1e-12)


def test_reparameterized_mistakes_are_named():
    assert "V_LONG itself" in nb09.check_reparameterized(nb09.V_LONG).message
    assert "wrong direction" in nb09.check_reparameterized([0, 0, np.pi / 2]).message
    assert "still larger than π" in nb09.check_reparameterized([0, 0, -2.5 * np.pi]).message


def test_shell_radius_pi_is_called_a_seam():
    assert "seam" in nb09.check_shell_radius(np.pi).message
    # and 2 pi really is the identity for every direction
    rng = np.random.default_rng(1)
    d = rng.normal(size=(5, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    np.testing.assert_allclose(rl.expmap_to_matrix(2 * np.pi * d), np.broadcast_to(np.eye(3), (5, 3, 3)), atol=1e-12)


def test_rotation_vector_explains_a_wrong_shape():
    fb = nb09.check_rotation_vector([1.0, 2.0])
    assert not fb and "3 finite numbers" in fb.message and "(2,)" in fb.message
