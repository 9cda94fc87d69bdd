"""Exercises for notebook 06: the quaternion algebra.

Quaternions are ``[w, x, y, z]`` (scalar first). The checks name the typical
slips without printing the expected answer: the product's cross product in
the wrong order (it does not commute), the slide's inverse ``q*/|q|`` (right
only for unit ``q``), the conjugate used as the inverse of a non-unit ``q``,
the inverse of a product in the same order, composing as ``q1 q2`` instead of
``q2 q1``, and the slide's printed (transposed) matrix.

- :func:`check_hamilton` (lab): the slide's product formula as a function ``hamilton(q1, q2)``.
- :func:`check_inverse_of_product`: the inverse of the product ``Q_A Q_B`` of two non-unit quaternions.
- :func:`check_composition`: first ``Q_FIRST`` (90 deg about y), then ``Q_SECOND`` (180 deg about z), as one quaternion.
- :func:`check_matrix_of` (lab): the 3x3 matrix of ``q`` built from the sandwich product ``q q_p q^-1``.
- :func:`check_sum_norm`: ``|q1 + q2|`` for the identity and 90 deg about z.
- :func:`check_half_w`: why theta/2: the w components of ``Q_HALF q_p`` and ``q_p Q_HALF^-1`` (each half of the
  sandwich alone leaves the 3D subspace; together they cancel).
"""

from __future__ import annotations

import numpy as np

from ..axis_angle import axis_angle_to_quat
from ..quaternion import quat_conjugate, quat_inverse, quat_multiply, quat_to_matrix
from ._core import (Feedback, ask_for, check_array, check_function, check_rotation, not_answered,
                    parse_numbers, predict, random_quaternions, right, solution_of, to_array, wrong)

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
#: Exercise 6 (why theta/2): 100 deg about the unit axis [2, -1, 2] / 3, and a point p that is not a unit vector.
HALF_AXIS = (2 / 3, -1 / 3, 2 / 3)
HALF_ANGLE_DEG = 100.0
Q_HALF = tuple(axis_angle_to_quat(HALF_AXIS, np.radians(HALF_ANGLE_DEG)).tolist())
P_HALF = (1.0, 2.0, -2.0)


def solution(name=None):
    """The reference solution of one exercise, shown only when you ask: solution("hamilton")."""
    return solution_of(globals(), name)


def _as_quat(answer, what):
    a, bad = parse_numbers(answer, 4, what, " [w, x, y, z]")
    return a if bad is None else bad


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


HAMILTON_MISTAKES = [
    (_ham_swapped_cross, "the cross product is in the wrong order: v2 x v1 = -(v1 x v2), so this computes q2 q1. "
                         "The product is non-commutative, and the order of the cross product is where it shows."),
    (_ham_plus_dot, "the scalar part has the wrong sign of the dot product: it is w1 w2 MINUS v1 . v2 "
                    "(i i = j j = k k = -1)."),
    (_ham_no_cross, "the v1 x v2 term is missing from the vector part: w1 v2 + w2 v1 + v1 x v2."),
    (_ham_normalized, "the result is normalized; the product is not (its norm is |q1| |q2|)."),
    (_ham_own_vectors, "each scalar multiplies its own vector: it is w1 v2 + w2 v1, each scalar times the OTHER "
                       "quaternion's vector."),
    (_ham_elementwise, "that is numpy's element-wise product q1 * q2 of the arrays, not the quaternion product."),
]

_HAMILTON_FORBIDDEN = [
    (r"\b(quat_multiply|Quaternion|quat_rotate|quat_to_matrix)\b",
     "write the slide's formula yourself (np.dot and np.cross are fine): rotlib's product is what your function "
     "is checked against."),
]


def hamilton_inputs():
    """Pairs (q1, q2): identity, i j and j i, parallel vector parts, q and q*, pure scalars, then random non-unit ones."""
    rng = np.random.default_rng(66)
    e = np.eye(4)
    out = [(e[0], np.array([0.5, -1.0, 2.0, 0.3])), (e[1], e[2]), (e[2], e[1]), (e[3], e[3]),
           (np.array([1.0, 1, 2, 3]), np.array([2.0, -2, -4, -6])),            # parallel vectors: v1 x v2 = 0
           (np.array([0.5, 1, -1, 2]), np.array([0.5, -1, 1, -2])),             # q and q*
           (np.array([3.0, 0, 0, 0]), np.array([-2.0, 0, 0, 0]))]
    out += [(rng.normal(size=4) * 1.5, rng.normal(size=4) * 1.5) for _ in range(33)]
    return out


def check_hamilton(fn) -> Feedback:
    """Lab: ``fn(q1, q2)`` returns the product q1 q2 as [w, x, y, z] (not normalized)."""
    return check_function(
        fn, quat_multiply, hamilton_inputs(), "hamilton(q1, q2)", wrong_impls=HAMILTON_MISTAKES,
        forbidden=_HAMILTON_FORBIDDEN,
        hint=["split each quaternion into its scalar w = q[0] and vector v = q[1:], then follow the slide term by term.",
              "check a case you know: hamilton([0, 1, 0, 0], [0, 0, 1, 0]) is i j = k = [0, 0, 0, 1], and j i = -k."],
        key="nb06.hamilton")


# --- exercise 2: the inverse of a product -----------------------------------------------------------

def solution_inverse_of_product():
    return quat_multiply(quat_inverse(Q_B), quat_inverse(Q_A))  # (q1 q2)^-1 = q2^-1 q1^-1


def check_inverse_of_product(answer) -> Feedback:
    """``answer`` = (Q_A Q_B)^-1, the quaternion with (Q_A Q_B) (Q_A Q_B)^-1 = [1, 0, 0, 0]."""
    key = "nb06.inverse_of_product"
    if not_answered(answer):
        return ask_for("the inverse of Q_A Q_B as [w, x, y, z]")
    a = _as_quat(answer, "(Q_A Q_B)^-1")
    if isinstance(a, Feedback):
        return a
    P = quat_multiply(Q_A, Q_B)
    expected = quat_inverse(P)
    n = np.linalg.norm(P)
    hints = ["first write q q^-1 = [1, 0, 0, 0] with q = Q_A Q_B; which quaternion undoes Q_B, which undoes Q_A, "
             "and which must act first?",
             "q^-1 = q* / |q|^2, and |Q_A Q_B| = |Q_A| |Q_B|."]
    if np.allclose(a, expected, atol=1e-6):
        return right("(Q_A Q_B)^-1 = Q_B^-1 Q_A^-1 = (Q_A Q_B)* / |Q_A Q_B|^2: the order reverses, as for (q1 q2)* "
                     "and for the inverse of a matrix product.", key=key)
    if np.allclose(a, quat_multiply(quat_inverse(Q_A), quat_inverse(Q_B)), atol=1e-6):
        return wrong("that is Q_A^-1 Q_B^-1, the inverses in the same order. To undo 'Q_A after Q_B' you undo Q_A "
                     "first: the inverse of a product reverses the order, like (q1 q2)* = q2* q1*.", hints, key=key)
    if np.allclose(a, quat_conjugate(P) / n, atol=1e-6) or np.allclose(
            a, quat_multiply(quat_conjugate(Q_B) / np.linalg.norm(Q_B), quat_conjugate(Q_A) / np.linalg.norm(Q_A)),
            atol=1e-6):
        return wrong("that is the slide's q*/|q|: for a non-unit q it leaves q q^-1 = [|q|, 0, 0, 0], not the "
                     "identity. Divide by |q|^2.", hints[1:], key=key)
    if np.allclose(a, quat_conjugate(P), atol=1e-6):
        return wrong("the conjugate is the inverse only for unit quaternions; |Q_A Q_B| is not 1 here.", hints[1:],
                     key=key)
    if np.allclose(a, P, atol=1e-6):
        return wrong("that is the product Q_A Q_B itself, not its inverse.", hints, key=key)
    if np.allclose(a, P / n**2, atol=1e-6):
        return wrong("a sign is off: the conjugate keeps w and negates the vector part, q* = [w, -v].", hints[1:],
                     key=key)
    return check_array(a, expected, "(Q_A Q_B)^-1", hint=hints, key=key)


# --- exercise 3: composition -----------------------------------------------------------------------

def solution_composition():
    return quat_multiply(Q_SECOND, Q_FIRST)


def check_composition(answer) -> Feedback:
    """``answer`` = one quaternion for: first Q_FIRST (90 deg about y), then Q_SECOND (180 deg about z)."""
    key = "nb06.composition"
    if not_answered(answer):
        return ask_for("one quaternion for 'first Q_FIRST, then Q_SECOND'")
    a = _as_quat(answer, "the combined rotation")
    if isinstance(a, Feedback):
        return a
    expected = quat_multiply(Q_SECOND, Q_FIRST)
    other = quat_multiply(Q_FIRST, Q_SECOND)
    hints = ["which rotation stands on the right of the product, the first one or the second?",
             "q3 = q2 q1: the first rotation stands on the right, as for matrices R2 @ R1."]
    if not np.allclose(expected, other) and (np.allclose(a, other, atol=1e-6) or np.allclose(a, -other, atol=1e-6)):
        return wrong("that is Q_FIRST Q_SECOND, i.e. first Q_SECOND, then Q_FIRST. 'First q1, then q2' "
                     "is q3 = q2 q1, like matrices R2 @ R1: the first rotation stands on the right.", key=key)
    if np.allclose(a, np.add(Q_FIRST, Q_SECOND), atol=1e-6):
        return wrong("quaternions compose by multiplication, not addition (a sum is not even a unit quaternion).",
                     hints, key=key)
    return check_rotation(a, expected, "q3 = q2 q1", hint=hints, key=key)


# --- exercise 4 (lab): the matrix of q from the sandwich product ----------------------------------------

def solution_matrix_of(q):
    """Column j is the vector part of q [0, e_j] q^-1: the image of the unit vector e_j (p' = M p)."""
    q = np.asarray(q, dtype=float)
    q_inv = np.concatenate([[q[0]], -q[1:]]) / (q @ q)          # q* / |q|^2
    columns = []
    for e in np.eye(3):
        q_p = np.concatenate([[0.0], e])
        columns.append(quat_multiply(quat_multiply(q, q_p), q_inv)[1:])
    return np.column_stack(columns)


def _sandwich_matrix(left, right):
    """The matrix of p -> vector part of left(q) [0, p] right(q), built column by column."""
    def build(q):
        q = np.asarray(q, dtype=float)
        cols = [quat_multiply(quat_multiply(left(q), np.concatenate([[0.0], e])), right(q))[1:] for e in np.eye(3)]
        return np.column_stack(cols)
    return build


def _slide_matrix(q):
    w, x, y, z = np.asarray(q, dtype=float)
    return np.array([[1 - 2*y*y - 2*z*z, 2*x*y + 2*w*z, 2*x*z - 2*w*y],
                     [2*x*y - 2*w*z, 1 - 2*x*x - 2*z*z, 2*y*z + 2*w*x],
                     [2*x*z + 2*w*y, 2*y*z - 2*w*x, 1 - 2*x*x - 2*y*y]])


def _same(q):
    return q


def _mat_wrong_slice(q):
    q = np.asarray(q, dtype=float)
    cols = [quat_multiply(quat_multiply(q, np.concatenate([[0.0], e])), quat_inverse(q))[:3] for e in np.eye(3)]
    return np.column_stack(cols)


MATRIX_MISTAKES = [
    (lambda q: quat_to_matrix(q).T,
     "that is the TRANSPOSE of the matrix of q: applied to a column vector it rotates by -theta (it is the matrix "
     "of q^-1). That is exactly what the slide's printed 'Matrix form' gives, and also what q^-1 q_p q (or q* q_p q) "
     "gives, or "
     "the images of e_x, e_y, e_z stacked as rows. For p' = M p the image of e_j is column j of M, and the "
     "sandwich is q q_p q^-1."),
    (lambda q: _slide_matrix(q).T,
     "that is the closed-form matrix applied to a non-unit q: its entries (1 - 2y^2 - 2z^2, 2xy - 2wz, ...) assume "
     "|q| = 1. Normalize q first, or build the matrix from the sandwich product, which works for any non-zero q."),
    (_sandwich_matrix(_same, quat_conjugate),
     "q* is the inverse only for unit q: this q is not a unit quaternion, and q q_p q* scales p by |q|^2. Use "
     "q^-1 = q* / |q|^2 (or normalize q first)."),
    (_sandwich_matrix(_same, lambda q: quat_conjugate(q) / np.linalg.norm(q)),
     "that uses the slide's inverse q*/|q|, which scales p by |q| for a non-unit q. The inverse is q* / |q|^2."),
    (_mat_wrong_slice, "the vector part of [w, x, y, z] is the last three components, [1:]; component 0 is the "
                       "scalar w (0 here)."),
]

_MATRIX_FORBIDDEN = [
    (r"\b(quat_to_matrix|quat_rotate|axis_angle_to_matrix|expmap_to_matrix|euler_to_matrix|quat_to_axis_angle|"
     r"from_quat|as_matrix)\b|\.to_matrix\(|\.rotate\(",
     "build the matrix from the sandwich product q [0, p] q^-1 (rl.quat_multiply, rl.quat_inverse and numpy are "
     "fine): rotlib's conversions are what your function is checked against."),
]


def matrix_of_inputs():
    """Quaternions: unit edge cases first (identity, half turns, a small angle, w < 0), then random ones of any length."""
    rng = np.random.default_rng(606)
    qs = random_quaternions(40, seed=6)
    qs[4] = np.array([np.cos(5e-4), np.sin(5e-4), 0.0, 0.0])          # 0.001 rad about x: small, but visible
    return [(q,) if n < 6 else (q * rng.uniform(0.4, 2.5),) for n, q in enumerate(qs)]


def check_matrix_of(fn) -> Feedback:
    """Lab: ``fn(q)`` returns the 3x3 matrix M with M p = the vector part of q [0, p] q^-1, for any non-zero q."""
    return check_function(
        fn, quat_to_matrix, matrix_of_inputs(), "matrix_of(q)", wrong_impls=MATRIX_MISTAKES,
        forbidden=_MATRIX_FORBIDDEN,
        hint=["M @ e_x is the first column of M: rotate e_x = [1, 0, 0] with the sandwich, then e_y and e_z.",
              "np.column_stack([...three rotated vectors...]) puts them in as columns; q^-1 = rl.quat_inverse(q)."],
        key="nb06.matrix_of")


# --- exercise 5: the norm of a sum ---------------------------------------------------------------------

def solution_sum_norm():
    q1, q2 = (np.asarray(q) for q in SUM_PAIR)
    return float(np.linalg.norm(q1 + q2))


def check_sum_norm(answer) -> Feedback:
    """``answer`` = |q1 + q2| for q1 = the identity, q2 = 90 deg about z (both unit quaternions)."""
    key = "nb06.sum_norm"
    if not_answered(answer):
        return ask_for("the length |q1 + q2| (one number)")
    expected = solution_sum_norm()
    hints = ["|q1 + q2|^2 = |q1|^2 + 2 q1 . q2 + |q2|^2: what is the dot product of the two quaternions?",
             "q1 . q2 = cos of the angle between them on the 4D sphere, which is half the rotation angle between them."]
    fb = check_array(answer, expected, "|q1 + q2|", atol=1e-3, key=key)
    if fb or "expected" in fb.message:
        return fb
    a = float(to_array(answer))
    if np.isclose(a, expected**2, atol=1e-3):
        return wrong("that is |q1 + q2|^2; take the square root.", key=key)
    if np.isclose(a, 2.0, atol=1e-3):
        return wrong("|q1| + |q2| = 2 is reached only when q1 = q2: the lengths of a sum add only for parallel "
                     "vectors.", hints, key=key)
    if np.isclose(a, 1.0, atol=1e-3):
        return wrong("a sum of unit quaternions is not a unit quaternion: compute the length, do not assume it.",
                     hints, key=key)
    if np.isclose(a, np.sqrt(2.0), atol=1e-3):
        return wrong("sqrt(2) would need q1 . q2 = 0, i.e. quaternions 90 deg apart on the 4D sphere; but a 90 deg "
                     "rotation puts them only half as far apart (the half angle in [cos(theta/2), sin(theta/2) r]).",
                     hints[1:], key=key)
    return wrong(f"|q1 + q2|: {fb.message.split(': ', 1)[-1]}", hints, key=key)


# --- exercise 6: why theta/2, the w components of the two halves ------------------------------------------

def solution_half_w():
    """[w of q q_p, w of q_p q^-1]: -sin(theta/2) r.p and +sin(theta/2) r.p (they cancel in the sandwich)."""
    q_p = np.concatenate([[0.0], P_HALF])
    return np.array([quat_multiply(Q_HALF, q_p)[0], quat_multiply(q_p, quat_inverse(Q_HALF))[0]])


def check_half_w(answer) -> Feedback:
    """``answer`` = [w of Q_HALF q_p, w of q_p Q_HALF^-1] for q_p = [0, P_HALF]: two numbers."""
    key = "nb06.half_w"
    what = "[w of q q_p, w of q_p q^-1]"
    if not_answered(answer):
        return ask_for(what + " (two numbers)")
    a, bad = parse_numbers(answer, 2, what, " [w_left, w_right]")
    if bad is not None:
        return bad
    e = solution_half_w()
    p = np.asarray(P_HALF)
    half, full = np.radians(HALF_ANGLE_DEG / 2), np.radians(HALF_ANGLE_DEG)
    hints = ["write q = [cos(θ/2), sin(θ/2) r] and q_p = [0, p]: the scalar part of a product is w1 w2 - v1 . v2.",
             "q q_p has w = -sin(θ/2) (r . p); q_p q^-1 = q_p [cos(θ/2), -sin(θ/2) r] has the opposite sign."]
    if np.allclose(a, e, atol=1e-4):
        return right("both halves leave the 3D subspace of pure quaternions (w is not 0), by equal and opposite "
                     "amounts: in the sandwich q q_p q^-1 they cancel, and the result is pure again.", key=key)
    if np.allclose(a, e[::-1], atol=1e-4):
        return wrong("the two numbers are swapped: in q q_p the scalar part is w_q 0 - (sin(θ/2) r) . p, a minus "
                     "sign; in q_p q^-1 the vector part of q^-1 is -sin(θ/2) r.", hints[1:], key=key)
    if np.allclose(a, -e, atol=1e-4):
        return wrong("both signs are flipped: the scalar part of a product is w1 w2 MINUS v1 . v2, and q^-1 = q* "
                     "negates the vector part.", hints[1:], key=key)
    if np.allclose(a, e * np.sin(full) / np.sin(half), atol=1e-4):
        return wrong("you used sin θ; the vector part of q is sin(θ/2) r: each half of the sandwich carries the "
                     "half angle.", hints[1:], key=key)
    if np.allclose(a, e / np.linalg.norm(p), atol=1e-4):
        return wrong("that is right for a unit p; this p is not a unit vector, and the product is linear in p: "
                     "do not normalize it.", hints[1:], key=key)
    if np.allclose(a, e * np.cos(half) / np.sin(half), atol=1e-4):
        return wrong("cos and sin are swapped: q = [cos(θ/2), sin(θ/2) r], and w_q multiplies the scalar of q_p, "
                     "which is 0.", hints[1:], key=key)
    if np.allclose(a, 0.0, atol=1e-4):
        return wrong("0 is the w of the whole sandwich q q_p q^-1. Each half alone has a non-zero w here (p is "
                     "not perpendicular to r).", hints, key=key)
    if np.isclose(a[0], -a[1], atol=1e-4):
        return wrong(f"{what}: the signs are right (equal and opposite), the size is off.", hints, key=key)
    return check_array(a, e, what, hint=hints, atol=1e-4, key=key)
