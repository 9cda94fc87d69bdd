"""Exercises for notebook 07, quaternion interpolation.

- :func:`check_slerp_quarter`: slerp a quarter of the way from the identity to
  120 degrees about z, by the slide's formula.
- :func:`check_short_arc`: the end point slerp really uses when ``q0 . q1 < 0``.
- :func:`check_fastest_part`: where nlerp turns fastest.
"""

from __future__ import annotations

import numpy as np

from ..axis_angle import axis_angle_to_quat
from ..interpolation import nlerp, quat_lerp, slerp
from ._core import Feedback, _placeholder_feedback, check_choice, not_answered, parse_numbers

__all__ = [
    "Q0", "Q1", "Q_NEG",
    "check_slerp_quarter", "solution_slerp_quarter",
    "check_short_arc", "solution_short_arc",
    "check_fastest_part", "solution_fastest_part",
]

#: The end points of the first exercise: the identity and 120 degrees about z.
Q0 = np.array([1.0, 0.0, 0.0, 0.0])
Q1 = axis_angle_to_quat([0.0, 0.0, 1.0], np.radians(120.0))
#: An end point on the far side of Q0 (Q0 . Q_NEG < 0): 150 degrees about x, written with w < 0.
Q_NEG = -axis_angle_to_quat([1.0, 0.0, 0.0], np.radians(150.0))


def _angle_deg(q):
    q = np.asarray(q, dtype=float)
    return float(np.degrees(2.0 * np.arctan2(np.linalg.norm(q[1:]), abs(q[0]))))


def solution_slerp_quarter():
    theta = np.arccos(np.dot(Q0, Q1))
    return Q0 * np.sin(0.75 * theta) / np.sin(theta) + Q1 * np.sin(0.25 * theta) / np.sin(theta)


def check_slerp_quarter(answer) -> Feedback:
    """``slerp(Q0, Q1, 1/4)`` as ``[w, x, y, z]``: 30 degrees about z (a quarter of 120)."""
    what = "slerp(Q0, Q1, 0.25) as [w, x, y, z]"
    if not_answered(answer):
        return _placeholder_feedback(what)
    a, bad = parse_numbers(answer, 4, what)
    if bad is not None:
        return bad
    expected = slerp(Q0, Q1, 0.25)
    if min(np.abs(a - expected).max(), np.abs(a + expected).max()) <= 1e-6:
        return Feedback(True, "slerp turns 1/4 of the 120 degrees: 30 degrees about z, at constant angular velocity.")
    norm = float(np.linalg.norm(a))
    if np.allclose(a, quat_lerp(Q0, Q1, 0.25), atol=1e-6):
        return Feedback(False, f"that is the plain lerp (1-t) q0 + t q1: its norm is {norm:.4f}, not 1, so it is "
                               "inside the 4D sphere. Use the sines of the slerp formula.")
    if np.allclose(a, nlerp(Q0, Q1, 0.25), atol=1e-6):
        return Feedback(False, f"that is nlerp: the right path, but it has turned {_angle_deg(a):.2f} degrees, not "
                               "30. Normalizing the chord does not space the angles evenly; use the sines.")
    if abs(norm - 1.0) > 1e-6:
        return Feedback(False, f"a rotation is a unit quaternion, yours has norm {norm:.4f}. "
                               "Check the weights sin((1-u)θ)/sinθ and sin(uθ)/sinθ with cos θ = q0·q1.")
    return Feedback(False, f"your quaternion turns {_angle_deg(a):.2f} degrees; slerp at u = 0.25 turns a quarter "
                           "of 120 degrees about z. Is θ the 4D angle arccos(q0·q1) = 60 degrees (half the rotation angle)?")


def solution_short_arc():
    return -Q_NEG if np.dot(Q0, Q_NEG) < 0 else Q_NEG


def check_short_arc(answer) -> Feedback:
    """The end point slerp should head for instead of ``Q_NEG`` (``Q0 . Q_NEG < 0``); the sign matters here."""
    what = "the end point to use in place of Q_NEG"
    if not_answered(answer):
        return _placeholder_feedback(what)
    a, bad = parse_numbers(answer, 4, what)
    if bad is not None:
        return bad
    d = float(np.dot(Q0, Q_NEG))
    if np.allclose(a, -Q_NEG, atol=1e-6):
        return Feedback(True, f"Q0·Q_NEG = {d:.3f} < 0, so -Q_NEG (the same rotation) is on Q0's side of the 4D "
                              "sphere: slerp to it takes the short way (150 degrees, not 210).")
    if np.allclose(a, Q_NEG, atol=1e-6):
        return Feedback(False, f"Q0·Q_NEG = {d:.3f} < 0: slerp to Q_NEG itself goes the long way round, a 210 "
                               "degree turn. Flip the sign: q and -q are the same rotation.")
    return Feedback(False, "it must be the same rotation as Q_NEG (so Q_NEG or -Q_NEG) and have a positive dot "
                           f"product with Q0; yours has dot {float(np.dot(Q0, a)):.3f}.")


def solution_fastest_part():
    return "middle"


def check_fastest_part(answer) -> Feedback:
    """Where along t does nlerp turn fastest: 'start', 'middle' or 'end'?"""
    return check_choice(
        answer, "middle", "where nlerp turns fastest ('start', 'middle' or 'end')",
        "nlerp cuts the chord into equal pieces; projected onto the sphere, the pieces near the middle of the "
        "chord cover the most arc, so the angular velocity peaks at t = 0.5 (the plot above shows it).",
    )
