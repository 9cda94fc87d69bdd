r"""Exercises for notebook 02: homogeneous coordinates and composite transformations.

Column vectors: a point is ``[x, y, z, 1]`` and a transform acts as ``T @ p``,
so in ``T R x`` the rotation is applied first (read right to left).

>>> bool(check_translation_matrix(solution_translation_matrix()))
True
>>> bool(check_arm_tip(solution_arm_tip()))
True
"""

from __future__ import annotations

import math

import numpy as np

from ..chain import lecture_arm
from ..homogeneous import homogeneous, transform_points, translation
from ..matrix import rot_z
from ._core import Feedback, _placeholder_feedback, check_array, not_answered

__all__ = [
    "check_translation_matrix",
    "solution_translation_matrix",
    "check_rotate_then_translate",
    "solution_rotate_then_translate",
    "check_arm_tip",
    "solution_arm_tip",
]

_T = (2.0, -1.0, 0.5)


def _array_or_none(x):
    try:
        return np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        return None


def _point3(answer, what):
    """Accept a 3D point or its homogeneous form [x, y, z, 1]; return (array or None, Feedback or None)."""
    a = _array_or_none(answer)
    if a is None:
        return None, Feedback(False, f"expected {what} as 3 numbers, got {type(answer).__name__}.")
    if a.shape == (4,):
        if abs(a[3] - 1.0) > 1e-9:
            return None, Feedback(False, f"a homogeneous point has last coordinate 1, got {a[3]:g}; give [x, y, z] or [x, y, z, 1].")
        a = a[:3]
    return a, None


# --- 1. the translation matrix ---------------------------------------------

def solution_translation_matrix():
    """T(2, -1, 0.5)."""
    return translation(_T)


def check_translation_matrix(answer) -> Feedback:
    """The 4x4 matrix that translates by (2, -1, 0.5)."""
    what = "the 4x4 translation matrix T(2, -1, 0.5)"
    if not_answered(answer):
        return _placeholder_feedback(what)
    expected = solution_translation_matrix()
    a = _array_or_none(answer)
    if a is not None and a.shape == expected.shape:
        if np.allclose(a, expected.T):
            return Feedback(False, "the translation is in the bottom ROW: that is the row-vector convention (p T). "
                                   "With column vectors, p' = T p, it goes in the last COLUMN.")
        if np.allclose(a[:3, 3], -np.asarray(_T)):
            return Feedback(False, "the last column has the wrong sign: T(t) adds t to the point, x + t_x.")
        if np.allclose(a[:3, 3], _T) and not np.allclose(a[3], [0, 0, 0, 1]):
            return Feedback(False, "the last row of a homogeneous transform is [0, 0, 0, 1], so that the 1 of "
                                   "[x, y, z, 1] stays 1.")
    return check_array(answer, expected, what, hint="Start from np.eye(4) and put (t_x, t_y, t_z) in the last column.")


# --- 2. order matters -------------------------------------------------------

def solution_rotate_then_translate():
    """p = T(1, 0, 0) R_z(90°) x for x = (0, 1, 0)."""
    return transform_points(translation([1.0, 0.0, 0.0]) @ homogeneous(rot_z(math.pi / 2)), [0.0, 1.0, 0.0])


def check_rotate_then_translate(answer) -> Feedback:
    """The point p = T(1, 0, 0) R_z(90°) x, x = (0, 1, 0), as [x, y, z] (or [x, y, z, 1])."""
    what = "p = T(1, 0, 0) R_z(90°) x"
    if not_answered(answer):
        return _placeholder_feedback(what)
    a, fb = _point3(answer, what)
    if fb is not None:
        return fb
    wrong_order = transform_points(homogeneous(rot_z(math.pi / 2)) @ translation([1.0, 0.0, 0.0]), [0.0, 1.0, 0.0])
    if a.shape == (3,) and np.allclose(a, wrong_order, atol=1e-6):
        return Feedback(False, "that is R_z(90°) T(1, 0, 0) x: you translated first and then rotated the moved point "
                               "about the origin. With column vectors the factor next to x acts first: rotate x, "
                               "then translate.")
    if a.shape == (3,) and np.allclose(a, [1.0, 1.0, 0.0], atol=1e-6):
        return Feedback(False, "you translated x but did not rotate it: R_z(90°) takes (0, 1, 0) to (-1, 0, 0) first.")
    return check_array(a, solution_rotate_then_translate(), what,
                       hint="R_z(90°) maps (0, 1, 0) to (-1, 0, 0); then add (1, 0, 0).")


# --- 3. the lecture's arm ----------------------------------------------------

def _arm_angles():
    angles = np.zeros(9)
    angles[6] = math.pi / 2  # θ2, the elbow, about z
    return angles


def solution_arm_tip():
    """lecture_arm() fingertip with root at the origin, all angles 0 except θ2 = 90°."""
    arm = lecture_arm()
    return arm.joint_positions([0.0, 0.0, 0.0], _arm_angles())[-1]


def check_arm_tip(answer) -> Feedback:
    """Fingertip p of rl.lecture_arm() (h = 1, 0.8, 0.6, 0.25), root at 0, all angles 0 but θ2 = 90° about z."""
    what = "the fingertip p"
    if not_answered(answer):
        return _placeholder_feedback(what)
    a, fb = _point3(answer, what)
    if fb is not None:
        return fb
    h0, h1, h2, h3 = 1.0, 0.8, 0.6, 0.25
    if a.shape == (3,):
        if np.allclose(a, [h3, h0 + h1 + h2, 0.0], atol=1e-6):
            return Feedback(False, "that is the rest pose (all angles 0): R_z(θ2) with θ2 = 90° turns everything to its "
                                   "right, T(0, h2, 0) and the point x = (h3, 0, 0).")
        if np.allclose(a, [0.0, h0 + h1 + h2 + h3, 0.0], atol=1e-6) or np.allclose(a, [-h2, h0 + h1, 0.0], atol=1e-6):
            return Feedback(False, "R_z(θ2) acts on BOTH factors to its right: the forearm T(0, h2, 0) and the point "
                                   "x = (h3, 0, 0). Rotate (h3, h2, 0) by 90° about z and add (0, h0 + h1, 0).")
        if np.allclose(a, [-(h1 + h2), h0 + h3, 0.0], atol=1e-6):
            return Feedback(False, "you rotated at the shoulder: θ2 sits after T(0, h1, 0), so the elbow (at height "
                                   "h0 + h1) is where the arm bends.")
    return check_array(a, solution_arm_tip(), what,
                       hint="p = T(0, h0, 0) T(0, h1, 0) R_z(90°) T(0, h2, 0) [h3, 0, 0, 1]; the zero rotations are I.")
