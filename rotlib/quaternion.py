r"""Quaternions: the algebra of the slides, and conversion to and from rotation matrices.

Conventions
-----------
- Scalar-first ``q = [w, x, y, z] = [w, v]``, the Hamilton product, arrays of
  shape ``(..., 4)`` that broadcast over leading batch dimensions.
- A unit quaternion ``q = [cos(theta/2), sin(theta/2) r]`` rotates a point
  ``p`` about the unit axis ``r`` by ``theta`` as ``q [0, p] q^-1`` (active
  rotation, the same ``p' = R p`` as :func:`quat_to_matrix`).
- ``q`` and ``-q`` are the same rotation (the double cover); conversions *to*
  quaternions return the canonical one with ``w >= 0``
  (:func:`quat_canonical`).
- Where a rotation is meant (:func:`quat_rotate`, :func:`quat_to_matrix`,
  :func:`quat_normalize`, ...) non-unit, non-zero quaternions are normalized
  first, and zero quaternions raise ``ValueError`` (they are no rotation).
  The algebra works on quaternions as they are: :func:`quat_multiply` and
  :func:`quat_conjugate` accept any finite quaternion, the zero one included
  (the pure quaternion ``[0, p]`` of the origin ``p = 0`` is legitimate in
  ``q [0, p] q^{-1}``); :func:`quat_inverse` needs ``q != 0``. Non-finite
  entries and wrong shapes always raise ``ValueError``.
- Composition: first rotating by ``q1`` and then by ``q2`` is
  ``q3 = q2 q1`` (``quat_multiply(q2, q1)``), as the slides say.

:func:`quat_multiply`, :func:`quat_rotate`, :func:`quat_to_matrix` and
:func:`matrix_to_quat` have a fast path for a single quaternion / matrix that
works on Python floats (the slider callbacks of the notebooks call them 60
times a second); it uses the same formula as the batched path, and the tests
check that the two agree.

Example
-------
>>> import numpy as np
>>> q = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]     # 90 deg about z
>>> np.round(quat_rotate(q, [1, 0, 0]), 12) + 0.0
array([0., 1., 0.])
>>> Quaternion.from_axis_angle([0, 0, 1], np.pi / 2)
Quaternion(w=0.7071, x=0, y=0, z=0.7071)  # 90.0° about [0, 0, 1]
"""

from __future__ import annotations

import math

import numpy as np

from ._validation import (
    broadcast_batch,
    check_matrix,
    check_quat,
    check_quat_norm2,
    check_quat_shape,
    check_shape,
    check_vector,
    check_vector_shape,
    PROJECT_TOL,
    ROTATION_TOL,
    matrix_floats,
    norm2_valid,
    nearest_rotation,
    rotation_defects,
    quat_floats,
    vector_floats,
)

__all__ = [
    "quat_multiply",
    "quat_conjugate",
    "quat_inverse",
    "quat_normalize",
    "quat_rotate",
    "quat_to_matrix",
    "matrix_to_quat",
    "quat_identity",
    "quat_canonical",
    "Quaternion",
]

_sqrt = math.sqrt


def quat_identity(shape=()) -> np.ndarray:
    """The identity quaternion ``[1, 0, 0, 0]``, repeated over ``shape``.

    >>> quat_identity()
    array([1., 0., 0., 0.])
    >>> quat_identity(2).shape
    (2, 4)
    """
    if isinstance(shape, (int, np.integer)):
        shape = (int(shape),)
    try:
        if isinstance(shape, str):
            raise TypeError
        shape = tuple(int(s) for s in shape)
    except (TypeError, ValueError):
        raise ValueError(f"Expected shape to be an int or a tuple of ints, got {shape!r}") from None
    if any(s < 0 for s in shape):
        raise ValueError(f"Expected non-negative sizes in shape, got {shape}")
    q = np.zeros(shape + (4,))
    q[..., 0] = 1.0
    return q


def quat_multiply(q1, q2) -> np.ndarray:
    r"""The Hamilton product ``q1 q2`` (slide "Multiplication").

    .. math::
        \begin{bmatrix} w_1 \\ \mathbf v_1 \end{bmatrix}
        \begin{bmatrix} w_2 \\ \mathbf v_2 \end{bmatrix} =
        \begin{bmatrix} w_1 w_2 - \mathbf v_1 \cdot \mathbf v_2 \\
        w_1 \mathbf v_2 + w_2 \mathbf v_1 + \mathbf v_1 \times \mathbf v_2 \end{bmatrix}

    Associative, not commutative; ``|q1 q2| = |q1| |q2|``. Inputs are not
    normalized and may be zero (this is the algebra); for unit quaternions ``quat_multiply(q2, q1)``
    is "first q1, then q2". Broadcasts over leading dimensions.

    >>> quat_multiply([0, 1, 0, 0], [0, 0, 1, 0])   # i j = k
    array([0., 0., 0., 1.])
    """
    f1 = quat_floats(q1, "q1", normalize=False, allow_zero=True)
    f2 = quat_floats(q2, "q2", normalize=False, allow_zero=True) if f1 is not None else None
    if f2 is not None:
        w1, x1, y1, z1 = f1
        w2, x2, y2, z2 = f2
        return np.array([
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ])
    a = check_shape(q1, (4,), "q1", "quaternion")
    b = check_shape(q2, (4,), "q2", "quaternion")
    w1, x1, y1, z1 = a[..., 0], a[..., 1], a[..., 2], a[..., 3]
    w2, x2, y2, z2 = b[..., 0], b[..., 1], b[..., 2], b[..., 3]
    out = np.empty(broadcast_batch(("q1", a.shape[:-1]), ("q2", b.shape[:-1])) + (4,))
    out[..., 0] = w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2
    out[..., 1] = w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2
    out[..., 2] = w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2
    out[..., 3] = w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2
    return out


def quat_conjugate(q) -> np.ndarray:
    r"""The conjugate ``q* = [w, -v]`` (slide "Conjugate"); ``(q1 q2)* = q2* q1*``.

    >>> quat_conjugate([1, 2, 3, 4])
    array([ 1., -2., -3., -4.])
    """
    a = check_shape(q, (4,), "q", "quaternion")
    out = -a
    out[..., 0] = a[..., 0]
    return out


def quat_inverse(q) -> np.ndarray:
    r"""The inverse ``q^{-1} = q* / |q|^2``, so that ``q q^{-1} = [1, 0, 0, 0]`` for any non-zero ``q``.

    Note: the lecture's slide writes ``q^{-1} = q* / |q|``. That is only right
    for unit quaternions (where it equals ``q*``); for ``|q| != 1`` it gives
    ``q q^{-1} = [|q|, 0, 0, 0]``. The correct denominator is ``|q|^2``.

    >>> quat_inverse([2, 0, 0, 0]) + 0.0
    array([0.5, 0. , 0. , 0. ])
    """
    a, n2, m = check_quat_norm2(q, "q", return_scale=True)  # q = m a
    out = a / (-n2 * m)
    out[..., 0] *= -1.0
    return out


def quat_normalize(q) -> np.ndarray:
    """``q / |q|``, the unit quaternion of the same rotation. Zero quaternions raise ``ValueError``.

    >>> quat_normalize([0, 0, 0, 2])
    array([0., 0., 0., 1.])
    """
    return check_quat(q, "q", normalize=True)


def quat_canonical(q) -> np.ndarray:
    """The sign of ``q`` (same rotation) with ``w >= 0``; at ``w == 0`` the first non-zero of x, y, z is positive.

    Not normalized (use :func:`quat_normalize` for that).

    >>> quat_canonical([-1, 0, 0, 0]) + 0.0
    array([1., 0., 0., 0.])
    """
    a = check_quat(q, "q", normalize=False)
    return _canonical(a.copy())


def _canonical(a: np.ndarray) -> np.ndarray:
    """Flip (in place) the quaternions of ``a`` that are not canonical."""
    w = a[..., 0]
    flip = w < 0
    tie = w == 0
    if tie.any():
        # Only rotations by exactly pi get here: make the first non-zero of x, y, z positive.
        x, y, z = a[..., 1], a[..., 2], a[..., 3]
        flip |= tie & ((x < 0) | ((x == 0) & ((y < 0) | ((y == 0) & (z < 0)))))
    if flip.ndim == 0:
        if flip:
            np.negative(a, out=a)
    else:
        a[flip] *= -1.0
    return a


def _canonical_floats(w, x, y, z):
    if w < 0 or (w == 0 and (x < 0 or (x == 0 and (y < 0 or (y == 0 and z < 0))))):
        return -w, -x, -y, -z
    return w, x, y, z


#: Rotations per chunk in the batched kernels: the temporaries of one chunk stay in the CPU cache.
CHUNK = 8192


def _chunked(kernel, inputs, width: int):
    """Run ``kernel(cols, o)`` over chunks of the (n, k_i) ``inputs``; return the (n, width) result or None.

    Each chunk is transposed to component-major order, so every component is
    a contiguous row (fast, vectorized ufuncs); the kernel writes the
    ``width`` component rows of its result into the contiguous buffer ``o``,
    which is transposed into the output in one copy (cheaper than writing
    every row with a stride). Working in chunks keeps the dozen temporaries
    in cache instead of streaming each of them through main memory.
    ``kernel`` returns False for invalid input (NaN, inf, zero norm), and the
    caller then produces the precise error.
    """
    n = inputs[0].shape[0]
    out = np.empty((n, width))
    buf = np.empty((width, min(n, CHUNK)))
    with np.errstate(over="ignore", invalid="ignore"):  # overflow and NaN are detected, then reported
        for i in range(0, n, CHUNK):
            cols = [x[i:i + CHUNK].T.copy() for x in inputs]
            o = buf[:, :cols[0].shape[1]]
            if not kernel(cols, o):
                return None
            out[i:i + CHUNK] = o.T
    return out


def _flat(a: np.ndarray, shape: tuple, k: int) -> np.ndarray:
    """``a`` broadcast to the batch ``shape`` and flattened to (n, k) (a copy only when broadcasting)."""
    if a.shape[:-1] != shape:
        a = np.broadcast_to(a, shape + (k,))
    return a.reshape(-1, k)


def _rodrigues_into(x, y, z, A, B, n2, o) -> None:
    """Write ``R = I + A K + B K^2`` (``K = [u]_x``, ``u = (x, y, z)``, ``|u|^2 = n2``) into the rows of ``o`` (9, m).

    ``K^2 = u u^T - |u|^2 I``, so ``R_ii = 1 + B (u_i^2 - |u|^2)`` and
    ``R_ij = B u_i u_j -+ A u_k``. Shared by the batched axis-angle
    (``A = sin t``, ``B = 1 - cos t``, unit ``u``) and exponential-map
    (``A = sin t / t``, ``B = (1 - cos t) / t^2``) kernels.
    """
    Bx, By, Bz = B * x, B * y, B * z
    Bn = np.multiply(B, n2)
    np.subtract(1.0, Bn, out=Bn)
    for k, (Bu, u) in ((0, (Bx, x)), (4, (By, y)), (8, (Bz, z))):
        np.multiply(Bu, u, out=o[k])
        o[k] += Bn
    Ax, Ay, Az = A * x, A * y, A * z
    for ij, ji, p, r in ((1, 3, np.multiply(Bx, y, out=Bn), Az),
                         (5, 7, np.multiply(By, z, out=Bx), Ax),
                         (6, 2, np.multiply(Bz, x, out=By), Ay)):
        np.subtract(p, r, out=o[ij])
        np.add(p, r, out=o[ji])


def quat_rotate(q, v) -> np.ndarray:
    r"""Rotate vectors ``v`` (..., 3) by the rotation ``q``: the vector part of ``q [0, v] q^{-1}``.

    Evaluated as ``v + w t + u x t`` with ``t = 2 u x v`` (``q = [w, u]`` normalized),
    which is the expansion of the slide "Quaternion Rotation" and equals
    ``quat_to_matrix(q) @ v``. ``q`` and ``v`` broadcast against each other;
    a single ``q`` applied to many vectors goes through its matrix.

    >>> np.round(quat_rotate([1, 1, 0, 0], [0, 1, 0]), 12) + 0.0   # 90 deg about x
    array([0., 0., 1.])
    """
    f = quat_floats(q, "q")
    p = vector_floats(v, "v") if f is not None else None
    if p is not None:
        w, x, y, z = f
        px, py, pz = p
        tx = 2.0 * (y * pz - z * py)
        ty = 2.0 * (z * px - x * pz)
        tz = 2.0 * (x * py - y * px)
        return np.array([
            px + w * tx + (y * tz - z * ty),
            py + w * ty + (z * tx - x * tz),
            pz + w * tz + (x * ty - y * tx),
        ])
    a = check_quat_shape(q, "q")
    b = check_vector_shape(v, "v")
    shape = broadcast_batch(("q", a.shape[:-1]), ("v", b.shape[:-1]))
    if a.size == 4:
        # One rotation, many vectors: p' = p R^T as one BLAS matrix product.
        R = quat_to_matrix(a.reshape(4))
        b = check_vector(b, "v")
        return (b.reshape(-1, 3) @ R.T).reshape(shape + (3,))
    out = _chunked(_rotate_kernel, [_flat(a, shape, 4), _flat(b, shape, 3)], 3)
    if out is None:
        a = check_quat(a, "q")  # raises the precise error, or rescales huge entries
        b = check_vector(b, "v")
        out = _chunked(_rotate_kernel_checked, [_flat(a, shape, 4), _flat(b, shape, 3)], 3)
    return out.reshape(shape + (3,))


def _rotate_kernel(cols, o, checked=False):
    (w, x, y, z), (px, py, pz) = cols
    n2 = w * w
    n2 += x * x
    n2 += y * y
    n2 += z * z
    if not checked and not (norm2_valid(n2) and math.isfinite(float(cols[1].sum()))):
        return False
    # unit q: scale u by 1/|q|, and w too (w appears linearly below)
    r = np.sqrt(n2, out=n2)
    np.divide(1.0, r, out=r)
    x = x * r
    y = y * r
    z = z * r
    w = w * r
    tx = y * pz
    tx -= z * py
    tx *= 2.0
    ty = z * px
    ty -= x * pz
    ty *= 2.0
    tz = x * py
    tz -= y * px
    tz *= 2.0
    for k, (pk, tk, a1, b1, a2, b2) in enumerate(((px, tx, y, tz, z, ty), (py, ty, z, tx, x, tz), (pz, tz, x, ty, y, tx))):
        ok = o[k]
        np.multiply(w, tk, out=ok)
        ok += pk
        ok += a1 * b1
        ok -= a2 * b2
    return True


def _rotate_kernel_checked(cols, o):
    return _rotate_kernel(cols, o, checked=True)


def quat_to_matrix(q) -> np.ndarray:
    r"""The rotation matrix ``R`` (..., 3, 3) of ``q``, for column vectors: ``p' = R p``.

    .. math::
        R(q) = \begin{bmatrix}
        1 - 2y^2 - 2z^2 & 2xy - 2wz & 2xz + 2wy \\
        2xy + 2wz & 1 - 2x^2 - 2z^2 & 2yz - 2wx \\
        2xz - 2wy & 2yz + 2wx & 1 - 2x^2 - 2y^2 \end{bmatrix}

    Note: the lecture's slide "Matrix form" prints the *transpose* of this
    matrix (``2xy + 2wz`` in the first row), i.e. the row-vector convention
    ``p'^T = p^T R``. With the column vectors used everywhere else in the
    lecture (``p' = R p``) the matrix is the one above; it agrees with
    :func:`quat_rotate`.

    Non-unit ``q`` is normalized: the products are scaled by ``2 / |q|^2``
    instead of dividing ``q`` first, which saves a pass over the array.

    >>> np.round(quat_to_matrix([1, 0, 0, 1]), 12) + 0.0       # 90 deg about z
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    f = quat_floats(q, "q", normalize=False)
    if f is not None:
        w, x, y, z = f
        s = 2.0 / (w * w + x * x + y * y + z * z)
        xs, ys, zs = x * s, y * s, z * s
        wx, wy, wz = w * xs, w * ys, w * zs
        xx, xy, xz = x * xs, x * ys, x * zs
        yy, yz, zz = y * ys, y * zs, z * zs
        return np.array([
            [1.0 - (yy + zz), xy - wz, xz + wy],
            [xy + wz, 1.0 - (xx + zz), yz - wx],
            [xz - wy, yz + wx, 1.0 - (xx + yy)],
        ])
    a = check_quat_shape(q, "q")
    out = _chunked(_to_matrix_kernel, [a.reshape(-1, 4)], 9)
    if out is None:
        a, _ = check_quat_norm2(a, "q")  # raises the precise error, or rescales huge entries
        out = _chunked(_to_matrix_kernel, [a.reshape(-1, 4)], 9)
    return out.reshape(a.shape[:-1] + (3, 3))


def _to_matrix_kernel(cols, o):
    w, x, y, z = cols[0]
    n2 = w * w
    n2 += x * x
    n2 += y * y
    n2 += z * z
    if not norm2_valid(n2):
        return False
    s = np.divide(2.0, n2, out=n2)
    xs, ys, zs = x * s, y * s, z * s
    xx, yy, zz = x * xs, y * ys, z * zs
    np.subtract(1.0, np.add(yy, zz, out=o[0]), out=o[0])
    np.subtract(1.0, np.add(xx, zz, out=o[4]), out=o[4])
    np.subtract(1.0, np.add(xx, yy, out=o[8]), out=o[8])
    # (i, j) flat index pairs of R[i, j] = p - r and R[j, i] = p + r
    for ij, ji, p, r in ((1, 3, np.multiply(x, ys, out=xx), w * zs),
                         (5, 7, np.multiply(y, zs, out=yy), w * xs),
                         (6, 2, np.multiply(z, xs, out=zz), w * ys)):
        np.subtract(p, r, out=o[ij])
        np.add(p, r, out=o[ji])
    return True


def matrix_to_quat(R) -> np.ndarray:
    r"""The canonical unit quaternion (``w >= 0``) of the rotation matrix ``R`` (..., 3, 3).

    Shepperd's method: of ``4w^2 = 1 + tr R``, ``4x^2 = 1 + 2R_{00} - tr R``,
    ``4y^2 = 1 + 2R_{11} - tr R``, ``4z^2 = 1 + 2R_{22} - tr R`` it takes the
    largest (always >= 1), so the square root and the division are well
    conditioned for every rotation, including 180 degree turns where ``w = 0``.
    The other three components come from the off-diagonal sums and
    differences (``4wx = R_{21} - R_{12}``, ``4xy = R_{10} + R_{01}``, ...).
    The result is normalized, which absorbs round-off in ``R``.

    ``R`` must be a rotation (``|R^T R - I| <= 1e-6``, ``det R = +1``), or
    ``ValueError`` is raised.

    >>> matrix_to_quat(np.diag([1.0, -1.0, -1.0]))   # 180 deg about x
    array([0., 1., 0., 0.])
    """
    rows = matrix_floats(R, "R")
    if rows is not None:
        return np.array(_matrix_to_quat_floats(rows))
    a = np.asarray(R, dtype=float)  # shape checked by matrix_floats
    out = _chunked(_from_matrix_kernel, [a.reshape(-1, 9)], 4)
    if out is None:
        check_matrix(a, "R")  # raises the precise error
        raise AssertionError("unreachable: the chunk check and check_matrix disagree")
    out = out.reshape(a.shape[:-2] + (4,))
    if (out[..., 0] == 0).any():
        _canonical(out)
    return out


def _from_matrix_kernel(cols, o):
    C = cols[0].reshape(3, 3, -1)
    err, reflection = rotation_defects(C)
    if not err <= ROTATION_TOL or reflection:
        return False
    if err > PROJECT_TOL:  # accepted but drifted: convert the nearest rotation, as check_matrix does
        C = nearest_rotation(C.transpose(2, 0, 1)).transpose(1, 2, 0)
    (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = C
    tr = r00 + r11
    tr += r22
    # K[i, j] = 4 q_i q_j for an exact rotation; row k = argmax K[k, k] is 4 q_k q, the best conditioned.
    # k = argmax of K[k, k] = argmax of (tr, r00, r11, r22), as running comparisons: the pivot is 3 where m3,
    # else 2 where m2, else 1 where m1, else 0 (np.argmax across rows and np.choose are much slower).
    m1 = r00 > tr
    best = np.maximum(tr, r00)
    m2 = r11 > best
    np.maximum(best, r11, out=best)
    m3 = r22 > best
    k00 = 1.0 + tr
    k11 = 2.0 * r00
    k11 += 1.0 - tr
    k22 = 2.0 * r11
    k22 += 1.0 - tr
    k33 = 2.0 * r22
    k33 += 1.0 - tr
    k01, k02, k03 = r21 - r12, r02 - r20, r10 - r01
    k12, k13, k23 = r10 + r01, r02 + r20, r21 + r12
    q0, q1, q2, q3 = (
        np.where(m3, K3, np.where(m2, K2, np.where(m1, K1, K0)))
        for K0, K1, K2, K3 in ((k00, k01, k02, k03), (k01, k11, k12, k13), (k02, k12, k22, k23), (k03, k13, k23, k33))
    )
    # Row k has the sign of q_k; fold the normalization and the w >= 0 sign into one scale.
    n = q0 * q0
    n += q1 * q1
    n += q2 * q2
    n += q3 * q3
    np.sqrt(n, out=n)
    np.copysign(n, q0, out=n)
    np.divide(1.0, n, out=n)
    for j, qj in enumerate((q0, q1, q2, q3)):
        np.multiply(qj, n, out=o[j])
    return True


def _matrix_to_quat_floats(rows):
    (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = rows
    tr = r00 + r11 + r22
    k = 0
    d = tr
    if r00 > d:
        k, d = 1, r00
    if r11 > d:
        k, d = 2, r11
    if r22 > d:
        k = 3
    if k == 0:
        q = (1.0 + tr, r21 - r12, r02 - r20, r10 - r01)
    elif k == 1:
        q = (r21 - r12, 1.0 + 2.0 * r00 - tr, r10 + r01, r02 + r20)
    elif k == 2:
        q = (r02 - r20, r10 + r01, 1.0 + 2.0 * r11 - tr, r21 + r12)
    else:
        q = (r10 - r01, r02 + r20, r21 + r12, 1.0 + 2.0 * r22 - tr)
    w, x, y, z = q
    n = _sqrt(w * w + x * x + y * y + z * z)
    return _canonical_floats(w / n, x / n, y / n, z / n)


class Quaternion:
    r"""A quaternion ``[w, x, y, z]`` with the notation of the slides, a thin layer over the functions.

    ``Quaternion(w, x, y, z)`` or ``Quaternion([w, x, y, z])``; ``Quaternion.pure(p)`` is ``[0, p]``.
    ``q1 * q2`` is the Hamilton product, ``q.conjugate()`` is ``q*``,
    ``q.inverse()`` is ``q* / |q|^2``, ``q.rotate(p)`` is ``q [0, p] q^{-1}``.
    Every method calls the functional API (:func:`quat_multiply`, ...), so
    there is one implementation. ``Quaternion`` objects can be passed to any
    function expecting a ``(4,)`` array (they implement ``__array__``).

    There is deliberately no ``==``: ``q`` and ``-q`` are the same rotation
    but different quaternions, and floats rarely compare equal. Use
    :meth:`isclose` (same rotation, up to sign) or compare ``.array``.

    >>> q1 = Quaternion.from_axis_angle([0, 0, 1], np.pi / 2)
    >>> q2 = Quaternion.from_axis_angle([1, 0, 0], np.pi / 2)
    >>> q3 = q2 * q1                     # first q1, then q2
    >>> np.round(q3.rotate([1, 0, 0]), 12) + 0.0
    array([0., 0., 1.])
    """

    __slots__ = ("_q",)
    # numpy defers binary operators to us (so ndarray * Quaternion is not an element-wise product);
    # np.asarray(q) still works through __array__.
    __array_ufunc__ = None

    def __init__(self, w=1.0, x=0.0, y=0.0, z=0.0):
        if np.ndim(w) > 0 and (x, y, z) == (0.0, 0.0, 0.0):
            # Quaternion([w, x, y, z]) or Quaternion(q_array): what a student tries first
            self._q = Quaternion.from_array(w)._q
            return
        self._q = check_shape([w, x, y, z], (4,), "Quaternion", "quaternion")

    @classmethod
    def from_array(cls, q) -> "Quaternion":
        """Wrap a ``(4,)`` array ``[w, x, y, z]`` (not normalized; zero allowed, as in the algebra)."""
        a = check_shape(q, (4,), "q", "quaternion")
        if a.shape != (4,):
            raise ValueError(f"Expected a single quaternion q with shape (4,), got {a.shape}")
        return cls._wrap(a)

    @classmethod
    def _wrap(cls, a) -> "Quaternion":
        obj = cls.__new__(cls)
        obj._q = a
        return obj

    @classmethod
    def pure(cls, p) -> "Quaternion":
        """The pure quaternion ``q_p = [0, p]`` of a point ``p`` (slide "Quaternion Rotation")."""
        v = check_vector(p, "p")
        if v.shape != (3,):
            raise ValueError(f"Expected a single point p with shape (3,), got {v.shape}")
        return cls._wrap(np.concatenate([[0.0], v]))

    @classmethod
    def identity(cls) -> "Quaternion":
        return cls._wrap(quat_identity())

    @classmethod
    def from_axis_angle(cls, axis, angle) -> "Quaternion":
        """``[cos(angle/2), sin(angle/2) r]`` for the unit axis ``r`` (canonical, ``w >= 0``)."""
        from .axis_angle import axis_angle_to_quat

        q = axis_angle_to_quat(axis, angle)
        if q.shape != (4,):
            raise ValueError(
                f"Expected one axis with shape (3,) and one angle for a Quaternion, got a batch of shape {q.shape[:-1]} "
                "(rotlib.axis_angle_to_quat converts batches)"
            )
        return cls._wrap(q)

    @classmethod
    def from_matrix(cls, R) -> "Quaternion":
        """The canonical quaternion of a rotation matrix (:func:`matrix_to_quat`)."""
        return cls.from_array(matrix_to_quat(R))

    @classmethod
    def from_expmap(cls, v) -> "Quaternion":
        """The quaternion of a rotation vector (:func:`rotlib.expmap_to_quat`)."""
        from .expmap import expmap_to_quat

        return cls.from_array(expmap_to_quat(v))

    @property
    def array(self) -> np.ndarray:
        """A copy of ``[w, x, y, z]`` as a numpy array of shape (4,)."""
        return self._q.copy()

    def __array__(self, dtype=None, copy=None):
        if copy is False:
            raise ValueError("Quaternion cannot be viewed as an array without copying")
        return self._q.astype(dtype) if dtype is not None else self._q.copy()

    def __len__(self) -> int:
        return 4

    def __iter__(self):
        return iter(self._q.tolist())

    w = property(lambda self: float(self._q[0]), doc="Scalar part.")
    x = property(lambda self: float(self._q[1]), doc="First vector component.")
    y = property(lambda self: float(self._q[2]), doc="Second vector component.")
    z = property(lambda self: float(self._q[3]), doc="Third vector component.")

    @property
    def vector(self) -> np.ndarray:
        """The vector part ``v = [x, y, z]``."""
        return self._q[1:].copy()

    def __mul__(self, other):
        if isinstance(other, Quaternion):
            return Quaternion._wrap(quat_multiply(self._q, other._q))
        if isinstance(other, (int, float, np.integer, np.floating)):
            return Quaternion.from_array(self._q * float(other))
        return NotImplemented

    def __rmul__(self, other):
        if isinstance(other, (int, float, np.integer, np.floating)):
            return Quaternion.from_array(self._q * float(other))
        return NotImplemented

    def __neg__(self) -> "Quaternion":
        return Quaternion._wrap(-self._q)

    def __abs__(self) -> float:
        return self.norm()

    def norm(self) -> float:
        """``|q| = sqrt(w^2 + x^2 + y^2 + z^2)``."""
        return float(np.sqrt(np.dot(self._q, self._q)))

    def conjugate(self) -> "Quaternion":
        """``q* = [w, -v]``."""
        return Quaternion._wrap(quat_conjugate(self._q))

    def inverse(self) -> "Quaternion":
        """``q^{-1} = q* / |q|^2`` (not the slide's ``q* / |q|``, which fails for non-unit ``q``)."""
        return Quaternion._wrap(quat_inverse(self._q))

    def normalized(self) -> "Quaternion":
        """``q / |q|``."""
        return Quaternion._wrap(quat_normalize(self._q))

    def canonical(self) -> "Quaternion":
        """The same rotation with ``w >= 0``."""
        return Quaternion._wrap(quat_canonical(self._q))

    def rotate(self, v) -> np.ndarray:
        """Rotate vector(s) ``v`` (..., 3): ``q [0, v] q^{-1}`` (normalizing ``q``)."""
        return quat_rotate(self._q, v)

    def to_matrix(self) -> np.ndarray:
        """The 3x3 rotation matrix for column vectors, ``p' = R p``."""
        return quat_to_matrix(self._q)

    def to_axis_angle(self):
        """``(axis, angle)`` with angle in [0, pi] (:func:`rotlib.quat_to_axis_angle`)."""
        from .axis_angle import quat_to_axis_angle

        return quat_to_axis_angle(self._q)

    def to_expmap(self) -> np.ndarray:
        """The rotation vector (:func:`rotlib.quat_to_expmap`)."""
        from .expmap import quat_to_expmap

        return quat_to_expmap(self._q)

    def isclose(self, other, atol: float = 1e-9) -> bool:
        """True if ``self`` and ``other`` are the same *rotation*: equal up to sign and normalization."""
        a = quat_normalize(self._q)
        b = quat_normalize(other)
        return bool(min(np.abs(a - b).max(), np.abs(a + b).max()) <= atol)

    def __eq__(self, other):
        raise TypeError(
            "Quaternion does not define ==: q and -q are the same rotation. "
            "Use q1.isclose(q2) (same rotation) or np.allclose(q1.array, q2.array)."
        )

    __hash__ = None

    def __repr__(self) -> str:
        def fmt(v: float) -> str:
            s = f"{v:.4f}".rstrip("0").rstrip(".")
            return "0" if s in ("-0", "") else s

        w, x, y, z = self._q.tolist()
        text = f"Quaternion(w={fmt(w)}, x={fmt(x)}, y={fmt(y)}, z={fmt(z)})"
        n = math.sqrt(w * w + x * x + y * y + z * z)
        vn = math.sqrt(x * x + y * y + z * z)
        angle = 2.0 * math.degrees(math.atan2(vn, abs(w)))
        if n == 0:
            comment = "zero quaternion, no rotation"
        elif vn <= 1e-12 * n:
            comment = "identity rotation" if abs(n - 1) < 1e-9 else f"|q| = {n:.4g}, no rotation"
        else:
            sgn = 1.0 if w >= 0 else -1.0
            axis = ", ".join(fmt(sgn * c / vn) for c in (x, y, z))
            comment = f"{angle:.1f}° about [{axis}]"
            if abs(n - 1) > 1e-9:
                comment += f", |q| = {n:.4g}"
        return f"{text}  # {comment}"
