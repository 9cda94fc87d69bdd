"""Exercise checks of notebook 06 (quaternion algebra): solutions pass, typical mistakes get a message naming the defect."""

import numpy as np

import rotlib as rl
from rotlib.exercises import nb06


def test_placeholders_ask_to_be_replaced():
    for check in (nb06.check_product, nb06.check_inverse, nb06.check_composition, nb06.check_rotated_point):
        fb = check(...)
        assert not fb and "placeholder" in fb.message


def _slide_product(q1, q2):
    w1, v1, w2, v2 = q1[0], np.array(q1[1:]), q2[0], np.array(q2[1:])
    return np.concatenate([[w1 * w2 - v1 @ v2], w1 * v2 + w2 * v1 + np.cross(v1, v2)])


def test_product_solution_is_the_slide_formula():
    assert nb06.check_product(nb06.solution_product())
    np.testing.assert_allclose(nb06.solution_product(), _slide_product(nb06.Q1, nb06.Q2), atol=1e-12)


def test_product_in_the_other_order_is_named_non_commutative():
    fb = nb06.check_product(_slide_product(nb06.Q2, nb06.Q1))
    assert not fb and "non-commutative" in fb.message


def test_product_missing_cross_product_or_sign_is_named():
    w1, v1, w2, v2 = nb06.Q1[0], np.array(nb06.Q1[1:]), nb06.Q2[0], np.array(nb06.Q2[1:])
    fb = nb06.check_product(np.concatenate([[w1 * w2 - v1 @ v2], w1 * v2 + w2 * v1]))
    assert not fb and "v1 x v2" in fb.message
    fb = nb06.check_product(np.concatenate([[w1 * w2 + v1 @ v2], _slide_product(nb06.Q1, nb06.Q2)[1:]]))
    assert not fb and "MINUS" in fb.message
    p = _slide_product(nb06.Q1, nb06.Q2)
    fb = nb06.check_product(p / np.linalg.norm(p))
    assert not fb and "normalized" in fb.message
    assert "shape" in nb06.check_product([1, 2, 3]).message


def test_inverse_solution_gives_the_identity():
    inv = nb06.solution_inverse()
    assert nb06.check_inverse(inv)
    np.testing.assert_allclose(rl.quat_multiply(nb06.Q_NONUNIT, inv), [1, 0, 0, 0], atol=1e-12)


def test_inverse_slide_formula_fails_and_says_so():
    q = np.asarray(nb06.Q_NONUNIT)
    fb = nb06.check_inverse(rl.quat_conjugate(q) / np.linalg.norm(q))
    assert not fb and "slide" in fb.message and "|q|^2" in fb.message
    # The slide's inverse leaves |q| in the product: q q^-1 = [|q|, 0, 0, 0] = [3, 0, 0, 0].
    assert np.isclose(np.linalg.norm(q), 3.0) and "[3.0, 0.0, 0.0, 0.0]" in fb.message


def test_inverse_conjugate_and_sign_slips_are_named():
    fb = nb06.check_inverse(rl.quat_conjugate(nb06.Q_NONUNIT))
    assert not fb and "unit quaternions" in fb.message
    q = np.asarray(nb06.Q_NONUNIT)
    fb = nb06.check_inverse(q / np.dot(q, q))  # forgot to conjugate
    assert not fb and "sign" in fb.message


def test_composition_solution_and_its_negative_pass():
    q3 = nb06.solution_composition()
    assert nb06.check_composition(q3)
    assert nb06.check_composition(-q3)
    R1, R2 = rl.quat_to_matrix(nb06.Q_FIRST), rl.quat_to_matrix(nb06.Q_SECOND)
    np.testing.assert_allclose(rl.quat_to_matrix(q3), R2 @ R1, atol=1e-12)


def test_composition_wrong_order_and_addition_are_named():
    fb = nb06.check_composition(rl.quat_multiply(nb06.Q_FIRST, nb06.Q_SECOND))
    assert not fb and "q3 = q2 q1" in fb.message
    fb = nb06.check_composition(np.add(nb06.Q_FIRST, nb06.Q_SECOND))
    assert not fb and "multiplication" in fb.message


def test_rotated_point_solution_cycles_the_coordinates():
    p = nb06.solution_rotated_point()
    assert nb06.check_rotated_point(p)
    np.testing.assert_allclose(p, [3.0, 2.0, -1.0], atol=1e-12)  # 90 deg about y: z -> x, x -> -z


def test_rotated_point_transposed_matrix_and_format_slips_are_named():
    R = rl.quat_to_matrix(nb06.Q_ROT)
    fb = nb06.check_rotated_point(R.T @ np.asarray(nb06.P))
    assert not fb and "transpose" in fb.message
    fb = nb06.check_rotated_point(np.concatenate([[0.0], nb06.solution_rotated_point()]))
    assert not fb and "vector part" in fb.message
    fb = nb06.check_rotated_point(nb06.P)
    assert not fb and "did not move" in fb.message


def test_answers_may_be_quaternion_objects():
    """Students using the slides' notation (rl.Quaternion) get the same checks."""
    Q = rl.Quaternion
    assert nb06.check_composition(Q(*nb06.Q_SECOND) * Q(*nb06.Q_FIRST))
    assert nb06.check_inverse(Q(*nb06.Q_NONUNIT).inverse())
    assert nb06.check_product(Q(*nb06.Q1) * Q(*nb06.Q2))
    fb = nb06.check_composition(Q(*nb06.Q_FIRST) * Q(*nb06.Q_SECOND))
    assert not fb and "q3 = q2 q1" in fb.message
