"""Axis-angle <-> matrix / quaternion: Rodrigues, the [0, pi] angle range, the identity and 180 deg turns."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.spatial.transform import Rotation

import rotlib
from helpers import assert_rot_close, unit

SETTINGS = settings(deadline=None, max_examples=60)
axes = arrays(float, 3, elements=st.floats(-1.0, 1.0, allow_nan=False)).filter(
    lambda a: np.linalg.norm(a) > 0.1
)
angles = st.floats(-10.0, 10.0, allow_nan=False)


def test_coordinate_axes_give_the_lectures_elementary_rotations():
    for axis, rot in (([1, 0, 0], rotlib.rot_x), ([0, 1, 0], rotlib.rot_y), ([0, 0, 1], rotlib.rot_z)):
        for t in (0.3, -2.0, np.pi):
            assert_rot_close(rotlib.axis_angle_to_matrix(axis, t), rot(t), atol=1e-15)


@SETTINGS
@given(axes, st.floats(1e-6, np.pi - 1e-6))
def test_matrix_to_axis_angle_inverts_axis_angle_to_matrix(axis, angle):
    R = rotlib.axis_angle_to_matrix(axis, angle)
    a, t = rotlib.matrix_to_axis_angle(R)
    assert t == pytest.approx(angle, abs=1e-12)
    np.testing.assert_allclose(a, unit(axis), atol=1e-9)
    a2, t2 = rotlib.quat_to_axis_angle(rotlib.axis_angle_to_quat(axis, angle))
    assert t2 == pytest.approx(angle, abs=1e-14)
    np.testing.assert_allclose(a2, unit(axis), atol=1e-12)


def test_angles_beyond_pi_flip_the_axis():
    a, t = rotlib.quat_to_axis_angle(rotlib.axis_angle_to_quat([0, 0, 1], 1.5 * np.pi))
    np.testing.assert_allclose(a, [0, 0, -1], atol=1e-15)
    assert t == pytest.approx(0.5 * np.pi)
    a, t = rotlib.matrix_to_axis_angle(rotlib.axis_angle_to_matrix([0, 1, 0], -0.7))
    np.testing.assert_allclose(a, [0, -1, 0], atol=1e-15)
    assert t == pytest.approx(0.7)


def test_identity_has_angle_zero_and_the_default_axis():
    a, t = rotlib.matrix_to_axis_angle(np.eye(3))
    assert t == 0.0
    np.testing.assert_array_equal(a, [1.0, 0.0, 0.0])
    a, t = rotlib.quat_to_axis_angle([[1, 0, 0, 0], [-2, 0, 0, 0], [0, 0, 1, 0]])
    np.testing.assert_array_equal(t[:2], [0.0, 0.0])
    np.testing.assert_array_equal(a, [[1, 0, 0], [1, 0, 0], [0, 1, 0]])
    assert t[2] == np.pi


@pytest.mark.parametrize("angle", [1e-12, 1e-8, np.pi - 1e-9])
def test_near_zero_and_near_pi_angles_keep_their_accuracy(angle):
    axis = unit([0.2, -0.7, 0.4])
    R = Rotation.from_rotvec(axis * angle).as_matrix()
    a, t = rotlib.matrix_to_axis_angle(R)
    assert t == pytest.approx(angle, rel=1e-6, abs=1e-15)
    np.testing.assert_allclose(a, axis, atol=1e-6)
    a2, t2 = rotlib.quat_to_axis_angle(rotlib.axis_angle_to_quat(axis, angle))
    assert t2 == pytest.approx(angle, rel=1e-14)
    np.testing.assert_allclose(a2, axis, atol=1e-15)
