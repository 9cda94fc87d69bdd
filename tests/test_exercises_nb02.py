"""Notebook 02's exercise checks: the solutions pass, placeholders and typical mistakes get a useful message."""

import numpy as np
import pytest

import rotlib as rl
from rotlib.exercises import nb02


def test_solutions_pass_their_checks():
    assert nb02.check_translation_matrix(nb02.solution_translation_matrix())
    assert nb02.check_rotate_then_translate(nb02.solution_rotate_then_translate())
    assert nb02.check_arm_tip(nb02.solution_arm_tip())


def test_solutions_agree_with_hand_computed_values():
    expected_T = np.array([[1, 0, 0, 2], [0, 1, 0, -1], [0, 0, 1, 0.5], [0, 0, 0, 1]], dtype=float)
    assert np.allclose(nb02.solution_translation_matrix(), expected_T)
    assert np.allclose(nb02.solution_rotate_then_translate(), [0, 0, 0], atol=1e-12)
    # (0, h0 + h1, 0) + R_z(90°) (h3, h2, 0) = (0, 1.8, 0) + (-0.6, 0.25, 0)
    assert np.allclose(nb02.solution_arm_tip(), [-0.6, 2.05, 0.0])


@pytest.mark.parametrize("check", [nb02.check_translation_matrix, nb02.check_rotate_then_translate, nb02.check_arm_tip])
@pytest.mark.parametrize("placeholder", [..., None])
def test_placeholder_asks_to_replace_it(check, placeholder):
    fb = check(placeholder)
    assert not fb and "replace the placeholder" in fb.message


def test_translation_in_the_bottom_row_is_called_the_row_vector_convention():
    fb = nb02.check_translation_matrix(nb02.solution_translation_matrix().T)
    assert not fb and "bottom ROW" in fb.message and "column" in fb.message.lower()


def test_translation_with_the_wrong_sign_is_named():
    fb = nb02.check_translation_matrix(rl.translation([-2, 1, -0.5]))
    assert not fb and "sign" in fb.message


def test_translation_as_3x3_names_the_shape():
    fb = nb02.check_translation_matrix(np.eye(3))
    assert not fb and "shape (4, 4)" in fb.message


def test_translate_first_is_told_the_order():
    fb = nb02.check_rotate_then_translate([-1.0, 1.0, 0.0])
    assert not fb and "R_z(90°) T(1, 0, 0)" in fb.message and "first" in fb.message


def test_rotate_then_translate_accepts_the_homogeneous_point():
    assert nb02.check_rotate_then_translate([0.0, 0.0, 0.0, 1.0])
    fb = nb02.check_rotate_then_translate([0.0, 0.0, 0.0, 0.0])
    assert not fb and "last coordinate 1" in fb.message


def test_rotate_then_translate_without_rotating_is_named():
    fb = nb02.check_rotate_then_translate([1.0, 1.0, 0.0])
    assert not fb and "did not rotate" in fb.message


def test_arm_tip_rest_pose_is_named():
    fb = nb02.check_arm_tip([0.25, 2.4, 0.0])
    assert not fb and "rest pose" in fb.message


def test_arm_tip_rotating_only_part_of_the_forearm_is_named():
    fb = nb02.check_arm_tip([-0.6, 1.8, 0.0])
    assert not fb and "BOTH" in fb.message


def test_arm_tip_bending_at_the_shoulder_is_named():
    fb = nb02.check_arm_tip([-1.4, 1.25, 0.0])
    assert not fb and "shoulder" in fb.message


def test_arm_tip_solution_matches_the_product_of_the_lecture_terms():
    arm = rl.lecture_arm()
    angles = np.zeros(9)
    angles[6] = np.pi / 2
    P = rl.compose_terms(arm.product_terms([0, 0, 0], angles, joint="tip"))
    assert np.allclose(P[:3, 3], nb02.solution_arm_tip())


def test_arm_tip_some_other_value_shows_expected_and_got():
    fb = nb02.check_arm_tip([1.0, 1.0, 1.0])
    assert not fb and "off by" in fb.message
