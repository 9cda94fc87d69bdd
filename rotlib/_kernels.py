r"""Numeric kernels shared by the representations: the floor below quaternion.py, axis_angle.py, expmap.py, ...

Two kinds of helpers live here, so that each formula is written once:

- **Component formulas** (``quat_product``, ``quat_matrix_entries``,
  ``rotate_entries``, ``rodrigues_entries``, ``shepperd_row``,
  ``vector_norm``, ``rotation_angle``, ``slerp_weights``) take the components
  of a rotation as Python floats *or* numpy arrays and return components; the
  same expression serves the single-rotation fast path (plain floats, what a
  slider callback calls 60 times a second) and a batch (arrays broadcast).
- **Small-angle series** (``sinc_series``, ``cosc_series``, ``half_sinc_series``,
  ``slerp_weight_series``), each in one place, with the threshold below which
  it replaces the exact ratio.

and, for big batches, the chunked component-major machinery (``chunked``,
``flat``) with the in-place twins of three component formulas, kept only
because the benchmark shows their saved allocations pay (``quat_matrix_into``,
``rotate_into``, ``rodrigues_into``; each says what it saves), Shepperd's
pivot choice for floats (``shepperd_floats``, on ``shepperd_row``) and for
arrays (``shepperd_into``, the same entries written out, which the benchmark
shows pays), plus the canonical sign ``w >= 0``
(``canonical``, ``canonical_floats``). ``tests/test_float_array_pairs.py``
pins every float path to its array path, and every ``*_into`` kernel to its
tuple formula.

Conventions: quaternions ``[w, x, y, z]`` (scalar first, Hamilton product),
matrices for column vectors (``p' = R p``), entries row-major. Nothing here
validates input: callers pass checked values (:mod:`rotlib._validation`).
This module imports numpy alone.
"""

from __future__ import annotations

import math

import numpy as np

# ---------------------------------------------------------------------- component formulas


def quat_product(w1, x1, y1, z1, w2, x2, y2, z2):
    r"""The Hamilton product ``q1 q2`` component-wise: ``[w1 w2 - v1.v2, w1 v2 + w2 v1 + v1 x v2]``."""
    return (
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
    )


def quat_matrix_entries(w, x, y, z, s):
    r"""The nine entries (row-major) of the rotation matrix of ``q``, with ``s = 2 / |q|^2``.

    ``R = I + 2w [v]_x + 2 [v]_x^2`` for unit q: ``R_00 = 1 - s (y^2 + z^2)``,
    ``R_01 = s (xy - wz)``, ...; scaling the products by ``s`` instead of
    dividing ``q`` first normalizes non-unit input for free.
    """
    xs, ys, zs = x * s, y * s, z * s
    wx, wy, wz = w * xs, w * ys, w * zs
    xx, xy, xz = x * xs, x * ys, x * zs
    yy, yz, zz = y * ys, y * zs, z * zs
    return (
        1.0 - (yy + zz), xy - wz, xz + wy,
        xy + wz, 1.0 - (xx + zz), yz - wx,
        xz - wy, yz + wx, 1.0 - (xx + yy),
    )


def rotate_entries(w, x, y, z, px, py, pz):
    r"""``q [0, p] q^{-1}`` for a *unit* q as ``p + w t + u x t``, ``t = 2 u x p`` (``u = (x, y, z)``)."""
    tx = 2.0 * (y * pz - z * py)
    ty = 2.0 * (z * px - x * pz)
    tz = 2.0 * (x * py - y * px)
    return (
        px + w * tx + (y * tz - z * ty),
        py + w * ty + (z * tx - x * tz),
        pz + w * tz + (x * ty - y * tx),
    )


def rodrigues_entries(x, y, z, A, B):
    r"""The nine entries (row-major) of ``R = I + A K + B K^2``, ``K = [u]_x``.

    ``K^2 = u u^T - |u|^2 I``, so ``R_00 = 1 - B (u_y^2 + u_z^2)`` (the sum of
    the other two squares, not ``|u|^2 - u_x^2``: no cancellation near the
    identity) and ``R_ij = B u_i u_j -+ A u_k``. Axis-angle: unit ``u``,
    ``A = sin t``, ``B = 1 - cos t``; exponential map: ``u = v``,
    ``A = sin t / t``, ``B = (1 - cos t) / t^2``. The batched kernels evaluate
    the same expression in place (:func:`rodrigues_into`).
    """
    Bx, By, Bz = B * x, B * y, B * z
    xx, yy, zz = Bx * x, By * y, Bz * z
    Bxy, Byz, Bzx = Bx * y, By * z, Bz * x
    Ax, Ay, Az = A * x, A * y, A * z
    return (
        1.0 - (yy + zz), Bxy - Az, Bzx + Ay,
        Bxy + Az, 1.0 - (xx + zz), Byz - Ax,
        Bzx - Ay, Byz + Ax, 1.0 - (xx + yy),
    )


def shepperd_row(k, r00, r01, r02, r10, r11, r12, r20, r21, r22, tr):
    r"""Row ``k`` of Shepperd's ``K = 4 q q^T`` from the rotation matrix entries (``tr = r00 + r11 + r22``).

    ``K_00 = 1 + tr``, ``K_ii = 1 + 2 R_{i-1,i-1} - tr``, ``K_0i`` the
    differences ``R_21 - R_12, R_02 - R_20, R_10 - R_01`` and ``K_ij`` (i, j >= 1)
    the sums ``R_10 + R_01, R_02 + R_20, R_21 + R_12``. Row ``k`` is ``4 q_k q``:
    the quaternion up to scale and sign, best conditioned for the largest
    ``K_kk`` (:func:`shepperd_floats`, :func:`shepperd_into` pick it).
    """
    if k == 0:
        return 1.0 + tr, r21 - r12, r02 - r20, r10 - r01
    if k == 1:
        return r21 - r12, 1.0 + 2.0 * r00 - tr, r10 + r01, r02 + r20
    if k == 2:
        return r02 - r20, r10 + r01, 1.0 + 2.0 * r11 - tr, r21 + r12
    return r10 - r01, r02 + r20, r21 + r12, 1.0 + 2.0 * r22 - tr


def vector_norm(x, y, z):
    """``|(x, y, z)|`` with hypot (no underflow of the squares of components below ~1e-154)."""
    if type(x) is float:  # (exactly float: a numpy scalar takes the numpy path and stays one)
        return math.hypot(x, y, z)
    return np.hypot(np.hypot(x, y), z)


def rotation_angle(w, vnorm):
    r"""The rotation angle ``2 atan2(|v|, |w|)`` in [0, pi] of ``q = [w, v]`` (any norm, either sign).

    ``atan2`` keeps full relative accuracy at every angle (``2 arccos(w)`` loses
    half the digits near 0); ``|w|`` makes ``q`` and ``-q`` give the same angle.
    """
    if type(vnorm) is float:
        return 2.0 * math.atan2(vnorm, abs(w))
    return 2.0 * np.arctan2(vnorm, np.abs(w))


def slerp_weights(t, theta):
    r"""Slerp's weights ``(sin((1-t) theta) / sin theta, sin(t theta) / sin theta)``.

    Below :data:`SLERP_SMALL_ANGLE` both come from :func:`slerp_weight_series`
    (finite for coinciding end points). Floats or arrays (``t`` and ``theta``
    broadcast).
    """
    if type(theta) is float:  # (then t is a float too: the single-pair path)
        if theta < SLERP_SMALL_ANGLE:
            return slerp_weight_series(1.0 - t, theta), slerp_weight_series(t, theta)
        s = math.sin(theta)
        return math.sin((1.0 - t) * theta) / s, math.sin(t * theta) / s
    small = theta < SLERP_SMALL_ANGLE
    if np.all(small):
        return slerp_weight_series(1.0 - t, theta), slerp_weight_series(t, theta)
    s = np.sin(theta)
    some_small = np.any(small)
    if some_small:
        s = np.where(small, 1.0, s)  # (no 0/0 where the series takes over)
    s0 = np.sin((1.0 - t) * theta) / s
    s1 = np.sin(t * theta) / s
    if some_small:
        s0 = np.where(small, slerp_weight_series(1.0 - t, theta), s0)
        s1 = np.where(small, slerp_weight_series(t, theta), s1)
    return s0, s1


# ---------------------------------------------------------------------- small-angle series

#: Below this angle (radians) the exponential map's ratios use their series (first omitted term ~t^6/5040 < 1e-27).
SMALL_ANGLE = 1e-4
#: Below this angle between slerp's end points sin(k theta)/sin(theta) uses its series (next term ~theta^4 < 1e-24).
SLERP_SMALL_ANGLE = 1e-6


def sinc_series(t2):
    """``sin t / t`` from ``t^2`` for small t: ``1 - t^2/6 + t^4/120``."""
    return 1.0 - t2 / 6.0 + t2 * t2 / 120.0


def cosc_series(t2):
    """``(1 - cos t) / t^2`` from ``t^2`` for small t: ``1/2 - t^2/24 + t^4/720``."""
    return 0.5 - t2 / 24.0 + t2 * t2 / 720.0


def half_sinc_series(t2):
    """``sin(t/2) / t`` from ``t^2`` for small t: ``1/2 - t^2/48 + t^4/3840``."""
    return 0.5 - t2 / 48.0 + t2 * t2 / 3840.0


def slerp_weight_series(k, theta):
    """``sin(k theta) / sin(theta)`` for small theta: ``k (1 + (1 - k^2) theta^2 / 6)``."""
    return k * (1.0 + (1.0 - k * k) * (theta * theta / 6.0))


# ---------------------------------------------------------------------- canonical sign


def canonical(a: np.ndarray) -> np.ndarray:
    """Flip (in place) the quaternions of ``a`` that are not canonical (``w >= 0``; at ``w = 0`` the first non-zero of x, y, z > 0)."""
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


def canonical_floats(w, x, y, z):
    """:func:`canonical` for one quaternion given as four Python floats."""
    if w < 0 or (w == 0 and (x < 0 or (x == 0 and (y < 0 or (y == 0 and z < 0))))):
        return -w, -x, -y, -z
    return w, x, y, z


# ---------------------------------------------------------------------- chunked batches

#: Rotations per chunk in the batched kernels: the temporaries of one chunk stay in the CPU cache.
CHUNK = 8192


def chunked(kernel, inputs, width: int):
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


def flat(a: np.ndarray, shape: tuple, k: int) -> np.ndarray:
    """``a`` broadcast to the batch ``shape`` and flattened to (n, k) (a copy only when broadcasting)."""
    if a.shape[:-1] != shape:
        a = np.broadcast_to(a, shape + (k,))
    return a.reshape(-1, k)


def rodrigues_into(x, y, z, A, B, o) -> None:
    """:func:`rodrigues_entries` evaluated in place into the rows of ``o`` (9, m).

    The same expression, with the temporaries reused: at N = 10^3 the
    allocations of the tuple form cost more than the arithmetic.
    """
    Bx, By, Bz = B * x, B * y, B * z
    # B u_i^2 go into rows 1, 2, 3 for now (overwritten by the off-diagonal entries below): no allocation
    xx, yy, zz = np.multiply(Bx, x, out=o[1]), np.multiply(By, y, out=o[2]), np.multiply(Bz, z, out=o[3])
    for k, (p, r) in ((0, (yy, zz)), (4, (xx, zz)), (8, (xx, yy))):
        np.add(p, r, out=o[k])
        np.subtract(1.0, o[k], out=o[k])
    Ax, Ay, Az = A * x, A * y, A * z
    for ij, ji, p, r in ((1, 3, np.multiply(Bx, y, out=Bx), Az),
                         (5, 7, np.multiply(By, z, out=By), Ax),
                         (6, 2, np.multiply(Bz, x, out=Bz), Ay)):
        np.subtract(p, r, out=o[ij])
        np.add(p, r, out=o[ji])


def quat_matrix_into(w, x, y, z, s, o) -> None:
    """:func:`quat_matrix_entries` evaluated in place into the rows of ``o`` (9, m); ``s = 2 / |q|^2``.

    The same expression with the temporaries reused: the tuple form's
    allocations cost ~20% at N = 10^3 in ``bench_rotlib.py`` (quaternion -> matrix).
    """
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


def rotate_into(w, x, y, z, px, py, pz, o) -> None:
    """:func:`rotate_entries` (unit q) evaluated in place into the rows of ``o`` (3, m).

    The same expression, ``p + w t + u x t`` with ``t = 2 u x p``, with
    in-place updates: the tuple form's temporaries cost more than the
    arithmetic at N = 10^3 in ``bench_rotlib.py`` (rotate vectors).
    """
    tx = y * pz
    tx -= z * py
    tx *= 2.0
    ty = z * px
    ty -= x * pz
    ty *= 2.0
    tz = x * py
    tz -= y * px
    tz *= 2.0
    for k, (pk, tk, a1, b1, a2, b2) in enumerate(((px, tx, y, tz, z, ty), (py, ty, z, tx, x, tz),
                                                   (pz, tz, x, ty, y, tx))):
        ok = o[k]
        np.multiply(w, tk, out=ok)
        ok += pk
        ok += a1 * b1
        ok -= a2 * b2


def shepperd_floats(rows):
    """Shepperd's matrix -> quaternion for one matrix given as three rows of Python floats: the canonical unit quaternion, as four floats."""
    (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = rows
    tr = r00 + r11 + r22
    # k = argmax of K[k, k] = argmax of (tr, r00, r11, r22)
    k = 0
    d = tr
    if r00 > d:
        k, d = 1, r00
    if r11 > d:
        k, d = 2, r11
    if r22 > d:
        k = 3
    w, x, y, z = shepperd_row(k, r00, r01, r02, r10, r11, r12, r20, r21, r22, tr)
    n = math.sqrt(w * w + x * x + y * y + z * z)
    return canonical_floats(w / n, x / n, y / n, z / n)


def shepperd_into(C, o) -> None:
    """Shepperd's matrix -> quaternion for the rotation matrices ``C`` (3, 3, m), into the rows of ``o`` (4, m).

    The entries of ``K`` (:func:`shepperd_row`'s, written out here so that the
    six off-diagonals are computed once), then per column the row of the
    largest ``K_kk``, normalized with the sign that makes ``w >= 0`` (the
    ``w = 0`` tie is left to :func:`canonical`).
    """
    (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = C
    tr = r00 + r11
    tr += r22
    # k = argmax of (tr, r00, r11, r22), as running comparisons: the pivot is 3 where m3, else 2 where m2,
    # else 1 where m1, else 0 (np.argmax across rows and np.choose are much slower).
    m1 = r00 > tr
    best = np.maximum(tr, r00)
    m2 = r11 > best
    np.maximum(best, r11, out=best)
    m3 = r22 > best
    # The ten distinct entries of K (shepperd_row's formulas, each once: calling shepperd_row for the four rows
    # computes the six off-diagonals twice, 7% slower at N = 10^3 in bench_rotlib.py's matrix -> quaternion).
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
