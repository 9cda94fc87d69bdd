"""Exercises for notebook 07, quaternion interpolation.

- :func:`check_fastest_part`: a prediction, before the chord-vs-arc picture: which
  equal pieces of the chord cover the most arc once projected onto the circle?
- :func:`check_nlerp_time`: the ``t`` at which nlerp lands where slerp lands at
  ``u = 1/4`` (a number to reason out: nlerp and slerp weight the same two end
  points differently).
- :func:`check_slerp_quarter`: a quarter of the way from ``Q0`` to ``Q_NEG`` the
  *short* way (``Q0 . Q_NEG < 0``), without ``rl.slerp``.
- :func:`check_ribbon_end`: the belt trick: the body's quaternion after 450 degrees about x, *lifted* along
  the ribbon from the wall's [1, 0, 0, 0] (the sign matters: q and -q are two ends of the ribbon's path).
- :func:`check_unproject`: the picture of S^3: the unit quaternion that the stereographic projection from -1
  puts at a given point (the inverse of the projection; q and -q land at different points).
- :func:`check_slerp`: the lab, slerp from the formula, tested on many pairs
  including the edge cases (nearly equal end points, antipodal ones, a dot
  product that rounds above 1, ``q0 . q1 < 0``).

No checker prints the expected answer; ``solution("name")`` shows it on request.
"""

from __future__ import annotations

import re

import numpy as np

from ..axis_angle import axis_angle_to_quat
from ..interpolation import nlerp, quat_lerp, slerp
from ..quaternion import quat_multiply
from ._core import (
    Feedback,
    Mistake,
    as_number,
    ask_for,
    check_choice,
    check_function,
    check_rotation,
    close,
    close_up_to_sign,
    exercise,
    not_answered,
    predict,
    random_quaternions,
    solutions,
    wrong,
)

__all__ = [
    "Q0",
    "Q1",
    "Q_NEG",
    "U",
    "check_fastest_part",
    "solution_fastest_part",
    "check_nlerp_time",
    "solution_nlerp_time",
    "check_slerp_quarter",
    "solution_slerp_quarter",
    "check_slerp",
    "solution_slerp",
    "slerp_inputs",
    "RIBBON_TURN_DEG",
    "check_ribbon_end",
    "solution_ribbon_end",
    "S3_POINT",
    "check_unproject",
    "solution_unproject",
    "solution",
    "predict",
]

#: The end points of exercise 1: the identity and 120 degrees about z.
Q0 = np.array([1.0, 0.0, 0.0, 0.0])
Q1 = axis_angle_to_quat([0.0, 0.0, 1.0], np.radians(120.0))
#: The slerp parameter of exercise 1.
U = 0.25
#: An end point on the far side of Q0 (Q0 . Q_NEG < 0): 150 degrees about x, written with w < 0.
Q_NEG = -axis_angle_to_quat([1.0, 0.0, 0.0], np.radians(150.0))
#: The belt trick's exercise: the body turned by this many degrees about x.
RIBBON_TURN_DEG = 450.0
#: The picture of S^3: the point of 3D space whose unit quaternion the student finds.
S3_POINT = (0.0, 0.0, 2.0)


solution = solutions(globals())


def _turn(q):
    """Rotation angle (degrees) and unit axis of q, read as a rotation (q ~ -q)."""
    q = np.asarray(q, dtype=float)
    q = q / np.linalg.norm(q)
    q = -q if q[0] < 0 else q
    s = float(np.linalg.norm(q[1:]))
    return float(np.degrees(2.0 * np.arctan2(s, q[0]))), (q[1:] / s if s > 1e-12 else np.array([1.0, 0, 0]))


# --- a prediction: where does the chord cover the most arc? ---------------------------------


def solution_fastest_part():
    return "middle"


def check_fastest_part(answer) -> Feedback:
    """Equal pieces of the chord, projected onto the circle:
    longest arcs at the 'start', 'middle' or 'end'?"""
    why_ends = (
        "near the end points the chord runs almost along the circle, so a piece of chord there projects "
        "onto an arc barely longer than itself. Look for the place where the chord is farthest from the "
        "circle: there the rays from the centre fan out the most across one piece."
    )
    return check_choice(
        answer,
        {"middle", "center", "centre", "the middle"},
        "where equal chord pieces cover the most arc ('start', 'middle' or 'end')",
        "the middle of the chord is closest to the centre, so the rays from the centre through "
        "one chord piece spread widest there: nlerp, which is this projection, turns fastest half "
        "way and slowest at the ends.",
        wrong_explanations={
            "start": why_ends,
            "end": why_ends,
            "ends": why_ends,
            "the ends": why_ends,
            "everywhere the same": "that is what slerp does by construction; nlerp cuts the "
            "*chord* evenly, and the projection does not keep lengths.",
            "same": "that is what slerp does by construction; nlerp cuts the *chord* evenly, and "
            "the projection does not keep lengths.",
        },
        hint=(
            "draw two rays from the centre through the two ends of one chord piece, once near an end and "
            "once elsewhere: where are they farther apart when they reach the circle?"
        ),
        options=["start", "middle", "end"],
    )


# --- exercise 1: the nlerp time that matches slerp -------------------------------------------


def _nlerp_time(u, theta):
    return np.sin(u * theta) / (np.sin(u * theta) + np.sin((1.0 - u) * theta))


def solution_nlerp_time():
    theta = np.arccos(np.clip(Q0 @ Q1, -1.0, 1.0))  # the 4D angle, half the rotation angle
    return float(_nlerp_time(U, theta))  # (1-t) : t = sin((1-U)θ) : sin(Uθ)


_THETA = float(np.arccos(Q0 @ Q1))
_RATIO_HINT = (
    "nlerp(t) and slerp(u) are the same point when their weights are proportional: (1-t) : t = "
    "sin((1-u)θ) : sin(uθ)."
)


@exercise(
    "the t at which nlerp(Q0, Q1, t) = slerp(Q0, Q1, 1/4)",
    solution_nlerp_time,
    "the t at which nlerp(Q0, Q1, t) = slerp(Q0, Q1, 1/4): yes. nlerp's weights (1-t) and t must be "
    "in the ratio of slerp's weights sin((1-u)θ) : sin(uθ); the normalization then puts both on the "
    "same point of the sphere.",
    parse=as_number('e.g. 0.3 or "0.3"'),
    atol=1e-4,
    hints=[_RATIO_HINT, "Solve t / (1 - t) = sin(uθ) / sin((1-u)θ) for t, with u = 1/4 and cos θ = Q0·Q1."],
    mistakes=[
        Mistake(
            U,
            "t = u would be right only if nlerp moved at constant speed. It does not: it is slow near the "
            "end points, so after a quarter of the time it has not yet turned a quarter of the way.",
            _RATIO_HINT,
            atol=1e-9,
        ),
        Mistake(
            _nlerp_time(U, 2 * _THETA),
            "you used the rotation angle between Q0 and Q1 as θ. In slerp's weights θ "
            "is the 4D angle between the quaternions, cos θ = Q0·Q1: half the "
            "rotation angle.",
            (),
        ),
        Mistake(
            _nlerp_time(1 - U, _THETA),
            "that t lands three quarters of the way: the weights are swapped (Q0's "
            "weight is sin((1-u)θ), Q1's is sin(uθ)).",
            (),
        ),
        Mistake(
            lambda a: abs(a - np.degrees(solution_nlerp_time())) < 1e-2 or a < 0 or a > 1,
            "t is a fraction of the way, between 0 and 1.",
            (),
        ),
    ],
)
def check_nlerp_time(answer) -> Feedback:
    """The t with nlerp(Q0, Q1, t) the same rotation as slerp(Q0, Q1, U) (U = 1/4)."""


# --- exercise 2: a quarter of the short way ---------------------------------------------------


def solution_slerp_quarter():
    q1 = -Q_NEG if Q0 @ Q_NEG < 0 else Q_NEG  # the short way: the end point on Q0's side
    theta = np.arccos(np.clip(Q0 @ q1, -1.0, 1.0))
    return (np.sin((1 - 0.25) * theta) * Q0 + np.sin(0.25 * theta) * q1) / np.sin(theta)


def _long_way():
    th = float(np.arccos(np.clip(Q0 @ Q_NEG, -1, 1)))
    return (np.sin(0.75 * th) * Q0 + np.sin(0.25 * th) * Q_NEG) / np.sin(th)


def _rotation_angle_as_theta():
    """The formula with the rotation angle for θ (None where that angle makes it 0/0)."""
    th = float(2 * np.arccos(np.clip(Q0 @ -Q_NEG, -1, 1)))
    if not (np.isfinite(th) and np.sin(th) > 1e-9):
        return None
    return (np.sin(0.75 * th) * Q0 + np.sin(0.25 * th) * -Q_NEG) / np.sin(th)


_ROTATION_ANGLE = _rotation_angle_as_theta()
_NLERP = (
    "that is nlerp (it turns {:.2f} degrees): on the right great circle, but normalizing the chord does not "
    "space the angles evenly. Use slerp's sines."
)
_LERP = (
    "that is the plain lerp (1-t) q0 + t q1: its norm is {:.4f}, not 1, so it lies inside the 4D sphere. Use "
    "the sines of the slerp formula."
)


def _turns_about(exercise, a, expected):
    deg, axis = _turn(a)
    return check_rotation(
        a,
        expected,
        exercise.what,
        [
            f"yours turns {deg:.2f} degrees about {np.round(axis, 3).tolist()}. Slerp from the "
            "identity turns about the end point's axis, by a fraction u of the angle of the short arc.",
            "Flip Q_NEG if Q0·Q_NEG < 0, then q0 sin((1-u)θ)/sin θ + q1 sin(uθ)/sin θ with cos θ = q0·q1.",
        ],
        key=exercise.key,
    )


@exercise(
    "slerp(Q0, Q_NEG, 1/4), the short way, as [w, x, y, z]",
    solution_slerp_quarter,
    "a quarter of the short way: flip Q_NEG to -Q_NEG (same rotation, on Q0's side), and slerp turns a "
    "quarter of that arc's angle, at constant speed.",
    compare=close_up_to_sign,
    fallback=_turns_about,
    mistakes=[
        Mistake(
            _long_way(),
            lambda a: (
                f"that is a quarter of the *long* way round (it turns {_turn(a)[0]:.2f} "
                f"degrees, the other way about x). Q0·Q_NEG = {float(Q0 @ Q_NEG):.3f} < 0: the "
                "formula as printed heads for Q_NEG itself, across the far side of the 4D "
                "sphere."
            ),
            [
                "q and -q are the same rotation; which of the two is on Q0's side?",
                "Use -Q_NEG as the end point, then the formula.",
            ],
        ),
        Mistake(nlerp(Q0, Q_NEG, 0.25), lambda a: _NLERP.format(_turn(a)[0]), ()),
        Mistake(nlerp(Q0, Q_NEG, 0.25, shortest=False), lambda a: _NLERP.format(_turn(a)[0]), ()),
        Mistake(quat_lerp(Q0, -Q_NEG, 0.25), lambda a: _LERP.format(np.linalg.norm(a)), ()),
        Mistake(quat_lerp(Q0, Q_NEG, 0.25), lambda a: _LERP.format(np.linalg.norm(a)), ()),
        Mistake(
            lambda a: _ROTATION_ANGLE is not None and close_up_to_sign(a, _ROTATION_ANGLE),
            "θ in the formula is the 4D angle between the quaternions, cos θ = q0·q1, not the rotation angle "
            "(twice as large).",
            (),
        ),
        Mistake(
            lambda a: abs(np.linalg.norm(a) - 1.0) > 1e-6,
            lambda a: f"a rotation is a unit quaternion; yours has norm {np.linalg.norm(a):.4f}.",
            "Check the weights sin((1-u)θ)/sin θ and sin(uθ)/sin θ, with cos θ = q0·q1.",
        ),
    ],
)
def check_slerp_quarter(answer) -> Feedback:
    """slerp(Q0, Q_NEG, 1/4) the short way round, as [w, x, y, z] (q or -q)."""


# --- the lab: slerp from the formula ------------------------------------------------------------


def solution_slerp(q0, q1, t):
    """slerp from the formula: the short arc, the 4D angle θ, and no 0/0 when θ is tiny."""
    q0, q1 = np.asarray(q0, dtype=float), np.asarray(q1, dtype=float)
    d = q0 @ q1
    if d < 0:  # -q1 is the same rotation, on q0's side: the short way
        q1, d = -q1, -d
    theta = np.arccos(min(d, 1.0))  # round-off can push d a hair above 1
    if np.sin(theta) < 1e-6:  # (nearly) equal end points: sin θ -> 0, use lerp
        q = (1 - t) * q0 + t * q1
        return q / np.linalg.norm(q)
    return (np.sin((1 - t) * theta) * q0 + np.sin(t * theta) * q1) / np.sin(theta)


def _formula(q0, q1, t, flip=True, angle="4d", clip=True):
    q0, q1 = np.asarray(q0, dtype=float), np.asarray(q1, dtype=float)
    d = float(q0 @ q1)
    if flip and d < 0:
        q1, d = -q1, -d
    c = min(max(d, -1.0), 1.0) if clip else d
    theta = float(np.arccos(c))
    if angle == "rotation":
        theta = 2.0 * float(np.arccos(min(abs(c), 1.0)))
    return (np.sin((1 - t) * theta) * q0 + np.sin(t * theta) * q1) / np.sin(theta)


def _rounds_above_one():
    """A unit quaternion whose dot product with itself rounds to a hair above 1 (arccos of it is nan)."""
    rng = np.random.default_rng(1)
    while True:
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        if q @ q > 1.0:
            return q


def slerp_inputs(n=36, seed=7, split=False):
    """The lab's (q0, q1, t) triples: random pairs (about half with q0 . q1 < 0), then the edge cases.

    ``split=True`` returns ``(edges, regular)`` separately.
    """
    rng = np.random.default_rng(seed)
    qs = random_quaternions(2 * n, seed=seed)
    rounds_up = _rounds_above_one()
    a = qs[10]
    near = quat_multiply(axis_angle_to_quat([0.3, -0.2, 0.9], 2e-9), a)
    first = [
        (Q0, Q1, 0.5),  # the notebook's pair
        (Q0, Q_NEG, 0.25),  # q0 . q1 < 0: the short way
        (Q0, Q1, 0.0),
        (Q0, Q1, 1.0),
        (qs[11], -qs[12], 0.5),
    ]
    edges = [
        (a, a.copy(), 0.3),  # equal end points: sin θ = 0
        (a, near, 0.6),  # 2e-9 rad apart: sin θ -> 0
        (a, -a, 0.4),  # antipodal: the same rotation
        (rounds_up, rounds_up.copy(), 0.7),  # q0 . q0 rounds to 1.0000000000000002
    ]
    regular = list(first)
    for k in range(max(n - len(first) - len(edges), 0)):
        q0, q1 = qs[13 + 2 * k], qs[14 + 2 * k]
        regular.append((q0, q1, float(np.round(rng.uniform(0.05, 0.95), 3))))
    return (edges, regular) if split else regular + edges


def _nan_message(q0, q1):
    d = float(np.dot(q0, q1))
    if d > 1.0:
        return (
            "nan where q0·q1 rounds to a hair above 1 (here q0 = q1 and q0·q1 - 1 = "
            f"{d - 1:.1e}): arccos is nan outside [-1, 1]. Clip the dot product first."
        )
    if abs(abs(d) - 1.0) < 1e-9 and d < 0:
        return (
            "nan for antipodal end points (q1 = -q0, the same rotation): after the short-arc flip the end "
            "points coincide, θ = 0 and you divide by sin θ = 0. When sin θ is tiny, fall back to lerp "
            "(then normalize)."
        )
    return (
        "nan for (nearly) equal end points: θ -> 0 and sin((1-t)θ)/sin θ becomes 0/0. When sin θ is tiny, "
        "fall back to (1-t) q0 + t q1 (then normalize): the arc is straight at that scale."
    )


_SLERP_MISTAKES = [
    (
        lambda q0, q1, t: _formula(q0, q1, t, flip=False),
        "no short-arc flip. q0·q1 < 0 here, so the formula heads for q1 across the far side of the 4D sphere "
        "and the body turns the long way round. Use -q1 (the same rotation) when q0·q1 < 0.",
    ),
    (
        lambda q0, q1, t: nlerp(q0, q1, t),
        "that is nlerp, the normalized chord: on the right great circle, but it does not turn at "
        "constant speed. Use the sines.",
    ),
    (
        lambda q0, q1, t: _formula(q0, q1, t, angle="rotation"),
        "θ must be the 4D angle between the quaternions, cos θ = q0·q1, not the rotation angle between them "
        "(which is twice as large).",
    ),
    (
        lambda q0, q1, t: quat_lerp(q0, q1, t) if q0 @ q1 >= 0 else quat_lerp(q0, -q1, t),
        "that is the plain lerp (1-t) q0 + t q1: inside the 4D sphere, not unit length.",
    ),
    (
        lambda q0, q1, t: quat_lerp(q0, q1, t),
        "that is the plain lerp (1-t) q0 + t q1: inside the 4D sphere, not unit length.",
    ),
]


def check_slerp(fn) -> Feedback:
    """The lab: ``fn(q0, q1, t)`` returns slerp(q0, q1, t) (short way, unit length), without rl.slerp.

    The ordinary pairs come first (so a missing flip or a wrong θ is named before
    anything else), then the edge cases, where a nan gets its own diagnosis.
    (The student's function is called again on the failing input; it ran there already.)
    """
    what = "your slerp(q0, q1, t)"
    key = "nb07-slerp-lab"
    if not_answered(fn):
        return ask_for(what)
    edges, regular = slerp_inputs(split=True)
    options = dict(
        wrong_impls=_SLERP_MISTAKES,
        forbidden=[
            (
                r"\b(rl|rotlib|interpolation)\s*\.\s*(slerp|nlerp|interpolate|squad|quat_spline|expmap_lerp)\b",
                "write slerp from the formula with numpy (np.arccos, np.sin, the dot product), without "
                "rotlib's interpolation functions.",
            )
        ],
        hint=[
            "slerp(q0, q1, t) = q0 sin((1-t)θ)/sin θ + q1 sin(tθ)/sin θ with cos θ = q0·q1.",
            "Three details: flip q1 when q0·q1 < 0; clip the dot into [-1, 1]; when sin θ is tiny, use the "
            "normalized lerp.",
        ],
        atol=1e-7,
        up_to_sign=True,
        key=key,
    )
    inputs = regular + edges
    with np.errstate(all="ignore"):
        fb = check_function(fn, lambda q0, q1, t: slerp(q0, q1, t), inputs, what, **options)
        failed = re.search(r"fails on input (\d+) of", fb.message)
        if failed:  # a nan gets the diagnosis of its edge case
            q0, q1, t = inputs[int(failed.group(1)) - 1]
            got = np.asarray(fn(np.copy(q0), np.copy(q1), t), dtype=float)
            if not np.isfinite(got).all():
                return wrong(
                    f"{what} returns nan on input {failed.group(1)} of {len(inputs)}, q0 = "
                    f"{np.round(q0, 4).tolist()}, q1 = {np.round(q1, 4).tolist()}, t = {t}: "
                    + _nan_message(q0, q1),
                    key=key,
                )
    return fb


# --- the belt trick: the body's end of the ribbon, lifted ------------------------------------------------


def solution_ribbon_end():
    """[cos(alpha/2), sin(alpha/2) x] with alpha = 450 deg: the lift runs past -1 at 360 deg;
    no canonical sign."""
    half = np.radians(RIBBON_TURN_DEG) / 2
    return np.array([np.cos(half), np.sin(half), 0.0, 0.0])


_RIBBON = solution_ribbon_end()
_RIBBON_HINTS = [
    "the segments' quaternions are q_x(alpha s) = [cos(alpha s / 2), sin(alpha s / 2), 0, 0] for s from "
    "0 to 1, with no sign chosen on the way: follow them to s = 1.",
    "at 360 degrees the lift is at -1; a further 90 degrees moves it on by 45 degrees on S^3.",
]


@exercise(
    "the body end's lifted quaternion [w, x, y, z]",
    solution_ribbon_end,
    "the ribbon's path on S^3 has gone past -1 (360 degrees) and a further 45 degrees: the same orientation "
    "as 90 degrees about x, but the other of its two quaternions.",
    atol=1e-4,
    hints=_RIBBON_HINTS,
    mistakes=[
        Mistake(
            -_RIBBON,
            "that is the same orientation (90 degrees about x), but the other quaternion of it, the one "
            "with w > 0 that rl.axis_angle_to_quat would choose. The ribbon does not choose: its "
            "quaternions change continuously from [1, 0, 0, 0] at the wall.",
        ),
        Mistake(
            [np.cos(np.radians(RIBBON_TURN_DEG)), np.sin(np.radians(RIBBON_TURN_DEG)), 0, 0],
            "you used the full angle: a quaternion carries the half angle, [cos(alpha/2), sin(alpha/2) r].",
            _RIBBON_HINTS[:1],
        ),
        Mistake(
            lambda a: close(np.abs(a), np.abs(_RIBBON), 1e-4),
            "the sizes are right, one sign is off: w and x come from cos and sin of the same half angle; "
            "which quadrant is that half angle in?",
            _RIBBON_HINTS[1:],
        ),
        Mistake(
            lambda a: abs(float(np.linalg.norm(a)) - 1) > 1e-3,
            lambda a: f"a rotation's quaternion has length 1; yours has {np.linalg.norm(a):.4f}.",
        ),
    ],
)
def check_ribbon_end(answer) -> Feedback:
    """``answer`` = the body end's quaternion after RIBBON_TURN_DEG about x, lifted along the ribbon
    (sign matters)."""


# --- the picture of S^3: undo the stereographic projection ------------------------------------------------


def solution_unproject():
    """x = v / (1 + w) undone: |x|^2 = (1 - w) / (1 + w), so w = (1 - |x|^2) / (1 + |x|^2),
    v = 2 x / (1 + |x|^2)."""
    x = np.asarray(S3_POINT, dtype=float)
    n2 = x @ x
    return np.concatenate([[(1 - n2) / (1 + n2)], 2 * x / (1 + n2)])


_Q3 = solution_unproject()
_X3 = np.asarray(S3_POINT, dtype=float)
_CENTRAL = np.concatenate([[1.0], _X3]) / np.sqrt(1 + _X3 @ _X3)
_UNPROJECT_HINTS = [
    "write q = [w, v] with v = k x (the projection keeps the direction); then v / (1 + w) = x and "
    "w^2 + |v|^2 = 1 are two equations for w and k.",
    "|x|^2 = |v|^2 / (1 + w)^2 = (1 - w^2) / (1 + w)^2 = (1 - w) / (1 + w): solve for w first.",
]
_CENTRAL_PROJECTION = (
    "that is [1, x] normalized: the central projection v / w (from the centre of S^3), not the "
    "stereographic one v / (1 + w)."
)


@exercise(
    "the unit quaternion projected to S3_POINT",
    solution_unproject,
    "w = (1 - |x|^2) / (1 + |x|^2) and v = 2x / (1 + |x|^2): a point outside the unit sphere is a quaternion "
    "with w < 0, a rotation by more than 180 degrees written the long way.",
    ask="the unit quaternion projected to S3_POINT as [w, x, y, z]",
    atol=1e-4,
    hints=_UNPROJECT_HINTS,
    mistakes=[
        Mistake(
            -_Q3,
            "that is -q: the same rotation, but the projection sends it elsewhere, to -x / |x|^2 (inside the "
            "unit sphere, on the other side). Here q and -q are two different points.",
            _UNPROJECT_HINTS[1:],
        ),
        Mistake(
            [-_Q3[0], *_Q3[1:]],
            "the sign of w is off: that quaternion projects from -1 to x / |x|^2 (it is what "
            "the projection from +1, v / (1 - w), would send to this point).",
            _UNPROJECT_HINTS[1:],
        ),
        Mistake(_CENTRAL, _CENTRAL_PROJECTION),
        Mistake(-_CENTRAL, _CENTRAL_PROJECTION),
        Mistake(
            lambda a: abs(float(np.linalg.norm(a)) - 1) > 1e-3,
            lambda a: (
                f"a point of S^3 has length 1; yours has {np.linalg.norm(a):.4f}. Both w and v are divided "
                "by the same 1 + |x|^2."
            ),
        ),
        Mistake(
            lambda a: not np.allclose(np.cross(a[1:], _X3), 0, atol=1e-4) or a[1:] @ _X3 < 0,
            "its vector part does not point along x: the projection keeps the direction of v.",
        ),
    ],
)
def check_unproject(answer) -> Feedback:
    """``answer`` = the unit quaternion [w, x, y, z] that the projection
    from -1, v / (1 + w), sends to S3_POINT."""
