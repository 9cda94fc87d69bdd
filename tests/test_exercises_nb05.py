"""Exercise checks of notebook 05 (axis-angle): solutions pass, typical mistakes get a message naming the defect."""

import numpy as np

import rotlib as rl
from rotlib.exercises import nb05


def test_placeholders_ask_to_be_replaced():
    for check in (nb05.check_composition, nb05.check_interp_point, nb05.check_antiparallel):
        fb = check(...)
        assert not fb and "placeholder" in fb.message


def test_composition_solution_passes_and_is_120_deg_about_the_diagonal():
    axis, angle = nb05.solution_composition()
    assert nb05.check_composition((axis, angle))
    # first 90 about z, then 90 about x: x -> z -> -y -> x, 120 deg about (1, -1, 1)/sqrt(3)
    np.testing.assert_allclose(axis, np.array([1, -1, 1]) / np.sqrt(3), atol=1e-12)
    assert np.isclose(angle, 120.0)


def test_composition_accepts_the_flipped_axis_angle_pair():
    axis, angle = nb05.solution_composition()
    assert nb05.check_composition((-axis, -angle))
    assert nb05.check_composition((2 * axis, angle))  # any axis length


def test_composition_wrong_order_is_named():
    fb = nb05.check_composition(([1, 1, 1], 120.0))  # first x, then z
    assert not fb and "other order" in fb.message


def test_composition_adding_rotation_vectors_is_named():
    fb = nb05.check_composition(([1, 0, 1], np.degrees(np.hypot(np.pi / 2, np.pi / 2))))
    assert not fb and "adds the two rotation vectors" in fb.message


def test_composition_adding_angles_is_named():
    fb = nb05.check_composition(([1, 0, 1], 180.0))
    assert not fb and "do not simply add" in fb.message


def test_composition_bad_input_is_explained():
    assert "pair" in nb05.check_composition([0, 0, 1]).message
    assert "zero vector" in nb05.check_composition(([0, 0, 0], 10)).message
    assert "shape" in nb05.check_composition(([0, 1], 10)).message


def test_interp_point_solution_matches_rotlib_axis_angle_interp():
    Ak, thk = nb05.solution_interp_point()
    assert nb05.check_interp_point((Ak, thk))
    (A1, t1), (A2, t2) = nb05.INTERP_START, nb05.INTERP_END
    axis, angle = rl.axis_angle_interp(A1, np.radians(t1), A2, np.radians(t2), nb05.INTERP_K)
    np.testing.assert_allclose(Ak, axis, atol=1e-12)
    assert np.isclose(np.radians(thk), angle)


def test_interp_point_slerp_answer_is_named():
    (A1, t1), (A2, t2) = nb05.INTERP_START, nb05.INTERP_END
    q = rl.slerp(rl.axis_angle_to_quat(A1, np.radians(t1)), rl.axis_angle_to_quat(A2, np.radians(t2)), nb05.INTERP_K)
    axis, angle = rl.quat_to_axis_angle(q)
    fb = nb05.check_interp_point((axis, np.degrees(angle)))
    assert not fb and "slerp" in fb.message


def test_interp_point_linearly_interpolated_axis_is_named():
    fb = nb05.check_interp_point(([0, 0.75, 0.25], 55.0))
    assert not fb and "linearly" in fb.message


def test_interp_point_wrong_angle_is_named():
    Ak, _ = nb05.solution_interp_point()
    fb = nb05.check_interp_point((Ak, 70.0))
    assert not fb and "theta_k" in fb.message and "55 deg" in fb.message


def test_antiparallel_solution_and_its_wrap_pass():
    assert nb05.check_antiparallel(nb05.solution_antiparallel())
    assert nb05.check_antiparallel(300.0)
    R = rl.axis_angle_to_matrix([0, 0, 1], np.radians(nb05.solution_antiparallel()))
    np.testing.assert_allclose(R, rl.axis_angle_to_matrix([0, 0, -1], np.radians(60)), atol=1e-12)


def test_antiparallel_typical_mistakes_are_named():
    fb = nb05.check_antiparallel(60)
    assert not fb and "reverses the direction" in fb.message
    fb = nb05.check_antiparallel(-np.pi / 3)
    assert not fb and "degrees" in fb.message
    assert "one angle" in nb05.check_antiparallel("minus sixty").message


def test_angles_in_radians_are_named():
    axis, angle = nb05.solution_composition()
    fb = nb05.check_composition((axis, np.radians(angle)))
    assert not fb and "radians" in fb.message
    Ak, thk = nb05.solution_interp_point()
    fb = nb05.check_interp_point((Ak, np.radians(thk)))
    assert not fb and "radians" in fb.message
