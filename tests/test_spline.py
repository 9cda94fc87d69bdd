"""Squad splines: through the keys, C1 at interior keys, slerp for two keys."""

import doctest

import numpy as np
import pytest

from helpers import assert_quat_close

import rotlib
from rotlib import (
    angular_distance,
    angular_velocity,
    make_sign_consistent,
    quat_spline,
    random_quat,
    slerp,
    squad,
    squad_control_points,
    squad_segment,
)


def _keys(k=6, seed=4):
    # keyframes a moderate step apart, as in an animation
    rng = np.random.default_rng(seed)
    steps = rotlib.expmap_to_quat(rng.normal(scale=0.8, size=(k, 3)))
    keys = [steps[0]]
    for s in steps[1:]:
        keys.append(rotlib.quat_multiply(s, keys[-1]))
    return np.array(keys)


def test_spline_passes_through_the_keyframes():
    keys = _keys()
    q = quat_spline(keys, np.arange(len(keys), dtype=float))
    assert_quat_close(q, keys, atol=1e-14)
    times = np.array([0.0, 0.5, 2.0, 2.2, 4.0, 7.5])
    assert_quat_close(quat_spline(keys, times, times), keys, atol=1e-14)


def test_spline_is_unit_and_continuous():
    keys = _keys()
    t = np.linspace(0, len(keys) - 1, 2001)
    q = quat_spline(keys, t)
    assert q.shape == (2001, 4)
    np.testing.assert_allclose(np.linalg.norm(q, axis=-1), 1, atol=1e-14)
    # no sign jumps: consecutive samples stay on the same hemisphere and close
    assert np.all(np.sum(q[1:] * q[:-1], axis=-1) > 0.99)


def _one_sided_velocities(keys, i, h, times=None):
    if times is None:
        tt = np.array([i - h, i, i + h], dtype=float)
        q = quat_spline(keys, tt)
    else:
        t0 = times[i]
        tt = np.array([t0 - h, t0, t0 + h])
        q = quat_spline(keys, times, tt)
    w = angular_velocity(q, h)
    return w[0], w[1]


def test_angular_velocity_is_continuous_at_interior_keys():
    keys = _keys()
    for i in range(1, len(keys) - 1):
        jumps = []
        for h in (1e-3, 1e-4):
            left, right = _one_sided_velocities(keys, i, h)
            jumps.append(np.linalg.norm(left - right))
        # the one-sided difference quotients converge to the same value: the jump shrinks with h
        assert jumps[1] < 2e-3 * max(1.0, np.linalg.norm(left)), (i, jumps)
        assert jumps[1] < 0.2 * jumps[0] + 1e-9, (i, jumps)


def test_piecewise_slerp_is_not_c1_but_squad_is():
    # the same check detects the corner of a piecewise-slerp path (so it can fail)
    keys = _keys()
    h = 1e-4
    q = np.concatenate([slerp(keys[1], keys[2], np.array([1 - h, 1.0])), slerp(keys[2], keys[3], np.array([h]))])
    w = angular_velocity(q, h)
    assert np.linalg.norm(w[0] - w[1]) > 0.1
    left, right = _one_sided_velocities(keys, 2, h)
    assert np.linalg.norm(left - right) < 1e-2


def test_two_keys_reduce_to_slerp():
    q0, q1 = random_quat(2, rng=11)
    t = np.linspace(0, 1, 17)
    assert_quat_close(quat_spline(np.stack([q0, q1]), t), slerp(q0, q1, t), atol=1e-14)
    assert_quat_close(squad(np.stack([q0, q1]), t), slerp(q0, q1, t), atol=1e-14)
    # with times too
    assert_quat_close(quat_spline(np.stack([q0, q1]), [2.0, 4.0], 2 + 2 * t), slerp(q0, q1, t), atol=1e-14)


def test_control_points_follow_shoemakes_formula():
    keys = make_sign_consistent(_keys(4))
    s = squad_control_points(keys)
    np.testing.assert_allclose(s[0], keys[0])
    np.testing.assert_allclose(s[-1], keys[-1])
    inv = lambda q: q * np.array([1, -1, -1, -1])  # noqa: E731
    log = lambda q: rotlib.quat_to_expmap(q) / 2  # pure-quaternion vector part of log  # noqa: E731
    exp = lambda u: rotlib.expmap_to_quat(2 * u)  # noqa: E731
    for i in (1, 2):
        expected = rotlib.quat_multiply(
            keys[i],
            exp(-(log(rotlib.quat_multiply(inv(keys[i]), keys[i + 1])) + log(rotlib.quat_multiply(inv(keys[i]), keys[i - 1]))) / 4),
        )
        assert_quat_close(s[i], expected, atol=1e-14)


def test_sign_flipped_keyframes_give_the_same_rotations():
    keys = _keys()
    flipped = keys * np.array([1, -1, -1, 1, -1, 1])[:, None]
    consistent = make_sign_consistent(flipped)
    assert np.all(np.sum(consistent[1:] * consistent[:-1], axis=-1) >= 0)
    t = np.linspace(0, 5, 101)
    np.testing.assert_allclose(angular_distance(quat_spline(flipped, t), quat_spline(keys, t)), 0, atol=1e-7)


def test_squad_segment_endpoints_and_spline_clamps_t():
    keys = _keys(3)
    s = squad_control_points(keys)
    assert_quat_close(squad_segment(keys[0], keys[1], s[0], s[1], 0.0), keys[0], atol=1e-15)
    assert_quat_close(squad_segment(keys[0], keys[1], s[0], s[1], 1.0), keys[1], atol=1e-15)
    q = quat_spline(keys, np.array([-1.0, 3.5]))
    assert_quat_close(q, keys[[0, 2]], atol=1e-15)
    assert quat_spline(keys, 0.7).shape == (4,)
    assert quat_spline(keys, np.zeros((2, 3))).shape == (2, 3, 4)


def test_spline_bad_input():
    keys = _keys(3)
    with pytest.raises(ValueError, match=r"\(K, 4\) and K >= 2"):
        quat_spline(keys[:1], 0.0)
    with pytest.raises(ValueError, match="strictly increasing"):
        quat_spline(keys, [0.0, 2.0, 1.0], 0.5)
    with pytest.raises(ValueError, match=r"one per keyframe"):
        quat_spline(keys, [0.0, 1.0], 0.5)
    with pytest.raises(ValueError, match="zero quaternion"):
        quat_spline(np.zeros((3, 4)), 0.5)
    with pytest.raises(ValueError, match="finite"):
        quat_spline(keys, np.nan)


def test_docstring_examples_run():
    import rotlib.spline

    result = doctest.testmod(rotlib.spline)
    assert result.attempted > 0 and result.failed == 0


def test_angular_velocity_is_continuous_at_keys_with_unequal_times():
    keys = _keys()
    times = np.array([0.0, 0.5, 2.0, 2.2, 4.0, 7.5])
    for i in range(1, len(keys) - 1):
        jumps = [np.linalg.norm(np.subtract(*_one_sided_velocities(keys, i, h, times))) for h in (1e-3, 1e-4)]
        assert jumps[1] < 0.2 * jumps[0] + 1e-9, (i, jumps)
        assert jumps[1] < 2e-2, (i, jumps)
    # Shoemake's unweighted points with these times would leave a jump (the check can fail)
    keys = make_sign_consistent(keys)
    s = squad_control_points(keys)
    h = 1e-5
    i = 3
    left = squad_segment(keys[i - 1], keys[i], s[i - 1], s[i], np.array([1 - h / 0.2, 1.0]))
    right = squad_segment(keys[i], keys[i + 1], s[i], s[i + 1], np.array([0.0, h / 1.8]))
    wl, wr = angular_velocity(left, h)[0], angular_velocity(right, h)[0]
    assert np.linalg.norm(wl - wr) > 0.1


def test_weighted_control_points_equal_shoemakes_for_equal_intervals():
    keys = _keys()
    assert_quat_close(squad_control_points(keys, 3.0 + 0.5 * np.arange(6)), squad_control_points(keys), atol=1e-15)


