"""Exercises for notebook 08, quaternion constraints (bone along x).

- :func:`check_swing_angle`: the cone angle θ of ``Q_EX`` from ``(1 - cos θ)/2 = y² + z²``.
- :func:`check_twist_angle`: the twist angle ψ of ``Q_EX`` from ``tan(ψ/2) = q_x / w``.
- :func:`check_inside_limits`: is ``Q_EX`` inside the shoulder's limits?
"""

from __future__ import annotations

import numpy as np

from ..axis_angle import axis_angle_to_quat
from ..constraints import cone_angle, twist_angle, within_cone, within_twist
from ..quaternion import quat_multiply
from ._core import Feedback, _placeholder_feedback, check_array, not_answered

__all__ = [
    "BONE", "Q_EX", "MAX_SWING", "TWIST_MIN", "TWIST_MAX",
    "check_swing_angle", "solution_swing_angle",
    "check_twist_angle", "solution_twist_angle",
    "check_inside_limits", "solution_inside_limits",
]

#: The bone axis in the joint's local frame.
BONE = np.array([1.0, 0.0, 0.0])
#: A swing of 50 degrees about (0, 0.6, 0.8) after a twist of 40 degrees about the bone.
Q_EX = quat_multiply(axis_angle_to_quat([0.0, 0.6, 0.8], np.radians(50.0)),
                     axis_angle_to_quat(BONE, np.radians(40.0)))
#: The shoulder's limits: a 60 degree cone and a twist in [-30, 30] degrees.
MAX_SWING = np.radians(60.0)
TWIST_MIN, TWIST_MAX = np.radians(-30.0), np.radians(30.0)


def _total_angle(q):
    return float(2.0 * np.arccos(min(abs(q[0]), 1.0)))


def _scalar(answer, what):
    try:
        return float(np.asarray(answer, dtype=float).reshape(())), None
    except (TypeError, ValueError):
        return None, Feedback(False, f"expected {what} as one number (radians), got {answer!r}.")


def solution_swing_angle():
    w, x, y, z = Q_EX
    return np.arccos(1.0 - 2.0 * (y * y + z * z))


def check_swing_angle(answer) -> Feedback:
    """The cone (swing) angle θ of Q_EX in radians."""
    what = "the swing angle θ of Q_EX in radians"
    if not_answered(answer):
        return _placeholder_feedback(what)
    a, bad = _scalar(answer, what)
    if bad is not None:
        return bad
    expected = float(cone_angle(Q_EX, BONE))
    if abs(a - np.degrees(expected)) < 1e-3:
        return Feedback(False, "that is the right angle in degrees; rotlib and the formulas work in radians (np.radians).")
    if abs(a - _total_angle(Q_EX)) < 1e-6:
        return Feedback(False, f"{a:.4f} rad is the whole rotation angle 2 acos(w) of Q_EX, which includes the twist. "
                               "The cone angle comes from y² + z² alone: (1 - cos θ)/2 = y² + z².")
    return check_array(a, expected, what, "Solve (1 - cos θ)/2 = y² + z² for θ: θ = arccos(1 - 2(y² + z²)).")


def solution_twist_angle():
    w, x, y, z = Q_EX
    return 2.0 * np.arctan2(x, w)


def check_twist_angle(answer) -> Feedback:
    """The twist angle ψ of Q_EX about the bone (x) in radians."""
    what = "the twist angle ψ of Q_EX in radians"
    if not_answered(answer):
        return _placeholder_feedback(what)
    a, bad = _scalar(answer, what)
    if bad is not None:
        return bad
    expected = float(twist_angle(Q_EX, BONE))
    w, x, y, z = Q_EX
    if abs(a - expected / 2) < 1e-6:
        return Feedback(False, "that is ψ/2: the formula is tan(ψ/2) = q_x / w, so ψ = 2 atan2(q_x, w).")
    if abs(a - np.degrees(expected)) < 1e-3:
        return Feedback(False, "that is the right angle in degrees; answer in radians (np.radians).")
    if abs(a - _total_angle(Q_EX)) < 1e-6:
        return Feedback(False, f"{a:.4f} rad is the whole rotation angle of Q_EX (swing and twist together). "
                               "The twist is read off w and the component along the bone: tan(ψ/2) = q_x / w.")
    if any(abs(a - 2.0 * np.arctan2(c, w)) < 1e-6 for c in (y, z)):
        return Feedback(False, "q_axis is the component of the vector part along the bone, here x (the bone is the x axis), not y or z.")
    return check_array(a, expected, what, "ψ = 2 atan2(q_x, w) (atan2 keeps the right quadrant).")


def solution_inside_limits():
    return bool(within_cone(Q_EX, BONE, MAX_SWING) and within_twist(Q_EX, BONE, TWIST_MIN, TWIST_MAX))


def check_inside_limits(answer) -> Feedback:
    """True if Q_EX is inside both limits (cone MAX_SWING, twist in [TWIST_MIN, TWIST_MAX]), else False."""
    what = "True or False"
    if not_answered(answer):
        return _placeholder_feedback(what)
    if not isinstance(answer, (bool, np.bool_)):
        return Feedback(False, f"expected {what}, got {answer!r}.")
    swing_ok = bool(within_cone(Q_EX, BONE, MAX_SWING))
    twist_ok = bool(within_twist(Q_EX, BONE, TWIST_MIN, TWIST_MAX))
    why = (f"the swing is {np.degrees(float(cone_angle(Q_EX, BONE))):.1f} degrees (limit {np.degrees(MAX_SWING):.0f}: "
           f"{'inside' if swing_ok else 'outside'}), the twist {np.degrees(float(twist_angle(Q_EX, BONE))):.1f} "
           f"degrees (range [{np.degrees(TWIST_MIN):.0f}, {np.degrees(TWIST_MAX):.0f}]: {'inside' if twist_ok else 'outside'}).")
    if bool(answer) == (swing_ok and twist_ok):
        return Feedback(True, "Both limits must hold: " + why)
    return Feedback(False, "Check both limits separately: " + why)
