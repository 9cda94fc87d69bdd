"""The exponential map: series at small angles, the log map at pi, the 2 pi shell and reparameterization."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.spatial.transform import Rotation

import rotlib
from helpers import assert_is_rotation, assert_rot_close

SETTINGS = settings(deadline=None, max_examples=60)
vecs = arrays(float, 3, elements=st.floats(-3.0, 3.0, allow_nan=False))
big_vecs = arrays(float, 3, elements=st.floats(-30.0, 30.0, allow_nan=False))
quats = arrays(float, 4, elements=st.floats(-1.0, 1.0, allow_nan=False)).filter(
    lambda q: np.linalg.norm(q) > 0.1
)
SMALL = getattr(__import__("rotlib.expmap", fromlist=["SMALL_ANGLE"]), "SMALL_ANGLE", 1e-4)


def skew(v):
    x, y, z = v
    return np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])


def test_zero_vector_is_exactly_the_identity():
    np.testing.assert_array_equal(rotlib.expmap_to_quat([0, 0, 0]), [1, 0, 0, 0])
    np.testing.assert_array_equal(rotlib.expmap_to_matrix([0, 0, 0]), np.eye(3))
    np.testing.assert_array_equal(rotlib.expmap_to_matrix(np.zeros((2, 3))), np.stack([np.eye(3)] * 2))
    np.testing.assert_array_equal(rotlib.quat_to_expmap([1, 0, 0, 0]), [0, 0, 0])
    np.testing.assert_array_equal(rotlib.matrix_to_expmap(np.eye(3)[None]), [[0, 0, 0]])


@SETTINGS
@given(vecs)
def test_exp_log_round_trip_inside_the_ball(v):
    if np.linalg.norm(v) >= np.pi - 1e-6:
        v = v * (np.pi - 1e-3) / np.linalg.norm(v)
    np.testing.assert_allclose(rotlib.quat_to_expmap(rotlib.expmap_to_quat(v)), v, atol=1e-13)
    np.testing.assert_allclose(rotlib.matrix_to_expmap(rotlib.expmap_to_matrix(v)), v, atol=1e-12)


@pytest.mark.parametrize("theta", [1e-300, 1e-16, 1e-12, 1e-8, 1e-5, SMALL * 0.999, SMALL * 1.001, 1e-3])
def test_small_angles_use_the_series_and_stay_accurate(theta):
    r = np.array([2.0, -3.0, 6.0]) / 7.0
    v = theta * r
    q = rotlib.expmap_to_quat(v)
    np.testing.assert_allclose(q[1:], np.sin(theta / 2) * r, rtol=1e-15)
    assert q[0] == pytest.approx(np.cos(theta / 2), abs=1e-16)
    R = rotlib.expmap_to_matrix(v)
    K = skew(v)
    expected = np.eye(3) + np.sin(theta) / theta * K + 2 * (np.sin(theta / 2) / theta) ** 2 * K @ K
    assert_rot_close(R, expected, atol=1e-16)
    np.testing.assert_allclose(rotlib.quat_to_expmap(q), v, rtol=1e-14)
    # off-diagonal entries keep relative accuracy (sin(theta) r, not 0)
    anti = 0.5 * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    np.testing.assert_allclose(anti, np.sin(theta) * r, rtol=1e-12)
    np.testing.assert_allclose(rotlib.expmap_to_quat(v[None])[0], q, rtol=1e-15)
    np.testing.assert_allclose(rotlib.expmap_to_matrix(v[None])[0], R, atol=1e-17)


def test_series_and_closed_form_meet_continuously_at_the_threshold():
    r = np.array([1.0, 0.0, 0.0])
    below, above = rotlib.expmap_to_matrix(np.outer([SMALL * (1 - 1e-12), SMALL * (1 + 1e-12)], r))
    assert_rot_close(below, above, atol=1e-15)
    qb, qa = rotlib.expmap_to_quat(np.outer([SMALL * (1 - 1e-12), SMALL * (1 + 1e-12)], r))
    np.testing.assert_allclose(qb, qa, rtol=1e-11)


@pytest.mark.parametrize("eps", [1e-9, 1e-6])
def test_log_near_pi(eps):
    r = np.array([0.6, 0.0, -0.8])
    v = (np.pi - eps) * r
    R = Rotation.from_rotvec(v).as_matrix()
    np.testing.assert_allclose(rotlib.matrix_to_expmap(R), v, atol=1e-12)
    np.testing.assert_allclose(rotlib.quat_to_expmap(rotlib.expmap_to_quat(v)), v, atol=1e-14)
    # just beyond pi: the log takes the short way, through the antipode
    w = (np.pi + eps) * r
    np.testing.assert_allclose(
        rotlib.quat_to_expmap(rotlib.expmap_to_quat(w)), -(np.pi - eps) * r, atol=1e-14
    )


def test_the_2pi_shell_is_the_identity_in_every_direction():
    for d in np.random.default_rng(1).normal(size=(5, 3)):
        v = 2 * np.pi * d / np.linalg.norm(d)
        assert_rot_close(rotlib.expmap_to_matrix(v), np.eye(3), atol=1e-14)
        np.testing.assert_allclose(rotlib.expmap_reparameterize(v), 0.0, atol=1e-14)


@SETTINGS
@given(big_vecs)
def test_reparameterize_gives_the_same_rotation_inside_the_pi_ball(v):
    w = rotlib.expmap_reparameterize(v)
    assert np.linalg.norm(w) <= np.pi + 1e-12
    assert_rot_close(rotlib.expmap_to_matrix(w), rotlib.expmap_to_matrix(v), atol=1e-11)
    if np.linalg.norm(v) <= np.pi:
        np.testing.assert_array_equal(w, v)
    elif np.linalg.norm(v) < 3 * np.pi:
        # Grassia: (1 - 2 pi / |v|) v
        np.testing.assert_allclose(w, (1 - 2 * np.pi / np.linalg.norm(v)) * v, atol=1e-12)


def test_reparameterize_batches_and_does_not_alias_its_input():
    v = np.array([[0.1, 0, 0], [1.5 * np.pi, 0, 0], [0, 0, -7.5 * np.pi]])
    w = rotlib.expmap_reparameterize(v)
    np.testing.assert_allclose(w, [[0.1, 0, 0], [-0.5 * np.pi, 0, 0], [0, 0, 0.5 * np.pi]], atol=1e-14)
    small = np.array([0.1, 0.2, 0.3])
    out = rotlib.expmap_reparameterize(small)
    out[0] = 5.0
    assert small[0] == 0.1


def test_batched_shapes():
    v = np.random.default_rng(2).normal(size=(4, 5, 3))
    assert rotlib.expmap_to_matrix(v).shape == (4, 5, 3, 3)
    assert rotlib.expmap_to_quat(v).shape == (4, 5, 4)
    assert rotlib.quat_to_expmap(rotlib.expmap_to_quat(v)).shape == (4, 5, 3)
    assert rotlib.matrix_to_expmap(rotlib.expmap_to_matrix(v)).shape == (4, 5, 3)
    assert_is_rotation(rotlib.expmap_to_matrix(v), atol=1e-13)
    R = rotlib.expmap_to_matrix(v)
    for i, j in ((0, 0), (3, 4)):
        np.testing.assert_allclose(rotlib.expmap_to_matrix(v[i, j]), R[i, j], atol=1e-15)
        np.testing.assert_allclose(rotlib.expmap_to_quat(v[i, j]), rotlib.expmap_to_quat(v)[i, j], atol=1e-15)
