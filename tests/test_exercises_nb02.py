"""Notebook 02's exercise checks: the solutions pass, placeholders ask for an answer, typical mistakes are
named and never answered with the expected value."""

import numpy as np
import pytest
from helpers import assert_no_leak

import rotlib as rl
from rotlib.exercises import nb02

CHECKS = [nb02.check_pivot_rotation, nb02.check_invert_rigid, nb02.check_level_elbow]


def _Rz(deg):
    return rl.homogeneous(rl.rot_z(np.radians(deg)))


C = np.array([1.0, 0.0, 0.0])


def test_solutions_pass_their_checks():
    assert nb02.check_pivot_rotation(nb02.solution_pivot_rotation())
    assert nb02.check_invert_rigid(nb02.solution_invert_rigid)
    assert nb02.check_level_elbow(nb02.solution_level_elbow())


@pytest.mark.parametrize("check", CHECKS)
@pytest.mark.parametrize("placeholder", [..., None])
def test_placeholder_asks_to_replace_it(check, placeholder):
    fb = check(placeholder)
    assert not fb and "replace the placeholder" in fb.message


def test_solution_is_shown_only_on_request_and_lists_every_exercise():
    listing = nb02.solution().message
    for name in ("pivot_rotation", "invert_rigid", "level_elbow"):
        assert repr(name) in listing
    assert "-R.T @ t" in nb02.solution("invert_rigid").code


# --- 1. rotation about a pivot ------------------------------------------------------------


def test_pivot_solution_keeps_c_and_turns_the_origin_about_it():
    M = nb02.solution_pivot_rotation()
    assert np.allclose(M @ [1, 0, 0, 1], [1, 0, 0, 1])
    assert np.allclose(M @ [0, 0, 0, 1], [1, -1, 0, 1])  # the origin, turned 90° about c
    assert np.allclose(M[:3, :3], rl.rot_z(np.pi / 2))


def test_pivot_accepts_a_nested_list_and_a_string():
    M = nb02.solution_pivot_rotation()
    assert nb02.check_pivot_rotation(M.tolist())
    assert nb02.check_pivot_rotation(str(np.round(M, 6).tolist()))


@pytest.mark.parametrize(
    "answer, words",
    [
        (_Rz(90), "about the origin"),
        (rl.translation(-C) @ _Rz(90) @ rl.translation(C), "swapped"),
        (rl.translation(C) @ _Rz(90), "missing"),
        (_Rz(90) @ rl.translation(-C), "never moves it back"),
        (rl.translation(C) @ _Rz(-90) @ rl.translation(-C), "wrong direction"),
    ],
)
def test_pivot_typical_mistakes_are_named_without_the_answer(answer, words):
    fb = nb02.check_pivot_rotation(answer)
    assert words in fb.message
    assert_no_leak(fb, nb02.solution_pivot_rotation())


def test_pivot_row_vector_convention_is_named():
    fb = nb02.check_pivot_rotation(nb02.solution_pivot_rotation().T)
    assert not fb and "bottom ROW" in fb.message


def test_pivot_wrong_shape_names_the_shape():
    fb = nb02.check_pivot_rotation(np.eye(3))
    assert not fb and "(3, 3)" in fb.message


# --- 2. the lab: invert_rigid -------------------------------------------------------------------


def test_lab_inputs_are_36_rigid_transforms_with_edge_cases():
    Ms = nb02.rigid_transforms()
    assert len(Ms) >= 30
    assert any(np.allclose(M, np.eye(4)) for M in Ms)
    assert any(np.allclose(M[:3, :3], np.eye(3)) and np.any(M[:3, 3]) for M in Ms)  # pure translation
    assert any(
        np.allclose(M[:3, :3], M[:3, :3].T) and not np.allclose(M[:3, :3], np.eye(3)) for M in Ms
    )  # half turn
    for M in Ms:
        assert np.allclose(M[3], [0, 0, 0, 1]) and np.allclose(M[:3, :3].T @ M[:3, :3], np.eye(3))


def test_lab_solution_is_the_inverse():
    for M in nb02.rigid_transforms():
        assert np.allclose(nb02.solution_invert_rigid(M) @ M, np.eye(4))


def test_lab_forbids_np_linalg():
    def invert_rigid(M):
        return np.linalg.inv(M)

    fb = nb02.check_invert_rigid(invert_rigid)
    assert not fb and "np.linalg" in fb.message


def _with(rot, trans):
    def invert_rigid(M):
        R, t = M[:3, :3], M[:3, 3]
        out = np.eye(4)
        out[:3, :3] = rot(R)
        out[:3, 3] = trans(R, t)
        return out

    return invert_rigid


@pytest.mark.parametrize(
    "fn, words",
    [
        (lambda M: M.T, "transpose of the whole 4x4"),
        (_with(lambda R: R.T, lambda R, t: -t), "only when R = I"),
        (_with(lambda R: R.T, lambda R, t: R.T @ t), "wrong sign"),
        (_with(lambda R: R.T, lambda R, t: -R @ t), "turned by R instead"),
        (_with(lambda R: R, lambda R, t: -t), "keeps R"),
        (_with(lambda R: R.T, lambda R, t: t), "keeps t"),
    ],
)
def test_lab_typical_wrong_inverses_are_named(fn, words):
    fb = nb02.check_invert_rigid(fn)
    assert not fb and words in fb.message and "fails on input" in fb.message


def test_lab_wrong_last_row_is_named():
    def invert_rigid(M):
        out = np.zeros((4, 4))
        out[:3, :3] = M[:3, :3].T
        out[:3, 3] = -M[:3, :3].T @ M[:3, 3]
        return out

    fb = nb02.check_invert_rigid(invert_rigid)
    assert not fb and "[0, 0, 0, 1]" in fb.message


def test_lab_shows_the_students_output_not_the_reference():
    def invert_rigid(M):
        return M.T

    fb = nb02.check_invert_rigid(invert_rigid)
    bad_input = next(
        M for M in nb02.rigid_transforms() if not np.allclose(M.T, nb02.solution_invert_rigid(M))
    )
    assert_no_leak(fb, nb02.solution_invert_rigid(bad_input)[:3, 3])


def test_lab_wrong_shape_is_named():
    def invert_rigid(M):
        return M[:3, :3].T

    fb = nb02.check_invert_rigid(invert_rigid)
    assert not fb and "shape (3, 3)" in fb.message


# --- 3. level the fingertip ----------------------------------------------------------------------


def test_level_elbow_solution_puts_the_tip_at_the_elbows_height():
    a = np.zeros(9)
    a[6] = np.radians(nb02.solution_level_elbow())
    P = rl.lecture_arm().joint_positions([0, 0, 0], a)
    assert abs(P[-1, 1] - P[rl.lecture_arm().index("elbow"), 1]) < 1e-12
    assert 0 <= nb02.solution_level_elbow() <= 150


def test_level_elbow_accepts_a_slider_reading_and_a_string_with_a_degree_sign():
    assert nb02.check_level_elbow(113)
    assert nb02.check_level_elbow("112.6°")


def test_level_elbow_in_radians_is_detected():
    fb = nb02.check_level_elbow(np.radians(nb02.solution_level_elbow()))
    assert not fb and "radians" in fb.message


def test_level_elbow_at_90_is_told_the_finger_sticks_out_without_the_answer():
    fb = nb02.check_level_elbow(90)
    assert "sticks out" in fb.message
    assert_no_leak(fb, round(nb02.solution_level_elbow(), 1))
    assert_no_leak(fb, round(nb02.solution_level_elbow(), 2))


def test_level_elbow_other_solution_outside_the_elbows_range_is_named():
    fb = nb02.check_level_elbow(nb02.solution_level_elbow() - 180)
    assert not fb and "0° to 150°" in fb.message
    assert_no_leak(fb, round(nb02.solution_level_elbow(), 1))


def test_level_elbow_other_angles_say_above_or_below_without_the_answer():
    above, below = nb02.check_level_elbow(45), nb02.check_level_elbow(150)
    assert "above" in above.message and "below" in below.message
    assert_no_leak(above, round(nb02.solution_level_elbow(), 1))
    assert_no_leak(below, round(nb02.solution_level_elbow(), 1))
