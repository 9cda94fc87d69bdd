"""Exercises for notebook 09, the exponential map.

- :func:`check_rotation_vector`: the rotation vector of 120 degrees about (1, 1, 0)/sqrt(2).
- :func:`check_reparameterized`: the shorter equivalent of ``V_LONG`` (``|v| > pi``).
- :func:`check_shell_radius`: the smallest non-zero ``|v|`` where every direction is the identity.
"""

from __future__ import annotations

import numpy as np

from ..expmap import expmap_reparameterize, expmap_to_matrix
from ._core import Feedback, _placeholder_feedback, check_array, not_answered, parse_numbers

__all__ = [
    "AXIS", "ANGLE", "V_LONG",
    "check_rotation_vector", "solution_rotation_vector",
    "check_reparameterized", "solution_reparameterized",
    "check_shell_radius", "solution_shell_radius",
]

#: The axis and angle of the first exercise.
AXIS = np.array([1.0, 1.0, 0.0]) / np.sqrt(2.0)
ANGLE = np.radians(120.0)
#: A rotation vector outside the ball |v| <= pi: 270 degrees about +z (= 90 degrees about -z).
V_LONG = np.array([0.0, 0.0, 1.5 * np.pi])


def solution_rotation_vector():
    return ANGLE * AXIS


def check_rotation_vector(answer) -> Feedback:
    """v = θ r for θ = ANGLE about AXIS."""
    what = "the rotation vector v = θ r"
    if not_answered(answer):
        return _placeholder_feedback(what)
    a, bad = parse_numbers(answer, 3, what)
    if bad is not None:
        return bad
    expected = ANGLE * AXIS
    n = float(np.linalg.norm(a))
    if np.allclose(a, AXIS, atol=1e-6):
        return Feedback(False, "that is the unit axis r: in the exponential map the length of v is the angle, v = θ r.")
    if np.allclose(a, np.degrees(ANGLE) * AXIS, atol=1e-4):
        return Feedback(False, f"the length {n:.1f} is the angle in degrees; use radians (θ = np.radians(120)).")
    if abs(n - ANGLE) < 1e-6 and not np.allclose(a, expected, atol=1e-6):
        return Feedback(False, f"the length {n:.4f} is right (the angle), but the direction must be the axis {np.round(AXIS, 4).tolist()}.")
    return check_array(a, expected, what, "v = θ r with θ in radians and r the unit axis.")


def solution_reparameterized():
    theta = np.linalg.norm(V_LONG)
    return V_LONG * (theta - 2.0 * np.pi) / theta


def check_reparameterized(answer) -> Feedback:
    """The rotation vector with |v| <= pi that is the same rotation as V_LONG."""
    what = "the short rotation vector equivalent to V_LONG"
    if not_answered(answer):
        return _placeholder_feedback(what)
    a, bad = parse_numbers(answer, 3, what)
    if bad is not None:
        return bad
    expected = expmap_reparameterize(V_LONG)
    if np.allclose(a, V_LONG, atol=1e-6):
        return Feedback(False, f"that is V_LONG itself, |v| = {np.linalg.norm(V_LONG):.4f} > π. Subtract 2π from the "
                               "length: v (|v| - 2π)/|v|.")
    if np.allclose(a, -expected, atol=1e-6):
        return Feedback(False, "right length, wrong direction: 270 degrees about +z is 90 degrees about -z, so the "
                               "short vector points along -z. Your vector is a different rotation.")
    same = np.allclose(expmap_to_matrix(a), expmap_to_matrix(V_LONG), atol=1e-6)
    if same and np.linalg.norm(a) > np.pi + 1e-9:
        return Feedback(False, f"it is the same rotation, but |v| = {np.linalg.norm(a):.4f} is still larger than π.")
    return check_array(a, expected, what, "v (|v| - 2π)/|v|: the same axis line, the other way, length 2π - |v|.")


def solution_shell_radius():
    return 2.0 * np.pi


def check_shell_radius(answer) -> Feedback:
    """The smallest |v| > 0 at which every direction of v gives the identity rotation."""
    what = "the radius |v| of the singular shell (radians)"
    if not_answered(answer):
        return _placeholder_feedback(what)
    try:
        a = float(np.asarray(answer, dtype=float).reshape(()))
    except (TypeError, ValueError):
        return Feedback(False, f"expected {what} as one number, got {answer!r}.")
    if abs(a - np.pi) < 1e-6:
        return Feedback(False, "at |v| = π, v and -v are the same 180 degree turn (a seam, not a singularity); "
                               "the identity comes back at a full turn.")
    if abs(a - 360.0) < 1e-6:
        return Feedback(False, "right idea in degrees; answer in radians.")
    return check_array(a, 2.0 * np.pi, what, "A full turn about any axis is the identity.")
