"""Notebook 01's exercise checks: the solutions pass, placeholders ask for an answer, typical mistakes are
named and never answered with the expected value."""

import numpy as np
import pytest
from helpers import assert_no_leak

import rotlib as rl
from rotlib.exercises import nb01

CHECKS = [
    nb01.check_joint_dofs,
    nb01.check_arm_forward,
    nb01.check_formula_dofs,
    nb01.check_count_rotational_dofs,
]


def test_solutions_pass_their_checks():
    assert nb01.check_joint_dofs(nb01.solution_joint_dofs())
    assert nb01.check_arm_forward(nb01.solution_arm_forward())
    assert nb01.check_formula_dofs(nb01.solution_formula_dofs())
    assert nb01.check_count_rotational_dofs(nb01.solution_count_rotational_dofs)


@pytest.mark.parametrize("check", CHECKS)
@pytest.mark.parametrize("placeholder", [..., None])
def test_placeholder_asks_to_replace_it(check, placeholder):
    fb = check(placeholder)
    assert not fb and "replace the placeholder" in fb.message


def test_solution_is_shown_only_on_request_and_lists_every_exercise():
    listing = nb01.solution().message
    for name in ("joint_dofs", "arm_forward", "formula_dofs", "count_rotational_dofs"):
        assert repr(name) in listing
    assert "'of'" not in listing
    assert "sum(joint.n_dofs" in nb01.solution("count_rotational_dofs").code


# --- 1. joint DOFs -------------------------------------------------------------------


def test_joint_dofs_match_rotlibs_humanoid():
    body = rl.humanoid()
    for name, n in nb01.solution_joint_dofs().items():
        assert body.joints[body.index(name + "_l")].n_dofs == n


def test_joint_dofs_success_message_explains_why_three_suffice_without_dismissing_a_fourth():
    text = nb01.check_joint_dofs(nb01.solution_joint_dofs()).message
    assert "3-dimensional" in text and "redundan" in text
    assert "add nothing" not in text


def test_joint_dofs_template_with_dots_is_a_placeholder():
    fb = nb01.check_joint_dofs({"knee": ..., "wrist": ..., "shoulder": ...})
    assert not fb and "replace the placeholder" in fb.message


def test_joint_dofs_are_parsed_forgivingly():
    assert nb01.check_joint_dofs({"Knee": "1", "wrist": 2.0, "shoulder": "3"})
    fb = nb01.check_joint_dofs({"knee": "one", "wrist": 2, "shoulder": 3})
    assert not fb and "whole number" in fb.message


def test_joint_dofs_too_many_at_the_wrist_is_told_the_roll_is_the_forearm_without_the_count():
    fb = nb01.check_joint_dofs({"knee": 1, "wrist": 3, "shoulder": 3})
    assert "forearm" in fb.message and "fewer" in fb.message
    assert_no_leak(fb, 2)


def test_joint_dofs_too_few_at_the_shoulder_gets_a_stronger_hint_the_second_time():
    assert nb01.check_joint_dofs(nb01.solution_joint_dofs())  # a right answer starts the hints afresh
    first = nb01.check_joint_dofs({"knee": 1, "wrist": 2, "shoulder": 2})
    second = nb01.check_joint_dofs({"knee": 1, "wrist": 2, "shoulder": 2})
    assert "own length" in first.message and "independent" in second.message
    assert_no_leak(first, 3)
    assert_no_leak(second, 3)


def test_joint_dofs_missing_key_is_named():
    fb = nb01.check_joint_dofs({"knee": 1, "wrist": 2})
    assert not fb and "shoulder" in fb.message


# --- 2. point the arm forward -------------------------------------------------------------


def test_arm_forward_accepts_any_z_and_x_once_y_is_right():
    assert nb01.check_arm_forward([45, -90, -30])
    assert nb01.check_arm_forward("[0, -90, 0]")


def test_arm_forward_solution_points_the_upper_arm_along_plus_z():
    body = rl.humanoid()
    a = body.zero_angles()
    a[body.dof_slice("shoulder_l")] = np.radians(nb01.solution_arm_forward())
    P = body.joint_positions([0, 0, 0], a)
    d = P[body.index("elbow_l")] - P[body.index("shoulder_l")]
    assert np.allclose(d / np.linalg.norm(d), [0, 0, 1])


def test_arm_forward_in_radians_is_detected():
    fb = nb01.check_arm_forward([0, -np.pi / 2, 0])
    assert not fb and "radians" in fb.message


def test_arm_forward_backward_is_told_where_the_arm_points_not_the_angles():
    fb = nb01.check_arm_forward([0, 90, 0])
    assert "backward" in fb.message
    assert_no_leak(fb, [0, -90, 0])


def test_arm_forward_only_twisting_names_the_twist_axis():
    fb = nb01.check_arm_forward([0, 0, 90])
    assert "T-pose" in fb.message and "spins it about itself" in fb.message and "+x" in fb.message
    assert_no_leak(fb, [0, -90, 0])


def test_arm_forward_wrong_shape_names_the_shape():
    fb = nb01.check_arm_forward([0, -90])
    assert not fb and "3" in fb.message


# --- 3. DOFs of the arm formula -------------------------------------------------------


def test_formula_dofs_is_3_translational_plus_9_rotational():
    arm = rl.lecture_arm()
    assert (arm.n_translational_dofs, arm.n_dofs, nb01.solution_formula_dofs()) == (3, 9, 12)


def test_formula_dofs_parses_a_string():
    assert nb01.check_formula_dofs("12")
    assert nb01.check_formula_dofs(12.0)


@pytest.mark.parametrize(
    "answer, words",
    [
        (9, "T(x0, y0, z0)"),  # only the rotations
        (3, "every R(...)"),  # only the translations
        (13, "counts factors"),  # factors, not numbers
        (16, "bone lengths"),  # the h_i counted as DOFs
    ],
)
def test_formula_dofs_typical_mistakes_are_named_without_the_answer(answer, words):
    fb = nb01.check_formula_dofs(answer)
    assert words in fb.message
    assert_no_leak(fb, nb01.solution_formula_dofs())


def test_formula_dofs_non_number_is_told_what_to_give():
    fb = nb01.check_formula_dofs("many")
    assert not fb and "whole number" in fb.message


# --- 4. the lab: count_rotational_dofs ---------------------------------------------------


def test_lab_runs_on_at_least_30_chains_with_edge_cases():
    chains = nb01.lab_chains()
    assert len(chains) >= 30
    counts = [nb01.solution_count_rotational_dofs(c) for _, c in chains]
    assert 0 in counts and 48 in counts and 9 in counts
    assert {c.root_translation for _, c in chains} == {True, False}
    assert len({name for name, _ in chains}) == len(chains)


def test_lab_forbids_chain_n_dofs():
    def count_rotational_dofs(chain):
        return chain.n_dofs

    fb = nb01.check_count_rotational_dofs(count_rotational_dofs)
    assert not fb and "chain.n_dofs" in fb.message


def test_lab_forbids_n_total_dofs_and_dof_names_whatever_the_parameter_is_called():
    def count_a(body):
        return body.n_total_dofs - body.n_translational_dofs

    def count_b(c):
        return len(c.dof_names)

    assert "n_total_dofs" in nb01.check_count_rotational_dofs(count_a).message
    assert "dof_names" in nb01.check_count_rotational_dofs(count_b).message


def test_lab_allows_joint_n_dofs_and_a_comment_naming_the_shortcut():
    def count_rotational_dofs(chain):
        # not chain.n_dofs: add up the joints
        return sum(len(joint.dofs) for joint in chain.joints)

    assert nb01.check_count_rotational_dofs(count_rotational_dofs)


def test_lab_counting_joints_is_named():
    def count(chain):
        return len(chain.joints)

    fb = nb01.check_count_rotational_dofs(count)
    assert not fb and "number of joints" in fb.message and "fails on input" in fb.message


def test_lab_three_per_joint_is_named():
    def count(chain):
        return 3 * len(chain.joints)

    fb = nb01.check_count_rotational_dofs(count)
    assert not fb and "ball joints" in fb.message


def test_lab_adding_the_translations_is_named():
    def count(chain):
        return sum(j.n_dofs for j in chain.joints) + chain.n_translational_dofs

    fb = nb01.check_count_rotational_dofs(count)
    assert not fb and "translational" in fb.message


def test_lab_skipping_the_root_is_named():
    def count(chain):
        return sum(j.n_dofs for j in chain.joints[1:])

    fb = nb01.check_count_rotational_dofs(count)
    assert not fb and "leaves out the root" in fb.message


def test_lab_skipping_the_last_joint_is_named():
    def count(chain):
        return sum(chain.joints[i].n_dofs for i in range(len(chain.joints) - 1))

    fb = nb01.check_count_rotational_dofs(count)
    assert not fb and "last joint" in fb.message


def test_lab_counting_distinct_axes_is_named():
    def count(chain):
        return len(set("".join(j.dofs for j in chain.joints)))

    fb = nb01.check_count_rotational_dofs(count)
    assert not fb and "distinct axis letters" in fb.message


def test_lab_wrong_answer_never_shows_the_expected_count():
    def count(chain):
        return 7

    fb = nb01.check_count_rotational_dofs(count)
    assert not fb and "fails on input 1" in fb.message
    assert "expected" not in fb.message.lower()
    for name, chain in nb01.lab_chains()[:1]:
        assert_no_leak(fb, nb01.solution_count_rotational_dofs(chain) or 0.5)


def test_lab_function_that_raises_is_reported():
    def count(chain):
        return chain.no_such_thing

    fb = nb01.check_count_rotational_dofs(count)
    assert not fb and "AttributeError" in fb.message


def test_lab_given_a_number_asks_for_the_function():
    fb = nb01.check_count_rotational_dofs(48)
    assert not fb and "function" in fb.message


def test_lab_with_unfinished_body_asks_to_finish_it():
    def count_rotational_dofs(chain):
        return ...  # your code, using chain.joints

    fb = nb01.check_count_rotational_dofs(count_rotational_dofs)
    assert not fb and "replace the placeholder" in fb.message


def test_joint_dofs_too_many_at_the_shoulder_does_not_name_the_count():
    fb = nb01.check_joint_dofs({"knee": 1, "wrist": 2, "shoulder": 4})
    assert "fewer" in fb.message
    assert_no_leak(fb, 3)
