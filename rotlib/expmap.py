r"""The exponential map: a rotation as one vector ``v = theta r`` (axis ``r``, angle ``theta = |v|``).

Conventions
-----------
- ``v`` has shape ``(..., 3)``; the zero vector is the identity rotation.
- ``exp``: ``q = [cos(theta/2), sin(theta/2) v / theta]``; ``R`` by
  Rodrigues' formula. The factors ``sin(theta/2)/theta``, ``sin(theta)/theta``
  and ``(1 - cos theta)/theta^2`` use their Taylor series for
  ``theta < 1e-4``, so tiny (and zero) vectors are exact, not 0/0.
- ``log`` (:func:`quat_to_expmap`, :func:`matrix_to_expmap`) returns the
  vector in the ball ``|v| <= pi``. At exactly ``pi`` both ``v`` and ``-v``
  are right; the one of the canonical quaternion is returned. The matrix
  log goes through Shepperd's method, so it stays accurate at and near ``pi``.
- ``|v|`` and ``|v| + 2 pi k`` along the same axis are the same rotation:
  the map is singular on the shells ``|v| = 2 pi k`` (k >= 1), where every
  direction gives the identity. :func:`expmap_reparameterize` maps a vector
  with ``|v| > pi`` to the equivalent one inside the ball, which keeps an
  integrator or optimizer away from the shell (Grassia 1998).

Example
-------
>>> import numpy as np
>>> v = np.array([0, 0, np.pi / 2])
>>> np.round(expmap_to_matrix(v) @ [1, 0, 0], 12) + 0.0
array([0., 1., 0.])
>>> np.allclose(quat_to_expmap(expmap_to_quat(v)), v)
True
"""

from __future__ import annotations

import math

import numpy as np

from ._validation import MAX_ROTVEC_NORM, check_vector, check_vector_shape, quat_floats, rotvec_too_long_error, vector_floats
from ._kernels import (
    SMALL_ANGLE,
    canonical,
    canonical_floats,
    chunked,
    cosc_series,
    half_sinc_series,
    rodrigues_entries,
    rodrigues_into,
    rotation_angle,
    sinc_series,
    vector_norm,
)
from .quaternion import matrix_to_quat, quat_normalize

__all__ = [
    "expmap_to_quat",
    "quat_to_expmap",
    "expmap_to_matrix",
    "matrix_to_expmap",
    "expmap_reparameterize",
]

_TWO_PI = 2.0 * math.pi
_MAX_T2 = MAX_ROTVEC_NORM * MAX_ROTVEC_NORM


def expmap_to_quat(v) -> np.ndarray:
    r"""The canonical unit quaternion of the rotation vector ``v`` (..., 3).

    .. math:: q = \left[\cos\tfrac{\theta}{2},\ \frac{\sin(\theta/2)}{\theta}\,\mathbf v\right], \quad \theta = |\mathbf v|

    >>> np.round(expmap_to_quat([np.pi, 0, 0]), 12) + 0.0
    array([0., 1., 0., 0.])
    """
    f = vector_floats(v, "v")
    if f is not None:
        x, y, z = f
        t2 = x * x + y * y + z * z
        if t2 > _MAX_T2:
            raise rotvec_too_long_error(f, "v")
        t = math.sqrt(t2)
        k = half_sinc_series(t2) if t < SMALL_ANGLE else math.sin(0.5 * t) / t
        return np.array(canonical_floats(math.cos(0.5 * t), k * x, k * y, k * z))
    a = check_vector(v, "v")
    with np.errstate(over="ignore"):
        t2 = np.sum(a * a, axis=-1)
    if t2.size and not t2.max() <= _MAX_T2:
        raise rotvec_too_long_error(a, "v")
    t = np.sqrt(t2)
    small = t < SMALL_ANGLE
    with np.errstate(invalid="ignore", divide="ignore"):
        k = np.sin(0.5 * t) / t
    if small.any():
        k = np.where(small, half_sinc_series(t2), k)
    out = np.empty(a.shape[:-1] + (4,))
    out[..., 0] = np.cos(0.5 * t)
    np.multiply(k[..., None], a, out=out[..., 1:])
    return canonical(out)


def quat_to_expmap(q) -> np.ndarray:
    r"""The rotation vector ``v`` (..., 3) of ``q`` (normalized first), with ``|v| <= pi``.

    For the canonical ``q = [w, u]`` (``w >= 0``): ``theta = 2 atan2(|u|, w)``
    in ``[0, pi]`` and ``v = theta u / |u|``; ``v = 2 u / w`` when ``u = 0``.
    ``atan2`` keeps full relative accuracy at tiny angles and at ``pi``.

    >>> np.round(quat_to_expmap([0, 0, 1, 0]), 12)   # 180 deg about y
    array([0.        , 3.14159265, 0.        ])
    """
    f = quat_floats(q, "q")
    if f is not None:
        w, x, y, z = canonical_floats(*f)
        s = vector_norm(x, y, z)
        k = rotation_angle(w, s) / s if s > 0 else 2.0 / w
        return np.array([k * x, k * y, k * z])
    a = canonical(quat_normalize(q))
    w, u = a[..., 0], a[..., 1:]
    s = vector_norm(u[..., 0], u[..., 1], u[..., 2])
    zero = s == 0
    with np.errstate(invalid="ignore", divide="ignore"):
        k = rotation_angle(w, s) / s
        if zero.any():  # (2 / w is evaluated everywhere; w = 0 only where s > 0, which np.where discards)
            k = np.where(zero, 2.0 / w, k)
    return k[..., None] * u


def expmap_to_matrix(v) -> np.ndarray:
    r"""Rodrigues' formula for the rotation vector ``v`` (..., 3), ``K = [v]_\times``:

    .. math:: R = I + \frac{\sin\theta}{\theta} K + \frac{1 - \cos\theta}{\theta^2} K^2

    ``(1 - cos theta)/theta^2`` is evaluated as ``2 sin^2(theta/2) / theta^2``
    (no cancellation), and both factors by their series below ``1e-4``.

    >>> np.round(expmap_to_matrix([0, 0, 0]), 12) + 0.0
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    """
    f = vector_floats(v, "v")
    if f is not None:
        x, y, z = f
        t2 = x * x + y * y + z * z
        if t2 > _MAX_T2:
            raise rotvec_too_long_error(f, "v")
        t = math.sqrt(t2)
        if t < SMALL_ANGLE:
            A, B = sinc_series(t2), cosc_series(t2)
        else:
            h = math.sin(0.5 * t) / t
            A, B = math.sin(t) / t, 2.0 * h * h
        return np.array(rodrigues_entries(x, y, z, A, B)).reshape(3, 3)
    a = check_vector_shape(v, "v")
    out = chunked(_expmap_to_matrix_kernel, [a.reshape(-1, 3)], 9)
    if out is None:
        check_vector(a, "v")  # raises for NaN / inf
        raise rotvec_too_long_error(a, "v")
    return out.reshape(a.shape[:-1] + (3, 3))


def _expmap_to_matrix_kernel(cols, o):
    x, y, z = cols[0]
    t2 = x * x
    t2 += y * y
    t2 += z * z
    if t2.size and not t2.max() <= _MAX_T2:  # NaN, inf or too long: the caller raises the precise error
        return False
    t = np.sqrt(t2)
    h = np.sin(0.5 * t)
    A = np.sin(t)
    A /= t
    h /= t
    B = np.multiply(h, h, out=h)
    B *= 2.0
    small = t < SMALL_ANGLE
    if small.any():
        A[small] = sinc_series(t2[small])
        B[small] = cosc_series(t2[small])
    rodrigues_into(x, y, z, A, B, o)
    return True


def matrix_to_expmap(R) -> np.ndarray:
    r"""The rotation vector (..., 3) of the rotation matrix ``R``, ``|v| <= pi`` (log map).

    Via :func:`rotlib.matrix_to_quat` (Shepperd), exact at ``theta = pi``,
    where ``R - R^T = 0`` carries no axis information and the textbook
    formula ``v = theta (R - R^T)^\vee / (2 sin theta)`` is 0/0.

    >>> np.round(matrix_to_expmap(np.diag([-1.0, -1.0, 1.0])), 12) + 0.0   # 180 deg about z
    array([0.        , 0.        , 3.14159265])
    """
    return quat_to_expmap(matrix_to_quat(R))


def expmap_reparameterize(v) -> np.ndarray:
    r"""The equivalent rotation vector with ``|v| <= pi``: ``v (theta - 2 pi k) / theta``, the nearest ``k``.

    Vectors already in the ball are returned unchanged (as a new array).
    For ``pi < |v| < 3 pi`` this is Grassia's ``(1 - 2 pi / |v|) v``: the same
    rotation, pointing the other way, away from the singular shell
    ``|v| = 2 pi``.

    >>> np.round(expmap_reparameterize([1.5 * np.pi, 0, 0]) / np.pi, 12) + 0.0
    array([-0.5,  0. ,  0. ])
    """
    a = check_vector(v, "v")
    with np.errstate(over="ignore"):
        t2 = np.sum(a * a, axis=-1)
    if t2.size and not t2.max() <= _MAX_T2:
        raise rotvec_too_long_error(a, "v")
    t = np.sqrt(t2)
    big = t > math.pi
    if not big.any():
        return a.copy()
    tb = np.where(big, t, 1.0)
    reduced = tb - _TWO_PI * np.round(tb / _TWO_PI)
    return a * np.where(big, reduced / tb, 1.0)[..., None]
