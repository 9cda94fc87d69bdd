"""Exercises for notebook 05: axis-angle.

Answers are ``(axis, angle_deg)`` pairs (angles in **degrees**, as the
sliders show; the axis any non-zero length) or single angles in degrees. The
checks compare *rotations* (``axis_angle_to_matrix``), so ``(-A, -theta)`` is
as good as ``(A, theta)``, and recognise the typical wrong answers without
printing the expected one.

- :func:`check_composition`: axis-angle of "first 90 deg about z, then 90 deg about x".
- :func:`check_rodrigues` (lab): Rodrigues' formula as a function ``rodrigues(axis, angle)``.
- :func:`check_lecture_interp` (lab): the lecture's interpolation
  ``lecture_interp(A1, theta1, A2, theta2, k)``.
- :func:`check_antiparallel`: rewrite (-z, 60 deg) with the axis +z, so that B = A1 x A2 causes no trouble.
- :func:`check_half_turn_singular`: is the (azimuth, elevation, theta) description
  singular at theta = 180 deg?
"""

from __future__ import annotations

import numpy as np

from ..axis_angle import axis_angle_to_matrix, axis_angle_to_quat, quat_to_axis_angle
from ..interpolation import axis_angle_interp, slerp
from ..quaternion import quat_multiply
from ._core import (
    Feedback,
    Mistake,
    check_choice,
    degrees_apart,
    exercise,
    lab,
    otherwise,
    parse_scalar,
    predict,
    random_axis_angles,
    solutions,
    to_array,
)

__all__ = [
    "FIRST",
    "SECOND",
    "check_composition",
    "solution_composition",
    "check_rodrigues",
    "solution_rodrigues",
    "check_lecture_interp",
    "solution_lecture_interp",
    "check_antiparallel",
    "solution_antiparallel",
    "check_half_turn_singular",
    "solution_half_turn_singular",
    "solution",
    "predict",
]

#: Exercise 1: first FIRST, then SECOND, as (axis, angle in degrees).
FIRST = ((0.0, 0.0, 1.0), 90.0)
SECOND = ((1.0, 0.0, 0.0), 90.0)


solution = solutions(globals())


def _angle(x):
    """One angle from a number or text like "-60", "300°" (ValueError otherwise)."""
    if isinstance(x, str):
        return parse_scalar(x)
    a = np.asarray(x, dtype=float)
    if a.shape != ():
        raise ValueError(f"expected one angle, got shape {a.shape}")
    return float(a)


def _parse_axis_angle(answer):
    """(unit axis, angle_deg) from ``(axis, angle)``, or a Feedback naming the defect."""
    if not isinstance(answer, (tuple, list)) or len(answer) != 2:
        return Feedback(False, "expected a pair (axis, angle_in_degrees), e.g. ([0, 0, 1], 45.0).")
    axis, angle = answer
    try:
        a = to_array(axis)
        t = _angle(angle)
    except (TypeError, ValueError):
        return Feedback(False, f"expected an axis of 3 numbers and one angle in degrees, got {answer!r}.")
    if a.shape != (3,) or not np.isfinite(a).all() or not np.isfinite(t):
        return Feedback(
            False, f"expected a finite axis of shape (3,) and a finite angle, got axis shape {a.shape}."
        )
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


# --- exercise 1: composition ---------------------------------------------------------------


def solution_composition():
    q1 = axis_angle_to_quat(FIRST[0], np.radians(FIRST[1]))
    q2 = axis_angle_to_quat(SECOND[0], np.radians(SECOND[1]))
    axis, angle = quat_to_axis_angle(quat_multiply(q2, q1))  # first q1, then q2: q3 = q2 q1
    return {"axis": axis.tolist(), "angle_deg": float(np.degrees(angle))}


_TARGET = _R(*SECOND) @ _R(*FIRST)
_SUMMED = np.radians(FIRST[1]) * np.asarray(FIRST[0]) + np.radians(SECOND[1]) * np.asarray(SECOND[0])


def _axis_angle_pair(answer, what):
    if isinstance(answer, dict) and {"axis", "angle_deg"} <= set(answer):
        answer = (answer["axis"], answer["angle_deg"])
    parsed = _parse_axis_angle(answer)
    return (None, parsed) if isinstance(parsed, Feedback) else (parsed, None)


def _is(rotation):
    return lambda pair: _same(_R(*pair), rotation)


@exercise(
    "the combined rotation",
    solution_composition,
    "found by converting to quaternions (or matrices), multiplying q3 = q2 q1 and converting back. "
    "Neither the axis nor the angle is a sum of the inputs.",
    parse=_axis_angle_pair,
    accept=_is(_TARGET),
    ask="a pair (axis, angle_in_degrees) for the combined rotation",
    hints=[
        "convert each rotation to a quaternion (or a matrix), multiply, and convert back.",
        "rl.axis_angle_to_quat for each, then q3 = q2 q1 (first q1 stands on the right), "
        "then rl.quat_to_axis_angle.",
        "follow the x axis by hand: 90 deg about z sends x to y, then 90 deg about x sends y to z. "
        "The combined axis is the one direction that comes back to itself.",
    ],
    mistakes=[
        Mistake(
            lambda pair: abs(pair[1]) <= 2 * np.pi and _same(_R(pair[0], np.degrees(pair[1])), _TARGET),
            lambda pair: (
                f"the axis is right and the angle {pair[1]:g} looks like radians; give it in degrees."
            ),
            (),
        ),
        Mistake(
            _is(_R(*FIRST) @ _R(*SECOND)),
            "that is the other order (first about x, then about z). 'First q1, "
            "then q2' is q3 = q2 q1 (matrices: R2 @ R1).",
        ),
        Mistake(
            _is(_R(_SUMMED, np.degrees(np.linalg.norm(_SUMMED)))),
            "that adds the two rotation vectors (axis times angle). Rotations do not add.",
        ),
        Mistake(
            lambda pair: np.isclose(abs(pair[1]) % 360.0, 180.0, atol=1e-3),
            "the angles do not simply add up (90 + 90 = 180 is not the combined angle).",
        ),
        otherwise(
            lambda pair: (
                f"your rotation is {_angle_between_deg(_R(*pair), _TARGET):.3g} deg away from the "
                "combined one."
            )
        ),
    ],
)
def check_composition(answer) -> Feedback:
    """``answer = (axis, angle_deg)`` of: first 90 deg about z, then 90 deg about x."""


# --- exercise 2 (lab): Rodrigues' formula ------------------------------------------------------


def solution_rodrigues(axis, angle):
    """R = I + sin(theta) [r]x + (1 - cos(theta)) [r]x^2 with the unit axis r = A / |A|; theta in radians."""
    r = np.asarray(axis, dtype=float)
    r = r / np.linalg.norm(r)
    K = np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * (K @ K)


def _cross_matrix(a):
    a = np.asarray(a, dtype=float)
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def _rod_unnormalized(axis, angle):
    K = _cross_matrix(axis)
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def _rod_transposed(axis, angle):
    return solution_rodrigues(axis, angle).T


def _rod_degrees(axis, angle):
    return solution_rodrigues(axis, np.radians(angle))


def _rod_half_angle(axis, angle):
    return solution_rodrigues(axis, angle / 2)


def _rod_mixed_forms(axis, angle):
    r = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    return np.eye(3) + np.sin(angle) * _cross_matrix(r) + (1 - np.cos(angle)) * np.outer(r, r)


def rodrigues_inputs():
    """The lab's inputs: angle 0, tiny, pi, near pi, negative, then 35 random axes of random length."""
    return random_axis_angles(40, seed=5, unit_axis=False)


@lab(
    "rodrigues(axis, angle)",
    axis_angle_to_matrix,
    rodrigues_inputs,
    hints=[
        "test your function on a case you know: rodrigues([0, 0, 1], np.pi / 2) @ "
        "[1, 0, 0] must be [0, 1, 0].",
        "[r]x is the matrix with [r]x @ p == np.cross(r, p); check that first, then sin and cos.",
    ],
    forbidden=[
        (
            r"\b(axis_angle_to_matrix|axis_angle_to_quat|quat_to_matrix|expmap_to_matrix|expmap_to_quat|from_axis_angle|"
            r"euler_to_matrix|rot_[xyz]|from_rotvec|expm)\b",
            "build R from the formula itself (I, [r]x, sin, cos): rotlib's conversions are what your "
            "function is checked against.",
        ),
    ],
    mistakes=[
        (
            _rod_transposed,
            "it rotates by -theta: the sin(theta) [r]x term has the wrong sign, or [r]x is transposed "
            "(the result is the transpose of R). [r]x p must equal the cross product r x p.",
        ),
        (
            _rod_unnormalized,
            "the axis is not normalized: this input's axis is not of length 1, and the formula needs "
            "the unit axis r = A / |A|.",
        ),
        (
            _rod_degrees,
            "the angle is already in radians: converting it with np.radians shrinks it by a factor 180/pi.",
        ),
        (_rod_half_angle, "theta/2 belongs to quaternions; Rodrigues' formula uses the full angle theta."),
        (
            _rod_mixed_forms,
            "two forms are mixed: with [r]x^2 the first term is I, with r r^T it is cos(theta) I "
            "([r]x^2 = r r^T - I).",
        ),
    ],
)
def check_rodrigues(fn) -> Feedback:
    """Lab: ``fn(axis, angle)`` returns the 3x3 matrix of a rotation by ``angle`` (radians) about ``axis``
    (any length)."""


# --- exercise 3 (lab): the lecture's interpolation -------------------------------------------------


def solution_lecture_interp(A1, theta1, A2, theta2, k):
    """The lecture's scheme: theta_k lerped, A_k = R_B(k phi) A1 with B = A1 x A2;
    returns (unit A_k, theta_k)."""
    A1 = np.asarray(A1, dtype=float) / np.linalg.norm(A1)
    A2 = np.asarray(A2, dtype=float) / np.linalg.norm(A2)
    theta_k = (1 - k) * theta1 + k * theta2
    B = np.cross(A1, A2)
    if np.linalg.norm(B) < 1e-12:  # parallel axes: nothing to rotate about, phi = 0
        return A1, theta_k
    phi = np.arccos(np.clip(A1 @ A2, -1.0, 1.0))
    A_k = axis_angle_to_matrix(B, k * phi) @ A1  # rl.axis_angle_to_matrix: R_B(k phi)
    return A_k / np.linalg.norm(A_k), theta_k


def _pair(result):
    """A student's ``(A_k, theta_k)`` as 4 numbers (what the lab compares)."""
    if not isinstance(result, (tuple, list)) or len(result) != 2:
        raise TypeError("return the pair (A_k, theta_k): a unit axis (3 numbers) and an angle in radians")
    axis, theta = result
    return np.concatenate([np.ravel(np.asarray(axis, dtype=float)), np.ravel(np.asarray(theta, dtype=float))])


def _interp_slerp(A1, t1, A2, t2, k):
    q = slerp(axis_angle_to_quat(A1, t1), axis_angle_to_quat(A2, t2), k)
    return quat_to_axis_angle(q)


def _interp_lerp_axis(A1, t1, A2, t2, k):
    A1, A2 = np.asarray(A1, float) / np.linalg.norm(A1), np.asarray(A2, float) / np.linalg.norm(A2)
    a = (1 - k) * A1 + k * A2
    return a / np.linalg.norm(a), (1 - k) * t1 + k * t2


def _interp_backwards(A1, t1, A2, t2, k):
    A1n = np.asarray(A1, float) / np.linalg.norm(A1)
    A2n = np.asarray(A2, float) / np.linalg.norm(A2)
    B = np.cross(A2n, A1n)
    if np.linalg.norm(B) < 1e-12:
        return A1n, (1 - k) * t1 + k * t2
    phi = np.arccos(np.clip(A1n @ A2n, -1.0, 1.0))
    return solution_rodrigues(B, k * phi) @ A1n, (1 - k) * t1 + k * t2


def _interp_swapped_k(A1, t1, A2, t2, k):
    axis, _ = solution_lecture_interp(A1, t1, A2, t2, k)
    return axis, k * t1 + (1 - k) * t2


def _interp_not_unit(A1, t1, A2, t2, k):
    axis, theta = solution_lecture_interp(A1, t1, A2, t2, k)
    return axis * np.linalg.norm(A1), theta


def _interp_no_k(A1, t1, A2, t2, k):
    _, theta = solution_lecture_interp(A1, t1, A2, t2, k)
    return np.asarray(A2, float) / np.linalg.norm(A2), theta


def lecture_interp_inputs():
    """(A1, theta1, A2, theta2, k): k = 0 and 1, parallel axes (B = 0),
    axes of any length, then random ones."""
    rng = np.random.default_rng(55)
    z, x, y = np.array([0.0, 0, 1]), np.array([1.0, 0, 0]), np.array([0.0, 1, 0])
    out = [
        (z, 0.5, x, 2.0, 0.0),
        (z, 0.5, x, 2.0, 1.0),
        (y, 0.7, z, 1.7, 0.25),
        (z, 0.3, 3 * z, 2.5, 0.5),
        (2 * x, -1.0, x, 1.0, 0.3),  # parallel: B = 0
        (np.array([1.0, 1, 0]), 1.2, np.array([0.0, 2, 2]), -0.4, 0.6),
        (x, 0.4, np.array([-1.0, 0.2, 0]), 2.2, 0.5),
    ]  # phi near 170 deg
    while len(out) < 36:
        A1, A2 = rng.normal(size=3) * rng.uniform(0.3, 3), rng.normal(size=3) * rng.uniform(0.3, 3)
        c = A1 @ A2 / (np.linalg.norm(A1) * np.linalg.norm(A2))
        if c < -0.99:  # antiparallel axes have no B at all: not part of the lab
            continue
        out.append(
            (
                A1,
                float(rng.uniform(-np.pi, np.pi)),
                A2,
                float(rng.uniform(-np.pi, np.pi)),
                float(rng.uniform(0, 1)),
            )
        )
    return out


@lab(
    "lecture_interp(A1, theta1, A2, theta2, k)",
    axis_angle_interp,
    lecture_interp_inputs,
    read=_pair,
    ask="your function lecture_interp (pass it by name)",
    hints=[
        "work the input it names by hand: B = A1 x A2, phi = the angle between the axes, "
        "A_k = R_B(k phi) A1.",
        "parallel axes give B = 0: there is nothing to rotate about and phi = 0, so the axis stays A_1 (test "
        "np.linalg.norm(B) against a tiny number before you build R_B).",
    ],
    forbidden=[
        (
            r"\b(axis_angle_interp|slerp|nlerp|interpolate|quat_lerp|expmap_lerp)\b",
            "write the lecture's formulas yourself: rotlib's interpolation is what your function is checked "
            "against (rl.axis_angle_to_matrix for R_B is fine).",
        ),
    ],
    mistakes=[
        (
            _interp_slerp,
            "that is slerp's rotation, written as axis and angle. The lecture's scheme interpolates the "
            "axis and the angle separately and lands elsewhere: use its formulas.",
        ),
        (
            _interp_lerp_axis,
            "the axis was interpolated linearly (and normalized). The lecture rotates it instead: "
            "A_k = R_B(k phi) A_1, at constant speed about B = A_1 x A_2.",
        ),
        (
            _interp_backwards,
            "the axis turns away from A_2: B = A_1 x A_2 (in this order), and a positive angle k phi "
            "about B takes A_1 towards A_2.",
        ),
        (_interp_swapped_k, "theta_k runs backwards: at k = 0 it must be theta_1, at k = 1 theta_2."),
        (
            _interp_not_unit,
            "the axis has the length of A_1: normalize A_1 and A_2 first (or A_k at the end) and return "
            "a unit axis.",
        ),
        (_interp_no_k, "the axis is A_2 for every k: rotate A_1 by k phi, not by phi."),
    ],
)
def check_lecture_interp(fn) -> Feedback:
    """Lab: ``fn(A1, theta1, A2, theta2, k)`` returns ``(A_k, theta_k)``:
    a unit axis and an angle (radians)."""


# --- exercise 4: antiparallel endpoints ------------------------------------------------------------


def solution_antiparallel():
    return -60.0


def _one_angle(answer, what):
    try:
        t = _angle(answer)
    except (TypeError, ValueError):
        return None, Feedback(False, f"expected one angle in degrees, got {answer!r}.")
    if not np.isfinite(t):
        return None, Feedback(False, f"expected a finite angle in degrees, got {t}.")
    return t, None


@exercise(
    "an angle in degrees about the axis +z",
    solution_antiparallel,
    lambda t: (
        f"(-z, 60 deg) = (z, {t:g} deg): flipping the axis flips the sense of rotation. With both endpoints "
        "about +z, B = A1 x A2 = 0 means 'same axis': just lerp the angle."
    ),
    parse=_one_angle,
    accept=lambda t: degrees_apart(t, -60.0) < 1e-6,
    hints=[
        "point your right thumb along -z and curl your fingers: which way do they turn, seen from +z?",
        "section 1 showed two ways of writing one rotation with a different axis.",
    ],
    mistakes=[
        Mistake(
            lambda t: degrees_apart(t, 60.0) < 1e-6,
            "60 deg about +z is the first endpoint itself, not 60 deg "
            "about -z. Turning the axis around reverses the direction of "
            "rotation (right-hand rule).",
        ),
        Mistake(
            lambda t: np.isclose(abs(t), np.pi / 3, atol=1e-6),
            "the angle is asked in degrees, not radians.",
            (),
        ),
        otherwise(lambda t: f"{t:g} deg about +z is a different rotation."),
    ],
)
def check_antiparallel(answer) -> Feedback:
    """``answer`` = the angle (deg) about +z that is the same rotation as 60 deg about -z."""


# --- exercise 5: ambiguity is not singularity ---------------------------------------------------------


def solution_half_turn_singular():
    return "no"


def check_half_turn_singular(answer) -> Feedback:
    """``answer`` = "yes" or "no": does (azimuth, elevation, theta) lose a direction at theta = 180 deg
    (elevation 30)?"""
    return check_choice(
        answer,
        {"no", "not singular", "regular", "false"},
        "'yes' or 'no' (singular at theta = 180 deg?)",
        "at theta = 180 deg the description is two-to-one ((A, 180) and (-A, 180) are one rotation), but "
        "each point is regular: all three singular values stay away from 0. Ambiguity is not singularity; "
        "the chart loses a direction only at theta = 0, 360 deg and at elevation +-90 deg.",
        wrong_explanations={
            "yes": (
                "(A, 180 deg) and (-A, 180 deg) are the same rotation, so two settings of the sliders "
                "give one rotation. But a singular point is one where some slider direction moves nothing. "
                "Compute the singular values there with the cell of section 2b and look at the smallest one."
            ),
        },
        hint=(
            "a singular point is where a slider direction moves nothing (a singular value is 0), "
            "not where two settings give the same rotation."
        ),
        options=["yes", "no"],
        key="nb05.half_turn",
    )
