"""Input validation for rotlib, in one place.

Every public function passes its arguments through one of the ``check_*``
helpers below before doing any math, so that bad input fails early with a
``ValueError`` that names the argument, the defect and what was expected,
instead of a silent wrong answer or a broadcasting error deep inside numpy.

Each helper returns the argument as a float ``ndarray`` so callers can use it
directly. They are deliberately cheap: the single-rotation path of a slider
callback goes through them 60 times a second.
"""

from __future__ import annotations

import numpy as np

#: Tolerance for "is this a rotation matrix": ||R^T R - I|| (max-abs) and |det R - 1|.
ROTATION_TOL = 1e-6
#: Quaternions with a norm below this are treated as zero (no rotation is meant).
QUAT_ZERO_TOL = 1e-12

_EULER_LETTERS = frozenset("xyz")


def _as_float_array(x, name: str) -> np.ndarray:
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"Expected {name} to be numeric array-like, got {type(x).__name__}: {exc}") from None
    return a


def _check_finite(a: np.ndarray, name: str, what: str) -> None:
    if not np.isfinite(a).all():
        raise ValueError(f"Expected finite {what} for {name}, got NaN or inf in {a.tolist() if a.size <= 16 else 'array'}")


def check_shape(x, trailing: tuple[int, ...], name: str, what: str) -> np.ndarray:
    """Return ``x`` as a finite float array whose shape ends with ``trailing``.

    >>> check_shape([1, 2, 3], (3,), "v", "vector").shape
    (3,)
    """
    a = _as_float_array(x, name)
    n = len(trailing)
    if a.ndim < n or a.shape[a.ndim - n:] != trailing:
        dims = ", ".join(str(d) for d in trailing)
        raise ValueError(f"Expected {what} {name} with shape (..., {dims}), got {a.shape}")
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


def check_axis(axis, name: str = "axis") -> np.ndarray:
    """A finite, non-zero ``(..., 3)`` axis, returned normalized to unit length."""
    a = check_vector(axis, name)
    n = np.linalg.norm(a, axis=-1, keepdims=True)
    if (n < QUAT_ZERO_TOL).any():
        raise ValueError(f"Expected non-zero rotation {name}, got a zero vector (a rotation axis needs a direction)")
    return a / n


def check_quat(q, name: str = "q", normalize: bool = True) -> np.ndarray:
    """A finite, non-zero ``(..., 4)`` quaternion ``[w, x, y, z]``.

    With ``normalize=True`` (the default, used wherever a rotation is meant)
    the result is scaled to unit norm; non-unit input is accepted, as the
    documentation of every rotation function says.
    """
    a = check_shape(q, (4,), name, "quaternion")
    n = np.sqrt(np.sum(a * a, axis=-1, keepdims=True))
    if (n < QUAT_ZERO_TOL).any():
        raise ValueError(f"Expected non-zero quaternion {name}, got a zero quaternion (it represents no rotation)")
    return a / n if normalize else a


def check_matrix(R, name: str = "R", tol: float = ROTATION_TOL) -> np.ndarray:
    """A ``(..., 3, 3)`` rotation matrix: orthonormal (||R^T R - I|| <= tol) with det = +1."""
    a = check_shape(R, (3, 3), name, "rotation matrix")
    err = np.abs(np.swapaxes(a, -1, -2) @ a - np.eye(3)).max(axis=(-2, -1))
    if (err > tol).any():
        raise ValueError(
            f"Expected rotation matrix {name} (orthonormal, R^T R = I), "
            f"got max |R^T R - I| = {float(np.max(err)):.3g} > {tol:g}"
        )
    det = np.linalg.det(a)
    if (det < 0).any():
        raise ValueError(f"Expected rotation matrix {name} with det = +1, got det = -1 (a reflection, not a rotation)")
    return a


def check_transform(T, name: str = "T") -> np.ndarray:
    """A finite ``(..., 4, 4)`` homogeneous transform."""
    return check_shape(T, (4, 4), name, "homogeneous transform")


def check_euler_seq(seq) -> tuple[str, bool]:
    """Validate a scipy-style Euler sequence; return ``(lowercase_seq, intrinsic)``.

    Three letters from ``xyz``, no letter twice in a row; all lowercase means
    fixed (extrinsic) axes, all uppercase moving (intrinsic) axes.

    >>> check_euler_seq("ZYX")
    ('zyx', True)
    """
    if not isinstance(seq, str) or len(seq) != 3:
        raise ValueError(f"Expected Euler sequence of 3 letters such as 'xyz' or 'ZYX', got {seq!r}")
    if not (seq.islower() or seq.isupper()):
        raise ValueError(
            f"Expected Euler sequence all lowercase (fixed axes) or all uppercase (moving axes), got mixed case {seq!r}"
        )
    low = seq.lower()
    if not set(low) <= _EULER_LETTERS:
        raise ValueError(f"Expected Euler sequence letters from 'xyz', got {seq!r}")
    if low[0] == low[1] or low[1] == low[2]:
        raise ValueError(f"Expected Euler sequence with no axis twice in a row, got {seq!r}")
    return low, seq.isupper()


def check_t(t, name: str = "t") -> np.ndarray:
    """Interpolation parameter(s), finite floats (usually in [0, 1])."""
    a = _as_float_array(t, name)
    _check_finite(a, name, "interpolation parameter")
    return a
