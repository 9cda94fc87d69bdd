"""Euler / fixed angles: all 24 sequences against scipy, gimbal lock, Jacobian."""

import doctest
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from helpers import assert_quat_close, assert_rot_close

import rotlib
from rotlib import (
    EULER_SEQUENCES,
    GimbalLockWarning,
    euler_jacobian,
    euler_singular_values,
    euler_to_matrix,
    euler_to_quat,
    matrix_to_euler,
    quat_to_euler,
)

TAIT_BRYAN = [s for s in EULER_SEQUENCES if s[0].lower() != s[2].lower()]
PROPER = [s for s in EULER_SEQUENCES if s[0].lower() == s[2].lower()]
RNG = np.random.default_rng(20261214)


def _lock_angles(seq):
    return [0.0, np.pi] if seq in PROPER else [np.pi / 2, -np.pi / 2]


def _middle_in_range(seq, b):
    if seq in PROPER:
        return np.all((b >= 0) & (b <= np.pi))
    return np.all((b >= -np.pi / 2) & (b <= np.pi / 2))


def test_there_are_24_sequences():
    assert len(EULER_SEQUENCES) == 24 and len(set(EULER_SEQUENCES)) == 24
    assert len(TAIT_BRYAN) == 12 and len(PROPER) == 12


@pytest.mark.parametrize("seq", EULER_SEQUENCES)
def test_euler_to_matrix_matches_scipy(seq):
    angles = RNG.uniform(-np.pi, np.pi, (50, 3))
    ref = Rotation.from_euler(seq, angles).as_matrix()
    assert_rot_close(euler_to_matrix(angles, seq), ref, atol=1e-14)
    assert_rot_close(euler_to_matrix(angles.reshape(5, 10, 3), seq), ref.reshape(5, 10, 3, 3), atol=1e-14)


@pytest.mark.parametrize("seq", EULER_SEQUENCES)
def test_euler_to_quat_matches_scipy_and_is_canonical(seq):
    angles = RNG.uniform(-np.pi, np.pi, (50, 3))
    q = euler_to_quat(angles, seq)
    assert np.all(q[:, 0] >= 0)
    assert_quat_close(q, Rotation.from_euler(seq, angles).as_quat(scalar_first=True), atol=1e-14)
    assert_quat_close(euler_to_quat(angles[0], seq), q[0], atol=1e-15)


@pytest.mark.parametrize("seq", EULER_SEQUENCES)
def test_matrix_to_euler_matches_scipy_and_ranges(seq):
    R = Rotation.random(200, random_state=1).as_matrix()
    e = matrix_to_euler(R, seq)
    assert np.all((e[:, [0, 2]] > -np.pi) & (e[:, [0, 2]] <= np.pi))
    assert _middle_in_range(seq, e[:, 1])
    np.testing.assert_allclose(e, Rotation.from_matrix(R).as_euler(seq), atol=1e-12)
    assert_rot_close(euler_to_matrix(e, seq), R, atol=1e-14)
    np.testing.assert_allclose(quat_to_euler(Rotation.from_matrix(R).as_quat(scalar_first=True), seq), e, atol=1e-12)


def test_fixed_angles_equal_reversed_moving_axes():
    # Lecture: R_z(90) R_y(60) R_x(30) = E_x(30) E_y(60) E_z(90).
    d = np.deg2rad
    product = rotlib.rot_z(d(90)) @ rotlib.rot_y(d(60)) @ rotlib.rot_x(d(30))
    fixed = euler_to_matrix(d([30, 60, 90]), "xyz")  # about fixed x, then y, then z
    moving = euler_to_matrix(d([90, 60, 30]), "ZYX")  # about moving z, then y', then x''
    assert_rot_close(fixed, product, atol=1e-15)
    assert_rot_close(moving, product, atol=1e-15)
    assert_rot_close(fixed, Rotation.from_euler("xyz", [30, 60, 90], degrees=True).as_matrix(), atol=1e-15)
    # and in general: any sequence reversed with reversed angles, lower <-> upper case
    angles = RNG.uniform(-np.pi, np.pi, (20, 3))
    for seq in EULER_SEQUENCES:
        other = seq[::-1].swapcase()
        assert_rot_close(euler_to_matrix(angles, seq), euler_to_matrix(angles[:, ::-1], other), atol=1e-14)


def test_moving_axes_compose_left_to_right():
    a, b, c = 0.3, -0.7, 1.9
    assert_rot_close(euler_to_matrix([a, b, c], "XYZ"), rotlib.rot_x(a) @ rotlib.rot_y(b) @ rotlib.rot_z(c), atol=1e-15)
    assert_rot_close(euler_to_matrix([a, b, c], "zxz"), rotlib.rot_z(c) @ rotlib.rot_x(b) @ rotlib.rot_z(a), atol=1e-15)


@pytest.mark.parametrize("seq", EULER_SEQUENCES)
def test_gimbal_lock_reproduces_matrix_sets_third_angle_zero_and_warns_once(seq):
    for mid in _lock_angles(seq):
        angles = np.array([[0.4, mid, -1.3], [-2.0, mid, 0.5], [3.0, mid, 3.0]])
        R = euler_to_matrix(angles, seq)
        with pytest.warns(GimbalLockWarning) as record:
            e = matrix_to_euler(R, seq)
        assert len([w for w in record if issubclass(w.category, GimbalLockWarning)]) == 1
        assert np.all(e[:, 2] == 0.0)
        assert_rot_close(euler_to_matrix(e, seq), R, atol=1e-14)
        assert _middle_in_range(seq, e[:, 1])
        np.testing.assert_allclose(np.abs(e[:, 1]), abs(mid), atol=1e-12)
        # scipy makes the same choice (third angle 0) and so gets the same angles
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            ref = Rotation.from_matrix(R).as_euler(seq)
        np.testing.assert_allclose(np.cos(e - ref), 1.0, atol=1e-12)
        # single matrix and quaternion input warn too
        with pytest.warns(GimbalLockWarning):
            matrix_to_euler(R[0], seq)
        with pytest.warns(GimbalLockWarning):
            quat_to_euler(euler_to_quat(angles, seq), seq)


@pytest.mark.parametrize("seq", EULER_SEQUENCES)
@pytest.mark.parametrize("offset", [1e-7, -1e-7])
def test_near_gimbal_lock_is_exact_and_not_flagged(seq, offset):
    for mid in _lock_angles(seq):
        angles = np.array([0.4, mid + offset, -1.3])
        R = euler_to_matrix(angles, seq)
        with warnings.catch_warnings():
            warnings.simplefilter("error", GimbalLockWarning)
            e = matrix_to_euler(R, seq)
        assert_rot_close(euler_to_matrix(e, seq), R, atol=2e-15)
        assert _middle_in_range(seq, e[1])
        inside = (seq in PROPER and 0 < mid + offset < np.pi) or (seq in TAIT_BRYAN and abs(mid + offset) < np.pi / 2)
        if inside:
            # 1e-7 away from lock the angles are determined, to ~1e-16 / 1e-7
            np.testing.assert_allclose(e, angles, atol=1e-8)


def test_matrix_to_euler_reproduces_rotations_at_every_distance_from_lock():
    # a sweep of distances of the middle angle from lock, 1e-15 to 1e-3
    for seq in ["xyz", "ZYX", "zxz", "YXY"]:
        mid = _lock_angles(seq)[0]
        d = np.logspace(-15, -3, 60)
        angles = np.stack([RNG.uniform(-3, 3, d.size), mid - d, RNG.uniform(-3, 3, d.size)], axis=-1)
        R = euler_to_matrix(angles, seq)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", GimbalLockWarning)
            e = matrix_to_euler(R, seq)
        err = np.abs(euler_to_matrix(e, seq) - R).max(axis=(-2, -1))
        locked = d < rotlib.GIMBAL_LOCK_TOL
        # outside the lock tolerance the angles reproduce R to round-off, however close to lock;
        # inside it, setting the third angle to 0 costs at most the distance from lock
        assert np.all(err[~locked] < 5e-15), err[~locked].max()
        assert np.all(err[locked] < 5e-15 + 2 * d[locked]), (err[locked], d[locked])
        assert np.all(e[locked, 2] == 0) and np.all(e[~locked, 2] != 0)


@given(
    st.lists(st.floats(-4.0, 4.0, allow_nan=False), min_size=3, max_size=3),
    st.sampled_from(EULER_SEQUENCES),
)
@settings(max_examples=500, deadline=None)
def test_euler_round_trip_property(angles, seq):
    R = euler_to_matrix(angles, seq)
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always", GimbalLockWarning)
        e = matrix_to_euler(R, seq)
        e2 = quat_to_euler(euler_to_quat(angles, seq), seq)
    # within GIMBAL_LOCK_TOL of lock the third angle is zeroed, which costs up to ~that distance
    atol = 1e-13 + (2 * rotlib.GIMBAL_LOCK_TOL if record else 0.0)
    assert_rot_close(euler_to_matrix(e, seq), R, atol=atol)
    assert_rot_close(euler_to_matrix(e2, seq), R, atol=atol)
    assert_quat_close(rotlib.matrix_to_quat(R), euler_to_quat(angles, seq), atol=1e-13)
    assert -np.pi < e[0] <= np.pi and -np.pi < e[2] <= np.pi
    assert _middle_in_range(seq, e[1])


@pytest.mark.parametrize("seq", ["", "xy", "xyzx", "xxy", "xyy", "xYz", "Xyz", "abc", "xyw", 123, None])
def test_bad_sequences_raise_value_error(seq):
    with pytest.raises(ValueError, match="Euler sequence"):
        euler_to_matrix([0.1, 0.2, 0.3], seq)
    with pytest.raises(ValueError, match="Euler sequence"):
        matrix_to_euler(np.eye(3), seq)


def test_proper_euler_sequences_are_valid():
    for seq in ["xyx", "ZXZ", "yzy"]:
        assert euler_to_matrix([0.1, 0.2, 0.3], seq).shape == (3, 3)


def test_bad_shapes_and_values_raise_value_error():
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 3\)"):
        euler_to_matrix([0.1, 0.2], "xyz")
    with pytest.raises(ValueError, match="finite"):
        euler_to_matrix([0.1, np.nan, 0.3], "xyz")
    with pytest.raises(ValueError, match="det = \\+1"):
        matrix_to_euler(np.diag([1.0, 1.0, -1.0]), "xyz")
    with pytest.raises(ValueError, match="orthonormal"):
        matrix_to_euler(np.ones((3, 3)), "xyz")
    with pytest.raises(ValueError, match="zero quaternion"):
        quat_to_euler([0, 0, 0, 0], "xyz")
    with pytest.raises(ValueError, match="Euler angles"):
        euler_jacobian(np.zeros((4, 2)), "xyz")


def _numerical_world_omega(angles, rates, seq, h=1e-6):
    Rp = euler_to_matrix(angles + h * rates, seq)
    Rm = euler_to_matrix(angles - h * rates, seq)
    W = (Rp - Rm) / (2 * h) @ euler_to_matrix(angles, seq).T  # dR/dt R^T = [omega]_x
    assert np.abs(W + W.T).max() < 1e-8  # skew-symmetric
    return np.array([W[2, 1], W[0, 2], W[1, 0]])


@pytest.mark.parametrize("seq", EULER_SEQUENCES)
def test_euler_jacobian_matches_finite_differences_in_world_frame(seq):
    for _ in range(5):
        angles = RNG.uniform(-np.pi, np.pi, 3)
        J = euler_jacobian(angles, seq)
        for rates in np.eye(3).tolist() + [RNG.normal(size=3).tolist()]:
            rates = np.array(rates)
            np.testing.assert_allclose(J @ rates, _numerical_world_omega(angles, rates, seq), atol=1e-8)
    batch = RNG.uniform(-np.pi, np.pi, (4, 2, 3))
    Jb = euler_jacobian(batch, seq)
    assert Jb.shape == (4, 2, 3, 3)
    np.testing.assert_allclose(Jb[1, 1], euler_jacobian(batch[1, 1], seq), atol=1e-15)


@pytest.mark.parametrize("seq", EULER_SEQUENCES)
def test_smallest_singular_value_vanishes_at_gimbal_lock(seq):
    mid = _lock_angles(seq)[0]
    approach = np.linspace(0.5, 0.0, 11)  # distance of the middle angle from lock
    angles = np.stack([np.full(11, 0.7), mid - approach if seq in TAIT_BRYAN or mid == np.pi else mid + approach,
                       np.full(11, -0.4)], axis=-1)
    sv = euler_singular_values(angles, seq)
    assert sv.shape == (11, 3)
    assert np.all(np.diff(sv, axis=-1) <= 1e-15)  # sorted descending
    assert np.all(np.diff(sv[:, 2]) < 0)  # shrinks monotonically toward lock
    assert sv[-1, 2] < 1e-15
    assert sv[0, 2] > 0.1
    # |det J| = cos(b) (Tait-Bryan) or sin(b) (proper), the product of the singular values
    b = angles[:, 1]
    expected = np.abs(np.sin(b)) if seq in PROPER else np.abs(np.cos(b))
    np.testing.assert_allclose(np.prod(sv, axis=-1), expected, atol=1e-14)


def test_singular_values_away_from_lock_are_all_positive():
    sv = euler_singular_values([0.1, 0.2, 0.3], "xyz")
    assert sv.shape == (3,) and sv[2] > 0.5


def test_docstring_examples_run():
    result = doctest.testmod(rotlib.euler)
    assert result.attempted > 0 and result.failed == 0


