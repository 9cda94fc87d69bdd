"""Exercises for notebook 06: the quaternion algebra.

Quaternions are ``[w, x, y, z]`` (scalar first). The checks name the typical
slips without printing the expected answer: the product's cross product in
the wrong order (it does not commute), the slide's inverse ``q*/|q|`` (right
only for unit ``q``), the conjugate used as the inverse of a non-unit ``q``,
the inverse of a product in the same order, composing as ``q1 q2`` instead of
``q2 q1``, and the slide's printed (transposed) matrix.

- :func:`check_hamilton` (lab): the slide's product formula as a function ``hamilton(q1, q2)``.
- :func:`check_inverse_of_product`: the inverse of the product ``Q_A Q_B`` of two non-unit quaternions.
- :func:`check_composition`: first ``Q_FIRST`` (90 deg about y), then ``Q_SECOND``
  (180 deg about z), as one quaternion.
- :func:`check_matrix_of` (lab): the 3x3 matrix of ``q`` built from the sandwich product ``q q_p q^-1``.
- :func:`check_sum_norm`: ``|q1 + q2|`` for the identity and 90 deg about z.
- :func:`check_half_w`: why theta/2: the w components of ``Q_HALF q_p`` and ``q_p Q_HALF^-1`` (each half of
  the sandwich alone leaves the 3D subspace; together they cancel).
"""

from __future__ import annotations

import numpy as np

from ..axis_angle import axis_angle_to_quat
from ..quaternion import quat_conjugate, quat_inverse, quat_multiply, quat_to_matrix
from ._core import (
    Feedback,
    Mistake,
    as_numbers,
    close_up_to_sign,
    diagnosed_rotation,
    exercise,
    lab,
    parse_numbers,
    predict,
    random_quaternions,
    solutions,
)

__all__ = [
    "Q_A",
    "Q_B",
    "Q_FIRST",
    "Q_SECOND",
    "SUM_PAIR",
    "check_hamilton",
    "solution_hamilton",
    "check_inverse_of_product",
    "solution_inverse_of_product",
    "check_composition",
    "solution_composition",
    "check_matrix_of",
    "solution_matrix_of",
    "check_sum_norm",
    "solution_sum_norm",
    "Q_HALF",
    "P_HALF",
    "check_half_w",
    "solution_half_w",
    "solution",
    "predict",
]

#: Exercise 2: two non-unit quaternions (|Q_A|^2 = 2, |Q_B|^2 = 5).
Q_A = (1.0, 1.0, 0.0, 0.0)
Q_B = (1.0, 0.0, 2.0, 0.0)
#: Exercise 3: 90 deg about y, then 180 deg about z.
Q_FIRST = tuple(axis_angle_to_quat([0, 1, 0], np.pi / 2).tolist())
Q_SECOND = tuple(axis_angle_to_quat([0, 0, 1], np.pi).tolist())
#: Exercise 5: the identity and 90 deg about z.
SUM_PAIR = ((1.0, 0.0, 0.0, 0.0), tuple(axis_angle_to_quat([0, 0, 1], np.pi / 2).tolist()))
#: Exercise 6 (why theta/2): 100 deg about the unit axis [2, -1, 2] / 3,
#: and a point p that is not a unit vector.
HALF_AXIS = (2 / 3, -1 / 3, 2 / 3)
HALF_ANGLE_DEG = 100.0
Q_HALF = tuple(axis_angle_to_quat(HALF_AXIS, np.radians(HALF_ANGLE_DEG)).tolist())
P_HALF = (1.0, 2.0, -2.0)


solution = solutions(globals())


# --- exercise 1 (lab): the Hamilton product ------------------------------------------------------


def solution_hamilton(q1, q2):
    """[w1 w2 - v1 . v2,  w1 v2 + w2 v1 + v1 x v2] for q = [w, v]."""
    w1, v1 = q1[0], np.asarray(q1[1:], dtype=float)
    w2, v2 = q2[0], np.asarray(q2[1:], dtype=float)
    return np.concatenate([[w1 * w2 - v1 @ v2], w1 * v2 + w2 * v1 + np.cross(v1, v2)])


def _parts(q1, q2):
    return q1[0], np.asarray(q1[1:], dtype=float), q2[0], np.asarray(q2[1:], dtype=float)


def _ham_swapped_cross(q1, q2):
    w1, v1, w2, v2 = _parts(q1, q2)
    return np.concatenate([[w1 * w2 - v1 @ v2], w1 * v2 + w2 * v1 + np.cross(v2, v1)])


def _ham_plus_dot(q1, q2):
    w1, v1, w2, v2 = _parts(q1, q2)
    return np.concatenate([[w1 * w2 + v1 @ v2], w1 * v2 + w2 * v1 + np.cross(v1, v2)])


def _ham_no_cross(q1, q2):
    w1, v1, w2, v2 = _parts(q1, q2)
    return np.concatenate([[w1 * w2 - v1 @ v2], w1 * v2 + w2 * v1])


def _ham_normalized(q1, q2):
    p = solution_hamilton(q1, q2)
    return p / np.linalg.norm(p)


def _ham_own_vectors(q1, q2):
    w1, v1, w2, v2 = _parts(q1, q2)
    return np.concatenate([[w1 * w2 - v1 @ v2], w1 * v1 + w2 * v2 + np.cross(v1, v2)])


def _ham_elementwise(q1, q2):
    return np.asarray(q1, dtype=float) * np.asarray(q2, dtype=float)


def hamilton_inputs():
    """Pairs (q1, q2): identity, i j and j i, parallel vector parts, q and q*, pure scalars,
    then random non-unit ones."""
    rng = np.random.default_rng(66)
    e = np.eye(4)
    out = [
        (e[0], np.array([0.5, -1.0, 2.0, 0.3])),
        (e[1], e[2]),
        (e[2], e[1]),
        (e[3], e[3]),
        (np.array([1.0, 1, 2, 3]), np.array([2.0, -2, -4, -6])),  # parallel vectors: v1 x v2 = 0
        (np.array([0.5, 1, -1, 2]), np.array([0.5, -1, 1, -2])),  # q and q*
        (np.array([3.0, 0, 0, 0]), np.array([-2.0, 0, 0, 0])),
    ]
    out += [(rng.normal(size=4) * 1.5, rng.normal(size=4) * 1.5) for _ in range(33)]
    return out


@lab(
    "hamilton(q1, q2)",
    quat_multiply,
    hamilton_inputs,
    hints=[
        "split each quaternion into its scalar w = q[0] and vector v = q[1:], "
        "then follow the slide term by term.",
        "check a case you know: hamilton([0, 1, 0, 0], [0, 0, 1, 0]) is i j = k = "
        "[0, 0, 0, 1], and j i = -k.",
    ],
    forbidden=[
        (
            r"\b(quat_multiply|Quaternion|quat_rotate|quat_to_matrix)\b",
            "write the slide's formula yourself (np.dot and np.cross are fine): rotlib's product is what "
            "your function is checked against.",
        ),
    ],
    mistakes=[
        (
            _ham_swapped_cross,
            "the cross product is in the wrong order: v2 x v1 = -(v1 x v2), so this computes q2 q1. "
            "The product is non-commutative, and the order of the cross product is where it shows.",
        ),
        (
            _ham_plus_dot,
            "the scalar part has the wrong sign of the dot product: it is w1 w2 MINUS v1 . v2 "
            "(i i = j j = k k = -1).",
        ),
        (_ham_no_cross, "the v1 x v2 term is missing from the vector part: w1 v2 + w2 v1 + v1 x v2."),
        (_ham_normalized, "the result is normalized; the product is not (its norm is |q1| |q2|)."),
        (
            _ham_own_vectors,
            "each scalar multiplies its own vector: it is w1 v2 + w2 v1, each scalar times the OTHER "
            "quaternion's vector.",
        ),
        (
            _ham_elementwise,
            "that is numpy's element-wise product q1 * q2 of the arrays, not the quaternion product.",
        ),
    ],
)
def check_hamilton(fn) -> Feedback:
    """Lab: ``fn(q1, q2)`` returns the product q1 q2 as [w, x, y, z] (not normalized)."""


# --- exercise 2: the inverse of a product -----------------------------------------------------------


def solution_inverse_of_product():
    return quat_multiply(quat_inverse(Q_B), quat_inverse(Q_A))  # (q1 q2)^-1 = q2^-1 q1^-1


_P = quat_multiply(Q_A, Q_B)
_N = np.linalg.norm(_P)
_INVERSE_HINTS = [
    "first write q q^-1 = [1, 0, 0, 0] with q = Q_A Q_B; which quaternion undoes Q_B, which undoes Q_A, "
    "and which must act first?",
    "q^-1 = q* / |q|^2, and |Q_A Q_B| = |Q_A| |Q_B|.",
]
_SLIDES_INVERSE = (
    "that is the slide's q*/|q|: for a non-unit q it leaves q q^-1 = [|q|, 0, 0, 0], not the "
    "identity. Divide by |q|^2."
)


@exercise(
    "(Q_A Q_B)^-1",
    solution_inverse_of_product,
    "(Q_A Q_B)^-1 = Q_B^-1 Q_A^-1 = (Q_A Q_B)* / |Q_A Q_B|^2: the order reverses, as for (q1 q2)* and for "
    "the inverse of a matrix product.",
    parse=as_numbers(4, " [w, x, y, z]"),
    ask="the inverse of Q_A Q_B as [w, x, y, z]",
    hints=_INVERSE_HINTS,
    mistakes=[
        Mistake(
            quat_multiply(quat_inverse(Q_A), quat_inverse(Q_B)),
            "that is Q_A^-1 Q_B^-1, the inverses in the same order. To undo 'Q_A after Q_B' you undo Q_A "
            "first: the inverse of a product reverses the order, like (q1 q2)* = q2* q1*.",
        ),
        Mistake(quat_conjugate(_P) / _N, _SLIDES_INVERSE, _INVERSE_HINTS[1:]),
        Mistake(
            quat_multiply(
                quat_conjugate(Q_B) / np.linalg.norm(Q_B), quat_conjugate(Q_A) / np.linalg.norm(Q_A)
            ),
            _SLIDES_INVERSE,
            _INVERSE_HINTS[1:],
        ),
        Mistake(
            quat_conjugate(_P),
            "the conjugate is the inverse only for unit quaternions; |Q_A Q_B| is not 1 here.",
            _INVERSE_HINTS[1:],
        ),
        Mistake(_P, "that is the product Q_A Q_B itself, not its inverse."),
        Mistake(
            _P / _N**2,
            "a sign is off: the conjugate keeps w and negates the vector part, q* = [w, -v].",
            _INVERSE_HINTS[1:],
        ),
    ],
)
def check_inverse_of_product(answer) -> Feedback:
    """``answer`` = (Q_A Q_B)^-1, the quaternion with (Q_A Q_B) (Q_A Q_B)^-1 = [1, 0, 0, 0]."""


# --- exercise 3: composition -----------------------------------------------------------------------


def solution_composition():
    return quat_multiply(Q_SECOND, Q_FIRST)


_OTHER_ORDER = quat_multiply(Q_FIRST, Q_SECOND)


@exercise(
    "q3 = q2 q1",
    solution_composition,
    "q3 = q2 q1 matches.",
    parse=lambda answer, _: parse_numbers(answer, 4, "the combined rotation", " [w, x, y, z]"),
    ask="one quaternion for 'first Q_FIRST, then Q_SECOND'",
    fallback=diagnosed_rotation,
    hints=[
        "which rotation stands on the right of the product, the first one or the second?",
        "q3 = q2 q1: the first rotation stands on the right, as for matrices R2 @ R1.",
    ],
    mistakes=[
        Mistake(
            lambda a: (
                not np.allclose(solution_composition(), _OTHER_ORDER) and close_up_to_sign(a, _OTHER_ORDER)
            ),
            "that is Q_FIRST Q_SECOND, i.e. first Q_SECOND, then Q_FIRST. 'First q1, then q2' is q3 = q2 q1, "
            "like matrices R2 @ R1: the first rotation stands on the right.",
            (),
        ),
        Mistake(
            np.add(Q_FIRST, Q_SECOND),
            "quaternions compose by multiplication, not addition (a sum is not even a unit quaternion).",
        ),
    ],
)
def check_composition(answer) -> Feedback:
    """``answer`` = one quaternion for: first Q_FIRST (90 deg about y), then Q_SECOND (180 deg about z)."""


# --- exercise 4 (lab): the matrix of q from the sandwich product ----------------------------------------


def solution_matrix_of(q):
    """Column j is the vector part of q [0, e_j] q^-1: the image of the unit vector e_j (p' = M p)."""
    q = np.asarray(q, dtype=float)
    q_inv = np.concatenate([[q[0]], -q[1:]]) / (q @ q)  # q* / |q|^2
    columns = []
    for e in np.eye(3):
        q_p = np.concatenate([[0.0], e])
        columns.append(quat_multiply(quat_multiply(q, q_p), q_inv)[1:])
    return np.column_stack(columns)


def _sandwich_matrix(left, right):
    """The matrix of p -> vector part of left(q) [0, p] right(q), built column by column."""

    def build(q):
        q = np.asarray(q, dtype=float)
        cols = [
            quat_multiply(quat_multiply(left(q), np.concatenate([[0.0], e])), right(q))[1:] for e in np.eye(3)
        ]
        return np.column_stack(cols)

    return build


def _slide_matrix(q):
    w, x, y, z = np.asarray(q, dtype=float)
    return np.array(
        [
            [1 - 2 * y * y - 2 * z * z, 2 * x * y + 2 * w * z, 2 * x * z - 2 * w * y],
            [2 * x * y - 2 * w * z, 1 - 2 * x * x - 2 * z * z, 2 * y * z + 2 * w * x],
            [2 * x * z + 2 * w * y, 2 * y * z - 2 * w * x, 1 - 2 * x * x - 2 * y * y],
        ]
    )


def _same(q):
    return q


def _mat_wrong_slice(q):
    q = np.asarray(q, dtype=float)
    cols = [
        quat_multiply(quat_multiply(q, np.concatenate([[0.0], e])), quat_inverse(q))[:3] for e in np.eye(3)
    ]
    return np.column_stack(cols)


def matrix_of_inputs():
    """Quaternions: unit edge cases first (identity, half turns, a small angle, w < 0),
    then random ones of any length."""
    rng = np.random.default_rng(606)
    qs = random_quaternions(40, seed=6)
    qs[4] = np.array([np.cos(5e-4), np.sin(5e-4), 0.0, 0.0])  # 0.001 rad about x: small, but visible
    return [(q,) if n < 6 else (q * rng.uniform(0.4, 2.5),) for n, q in enumerate(qs)]


@lab(
    "matrix_of(q)",
    quat_to_matrix,
    matrix_of_inputs,
    hints=[
        "M @ e_x is the first column of M: rotate e_x = [1, 0, 0] with the sandwich, then e_y and e_z.",
        "np.column_stack([...three rotated vectors...]) puts them in as columns; q^-1 = rl.quat_inverse(q).",
    ],
    forbidden=[
        (
            r"\b(quat_to_matrix|quat_rotate|axis_angle_to_matrix|expmap_to_matrix|euler_to_matrix|quat_to_axis_angle|"
            r"from_quat|as_matrix)\b|\.to_matrix\(|\.rotate\(",
            "build the matrix from the sandwich product q [0, p] q^-1 (rl.quat_multiply, rl.quat_inverse and "
            "numpy are fine): rotlib's conversions are what your function is checked against.",
        ),
    ],
    mistakes=[
        (
            lambda q: quat_to_matrix(q).T,
            "that is the TRANSPOSE of the matrix of q: applied to a column vector it rotates by -theta "
            "(it is the matrix of q^-1). That is exactly what the slide's printed 'Matrix form' gives, "
            "and also what q^-1 q_p q (or q* q_p q) gives, or the images of e_x, e_y, e_z stacked as rows. "
            "For p' = M p the image of e_j is column j of M, and the sandwich is q q_p q^-1.",
        ),
        (
            lambda q: _slide_matrix(q).T,
            "that is the closed-form matrix applied to a non-unit q: its entries "
            "(1 - 2y^2 - 2z^2, 2xy - 2wz, ...) assume |q| = 1. Normalize q first, or build the matrix from "
            "the sandwich product, which works for any non-zero q.",
        ),
        (
            _sandwich_matrix(_same, quat_conjugate),
            "q* is the inverse only for unit q: this q is not a unit quaternion, and q q_p q* scales p by "
            "|q|^2. Use q^-1 = q* / |q|^2 (or normalize q first).",
        ),
        (
            _sandwich_matrix(_same, lambda q: quat_conjugate(q) / np.linalg.norm(q)),
            "that uses the slide's inverse q*/|q|, which scales p by |q| for a non-unit q. "
            "The inverse is q* / |q|^2.",
        ),
        (
            _mat_wrong_slice,
            "the vector part of [w, x, y, z] is the last three components, [1:]; component 0 is the "
            "scalar w (0 here).",
        ),
    ],
)
def check_matrix_of(fn) -> Feedback:
    """Lab: ``fn(q)`` returns the 3x3 matrix M with M p = the vector part of q [0, p] q^-1,
    for any non-zero q."""


# --- exercise 5: the norm of a sum ---------------------------------------------------------------------


def solution_sum_norm():
    q1, q2 = (np.asarray(q) for q in SUM_PAIR)
    return float(np.linalg.norm(q1 + q2))


_SUM_HINTS = [
    "|q1 + q2|^2 = |q1|^2 + 2 q1 . q2 + |q2|^2: what is the dot product of the two quaternions?",
    "q1 . q2 = cos of the angle between them on the 4D sphere, which is half the rotation angle between "
    "them.",
]


@exercise(
    "|q1 + q2|",
    solution_sum_norm,
    "|q1 + q2| matches.",
    ask="the length |q1 + q2| (one number)",
    atol=1e-3,
    hints=_SUM_HINTS,
    mistakes=[
        Mistake(solution_sum_norm() ** 2, "that is |q1 + q2|^2; take the square root.", ()),
        Mistake(
            2.0,
            "|q1| + |q2| = 2 is reached only when q1 = q2: the lengths of a sum add only for parallel "
            "vectors.",
        ),
        Mistake(
            1.0, "a sum of unit quaternions is not a unit quaternion: compute the length, do not assume it."
        ),
        Mistake(
            np.sqrt(2.0),
            "sqrt(2) would need q1 . q2 = 0, i.e. quaternions 90 deg apart on the 4D sphere; but a "
            "90 deg rotation puts them only half as far apart (the half angle in [cos(theta/2), "
            "sin(theta/2) r]).",
            _SUM_HINTS[1:],
        ),
    ],
)
def check_sum_norm(answer) -> Feedback:
    """``answer`` = |q1 + q2| for q1 = the identity, q2 = 90 deg about z (both unit quaternions)."""


# --- exercise 6: why theta/2, the w components of the two halves ------------------------------------------


def solution_half_w():
    """[w of q q_p, w of q_p q^-1]: -sin(theta/2) r.p and +sin(theta/2) r.p (they cancel in the sandwich)."""
    q_p = np.concatenate([[0.0], P_HALF])
    return np.array([quat_multiply(Q_HALF, q_p)[0], quat_multiply(q_p, quat_inverse(Q_HALF))[0]])


_W = solution_half_w()
_HALF, _FULL = np.radians(HALF_ANGLE_DEG / 2), np.radians(HALF_ANGLE_DEG)
_HALF_W_HINTS = [
    "write q = [cos(θ/2), sin(θ/2) r] and q_p = [0, p]: the scalar part of a product is w1 w2 - v1 . v2.",
    "q q_p has w = -sin(θ/2) (r . p); q_p q^-1 = q_p [cos(θ/2), -sin(θ/2) r] has the opposite sign.",
]


@exercise(
    "[w of q q_p, w of q_p q^-1]",
    solution_half_w,
    "both halves leave the 3D subspace of pure quaternions (w is not 0), by equal and opposite amounts: "
    "in the sandwich q q_p q^-1 they cancel, and the result is pure again.",
    parse=as_numbers(2, " [w_left, w_right]"),
    ask="[w of q q_p, w of q_p q^-1] (two numbers)",
    atol=1e-4,
    hints=_HALF_W_HINTS,
    mistakes=[
        Mistake(
            _W[::-1],
            "the two numbers are swapped: in q q_p the scalar part is w_q 0 - (sin(θ/2) r) . p, a minus "
            "sign; in q_p q^-1 the vector part of q^-1 is -sin(θ/2) r.",
            _HALF_W_HINTS[1:],
        ),
        Mistake(
            -_W,
            "both signs are flipped: the scalar part of a product is w1 w2 MINUS v1 . v2, and q^-1 = q* "
            "negates the vector part.",
            _HALF_W_HINTS[1:],
        ),
        Mistake(
            _W * np.sin(_FULL) / np.sin(_HALF),
            "you used sin θ; the vector part of q is sin(θ/2) r: each half of "
            "the sandwich carries the half angle.",
            _HALF_W_HINTS[1:],
        ),
        Mistake(
            _W / np.linalg.norm(P_HALF),
            "that is right for a unit p; this p is not a unit vector, and the product "
            "is linear in p: do not normalize it.",
            _HALF_W_HINTS[1:],
        ),
        Mistake(
            _W * np.cos(_HALF) / np.sin(_HALF),
            "cos and sin are swapped: q = [cos(θ/2), sin(θ/2) r], and w_q "
            "multiplies the scalar of q_p, which is 0.",
            _HALF_W_HINTS[1:],
        ),
        Mistake(
            np.zeros(2),
            "0 is the w of the whole sandwich q q_p q^-1. Each half alone has a non-zero w here (p "
            "is not perpendicular to r).",
        ),
        Mistake(
            lambda a: np.isclose(a[0], -a[1], atol=1e-4),
            "[w of q q_p, w of q_p q^-1]: the signs are right (equal and opposite), the size is off.",
        ),
    ],
)
def check_half_w(answer) -> Feedback:
    """``answer`` = [w of Q_HALF q_p, w of q_p Q_HALF^-1] for q_p = [0, P_HALF]: two numbers."""
