"""Exercises for notebook 06: the quaternion algebra.

Quaternions are ``[w, x, y, z]`` (scalar first). The checks name the
typical slips: the product in the wrong order (it does not commute), the
slide's inverse ``q*/|q|`` (right only for unit ``q``), the conjugate used as
the inverse of a non-unit ``q``, composing as ``q1 q2`` instead of ``q2 q1``,
and rotating with the slide's printed (transposed) matrix.

- :func:`check_product`: ``Q1 Q2`` by the slide's formula.
- :func:`check_inverse`: the inverse of the non-unit ``Q_NONUNIT``.
- :func:`check_composition`: first ``Q_FIRST`` (90 deg about y), then ``Q_SECOND`` (180 deg about z), as one quaternion.
- :func:`check_rotated_point`: ``q q_p q^-1`` for ``Q_ROT`` and ``P``.
"""

from __future__ import annotations

import numpy as np

from ..axis_angle import axis_angle_to_quat
from ..quaternion import quat_conjugate, quat_inverse, quat_multiply, quat_rotate, quat_to_matrix
from ._core import Feedback, _placeholder_feedback, check_array, check_rotation, not_answered, parse_numbers

__all__ = [
    "Q1",
    "Q2",
    "Q_NONUNIT",
    "Q_FIRST",
    "Q_SECOND",
    "Q_ROT",
    "P",
    "check_product",
    "solution_product",
    "check_inverse",
    "solution_inverse",
    "check_composition",
    "solution_composition",
    "check_rotated_point",
    "solution_rotated_point",
]

#: Exercise 1: two (non-unit, so nothing hides) quaternions to multiply.
Q1 = (1.0, 2.0, 0.0, -1.0)
Q2 = (0.5, 0.0, 1.0, 3.0)
#: Exercise 2: a non-unit quaternion (|q| = 3).
Q_NONUNIT = (2.0, 0.0, 1.0, -2.0)
#: Exercise 3: 90 deg about y, then 180 deg about z.
Q_FIRST = tuple(axis_angle_to_quat([0, 1, 0], np.pi / 2).tolist())
Q_SECOND = tuple(axis_angle_to_quat([0, 0, 1], np.pi).tolist())
#: Exercise 4: 90 deg about y applied to the point P.
Q_ROT = tuple(axis_angle_to_quat([0, 1, 0], np.pi / 2).tolist())
P = (1.0, 2.0, 3.0)


def _as_quat(answer, what):
    a, bad = parse_numbers(answer, 4, what, " [w, x, y, z]")
    return a if bad is None else bad


def solution_product():
    return quat_multiply(Q1, Q2)


def check_product(answer) -> Feedback:
    """``answer`` = the Hamilton product Q1 Q2 (not normalized)."""
    if not_answered(answer):
        return _placeholder_feedback("the product Q1 Q2 as [w, x, y, z]")
    a = _as_quat(answer, "Q1 Q2")
    if isinstance(a, Feedback):
        return a
    expected = quat_multiply(Q1, Q2)
    if np.allclose(a, quat_multiply(Q2, Q1), atol=1e-6) and not np.allclose(a, expected, atol=1e-6):
        return Feedback(False, "that is Q2 Q1. The product is non-commutative: the cross product v1 x v2 "
                               "changes sign when you swap the factors.")
    if np.allclose(a, expected / np.linalg.norm(expected), atol=1e-6):
        return Feedback(False, "that is Q1 Q2 normalized. The exercise asks for the plain product (|Q1 Q2| = |Q1| |Q2|).")
    w1, v1, w2, v2 = Q1[0], np.array(Q1[1:]), Q2[0], np.array(Q2[1:])
    no_cross = np.concatenate([[w1 * w2 - v1 @ v2], w1 * v2 + w2 * v1])
    if np.allclose(a, no_cross, atol=1e-6):
        return Feedback(False, "the term v1 x v2 is missing from the vector part: w1 v2 + w2 v1 + v1 x v2.")
    plus_dot = np.concatenate([[w1 * w2 + v1 @ v2], expected[1:]])
    if np.allclose(a, plus_dot, atol=1e-6):
        return Feedback(False, "the scalar part is w1 w2 MINUS v1 . v2.")
    return check_array(a, expected, "Q1 Q2", hint="Use [w1 w2 - v1.v2, w1 v2 + w2 v1 + v1 x v2].")


def solution_inverse():
    return quat_inverse(Q_NONUNIT)


def check_inverse(answer) -> Feedback:
    """``answer`` = the inverse of Q_NONUNIT (|q| = 3), so that q q^-1 = [1, 0, 0, 0]."""
    if not_answered(answer):
        return _placeholder_feedback("the inverse of Q_NONUNIT as [w, x, y, z]")
    a = _as_quat(answer, "the inverse")
    if isinstance(a, Feedback):
        return a
    q = np.asarray(Q_NONUNIT)
    n = np.linalg.norm(q)
    prod = quat_multiply(q, a)
    if np.allclose(prod, [1, 0, 0, 0], atol=1e-6):
        return Feedback(True, "q q^-1 = [1, 0, 0, 0]: the inverse is q* / |q|^2.")
    conj = quat_conjugate(q)
    if np.allclose(a, conj / n, atol=1e-6):
        return Feedback(False, f"that is the slide's q*/|q|, and q q^-1 = {np.round(prod, 4).tolist()}, not the identity. "
                               "The slide is wrong for non-unit q: divide by |q|^2.")
    if np.allclose(a, conj, atol=1e-6):
        return Feedback(False, f"the conjugate is the inverse only for unit quaternions; here |q| = {n:g}, so "
                               f"q q* = {np.round(prod, 4).tolist()}. Divide by |q|^2.")
    if np.allclose(a, -conj / n**2, atol=1e-6) or np.allclose(a, q / n**2, atol=1e-6):
        return Feedback(False, "a sign is off: the conjugate keeps w and negates the vector part, q* = [w, -v].")
    return Feedback(False, f"q q^-1 = {np.round(prod, 4).tolist()}, expected [1, 0, 0, 0]. Use q* / |q|^2.")


def solution_composition():
    return quat_multiply(Q_SECOND, Q_FIRST)


def check_composition(answer) -> Feedback:
    """``answer`` = one quaternion for: first Q_FIRST (90 deg about y), then Q_SECOND (180 deg about z)."""
    if not_answered(answer):
        return _placeholder_feedback("one quaternion for 'first Q_FIRST, then Q_SECOND'")
    a = _as_quat(answer, "the combined rotation")
    if isinstance(a, Feedback):
        return a
    expected = quat_multiply(Q_SECOND, Q_FIRST)
    wrong = quat_multiply(Q_FIRST, Q_SECOND)
    if not np.allclose(expected, wrong) and (np.allclose(a, wrong, atol=1e-6) or np.allclose(a, -wrong, atol=1e-6)):
        return Feedback(False, "that is Q_FIRST Q_SECOND, i.e. first Q_SECOND, then Q_FIRST. 'First q1, then q2' "
                               "is q3 = q2 q1, like matrices R2 @ R1: the first rotation stands on the right.")
    if np.allclose(a, np.add(Q_FIRST, Q_SECOND), atol=1e-6):
        return Feedback(False, "quaternions compose by multiplication, not addition: q3 = q2 q1.")
    return check_rotation(a, expected, "q3 = q2 q1", hint="Use rl.quat_multiply(Q_SECOND, Q_FIRST).")


def solution_rotated_point():
    q = np.asarray(Q_ROT)
    qp = np.concatenate([[0.0], P])
    return quat_multiply(quat_multiply(q, qp), quat_inverse(q))[1:]


def check_rotated_point(answer) -> Feedback:
    """``answer`` = the vector part of q q_p q^-1 for q = Q_ROT and p = P (a 3-vector)."""
    if not_answered(answer):
        return _placeholder_feedback("the rotated point p' as [x, y, z]")
    try:
        a = np.asarray(answer, dtype=float)
    except (TypeError, ValueError):
        return Feedback(False, f"expected p' as 3 numbers, got {type(answer).__name__}.")
    expected = quat_rotate(Q_ROT, P)
    if a.shape == (4,):
        if np.allclose(a, np.concatenate([[0.0], expected]), atol=1e-6):
            return Feedback(False, "that is the whole quaternion [0, p']; give its vector part p' (3 numbers).")
        return Feedback(False, "expected p' as 3 numbers (the vector part of q q_p q^-1), got 4.")
    if a.shape == (3,) and np.allclose(a, quat_to_matrix(Q_ROT).T @ np.asarray(P), atol=1e-6):
        return Feedback(False, "that rotates by -theta: it is the slide's printed matrix (the transpose) applied to p, "
                               "or q^-1 q_p q. Use q q_p q^-1, or rl.quat_to_matrix(q) @ p.")
    if a.shape == (3,) and np.allclose(a, P, atol=1e-6):
        return Feedback(False, "p did not move: q q_p q^-1 rotates p by 90 deg about y.")
    return check_array(a, expected, "p'", hint="Compute rl.quat_multiply(rl.quat_multiply(q, q_p), rl.quat_inverse(q)).")
