"""Tests for rotlib.constraints: swing-twist, the lecture's cone and twist formulas, limit checks, clamps."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from scipy.optimize import minimize
from scipy.spatial.transform import Rotation

from helpers import aa_quat, assert_quat_close, random_quats, rot_dist, unit
from helpers import swing_twist_quat as build
from rotlib import quat_multiply
from rotlib.constraints import (
    clamp_cone,
    clamp_swing_twist,
    clamp_twist,
    cone_angle,
    swing_twist,
    twist_angle,
    within_cone,
    within_twist,
)

PI = np.pi


# ----------------------------------------------------------------------------- helpers


def random_axes(rng, n):
    return unit(rng.normal(size=(n, 3)))


def scipy_quat(q):
    return Rotation.from_quat(np.asarray(q), scalar_first=True)


def test_distance_helper_agrees_with_scipy():
    rng = np.random.default_rng(0)
    q, r = random_quats(100, rng), random_quats(100, rng)
    np.testing.assert_allclose(rot_dist(q, r), (scipy_quat(q).inv() * scipy_quat(r)).magnitude(), atol=1e-12)


quat_st = (
    st.lists(st.floats(-1, 1), min_size=4, max_size=4).map(np.array).filter(lambda q: np.linalg.norm(q) > 0.1)
)
axis_st = (
    st.lists(st.floats(-1, 1), min_size=3, max_size=3).map(np.array).filter(lambda a: np.linalg.norm(a) > 0.1)
)
twist_range_st = st.tuples(st.floats(-PI, PI), st.floats(-PI, PI)).map(sorted)


# ----------------------------------------------------------------------------- swing-twist


def test_swing_twist_recovers_the_angles_it_was_built_from():
    rng = np.random.default_rng(4)
    n = 400
    a = random_axes(rng, n)
    theta = rng.uniform(0, PI * 0.999, n)
    beta = rng.uniform(0, 2 * PI, n)
    psi = rng.uniform(-PI * 0.999, PI * 0.999, n)
    q, s, t = build(a, theta, beta, psi)
    swing, twist = swing_twist(q, a)
    assert_quat_close(swing, s, atol=1e-9)
    assert_quat_close(twist, t, atol=1e-9)
    np.testing.assert_allclose(cone_angle(q, a), theta, atol=1e-9)
    np.testing.assert_allclose(twist_angle(q, a), psi, atol=1e-9)


def test_singular_180_degree_swing_gives_identity_twist():
    q = np.array([0.0, 0.0, 1.0, 0.0])  # 180° about y: the x axis flips to -x
    swing, twist = swing_twist(q, [1, 0, 0])
    np.testing.assert_array_equal(twist, [1, 0, 0, 0])
    np.testing.assert_array_equal(swing, q)
    assert cone_angle(q, [1, 0, 0]) == pytest.approx(PI)
    assert twist_angle(q, [1, 0, 0]) == 0.0
    # numerically-noisy 180° (w = cos(π/2) ≈ 6e-17) is treated the same
    qn = aa_quat([0, 0.6, 0.8], PI)
    swing, twist = swing_twist(qn, [1, 0, 0])
    np.testing.assert_array_equal(twist, [1, 0, 0, 0])
    assert_quat_close(quat_multiply(swing, twist), qn, atol=1e-15)


def test_near_singular_swing_still_reproduces_q():
    for eps in (1e-6, 1e-9, 1e-11):
        q, _, _ = build(np.array([0, 0, 1.0]), PI - eps, 0.7, 1.1)
        swing, twist = swing_twist(q, [0, 0, 1])
        np.testing.assert_allclose(quat_multiply(swing, twist), q, atol=1e-15)
        assert cone_angle(q, [0, 0, 1]) == pytest.approx(PI - eps, abs=1e-12)


def test_tiny_angles_are_resolved_to_full_relative_precision():
    for ang in (1e-6, 1e-10, 1e-14):
        q, _, _ = build(np.array([1.0, 0, 0]), ang, 0.3, 0.0)
        assert cone_angle(q, [1, 0, 0]) == pytest.approx(ang, rel=1e-9)
        q = aa_quat([1, 0, 0], ang)
        assert twist_angle(q, [1, 0, 0]) == pytest.approx(ang, rel=1e-9)


def test_identity_has_zero_swing_and_twist():
    swing, twist = swing_twist([1, 0, 0, 0], [0, 1, 0])
    np.testing.assert_array_equal(swing, [1, 0, 0, 0])
    np.testing.assert_array_equal(twist, [1, 0, 0, 0])


def test_non_unit_q_and_axis_are_normalized():
    q = np.array([2.0, 0.0, 0.0, 2.0])
    swing, twist = swing_twist(q, [0, 0, 5])
    np.testing.assert_allclose(twist, unit(q), atol=1e-15)
    assert cone_angle(q, [0, 0, 5]) == pytest.approx(0.0, abs=1e-15)
    assert twist_angle(q, [0, 0, 5]) == pytest.approx(PI / 2)


def test_functions_broadcast_q_against_axis_and_limits():
    rng = np.random.default_rng(9)
    q = random_quats(5, rng)[:, None, :]  # (5, 1, 4)
    a = random_axes(rng, 3)  # (3, 3)
    swing, twist = swing_twist(q, a)
    assert swing.shape == twist.shape == (5, 3, 4)
    assert cone_angle(q, a).shape == (5, 3)
    assert twist_angle(q, a).shape == (5, 3)
    for i in range(5):
        for j in range(3):
            s1, t1 = swing_twist(q[i, 0], a[j])
            np.testing.assert_allclose(swing[i, j], s1, atol=1e-15)
            np.testing.assert_allclose(twist[i, j], t1, atol=1e-15)
    limits = np.array([0.1, 1.0, 2.0])
    assert within_cone(q, a, limits).shape == (5, 3)
    assert clamp_cone(q, a, limits).shape == (5, 3, 4)
    assert clamp_swing_twist(q, a, limits, -limits, limits).shape == (5, 3, 4)


# ----------------------------------------------------------------------------- clamps
# (an allowed rotation is left as it is, the clamps are the nearest allowed rotation: test_public_api.py)


@settings(max_examples=200, deadline=None)
@given(quat_st, axis_st, st.floats(0, PI), twist_range_st)
# Found by hypothesis in CI: a 180° twist about y with a 1e-9 rad swing and a zero-width cone.
@example(q=np.array([0.0, 0.0, 1.0, 1e-9]), a=np.array([0.0, 1.0, 0.0]), m=0.0, rng_=[-PI, PI])
@example(q=np.array([0.0, 0.0, 1.0, 1e-9]), a=np.array([1.0, 0.0, 0.0]), m=0.0, rng_=[-0.2, 0.2])
@example(q=np.array([0.0, 0.0, 1.0, 1e-9]), a=np.array([0.0, 0.0, 1.0]), m=1e-8, rng_=[0.0, 0.0])
def test_clamped_rotation_is_within_the_limits(q, a, m, rng_):
    lo, hi = rng_
    r = clamp_swing_twist(q, a, m, lo, hi)
    assert within_cone(r, a, m) and within_twist(r, a, lo, hi) or _twist_is_undefined(r, a, m)
    assert within_cone(clamp_cone(q, a, m), a, m)
    r = clamp_twist(q, a, lo, hi)
    assert within_twist(r, a, lo, hi) or _twist_is_undefined(r, a, PI)


def _twist_is_undefined(r, a, m):
    # Only when the nearest allowed twist is exactly opposite (measure zero): the result is a 180° swing.
    return np.isclose(cone_angle(r, a), PI) and np.isclose(m, PI)


def test_clamp_is_locally_optimal_against_allowed_perturbations():
    """Small allowed perturbations of the clamped result are never nearer to q."""
    rng = np.random.default_rng(14)
    a = unit([1.0, 0.2, -0.1])
    m, lo, hi = 0.9, -0.3, 0.5
    for q in random_quats(80, rng):
        r = clamp_swing_twist(q, a, m, lo, hi)
        pert = quat_multiply(r, aa_quat(random_axes(rng, 3000), rng.uniform(0, 0.05, 3000)))
        ok = within_cone(pert, a, m, tol=0) & within_twist(pert, a, lo, hi, tol=0)
        assert ok.sum() > 100
        assert rot_dist(q, r) <= rot_dist(q, pert[ok]).min() + 1e-12


def test_clamp_matches_a_numerical_optimizer():
    """scipy.optimize over (swing angle, swing direction, twist) within the limits finds the same distance."""
    rng = np.random.default_rng(15)
    a = unit([0.0, 1.0, 0.0])
    m, lo, hi = 0.6, -0.8, 0.2
    for q in random_quats(12, rng):
        r = clamp_swing_twist(q, a, m, lo, hi)

        def f(x):
            return rot_dist(q, build(a, x[0], x[1], x[2])[0])

        best = min(
            minimize(f, x0, bounds=[(0, m), (-4 * PI, 4 * PI), (lo, hi)], method="L-BFGS-B").fun
            for x0 in [(m / 2, b, (lo + hi) / 2) for b in np.linspace(0, 2 * PI, 8, endpoint=False)]
        )
        assert rot_dist(q, r) <= best + 1e-7
        assert rot_dist(q, r) == pytest.approx(best, abs=1e-5)


def test_clamp_twist_goes_to_the_nearer_limit_across_pi():
    a = np.array([0, 0, 1.0])
    # twist 3.0 is 0.9 from 2.1 going down, but 1.28 from -1.0 going up through π: pick 2.1
    assert twist_angle(clamp_twist(aa_quat(a, 3.0), a, -1.0, 2.1), a) == pytest.approx(2.1)
    # twist -3.0 is 2*pi - 5.1 = 1.18 from 2.1 through π, and 2.0 from -1.0: pick 2.1
    assert twist_angle(clamp_twist(aa_quat(a, -3.0), a, -1.0, 2.1), a) == pytest.approx(2.1)


def test_clamps_treat_q_and_minus_q_as_the_same_rotation():
    rng = np.random.default_rng(16)
    q, a = random_quats(300, rng), random_axes(rng, 300)
    assert_quat_close(
        clamp_swing_twist(q, a, 0.5, -0.3, 0.3), clamp_swing_twist(-q, a, 0.5, -0.3, 0.3), atol=1e-12
    )
    assert_quat_close(clamp_twist(q, a, -0.3, 0.3), clamp_twist(-q, a, -0.3, 0.3), atol=1e-12)
    assert (np.sum(clamp_swing_twist(q, a, 0.5, -0.3, 0.3) * q, axis=-1) >= 0).all(), (
        "result on q's hemisphere"
    )
    assert (np.sum(clamp_swing_twist(-q, a, 0.5, -0.3, 0.3) * -q, axis=-1) >= 0).all(), (
        "result on q's hemisphere"
    )


def test_clamps_hold_tiny_cones_on_the_near_singular_family():
    """q = [ε, 0, 1, δ] (and permutations) about several axes: swings far below 1e-8 rad.

    cos(θ/2) rounds to 1 for θ < ~2e-8, so the clamps must compare swing angles, not cosines,
    or a tiny swing passes a zero-width cone unclamped.
    """
    tiny = [0.0, 1e-15, 1e-12, 1e-9, -1e-9, 1e-7]
    base = []
    for eps in tiny:
        for delta in tiny:
            base += [
                [eps, 0, 1, delta],
                [eps, 1, 0, delta],
                [delta, 0, 1, eps],
                [eps, delta, 1, 0],
                [1, eps, 0, delta],
            ]
    q = unit(np.array(base, dtype=float))
    axes = unit(
        np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, -1], [1, 1, 0], [1, 1, 1], [0.3, -0.2, 0.9]], float)
    )
    q, a = q[:, None, None, :], axes[None, :, None, :]
    for m in [0.0, 1e-12, 1e-9, 1e-8, 1e-6, 0.5, PI - 1e-9]:
        for lo, hi in [(-PI, PI), (-0.2, 0.2), (0.0, 0.0), (1.0, 2.0), (3.0, PI), (-PI, -3.0)]:
            r = clamp_swing_twist(q, a, m, lo, hi)
            assert np.isfinite(r).all()
            # the twist of a swing near 180° is ill-conditioned: rounding of ~1e-16 in q·a becomes
            # ~1e-16 / cos(m/2) rad of twist (documented in rotlib.constraints)
            twist_tol = max(1e-9, 1e-15 / np.cos(m / 2))
            assert (within_cone(r, a, m) & within_twist(r, a, lo, hi, tol=twist_tol)).all(), (m, lo, hi)
            assert within_cone(clamp_cone(q, a, m), a, m).all(), m
            # nearest: clamping never moves q farther than the swing excess plus the twist correction allows
            excess = np.maximum(cone_angle(q, a) - m, 0.0)
            assert (rot_dist(q, clamp_cone(q, a, m)) <= excess + 1e-12).all(), m


def test_clamp_of_the_singular_180_degree_swing_is_finite_and_allowed():
    q = np.array([0.0, 0.0, 1.0, 0.0])
    r = clamp_swing_twist(q, [1, 0, 0], 0.5, -0.2, 0.2)
    assert np.isfinite(r).all()
    assert within_cone(r, [1, 0, 0], 0.5) and within_twist(r, [1, 0, 0], -0.2, 0.2)
    assert rot_dist(q, r) == pytest.approx(PI - 0.5)


# ----------------------------------------------------------------------------- bad input
# (zero, non-finite and wrongly shaped q and axis: the tables in test_public_api.py)


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: within_cone([1, 0, 0, 0], [1, 0, 0], -0.1), r"max_angle in \[0, pi\]"),
        (lambda: clamp_cone([1, 0, 0, 0], [1, 0, 0], 4.0), r"max_angle in \[0, pi\]"),
        (lambda: within_twist([1, 0, 0, 0], [1, 0, 0], 0.5, -0.5), "min_angle <= max_angle"),
        (lambda: clamp_twist([1, 0, 0, 0], [1, 0, 0], -4.0, 0.0), r"in \[-pi, pi\]"),
        (lambda: clamp_swing_twist([1, 0, 0, 0], [1, 0, 0], 0.5, 0.3, 0.1), "twist_min <= twist_max"),
        (lambda: clamp_swing_twist([1, 0, 0, 0], [1, 0, 0], np.inf, 0.0, 0.1), "finite angle for max_swing"),
    ],
)
def test_bad_input_raises_value_error_naming_the_defect(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_clamps_broadcast_limit_arrays_that_extend_the_batch_like_within():
    x = [1, 0, 0]
    q = build(x, 1.2, 0.0, 0.8)[0]  # one rotation: swing 1.2, twist 0.8
    m = np.array([0.3, 0.6, 1.5])
    r = clamp_cone(q, x, m)
    assert r.shape == (3, 4)
    np.testing.assert_allclose(cone_angle(r, x), [0.3, 0.6, 1.2], atol=1e-9)
    assert within_cone(r, x, m).all()
    lo, hi = np.array([[-0.2], [-0.5]]), np.array([[0.2], [0.5]])  # (2, 1) against q (3, 4): (2, 3)
    qs = np.stack([q, q, q])
    r = clamp_twist(qs, x, lo, hi)
    assert r.shape == (2, 3, 4) and within_twist(r, x, lo, hi).all()
    np.testing.assert_allclose(twist_angle(r, x), np.broadcast_to([[0.2], [0.5]], (2, 3)), atol=1e-9)
    r = clamp_swing_twist(q, x, m[:, None], lo[:, 0], hi[:, 0])
    assert r.shape == (3, 2, 4)
    assert within_cone(r, x, m[:, None]).all() and within_twist(r, x, lo[:, 0], hi[:, 0]).all()
    for i in range(3):
        for j in range(2):
            assert_quat_close(r[i, j], clamp_swing_twist(q, x, m[i], lo[j, 0], hi[j, 0]), atol=1e-12)


def test_clamps_reject_limits_that_do_not_broadcast_with_a_value_error():
    x = [1, 0, 0]
    qs = np.stack([build(x, 1.2, 0.0, 0.8)[0]] * 3)
    with pytest.raises(
        ValueError, match=r"Expected batch shapes that broadcast.*q and axis \(3,\), max_angle \(2,\)"
    ):
        clamp_cone(qs, x, [0.1, 0.2])
    with pytest.raises(ValueError, match=r"Expected batch shapes that broadcast.*min_angle \(4,\)"):
        clamp_twist(qs, x, np.full(4, -0.1), 0.1)
    with pytest.raises(ValueError, match=r"Expected batch shapes that broadcast.*twist_max \(2, 2\)"):
        clamp_swing_twist(qs, x, 0.5, -0.1, np.full((2, 2), 0.1))
