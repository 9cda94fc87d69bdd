"""Elementary rotation matrices and the orthonormality tools (the lecture's failing entry-wise lerp)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

import rotlib
from helpers import assert_is_rotation, assert_rot_close

SETTINGS = settings(deadline=None, max_examples=60)
angles = st.floats(-10.0, 10.0, allow_nan=False)


def test_right_handed_quarter_turns_cycle_the_axes():
    x, y, z = np.eye(3)
    np.testing.assert_allclose(rotlib.rot_x(np.pi / 2) @ y, z, atol=1e-15)
    np.testing.assert_allclose(rotlib.rot_y(np.pi / 2) @ z, x, atol=1e-15)
    np.testing.assert_allclose(rotlib.rot_z(np.pi / 2) @ x, y, atol=1e-15)


@SETTINGS
@given(angles)
def test_elementary_rotations_match_scipy(t):
    for f, ax in ((rotlib.rot_x, "x"), (rotlib.rot_y, "y"), (rotlib.rot_z, "z")):
        assert_rot_close(f(t), Rotation.from_euler(ax, t).as_matrix(), atol=1e-15)


def test_batched_angles_give_stacks_and_match_single_calls():
    t = np.linspace(-4, 4, 12).reshape(3, 4)
    for f in (rotlib.rot_x, rotlib.rot_y, rotlib.rot_z):
        R = f(t)
        assert R.shape == (3, 4, 3, 3)
        assert_is_rotation(R, atol=1e-15)
        assert_rot_close(R[2, 1], f(t[2, 1]), atol=0)
        assert_rot_close(f([0.5])[0], f(0.5), atol=0)
    assert rotlib.rot_x(np.float32(1)).shape == (3, 3)
    assert_rot_close(rotlib.rot_z(1), rotlib.rot_z(1.0), atol=0)
    assert_rot_close(rotlib.rot_z(np.array(1.0)), rotlib.rot_z(1.0), atol=0)


def test_fixed_angles_equal_euler_angles_in_reverse_order():
    # the lecture: R_z(90) R_y(60) R_x(30) = E_x(30) E_y(60) E_z(90)  (moving axes)
    a, b, c = np.radians([30, 60, 90])
    fixed = rotlib.rot_z(c) @ rotlib.rot_y(b) @ rotlib.rot_x(a)
    assert_rot_close(fixed, Rotation.from_euler("xyz", [a, b, c]).as_matrix(), atol=1e-15)
    assert_rot_close(fixed, Rotation.from_euler("ZYX", [c, b, a]).as_matrix(), atol=1e-15)


def test_orthonormality_error_of_the_lectures_halfway_matrix():
    R0, R1 = rotlib.rot_y(np.pi / 2), rotlib.rot_y(-np.pi / 2)
    half = 0.5 * (R0 + R1)
    assert_rot_close(half, np.diag([0.0, 1.0, 0.0]), atol=1e-16)
    assert float(rotlib.orthonormality_error(half)) == pytest.approx(1.0)
    assert float(rotlib.orthonormality_error(R0)) < 1e-15
    t = np.linspace(0, 1, 5)[:, None, None]
    err = rotlib.orthonormality_error((1 - t) * R0 + t * R1)
    assert err.shape == (5,)
    assert err[0] < 1e-15 and err[-1] < 1e-15 and err[2] == pytest.approx(1.0)
    assert float(rotlib.orthonormality_error(-np.eye(3))) == 0.0   # reflections are orthonormal too


def test_orthonormalize_returns_the_nearest_rotation():
    R = Rotation.from_rotvec([0.3, -1.2, 0.5]).as_matrix()
    noisy = R + 1e-3 * np.random.default_rng(0).normal(size=(3, 3))
    fixed = rotlib.orthonormalize(noisy)
    assert_is_rotation(fixed, atol=1e-14)
    assert np.abs(fixed - R).max() < 5e-3
    # no other rotation is closer (Frobenius) than the polar factor
    d_best = np.linalg.norm(fixed - noisy)
    for Q in Rotation.random(200, random_state=1).as_matrix():
        assert np.linalg.norm(Q - noisy) >= d_best - 1e-12
    assert_rot_close(rotlib.orthonormalize(R), R, atol=1e-14)
    assert_rot_close(rotlib.orthonormalize(np.diag([2.0, 0.5, 1.0])), np.eye(3), atol=1e-15)


def test_orthonormalize_never_returns_a_reflection_and_batches():
    M = np.stack([np.diag([1.0, 1.0, -1.0]), np.diag([0.0, 1.0, 0.0]), 3 * np.eye(3)])
    out = rotlib.orthonormalize(M)
    assert out.shape == (3, 3, 3)
    assert_is_rotation(out, atol=1e-14)
    np.testing.assert_allclose(out[1] @ [0, 1, 0], [0, 1, 0], atol=1e-15)   # keeps the one surviving direction


def test_bad_input():
    for f in (rotlib.rot_x, rotlib.rot_y, rotlib.rot_z):
        with pytest.raises(ValueError, match="finite angle for theta"):
            f(np.nan)
        with pytest.raises(ValueError, match="finite angle for theta"):
            f([0.0, np.inf])
        with pytest.raises(ValueError, match="numeric"):
            f("90")
    for f in (rotlib.orthonormality_error, rotlib.orthonormalize):
        with pytest.raises(ValueError, match=r"matrix M with shape \(\.\.\., 3, 3\), got \(2, 2\)"):
            f(np.eye(2))
        with pytest.raises(ValueError, match="finite matrix for M"):
            f(np.full((3, 3), np.nan))
