"""Angular distance, angular velocity, uniform random rotations and the mean, against scipy."""

import math

import doctest

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import stats
from scipy.spatial.transform import Rotation

from helpers import assert_quat_close, scipy_quats

import rotlib
from rotlib import angular_distance, angular_velocity, quat_mean, random_quat, slerp


def test_angular_distance_matches_scipy_and_is_sign_invariant():
    a, b = scipy_quats(500, 1), scipy_quats(500, 2)
    ref = (Rotation.from_quat(a, scalar_first=True).inv() * Rotation.from_quat(b, scalar_first=True)).magnitude()
    d = angular_distance(a, b)
    np.testing.assert_allclose(d, ref, atol=1e-12)
    np.testing.assert_allclose(angular_distance(a, -b), d, atol=1e-15)
    np.testing.assert_allclose(angular_distance(-a, b), d, atol=1e-15)
    np.testing.assert_allclose(angular_distance(b, a), d, atol=1e-15)  # symmetric
    assert np.all((d >= 0) & (d <= np.pi))


def test_angular_distance_is_accurate_near_zero_and_pi():
    q = rotlib.axis_angle_to_quat([0.2, 0.5, -1.0], 0.7)
    for eps in [1e-15, 1e-12, 1e-9, 1e-6]:
        r = rotlib.quat_multiply(q, rotlib.axis_angle_to_quat([1, -1, 2], eps))
        assert abs(angular_distance(q, r) - eps) < 1e-15 + 1e-9 * eps, eps
    assert angular_distance(q, q) == 0.0
    flip = rotlib.quat_multiply(q, rotlib.axis_angle_to_quat([0, 1, 0], np.pi))
    assert abs(angular_distance(q, flip) - np.pi) < 1e-15
    near = rotlib.quat_multiply(q, rotlib.axis_angle_to_quat([0, 1, 0], np.pi - 1e-9))
    assert abs(angular_distance(q, near) - (np.pi - 1e-9)) < 1e-14


def test_angular_distance_normalizes_and_rejects_bad_input():
    assert abs(angular_distance([2, 0, 0, 0], [0, 0, 0, 3]) - np.pi) < 1e-15
    with pytest.raises(ValueError, match="zero quaternion"):
        angular_distance([0, 0, 0, 0], [1, 0, 0, 0])
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 4\)"):
        angular_distance([1, 0, 0], [1, 0, 0, 0])


def test_angular_velocity_of_slerp_samples_is_constant_and_right_in_both_frames():
    q0, q1 = scipy_quats(2, 8)
    t = np.linspace(0, 1, 11)
    qs = slerp(q0, q1, t)
    dt = 0.05
    w = angular_velocity(qs, dt)  # world frame
    assert w.shape == (10, 3)
    r0, r1 = Rotation.from_quat(q0, scalar_first=True), Rotation.from_quat(q1, scalar_first=True)
    total_world = (r1 * r0.inv()).as_rotvec()  # q1 = exp(v) q0
    total_body = (r0.inv() * r1).as_rotvec()  # q1 = q0 exp(v)
    np.testing.assert_allclose(w, np.broadcast_to(total_world / (10 * dt), w.shape), atol=1e-12)
    wb = angular_velocity(qs, dt, frame="body")
    np.testing.assert_allclose(wb, np.broadcast_to(total_body / (10 * dt), wb.shape), atol=1e-12)
    # world = R body
    np.testing.assert_allclose(w[0], r0.apply(wb[0]), atol=1e-12)
    # sign flips of samples do not matter
    flipped = qs * np.where(np.arange(11) % 2 == 0, 1.0, -1.0)[:, None]
    np.testing.assert_allclose(angular_velocity(flipped, dt), w, atol=1e-12)


def test_angular_velocity_matches_euler_jacobian():
    # omega (world) = J(angles) d(angles)/dt for a slow Euler-angle motion
    seq = "ZYX"
    a0, rates = np.array([0.3, -0.4, 1.0]), np.array([0.2, -0.5, 0.7])
    h = 1e-6
    qs = rotlib.euler_to_quat(np.stack([a0 - h * rates, a0 + h * rates]), seq)
    w = angular_velocity(qs, 2 * h)[0]
    np.testing.assert_allclose(w, rotlib.euler_jacobian(a0, seq) @ rates, atol=1e-8)


def test_angular_velocity_batches_and_per_interval_dt():
    qs = random_quat((3, 5), rng=2)
    dt = np.array([0.1, 0.2, 0.3, 0.4])
    w = angular_velocity(qs, dt)
    assert w.shape == (3, 4, 3)
    np.testing.assert_allclose(w[1, 2], angular_velocity(qs[1, 2:4], 0.3)[0], atol=1e-14)


def test_angular_velocity_bad_input():
    with pytest.raises(ValueError, match="N >= 2"):
        angular_velocity([[1, 0, 0, 0]], 0.1)
    with pytest.raises(ValueError, match="dt > 0"):
        angular_velocity([[1, 0, 0, 0], [1, 0, 0, 0]], 0.0)
    with pytest.raises(ValueError, match="frame"):
        angular_velocity([[1, 0, 0, 0], [1, 0, 0, 0]], 0.1, frame="local")
    with pytest.raises(ValueError, match="broadcast"):
        angular_velocity(random_quat(5, rng=1), np.ones(3))


def test_random_quat_shapes_seeds_and_canonical():
    assert random_quat().shape == (4,)
    assert random_quat(7, rng=0).shape == (7, 4)
    q = random_quat((2, 3), rng=np.random.default_rng(5))
    assert q.shape == (2, 3, 4)
    np.testing.assert_allclose(np.linalg.norm(q, axis=-1), 1, atol=1e-15)
    assert np.all(q[..., 0] >= 0)
    np.testing.assert_array_equal(random_quat(4, rng=42), random_quat(4, rng=42))
    assert not np.array_equal(random_quat(4, rng=42), random_quat(4, rng=43))
    with pytest.raises(ValueError, match="rng"):
        random_quat(2, rng="seed")
    with pytest.raises(ValueError, match="shape"):
        random_quat(-1)


def test_random_quat_is_uniform_haar_angle_density():
    q = random_quat(200_000, rng=20261214)
    theta = 2 * np.arctan2(np.linalg.norm(q[:, 1:], axis=-1), q[:, 0])
    # CDF of the rotation angle under the Haar measure: (theta - sin theta) / pi
    result = stats.kstest(theta, lambda x: (x - np.sin(x)) / np.pi)
    assert result.pvalue > 0.01, result
    # E w = E cos(theta/2) = integral of cos(theta/2) (1 - cos theta) / pi = 4 / (3 pi)
    assert abs(np.mean(q[:, 0]) - 4 / (3 * np.pi)) < 3e-3
    # rotation axes are isotropic: rotated x axes have mean ~0 and second moment I/3
    x = rotlib.quat_rotate(q, [1.0, 0.0, 0.0])
    assert np.abs(x.mean(axis=0)).max() < 1e-2
    np.testing.assert_allclose(x.T @ x / len(x), np.eye(3) / 3, atol=5e-3)


def test_a_biased_sampler_fails_the_uniformity_check():
    # the check above can fail: uniform components in [-1, 1]^4, normalized, are not Haar-uniform
    rng = np.random.default_rng(1)
    g = rng.uniform(-1, 1, (200_000, 4))
    q = g / np.linalg.norm(g, axis=-1, keepdims=True)
    theta = 2 * np.arctan2(np.linalg.norm(q[:, 1:], axis=-1), np.abs(q[:, 0]))
    assert stats.kstest(theta, lambda x: (x - np.sin(x)) / np.pi).pvalue < 1e-6


def test_quat_mean_matches_scipy_and_is_sign_invariant():
    rng = np.random.default_rng(3)
    center = rotlib.axis_angle_to_quat([0.3, 1.0, -0.2], 1.2)
    noise = rotlib.expmap_to_quat(rng.normal(scale=0.3, size=(50, 3)))
    qs = rotlib.quat_multiply(center, noise)
    signs = np.where(rng.random(50) < 0.5, -1.0, 1.0)[:, None]
    m = quat_mean(qs * signs)
    assert m.shape == (4,) and m[0] >= 0
    assert_quat_close(m, Rotation.from_quat(qs, scalar_first=True).mean().as_quat(scalar_first=True), atol=1e-12)
    assert angular_distance(m, center) < 0.15
    w = rng.random(50)
    ref = Rotation.from_quat(qs, scalar_first=True).mean(weights=w).as_quat(scalar_first=True)
    assert_quat_close(quat_mean(qs * signs, weights=w), ref, atol=1e-12)


def test_quat_mean_of_two_is_slerp_midpoint_and_batches():
    q0, q1 = scipy_quats(2, 12)
    assert_quat_close(quat_mean(np.stack([q0, q1])), slerp(q0, q1, 0.5), atol=1e-12)
    qs = random_quat((4, 6), rng=9)
    m = quat_mean(qs)
    assert m.shape == (4, 4)
    assert_quat_close(m[2], quat_mean(qs[2]), atol=1e-14)
    # weights select: all weight on one quaternion returns it
    w = np.zeros(6)
    w[3] = 1.0
    assert_quat_close(quat_mean(qs[0], weights=w), qs[0, 3], atol=1e-14)


def test_quat_mean_bad_weights():
    qs = random_quat(3, rng=0)
    with pytest.raises(ValueError, match="non-negative"):
        quat_mean(qs, weights=[1, -1, 1])
    with pytest.raises(ValueError, match="positive sum"):
        quat_mean(qs, weights=[0, 0, 0])
    with pytest.raises(ValueError, match=r"one per quaternion"):
        quat_mean(qs, weights=[1, 1])
    with pytest.raises(ValueError, match=r"\(\.\.\., N, 4\)"):
        quat_mean([1, 0, 0, 0])


@given(st.integers(0, 10**6), st.floats(-3 * math.pi, 3 * math.pi, allow_nan=False))
@settings(max_examples=100, deadline=None)
def test_angular_distance_property_left_invariant(seed, angle):
    q, p = scipy_quats(2, seed)
    r = rotlib.axis_angle_to_quat([1, 2, 3], angle)
    expected = abs(math.remainder(angle, 2 * math.pi))
    assert abs(angular_distance(q, rotlib.quat_multiply(q, r)) - expected) < 1e-12
    # the distance is invariant under a common rotation on the left
    assert abs(angular_distance(rotlib.quat_multiply(p, q), rotlib.quat_multiply(p, rotlib.quat_multiply(q, r))) - expected) < 1e-12


def test_docstring_examples_run():
    import rotlib.statistics

    result = doctest.testmod(rotlib.statistics)
    assert result.attempted > 0 and result.failed == 0


