"""Euler / fixed angles beyond the contract (tests/test_public_api.py): moving axes left to right, next to
gimbal lock, round trips.
"""

import doctest
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from helpers import assert_quat_close, assert_rot_close

import rotlib
from rotlib import (
    EULER_SEQUENCES,
    GimbalLockWarning,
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


def test_moving_axes_compose_left_to_right():
    a, b, c = 0.3, -0.7, 1.9
    assert_rot_close(
        euler_to_matrix([a, b, c], "XYZ"), rotlib.rot_x(a) @ rotlib.rot_y(b) @ rotlib.rot_z(c), atol=1e-15
    )
    assert_rot_close(
        euler_to_matrix([a, b, c], "zxz"), rotlib.rot_z(c) @ rotlib.rot_x(b) @ rotlib.rot_z(a), atol=1e-15
    )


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
        inside = (seq in PROPER and 0 < mid + offset < np.pi) or (
            seq in TAIT_BRYAN and abs(mid + offset) < np.pi / 2
        )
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


def test_docstring_examples_run():
    result = doctest.testmod(rotlib.euler)
    assert result.attempted > 0 and result.failed == 0
