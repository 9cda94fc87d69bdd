"""Homogeneous coordinates: translation, scaling, rotation as 4x4 matrices, and composite transformations."""

import numpy as np
import pytest

import rotlib
from helpers import assert_rot_close

transform_points = rotlib.transform_points


def test_translation_matrix_is_the_lectures():
    T = rotlib.translation([1.0, -2.0, 3.0])
    expected = np.array([[1, 0, 0, 1], [0, 1, 0, -2], [0, 0, 1, 3], [0, 0, 0, 1]], float)
    np.testing.assert_array_equal(T, expected)
    np.testing.assert_array_equal(T @ [4, 5, 6, 1], [5, 3, 9, 1])


def test_scaling_matrix_is_the_lectures_per_axis_or_uniform():
    np.testing.assert_array_equal(rotlib.scaling([2, 3, 4]), np.diag([2.0, 3, 4, 1]))
    np.testing.assert_array_equal(rotlib.scaling(2.5), np.diag([2.5, 2.5, 2.5, 1]))
    np.testing.assert_array_equal(rotlib.scaling([2, 3, 4]) @ [1, 1, 1, 1], [2, 3, 4, 1])
    S = rotlib.scaling(np.ones((5, 3)) * [[1], [2], [3], [4], [5]])
    assert S.shape == (5, 4, 4)
    np.testing.assert_array_equal(S[4], np.diag([5.0, 5, 5, 1]))


def test_rotation_in_homogeneous_form_is_the_lectures_4x4():
    t = 0.6
    c, s = np.cos(t), np.sin(t)
    H = rotlib.homogeneous(rotlib.rot_x(t))
    np.testing.assert_array_equal(H, [[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]])
    H = rotlib.homogeneous(rotlib.rot_z(t), [1, 2, 3])
    np.testing.assert_array_equal(H[:3, :3], rotlib.rot_z(t))
    np.testing.assert_array_equal(H[:, 3], [1, 2, 3, 1])
    np.testing.assert_array_equal(H[3, :3], [0, 0, 0])


def test_homogeneous_is_rotate_then_translate():
    R, t = rotlib.rot_z(np.pi / 2), np.array([1.0, 0, 0])
    H = rotlib.homogeneous(R, t)
    assert_rot_close(H, rotlib.translation(t) @ rotlib.homogeneous(R), atol=0)
    np.testing.assert_allclose(transform_points(H, [1, 0, 0]), [1, 1, 0], atol=1e-15)


def test_order_of_composite_transformations_matters():
    T, R = rotlib.translation([2.0, 0, 0]), rotlib.homogeneous(rotlib.rot_z(np.pi / 2))
    p = [1.0, 0, 0]
    np.testing.assert_allclose(transform_points(T @ R, p), [2, 1, 0], atol=1e-15)   # rotate, then translate
    np.testing.assert_allclose(transform_points(R @ T, p), [0, 3, 0], atol=1e-15)   # translate, then rotate


def test_lectures_articulated_chain_product_matches_step_by_step_application():
    rng = np.random.default_rng(0)
    x = np.array([0.3, 0.2, -0.1])
    h0, h1 = 1.0, 0.7
    th = rng.uniform(-1, 1, 5)
    factors = [rotlib.translation([0.5, 0.0, 0.2]), rotlib.homogeneous(rotlib.rot_z(th[0])),
               rotlib.homogeneous(rotlib.rot_y(th[1])), rotlib.homogeneous(rotlib.rot_x(th[2])),
               rotlib.translation([0, h0, 0]), rotlib.homogeneous(rotlib.rot_z(th[3])),
               rotlib.translation([0, h1, 0]), rotlib.homogeneous(rotlib.rot_x(th[4]))]
    M = np.linalg.multi_dot(factors)
    p = x.copy()
    for F in reversed(factors):      # the rightmost factor acts first
        p = transform_points(F, p)
    np.testing.assert_allclose(transform_points(M, x), p, atol=1e-14)
    np.testing.assert_allclose(M[3], [0, 0, 0, 1])


def test_batches_broadcast():
    R = rotlib.rot_y(np.linspace(0, 1, 4))
    t = np.arange(12.0).reshape(4, 3)
    H = rotlib.homogeneous(R, t)
    assert H.shape == (4, 4, 4)
    np.testing.assert_array_equal(H[2, :3, 3], t[2])
    assert rotlib.homogeneous(R, [1, 2, 3]).shape == (4, 4, 4)
    assert rotlib.homogeneous(rotlib.rot_x(0.1), t).shape == (4, 4, 4)
    assert rotlib.translation(t).shape == (4, 4, 4)
    pts = np.random.default_rng(1).normal(size=(6, 3))
    out = transform_points(H[:, None], pts)      # every transform applied to every point
    assert out.shape == (4, 6, 3)
    np.testing.assert_allclose(out[3, 5], R[3] @ pts[5] + t[3], atol=1e-14)
    np.testing.assert_allclose(transform_points(H[1], pts), pts @ R[1].T + t[1], atol=1e-14)


def test_transform_points_divides_by_w_for_projective_transforms():
    P = np.eye(4)
    P[3] = [0, 0, 1, 0]        # w = z: a pinhole projection
    np.testing.assert_allclose(transform_points(P, [2.0, 4.0, 2.0]), [1, 2, 1])
    with pytest.raises(ValueError, match="w = 0"):
        transform_points(P, [1.0, 1.0, 0.0])


def test_bad_input():
    with pytest.raises(ValueError, match=r"vector t with shape \(\.\.\., 3\), got \(2,\)"):
        rotlib.translation([1, 2])
    with pytest.raises(ValueError, match="finite vector for t"):
        rotlib.translation([1, np.nan, 2])
    with pytest.raises(ValueError, match=r"scale factors s with shape \(\.\.\., 3\), got \(2,\)"):
        rotlib.scaling([1, 2])
    with pytest.raises(ValueError, match="finite scale factors for s"):
        rotlib.scaling(np.inf)
    with pytest.raises(ValueError, match="rotation matrix R .*orthonormal"):
        rotlib.homogeneous(2 * np.eye(3))
    with pytest.raises(ValueError, match="det = -1"):
        rotlib.homogeneous(np.diag([1.0, 1, -1]), [0, 0, 0])
    with pytest.raises(ValueError, match="vector t"):
        rotlib.homogeneous(np.eye(3), [0, 0])
    with pytest.raises(ValueError, match=r"homogeneous transform T with shape \(\.\.\., 4, 4\), got \(3, 3\)"):
        transform_points(np.eye(3), [1, 2, 3])
    with pytest.raises(ValueError, match=r"vector p with shape \(\.\.\., 3\), got \(4,\)"):
        transform_points(np.eye(4), [1, 2, 3, 1])
