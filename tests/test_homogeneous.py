"""Homogeneous coordinates beyond the contract: the order of composite transformations, the lecture's
articulated product applied step by step, projective w, the argument checks the contract's tables do not have.
The lecture's 4x4 matrices, rotate-then-translate and the broadcasting are in test_public_api.py.
"""

import numpy as np
import pytest

import rotlib

transform_points = rotlib.transform_points


def test_order_of_composite_transformations_matters():
    T, R = rotlib.translation([2.0, 0, 0]), rotlib.homogeneous(rotlib.rot_z(np.pi / 2))
    p = [1.0, 0, 0]
    np.testing.assert_allclose(transform_points(T @ R, p), [2, 1, 0], atol=1e-15)  # rotate, then translate
    np.testing.assert_allclose(transform_points(R @ T, p), [0, 3, 0], atol=1e-15)  # translate, then rotate


def test_lectures_articulated_chain_product_matches_step_by_step_application():
    rng = np.random.default_rng(0)
    x = np.array([0.3, 0.2, -0.1])
    h0, h1 = 1.0, 0.7
    th = rng.uniform(-1, 1, 5)
    factors = [
        rotlib.translation([0.5, 0.0, 0.2]),
        rotlib.homogeneous(rotlib.rot_z(th[0])),
        rotlib.homogeneous(rotlib.rot_y(th[1])),
        rotlib.homogeneous(rotlib.rot_x(th[2])),
        rotlib.translation([0, h0, 0]),
        rotlib.homogeneous(rotlib.rot_z(th[3])),
        rotlib.translation([0, h1, 0]),
        rotlib.homogeneous(rotlib.rot_x(th[4])),
    ]
    M = np.linalg.multi_dot(factors)
    p = x.copy()
    for F in reversed(factors):  # the rightmost factor acts first
        p = transform_points(F, p)
    np.testing.assert_allclose(transform_points(M, x), p, atol=1e-14)
    np.testing.assert_allclose(M[3], [0, 0, 0, 1])


def test_transform_points_divides_by_w_for_projective_transforms():
    P = np.eye(4)
    P[3] = [0, 0, 1, 0]  # w = z: a pinhole projection
    np.testing.assert_allclose(transform_points(P, [2.0, 4.0, 2.0]), [1, 2, 1])
    with pytest.raises(ValueError, match="w = 0"):
        transform_points(P, [1.0, 1.0, 0.0])


def test_bad_input():
    # (translation's and homogeneous' t, homogeneous' R and transform_points' p: the tables in
    # test_public_api.py)
    with pytest.raises(ValueError, match=r"scale factors s with shape \(\.\.\., 3\), got \(2,\)"):
        rotlib.scaling([1, 2])
    with pytest.raises(ValueError, match="finite scale factors for s"):
        rotlib.scaling(np.inf)
    with pytest.raises(
        ValueError, match=r"homogeneous transform T with shape \(\.\.\., 4, 4\), got \(3, 3\)"
    ):
        transform_points(np.eye(3), [1, 2, 3])
