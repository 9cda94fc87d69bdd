"""Exercise checks of notebook 06 (quaternion algebra): solutions pass, typical mistakes get a message naming
the defect, and no wrong answer is told the expected one."""

import numpy as np

import rotlib as rl
from helpers import assert_no_leak
from rotlib.exercises import nb06


def test_placeholders_ask_to_be_replaced():
    for check in (
        nb06.check_hamilton,
        nb06.check_inverse_of_product,
        nb06.check_composition,
        nb06.check_matrix_of,
        nb06.check_sum_norm,
    ):
        fb = check(...)
        assert not fb and "placeholder" in fb.message


def test_an_unfilled_lab_function_asks_for_its_body():
    def hamilton(q1, q2): ...

    def matrix_of(q): ...

    assert "placeholder" in nb06.check_hamilton(hamilton).message
    assert "placeholder" in nb06.check_matrix_of(matrix_of).message


def test_every_solution_is_shown_on_request():
    for name in ("hamilton", "inverse_of_product", "composition", "matrix_of", "sum_norm"):
        assert "Solution" in repr(nb06.solution(name))
    assert "def solution_matrix_of" in repr(nb06.solution("matrix_of"))


# --- exercise 1: the Hamilton product lab ----------------------------------------------------------


def test_hamilton_lab_accepts_the_slide_formula_on_40_pairs():
    fb = nb06.check_hamilton(nb06.solution_hamilton)
    assert fb and "40 inputs" in fb.message
    assert len(nb06.hamilton_inputs()) >= 30
    for q1, q2 in nb06.hamilton_inputs():
        np.testing.assert_allclose(nb06.solution_hamilton(q1, q2), rl.quat_multiply(q1, q2), atol=1e-12)


def _slide(q1, q2, cross=np.cross, dot_sign=-1):
    w1, v1, w2, v2 = q1[0], np.asarray(q1[1:]), q2[0], np.asarray(q2[1:])
    return np.concatenate([[w1 * w2 + dot_sign * np.dot(v1, v2)], w1 * v2 + w2 * v1 + cross(v1, v2)])


def test_hamilton_lab_names_the_swapped_cross_product_as_non_commutative():
    fb = nb06.check_hamilton(lambda q1, q2: _slide(q1, q2, cross=lambda a, b: np.cross(b, a)))
    assert not fb and "wrong order" in fb.message and "non-commutative" in fb.message


def test_hamilton_lab_names_the_dot_sign_the_missing_cross_term_and_own_vectors():
    fb = nb06.check_hamilton(lambda q1, q2: _slide(q1, q2, dot_sign=+1))
    assert not fb and "MINUS" in fb.message
    fb = nb06.check_hamilton(lambda q1, q2: _slide(q1, q2, cross=lambda a, b: 0 * a))
    assert not fb and "v1 x v2 term is missing" in fb.message

    def own_vectors(q1, q2):
        w1, v1, w2, v2 = q1[0], np.asarray(q1[1:]), q2[0], np.asarray(q2[1:])
        return np.concatenate([[w1 * w2 - v1 @ v2], w1 * v1 + w2 * v2 + np.cross(v1, v2)])

    fb = nb06.check_hamilton(own_vectors)
    assert not fb and "OTHER" in fb.message


def test_hamilton_lab_names_normalizing_and_the_elementwise_product():
    def normalized(q1, q2):
        p = _slide(q1, q2)
        return p / np.linalg.norm(p)

    assert "normalized" in nb06.check_hamilton(normalized).message
    assert "element-wise" in nb06.check_hamilton(lambda q1, q2: np.asarray(q1) * np.asarray(q2)).message


def test_hamilton_lab_rejects_rotlibs_product_and_never_prints_the_reference():
    def shortcut(q1, q2):
        return rl.quat_multiply(q1, q2)

    fb = nb06.check_hamilton(shortcut)
    assert not fb and "formula yourself" in fb.message

    calls = []

    def off_on_random_pairs(q1, q2):  # right on the 7 edge cases, 10 % too long on the random pairs
        calls.append(1)
        return _slide(q1, q2) * (1.1 if len(calls) > 7 else 1.0)

    fb = nb06.check_hamilton(off_on_random_pairs)
    assert not fb and "input 8 of 40" in fb.message and "it returned" in fb.message
    assert_no_leak(fb, rl.quat_multiply(*nb06.hamilton_inputs()[7]))


# --- exercise 2: the inverse of a product ----------------------------------------------------------------


def test_inverse_of_product_solution_gives_the_identity():
    inv = nb06.solution_inverse_of_product()
    assert nb06.check_inverse_of_product(inv)
    P = rl.quat_multiply(nb06.Q_A, nb06.Q_B)
    np.testing.assert_allclose(rl.quat_multiply(P, inv), [1, 0, 0, 0], atol=1e-12)
    assert nb06.check_inverse_of_product("[0.1, -0.1, -0.2, -0.2]")  # text is read too
    assert nb06.check_inverse_of_product(rl.Quaternion(*P).inverse())  # and the slides' notation


def test_inverse_of_product_same_order_is_named_without_the_answer():
    wrong = rl.quat_multiply(rl.quat_inverse(nb06.Q_A), rl.quat_inverse(nb06.Q_B))
    fb = nb06.check_inverse_of_product(wrong)
    assert not fb and "reverses the order" in fb.message
    assert_no_leak(fb, nb06.solution_inverse_of_product())


def test_inverse_of_product_slide_inverse_and_conjugate_are_named():
    P = rl.quat_multiply(nb06.Q_A, nb06.Q_B)
    fb = nb06.check_inverse_of_product(rl.quat_conjugate(P) / np.linalg.norm(P))
    assert not fb and "slide" in fb.message and "|q|^2" in fb.message
    assert_no_leak(fb, nb06.solution_inverse_of_product())
    fb = nb06.check_inverse_of_product(rl.quat_conjugate(P))
    assert not fb and "only for unit" in fb.message
    fb = nb06.check_inverse_of_product(P / (P @ P))
    assert not fb and "sign" in fb.message
    fb = nb06.check_inverse_of_product(P)
    assert not fb and "itself" in fb.message


def test_inverse_of_product_other_answers_get_a_diagnosis_and_growing_hints():
    assert nb06.check_inverse_of_product(nb06.solution_inverse_of_product())  # starts the hints over
    msgs = [nb06.check_inverse_of_product([0.1, 0.3, 0.0, 0.2]).message for _ in range(2)]
    assert "components" in msgs[0] and msgs[0] != msgs[1]
    assert "shape" in nb06.check_inverse_of_product([1, 2, 3]).message


# --- exercise 3: composition ----------------------------------------------------------------------------


def test_composition_solution_and_its_negative_pass():
    q3 = nb06.solution_composition()
    assert nb06.check_composition(q3)
    assert nb06.check_composition(-q3)
    assert nb06.check_composition(list(q3))
    R1, R2 = rl.quat_to_matrix(nb06.Q_FIRST), rl.quat_to_matrix(nb06.Q_SECOND)
    np.testing.assert_allclose(rl.quat_to_matrix(q3), R2 @ R1, atol=1e-12)


def test_composition_wrong_order_and_addition_are_named_without_the_answer():
    fb = nb06.check_composition(rl.quat_multiply(nb06.Q_FIRST, nb06.Q_SECOND))
    assert not fb and "q3 = q2 q1" in fb.message
    assert_no_leak(fb, nb06.solution_composition())
    fb = nb06.check_composition(np.add(nb06.Q_FIRST, nb06.Q_SECOND))
    assert not fb and "multiplication" in fb.message
    assert_no_leak(fb, nb06.solution_composition())


def test_answers_may_be_quaternion_objects():
    """Students using the slides' notation (rl.Quaternion) get the same checks."""
    Q = rl.Quaternion
    assert nb06.check_composition(Q(*nb06.Q_SECOND) * Q(*nb06.Q_FIRST))
    fb = nb06.check_composition(Q(*nb06.Q_FIRST) * Q(*nb06.Q_SECOND))
    assert not fb and "q3 = q2 q1" in fb.message


# --- exercise 4: the matrix of q, from the sandwich product ------------------------------------------------


def test_matrix_of_lab_accepts_the_sandwich_solution_for_non_unit_q():
    fb = nb06.check_matrix_of(nb06.solution_matrix_of)
    assert fb and "40 inputs" in fb.message
    norms = [np.linalg.norm(q) for (q,) in nb06.matrix_of_inputs()]
    assert np.isclose(norms[0], 1) and max(norms) > 1.5 and min(norms) < 0.7


def _slide_matrix(q):
    w, x, y, z = np.asarray(q) / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * y**2 - 2 * z**2, 2 * x * y + 2 * w * z, 2 * x * z - 2 * w * y],
            [2 * x * y - 2 * w * z, 1 - 2 * x**2 - 2 * z**2, 2 * y * z + 2 * w * x],
            [2 * x * z + 2 * w * y, 2 * y * z - 2 * w * x, 1 - 2 * x**2 - 2 * y**2],
        ]
    )


def _sandwich(q, left, right, rows=False):
    images = [rl.quat_multiply(rl.quat_multiply(left(q), np.r_[0.0, e]), right(q))[1:] for e in np.eye(3)]
    return np.array(images) if rows else np.column_stack(images)


def test_matrix_of_lab_the_slides_printed_matrix_is_the_punchline():
    fb = nb06.check_matrix_of(_slide_matrix)
    assert not fb and "TRANSPOSE" in fb.message and "slide's printed" in fb.message
    # q^-1 q_p q, q* q_p q and the images stacked as rows are the same transpose: the message names them too
    fb = nb06.check_matrix_of(lambda q: _sandwich(q, rl.quat_inverse, lambda q: q))
    assert not fb and "q^-1 q_p q" in fb.message
    fb = nb06.check_matrix_of(lambda q: _sandwich(q, rl.quat_conjugate, lambda q: q))
    assert not fb and "q* q_p q" in fb.message
    fb = nb06.check_matrix_of(lambda q: _sandwich(q, lambda q: q, rl.quat_inverse, rows=True))
    assert not fb and "as rows" in fb.message


def test_matrix_of_lab_names_the_conjugate_and_the_slides_inverse_for_non_unit_q():
    fb = nb06.check_matrix_of(lambda q: _sandwich(q, lambda q: q, rl.quat_conjugate))
    assert not fb and "only for unit q" in fb.message and "|q|^2" in fb.message
    fb = nb06.check_matrix_of(
        lambda q: _sandwich(q, lambda q: q, lambda q: rl.quat_conjugate(q) / np.linalg.norm(q))
    )
    assert not fb and "slide's inverse" in fb.message


def test_matrix_of_lab_never_prints_the_reference():
    def off_for_non_unit_q(q):  # right for the unit edge cases, scaled for the others
        return nb06.solution_matrix_of(q) * np.linalg.norm(q) ** 0.5

    fb = nb06.check_matrix_of(off_for_non_unit_q)
    assert not fb and "input 7 of 40" in fb.message
    assert_no_leak(fb, rl.quat_to_matrix(nb06.matrix_of_inputs()[6][0]))


def test_matrix_of_lab_names_an_unnormalized_closed_form_and_the_wrong_slice():
    def closed_form_raw(q):
        w, x, y, z = q
        return np.array(
            [
                [1 - 2 * y**2 - 2 * z**2, 2 * x * y - 2 * w * z, 2 * x * z + 2 * w * y],
                [2 * x * y + 2 * w * z, 1 - 2 * x**2 - 2 * z**2, 2 * y * z - 2 * w * x],
                [2 * x * z - 2 * w * y, 2 * y * z + 2 * w * x, 1 - 2 * x**2 - 2 * y**2],
            ]
        )

    fb = nb06.check_matrix_of(closed_form_raw)
    assert not fb and "assume |q| = 1" in fb.message

    def wrong_slice(q):
        return np.column_stack(
            [rl.quat_multiply(rl.quat_multiply(q, np.r_[0.0, e]), rl.quat_inverse(q))[:3] for e in np.eye(3)]
        )

    fb = nb06.check_matrix_of(wrong_slice)
    assert not fb and "[1:]" in fb.message


def test_matrix_of_lab_rejects_rotlibs_conversion():
    def shortcut(q):
        return rl.quat_to_matrix(q)

    fb = nb06.check_matrix_of(shortcut)
    assert not fb and "sandwich product" in fb.message

    def via_rotate(q):
        return np.column_stack([rl.Quaternion(*q).rotate(e) for e in np.eye(3)])

    assert not nb06.check_matrix_of(via_rotate)


# --- exercise 5: the length of a sum ----------------------------------------------------------------------


def test_sum_norm_solution_is_2_cos_of_the_quarter_angle():
    expected = nb06.solution_sum_norm()
    assert np.isclose(expected, 2 * np.cos(np.radians(22.5)))
    assert nb06.check_sum_norm(expected)
    assert nb06.check_sum_norm(f"{expected:.4f}")  # a string, 4 digits
    assert (
        "one number" in nb06.check_sum_norm([expected]).message
    )  # a list is not one number: said, not raised


def test_sum_norm_typical_wrong_answers_are_named_without_the_answer():
    expected = nb06.solution_sum_norm()
    for answer, words in [
        (2, "only when q1 = q2"),
        (1, "not a unit quaternion"),
        ("1.4142", "half as far"),
        (expected**2, "square root"),
        (1.7, "too small"),
    ]:
        fb = nb06.check_sum_norm(answer)
        assert not fb and words in fb.message, (answer, fb.message)
        assert_no_leak(fb, expected)
    assert "one number" in nb06.check_sum_norm("abc").message


# --- exercise 6: why theta/2, the w components of the two halves of the sandwich ------------------------


def test_half_w_solution_is_minus_and_plus_sin_half_theta_r_dot_p_and_the_sandwich_is_pure():
    q, p = np.array(nb06.Q_HALF), np.array(nb06.P_HALF)
    r = np.array(nb06.HALF_AXIS)
    w = np.sin(np.radians(nb06.HALF_ANGLE_DEG / 2)) * (r @ p)
    assert np.allclose(nb06.solution_half_w(), [-w, w])
    q_p = np.concatenate([[0.0], p])
    assert abs(rl.quat_multiply(rl.quat_multiply(q, q_p), rl.quat_inverse(q))[0]) < 1e-12
    fb = nb06.check_half_w(nb06.solution_half_w())
    assert fb and "cancel" in fb.message
    assert nb06.check_half_w(str(nb06.solution_half_w().round(5).tolist()))  # a string with a list
    assert not nb06.check_half_w(...) and "placeholder" in nb06.check_half_w(...).message
    assert "2 finite numbers" in nb06.check_half_w([1.0]).message


def test_half_w_names_typical_mistakes_without_the_answer():
    e = nb06.solution_half_w()
    half, full = np.radians(nb06.HALF_ANGLE_DEG / 2), np.radians(nb06.HALF_ANGLE_DEG)
    cases = [
        (e[::-1], "swapped"),
        (e * np.sin(full) / np.sin(half), "sin(θ/2)"),
        (e / np.linalg.norm(nb06.P_HALF), "not a unit vector"),
        (e * np.cos(half) / np.sin(half), "cos and sin"),
        ([0.0, 0.0], "whole sandwich"),
        ([0.5, -0.5], "size is off"),
    ]
    for wrong, words in cases:
        fb = nb06.check_half_w(list(wrong))
        assert not fb and words in fb.message, (wrong, fb.message)
        assert_no_leak(fb, e)


def test_half_w_solution_shows_on_request():
    assert "def solution_half_w" in repr(nb06.solution("half_w"))
