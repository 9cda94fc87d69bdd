r"""Measuring and sampling rotations: angular distance, angular velocity, uniform random rotations, the mean.

Conventions: quaternions ``[w, x, y, z]`` ``(..., 4)``, normalized first; all
results are invariant under ``q -> -q`` (the double cover), so a quaternion
and its negative give the same distance, velocity and mean.

Example
-------
>>> import numpy as np
>>> q = random_quat(1000, rng=0)
>>> d = angular_distance(q, -q)          # q and -q are the same rotation
>>> bool(np.max(d) < 1e-15)
True
"""

from __future__ import annotations

import numpy as np

from ._validation import check_quat, check_shape, check_t
from .expmap import quat_to_expmap
from ._kernels import canonical as _canonical, quat_product, rotation_angle, vector_norm
from .quaternion import quat_multiply

__all__ = ["angular_distance", "angular_velocity", "random_quat", "quat_mean"]


def angular_distance(q1, q2) -> np.ndarray:
    r"""The angle (radians, in [0, pi]) of the rotation that takes ``q1`` to ``q2``.

    With ``r = q1^{-1} q2 = [w, v]``: ``angle = 2 atan2(|v|, |w|)``. The
    ``|w|`` makes it sign-invariant (``q2`` and ``-q2`` give the same), and
    ``atan2`` keeps full relative precision near 0, where
    ``2 arccos(|q1 . q2|)`` returns ~1e-8 for equal inputs. Broadcasts.

    Parameters
    ----------
    q1, q2 : array_like, shape (..., 4)
        Quaternions ``[w, x, y, z]``, any non-zero norm (normalized first);
        leading dimensions broadcast.

    Returns
    -------
    angle : numpy.float64 or ndarray, shape (...)
        Radians in [0, pi]; a numpy float for two single quaternions.

    Raises
    ------
    ValueError
        If a quaternion is zero or not finite, a last dimension is not 4, or
        the leading dimensions do not broadcast.

    Examples
    --------
    >>> import numpy as np
    >>> round(float(angular_distance([1, 0, 0, 0], [np.cos(0.3), np.sin(0.3), 0, 0])), 12)
    0.6
    """
    a = check_quat(q1, "q1")
    b = check_quat(q2, "q2")
    if a.ndim == 1 and b.ndim == 1:
        w1, x1, y1, z1 = a.tolist()
        w, x, y, z = quat_product(w1, -x1, -y1, -z1, *b.tolist())  # conj(q1) q2, the product of quat_multiply
        return np.float64(rotation_angle(w, vector_norm(x, y, z)))
    conj = a * np.array([1.0, -1.0, -1.0, -1.0])
    r = quat_multiply(conj, b)
    return rotation_angle(r[..., 0], vector_norm(r[..., 1], r[..., 2], r[..., 3]))


def angular_velocity(qs, dt, frame: str = "world") -> np.ndarray:
    r"""Angular velocity between consecutive samples ``qs`` ``(..., N, 4)`` -> ``(..., N-1, 3)``.

    ``omega_k = log(Delta_k) / dt_k`` with the rotation vector (:func:`rotlib.quat_to_expmap`,
    the short way, ``|.| <= pi``) of

    - ``frame="world"`` (default, the fixed frame, as :func:`rotlib.euler_jacobian`):
      ``Delta_k = q_{k+1} q_k^{-1}``, so ``q_{k+1} = exp(omega_k dt) q_k``;
    - ``frame="body"`` (the moving frame): ``Delta_k = q_k^{-1} q_{k+1}``, so
      ``q_{k+1} = q_k exp(omega_k dt)``.

    This is the constant angular velocity that carries ``q_k`` to
    ``q_{k+1}`` in ``dt`` (exact for slerp samples). ``dt`` is a positive
    scalar or an array broadcasting against ``(..., N-1)``.

    Parameters
    ----------
    qs : array_like, shape (..., N, 4)
        ``N >= 2`` samples along the second-to-last axis, any non-zero norm
        (normalized first); their signs do not matter.
    dt : float or array_like
        The time between consecutive samples, positive: a scalar or an array
        that broadcasts against ``(..., N-1)``.
    frame : {"world", "body"}, optional
        The frame ``omega`` is expressed in (default ``"world"``).

    Returns
    -------
    omega : ndarray, shape (..., N-1, 3)
        Angular velocities in radians per unit of ``dt``, one per interval.

    Raises
    ------
    ValueError
        If ``qs`` has fewer than 2 samples, a zero or non-finite quaternion or
        a last dimension other than 4; if some ``dt <= 0`` or ``dt`` does not
        broadcast against the intervals; if ``frame`` is neither "world" nor "body".

    Examples
    --------
    >>> import numpy as np
    >>> qs = [[1, 0, 0, 0], [np.cos(0.05), 0, 0, np.sin(0.05)]]   # 0.1 rad about z
    >>> np.round(angular_velocity(qs, 0.1), 12) + 0.0
    array([[0., 0., 1.]])
    """
    q = check_quat(qs, "qs")
    if q.ndim < 2 or q.shape[-2] < 2:
        raise ValueError(f"Expected qs with shape (..., N, 4) and N >= 2 samples, got {q.shape}")
    d = check_t(dt, "dt", "time step")
    if np.any(d <= 0):
        raise ValueError(
            f"Expected dt > 0 (the time between samples), got {d.tolist() if d.size <= 8 else 'array'}"
        )
    if frame not in ("world", "body"):
        raise ValueError(f"Expected frame 'world' or 'body', got {frame!r}")
    prev, nxt = q[..., :-1, :], q[..., 1:, :]
    conj = np.array([1.0, -1.0, -1.0, -1.0])
    delta = quat_multiply(nxt, prev * conj) if frame == "world" else quat_multiply(prev * conj, nxt)
    try:
        return quat_to_expmap(delta) / d[..., None]
    except ValueError:
        raise ValueError(
            f"Expected dt to broadcast against the {q.shape[-2] - 1} intervals, got shape {d.shape}"
        ) from None


def _as_generator(rng):
    if rng is None:
        return np.random.default_rng()
    if isinstance(rng, (int, np.integer)):
        return np.random.default_rng(int(rng))
    if hasattr(rng, "standard_normal"):
        return rng
    raise ValueError(f"Expected rng to be None, an int seed or a numpy Generator, got {type(rng).__name__}")


def random_quat(shape=(), rng=None) -> np.ndarray:
    r"""Uniformly distributed random rotations (Haar measure on SO(3)) as canonical quaternions.

    Four independent standard normals, normalized: the Gaussian is
    rotation-invariant, so the direction is uniform on the 4D unit sphere,
    which is the uniform distribution of rotations. The rotation angle
    ``theta`` then has the density ``(1 - cos theta) / pi`` on [0, pi]
    (cumulative ``(theta - sin theta) / pi``): small rotations are rare.

    ``shape`` is an int or tuple (result ``shape + (4,)``); ``rng`` is
    ``None``, an int seed, or a ``numpy.random.Generator``.

    Parameters
    ----------
    shape : int or tuple of int, optional
        The batch shape; ``()`` (the default) is one rotation.
    rng : None, int or numpy.random.Generator, optional
        ``None`` (the default) draws from a fresh ``numpy.random.default_rng()``;
        an int is a seed (reproducible).

    Returns
    -------
    q : ndarray, shape shape + (4,)
        Unit quaternions, canonical (``w >= 0``).

    Raises
    ------
    ValueError
        If ``shape`` is not an int or a tuple of non-negative ints (a string
        such as ``"a"`` or a non-integer size such as ``2.7`` is rejected), or
        ``rng`` is not one of the accepted kinds.

    Examples
    --------
    >>> random_quat(3, rng=1).shape
    (3, 4)
    """
    shape = check_shape(shape)
    gen = _as_generator(rng)
    g = gen.standard_normal(shape + (4,))
    n = np.sqrt(np.sum(g * g, axis=-1, keepdims=True))
    while np.any(n < 1e-12):  # probability ~1e-48 per sample, but never divide by 0
        bad = (n < 1e-12)[..., 0]
        g[bad] = gen.standard_normal((int(bad.sum()), 4))
        n = np.sqrt(np.sum(g * g, axis=-1, keepdims=True))
    return _canonical(g / n)


def quat_mean(qs, weights=None) -> np.ndarray:
    r"""The (weighted) mean rotation of ``qs`` ``(..., N, 4)``, Markley's method -> ``(..., 4)``.

    The mean is the unit eigenvector of the largest eigenvalue of
    ``M = sum_i w_i q_i q_i^T`` (Markley et al. 2007, "Averaging
    quaternions"): it minimizes the weighted sum of squared chordal
    distances ``|R - R_i|_F^2``. ``M`` is the same for ``q_i`` and ``-q_i``, so
    the mean does not depend on the signs. Returned canonical (``w >= 0``).
    ``weights`` ``(..., N)`` must be non-negative with a positive sum.

    Parameters
    ----------
    qs : array_like, shape (..., N, 4)
        ``N >= 1`` quaternions along the second-to-last axis, any non-zero
        norm (normalized first), either sign.
    weights : array_like, shape (..., N), optional
        Non-negative weights with a positive sum over ``N``, broadcast to
        ``qs.shape[:-1]``; ``None`` (the default) weighs all equally.

    Returns
    -------
    q : ndarray, shape (..., 4)
        The mean, a unit quaternion with ``w >= 0``.

    Raises
    ------
    ValueError
        If ``qs`` is not of shape (..., N, 4) with ``N >= 1`` or holds a zero or
        non-finite quaternion; if ``weights`` does not broadcast to
        ``qs.shape[:-1]``, has a negative entry or sums to zero.

    Examples
    --------
    >>> import numpy as np
    >>> q = quat_mean([[1, 0, 0, 0], [np.cos(0.2), np.sin(0.2), 0, 0], [-np.cos(0.1), -np.sin(0.1), 0, 0]])
    >>> np.round(q, 6) + 0.0
    array([0.995004, 0.099833, 0.      , 0.      ])
    """
    q = check_quat(qs, "qs")
    if q.ndim < 2 or q.shape[-2] < 1:
        raise ValueError(f"Expected qs with shape (..., N, 4) and N >= 1, got {q.shape}")
    if weights is None:
        M = np.einsum("...ni,...nj->...ij", q, q)
    else:
        w = check_t(weights, "weights", "weights")
        try:
            w = np.broadcast_to(w, q.shape[:-1])
        except ValueError:
            raise ValueError(
                f"Expected weights with shape {q.shape[:-1]} (one per quaternion), got {w.shape}"
            ) from None
        if np.any(w < 0):
            raise ValueError("Expected non-negative weights, got a negative weight")
        if np.any(np.sum(w, axis=-1) <= 0):
            raise ValueError("Expected weights with a positive sum, got all zero")
        M = np.einsum("...n,...ni,...nj->...ij", w, q, q)
    _, vecs = np.linalg.eigh(M)
    return _canonical(np.ascontiguousarray(vecs[..., :, -1]))
