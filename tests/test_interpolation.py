"""Interpolation schemes: slerp's constant angular velocity, the lecture's failing examples, one uniform entry point."""

import warnings

import doctest

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation, Slerp

from helpers import assert_is_rotation, assert_quat_close, assert_rot_close, scipy_quats

import rotlib
from rotlib import (
    INTERPOLATION_METHODS,
    axis_angle_interp,
    euler_lerp,
    expmap_lerp,
    interpolate,
    matrix_lerp,
    nlerp,
    quat_lerp,
    slerp,
)

RNG = np.random.default_rng(7)


def _angle_between(qa, qb):
    """Rotation angle between quaternions, computed independently with scipy."""
    ra = Rotation.from_quat(np.asarray(qa), scalar_first=True)
    rb = Rotation.from_quat(np.asarray(qb), scalar_first=True)
    return (ra.inv() * rb).magnitude()


def test_interpolation_methods_tuple():
    assert INTERPOLATION_METHODS == ("matrix", "euler", "axis_angle", "quat_lerp", "nlerp", "slerp", "expmap")


def test_slerp_matches_scipy():
    q = scipy_quats(2, 11)
    t = np.linspace(0, 1, 21)
    ref = Slerp([0, 1], Rotation.from_quat(q, scalar_first=True))(t).as_quat(scalar_first=True)
    assert_quat_close(slerp(q[0], q[1], t), ref, atol=1e-14)


def test_nlerp_and_quat_lerp_have_uneven_angular_velocity():
    q0 = np.array([1.0, 0, 0, 0])
    q1 = rotlib.axis_angle_to_quat([0, 0, 1], 0.9 * np.pi)
    t = np.linspace(0, 1, 11)
    steps_n = _angle_between(nlerp(q0, q1, t)[:-1], nlerp(q0, q1, t)[1:])
    assert steps_n.max() / steps_n.min() > 1.3  # faster in the middle
    assert steps_n[5] > steps_n[0]
    q = quat_lerp(q0, q1, t)
    norms = np.linalg.norm(q, axis=-1)
    assert abs(norms[0] - 1) < 1e-15 and abs(norms[-1] - 1) < 1e-15
    np.testing.assert_allclose(norms[5], np.cos(0.9 * np.pi / 4), atol=1e-12)  # |q| = cos(theta/2) mid-way
    assert np.all(norms[1:-1] < 1)
    # same directions as nlerp, just not normalized
    assert_quat_close(q / norms[:, None], nlerp(q0, q1, t), atol=1e-15)


def test_slerp_endpoints_are_exact():
    q0, q1 = scipy_quats(2, 3)
    q1 = q1 if np.dot(q0, q1) >= 0 else -q1
    np.testing.assert_allclose(slerp(q0, q1, 0.0), q0, atol=1e-15)
    np.testing.assert_allclose(slerp(q0, q1, 1.0), q1, atol=1e-15)
    np.testing.assert_allclose(slerp(q0, q1, np.array([0.0, 1.0])), [q0, q1], atol=1e-15)


def test_slerp_takes_the_short_arc_for_antipodal_input():
    q0 = rotlib.axis_angle_to_quat([0, 1, 0], 0.3)
    q1 = -rotlib.axis_angle_to_quat([0, 1, 0], 0.8)  # same rotation as +, on the far hemisphere
    t = np.linspace(0, 1, 6)
    qs = slerp(q0, q1, t)
    np.testing.assert_allclose(_angle_between(np.broadcast_to(q0, qs.shape), qs), 0.5 * t, atol=1e-13)
    assert_quat_close(qs[-1], q1, atol=1e-15)
    assert np.all(qs @ q0 > 0)  # stays on q0's hemisphere
    # the long way round on request: a 2*pi - 0.5 turn
    long = slerp(q0, q1, t, shortest=False)
    np.testing.assert_allclose(np.sum(long[1:] * long[:-1], -1), np.cos((2 * np.pi - 0.5) / 2 / 5), atol=1e-13)
    assert_quat_close(long[-1], q1, atol=1e-14)


def test_slerp_of_q_and_minus_q_is_identity_short_and_full_turn_long():
    q = scipy_quats(1, 9)[0]
    qs = slerp(q, -q, np.linspace(0, 1, 5))
    assert_quat_close(qs, np.broadcast_to(q, qs.shape), atol=1e-15)
    full = slerp(q, -q, np.linspace(0, 1, 5), shortest=False)
    assert np.all(np.isfinite(full))
    np.testing.assert_allclose(np.linalg.norm(full, axis=-1), 1, atol=1e-15)
    np.testing.assert_allclose(full[-1], -q, atol=1e-15)
    np.testing.assert_allclose(np.sum(full[1:] * full[:-1], -1), np.cos(np.pi / 4), atol=1e-14)
    turn = rotlib.axis_angle_to_quat([1, 0, 0], 2 * np.pi * np.linspace(0, 1, 5))  # about the fixed x axis
    assert_quat_close(full, rotlib.quat_multiply(turn, q), atol=1e-14)
    assert_quat_close(slerp(q, -q, 0.25, shortest=False), full[1], atol=1e-15)  # single path agrees


@pytest.mark.parametrize("eps", [0.0, 1e-300, 1e-16, 1e-12, 1e-9, 1e-7, 1e-6, 1e-5])
def test_slerp_is_finite_and_exact_for_near_identical_endpoints(eps):
    q0 = rotlib.axis_angle_to_quat([0.3, -0.2, 0.9], 1.1)
    q1 = rotlib.quat_multiply(q0, rotlib.axis_angle_to_quat([1, 2, 3], eps))
    t = np.linspace(-0.5, 1.5, 9)
    for qs in (slerp(q0, q1, t), np.array([slerp(q0, q1, float(x)) for x in t])):
        assert np.all(np.isfinite(qs))
        np.testing.assert_allclose(np.linalg.norm(qs, axis=-1), 1, atol=2e-16 * 4)
        expected = rotlib.quat_multiply(q0, rotlib.axis_angle_to_quat([1, 2, 3], t * eps))
        np.testing.assert_allclose(qs, expected, atol=1e-15)


def test_slerp_extrapolates_outside_unit_interval():
    q0 = np.array([1.0, 0, 0, 0])
    q1 = rotlib.axis_angle_to_quat([1, 0, 0], 0.4)
    for t, angle in [(-0.5, -0.2), (1.5, 0.6), (2.0, 0.8)]:
        assert_quat_close(slerp(q0, q1, t), rotlib.axis_angle_to_quat([1, 0, 0], angle), atol=1e-15)


def test_slerp_normalizes_non_unit_input_and_is_unit():
    q0, q1 = scipy_quats(2, 4)
    np.testing.assert_allclose(slerp(3 * q0, 0.5 * q1, 0.37), slerp(q0, q1, 0.37), atol=1e-15)
    qs = slerp(scipy_quats(100, 1), scipy_quats(100, 2), RNG.uniform(-1, 2, 100))
    np.testing.assert_allclose(np.linalg.norm(qs, axis=-1), 1, atol=1e-15)


def test_t_broadcasting_rule():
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
    with pytest.raises(ValueError, match=r"t\[:, None\]"):
        slerp(qa, qb, t)
    for f in (nlerp, quat_lerp):
        assert f(qa, qb, t[:, None]).shape == (5, 3, 4)
    assert interpolate(qa, qb, t[:, None], method="nlerp").shape == (5, 3, 3, 3)


def test_matrix_lerp_of_lecture_example_collapses_to_diag_0_1_0():
    R0 = rotlib.rot_y(np.pi / 2)
    R1 = rotlib.rot_y(-np.pi / 2)
    assert_rot_close(R0, [[0, 0, 1], [0, 1, 0], [-1, 0, 0]], atol=1e-15)
    half = matrix_lerp(R0, R1, 0.5)
    assert_rot_close(half, np.diag([0.0, 1.0, 0.0]), atol=1e-15)
    assert abs(np.linalg.det(half)) < 1e-15
    assert_rot_close(interpolate(R0, R1, 0.5, method="matrix"), np.diag([0.0, 1.0, 0.0]), atol=1e-15)
    # slerp between the same matrices stays a rotation (through the identity)
    assert_rot_close(interpolate(R0, R1, 0.5, method="slerp"), np.eye(3), atol=1e-15)


def test_euler_lerp_interpolates_angles_and_checks_seq():
    e = euler_lerp([0.1, 0.2, 0.3], [1.1, -0.8, 0.3], np.array([0.0, 0.5, 1.0]), "ZYX")
    np.testing.assert_allclose(e, [[0.1, 0.2, 0.3], [0.6, -0.3, 0.3], [1.1, -0.8, 0.3]], atol=1e-15)
    with pytest.raises(ValueError, match="Euler sequence"):
        euler_lerp([0, 0, 0], [1, 1, 1], 0.5, "xYz")
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 3\)"):
        euler_lerp([0, 0], [1, 1, 1], 0.5)


def test_expmap_lerp():
    np.testing.assert_allclose(expmap_lerp([0, 0, 0], [0, 0, 2.0], np.array([0.25, 1.0])), [[0, 0, 0.5], [0, 0, 2.0]])


def _rotate_about(axis, angle, v):
    return rotlib.axis_angle_to_matrix(axis, angle) @ v


def test_axis_angle_interp_follows_the_lecture_formulas():
    A1 = np.array([1.0, 2.0, 0.5])
    A2 = np.array([-0.3, 0.4, 2.0])
    th1, th2 = 0.4, 2.5
    a1, a2 = A1 / np.linalg.norm(A1), A2 / np.linalg.norm(A2)
    B = np.cross(A1, A2)
    phi = np.arccos(A1 @ A2 / (np.linalg.norm(A1) * np.linalg.norm(A2)))
    for k in [0.0, 0.2, 0.5, 0.9, 1.0]:
        axis, angle = axis_angle_interp(A1, th1, A2, th2, k)
        np.testing.assert_allclose(angle, (1 - k) * th1 + k * th2, atol=1e-15)
        np.testing.assert_allclose(axis, _rotate_about(B, k * phi, a1), atol=1e-14)
    np.testing.assert_allclose(axis_angle_interp(A1, th1, A2, th2, 0.0)[0], a1, atol=1e-15)
    np.testing.assert_allclose(axis_angle_interp(A1, th1, A2, th2, 1.0)[0], a2, atol=1e-15)
    axes, angles = axis_angle_interp(A1, th1, A2, th2, np.linspace(0, 1, 7))
    assert axes.shape == (7, 3) and angles.shape == (7,)
    np.testing.assert_allclose(np.linalg.norm(axes, axis=-1), 1, atol=1e-15)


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


def test_axis_angle_interp_differs_from_slerp_in_between():
    # the lecture's scheme is not slerp: same end points, different middle
    A1, th1, A2, th2 = [1, 0, 0], 0.5, [0, 1, 0], 2.0
    axis, angle = axis_angle_interp(A1, th1, A2, th2, 0.5)
    q_mid = rotlib.axis_angle_to_quat(axis, angle)
    q_slerp = slerp(rotlib.axis_angle_to_quat(A1, th1), rotlib.axis_angle_to_quat(A2, th2), 0.5)
    assert _angle_between(q_mid, q_slerp) > 0.05
    R = interpolate(rotlib.axis_angle_to_matrix(A1, th1), rotlib.axis_angle_to_matrix(A2, th2), 0.5, method="axis_angle")
    assert_rot_close(R, rotlib.axis_angle_to_matrix(axis, angle), atol=1e-14)


@pytest.mark.parametrize("method", INTERPOLATION_METHODS)
def test_interpolate_every_method_hits_the_endpoints_and_has_the_documented_shape(method):
    R0 = Rotation.from_rotvec([0.3, -0.5, 0.2]).as_matrix()
    R1 = Rotation.from_rotvec([-0.4, 0.9, 0.6]).as_matrix()
    t = np.linspace(0, 1, 9)
    Rs = interpolate(R0, R1, t, method=method)
    assert Rs.shape == (9, 3, 3)
    assert_rot_close(Rs[0], R0, atol=1e-13)
    assert_rot_close(Rs[-1], R1, atol=1e-13)
    assert interpolate(R0, R1, 0.5, method=method).shape == (3, 3)
    # quaternions are accepted too, with the same result
    q0, q1 = rotlib.matrix_to_quat(R0), rotlib.matrix_to_quat(R1)
    assert_rot_close(interpolate(q0, q1, t, method=method), Rs, atol=1e-13)
    if method in ("euler", "axis_angle", "nlerp", "slerp", "expmap"):
        assert_is_rotation(Rs, atol=1e-12)


def test_interpolate_slerp_agrees_with_scipy_on_matrices():
    r = Rotation.random(2, random_state=21)
    t = np.linspace(0, 1, 13)
    ref = Slerp([0, 1], r)(t).as_matrix()
    assert_rot_close(interpolate(r[0].as_matrix(), r[1].as_matrix(), t), ref, atol=1e-14)


def test_interpolate_matrix_and_quat_lerp_are_not_rotations_in_between():
    R0, R1 = rotlib.rot_z(0.0), rotlib.rot_z(2.5)
    for method in ("matrix", "quat_lerp"):
        M = interpolate(R0, R1, 0.5, method=method)
        assert rotlib.orthonormality_error(M) > 0.1, method
    # quat_lerp's matrix is |q|^2 R: a uniform shrink by cos^2(theta/4)
    M = interpolate(R0, R1, 0.5, method="quat_lerp")
    assert_rot_close(M, np.cos(2.5 / 4) ** 2 * rotlib.rot_z(1.25), atol=1e-14)
    assert_rot_close(interpolate(R0, R1, 0.5, method="lerp"), M, atol=0)


def test_interpolate_euler_uses_the_sequence():
    R0 = euler = rotlib.euler_to_matrix([0.2, 0.3, 0.4], "ZYX")
    R1 = rotlib.euler_to_matrix([1.2, -0.5, 0.9], "ZYX")
    Rm = interpolate(R0, R1, 0.5, method="euler", seq="ZYX")
    assert_rot_close(Rm, rotlib.euler_to_matrix([0.7, -0.1, 0.65], "ZYX"), atol=1e-14)
    same = interpolate(R0, R1, 0.5, method="euler", seq="xyz")  # fixed xyz = moving ZYX reversed
    assert_rot_close(same, Rm, atol=1e-14)
    other = interpolate(R0, R1, 0.5, method="euler", seq="XYZ")
    assert np.abs(other - Rm).max() > 1e-3  # the in-between rotation depends on the sequence
    del euler


def test_interpolate_bad_input():
    with pytest.raises(ValueError, match="method"):
        interpolate(np.eye(3), np.eye(3), 0.5, method="squad")
    with pytest.raises(ValueError, match=r"\(\.\.\., 3, 3\) or a quaternion"):
        interpolate(np.eye(3), np.zeros(3), 0.5)
    with pytest.raises(ValueError, match="orthonormal"):
        interpolate(np.eye(3), 2 * np.eye(3), 0.5)
    with pytest.raises(ValueError, match="zero quaternion"):
        slerp([0, 0, 0, 0], [1, 0, 0, 0], 0.5)
    with pytest.raises(ValueError, match="finite"):
        slerp([1, 0, 0, 0], [1, 0, 0, 0], np.nan)
    with pytest.raises(ValueError, match="zero"):
        axis_angle_interp([0, 0, 0], 1.0, [1, 0, 0], 1.0, 0.5)
    with pytest.raises(ValueError, match="Euler sequence"):
        interpolate(np.eye(3), np.eye(3), 0.5, method="euler", seq="xxy")


@given(
    st.integers(0, 10**6),
    st.floats(0, 1, allow_nan=False),
    st.floats(0, 1, allow_nan=False),
)
@settings(max_examples=150, deadline=None)
def test_slerp_property_angle_is_linear_in_t(seed, t1, t2):
    q0, q1 = scipy_quats(2, seed)
    total = _angle_between(q0, q1)
    d = _angle_between(slerp(q0, q1, t1), slerp(q0, q1, t2))
    assert abs(d - abs(t1 - t2) * total) < 1e-10
    # symmetric: slerp(q0, q1, t) is slerp(q1, q0, 1 - t) as a rotation
    assert_quat_close(slerp(q0, q1, t1), slerp(q1, q0, 1 - t1), atol=1e-12)


def test_interpolate_euler_warns_at_gimbal_lock():
    R0 = rotlib.euler_to_matrix([0.3, np.pi / 2, 0.0], "xyz")
    with pytest.warns(rotlib.GimbalLockWarning):
        interpolate(R0, np.eye(3), 0.5, method="euler")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        interpolate(R0, np.eye(3), 0.5, method="slerp")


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
