"""Squad splines beyond the contract: sign-flipped keys, segment end points and clamped t, the weighted
control points at equal intervals, the argument checks, the doctests. The public promises (through the keys,
unit, C1 at interior keys with equal and unequal times, slerp for two keys, Shoemake's control points) are in
test_public_api.py.
"""

import doctest

import numpy as np
import pytest

from helpers import assert_quat_close, keyframes

from rotlib import angular_distance, make_sign_consistent, quat_spline, squad_control_points, squad_segment


def test_sign_flipped_keyframes_give_the_same_rotations():
    keys = keyframes()
    flipped = keys * np.array([1, -1, -1, 1, -1, 1])[:, None]
    consistent = make_sign_consistent(flipped)
    assert np.all(np.sum(consistent[1:] * consistent[:-1], axis=-1) >= 0)
    t = np.linspace(0, 5, 101)
    np.testing.assert_allclose(angular_distance(quat_spline(flipped, t), quat_spline(keys, t)), 0, atol=1e-7)


def test_squad_segment_endpoints_and_spline_clamps_t():
    keys = keyframes(3)
    s = squad_control_points(keys)
    assert_quat_close(squad_segment(keys[0], keys[1], s[0], s[1], 0.0), keys[0], atol=1e-15)
    assert_quat_close(squad_segment(keys[0], keys[1], s[0], s[1], 1.0), keys[1], atol=1e-15)
    q = quat_spline(keys, np.array([-1.0, 3.5]))
    assert_quat_close(q, keys[[0, 2]], atol=1e-15)
    assert quat_spline(keys, 0.7).shape == (4,)
    assert quat_spline(keys, np.zeros((2, 3))).shape == (2, 3, 4)


def test_spline_bad_input():
    # (zero and non-finite keyframes: the bad-quaternion table in test_public_api.py)
    keys = keyframes(3)
    with pytest.raises(ValueError, match=r"\(K, 4\) and K >= 2"):
        quat_spline(keys[:1], 0.0)
    with pytest.raises(ValueError, match="strictly increasing"):
        quat_spline(keys, [0.0, 2.0, 1.0], 0.5)
    with pytest.raises(ValueError, match=r"one per keyframe"):
        quat_spline(keys, [0.0, 1.0], 0.5)
    with pytest.raises(ValueError, match="finite"):
        quat_spline(keys, np.nan)


def test_docstring_examples_run():
    import rotlib.spline

    result = doctest.testmod(rotlib.spline)
    assert result.attempted > 0 and result.failed == 0


def test_weighted_control_points_equal_shoemakes_for_equal_intervals():
    keys = keyframes()
    assert_quat_close(
        squad_control_points(keys, 3.0 + 0.5 * np.arange(6)), squad_control_points(keys), atol=1e-15
    )
