"""Quaternion algebra, conversions to and from matrices, and the Quaternion class.

scipy.spatial.transform.Rotation is the independent oracle (test-only; its
quaternions are scalar-last unless ``scalar_first=True``).
"""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.spatial.transform import Rotation

import rotlib
from helpers import assert_quat_close, assert_rot_close, random_quats, scipy_matrix, unit
from rotlib import Quaternion

SETTINGS = settings(deadline=None, max_examples=60)
finite = st.floats(-1.0, 1.0, allow_nan=False, allow_infinity=False)
quats = arrays(float, 4, elements=finite).filter(lambda q: np.linalg.norm(q) > 0.1)
vecs = arrays(float, 3, elements=st.floats(-10.0, 10.0, allow_nan=False))
scales = st.floats(0.01, 100.0)

QI, QJ, QK, ONE = (np.array(x, float) for x in ([0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [1, 0, 0, 0]))


# --- the algebra ---------------------------------------------------------------------------------


def test_hamilton_units_satisfy_i2_j2_k2_ijk_minus_one():
    for u in (QI, QJ, QK):
        np.testing.assert_array_equal(rotlib.quat_multiply(u, u), -ONE)
    np.testing.assert_array_equal(rotlib.quat_multiply(rotlib.quat_multiply(QI, QJ), QK), -ONE)
    np.testing.assert_array_equal(rotlib.quat_multiply(QI, QJ), QK)
    np.testing.assert_array_equal(rotlib.quat_multiply(QJ, QK), QI)
    np.testing.assert_array_equal(rotlib.quat_multiply(QK, QI), QJ)


def test_product_is_not_commutative():
    np.testing.assert_array_equal(rotlib.quat_multiply(QJ, QI), -QK)
    q1 = rotlib.axis_angle_to_quat([1, 0, 0], 0.7)
    q2 = rotlib.axis_angle_to_quat([0, 1, 0], 0.4)
    assert np.abs(rotlib.quat_multiply(q1, q2) - rotlib.quat_multiply(q2, q1)).max() > 0.05


@SETTINGS
@given(quats, quats)
def test_product_matches_the_slides_scalar_vector_formula(q1, q2):
    w1, v1, w2, v2 = q1[0], q1[1:], q2[0], q2[1:]
    expected = np.concatenate([[w1 * w2 - v1 @ v2], w1 * v2 + w2 * v1 + np.cross(v1, v2)])
    np.testing.assert_allclose(rotlib.quat_multiply(q1, q2), expected, atol=1e-14)


@SETTINGS
@given(quats, quats, quats)
def test_product_is_associative(q1, q2, q3):
    left = rotlib.quat_multiply(rotlib.quat_multiply(q1, q2), q3)
    right = rotlib.quat_multiply(q1, rotlib.quat_multiply(q2, q3))
    np.testing.assert_allclose(left, right, atol=1e-14)


@SETTINGS
@given(quats, quats, scales)
def test_norm_is_multiplicative(q1, q2, s):
    q1 = q1 * s
    n = np.linalg.norm(rotlib.quat_multiply(q1, q2))
    assert n == pytest.approx(np.linalg.norm(q1) * np.linalg.norm(q2), rel=1e-12)


@SETTINGS
@given(quats, quats)
def test_conjugate_is_an_involution_and_reverses_products(q1, q2):
    np.testing.assert_array_equal(rotlib.quat_conjugate(rotlib.quat_conjugate(q1)), q1)
    lhs = rotlib.quat_conjugate(rotlib.quat_multiply(q1, q2))
    rhs = rotlib.quat_multiply(rotlib.quat_conjugate(q2), rotlib.quat_conjugate(q1))
    np.testing.assert_allclose(lhs, rhs, atol=1e-15)


def test_slides_inverse_q_star_over_norm_fails_for_non_unit_q():
    q = np.array([1.0, 2.0, 3.0, 4.0])
    slide = rotlib.quat_conjugate(q) / np.linalg.norm(q)
    np.testing.assert_allclose(rotlib.quat_multiply(q, slide), [np.linalg.norm(q), 0, 0, 0], atol=1e-12)
    np.testing.assert_allclose(rotlib.quat_multiply(q, rotlib.quat_inverse(q)), ONE, atol=1e-15)
    assert "|q|^2" in rotlib.quat_inverse.__doc__ and "slide" in rotlib.quat_inverse.__doc__


# --- rotation ------------------------------------------------------------------------------------


def test_rotate_90_degrees_about_z_takes_x_to_y():
    q = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]
    np.testing.assert_allclose(rotlib.quat_rotate(q, [1, 0, 0]), [0, 1, 0], atol=1e-15)
    np.testing.assert_allclose(rotlib.quat_rotate([q], [[1, 0, 0]]), [[0, 1, 0]], atol=1e-15)


# --- quat <-> matrix -----------------------------------------------------------------------------


def test_quat_to_matrix_is_the_column_vector_matrix_and_the_slides_matrix_is_its_transpose():
    w, x, y, z = q = unit([0.3, -0.5, 0.7, 0.4])
    slide = np.array(
        [
            [1 - 2 * y**2 - 2 * z**2, 2 * x * y + 2 * w * z, 2 * x * z - 2 * w * y],
            [2 * x * y - 2 * w * z, 1 - 2 * x**2 - 2 * z**2, 2 * y * z + 2 * w * x],
            [2 * x * z + 2 * w * y, 2 * y * z - 2 * w * x, 1 - 2 * x**2 - 2 * y**2],
        ]
    )
    R = rotlib.quat_to_matrix(q)
    assert_rot_close(R, slide.T, atol=1e-15)
    p = np.array([1.0, 2.0, 3.0])
    np.testing.assert_allclose(R @ p, rotlib.quat_rotate(q, p), atol=1e-14)
    assert np.abs(slide @ p - rotlib.quat_rotate(q, p)).max() > 0.1
    assert "transpose" in rotlib.quat_to_matrix.__doc__


def test_antipodal_and_scaled_quaternions_give_the_same_matrix():
    q = random_quats(50, 3)
    R = rotlib.quat_to_matrix(q)
    assert_rot_close(rotlib.quat_to_matrix(-q), R, atol=1e-15)
    assert_rot_close(rotlib.quat_to_matrix(q * 7.5), R, atol=1e-14)
    assert_rot_close(rotlib.quat_to_matrix(q[0] * 1e-3), R[0], atol=1e-14)


def test_huge_but_finite_quaternions_are_rescaled_not_overflowed():
    q = np.array([1e200, 1e200, 0.0, 0.0])  # 90 deg about x
    assert_rot_close(rotlib.quat_to_matrix(q), rotlib.rot_x(np.pi / 2), atol=1e-15)
    assert_rot_close(rotlib.quat_to_matrix(q[None]), rotlib.rot_x(np.pi / 2)[None], atol=1e-15)
    np.testing.assert_allclose(rotlib.quat_rotate(q[None], [[0, 1, 0]]), [[0, 0, 1]], atol=1e-15)


@SETTINGS
@given(quats)
def test_matrix_to_quat_round_trip_returns_the_canonical_quaternion(q):
    q = unit(q)
    back = rotlib.matrix_to_quat(rotlib.quat_to_matrix(q))
    assert back[0] >= 0
    assert_quat_close(back, q, atol=1e-13)
    batched = rotlib.matrix_to_quat(rotlib.quat_to_matrix(q[None]))
    np.testing.assert_allclose(batched[0], back, atol=1e-15)


def test_matrix_to_quat_matches_scipy_batched():
    q = random_quats(2000, 4)
    R = scipy_matrix(q)
    ours = rotlib.matrix_to_quat(R)
    assert (ours[:, 0] >= 0).all()
    assert_quat_close(ours, Rotation.from_matrix(R).as_quat(scalar_first=True), atol=1e-14)
    np.testing.assert_allclose(np.linalg.norm(ours, axis=-1), 1.0, rtol=1e-15)


@pytest.mark.parametrize("largest", range(4))
def test_matrix_to_quat_is_accurate_whichever_component_is_largest(largest):
    # Shepperd's pivot: each of w, x, y, z in turn is the largest component.
    q = np.array([0.1, 0.2, 0.3, 0.15])
    q[largest] = 0.9
    q = unit(q)
    R = rotlib.quat_to_matrix(q)
    np.testing.assert_allclose(rotlib.matrix_to_quat(R), q, atol=2e-16)
    np.testing.assert_allclose(
        rotlib.matrix_to_quat(np.stack([R, R.T])), [q, rotlib.quat_conjugate(q)], atol=2e-16
    )


@pytest.mark.parametrize("axis", [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [1, -2, 3], [-1, -1, -1]])
def test_matrix_to_quat_at_exactly_180_degrees(axis):
    r = unit(axis)
    R = 2 * np.outer(r, r) - np.eye(3)  # rotation by pi about r
    q = rotlib.matrix_to_quat(R)
    assert abs(q[0]) < 1e-16
    assert_quat_close(q, np.concatenate([[0.0], r]), atol=1e-15)
    assert_rot_close(rotlib.quat_to_matrix(q), R, atol=1e-15)
    qb = rotlib.matrix_to_quat(np.stack([R, np.eye(3)]))
    np.testing.assert_allclose(qb[0], q, atol=1e-15)


@pytest.mark.parametrize("angle", [1e-12, 1e-8, 1e-4, np.pi - 1e-9, np.pi - 1e-6])
def test_matrix_to_quat_near_zero_and_near_pi(angle):
    r = unit([0.3, -0.4, 0.5])
    q = np.concatenate([[np.cos(angle / 2)], np.sin(angle / 2) * r])
    R = scipy_matrix(q)
    got = rotlib.matrix_to_quat(R)
    assert_quat_close(got, q, atol=1e-15)
    assert_quat_close(rotlib.matrix_to_quat(R[None]), q[None], atol=1e-15)
    # the tiny vector part keeps its relative accuracy
    np.testing.assert_allclose(got[1:], q[1:], rtol=1e-6)


def test_matrix_to_quat_accepts_round_off_and_normalizes():
    R = rotlib.quat_to_matrix(unit([0.5, 0.1, -0.3, 0.8])) * (1 + 3e-7)
    q = rotlib.matrix_to_quat(R)
    assert np.linalg.norm(q) == pytest.approx(1.0, abs=1e-15)


def test_batched_kernels_span_several_chunks():
    from rotlib._kernels import CHUNK

    n = CHUNK * 2 + 17
    q = random_quats(n, 5)
    v = np.random.default_rng(6).normal(size=(n, 3))
    R = rotlib.quat_to_matrix(q)
    assert_rot_close(R, scipy_matrix(q), atol=1e-14)
    np.testing.assert_allclose(
        rotlib.quat_rotate(q, v), Rotation.from_quat(q, scalar_first=True).apply(v), atol=1e-13
    )
    assert_quat_close(rotlib.matrix_to_quat(R), q, atol=1e-14)
    bad = q.copy()
    bad[-1] = np.nan  # only the last chunk is bad
    with pytest.raises(ValueError, match="finite quaternion for q"):
        rotlib.quat_to_matrix(bad)
    Rbad = R.copy()
    Rbad[-1] = np.diag([1.0, 1.0, -1.0])
    with pytest.raises(ValueError, match="det = -1"):
        rotlib.matrix_to_quat(Rbad)


def test_empty_batches():
    assert rotlib.quat_to_matrix(np.zeros((0, 4))).shape == (0, 3, 3)
    assert rotlib.matrix_to_quat(np.zeros((0, 3, 3))).shape == (0, 4)
    assert rotlib.quat_rotate(np.zeros((0, 4)), np.zeros((0, 3))).shape == (0, 3)


# --- bad input -----------------------------------------------------------------------------------


ROTATION_FNS = [
    rotlib.quat_to_matrix,
    rotlib.quat_normalize,
    rotlib.quat_inverse,
    rotlib.quat_canonical,
    lambda q: rotlib.quat_rotate(q, [1, 0, 0]),
    rotlib.quat_to_axis_angle,
    rotlib.quat_to_expmap,
]
ALGEBRA_FNS = [
    rotlib.quat_conjugate,
    lambda q: rotlib.quat_multiply(q, [1, 0, 0, 0]),
    lambda q: rotlib.quat_multiply([1, 0, 0, 0], q),
]


@pytest.mark.parametrize("fn", ROTATION_FNS)
@pytest.mark.parametrize("batched", [False, True])
def test_zero_quaternions_raise_where_a_rotation_is_meant(fn, batched):
    wrap = (lambda q: np.array([q, [1.0, 0, 0, 0]])) if batched else np.asarray
    with pytest.raises(ValueError, match="non-zero quaternion q, got a zero quaternion"):
        fn(wrap([0.0, 0, 0, 0]))
    with pytest.raises(ValueError, match="non-zero quaternion q, got a zero quaternion"):
        fn(wrap([1e-13, 0, 0, 0]))


@pytest.mark.parametrize("fn", ALGEBRA_FNS)
def test_the_algebra_accepts_the_zero_quaternion(fn):
    np.testing.assert_array_equal(fn([0.0, 0, 0, 0]), [0, 0, 0, 0])
    np.testing.assert_array_equal(fn(np.zeros((2, 4))), np.zeros((2, 4)))


def test_sandwich_product_of_the_origin_is_the_origin():
    q = Quaternion.from_axis_angle([1, 2, 3], 0.5)
    np.testing.assert_array_equal((q * Quaternion.pure([0, 0, 0]) * q.inverse()).array, np.zeros(4))
    p = np.array([1.0, -2.0, 0.5])
    np.testing.assert_allclose((q * Quaternion.pure(p) * q.inverse()).vector, q.rotate(p), atol=1e-15)


@pytest.mark.parametrize("fn", ROTATION_FNS + ALGEBRA_FNS)
@pytest.mark.parametrize("batched", [False, True])
def test_nan_inf_and_misshaped_quaternions_raise(fn, batched):
    wrap = (lambda q: np.array([q, [1.0, 0, 0, 0]])) if batched else np.asarray
    with pytest.raises(ValueError, match="finite quaternion .*NaN or inf"):
        fn(wrap([1.0, np.nan, 0, 0]))
    with pytest.raises(ValueError, match="finite quaternion .*NaN or inf"):
        fn(wrap([np.inf, 0, 0, 0]))
    with pytest.raises(ValueError, match=r"quaternion q[12]? ?with shape \(\.\.\., 4\), got \(3,\)"):
        fn([1.0, 0, 0])
    with pytest.raises(ValueError, match=r"with shape \(\.\.\., 4\), got \(2, 5\)"):
        fn(np.ones((2, 5)))
    with pytest.raises(ValueError, match="numeric array-like"):
        fn("wxyz")


def test_bad_second_arguments_are_named():
    with pytest.raises(ValueError, match="finite quaternion for q2"):
        rotlib.quat_multiply([1, 0, 0, 0], [0, np.nan, 0, 0])
    with pytest.raises(ValueError, match="finite quaternion for q2"):
        rotlib.quat_multiply(np.ones((2, 4)), [0, np.nan, 0, 0])
    with pytest.raises(ValueError, match=r"vector v with shape \(\.\.\., 3\), got \(4,\)"):
        rotlib.quat_rotate([1, 0, 0, 0], [1, 2, 3, 4])
    with pytest.raises(ValueError, match="finite vector for v"):
        rotlib.quat_rotate([1, 0, 0, 0], [1, np.nan, 3])
    with pytest.raises(ValueError, match="finite vector for v"):
        rotlib.quat_rotate(random_quats(3, 0), [[1, 2, 3], [4, 5, 6], [np.inf, 0, 0]])
    with pytest.raises(ValueError, match="finite vector for v"):
        rotlib.quat_rotate([1, 0, 0, 0], [[1, 2, 3], [np.nan, 0, 0]])


@pytest.mark.parametrize("batched", [False, True])
def test_matrix_to_quat_rejects_non_rotations(batched):
    wrap = (lambda M: np.stack([np.eye(3), M])) if batched else np.asarray
    with pytest.raises(
        ValueError, match=r"rotation matrix R \(orthonormal.*got max \|R\^T R - I\| = 3 > 1e-06"
    ):
        rotlib.matrix_to_quat(wrap(2 * np.eye(3)))
    with pytest.raises(ValueError, match="det = \\+1, got det = -1 \\(a reflection"):
        rotlib.matrix_to_quat(wrap(np.diag([1.0, -1.0, 1.0])))
    with pytest.raises(ValueError, match="finite rotation matrix for R"):
        rotlib.matrix_to_quat(wrap(np.full((3, 3), np.nan)))
    sheared = np.eye(3)
    sheared[0, 1] = 1e-5
    with pytest.raises(ValueError, match="orthonormal"):
        rotlib.matrix_to_quat(wrap(sheared))
    with pytest.raises(ValueError, match=r"rotation matrix R with shape \(\.\.\., 3, 3\), got \(4, 4\)"):
        rotlib.matrix_to_quat(np.eye(4))
    with pytest.raises(ValueError, match=r"got \(3,\)"):
        rotlib.matrix_to_quat([1.0, 0, 0])


# --- the Quaternion class ------------------------------------------------------------------------


def test_quaternion_operators_are_the_functional_api():
    a, b = random_quats(2, 7) * [[2.0], [0.5]]
    qa, qb = Quaternion(*a), Quaternion.from_array(b)
    np.testing.assert_array_equal((qa * qb).array, rotlib.quat_multiply(a, b))
    np.testing.assert_array_equal(qa.conjugate().array, rotlib.quat_conjugate(a))
    np.testing.assert_array_equal(qa.inverse().array, rotlib.quat_inverse(a))
    np.testing.assert_array_equal(qa.rotate([1, 2, 3]), rotlib.quat_rotate(a, [1, 2, 3]))
    np.testing.assert_array_equal(qa.to_matrix(), rotlib.quat_to_matrix(a))
    np.testing.assert_array_equal((-qa).array, -a)
    np.testing.assert_array_equal((2 * qa).array, 2 * a)
    np.testing.assert_array_equal((qa * 2).array, 2 * a)
    assert (qa, qa.w, qa.x, qa.y, qa.z) and [qa.w, qa.x, qa.y, qa.z] == a.tolist()
    assert qa.norm() == pytest.approx(2.0) and abs(qa) == pytest.approx(2.0)
    np.testing.assert_allclose((qa * qa.inverse()).array, ONE, atol=1e-15)
    np.testing.assert_allclose(qa.normalized().array, unit(a))


def test_quaternion_constructors_and_isclose_up_to_sign():
    R = rotlib.rot_y(0.8)
    q = Quaternion.from_matrix(R)
    assert_rot_close(q.to_matrix(), R, atol=1e-15)
    assert q.isclose(Quaternion.from_axis_angle([0, 1, 0], 0.8))
    assert q.isclose(-q) and q.isclose(3 * q) and q.isclose((-q).array)
    assert not q.isclose(Quaternion.from_axis_angle([0, 1, 0], 0.81))
    axis, angle = q.to_axis_angle()
    np.testing.assert_allclose(axis, [0, 1, 0], atol=1e-15)
    assert angle == pytest.approx(0.8)
    np.testing.assert_allclose(q.to_expmap(), [0, 0.8, 0], atol=1e-15)
    assert Quaternion.from_expmap([0, 0.8, 0]).isclose(q)
    assert Quaternion.identity().isclose([1, 0, 0, 0])


def test_quaternion_is_accepted_by_the_functional_api_and_numpy():
    q = Quaternion.from_axis_angle([1, 0, 0], np.pi / 2)
    np.testing.assert_allclose(rotlib.quat_rotate(q, [0, 1, 0]), [0, 0, 1], atol=1e-15)
    np.testing.assert_allclose(rotlib.quat_to_matrix(q), q.to_matrix())
    arr = np.asarray(q)
    assert arr.shape == (4,)
    arr[0] = 99.0
    assert q.w != 99.0, "np.asarray must not expose the internal buffer"
    q.array[0] = 99.0
    assert q.w != 99.0
    assert list(q) == q.array.tolist() and len(q) == 4
    with pytest.raises(TypeError):
        np.ones(4) * q  # not an element-wise product


def test_quaternion_has_no_exact_equality_and_validates():
    q = Quaternion(1, 0, 0, 0)
    with pytest.raises(TypeError, match="isclose"):
        q == Quaternion(1, 0, 0, 0)  # noqa: B015
    assert repr(Quaternion(0, 0, 0, 0)).endswith("# zero quaternion, no rotation")
    with pytest.raises(ValueError, match="zero quaternion"):
        Quaternion(0, 0, 0, 0).normalized()
    with pytest.raises(ValueError, match="finite"):
        Quaternion(np.nan, 0, 0, 0)
    with pytest.raises(ValueError, match=r"shape \(4,\)"):
        Quaternion.from_array(np.ones((2, 4)))
    with pytest.raises(ValueError, match="zero rotation axis"):
        Quaternion.from_axis_angle([0, 0, 0], 1.0)


def test_lists_of_quaternion_objects_are_batches():
    qs = [Quaternion.from_axis_angle([0, 0, 1], 0.5), Quaternion.from_axis_angle([1, 0, 0], 0.5)]
    R = rotlib.quat_to_matrix(qs)
    assert R.shape == (2, 3, 3)
    assert_rot_close(R[1], rotlib.rot_x(0.5), atol=1e-15)


def test_quaternion_constructor_accepts_one_array_as_well_as_four_numbers():
    from rotlib import Quaternion

    a = Quaternion([0.5, 0.5, -0.5, 0.5])
    b = Quaternion(0.5, 0.5, -0.5, 0.5)
    assert np.array_equal(a.array, b.array)
    assert np.array_equal(Quaternion(np.array([1.0, 0, 0, 0])).array, [1, 0, 0, 0])
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 4\), got \(3,\)"):
        Quaternion([1.0, 0, 0])


def test_quat_identity_rejects_a_non_integer_size_with_a_value_error():
    for bad in ((2.7,), (2.0,), 2.5, (True,)):
        with pytest.raises(ValueError, match=r"Expected shape to be an int or a tuple of ints"):
            rotlib.quat_identity(bad)
    assert rotlib.quat_identity((np.int64(2), 3)).shape == (2, 3, 4)


def test_quaternion_copies_its_input_array():
    a = np.array([1.0, 0.0, 0.0, 0.0])
    q1, q2 = Quaternion.from_array(a), Quaternion(a)
    a[:] = [0.0, 1.0, 0.0, 0.0]
    np.testing.assert_array_equal(q1.array, [1, 0, 0, 0])
    np.testing.assert_array_equal(q2.array, [1, 0, 0, 0])


def test_quaternion_isclose_rejects_anything_but_one_quaternion_with_a_value_error():
    q = Quaternion(1, 0, 0, 0)
    for bad in (np.tile([1.0, 0, 0, 0], (3, 1)), [[1, 0, 0, 0]], [1, 0, 0]):
        with pytest.raises(ValueError, match=r"Expected (a single )?quaternion other with shape"):
            q.isclose(bad)
    with pytest.raises(
        ValueError, match=r"Expected a single quaternion other with shape \(4,\), got \(3, 4\)"
    ):
        q.isclose(np.tile([1.0, 0, 0, 0], (3, 1)))
    assert q.isclose(np.array([-1.0, 0, 0, 0]))
