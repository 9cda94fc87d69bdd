r"""Exercises for notebook 02: homogeneous coordinates and composite transformations.

Column vectors: a point is ``[x, y, z, 1]`` and a transform acts as ``T @ p``,
so in ``T R x`` the rotation is applied first (read right to left).

Every check explains a wrong answer without giving the expected one away;
``solution("name")`` shows a reference solution on request.

>>> bool(check_pivot_rotation(solution_pivot_rotation()))
True
>>> bool(check_invert_rigid(solution_invert_rigid))
True
>>> bool(check_level_elbow(solution_level_elbow()))
True
"""

from __future__ import annotations

import math

import numpy as np

from ..presets import lecture_arm
from ..homogeneous import homogeneous, translation
from ..matrix import rot_x, rot_y, rot_z
from ..quaternion import quat_to_matrix
from ._core import (
    Feedback,
    Mistake,
    degrees_apart,
    exercise,
    lab,
    otherwise,
    parse_scalar,
    predict,
    random_quaternions,
    solutions,
    to_array,
)

__all__ = [
    "predict",
    "solution",
    "check_pivot_rotation",
    "solution_pivot_rotation",
    "check_invert_rigid",
    "solution_invert_rigid",
    "rigid_transforms",
    "check_level_elbow",
    "solution_level_elbow",
]


solution = solutions(globals())


# --- 1. rotate about a point that is not the origin -----------------------------------

_C = np.array([1.0, 0.0, 0.0])


def _Rz(deg):
    return homogeneous(rot_z(math.radians(deg)))


def solution_pivot_rotation():
    """R_z(90°) about the point c = (1, 0, 0): move c to the origin, rotate, move back:
    T(c) R_z(90°) T(-c)."""
    return translation(_C) @ _Rz(90) @ translation(-_C)


_T, _TM = translation(_C), translation(-_C)


@exercise(
    "the 4x4 matrix of R_z(90°) about c = (1, 0, 0)",
    solution_pivot_rotation,
    "c stays put and everything turns about it: T(c) R_z(90°) T(-c). Read right to left: move c to the "
    "origin, rotate, move it back. Every joint of the lecture's arm is such a pivot.",
    hints=[
        "check your matrix on two points: M @ [1, 0, 0, 1] must give c back, and M @ [0, 0, 0, 1] is where "
        "the origin goes after turning 90° about c.",
        "a product of three 4x4 matrices: a translation, the rotation R_z(90°), and another translation.",
    ],
    mistakes=[
        Mistake(
            _Rz(90),
            "this rotates about the origin, so c itself moves. Bring c to the origin first, rotate "
            "there, then put it back.",
        ),
        Mistake(
            _TM @ _Rz(90) @ _T,
            "the two translations are swapped: with column vectors the right-most factor acts "
            "first, and the first step must bring c to the origin.",
        ),
        Mistake(
            _T @ _Rz(90),
            "rotating about the origin and then translating by c does not keep c in place (try M @ "
            "[1, 0, 0, 1]): the step that brings c to the origin is missing.",
        ),
        Mistake(_Rz(90) @ _TM, "this brings c to the origin and rotates there, but never moves it back."),
        Mistake(
            _T @ _Rz(-90) @ _TM,
            "right pivot, wrong direction: a positive angle about z turns x towards y "
            "(counter-clockwise seen from +z).",
        ),
        Mistake(
            solution_pivot_rotation().T,
            "the translation sits in the bottom ROW: that is the row-vector "
            "convention (p M). With the lecture's column vectors, p' = M p, it goes "
            "in the last COLUMN.",
        ),
        Mistake(
            lambda a: not np.allclose(a[3], [0, 0, 0, 1], atol=1e-9),
            "the last row of a rigid transform is [0, 0, 0, 1], so that the 1 of [x, y, z, 1] stays 1.",
        ),
    ],
)
def check_pivot_rotation(answer) -> Feedback:
    """The 4x4 matrix that turns by 90° about the z axis through c = (1, 0, 0) (c itself stays put)."""


# --- 2. lab: the inverse of a rigid transform ----------------------------------------------


def solution_invert_rigid(M):
    """[R t; 0 1]^-1 = [R^T  -R^T t; 0 1]: undo the translation, then the rotation (R^-1 = R^T)."""
    R, t = M[:3, :3], M[:3, 3]
    out = np.eye(4)
    out[:3, :3] = R.T
    out[:3, 3] = -R.T @ t
    return out


def rigid_transforms(n: int = 36, seed: int = 2) -> list:
    """Rigid transforms [R t; 0 1] for the lab: generic ones early
    (they tell mistakes apart), then the edges."""
    rng = np.random.default_rng(seed)
    qs = random_quaternions(max(n, 12), seed)
    generic = [homogeneous(quat_to_matrix(q), rng.uniform(-2, 2, 3)) for q in qs[6:]]
    edges = [
        np.eye(4),  # identity
        generic[0],
        generic[1],  # generic first: every typical mistake shows
        translation([1.0, 2.0, 3.0]),  # a pure translation
        homogeneous(rot_x(math.pi)),  # a half turn, no translation (R^T = R)
        homogeneous(rot_z(math.pi / 2), [1.0, 0.0, 0.0]),
        homogeneous(rot_y(1e-7), [0.0, 0.0, -2.0]),  # a tiny rotation
        homogeneous(rot_y(-math.pi / 3), [0.0, 5.0, 0.0]),
    ]
    return (edges + generic[2:])[:n]


def _rt(R, t):
    out = np.eye(4)
    out[:3, :3], out[:3, 3] = R, t
    return out


@lab(
    "your invert_rigid",
    solution_invert_rigid,
    lambda: [(M,) for M in rigid_transforms()],
    hints=[
        "undo the two steps of M = T(t) R in reverse order: first the translation, then the rotation. "
        "What is the inverse of a rotation matrix?",
        "for a point, p = R x + t. Solve for x: that gives the inverse's rotation block and its last column.",
    ],
    forbidden=[
        (
            r"linalg|\binv\s*\(|\bpinv\b|\bsolve\s*\(|scipy",
            "np.linalg inverts any matrix, by elimination; build this one from R = M[:3, :3] and "
            "t = M[:3, 3] instead: the formula is the exercise (and it costs one transpose).",
        )
    ],
    mistakes=[
        (
            lambda M: M.T,
            "that is M.T, the transpose of the whole 4x4: its translation lands in the bottom row. "
            "Only the 3x3 rotation block is inverted by transposing it.",
        ),
        (
            lambda M: _rt(M[:3, :3].T, -M[:3, 3]),
            "the translation part is -t: that undoes the translation only when R = I. "
            "M moves a point by R first and by t after, so undoing it must turn -t "
            "back by the inverse rotation too.",
        ),
        (
            lambda M: _rt(M[:3, :3].T, M[:3, :3].T @ M[:3, 3]),
            "the rotation part is right and the translation has the right direction, but the wrong sign.",
        ),
        (
            lambda M: _rt(M[:3, :3].T, -M[:3, :3] @ M[:3, 3]),
            "the translation is turned by R instead of by the inverse rotation.",
        ),
        (
            lambda M: _rt(M[:3, :3], -M[:3, 3]),
            "it negates t but keeps R: the rotation has to be undone as well (for a "
            "rotation matrix the inverse is the transpose).",
        ),
        (
            lambda M: _rt(M[:3, :3].T, M[:3, 3]),
            "it inverts R but keeps t as it was: the translation has to be undone too.",
        ),
        (
            lambda M: np.vstack([solution_invert_rigid(M)[:3], np.zeros(4)]),
            "the last row must be [0, 0, 0, 1] (otherwise a point's 1 does not stay 1).",
        ),
    ],
)
def check_invert_rigid(fn) -> Feedback:
    """Lab: ``fn(M)`` returns the inverse of the rigid transform ``M = [R t; 0 1]``,
    without a general inverse."""


# --- 3. the lecture's arm: level the fingertip ---------------------------------------------

_H = (1.0, 0.8, 0.6, 0.25)
_ELBOW = (0.0, 150.0)


def _tip(theta2_deg):
    a = np.zeros(9)
    a[6] = math.radians(theta2_deg)
    return lecture_arm(_H).joint_positions([0.0, 0.0, 0.0], a)[-1]


def solution_level_elbow():
    """tip = (0, h0 + h1, 0) + R_z(θ2) (h3, h2, 0):
    height h3 sin θ2 + h2 cos θ2 = 0, i.e. tan θ2 = -h2 / h3."""
    h0, h1, h2, h3 = _H
    return 180.0 - math.degrees(math.atan2(h2, h3))


def _degrees_answer(answer, what):
    try:
        return (parse_scalar(answer) if isinstance(answer, str) else float(to_array(answer))), None
    except (TypeError, ValueError):
        return None, Feedback(
            False, f"expected {what} as one number, got {type(answer).__name__} {str(answer)[:40]!r}."
        )


def _level_outside_the_range(deg):
    """Level with the elbow (a half turn from the solution, or a full one),
    but not a bend the elbow can make."""
    e = solution_level_elbow()
    level = any(degrees_apart(deg, x) <= 1.0 for x in (e, e - 180.0))
    return level and not _ELBOW[0] <= deg <= _ELBOW[1]


def _height_off(deg):
    dy = float(_tip(deg)[1] - (_H[0] + _H[1]))
    return (
        f"at θ2 = {deg:g}° the fingertip is {abs(dy):.3f} "
        f"{'above' if dy > 0 else 'below'} the elbow's height."
    )


@exercise(
    "the elbow angle θ2 in degrees",
    solution_level_elbow,
    lambda deg: (
        f"θ2 ≈ {solution_level_elbow():.1f}°: the fingertip is at the elbow's height. "
        "The point x = (h3, 0, 0) sticks out of the hand sideways, so the forearm is not horizontal there "
        "(that is θ2 = 90°): it is tipped past horizontal until h3 sin θ2 + h2 cos θ2 = 0."
    ),
    parse=_degrees_answer,
    atol=1.0,
    hints=[
        "everything before R_z(θ2) is a translation up to the elbow, (0, h0 + h1, 0). After it comes R_z(θ2) "
        "applied to T(0, h2, 0) x = (h3, h2, 0). Write down the y component.",
        "the y component of R_z(θ) (a, b, 0) is a sin θ + b cos θ; set it to 0 with a = h3, "
        "b = h2 and pick the solution in the elbow's range.",
    ],
    mistakes=[
        Mistake(
            lambda deg: abs(math.degrees(deg) - solution_level_elbow()) <= 1.0,
            "that looks like radians; this answer is in degrees (math.degrees converts).",
            (),
        ),
        Mistake(
            _level_outside_the_range,
            lambda deg: (
                f"at {deg:g}° the tip is indeed level with the elbow, but the "
                "elbow only bends from 0° to 150°: find the solution inside "
                "that range."
            ),
        ),
        Mistake(
            90.0,
            "at θ2 = 90° the forearm is horizontal, but the fingertip is not at the elbow's height: "
            "x = (h3, 0, 0) sticks out of the hand at a right angle, and at 90° it points up.",
        ),
        otherwise(_height_off),
    ],
)
def check_level_elbow(answer) -> Feedback:
    """The elbow angle θ2 in degrees, in [0°, 150°], that puts the fingertip at the elbow's height
    (others 0)."""
