r"""Exercises for notebook 03: rotation matrices and why entry-wise interpolation fails.

Background (the slide's example): interpolating entry by entry from ``R_y(+90°)``
to ``R_y(-90°)`` gives ``M(t) = (1 - t) R_0 + t R_1 = R_y(90°) diag(1 - 2t, 1, 1 - 2t)``,
so ``det M(t) = (1 - 2t)^2`` and ``M(1/2) = diag(0, 1, 0)``. For a general pair
``M(t) = R_0 [(1 - t) I + t R_rel]`` has singular values ``(1, s, s)`` with
``s = |(1 - t) + t e^{i theta}|``; re-orthonormalized it is ``R_0`` turned by
``phi(t) = arg((1 - t) + t e^{i theta})`` about the relative axis.

The exercises ask for what the notebook does not show:

- :func:`check_is_rotation`: a function ``is_rotation(M)``;
- :func:`check_elementary` (lab): ``elementary(axis, theta)``, the slide's three matrices;
- :func:`check_quarter_matrix`: ``M(1/4)`` for the *x*-axis pair ``R_x(+90°) -> R_x(-90°)``;
- :func:`check_det_half_general`: ``det M(1/2)`` for the *general* pair ``I -> R_z(120°) R_x(60°)``;
- :func:`check_gram_schmidt` (lab): re-orthonormalize a drifted matrix by Gram–Schmidt;
- :func:`check_travelled_third`: how far the repaired lerp has turned at ``t = 1/3``.

A wrong answer gets a diagnosis and a hint, never the expected value;
``solution("name")`` shows a reference solution on request.

>>> bool(check_quarter_matrix(solution_quarter_matrix()))
True
>>> check_quarter_matrix(...).ok
False
"""

from __future__ import annotations

import math

import numpy as np

from ..axis_angle import matrix_to_axis_angle
from ..interpolation import matrix_lerp
from ..matrix import orthonormalize, rot_x, rot_y, rot_z
from ._core import (
    Feedback,
    Mistake,
    as_number,
    ask_for,
    exercise,
    forget_attempts,
    lab,
    not_answered,
    parse_numbers,
    predict,
    right,
    sized,
    solutions,
    to_array,
    wrong,
)

__all__ = [
    "solution",
    "predict",
    "check_is_rotation",
    "solution_is_rotation",
    "check_elementary",
    "solution_elementary",
    "check_quarter_matrix",
    "solution_quarter_matrix",
    "check_det_half_general",
    "solution_det_half_general",
    "check_gram_schmidt",
    "solution_gram_schmidt",
    "gram_schmidt_to_use",
    "check_travelled_third",
    "solution_travelled_third",
    "GENERAL_PAIR",
]


solution = solutions(globals())


_R0 = rot_y(math.pi / 2)
_R1 = rot_y(-math.pi / 2)

#: The notebook's general pair: from the identity to R_z(120°) R_x(60°).
GENERAL_PAIR = (np.eye(3), rot_z(math.radians(120)) @ rot_x(math.radians(60)))


# --- 1. a rotation test -----------------------------------------------------


def solution_is_rotation(M, tol=1e-6):
    """True iff M is orthonormal (M^T M = I) and det M = +1, both up to a tolerance."""
    M = np.asarray(M, dtype=float)
    return bool(np.abs(M.T @ M - np.eye(3)).max() <= tol and abs(np.linalg.det(M) - 1.0) <= tol)


def _rotation_cases():
    general = GENERAL_PAIR[1]
    return [
        (
            "a rotation R_z(30°) R_x(45°)",
            rot_z(math.radians(30)) @ rot_x(math.radians(45)),
            True,
            "it is orthonormal with det +1",
        ),
        ("R_y(-90°)", _R1, True, "it is a rotation"),
        (
            "a rotation with 1e-9 round-off",
            rot_y(0.3) + 1e-9,
            True,
            "round-off of 1e-9 must be tolerated (compare with a tolerance, e.g. 1e-6, not ==)",
        ),
        (
            "the mirror diag(1, 1, -1)",
            np.diag([1.0, 1.0, -1.0]),
            False,
            "it is orthonormal but det = -1: a reflection, not a rotation. Check the determinant too",
        ),
        (
            "the shear [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]",
            np.array([[1.0, 0.5, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),
            False,
            "its det is 1, but its columns are not perpendicular (M^T M != I). Check orthonormality too",
        ),
        (
            "the halfway matrix diag(0, 1, 0)",
            np.diag([0.0, 1.0, 0.0]),
            False,
            "det = 0 and two columns are zero",
        ),
        ("2 I (a uniform scaling)", 2.0 * np.eye(3), False, "its columns have length 2, not 1"),
        (
            "the entry-wise lerp (I + R_z(120°) R_x(60°)) / 2",
            matrix_lerp(np.eye(3), general, 0.5),
            False,
            "its columns are neither unit length nor perpendicular",
        ),
    ]


def check_is_rotation(fn) -> Feedback:
    """``fn(M)`` must return True exactly for rotation matrices; tried on rotations, a mirror, a shear, ..."""
    what = "your is_rotation function"
    if not_answered(fn):
        return ask_for(what)
    if not callable(fn):
        return Feedback(
            False,
            f"expected a function (pass is_rotation itself, without calling it), got {type(fn).__name__}.",
        )
    for name, M, expected, why in _rotation_cases():
        try:
            got = fn(M.copy())
        except Exception as exc:  # the student's code: report, do not crash the notebook
            return Feedback(False, f"your function raised {type(exc).__name__}: {exc} for {name}.")
        if not_answered(got):
            return ask_for("the body of is_rotation (return True or False)")
        if bool(got) != expected:
            verdict = "a rotation" if got else "not a rotation"
            extra = (
                ""
                if got
                else (
                    " In floating point M^T M equals I only up to round-off: compare with a "
                    "tolerance (e.g. np.allclose or abs(...) <= 1e-6), not with ==."
                )
            )
            return wrong(f"your function says {name} is {verdict}, but {why}.{extra}", key="is_rotation")
    return right(
        "it accepts rotations (with round-off) and rejects mirrors, shears, scalings and the "
        "collapsed halfway matrix: a rotation needs BOTH M^T M = I and det M = +1.",
        key="is_rotation",
    )


# --- 2. lab: the elementary rotations ----------------------------------------------


def solution_elementary(axis, theta):
    """The lecture's R_x, R_y, R_z: the axis' own row and column are those of I; column j is R e_j."""
    c, s = np.cos(theta), np.sin(theta)
    if axis == "x":
        return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == "y":
        return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


_ROT = {"x": rot_x, "y": rot_y, "z": rot_z}


def _ref_elementary(axis, theta):
    return _ROT[axis](theta)


def _elementary_inputs():
    rng = np.random.default_rng(3)
    angles = [0.0, math.pi / 2, -math.pi / 2, math.pi, 1e-7, math.pi / 6, -2.5, 3.0]
    angles += list(rng.uniform(-math.pi, math.pi, size=4))
    return [(axis, float(a)) for a in angles for axis in "xyz"]


def _y_transposed(axis, theta):
    return _ROT[axis](-theta) if axis == "y" else _ROT[axis](theta)


def _next_axis(axis, theta):
    return _ROT["xyz"[("xyz".index(axis) + 1) % 3]](theta)


def _prev_axis(axis, theta):
    return _ROT["xyz"[("xyz".index(axis) + 2) % 3]](theta)


def _swap(axis, theta):
    """cos and sin swapped, as a student writes it: sin on the diagonal, ±cos off it."""
    j, k = [m for m in range(3) if m != "xyz".index(axis)]
    sigma = -1.0 if axis == "y" else 1.0
    out = np.eye(3)
    c, s = math.cos(theta), math.sin(theta)
    out[j, j] = out[k, k] = s
    out[k, j], out[j, k] = sigma * c, -sigma * c
    return out


@lab(
    "elementary(axis, theta)",
    _ref_elementary,
    _elementary_inputs,
    hints=[
        "compare your matrix, column by column, with where the axes must go: for a positive θ about z, "
        "x turns towards y.",
        "check R @ [1, 0, 0], R @ [0, 1, 0], R @ [0, 0, 1] for θ = 90° against the right-hand rule, "
        "one axis at a time.",
    ],
    forbidden=[
        (r"\brot_[xyz]\b", "write the matrices yourself: rl.rot_x, rot_y, rot_z are what this lab rebuilds."),
        (
            r"axis_angle_to_matrix|euler_to_matrix|quat_to_matrix|expmap|scipy",
            "write the matrices yourself from cos θ and sin θ, without another rotlib (or scipy) conversion.",
        ),
    ],
    mistakes=[
        (
            _y_transposed,
            "R_x and R_z are right, but R_y has the signs of its sines swapped (it is R_y(-θ)). "
            "R_y looks different from the other two only because the cyclic order is x → y → z → x: "
            "a positive turn about y takes z towards x, so R_y e_z = (sin θ, 0, cos θ).",
        ),
        (
            lambda a, t: _ROT[a](-t),
            "it is the transpose: the signs of the sines are swapped, which is the "
            "rotation by −θ (the inverse). Column j is the image of axis j: for example "
            "R_z(θ) e_x = (cos θ, sin θ, 0).",
        ),
        (
            lambda a, t: _ROT[a](math.radians(t)),
            "it treats θ as degrees (np.radians, or math.radians, of an "
            "angle that is already in radians): θ is in radians here.",
        ),
        (
            _swap,
            "cos and sin are swapped: at θ = 0 the matrix must be the identity (cos 0 = 1 on the diagonal).",
        ),
        (
            _next_axis,
            "that is a rotation about another axis: the axis' own row and column are those of the "
            "identity (R e_axis = e_axis), and the other two rows and columns hold cos and sin.",
        ),
        (
            _prev_axis,
            "that is a rotation about another axis: the axis' own row and column are those of the "
            "identity (R e_axis = e_axis), and the other two rows and columns hold cos and sin.",
        ),
    ],
)
def check_elementary(fn) -> Feedback:
    """LAB: ``fn(axis, theta)`` with axis "x", "y" or "z" and theta in radians
    must return R_axis(theta), 3x3."""


# --- 3. M(1/4) for the x-axis pair -------------------------------------------------

_RX0, _RX1 = rot_x(math.pi / 2), rot_x(-math.pi / 2)


def solution_quarter_matrix():
    """M(1/4) = (3/4) R_x(+90°) + (1/4) R_x(-90°), entry by entry."""
    return 0.75 * _RX0 + 0.25 * _RX1


def _block_3x3(answer, what):
    """A 3x3 answer; a 4x4 one is told to give its rotation block."""
    try:
        shape = to_array(answer).shape
    except (TypeError, ValueError):
        shape = None
    if shape == (4, 4):
        return None, Feedback(
            False, "that is a 4x4 matrix; give the 3x3 rotation block (the upper-left 3x3)."
        )
    return parse_numbers(answer, (3, 3), what)


@exercise(
    "M(1/4) for R_x(+90°) → R_x(−90°)",
    solution_quarter_matrix,
    "M(1/4) for R_x(+90°) → R_x(−90°) matches: the x column stays put, the other two are squeezed to half "
    "their length and turned by 90°; det = 1/4, as for the y pair.",
    parse=_block_3x3,
    ask="M(1/4) for R_x(+90°) → R_x(−90°), a 3x3 array",
    mistakes=[
        Mistake(
            0.25 * _RX0 + 0.75 * _RX1,
            "that is M(3/4): in M(t) = (1 − t) R_0 + t R_1 the start R_0 = R_x(+90°) "
            "carries the weight 1 − t, which is the larger one at t = 1/4.",
            (),
        ),
        Mistake(
            rot_x(math.radians(45)),
            "that is R_x(45°), a quarter of the way by ROTATING (what slerp gives). The "
            "entry-wise lerp mixes the entries of the two matrices instead.",
            (),
        ),
        Mistake(
            0.5 * _RX0 + 0.5 * _RX1, "that is the halfway matrix M(1/2); the exercise asks for t = 1/4.", ()
        ),
        Mistake(
            0.75 * _R0 + 0.25 * _R1,
            "that is the slide's y-axis pair; this one is about x: start from R_x(+90°).",
            (),
        ),
    ],
    hints=[
        "write R_x(+90°) and R_x(−90°) out (cos 90° = 0, sin 90° = 1), then mix them entry by entry: (1 − t) "
        "times the first plus t times the second.",
        "only the entries that hold ±sin differ between the two matrices; the others are equal and stay.",
    ],
)
def check_quarter_matrix(answer) -> Feedback:
    """M(1/4) of the entry-wise lerp from R_x(+90°) to R_x(-90°), as a 3x3 array (or a nested list / text)."""


# --- 4. det M(1/2) for the general pair ------------------------------------------------


def solution_det_half_general():
    """det M(1/2) = s^2 with s = cos(theta/2), theta the angle of R_0^T R_1 (or numerically)."""
    Ra, Rb = GENERAL_PAIR
    _, theta = matrix_to_axis_angle(Ra.T @ Rb)
    return float(np.cos(theta / 2) ** 2)


_, _THETA = matrix_to_axis_angle(GENERAL_PAIR[1])


@exercise(
    "det M(1/2) for the general pair",
    solution_det_half_general,
    "det M(1/2) for the general pair matches: halfway the two squeezed directions each shrink by cos(θ/2), "
    "so the volume shrinks by its square; it is 0 only for a half turn (θ = 180°, the slide's pair).",
    parse=as_number('0.5, "1/2" and "pi/4" all work'),
    ask="det M(1/2) for the general pair, one number",
    atol=1e-4,
    fallback=sized,
    mistakes=[
        Mistake(
            1.0,
            "1 is the determinant of a rotation, but M(1/2) is not a rotation any more.",
            [
                "the Why? above writes M(t) = R_0 [(1 − t) I + t R_0^T R_1]; what does "
                "the bracket do to volumes?"
            ],
            atol=1e-6,
        ),
        Mistake(
            0.0,
            "0 would mean M(1/2) is singular, as for the slide's pair. That happens only when the two "
            "rotations are a half turn apart; these two are not.",
            ["find the angle θ of R_0^T R_1 (rl.matrix_to_axis_angle), then use s(1/2)."],
            atol=1e-6,
        ),
        Mistake(
            math.cos(_THETA / 2),
            "that is the squeeze factor s(1/2) of one direction. Two directions are "
            "squeezed by it (the singular values are 1, s, s).",
            (),
            atol=1e-3,
        ),
        Mistake(
            math.cos(math.degrees(_THETA) / 2) ** 2,
            "that is cos² of the angle in degrees taken as radians: np.cos wants radians.",
            (),
            atol=1e-3,
        ),
    ],
    hints=[
        "det M(1/2) = s(1/2)², with s(1/2) = |(1 + e^{iθ}) / 2| and θ the angle between the two rotations.",
        "θ is the angle of R_0^T R_1 = R_z(120°) R_x(60°): rl.matrix_to_axis_angle returns it, or use "
        "cos θ = (trace − 1) / 2. Or check numerically with np.linalg.det.",
    ],
)
def check_det_half_general(answer) -> Feedback:
    """det M(1/2) for the entry-wise lerp from I to R_z(120°) R_x(60°)."""


# --- 5. lab: Gram-Schmidt ----------------------------------------------------------------


def solution_gram_schmidt(M):
    """Keep the first column's direction, make the second perpendicular to it, take the third as x × y."""
    M = np.asarray(M, dtype=float)
    x = M[:, 0] / np.linalg.norm(M[:, 0])
    y = M[:, 1] - (x @ M[:, 1]) * x
    y = y / np.linalg.norm(y)
    return np.column_stack([x, y, np.cross(x, y)])


def _gs_third_by_projection(M):
    x, y, _ = solution_gram_schmidt(M).T
    z = M[:, 2] - (x @ M[:, 2]) * x - (y @ M[:, 2]) * y
    return np.column_stack([x, y, z / np.linalg.norm(z)])


def _normalize_only(M):
    M = np.asarray(M, dtype=float)
    return M / np.linalg.norm(M, axis=0)


def _forgot_second_norm(M):
    M = np.asarray(M, dtype=float)
    x = M[:, 0] / np.linalg.norm(M[:, 0])
    y = M[:, 1] - (x @ M[:, 1]) * x
    return np.column_stack([x, y, np.cross(x, y)])


def _squared_norms(M):
    M = np.asarray(M, dtype=float)
    x = M[:, 0] / (M[:, 0] @ M[:, 0])
    y = M[:, 1] - (x @ M[:, 1]) * x / (x @ x)
    y = y / (y @ y)
    return np.column_stack([x, y, np.cross(x, y)])


def _gram_schmidt_inputs():
    """Drifted, scaled and sheared matrices, entry-wise lerps, and some closer to a mirror (det < 0)."""
    rng = np.random.default_rng(7)
    out = [
        np.eye(3),
        2.0 * np.eye(3),
        np.diag([1.0, 3.0, 0.5]),
        np.array([[1.0, 0.5, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),
        matrix_lerp(*GENERAL_PAIR, 0.5),
        matrix_lerp(_R0, _R1, 0.25),
        matrix_lerp(_R0, _R1, 0.75),
        np.diag([1.0, 1.0, -1.0]),
        rot_z(0.4) @ np.diag([1.0, -1.0, 1.0]) + 0.01,
    ]
    for k in range(25):
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        w, x, y, z = q
        R = np.array(
            [
                [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
            ]
        )
        drift = 10.0 ** rng.uniform(-7, -1)
        M = R + drift * rng.normal(size=(3, 3))
        if k % 8 == 7:
            M = M @ np.diag([1.0, 1.0, -1.0])  # closer to a mirror: det < 0
        out.append(M)
    return [(M,) for M in out]


@lab(
    "gram_schmidt(M)",
    solution_gram_schmidt,
    _gram_schmidt_inputs,
    hints=[
        "three steps: normalize the first column; remove from the second its part along the first and "
        "normalize; then the third.",
        "test your function on M = 2 * np.eye(3) and on a shear: print it and its det.",
    ],
    forbidden=[
        (
            r"orthonormalize|svd|polar",
            "write Gram–Schmidt yourself: no SVD and no rl.orthonormalize (that is the other repair).",
        ),
        (
            r"linalg\.qr|\bqr\(",
            "np.linalg.qr does Gram–Schmidt for you (with signs of its own choosing): write "
            "the steps yourself.",
        ),
    ],
    mistakes=[
        (
            orthonormalize,
            "that is the NEAREST rotation (the SVD / polar factor, rl.orthonormalize): a rotation "
            "too, and a good repair, but not Gram–Schmidt, which keeps the direction of the first "
            "column exactly.",
        ),
        (
            _gs_third_by_projection,
            "for a matrix closer to a mirror (det M < 0) your third column makes a "
            "reflection, det = −1. The third column of a rotation is fixed by the first "
            "two (right-handed): there is a product that gives it.",
        ),
        (
            _normalize_only,
            "the columns have length 1 but are not perpendicular: before normalizing the second "
            "column, subtract its part along the first.",
        ),
        (
            _forgot_second_norm,
            "the second column is perpendicular to the first but not of length 1: normalize "
            "it after subtracting.",
        ),
        (
            lambda M: solution_gram_schmidt(np.asarray(M, dtype=float).T).T,
            "you orthonormalized the rows. The columns of a rotation matrix are the images of the axes "
            "(column vectors, p' = R p): work on M[:, 0], M[:, 1].",
        ),
        (_squared_norms, "it divides by |v|² where it should divide by |v| (a unit vector is v / |v|)."),
    ],
)
def check_gram_schmidt(fn) -> Feedback:
    """LAB: ``fn(M)`` returns the rotation Gram–Schmidt makes of M's columns
    (first column's direction kept)."""


def gram_schmidt_to_use(fn):
    """Your ``gram_schmidt`` once it passes the lab (quietly tested), the reference until then."""
    fb = check_gram_schmidt(fn)
    forget_attempts(check_gram_schmidt.spec.key)
    if fb.ok:
        print("using YOUR gram_schmidt (it passes the lab)")
        return fn
    print("using the reference Gram–Schmidt (yours does not pass the lab yet)")
    return solution_gram_schmidt


# --- 6. the repaired lerp at t = 1/3 -----------------------------------------------------


def solution_travelled_third():
    """Degrees turned from R_0 by orthonormalize(M(1/3)) for the general pair:
    arg((1 - t) + t e^{i theta})."""
    Ra, Rb = GENERAL_PAIR
    _, ang = matrix_to_axis_angle(Ra.T @ orthonormalize(matrix_lerp(Ra, Rb, 1 / 3)))
    return float(np.degrees(ang))


@exercise(
    "the angle turned at t = 1/3 (degrees)",
    solution_travelled_third,
    "the angle turned at t = 1/3 (degrees) matches: less than slerp's θ/3, the repaired lerp lags behind at "
    "the start and catches up in the middle.",
    ask="the angle turned at t = 1/3 (degrees), one number",
    atol=0.05,
    fallback=sized,
    mistakes=[
        Mistake(
            math.degrees(_THETA) / 3,
            "that is slerp's value, t θ: constant speed. The re-orthonormalized lerp "
            "turns by arg((1 − t) + t e^{iθ}) instead, which is not proportional to t.",
            (),
        ),
        Mistake(
            lambda a: abs(math.degrees(a) - solution_travelled_third()) <= 0.05,
            "the number looks like radians; give the angle in degrees (np.degrees converts).",
            (),
        ),
    ],
    hints=[
        "in the plane perpendicular to the axis the bracket acts like the complex number (1 − t) + t e^{iθ}; "
        "its argument is the angle turned.",
        "or numerically: rl.orthonormalize(rl.matrix_lerp(Ra, Rb, 1/3)), then the angle of Ra.T @ that "
        "(rl.matrix_to_axis_angle), in degrees.",
    ],
)
def check_travelled_third(answer) -> Feedback:
    """The angle (degrees) from R_0 to the re-orthonormalized M(1/3), general pair I -> R_z(120°) R_x(60°)."""
