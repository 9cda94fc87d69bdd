"""Exercises for notebook 04: fixed angles, Euler angles and gimbal lock.

Angles the student types are in **degrees** (what the sliders show); the
checks convert with ``np.radians`` before calling rotlib. The lab works in
radians, like rotlib.

- :func:`check_moving_equivalent`: the moving-axis sequence and angles that
  equal a given fixed-axis rotation (the lecture's "reverse order" rule, for an
  order the notebook did not show).
- :func:`check_lost_dof`: a second, different angle triple that gives the same
  matrix at gimbal lock (the lost degree of freedom, found by hand).
- :func:`check_euler_zyx` (lab): Euler angles from a matrix for the moving
  order "ZYX", gimbal lock included, against ``rl.matrix_to_euler``.
- :func:`check_lock_angles`: the middle angles at which each of the 12 orders
  locks (Tait–Bryan and proper Euler differ).

A wrong answer gets a diagnosis and a hint, never the expected answer;
``solution("name")`` shows a reference solution on request.
"""

from __future__ import annotations

import math
import re
import warnings

import numpy as np

from ..euler import (
    EULER_SEQUENCES,
    GimbalLockWarning,
    euler_singular_values,
    euler_to_matrix,
    matrix_to_euler,
    wrap_angle,
)
from ..matrix import rot_x, rot_y, rot_z
from ._core import (
    Feedback,
    Mistake,
    ask_for,
    degrees_apart,
    exercise,
    lab,
    not_answered,
    otherwise,
    parse_scalar,
    predict,
    right,
    solutions,
    to_array,
    wrong,
)

__all__ = [
    "solution",
    "predict",
    "FIXED_SEQ",
    "FIXED_ANGLES",
    "LOCKED_SEQ",
    "LOCKED_ANGLES",
    "LIMITS_LO",
    "LIMITS_HI",
    "ORDERS",
    "check_moving_equivalent",
    "solution_moving_equivalent",
    "check_lost_dof",
    "solution_lost_dof",
    "check_euler_zyx",
    "solution_euler_zyx",
    "check_lock_angles",
    "solution_lock_angles",
]


solution = solutions(globals())


#: Exercise 1: fixed axes, first 10 deg about world z, then 20 about world x, then 30 about world y.
FIXED_SEQ = "zxy"
FIXED_ANGLES = (10.0, 20.0, 30.0)

#: Exercise 2: moving axes "ZYX" at gimbal lock (middle angle +90 deg).
LOCKED_SEQ = "ZYX"
LOCKED_ANGLES = (30.0, 90.0, 10.0)

#: Section 6: limits of a shoulder-like joint, per angle of "ZYX" (degrees).
LIMITS_LO = (-90.0, -45.0, -30.0)
LIMITS_HI = (90.0, 45.0, 60.0)

#: The 12 orders (lowercase; the UPPERCASE twins lock at the same middle angles).
ORDERS = tuple(s for s in EULER_SEQUENCES if s.islower())
_TAIT_BRYAN = tuple(s for s in ORDERS if len(set(s)) == 3)
_PROPER = tuple(s for s in ORDERS if len(set(s)) == 2)

_VALID_LETTERS = set("xyz")


def _matrix_deg(angles_deg, seq):
    return euler_to_matrix(np.radians(np.asarray(angles_deg, dtype=float)), seq)


def _angles_deg(angles):
    """Three finite angles from numbers, a list or text ("[30, 20, 10]", "30°, 20°, 10°"), or None."""
    try:
        a = to_array(angles)
    except (TypeError, ValueError):
        return None
    return a if a.shape == (3,) and np.isfinite(a).all() else None


def _parse_seq_angles(answer, what):
    """``((seq, angles), None)`` from the student's ``("ABC", [a, b, c])``,
    or ``(None, Feedback)`` saying what is wrong."""
    if not isinstance(answer, (tuple, list)) or len(answer) != 2:
        return None, Feedback(False, 'expected a pair (sequence, angles), e.g. ("XYZ", [1.0, 2.0, 3.0]).')
    seq, angles = answer
    if not isinstance(seq, str) or len(seq.strip()) != 3 or not set(seq.strip().lower()) <= _VALID_LETTERS:
        return None, Feedback(False, f"the sequence must be three letters from x, y, z, got {seq!r}.")
    seq = seq.strip()
    if seq[0].lower() == seq[1].lower() or seq[1].lower() == seq[2].lower():
        return None, Feedback(
            False, f"{seq!r} repeats a letter twice in a row, which is not a valid Euler sequence."
        )
    if not (seq.isupper() or seq.islower()):
        return None, Feedback(
            False, f"{seq!r} mixes cases: use UPPERCASE for moving axes, lowercase for fixed axes."
        )
    a = _angles_deg(angles)
    if a is None:
        return None, Feedback(False, f"expected three finite angles in degrees, got {str(angles)[:40]!r}.")
    return (seq, a), None


# --- 1. the reverse-order rule for another order --------------------------------------


def solution_moving_equivalent():
    """Reverse the letters (UPPERCASE) and the angles."""
    return (FIXED_SEQ[::-1].upper(), list(FIXED_ANGLES[::-1]))


_FIXED = _matrix_deg(FIXED_ANGLES, FIXED_SEQ)


def _moving_and_the_same(seq_angles):
    seq, a = seq_angles
    return seq.isupper() and np.allclose(_matrix_deg(a, seq), _FIXED, atol=1e-6)


@exercise(
    "a moving-axis sequence and its angles in degrees",
    solution_moving_equivalent,
    lambda sa: (
        f"{sa[0]} with {np.round(sa[1], 3).tolist()} deg about moving axes is the same rotation as fixed "
        f"{FIXED_SEQ} {list(FIXED_ANGLES)}: the same turns, read in reverse order."
    ),
    parse=_parse_seq_angles,
    accept=_moving_and_the_same,
    ask='a pair ("ABC", [a, b, c]): a moving-axis sequence and its angles in degrees',
    mistakes=[
        Mistake(
            lambda sa: sa[0].islower(),
            lambda sa: (
                f"{sa[0]!r} is lowercase, i.e. fixed axes again. The exercise "
                "asks for moving axes (UPPERCASE)."
            ),
        ),
        Mistake(
            lambda sa: np.allclose(euler_to_matrix(sa[1], sa[0]), _FIXED, atol=1e-6),
            "the angles look like radians; give them in degrees.",
        ),
        Mistake(
            lambda sa: sa[0] == FIXED_SEQ.upper(),
            lambda sa: (
                f"{sa[0]} keeps the order of the fixed-axis sequence. Moving-axis rotations equal the "
                "fixed-axis ones only when written in REVERSE order (letters and angles)."
            ),
        ),
        Mistake(
            lambda sa: sa[0] == FIXED_SEQ[::-1].upper() and np.allclose(sa[1], FIXED_ANGLES),
            "the letters are reversed, but the angles are not: each angle belongs to its axis, "
            "so it moves with its letter.",
        ),
        otherwise(
            lambda sa: f"{sa[0]} with {np.round(sa[1], 3).tolist()} deg is a different rotation.",
            [
                "fixed 'zxy' means R = R_y(30) R_x(20) R_z(10) (z first, applied on the right); "
                "read that product as turns about moving axes, left to right.",
                "in a moving-axis sequence the matrices multiply in the order of the letters: "
                "'ABC' with (a, b, c) is R_A(a) R_B(b) R_C(c). Match that with R_y(30) R_x(20) R_z(10).",
            ],
        ),
    ],
)
def check_moving_equivalent(answer) -> Feedback:
    """``answer = (seq, angles_deg)``: moving axes (UPPERCASE) giving the same matrix as fixed 'zxy'
    (10, 20, 30)."""


# --- 2. the lost degree of freedom -----------------------------------------------------------


def solution_lost_dof():
    """Shift alpha and gamma by the same amount: alpha - gamma stays."""
    return [LOCKED_ANGLES[0] + 25.0, 90.0, LOCKED_ANGLES[2] + 25.0]


_LOCKED = _matrix_deg(LOCKED_ANGLES, LOCKED_SEQ)


def _three_angles(answer, what):
    a = _angles_deg(answer)
    if a is None:
        return None, Feedback(False, f"expected {what}, got {str(answer)[:40]!r}.")
    return a, None


def _locked_rotation(a):
    return np.allclose(_matrix_deg(a, LOCKED_SEQ), _LOCKED, atol=1e-6)


def _original_triple(a):
    return np.allclose(np.degrees(wrap_angle(np.radians(a - np.asarray(LOCKED_ANGLES)))), 0.0, atol=1e-6)


@exercise(
    "three finite angles [alpha, beta, gamma] in degrees",
    solution_lost_dof,
    lambda a: (
        f"{np.round(a, 3).tolist()} and {list(LOCKED_ANGLES)} give the same rotation: "
        "at beta = 90 deg only one combination of alpha and gamma matters, one degree of freedom is gone."
    ),
    parse=_three_angles,
    accept=lambda a: _locked_rotation(a) and not _original_triple(a),
    ask="three angles [alpha, beta, gamma] in degrees for the sequence 'ZYX'",
    mistakes=[
        Mistake(
            lambda a: (
                not _locked_rotation(a) and np.all(np.abs(a) <= 2 * np.pi) and _locked_rotation(np.degrees(a))
            ),
            "these look like radians; give the angles in degrees.",
        ),
        Mistake(
            _original_triple,
            "that is the original triple (up to multiples of 360 deg). Find a genuinely "
            "different alpha and gamma with the same matrix.",
        ),
        Mistake(
            lambda a: degrees_apart(a[1], 90.0) > 1e-6,
            lambda a: (
                f"beta = {a[1]:g} deg changes the rotation (and unlocks the gimbal). Keep the lock and "
                "trade alpha against gamma."
            ),
        ),
        Mistake(
            lambda a: degrees_apart(a[0] + a[2], LOCKED_ANGLES[0] + LOCKED_ANGLES[2]) <= 1e-6,
            "you kept alpha + gamma. For 'ZYX' at beta = +90 deg it is the difference alpha - gamma that "
            "stays fixed (compute R for both triples and compare).",
        ),
        otherwise(
            "with beta = 90 deg the matrix depends on one combination of alpha and gamma only, "
            "and yours is not the target's.",
            [
                "the Why? under the gimbal writes R_z(α) R_y(90°) R_x(γ) as a single turn about z followed "
                "by R_y(90°): which combination of α and γ is that turn?",
                "change α and γ by the same amount.",
            ],
        ),
    ],
)
def check_lost_dof(answer) -> Feedback:
    """``answer`` = angles (deg) for "ZYX", different from (30, 90, 10) but giving the same matrix."""


# --- 3. lab: Euler angles from a matrix, moving "ZYX" ----------------------------------------


def solution_euler_zyx(R):
    """R = R_z(a) R_y(b) R_x(c): -R[2,0] = sin b; column 0 gives a, row 2 gives c; at lock c = 0."""
    R = np.asarray(R, dtype=float)
    b = np.arcsin(np.clip(-R[2, 0], -1.0, 1.0))
    if math.hypot(R[0, 0], R[1, 0]) < 1e-12:  # cos b = 0: gimbal lock, only a -+ c is determined
        return np.array([np.arctan2(-R[0, 1], R[1, 1]), b, 0.0])
    return np.array([np.arctan2(R[1, 0], R[0, 0]), b, np.arctan2(R[2, 1], R[2, 2])])


def _wrap(x):
    y = wrap_angle(x)
    return math.pi if abs(y + math.pi) < 1e-9 else y


def _canonical(angles):
    """The one triple the lab compares: first and third angle wrapped to (-pi, pi];
    at lock (cos b ~ 0) a -+ c, b, 0.

    At lock every triple with the same a -+ c is right; comparing that combination accepts them all.
    """
    a = np.asarray(angles, dtype=float)
    if a.shape != (3,) or not np.isfinite(a).all():
        return a
    al, be, ga = (float(v) for v in a)
    if abs(math.cos(be)) < 1e-7:
        al, ga = al - ga if math.sin(be) > 0 else al + ga, 0.0
    return np.array([_wrap(al), be, _wrap(ga)])


def _ref_euler_zyx(R):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", GimbalLockWarning)
        return _canonical(matrix_to_euler(R, "ZYX"))


def _canonical_output(got):
    """A student's angles as the triple the lab compares (an output that is no triple stays as it is)."""
    try:
        return _canonical(to_array(got))
    except (TypeError, ValueError):
        return got


_YP = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])  # R_y(+90°), exactly
_YM = _YP.T  # R_y(-90°), exactly


def _euler_zyx_inputs():
    """Matrices: the identity, half turns, exact and rounded gimbal locks, near-lock,
    then random rotations."""
    rng = np.random.default_rng(4)
    out = [
        np.eye(3),
        euler_to_matrix([0.3, -0.5, 1.1], "ZYX"),
        euler_to_matrix([-2.2, 0.9, -0.6], "ZYX"),
        rot_x(math.pi),
        rot_y(math.pi),
        rot_z(math.pi),
        rot_z(0.4) @ _YP,
        rot_z(-2.0) @ _YP @ rot_x(0.0),
        rot_z(1.0) @ _YM,
        rot_z(3.0) @ _YM,
        euler_to_matrix([0.7, math.pi / 2, 0.3], "ZYX"),
        euler_to_matrix([-1.2, -math.pi / 2, 2.0], "ZYX"),
        euler_to_matrix([0.5, math.pi / 2 - 1e-5, -0.4], "ZYX"),
        euler_to_matrix([2.9, -1.4, -3.0], "ZYX"),
    ]
    for _ in range(22):
        ang = [
            rng.uniform(-math.pi, math.pi),
            rng.uniform(-math.pi / 2, math.pi / 2),
            rng.uniform(-math.pi, math.pi),
        ]
        out.append(euler_to_matrix(ang, "ZYX"))
    return [(R,) for R in out]


def _naive_zyx(R):
    b = np.arcsin(np.clip(-R[2, 0], -1.0, 1.0))
    return np.array([np.arctan2(R[1, 0], R[0, 0]), b, np.arctan2(R[2, 1], R[2, 2])])


def _arctan_zyx(R):
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.array(
            [np.arctan(R[1, 0] / R[0, 0]), np.arcsin(np.clip(-R[2, 0], -1, 1)), np.arctan(R[2, 1] / R[2, 2])]
        )


def _beta_sign_zyx(R):
    a = solution_euler_zyx(R)
    return np.array([a[0], -a[1], a[2]])


def _other_triple(R):
    a = solution_euler_zyx(R)
    return np.array([a[0] + math.pi, math.pi - a[1], a[2] + math.pi])


def _silent(seq):
    def angles(R):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", GimbalLockWarning)
            return matrix_to_euler(R, seq)

    return angles


@lab(
    "euler_zyx(R)",
    _ref_euler_zyx,
    _euler_zyx_inputs,
    read=_canonical_output,
    passing="euler_zyx itself",
    hints=[
        "multiply out R_z(α) R_y(β) R_x(γ) and find the entry that is ±sin β alone; then two entries of the "
        "first column give α, two of the last row give γ.",
        "the first column of R is R_z(α) R_y(β) e_x = (cos α cos β, sin α cos β, −sin β): which two entries "
        "give α through np.arctan2? The last row does the same for γ. Clip before np.arcsin, and treat "
        "cos β = 0 on its own.",
    ],
    forbidden=[
        (
            r"matrix_to_euler|quat_to_euler|as_euler|scipy",
            "write the formulas yourself: rl.matrix_to_euler (or scipy) is what this lab rebuilds.",
        ),
        (
            r"matrix_to_quat|matrix_to_axis_angle",
            "work on the entries of R directly (no detour through another representation).",
        ),
    ],
    mistakes=[
        (
            _naive_zyx,
            "at gimbal lock (cos β = 0) the entries your formulas for α and γ use are all 0, and "
            "arctan2(0, 0) = 0 gives a triple that does not reproduce R. At the lock only α ∓ γ is "
            "determined: read it from the entries that are left (look at column 1 of R) and set γ = 0, "
            "as rotlib does.",
        ),
        (
            lambda R: solution_euler_zyx(R)[::-1],
            "the angles are in reverse order: return (α, β, γ), α about z first.",
        ),
        (
            _silent("XYZ"),
            "these are the angles of R_x(α) R_y(β) R_z(γ) (moving 'XYZ'). For moving 'ZYX' the "
            "matrix is R_z(α) R_y(β) R_x(γ): α is about z.",
        ),
        (
            _silent("zyx"),
            "you read 'ZYX' as fixed axes (lowercase 'zyx', R = R_x(γ) R_y(β) R_z(α)). UPPERCASE "
            "means moving axes: R = R_z(α) R_y(β) R_x(γ).",
        ),
        (
            lambda R: solution_euler_zyx(np.asarray(R).T),
            "you read R^T (rows for columns): those are the angles of the inverse rotation's matrix.",
        ),
        (lambda R: np.degrees(solution_euler_zyx(R)), "the angles are in degrees; rotlib works in radians."),
        (
            _arctan_zyx,
            "np.arctan(y / x) loses the quadrant (and divides by zero at x = 0): use np.arctan2(y, x).",
        ),
        (_beta_sign_zyx, "β has the wrong sign: in R_z(α) R_y(β) R_x(γ) the entry R[2, 0] is −sin β."),
        (
            _other_triple,
            "your angles reproduce R, but they are the other triple (β outside [−90°, 90°]). Use "
            "rotlib's convention: β in [−π/2, π/2], α and γ in (−π, π].",
        ),
    ],
)
def check_euler_zyx(fn) -> Feedback:
    """LAB: ``fn(R)`` returns (alpha, beta, gamma) in radians with R = R_z(alpha) R_y(beta) R_x(gamma)
    ("ZYX")."""


# --- 4. the gimbal-lock angle of each of the 12 orders -------------------------------------------


def solution_lock_angles():
    """Tait–Bryan orders lock where cos(middle) = 0, proper Euler ones where sin(middle) = 0 (degrees)."""
    return {s: [-90.0, 90.0] if len(set(s)) == 3 else [0.0, 180.0] for s in ORDERS}


def _norm_deg(v):
    """An angle in degrees mapped to (-180, 180]."""
    y = 180.0 - (180.0 - v) % 360.0
    return 180.0 if abs(y + 180.0) < 1e-9 else y


def _values(v):
    """The list of angles (degrees) in one entry of the answer, or None."""
    if isinstance(v, (set, frozenset)):
        v = sorted(v, key=str)
    if isinstance(v, str):
        parts = [p for p in re.split(r"[,;\s]+", v.strip("[](){} ")) if p]
        try:
            return [parse_scalar(p) for p in parts]
        except ValueError:
            return None
    try:
        a = np.atleast_1d(to_array(v)).astype(float).ravel()
    except (TypeError, ValueError):
        return None
    return [float(x) for x in a] if np.isfinite(a).all() else None


def _sigma_min_deg(seq, beta_deg):
    return float(euler_singular_values(np.radians([20.0, beta_deg, 30.0]), seq)[-1])


def check_lock_angles(answer) -> Feedback:
    """``answer`` = {order: [middle angles in degrees where that order is gimbal-locked]}
    for the 12 orders."""
    key = "lock_angles"
    what = "a dict {order: [middle angles in degrees]} for the 12 orders"
    if not_answered(answer):
        return ask_for(what)
    if not isinstance(answer, dict):
        return Feedback(False, f"expected {what}, got {type(answer).__name__}.")
    given, raw = {}, {}
    for k, v in answer.items():
        seq = str(k).strip()
        if seq not in EULER_SEQUENCES:
            return Feedback(
                False,
                f"{k!r} is not one of the 12 orders (three letters from x, y, z, no letter twice in a row).",
            )
        vals = _values(v)
        if vals is None or not vals:
            return Feedback(False, f"for {k!r} expected a list of angles in degrees, got {str(v)[:40]!r}.")
        given.setdefault(seq.lower(), set()).update(round(_norm_deg(x), 3) + 0.0 for x in vals)
        raw.setdefault(seq.lower(), []).extend(vals)
    missing = [s for s in ORDERS if s not in given]
    if missing:
        return Feedback(
            False,
            f"{len(missing)} of the 12 orders are missing, e.g. {missing[0]!r} (an UPPERCASE key "
            "counts for its lowercase order: both lock at the same middle angles).",
        )
    expected = {s: set(v) for s, v in solution_lock_angles().items()}
    if given == expected:
        return right(
            "all 12 right: a Tait–Bryan order (three different axes) locks when the middle turn brings "
            "the third axle onto the first, a quarter turn; a proper Euler order (first axis = third axis) "
            "locks when the middle turn leaves them aligned, at no turn or a half turn.",
            key=key,
        )
    all_small = all(abs(x) <= math.pi + 1e-3 for vals in raw.values() for x in vals)
    as_deg = {s: {round(_norm_deg(math.degrees(x)), 1) + 0.0 for x in vals} for s, vals in raw.items()}
    if all_small and sum(as_deg[s] == expected[s] for s in ORDERS) >= 6:
        return wrong("the numbers look like radians; give the middle angles in degrees.", key=key)
    tb_values, proper_values = expected[_TAIT_BRYAN[0]], expected[_PROPER[0]]
    for s in ORDERS:
        if given[s] == expected[s]:
            continue
        proper = s in _PROPER
        family = (
            "a proper Euler order (first axis = third axis)"
            if proper
            else "a Tait–Bryan order (three different axes)"
        )
        if proper and given[s] <= tb_values:
            return wrong(
                f"{s!r} is {family}: at the middle angles you gave, its first and third axles are "
                "perpendicular, not aligned. When does the middle "
                "turn leave the third axle on the first one?",
                key=key,
            )
        if not proper and given[s] <= proper_values:
            return wrong(
                f"{s!r} is {family}: at the middle angles you gave, its first and third axles are two "
                "different axes, perpendicular. Which middle turn "
                "carries the third axle onto the first?",
                key=key,
            )
        extra = sorted(given[s] - expected[s])
        if extra:
            sig = _sigma_min_deg(s, extra[0])
            return wrong(
                f"for {s!r} ({family}), β = {extra[0]:g}° is not a lock: the smallest singular value of "
                f"its Jacobian is {sig:.3f} there, not 0.",
                key=key,
                hints=[
                    "compute rl.euler_singular_values(np.radians([20, b, 30]), order) for a range of b "
                    "and look for the zeros.",
                    "the first and third axles line up exactly when the Jacobian loses rank; look at "
                    "where the middle turn sends the third axis.",
                ],
            )
        return wrong(
            f"for {s!r} you found {len(given[s])} lock angle(s); within one full turn of the middle angle "
            "there are more. Angles that differ by 360° count once.",
            key=key,
        )
    return wrong("not all 12 are right yet.", key=key)
