"""Exercises for notebook 04: fixed angles, Euler angles and gimbal lock.

Angles in these exercises are in **degrees** (what the sliders show); the
checks convert with ``np.radians`` before calling rotlib.

- :func:`check_moving_equivalent`: the moving-axis sequence and angles that
  equal a given fixed-axis rotation (the lecture's "reverse order" rule).
- :func:`check_lost_dof`: a second, different angle triple that gives the same
  matrix at gimbal lock (the lost degree of freedom, found by hand).
- :func:`check_clamp`: a joint-limit function that clamps each Euler angle to
  its range (the lecture's "joint limit? easy").
"""

from __future__ import annotations

import numpy as np

from ..euler import euler_to_matrix
from ._core import Feedback, _placeholder_feedback, not_answered

__all__ = [
    "FIXED_SEQ",
    "FIXED_ANGLES",
    "LOCKED_SEQ",
    "LOCKED_ANGLES",
    "LIMITS_LO",
    "LIMITS_HI",
    "check_moving_equivalent",
    "solution_moving_equivalent",
    "check_lost_dof",
    "solution_lost_dof",
    "check_clamp",
    "solution_clamp",
]

#: Exercise 1: fixed axes, first 10 deg about world z, then 20 about world x, then 30 about world y.
FIXED_SEQ = "zxy"
FIXED_ANGLES = (10.0, 20.0, 30.0)

#: Exercise 2: moving axes "ZYX" at gimbal lock (middle angle +90 deg).
LOCKED_SEQ = "ZYX"
LOCKED_ANGLES = (30.0, 90.0, 10.0)

#: Exercise 3: limits of a shoulder-like joint, per angle of "ZYX" (degrees).
LIMITS_LO = (-90.0, -45.0, -30.0)
LIMITS_HI = (90.0, 45.0, 60.0)

_VALID_LETTERS = set("xyz")


def _matrix_deg(angles_deg, seq):
    return euler_to_matrix(np.radians(np.asarray(angles_deg, dtype=float)), seq)


def _parse_seq_angles(answer):
    """(seq, angles) from the student's ``("ABC", [a, b, c])``, or a Feedback saying what is wrong."""
    if not isinstance(answer, (tuple, list)) or len(answer) != 2:
        return Feedback(False, "expected a pair (sequence, angles), e.g. (\"XYZ\", [1.0, 2.0, 3.0]).")
    seq, angles = answer
    if not isinstance(seq, str) or len(seq) != 3 or not set(seq.lower()) <= _VALID_LETTERS:
        return Feedback(False, f"the sequence must be three letters from x, y, z, got {seq!r}.")
    if seq[0].lower() == seq[1].lower() or seq[1].lower() == seq[2].lower():
        return Feedback(False, f"{seq!r} repeats a letter twice in a row, which is not a valid Euler sequence.")
    if not (seq.isupper() or seq.islower()):
        return Feedback(False, f"{seq!r} mixes cases: use UPPERCASE for moving axes, lowercase for fixed axes.")
    try:
        a = np.asarray(angles, dtype=float)
    except (TypeError, ValueError):
        return Feedback(False, f"expected three angles in degrees, got {angles!r}.")
    if a.shape != (3,) or not np.isfinite(a).all():
        return Feedback(False, f"expected three finite angles in degrees, got shape {a.shape}.")
    return seq, a


def check_moving_equivalent(answer) -> Feedback:
    """``answer = (seq, angles_deg)``: moving axes (UPPERCASE) giving the same matrix as fixed 'zxy' (10, 20, 30)."""
    if not_answered(answer):
        return _placeholder_feedback('a pair ("ABC", [a, b, c]): a moving-axis sequence and its angles in degrees')
    parsed = _parse_seq_angles(answer)
    if isinstance(parsed, Feedback):
        return parsed
    seq, a = parsed
    target = _matrix_deg(FIXED_ANGLES, FIXED_SEQ)
    if seq.islower():
        return Feedback(False, f"{seq!r} is lowercase, i.e. fixed axes again. The exercise asks for moving axes (UPPERCASE).")
    got = _matrix_deg(a, seq)
    if np.allclose(got, target, atol=1e-6):
        return Feedback(True, f"{seq} with {np.round(a, 3).tolist()} deg about moving axes is the same rotation as "
                              f"fixed {FIXED_SEQ} {list(FIXED_ANGLES)}: the same rotations in reverse order.")
    if seq == FIXED_SEQ.upper():
        return Feedback(False, f"{seq} keeps the order of the fixed-axis sequence. Moving-axis rotations must be "
                               "written in REVERSE order (letters and angles) to equal the fixed-axis ones.")
    if seq == FIXED_SEQ[::-1].upper() and np.allclose(a, FIXED_ANGLES):
        return Feedback(False, f"the letters {seq} are reversed, but the angles are not: each angle belongs to its "
                               f"axis, so reverse the angles too.")
    return Feedback(False, f"{seq} with {np.round(a, 3).tolist()} deg is a different rotation. Hint: fixed "
                           f"{FIXED_SEQ!r} means R = R_y(30) R_x(20) R_z(10); read that product as moving axes.")


def solution_moving_equivalent():
    return (FIXED_SEQ[::-1].upper(), list(FIXED_ANGLES[::-1]))


def check_lost_dof(answer) -> Feedback:
    """``answer`` = angles (deg) for "ZYX", different from (30, 90, 10) but giving the same matrix."""
    if not_answered(answer):
        return _placeholder_feedback("three angles [alpha, beta, gamma] in degrees for the sequence 'ZYX'")
    try:
        a = np.asarray(answer, dtype=float)
    except (TypeError, ValueError):
        return Feedback(False, f"expected three angles in degrees, got {type(answer).__name__}.")
    if a.shape != (3,) or not np.isfinite(a).all():
        return Feedback(False, f"expected three finite angles [alpha, beta, gamma] in degrees, got shape {a.shape}.")
    target = _matrix_deg(LOCKED_ANGLES, LOCKED_SEQ)
    got = _matrix_deg(a, LOCKED_SEQ)
    same_rotation = np.allclose(got, target, atol=1e-6)
    if not same_rotation and np.all(np.abs(a) <= 2 * np.pi) and np.allclose(
            _matrix_deg(np.degrees(a), LOCKED_SEQ), target, atol=1e-6):
        return Feedback(False, f"{np.round(a, 4).tolist()} looks like radians; give the angles in degrees.")
    wrapped = np.mod(a - np.asarray(LOCKED_ANGLES) + 180.0, 360.0) - 180.0
    if same_rotation and np.allclose(wrapped, 0.0, atol=1e-6):
        return Feedback(False, "that is the original triple (up to multiples of 360 deg). Find a genuinely different "
                               "alpha and gamma with the same matrix.")
    if same_rotation:
        return Feedback(True, f"{np.round(a, 3).tolist()} and {list(LOCKED_ANGLES)} give the same rotation: at "
                              "beta = 90 deg only alpha - gamma matters, one degree of freedom is gone.")
    if abs(((a[1] - 90.0) + 180.0) % 360.0 - 180.0) > 1e-6:
        return Feedback(False, f"beta = {a[1]:g} deg changes the rotation. Keep beta = 90 deg (the lock) and trade "
                               "alpha against gamma.")
    s, d = a[0] + a[2], a[0] - a[2]
    if np.isclose((s - 40.0 + 180.0) % 360.0 - 180.0, 0.0, atol=1e-6):
        return Feedback(False, "you kept alpha + gamma = 40 deg. For 'ZYX' at beta = +90 deg it is the difference "
                               "alpha - gamma that stays fixed (compute R for both and compare).")
    return Feedback(False, f"with beta = 90 deg the rotation depends on alpha - gamma; yours is {d:g} deg, the "
                           f"target's is {LOCKED_ANGLES[0] - LOCKED_ANGLES[2]:g} deg.")


def solution_lost_dof():
    return [LOCKED_ANGLES[0] + 25.0, 90.0, LOCKED_ANGLES[2] + 25.0]


_CLAMP_CASES = (
    [0.0, 0.0, 0.0],
    [120.0, 10.0, 10.0],
    [-100.0, -60.0, 70.0],
    [45.0, 50.0, -31.0],
    [-90.0, 45.0, 60.0],
)


def check_clamp(answer) -> Feedback:
    """``answer`` = a function ``angles_deg (3,) -> clamped angles``, each angle limited to [LIMITS_LO, LIMITS_HI]."""
    if not_answered(answer):
        return _placeholder_feedback("a function clamp(angles) that limits each angle to [LIMITS_LO, LIMITS_HI]")
    if not callable(answer):
        return Feedback(False, f"expected a function (def clamp(angles): ...), got {type(answer).__name__}.")
    lo, hi = np.asarray(LIMITS_LO), np.asarray(LIMITS_HI)
    for case in _CLAMP_CASES:
        expected = np.clip(case, lo, hi)
        try:
            result = answer(np.array(case))
            if not_answered(result):
                return _placeholder_feedback("the clamped angles in your function's return statement")
            got = np.asarray(result, dtype=float)
        except Exception as exc:  # the student's code: report, don't crash
            return Feedback(False, f"your function raised {type(exc).__name__}: {exc} for angles {case}.")
        if got.shape != (3,):
            return Feedback(False, f"for {case} your function returned shape {got.shape}; expected 3 angles.")
        if not np.allclose(got, expected, atol=1e-9):
            bad = int(np.argmax(np.abs(got - expected)))
            why = "inside its range, it should be left unchanged" if lo[bad] <= case[bad] <= hi[bad] else (
                f"outside [{lo[bad]:g}, {hi[bad]:g}], it should become {expected[bad]:g}")
            return Feedback(False, f"for angles {case} you returned {np.round(got, 3).tolist()}, expected "
                                   f"{expected.tolist()}: angle {bad} ({case[bad]:g}) is {why}.")
    return Feedback(True, "each angle is clamped on its own: Euler-angle joint limits really are this easy.")


def solution_clamp():
    lo, hi = np.asarray(LIMITS_LO), np.asarray(LIMITS_HI)
    return lambda angles: np.clip(angles, lo, hi)

