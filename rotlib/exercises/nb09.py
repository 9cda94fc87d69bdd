"""Exercises for notebook 09, the exponential map.

- :func:`check_expmap_lab` (a lab): ``exp`` written by the student, rotation vector -> unit quaternion,
  including the zero vector and tiny angles; tested on 40 vectors against ``rotlib.expmap_to_quat``.
- :func:`check_log_vector`: the rotation vector (in the ball ``|v| <= pi``) of ``Q``,
  a quaternion with ``w < 0``.
- :func:`check_outer_representative`: the equivalent of ``V_LONG`` on the next layer out,
  ``2 pi < |v| <= 3 pi``.
- :func:`check_safe_radius`: the largest ``|v|`` below the shell where both cross-direction singular values of
  the Jacobian are still at least ``1/2``.

Every wrong answer gets a diagnosis and a hint, never the expected value; ``solution("name")`` shows one.
"""

from __future__ import annotations

import numpy as np

from ..expmap import expmap_to_matrix, expmap_to_quat
from ._core import (
    Feedback,
    Mistake,
    check_function,
    close,
    exercise,
    otherwise,
    predict,
    refuse_lab_answer,
    solutions,
    to_array,
    wrong,
)

__all__ = [
    "Q",
    "V_LONG",
    "check_expmap_lab",
    "solution_expmap_lab",
    "expmap_lab_inputs",
    "check_log_vector",
    "solution_log_vector",
    "check_outer_representative",
    "solution_outer_representative",
    "check_safe_radius",
    "solution_safe_radius",
    "solution",
    "predict",
]


solution = solutions(globals())


# --- lab: exp by hand ------------------------------------------------------------------


def solution_expmap_lab(v):
    """q = [cos(θ/2), sin(θ/2)/θ v], θ = |v|; below θ = 1e-4 the factor sin(θ/2)/θ is its Taylor series."""
    v = np.asarray(v, dtype=float)
    theta = np.linalg.norm(v)
    if theta < 1e-4:
        k = 0.5 - theta**2 / 48  # sin(θ/2)/θ = 1/2 - θ²/48 + ...: no 0/0 at v = 0
    else:
        k = np.sin(theta / 2) / theta
    return np.concatenate([[np.cos(theta / 2)], k * v])


def _no_half_angle(v):
    t = np.linalg.norm(v)
    return np.concatenate([[np.cos(t)], np.sin(t) * np.asarray(v) / t])


def _axis_not_normalized(v):
    t = np.linalg.norm(v)
    return np.concatenate([[np.cos(t / 2)], np.sin(t / 2) * np.asarray(v)])


def _degrees_cos_sin(v):
    t = np.linalg.norm(v)
    return np.concatenate([[np.cos(np.radians(t) / 2)], np.sin(np.radians(t) / 2) * np.asarray(v) / t])


def _through_degrees(v):
    t = np.linalg.norm(v)
    return np.concatenate([[np.cos(np.degrees(t) / 2)], np.sin(np.degrees(t) / 2) * np.asarray(v) / t])


def _identity_when_small(v):
    return np.array([1.0, 0.0, 0.0, 0.0])


_LAB_WRONG = [
    (
        _identity_when_small,
        "you return the identity for a small but non-zero v: a tiny rotation is not the "
        "identity. Keep v's direction: sin(θ/2)/θ tends to 1/2, so q ≈ [1, v/2].",
    ),
    (
        _no_half_angle,
        "this is [cos θ, sin θ r]: a quaternion holds the HALF angle, [cos(θ/2), sin(θ/2) r]. "
        "Yours turns twice as far.",
    ),
    (
        _axis_not_normalized,
        "the vector part is sin(θ/2) v, but v has length θ, not 1: the axis is r = v/θ, so the "
        "vector part is sin(θ/2) v / θ (your quaternion is not unit length).",
    ),
    (
        _degrees_cos_sin,
        "this treats |v| as degrees: the length of a rotation vector is the angle in RADIANS, and "
        "np.sin / np.cos take radians as they are.",
    ),
    (
        _through_degrees,
        "the angle went through degrees before np.sin / np.cos: they take radians, and |v| already "
        "is the angle in radians.",
    ),
]


def expmap_lab_inputs(n: int = 40, seed: int = 9) -> list:
    """Rotation vectors for the lab: pi, beyond pi, 2 pi and random ones up to 3 pi, then tiny ones,
    then zero."""
    rng = np.random.default_rng(seed)
    edges = [
        np.array([0.3, -0.2, 0.1]),
        np.array([-2.0, 1.0, 0.5]),
        np.array([np.pi, 0, 0]),
        np.array([0, 0, 1.5 * np.pi]),
        2 * np.pi * np.array([0.6, 0, 0.8]),
    ]
    tiny = [
        np.array([0, 0, 5e-4]),
        np.array([0, 2e-5, 0]),
        np.array([0, -3e-9, 4e-9]),
        np.array([1e-12, 0, 0]),
        np.zeros(3),
    ]
    d = rng.normal(size=(max(n - len(edges) - len(tiny), 0), 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    rand = list(d * rng.uniform(0, 3 * np.pi, size=(len(d), 1)))
    return [(v,) for v in edges + rand + tiny]


def check_expmap_lab(fn) -> Feedback:
    """Your ``fn(v)`` -> ``[w, x, y, z]`` against ``rotlib.expmap_to_quat`` on 40 vectors
    (q and -q both count).

    The non-zero vectors come first (so a wrong formula is named), then the tiny ones, then v = 0.
    """
    what = "your exp (rotation vector -> quaternion)"
    key = "nb09-expmap-lab"
    hints = [
        "θ = |v| is the angle in radians and r = v/θ the axis; q = [cos(θ/2), sin(θ/2) r].",
        "For v = 0 the quotient sin(θ/2)/θ is 0/0; below a small θ use its series 1/2 - θ²/48.",
        "Compare with solution('expmap_lab') if you are stuck.",
    ]
    refused = refuse_lab_answer(
        fn,
        what,
        [
            (
                r"expmap_to_quat|axis_angle_to_quat|expmap_to_matrix|matrix_to_quat|from_axis_angle|\bQuaternion\b"
                r"|(?<!def )\bsolution_\w*\(",
                "write exp from the formula: your function may not call rotlib's conversions "
                "(they are the reference it is checked against).",
            )
        ],
    )
    if refused is not None:
        return refused
    inputs = expmap_lab_inputs()
    nonzero = [x for x in inputs if np.any(x[0])]
    fb = check_function(
        fn, expmap_to_quat, nonzero, what, wrong_impls=_LAB_WRONG, hint=hints, up_to_sign=True, key=key
    )
    if not fb:
        return fb
    try:
        with np.errstate(all="ignore"):
            q0 = to_array(fn(np.zeros(3)))
    except ZeroDivisionError as exc:
        return wrong(
            f"{what} raised ZeroDivisionError ({exc}) for v = 0: θ = |v| = 0 and you divide by it. "
            "The zero vector is a valid rotation (the identity).",
            hints[1:],
            key=key,
        )
    except Exception as exc:  # the student's code: report it, do not crash the notebook
        return wrong(f"{what} raised {type(exc).__name__}: {exc} for v = 0.", hints[1:], key=key)
    if q0.shape == (4,) and not np.isfinite(q0).all():
        return wrong(
            f"{what} is right on all {len(nonzero)} non-zero vectors but returns nan for v = 0: "
            "sin(θ/2)/θ is 0/0 there. The zero vector is a valid rotation (the identity).",
            hints[1:],
            key=key,
        )
    return check_function(
        fn, expmap_to_quat, inputs, what, wrong_impls=_LAB_WRONG, hint=hints, up_to_sign=True, key=key
    )


# --- 1. log of a quaternion with w < 0 ----------------------------------------------------

#: The quaternion of exercise 1, written with w < 0 (as a product or a lerp may hand it to you).
Q = np.array([-0.5, 0.5, 0.5, 0.5])


def solution_log_vector():
    q = -Q if Q[0] < 0 else Q  # the same rotation, with w >= 0
    u = q[1:]
    theta = 2 * np.arctan2(np.linalg.norm(u), q[0])
    return theta * u / np.linalg.norm(u)


_LOG = solution_log_vector()


def _same_rotation(a, b):
    return float(np.linalg.norm(a)) < 1e3 and np.allclose(expmap_to_matrix(a), expmap_to_matrix(b), atol=1e-6)


def _direction_only(a):
    n = float(np.linalg.norm(a))
    return n > 0 and np.allclose(a / n, _LOG / np.linalg.norm(_LOG), atol=1e-6)


@exercise(
    "the rotation vector of Q, with |v| <= π",
    solution_log_vector,
    "the canonical -Q = [0.5, -0.5, -0.5, -0.5] is 120 degrees about -(1, 1, 1)/√3; the log "
    "map answers inside the ball.",
    mistakes=[
        Mistake(
            lambda a: _same_rotation(a, _LOG) and np.linalg.norm(a) > np.pi + 1e-9,
            lambda a: (
                f"it is the same rotation, but |v| = {np.linalg.norm(a):.4f} > π: 2 acos(w) with w < 0 "
                "gives an angle over 180 degrees. The log map answers inside the ball."
            ),
            ["flip the whole quaternion first (q and -q are one rotation) so that w >= 0."],
        ),
        Mistake(
            -_LOG,
            "the right length, but the opposite axis: a different rotation (the inverse).",
            ["after making w >= 0, the axis is the vector part divided by its length, signs included."],
        ),
        Mistake(
            lambda a: close(np.radians(a), _LOG, 1e-4),
            "the length is the angle in degrees; a rotation vector's length is in radians.",
            (),
        ),
        Mistake(
            lambda a: abs(np.linalg.norm(a) - 1) < 1e-6,
            "that is a unit vector: in the exponential map the length of v is the angle, v = θ r.",
            (),
        ),
        Mistake(
            _direction_only,
            lambda a: f"the right direction, but the length {np.linalg.norm(a):.4f} is not the angle.",
            ["the angle is θ = 2 atan2(|u|, w), twice the angle in the 4D formula (the half angle)."],
        ),
    ],
    hints=["θ = 2 atan2(|u|, w) and v = θ u/|u| for q = [w, u] with w >= 0."],
)
def check_log_vector(answer) -> Feedback:
    """The rotation vector v with |v| <= pi of the rotation Q (mind the sign of w)."""


# --- 2. the next layer out ----------------------------------------------------------------

#: A rotation vector outside the ball |v| <= pi: 270 degrees about +z (= 90 degrees about -z).
V_LONG = np.array([0.0, 0.0, 1.5 * np.pi])


def solution_outer_representative():
    r = V_LONG / np.linalg.norm(V_LONG)
    candidates = [V_LONG + 2 * np.pi * k * r for k in range(-3, 4)]
    return next(v for v in candidates if 2 * np.pi < np.linalg.norm(v) <= 3 * np.pi)


@exercise(
    "the equivalent of V_LONG with 2π < |v| <= 3π",
    solution_outer_representative,
    "all the vectors (θ + 2πk) r are one rotation; on this line the one between 2π and 3π points along -z.",
    mistakes=[
        Mistake(
            lambda a: close(np.radians(a), solution_outer_representative(), 1e-4),
            "those look like degrees; a rotation vector's length is the angle in radians.",
            (),
        ),
        Mistake(
            lambda a: not _same_rotation(a, V_LONG),
            lambda a: f"that vector (|v| = {np.linalg.norm(a):.4f}) is a different rotation from V_LONG.",
            [
                "adding a full turn 2π along the SAME axis line keeps the rotation; which way along the line "
                "is a full turn from V_LONG?",
                "V_LONG is 270° about +z; 270° - 360° = -90°; one more full turn the same way ...",
            ],
        ),
        Mistake(
            lambda a: np.linalg.norm(a) <= 2 * np.pi,
            lambda a: f"the same rotation, but |v| = {np.linalg.norm(a):.4f} is not between 2π and 3π.",
            ["go one full turn further along the same axis line, past the shell |v| = 2π."],
        ),
        otherwise(
            lambda a: f"the same rotation, but |v| = {np.linalg.norm(a):.4f} > 3π: one full turn too far.",
            ["step back by 2π along the axis line."],
        ),
    ],
)
def check_outer_representative(answer) -> Feedback:
    """The rotation vector with 2 pi < |v| <= 3 pi that is the same rotation as V_LONG."""


# --- 3. how close to the shell ---------------------------------------------------------------


def _cross_sv(theta):
    return 2 * np.sin(theta / 2) / theta


def solution_safe_radius():
    lo, hi = np.pi, 2 * np.pi  # 2 sin(θ/2)/θ falls from 2/π to 0 here: bisect for 1/2
    for _ in range(60):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if _cross_sv(mid) >= 0.5 else (lo, mid)
    return lo


_SAFE = solution_safe_radius()


def _one_value(answer, what):
    """One number, also as a one-element list ([4.5])."""
    try:
        return float(to_array(answer).reshape(())), None
    except (TypeError, ValueError):
        return None, Feedback(
            False, f"expected {what} as one number, got {type(answer).__name__} {str(answer)[:40]!r}."
        )


def _which_side(a):
    if not 0 < a < 2 * np.pi:
        side = "the radius lies between 0 and the shell 2π"
    elif a > _SAFE:
        side = "there the cross singular value is already below 1/2"
    else:
        side = "a larger |v| still keeps both cross singular values at least 1/2"
    return f"the largest |v| (radians) with cross singular values >= 1/2: {side}."


@exercise(
    "the largest |v| (radians) with cross singular values >= 1/2",
    solution_safe_radius,
    lambda a: (
        f"2 sin(θ/2)/θ = 1/2 at θ ≈ {a:.3f} rad: inside that radius no direction of rotation costs more than "
        "twice its angle in v."
    ),
    parse=_one_value,
    atol=2e-3,
    mistakes=[
        Mistake(
            lambda a: abs(np.radians(a) - _SAFE) <= 0.05,
            "that looks like degrees; give the radius in radians.",
            (),
        ),
        Mistake(
            np.pi,
            "at |v| = π the cross singular value is 2/π ≈ 0.64, still above 1/2: you can go farther.",
            (),
            atol=1e-3,
        ),
        Mistake(
            lambda a: a > 0 and abs(np.sin(a) / a - 0.5) < 2e-3,
            "that solves sin θ / θ = 1/2; the cross singular value is 2 sin(θ/2)/θ (the half angle).",
            (),
        ),
        Mistake(
            lambda a: a > 0 and abs(2 * np.pi - a - _SAFE) < 2e-3,
            "that is the distance from the shell 2π, not the radius |v| itself.",
            (),
        ),
        otherwise(_which_side),
    ],
    hints=[
        "solve 2 sin(θ/2)/θ = 1/2 between π and 2π (bisection, or read the plot and refine).",
        "evaluate 2*np.sin(t/2)/t on np.linspace(np.pi, 2*np.pi, 100001) and take the "
        "last t where it is >= 0.5.",
    ],
)
def check_safe_radius(answer) -> Feedback:
    """The largest |v| in (0, 2 pi) at which both cross-direction singular values are still >= 1/2."""
