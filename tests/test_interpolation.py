"""Interpolation beyond the contract: extrapolation, the t broadcasting rule, the lecture's axis-angle scheme
at parallel axes, mixed batches and the doctests. The public promises (slerp's short arc, end points, constant
angular velocity, the lecture's failing examples, one uniform entry point) are in test_public_api.py.
"""

import doctest

import numpy as np
from scipy.spatial.transform import Rotation

from helpers import assert_quat_close, scipy_quats

import rotlib
from rotlib import INTERPOLATION_METHODS, axis_angle_interp, interpolate, nlerp, quat_lerp, slerp


def _angle_between(qa, qb):
    """Rotation angle between quaternions, computed independently with scipy."""
    ra = Rotation.from_quat(np.asarray(qa), scalar_first=True)
    rb = Rotation.from_quat(np.asarray(qb), scalar_first=True)
    return (ra.inv() * rb).magnitude()


def test_interpolation_methods_tuple():
    assert INTERPOLATION_METHODS == ("matrix", "euler", "axis_angle", "quat_lerp", "nlerp", "slerp", "expmap")


def test_slerp_extrapolates_outside_unit_interval():
    q0 = np.array([1.0, 0, 0, 0])
    q1 = rotlib.axis_angle_to_quat([1, 0, 0], 0.4)
    for t, angle in [(-0.5, -0.2), (1.5, 0.6), (2.0, 0.8)]:
        assert_quat_close(slerp(q0, q1, t), rotlib.axis_angle_to_quat([1, 0, 0], angle), atol=1e-15)


def test_t_broadcasting_rule():
    # (a t that broadcasts against neither is refused, with the t[:, None] hint: test_public_api's MISMATCHED)
    qa, qb = scipy_quats(3, 1), scipy_quats(3, 2)
    t = np.linspace(0, 1, 5)
    assert slerp(qa[0], qb[0], t).shape == (5, 4)  # one pair, many t
    assert slerp(qa, qb, 0.5).shape == (3, 4)  # many pairs, one t
    per_pair = slerp(qa, qb, t[:3])  # elementwise
    assert per_pair.shape == (3, 4)
    assert_quat_close(per_pair[2], slerp(qa[2], qb[2], t[2]), atol=1e-15)
    outer = slerp(qa, qb, t[:, None])  # every t against every pair
    assert outer.shape == (5, 3, 4)
    assert_quat_close(outer[4, 1], slerp(qa[1], qb[1], 1.0), atol=1e-15)
    for f in (nlerp, quat_lerp):
        assert f(qa, qb, t[:, None]).shape == (5, 3, 4)
    assert interpolate(qa, qb, t[:, None], method="nlerp").shape == (5, 3, 3, 3)


def test_axis_angle_interp_handles_parallel_and_antiparallel_axes():
    axis, angle = axis_angle_interp([0, 0, 2], 0.1, [0, 0, 1], 0.7, np.array([0, 0.5, 1]))
    np.testing.assert_allclose(axis, [[0, 0, 1]] * 3, atol=1e-15)
    np.testing.assert_allclose(angle, [0.1, 0.4, 0.7], atol=1e-15)
    axis, angle = axis_angle_interp([0, 0, 1], 0.1, [0, 0, -1], 0.7, np.linspace(0, 1, 5))
    assert np.all(np.isfinite(axis))
    np.testing.assert_allclose(np.linalg.norm(axis, axis=-1), 1, atol=1e-15)
    np.testing.assert_allclose(axis[0], [0, 0, 1], atol=1e-15)
    np.testing.assert_allclose(axis[-1], [0, 0, -1], atol=1e-15)
    np.testing.assert_allclose(axis[2] @ [0, 0, 1], 0, atol=1e-15)  # through a perpendicular axis
    # nearly parallel: continuous with the exact case
    axis, _ = axis_angle_interp([0, 0, 1], 0.1, [1e-13, 0, 1], 0.7, 0.5)
    np.testing.assert_allclose(axis, [0.5e-13, 0, 1], atol=1e-15)


def test_docstring_examples_run():
    import rotlib.interpolation

    result = doctest.testmod(rotlib.interpolation)
    assert result.attempted > 0 and result.failed == 0


def test_slerp_batch_mixing_equal_tiny_antipodal_and_generic_pairs():
    q = rotlib.random_quat(4, rng=1)
    q1 = q.copy()
    q1[1] = rotlib.quat_multiply(q[1], rotlib.axis_angle_to_quat([1, 0, 0], 1e-9))
    q1[2] = -q[2]
    q1[3] = rotlib.random_quat(rng=5)
    t = np.array([0.3, 0.7, 0.5, 0.9])
    out = slerp(q, q1, t)
    np.testing.assert_allclose(np.linalg.norm(out, axis=-1), 1, atol=1e-15)
    for i in range(4):
        assert_quat_close(out[i], slerp(q[i], q1[i], float(t[i])), atol=1e-15)
    assert_quat_close(out[0], q[0], atol=1e-15)
    assert_quat_close(out[2], q[2], atol=1e-15)
    assert abs(_angle_between(q[1], out[1]) - 0.7e-9) < 1e-15
