r"""Homogeneous coordinates: translation, scaling and rotation as 4x4 matrices (the lecture's review).

Conventions
-----------
- A point is the column ``[x, y, z, 1]``; a transform ``T`` (..., 4, 4) maps
  it to ``T @ [x, y, z, 1]``. Composite transformations are matrix products
  applied right to left, as in the lecture's
  ``p = T(x0, y0, z0) R(theta0) R(phi0) R(sigma0) T(0, h0, 0) ... x``.
- Functions broadcast over leading batch dimensions: translations ``(..., 3)``,
  rotations ``(..., 3, 3)``, transforms ``(..., 4, 4)``.

Example
-------
>>> import numpy as np
>>> from rotlib.matrix import rot_z
>>> T = translation([1, 0, 0]) @ homogeneous(rot_z(np.pi / 2))   # rotate, then translate
>>> np.round(transform_points(T, [1, 0, 0]), 12) + 0.0
array([1., 1., 0.])
"""

from __future__ import annotations

import numpy as np

from ._validation import (
    broadcast_batch,
    check_array,
    check_matrix,
    check_transform,
    check_vector,
)

__all__ = ["translation", "scaling", "homogeneous", "transform_points"]


def translation(t) -> np.ndarray:
    r"""The translation matrix ``T(t_x, t_y, t_z)`` (..., 4, 4) for ``t`` (..., 3).

    .. math::

        \begin{bmatrix} 1 & 0 & 0 & t_x \\ 0 & 1 & 0 & t_y \\ 0 & 0 & 1 & t_z \\ 0 & 0 & 0 & 1 \end{bmatrix}

    Parameters
    ----------
    t : array_like, shape (..., 3)
        Translations ``(t_x, t_y, t_z)``.

    Returns
    -------
    T : ndarray, shape (..., 4, 4)
        One matrix per translation.

    Raises
    ------
    ValueError
        If ``t`` is not numeric, not finite, or its last dimension is not 3.

    Examples
    --------
    >>> translation([1, 2, 3])[:3, 3]
    array([1., 2., 3.])
    """
    a = check_vector(t, "t")
    out = np.zeros(a.shape[:-1] + (4, 4))
    out[..., 0, 0] = out[..., 1, 1] = out[..., 2, 2] = out[..., 3, 3] = 1.0
    out[..., :3, 3] = a
    return out


def scaling(s) -> np.ndarray:
    r"""The scaling matrix ``diag(s_x, s_y, s_z, 1)`` (..., 4, 4).

    ``s`` is either a scalar (uniform scaling) or per-axis factors (..., 3).
    (A batch of uniform factors is ``np.repeat(s[..., None], 3, -1)``.)

    Parameters
    ----------
    s : float or array_like, shape (..., 3)
        One factor for all three axes, or ``(s_x, s_y, s_z)``. Zero and
        negative factors are accepted (a projection, a mirror).

    Returns
    -------
    S : ndarray, shape (4, 4) or (..., 4, 4)
        ``(4, 4)`` for a scalar ``s``.

    Raises
    ------
    ValueError
        If ``s`` is not numeric, not finite, or neither a scalar nor of shape (..., 3).

    Examples
    --------
    >>> np.diag(scaling([2, 3, 4]))
    array([2., 3., 4., 1.])
    >>> np.diag(scaling(2))
    array([2., 2., 2., 1.])
    """
    a = check_array(s, (), "s", "scale factors")
    if a.ndim == 0:
        a = np.repeat(a[None], 3)
    a = check_array(a, (3,), "s", "scale factors")
    out = np.zeros(a.shape[:-1] + (4, 4))
    out[..., 0, 0] = a[..., 0]
    out[..., 1, 1] = a[..., 1]
    out[..., 2, 2] = a[..., 2]
    out[..., 3, 3] = 1.0
    return out


def homogeneous(R, t=None) -> np.ndarray:
    r"""The rigid transform ``[[R, t], [0, 1]]`` (..., 4, 4): rotate by ``R``, then translate by ``t``.

    ``R`` (..., 3, 3) must be a rotation matrix (``ValueError`` otherwise);
    ``t`` (..., 3) defaults to zero; batch shapes broadcast.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices. One that is a rotation within ``1e-6`` but not to
        round-off is replaced by the nearest rotation.
    t : array_like, shape (..., 3), optional
        Translations, applied after ``R``; ``None`` (the default) is zero.

    Returns
    -------
    T : ndarray, shape (..., 4, 4)
        The leading dimensions of ``R`` and ``t``, broadcast.

    Raises
    ------
    ValueError
        If ``R`` is not a rotation (``max |R^T R - I| > 1e-6`` or ``det R = -1``),
        an argument is not finite or has the wrong last dimensions, or the
        leading dimensions do not broadcast.

    Examples
    --------
    >>> homogeneous(np.eye(3), [1, 2, 3])[:, 3]
    array([1., 2., 3., 1.])
    """
    a = check_matrix(R, "R")
    shape = a.shape[:-2]
    if t is not None:
        tv = check_vector(t, "t")
        shape = broadcast_batch(("R", shape), ("t", tv.shape[:-1]))
    out = np.zeros(shape + (4, 4))
    out[..., :3, :3] = a
    if t is not None:
        out[..., :3, 3] = tv
    out[..., 3, 3] = 1.0
    return out


def transform_points(T, p) -> np.ndarray:
    r"""Apply transforms ``T`` (..., 4, 4) to points ``p`` (..., 3): ``T @ [x, y, z, 1]``, back to 3D.

    For affine ``T`` (last row ``[0, 0, 0, 1]``, all of this module's
    transforms) this is ``A p + t``. Otherwise (a projective ``T``) the
    result is divided by the homogeneous coordinate ``w``, which must not be
    zero. ``T`` and ``p`` broadcast.

    Parameters
    ----------
    T : array_like, shape (..., 4, 4)
        Homogeneous transforms, any finite 4x4 matrices.
    p : array_like, shape (..., 3)
        Points.

    Returns
    -------
    ndarray, shape (..., 3)
        The transformed points; the leading dimensions of ``T`` and ``p``, broadcast.

    Raises
    ------
    ValueError
        If an argument is not finite or has the wrong last dimensions, the
        leading dimensions do not broadcast, or a projective ``T`` gives
        ``w = 0`` for a point.

    Examples
    --------
    >>> transform_points(translation([1, 2, 3]), [[0, 0, 0], [1, 1, 1]])
    array([[1., 2., 3.],
           [2., 3., 4.]])
    """
    M = check_transform(T, "T")
    x = check_vector(p, "p")
    if M.ndim == 2:
        # one transform, many points: p A^T as one BLAS product instead of a stack of 3x3 products
        out = x @ M[:3, :3].T
    else:
        broadcast_batch(("T", M.shape[:-2]), ("p", x.shape[:-1]))
        out = np.matmul(M[..., :3, :3], x[..., None])[..., 0]
    out += M[..., :3, 3]
    last = M[..., 3, :]
    if not (np.all(last[..., :3] == 0) and np.all(last[..., 3] == 1)):
        w = np.sum(last[..., :3] * x, axis=-1) + last[..., 3]
        if np.any(w == 0):
            raise ValueError(
                "Expected transform T to map points p to finite points, "
                "got homogeneous w = 0 (a point at infinity)"
            )
        out /= w[..., None]
    return out
