"""Exercises for notebook 05: axis-angle.

Answers are ``(axis, angle_deg)`` pairs (angles in **degrees**, as the
sliders show; the axis any non-zero length) or single angles in degrees. The
checks compare *rotations* (``axis_angle_to_matrix``), so ``(-A, -theta)`` is
as good as ``(A, theta)``, and recognise the typical wrong answers.

- :func:`check_composition`: axis-angle of "first 90 deg about z, then 90 deg about x".
- :func:`check_interp_point`: the lecture's scheme from (y, 40 deg) to (z, 100 deg) at k = 1/4, by its formulas.
- :func:`check_antiparallel`: rewrite (-z, 60 deg) with the axis +z, so that B = A1 x A2 causes no trouble.
"""

from __future__ import annotations

import numpy as np

from ..axis_angle import axis_angle_to_matrix, axis_angle_to_quat, quat_to_axis_angle
from ..quaternion import quat_multiply
from ..interpolation import slerp
from ._core import Feedback, _placeholder_feedback, not_answered

__all__ = [
    "FIRST",
    "SECOND",
    "INTERP_START",
    "INTERP_END",
    "INTERP_K",
    "check_composition",
    "solution_composition",
    "check_interp_point",
    "solution_interp_point",
    "check_antiparallel",
    "solution_antiparallel",
]

#: Exercise 1: first FIRST, then SECOND, as (axis, angle in degrees).
FIRST = ((0.0, 0.0, 1.0), 90.0)
SECOND = ((1.0, 0.0, 0.0), 90.0)

#: Exercise 2: the lecture's interpolation from INTERP_START to INTERP_END at k = INTERP_K.
INTERP_START = ((0.0, 1.0, 0.0), 40.0)
INTERP_END = ((0.0, 0.0, 1.0), 100.0)
INTERP_K = 0.25


def _parse_axis_angle(answer):
    """(unit axis, angle_deg) from ``(axis, angle)``, or a Feedback naming the defect."""
    if not isinstance(answer, (tuple, list)) or len(answer) != 2:
        return Feedback(False, "expected a pair (axis, angle_in_degrees), e.g. ([0, 0, 1], 45.0).")
    axis, angle = answer
    try:
        a = np.asarray(axis, dtype=float)
        t = float(np.asarray(angle, dtype=float))
    except (TypeError, ValueError):
        return Feedback(False, f"expected an axis of 3 numbers and one angle in degrees, got {answer!r}.")
    if a.shape != (3,) or not np.isfinite(a).all() or not np.isfinite(t):
        return Feedback(False, f"expected a finite axis of shape (3,) and a finite angle, got axis shape {a.shape}.")
    n = float(np.linalg.norm(a))
    if n < 1e-12:
        return Feedback(False, "the axis is the zero vector, which has no direction to rotate about.")
    return a / n, t


def _R(axis, angle_deg):
    return axis_angle_to_matrix(axis, np.radians(angle_deg))


def _angle_between_deg(R1, R2):
    """The angle of the rotation taking R1 to R2, in degrees."""
    c = (np.trace(R1.T @ R2) - 1.0) / 2.0
    return float(np.degrees(np.arccos(np.clip(c, -1.0, 1.0))))


def _same(R1, R2, tol_deg=1e-3):
    return _angle_between_deg(R1, R2) <= tol_deg


def _fmt(axis, angle):
    return f"axis {np.round(axis, 4).tolist()}, angle {angle:.4g} deg"


def solution_composition():
    q1 = axis_angle_to_quat(FIRST[0], np.radians(FIRST[1]))
    q2 = axis_angle_to_quat(SECOND[0], np.radians(SECOND[1]))
    axis, angle = quat_to_axis_angle(quat_multiply(q2, q1))  # first q1, then q2: q3 = q2 q1
    return axis, float(np.degrees(angle))


def check_composition(answer) -> Feedback:
    """``answer = (axis, angle_deg)`` of: first 90 deg about z, then 90 deg about x."""
    if not_answered(answer):
        return _placeholder_feedback("a pair (axis, angle_in_degrees) for the combined rotation")
    parsed = _parse_axis_angle(answer)
    if isinstance(parsed, Feedback):
        return parsed
    axis, angle = parsed
    got = _R(axis, angle)
    target = _R(*SECOND) @ _R(*FIRST)
    if abs(angle) <= 2 * np.pi and not _same(got, target) and _same(_R(axis, np.degrees(angle)), target):
        return Feedback(False, f"the axis is right and the angle {angle:g} looks like radians; give it in degrees.")
    if _same(got, target):
        return Feedback(True, f"{_fmt(axis, angle)}: found by converting to quaternions (or matrices), multiplying "
                              "q3 = q2 q1 and converting back. Neither the axis nor the angle is a sum of the inputs.")
    if _same(got, _R(*FIRST) @ _R(*SECOND)):
        return Feedback(False, "that is the other order (first about x, then about z). 'First q1, then q2' is "
                               "q3 = q2 q1 (matrices: R2 @ R1).")
    v = np.radians(FIRST[1]) * np.asarray(FIRST[0]) + np.radians(SECOND[1]) * np.asarray(SECOND[0])
    if _same(got, _R(v, np.degrees(np.linalg.norm(v)))):
        return Feedback(False, "that adds the two rotation vectors (axis times angle). Rotations do not add: "
                               "convert each to a quaternion, multiply q2 q1, convert back.")
    if np.isclose(abs(angle) % 360.0, 180.0, atol=1e-3):
        return Feedback(False, "the angles do not simply add up (90 + 90 = 180 is not the combined angle). Convert "
                               "to quaternions, multiply, and read off the angle 2 atan2(|v|, w).")
    err = _angle_between_deg(got, target)
    return Feedback(False, f"{_fmt(axis, angle)} is {err:.3g} deg away from the combined rotation. Hint: "
                           "rl.axis_angle_to_quat, rl.quat_multiply(q2, q1), rl.quat_to_axis_angle.")


def _lecture_point(k):
    (A1, th1), (A2, th2) = INTERP_START, INTERP_END
    A1, A2 = np.asarray(A1), np.asarray(A2)
    B = np.cross(A1, A2)
    phi = np.arccos(np.dot(A1, A2) / (np.linalg.norm(A1) * np.linalg.norm(A2)))
    Ak = axis_angle_to_matrix(B, k * phi) @ A1
    return Ak, (1 - k) * th1 + k * th2


def solution_interp_point():
    return _lecture_point(INTERP_K)


def check_interp_point(answer) -> Feedback:
    """``answer = (A_k, theta_k_deg)``: the lecture's interpolation from (y, 40) to (z, 100) at k = 1/4."""
    if not_answered(answer):
        return _placeholder_feedback("a pair (A_k, theta_k in degrees) from the lecture's formulas at k = 1/4")
    parsed = _parse_axis_angle(answer)
    if isinstance(parsed, Feedback):
        return parsed
    axis, angle = parsed
    Ak, thk = _lecture_point(INTERP_K)
    got = _R(axis, angle)
    if abs(angle) <= 2 * np.pi and np.isclose(np.degrees(angle), thk, atol=1e-3):
        return Feedback(False, f"theta_k = {angle:g} looks like radians; give it in degrees.")
    if _same(got, _R(Ak, thk)):
        return Feedback(True, f"A_k = R_B(k phi) A_1 and theta_k = (1-k) theta_1 + k theta_2 give {_fmt(Ak, thk)}.")
    (A1, th1), (A2, th2) = INTERP_START, INTERP_END
    qs = slerp(axis_angle_to_quat(A1, np.radians(th1)), axis_angle_to_quat(A2, np.radians(th2)), INTERP_K)
    s_axis, s_angle = quat_to_axis_angle(qs)
    if _same(got, _R(s_axis, np.degrees(s_angle))):
        return Feedback(False, "that is slerp's rotation at k = 1/4. The lecture's scheme interpolates the axis "
                               "and the angle separately and lands elsewhere; use its formulas.")
    if not np.isclose(angle, thk, atol=1e-3) and not np.isclose(angle, -thk, atol=1e-3):
        return Feedback(False, f"theta_k should be (1 - k) theta_1 + k theta_2 = {thk:g} deg, got {angle:g} deg.")
    lerp_axis = (1 - INTERP_K) * np.asarray(A1) + INTERP_K * np.asarray(A2)
    if np.allclose(axis, lerp_axis / np.linalg.norm(lerp_axis), atol=1e-4):
        return Feedback(False, "the axis was interpolated linearly (and normalized). The lecture rotates it instead: "
                               "A_k = R_B(k phi) A_1 with B = A_1 x A_2 and phi the angle between the axes.")
    return Feedback(False, f"the angle is right, the axis is not: expected A_k = {np.round(Ak, 4).tolist()}, got "
                           f"{np.round(axis, 4).tolist()}. Rotate A_1 about B = A_1 x A_2 by k phi.")


def solution_antiparallel():
    return -60.0


def check_antiparallel(answer) -> Feedback:
    """``answer`` = the angle (deg) about +z that is the same rotation as 60 deg about -z."""
    if not_answered(answer):
        return _placeholder_feedback("an angle in degrees about the axis +z")
    try:
        t = float(np.asarray(answer, dtype=float))
    except (TypeError, ValueError):
        return Feedback(False, f"expected one angle in degrees, got {answer!r}.")
    if not np.isfinite(t):
        return Feedback(False, f"expected a finite angle in degrees, got {t}.")
    wrapped = (t + 60.0 + 180.0) % 360.0 - 180.0
    if abs(wrapped) < 1e-6:
        return Feedback(True, f"(-z, 60 deg) = (z, {t:g} deg): flipping the axis flips the sense of rotation. With "
                              "both endpoints about +z, B = A1 x A2 = 0 means 'same axis': just lerp the angle.")
    if abs((t - 60.0 + 180.0) % 360.0 - 180.0) < 1e-6:
        return Feedback(False, "60 deg about +z is the first endpoint itself, not 60 deg about -z. Turning the axis "
                               "around reverses the direction of rotation (right-hand rule).")
    if np.isclose(abs(t), np.pi / 3, atol=1e-6):
        return Feedback(False, "the angle is asked in degrees, not radians.")
    return Feedback(False, f"{t:g} deg about +z is a different rotation. Hint: (A, theta) and (-A, -theta) are "
                           "the same rotation.")
