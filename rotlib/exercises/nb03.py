r"""Exercises for notebook 03: rotation matrices and why entry-wise interpolation fails.

The slide's example interpolates entry by entry from ``R_y(+90°)`` to
``R_y(-90°)``: ``M(t) = (1 - t) R_0 + t R_1 = R_y(90°) diag(1 - 2t, 1, 1 - 2t)``,
so ``det M(t) = (1 - 2t)^2`` and ``M(1/2) = diag(0, 1, 0)``.

>>> bool(check_halfway_matrix(solution_halfway_matrix()))
True
>>> check_halfway_matrix(...).ok
False
"""

from __future__ import annotations

import math

import numpy as np

from ..interpolation import matrix_lerp
from ..matrix import rot_x, rot_y, rot_z
from ._core import Feedback, _placeholder_feedback, check_array, check_choice, not_answered

__all__ = [
    "check_halfway_matrix",
    "solution_halfway_matrix",
    "check_det_quarter",
    "solution_det_quarter",
    "check_is_rotation",
    "solution_is_rotation",
    "check_orthonormalized_before_half",
    "solution_orthonormalized_before_half",
]

_R0 = rot_y(math.pi / 2)
_R1 = rot_y(-math.pi / 2)


# --- 1. the halfway matrix -------------------------------------------------

def solution_halfway_matrix():
    """M(1/2) = (R_y(90°) + R_y(-90°)) / 2, the 3x3 block."""
    return 0.5 * _R0 + 0.5 * _R1


def check_halfway_matrix(answer) -> Feedback:
    """The 3x3 matrix halfway between R_y(+90°) and R_y(-90°) when interpolating entry by entry."""
    what = "the 3x3 halfway matrix M(1/2)"
    expected = solution_halfway_matrix()
    if not_answered(answer):
        return _placeholder_feedback(what)
    a = np.asarray(answer, dtype=float) if _numeric(answer) else None
    if a is not None and a.shape == (4, 4):
        return Feedback(False, "that is a 4x4 matrix; give the 3x3 rotation block (the upper-left 3x3 of the slide's matrix).")
    if a is not None and a.shape == (3, 3) and np.allclose(a, np.eye(3), atol=1e-6):
        return Feedback(
            False,
            "that is R_y(0), the rotation you would WANT halfway (slerp gives it). Entry-wise lerp averages "
            "the entries instead: the cosines are 0 at both ends, and the sines +1 and -1 cancel.",
        )
    return check_array(answer, expected, what, hint="Average each entry: M(1/2) = (R_y(90°) + R_y(-90°)) / 2.")


# --- 2. the determinant at t = 1/4 -----------------------------------------

def solution_det_quarter():
    """det M(1/4) = (1 - 2/4)^2 = 1/4."""
    return float(np.linalg.det(matrix_lerp(_R0, _R1, 0.25)))


def check_det_quarter(answer) -> Feedback:
    """det M(t) at t = 1/4 for the slide's example."""
    what = "det M(1/4)"
    if not_answered(answer):
        return _placeholder_feedback(what)
    if _numeric(answer) and np.ndim(answer) == 0:
        a = float(answer)
        if abs(a - 1.0) < 1e-6:
            return Feedback(False, "1 would be right for a rotation, but M(1/4) is not a rotation any more: "
                                   "compute np.linalg.det(rl.matrix_lerp(R0, R1, 0.25)).")
        if abs(a - 0.5) < 1e-6:
            return Feedback(False, "the determinant is not linear in t: M(t) scales BOTH the x and the z direction "
                                   "by (1 - 2t), so det M(t) = (1 - 2t)^2.")
    return check_array(answer, solution_det_quarter(), what,
                       hint="M(t) = R_y(90°) diag(1 - 2t, 1, 1 - 2t); det of a product is the product of dets.")


# --- 3. a rotation test -----------------------------------------------------

def solution_is_rotation(M, tol=1e-6):
    """True iff M is orthonormal (M^T M = I) and det M = +1."""
    M = np.asarray(M, dtype=float)
    return bool(np.abs(M.T @ M - np.eye(3)).max() <= tol and abs(np.linalg.det(M) - 1.0) <= tol)


def _rotation_cases():
    general = rot_z(math.radians(120)) @ rot_x(math.radians(60))
    return [
        ("a rotation R_z(30°) R_x(45°)", rot_z(math.radians(30)) @ rot_x(math.radians(45)), True,
         "it is orthonormal with det +1"),
        ("R_y(-90°)", _R1, True, "it is a rotation"),
        ("a rotation with 1e-9 round-off", rot_y(0.3) + 1e-9, True,
         "round-off of 1e-9 must be tolerated (compare with a tolerance, e.g. 1e-6, not ==)"),
        ("the mirror diag(1, 1, -1)", np.diag([1.0, 1.0, -1.0]), False,
         "it is orthonormal but det = -1: a reflection, not a rotation. Check the determinant too"),
        ("the shear [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]", np.array([[1.0, 0.5, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),
         False, "its det is 1, but its columns are not perpendicular (M^T M != I). Check orthonormality too"),
        ("the halfway matrix diag(0, 1, 0)", np.diag([0.0, 1.0, 0.0]), False, "det = 0 and two columns are zero"),
        ("2 I (a uniform scaling)", 2.0 * np.eye(3), False, "its columns have length 2, not 1"),
        ("the entry-wise lerp (I + R_z(120°) R_x(60°)) / 2", matrix_lerp(np.eye(3), general, 0.5), False,
         "its columns are neither unit length nor perpendicular"),
    ]


def check_is_rotation(fn) -> Feedback:
    """``fn(M)`` must return True exactly for rotation matrices; tried on rotations, a mirror, a shear, ..."""
    what = "your is_rotation function"
    if not_answered(fn):
        return _placeholder_feedback(what)
    if not callable(fn):
        return Feedback(False, f"expected a function (pass is_rotation itself, without calling it), got {type(fn).__name__}.")
    for name, M, expected, why in _rotation_cases():
        try:
            got = fn(M.copy())
        except Exception as exc:  # the student's code: report, do not crash the notebook
            return Feedback(False, f"your function raised {type(exc).__name__}: {exc} for {name}.")
        if not_answered(got):
            return _placeholder_feedback("the body of is_rotation (return True or False)")
        if bool(got) != expected:
            verdict = "a rotation" if got else "not a rotation"
            extra = "" if got else (" In floating point M^T M equals I only up to round-off: compare with a "
                                    "tolerance (e.g. np.allclose or abs(...) <= 1e-6), not with ==.")
            return Feedback(False, f"your function says {name} is {verdict}, but {why}.{extra}")
    return Feedback(True, "it accepts rotations (with round-off) and rejects mirrors, shears, scalings and the "
                          "collapsed halfway matrix: a rotation needs BOTH M^T M = I and det M = +1.")


# --- 4. what re-orthonormalizing gives before t = 1/2 -----------------------

def solution_orthonormalized_before_half():
    return "R0"


def check_orthonormalized_before_half(answer) -> Feedback:
    """Which rotation is orthonormalize(M(0.4)) for the slide's example: "R0", "R1" or "halfway"?"""
    explanation = (
        "M(t) = R_y(90°) diag(1 - 2t, 1, 1 - 2t), and for t < 1/2 the diagonal factor is positive, so the nearest "
        "rotation is R_0 itself, for every t < 1/2; for t > 1/2 it is R_1. Re-orthonormalizing yields a rotation, "
        "but the body stands still and then jumps by 180° at t = 1/2 (where M is singular and the result arbitrary)."
    )
    options = {"r0", "r_0", "r_y(90)", "r_y(90°)", "ry(90)"}
    return check_choice(answer, options, 'orthonormalize(M(0.4)): "R0", "R1" or "halfway"', explanation)


def _numeric(x) -> bool:
    try:
        np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        return False
    return True
