"""Statistics beyond the contract: angular velocity's batches and per-interval steps, its and quat_mean's
argument checks, the distance's left invariance, the doctests. The public promises (the distance against
scipy, sign invariance and accuracy, angular velocity in both frames, uniform random rotations, the mean
against scipy) are in test_public_api.py.
"""

import math

import doctest

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from helpers import scipy_quats

import rotlib
from rotlib import angular_distance, angular_velocity, quat_mean, random_quat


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
    assert (
        abs(
            angular_distance(rotlib.quat_multiply(p, q), rotlib.quat_multiply(p, rotlib.quat_multiply(q, r)))
            - expected
        )
        < 1e-12
    )


def test_docstring_examples_run():
    import rotlib.statistics

    result = doctest.testmod(rotlib.statistics)
    assert result.attempted > 0 and result.failed == 0


def test_random_quat_rejects_a_shape_that_is_not_integer_sizes_with_a_value_error():
    for bad in ("a", (2.7,), [1, "b"], 2.0):
        with pytest.raises(ValueError, match=r"Expected shape to be an int or a tuple of ints"):
            random_quat(bad, rng=0)
    with pytest.raises(ValueError, match=r"Expected non-negative sizes in shape, got \(-1,\)"):
        random_quat(-1, rng=0)
