"""Input validation for rotlib, in one place.

Every public function passes its arguments through one of the ``check_*``
helpers below before doing any math, so that bad input fails early with a
``ValueError`` that names the argument, the defect and what was expected,
instead of a silent wrong answer or a broadcasting error deep inside numpy.

Each helper returns the argument as a float ``ndarray`` so callers can use it
directly. They are deliberately cheap: the single-rotation path of a slider
callback goes through them 60 times a second. For that path the ``*_floats``
helpers return plain Python floats for a single quaternion / vector / matrix
(and ``None`` for batched input), with exactly the same checks and messages.
"""

from __future__ import annotations

import math

import numpy as np

#: Tolerance for "is this a rotation matrix": ||R^T R - I|| (max-abs) and |det R - 1|.
ROTATION_TOL = 1e-6
#: A matrix accepted as a rotation but with ||R^T R - I|| above this is replaced by the nearest
#: rotation before any conversion (round-off of a few products stays below it, drift does not).
PROJECT_TOL = 1e-13
#: Quaternions with a norm below this are treated as zero (no rotation is meant).
QUAT_ZERO_TOL = 1e-12

_EULER_LETTERS = frozenset("xyz")
_ONES4 = np.ones(4)
_isfinite = math.isfinite


def _as_float_array(x, name: str) -> np.ndarray:
    if type(x) is np.ndarray and x.dtype == np.float64:
        return x
    try:
        return _to_float_array(x, name)
    except _Raised as wrapped:
        raise wrapped.args[0] from None


def _to_float_array(x, name: str) -> np.ndarray:
    try:
        a = np.asarray(x)
        if a.dtype.kind in "USVMc":  # numpy would parse "90" as 90.0 and drop imaginary parts
            raise TypeError(f"dtype {a.dtype}")
        if a.dtype == object and any(v is None for v in (a.ravel().tolist() if a.ndim else [a.item()])):
            where = "" if a.ndim == 0 else f" inside an array of shape {a.shape}"
            return _raise(ValueError(f"Expected {name} to be numeric, got None{where}"))
        a = a.astype(float, copy=False)
    except OverflowError:  # a Python int beyond the float range (10**400): numpy cannot convert it
        raise ValueError(f"Expected {name} within the float range (|x| < 1.8e308), got an integer too large "
                         "to convert to float") from None
    except (TypeError, ValueError) as exc:
        raise ValueError(f"Expected {name} to be numeric array-like, got {type(x).__name__}: {exc}") from None
    return a


class _Raised(Exception):
    """Carries an error out of _as_float_array's try block without its generic rewording."""


def _raise(exc):
    raise _Raised(exc)


def _check_finite(a: np.ndarray, name: str, what: str) -> None:
    # NaN and inf make the sum non-finite (one reduction, no boolean temporary); an overflowing sum of
    # finite entries is told apart by the exact test
    if not _isfinite(a.sum()) and not np.isfinite(a).all():
        raise ValueError(f"Expected finite {what} for {name}, got NaN or inf in {a.tolist() if a.size <= 16 else 'array'}")


def _shape_error(a: np.ndarray, trailing: tuple[int, ...], name: str, what: str) -> ValueError:
    dims = ", ".join(str(d) for d in trailing)
    return ValueError(f"Expected {what} {name} with shape (..., {dims}), got {a.shape}")


def check_shape(x, trailing: tuple[int, ...], name: str, what: str) -> np.ndarray:
    """Return ``x`` as a finite float array whose shape ends with ``trailing``.

    >>> check_shape([1, 2, 3], (3,), "v", "vector").shape
    (3,)
    """
    a = _as_float_array(x, name)
    n = len(trailing)
    if a.ndim < n or a.shape[a.ndim - n:] != trailing:
        raise _shape_error(a, trailing, name, what)
    _check_finite(a, name, what)
    return a


def check_vector(v, name: str = "v") -> np.ndarray:
    """A finite ``(..., 3)`` vector array."""
    return check_shape(v, (3,), name, "vector")


def check_angle(theta, name: str = "angle") -> np.ndarray:
    """A finite scalar or array of angles in radians."""
    a = _as_float_array(theta, name)
    _check_finite(a, name, "angle")
    return a


def angle_float(theta, name: str = "angle"):
    """A single finite angle as a Python float, or ``None`` if ``theta`` is an array.

    The fast path of the single-rotation functions; same checks as :func:`check_angle`.
    """
    if type(theta) is float or type(theta) is int:
        try:
            f = float(theta)
        except OverflowError:
            raise ValueError(f"Expected {name} within the float range (|x| < 1.8e308), got an integer too "
                             "large to convert to float") from None
    else:
        a = _as_float_array(theta, name)
        if a.ndim != 0:
            return None
        f = float(a)
    if not _isfinite(f):
        raise ValueError(f"Expected finite angle for {name}, got {f}")
    return f


def _zero_axis_error(name: str) -> ValueError:
    return ValueError(f"Expected non-zero rotation {name}, got a zero vector (a rotation axis needs a direction)")


def check_axis(axis, name: str = "axis") -> np.ndarray:
    """A finite, non-zero ``(..., 3)`` axis, returned normalized to unit length."""
    a = check_vector(axis, name)
    with np.errstate(over="ignore"):
        n = np.sqrt(np.sum(a * a, axis=-1, keepdims=True))
    if (n < QUAT_ZERO_TOL).any():
        raise _zero_axis_error(name)
    if not np.isfinite(n).all():  # overflow of huge but finite entries: rescale first
        a = a / np.abs(a).max(axis=-1, keepdims=True)
        n = np.sqrt(np.sum(a * a, axis=-1, keepdims=True))
    return a / n


def vector_floats(v, name: str = "v"):
    """A single finite vector as three Python floats, or ``None`` for batched input."""
    a = _as_float_array(v, name)
    if a.shape != (3,):
        if a.ndim < 1 or a.shape[-1] != 3:
            raise _shape_error(a, (3,), name, "vector")
        return None
    x, y, z = a.tolist()
    if not (_isfinite(x) and _isfinite(y) and _isfinite(z)):
        raise ValueError(f"Expected finite vector for {name}, got NaN or inf in {[x, y, z]}")
    return x, y, z


def axis_floats(axis, name: str = "axis"):
    """A single non-zero axis as three Python floats of unit length, or ``None`` for batched input."""
    f = vector_floats(axis, name)
    if f is None:
        return None
    x, y, z = f
    n = math.sqrt(x * x + y * y + z * z)
    if n < QUAT_ZERO_TOL:
        raise _zero_axis_error(name)
    if not _isfinite(n):
        return tuple(check_axis(f, name).tolist())
    return x / n, y / n, z / n


def _zero_quat_error(name: str) -> ValueError:
    return ValueError(f"Expected non-zero quaternion {name}, got a zero quaternion (it represents no rotation)")


def check_quat(q, name: str = "q", normalize: bool = True) -> np.ndarray:
    """A finite, non-zero ``(..., 4)`` quaternion ``[w, x, y, z]``.

    With ``normalize=True`` (the default, used wherever a rotation is meant)
    the result is scaled to unit norm; non-unit input is accepted, as the
    documentation of every rotation function says. With ``normalize=False``
    the quaternion is returned as given (its magnitude matters, e.g. to the
    algebra).
    """
    if normalize:
        a, n2 = check_quat_norm2(q, name)
        # |q|^2 summed in the order of the single-quaternion path (w^2 + x^2 + y^2 + z^2), which it must equal
        return a / np.sqrt(np.sum(a * a, axis=-1, keepdims=True))
    return _quat_and_norm2(q, name)[0]


def _quat_and_norm2(q, name: str):
    """The checked ``(..., 4)`` array and ``|q|^2`` ``(..., 1)``, which is inf where the squares overflow."""
    a = _as_float_array(q, name)
    if a.ndim < 1 or a.shape[-1] != 4:
        raise _shape_error(a, (4,), name, "quaternion")
    with np.errstate(over="ignore", invalid="ignore"):
        n2 = ((a * a) @ _ONES4)[..., None]  # (BLAS: several times faster than einsum or sum)
    # one pass: NaN fails both tests, inf the second, a zero quaternion the first; then the precise error
    if n2.size and not (n2.min() >= QUAT_ZERO_TOL * QUAT_ZERO_TOL and n2.max() < math.inf):
        _check_finite(a, name, "quaternion")
        if (n2 < QUAT_ZERO_TOL * QUAT_ZERO_TOL).any():
            raise _zero_quat_error(name)
    return a, n2


def check_quat_norm2(q, name: str = "q", return_scale: bool = False):
    """``(a, |a|^2)`` for a checked quaternion ``q = m a``, ``|a|^2`` with shape ``(..., 1)``.

    Lets the batched conversions fold the normalization into one scale factor
    instead of dividing the whole array. Usually ``m = 1`` (``a`` is ``q``);
    where the squares of huge but finite entries overflow, each quaternion is
    rescaled by its largest entry ``m`` first (the same rotation). With
    ``return_scale=True`` the result is ``(a, |a|^2, m)`` (``m`` broadcastable
    as ``(..., 1)``), for the callers that need the magnitude of ``q``.
    """
    a, n2 = _quat_and_norm2(q, name)
    m = 1.0
    if not np.isfinite(n2).all():  # overflow of huge but finite entries: rescale first
        m = np.abs(a).max(axis=-1, keepdims=True)
        a = a / m
        n2 = ((a * a) @ _ONES4)[..., None]
    return (a, n2, m) if return_scale else (a, n2)


def check_quat_shape(q, name: str = "q") -> np.ndarray:
    """``q`` as a float array of shape ``(..., 4)``, *without* the finite and non-zero checks.

    For the chunked batched kernels, which test ``|q|^2`` of each chunk with
    :func:`norm2_valid` (NaN or inf in any component makes it non-finite) and
    call :func:`check_quat_norm2` for the precise error only when that fails:
    one pass over the data instead of three.
    """
    a = _as_float_array(q, name)
    if a.ndim < 1 or a.shape[-1] != 4:
        raise _shape_error(a, (4,), name, "quaternion")
    return a


def norm2_valid(n2: np.ndarray) -> bool:
    """True if every squared norm is finite and not below ``QUAT_ZERO_TOL**2`` (NaN fails both tests)."""
    if n2.size == 0:
        return True
    return bool(n2.min() >= QUAT_ZERO_TOL * QUAT_ZERO_TOL) and _isfinite(n2.max())


def quat_floats(q, name: str = "q", normalize: bool = True, allow_zero: bool = False):
    """A single quaternion as four Python floats ``(w, x, y, z)``, or ``None`` for batched input.

    The fast path of the single-rotation functions: the same checks and messages
    as :func:`check_quat`, without numpy overhead. ``allow_zero=True`` (with
    ``normalize=False``) is for the algebra, where ``[0, 0, 0, 0]`` is a valid
    quaternion (the pure quaternion of the origin, ``[0, p]`` with ``p = 0``).
    """
    a = _as_float_array(q, name)
    if a.shape != (4,):
        if a.ndim < 1 or a.shape[-1] != 4:
            raise _shape_error(a, (4,), name, "quaternion")
        return None
    w, x, y, z = a.tolist()
    n2 = w * w + x * x + y * y + z * z
    if not _isfinite(n2):  # NaN/inf (raises) or overflow (rescaled: the same rotation) on the general path
        if allow_zero:
            return tuple(check_shape(a, (4,), name, "quaternion").tolist())
        return tuple((check_quat(a, name) if normalize else check_quat_norm2(a, name)[0]).tolist())
    if allow_zero:
        return w, x, y, z
    if n2 < QUAT_ZERO_TOL * QUAT_ZERO_TOL:
        raise _zero_quat_error(name)
    if normalize:
        n = math.sqrt(n2)
        return w / n, x / n, y / n, z / n
    return w, x, y, z


def _not_orthonormal_error(name: str, err: float, tol: float) -> ValueError:
    return ValueError(
        f"Expected rotation matrix {name} (orthonormal, R^T R = I), got max |R^T R - I| = {err:.3g} > {tol:g}"
    )


def _reflection_error(name: str) -> ValueError:
    return ValueError(f"Expected rotation matrix {name} with det = +1, got det = -1 (a reflection, not a rotation)")


#: Matrices per chunk when checking stacks of rotation matrices (temporaries stay in cache).
MATRIX_CHUNK = 8192


def rotation_defects(C: np.ndarray) -> tuple[float, bool]:
    """For component-major matrices ``C`` (3, 3, m) (``C[i, j]`` = all ``R_ij``): ``(max |R^T R - I|, any det < 0)``.

    The Gram matrix R^T R comes from column dot products and the sign of the
    determinant from the triple product ``(c0 x c1) . c2`` (for an
    orthonormal matrix det = +-1, so the sign decides): several times faster
    than batched ``matmul`` and ``linalg.det`` on stacks of 3x3 matrices.
    NaN or inf entries make the error NaN or inf.
    """
    if C.shape[-1] == 0:
        return 0.0, False
    c0, c1, c2 = C[:, 0], C[:, 1], C[:, 2]
    gd = np.einsum("ijm,ijm->jm", C, C)
    gd -= 1.0
    err = max(
        float(np.abs(gd).max()),
        float(np.abs(np.einsum("im,im->m", c0, c1)).max()),
        float(np.abs(np.einsum("im,im->m", c0, c2)).max()),
        float(np.abs(np.einsum("im,im->m", c1, c2)).max()),
    )
    det = c2[0] * (c0[1] * c1[2] - c0[2] * c1[1])
    det += c2[1] * (c0[2] * c1[0] - c0[0] * c1[2])
    det += c2[2] * (c0[0] * c1[1] - c0[1] * c1[0])
    return err, bool((det < 0).any())


def check_matrix(R, name: str = "R", tol: float = ROTATION_TOL) -> np.ndarray:
    """A ``(..., 3, 3)`` rotation matrix: orthonormal (||R^T R - I|| <= tol) with det = +1.

    Stacks are checked in chunks with :func:`rotation_defects`. A matrix within
    ``tol`` but off by more than :data:`PROJECT_TOL` comes back as the nearest
    rotation (:func:`nearest_rotation`), so conversions see an exact rotation
    (as scipy's ``from_matrix`` does); exact input comes back unchanged.
    """
    a = _as_float_array(R, name)
    if a.ndim < 2 or a.shape[-2:] != (3, 3):
        raise _shape_error(a, (3, 3), name, "rotation matrix")
    if a.shape == (3, 3):
        rows = a.tolist()
        if not all(_isfinite(v) for row in rows for v in row):
            _check_finite(a, name, "rotation matrix")
        if _check_rotation_floats(rows, name, tol) > PROJECT_TOL:
            return nearest_rotation(a)
        return a
    flat = a.reshape(-1, 9)
    worst, reflection, drifted = 0.0, False, []
    with np.errstate(over="ignore", invalid="ignore"):
        for i in range(0, flat.shape[0], MATRIX_CHUNK):
            err, refl = rotation_defects(flat[i:i + MATRIX_CHUNK].T.reshape(3, 3, -1))
            if not err <= worst:
                worst = err
            if err > PROJECT_TOL:
                drifted.append(i)
            reflection = reflection or refl
    if not worst <= tol:
        _check_finite(a, name, "rotation matrix")
        raise _not_orthonormal_error(name, worst, tol)
    if reflection:
        raise _reflection_error(name)
    if drifted:  # project the chunks that drifted (accepted, but not rotations to the last digit)
        out = flat.copy()
        for i in drifted:
            out[i:i + MATRIX_CHUNK] = nearest_rotation(out[i:i + MATRIX_CHUNK].reshape(-1, 3, 3)).reshape(-1, 9)
        return out.reshape(a.shape)
    return a


def nearest_rotation(M) -> np.ndarray:
    """The rotation nearest to ``M`` (..., 3, 3) in the Frobenius norm: ``U diag(1, 1, det(U V^T)) V^T``."""
    U, _, Vt = np.linalg.svd(np.asarray(M, dtype=float))
    d = np.linalg.det(U @ Vt)
    U = U.copy()
    U[..., :, 2] *= np.sign(d + (d == 0))[..., None]
    return U @ Vt


def _check_rotation_floats(rows, name: str, tol: float) -> float:
    (a, b, c), (d, e, f), (g, h, i) = rows
    err = max(
        abs(a * a + d * d + g * g - 1.0),
        abs(b * b + e * e + h * h - 1.0),
        abs(c * c + f * f + i * i - 1.0),
        abs(a * b + d * e + g * h),
        abs(a * c + d * f + g * i),
        abs(b * c + e * f + h * i),
    )
    if not err <= tol:
        raise _not_orthonormal_error(name, err, tol)
    if a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g) < 0:
        raise _reflection_error(name)
    return err


def matrix_floats(R, name: str = "R", tol: float = ROTATION_TOL):
    """A single rotation matrix as a nested list of Python floats (rows), or ``None`` for batched input.

    Same checks and messages as :func:`check_matrix`.
    """
    a = _as_float_array(R, name)
    if a.shape != (3, 3):
        if a.ndim < 2 or a.shape[-2:] != (3, 3):
            raise _shape_error(a, (3, 3), name, "rotation matrix")
        return None
    rows = a.tolist()
    if not all(_isfinite(v) for row in rows for v in row):
        raise ValueError(f"Expected finite rotation matrix for {name}, got NaN or inf in {rows}")
    if _check_rotation_floats(rows, name, tol) > PROJECT_TOL:
        return nearest_rotation(a).tolist()
    return rows


#: Rotation vectors longer than this (radians) are refused: their angle modulo 2 pi is lost in round-off
#: long before, and beyond ~1e154 |v|^2 overflows.
MAX_ROTVEC_NORM = 1e150


def rotvec_too_long_error(v, name: str = "v") -> ValueError:
    return ValueError(
        f"Expected rotation vector {name} with |{name}| < 1e150 rad, got max |{name}| = "
        f"{float(np.abs(np.asarray(v, dtype=float)).max()):.3g}"
    )


def check_vector_shape(v, name: str = "v") -> np.ndarray:
    """``v`` as a float array of shape ``(..., 3)`` without the finite check (see :func:`check_quat_shape`)."""
    a = _as_float_array(v, name)
    if a.ndim < 1 or a.shape[-1] != 3:
        raise _shape_error(a, (3,), name, "vector")
    return a


def check_transform(T, name: str = "T") -> np.ndarray:
    """A finite ``(..., 4, 4)`` homogeneous transform."""
    return check_shape(T, (4, 4), name, "homogeneous transform")


class EulerSeq(tuple):
    """A parsed Euler sequence: the tuple ``(lowercase_seq, intrinsic)`` with three more attributes.

    ``seq`` is the sequence as given (``"ZYX"``), ``low`` and ``intrinsic`` the
    tuple's items, ``moving`` the same rotation as a moving-axis (intrinsic)
    sequence in lowercase: ``low`` itself for moving axes, ``low`` reversed for
    fixed ones (R_l3(c) R_l2(b) R_l1(a) is the moving-axis sequence l3 l2 l1),
    the one place the rule "extrinsic = intrinsic reversed" is applied.
    :func:`check_euler_seq` returns it, and every Euler function accepts it
    in place of the string, so a sequence is parsed once per call path.
    """

    def __new__(cls, low: str, intrinsic: bool):
        self = super().__new__(cls, (low, intrinsic))
        # plain attributes, not properties: read on every call of the slider path
        self.low, self.intrinsic = low, intrinsic
        self.seq = low.upper() if intrinsic else low
        self.moving = low if intrinsic else low[::-1]
        return self

    def __str__(self) -> str:
        return self.seq


#: The parsed valid sequences, by string (at most 24 entries).
_PARSED: dict = {}


def unknown_axis_letters(low: str) -> list:
    """The letters of ``low`` that are not rotation axes ``x``, ``y``, ``z`` (sorted, without repeats)."""
    return sorted(set(low) - _EULER_LETTERS)


def repeats_an_axis(low: str) -> bool:
    """True if an axis comes twice in a row (two rotations about one axis are one DOF)."""
    return any(a == b for a, b in zip(low, low[1:]))


def check_euler_seq(seq, name: str = "seq") -> EulerSeq:
    """Validate a scipy-style Euler sequence; return it parsed, an :class:`EulerSeq` ``(lowercase_seq, intrinsic)``.

    Three letters from ``xyz``, no letter twice in a row; all lowercase means
    fixed (extrinsic) axes, all uppercase moving (intrinsic) axes. An
    :class:`EulerSeq` is returned as it is (already parsed).

    >>> check_euler_seq("ZYX")
    ('zyx', True)
    """
    if type(seq) is EulerSeq:
        return seq
    parsed = _PARSED.get(seq) if type(seq) is str else None
    if parsed is not None:  # the 24 valid sequences are parsed once per process
        return parsed
    if not isinstance(seq, str) or len(seq) != 3:
        raise ValueError(f"Expected Euler sequence {name} of 3 letters such as 'xyz' or 'ZYX', got {seq!r}")
    if not (seq.islower() or seq.isupper()):
        raise ValueError(
            f"Expected Euler sequence {name} all lowercase (fixed axes) or all uppercase (moving axes), "
            f"got mixed case {seq!r}"
        )
    low = seq.lower()
    if unknown_axis_letters(low):
        raise ValueError(f"Expected Euler sequence {name} with letters from 'xyz', got {seq!r}")
    if repeats_an_axis(low):
        raise ValueError(f"Expected Euler sequence {name} with no axis twice in a row, got {seq!r}")
    parsed = _PARSED[seq] = EulerSeq(low, seq.isupper())
    return parsed


def broadcast_batch(*named) -> tuple:
    """The broadcast of the batch shapes ``named = ((name, shape), ...)``, or a ``ValueError`` naming them.

    >>> broadcast_batch(("q", (2, 1)), ("v", (5,)))
    (2, 5)
    """
    first = tuple(named[0][1])
    if all(tuple(shape) == first for _, shape in named[1:]):  # the common case, without numpy's ~2 us
        return first
    try:
        return np.broadcast_shapes(*(shape for _, shape in named))
    except ValueError:
        got = ", ".join(f"{name} {tuple(shape)}" for name, shape in named)
        raise ValueError(f"Expected batch shapes that broadcast against each other (numpy rules), got {got}") from None


def check_t(t, name: str = "t", what: str = "interpolation parameter") -> np.ndarray:
    """Interpolation parameter(s), finite floats (usually in [0, 1]); ``what`` names other scalars (times, weights)."""
    a = _as_float_array(t, name)
    _check_finite(a, name, what)
    return a
