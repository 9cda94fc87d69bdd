"""Notebook 01's exercise checks: the solutions pass, placeholders and typical mistakes get a useful message."""

import pytest

import rotlib as rl
from rotlib.exercises import nb01


def test_solutions_pass_their_checks():
    assert nb01.check_total_dofs(nb01.solution_total_dofs())
    assert nb01.check_joint_dofs(nb01.solution_joint_dofs())
    assert nb01.check_count_rotational_dofs(nb01.solution_count_rotational_dofs)


def test_the_lecture_counts_3_translational_plus_48_rotational():
    body = rl.humanoid()
    assert (body.n_translational_dofs, body.n_dofs, nb01.solution_total_dofs()) == (3, 48, 51)
    assert nb01.solution_count_rotational_dofs(body) == 48


@pytest.mark.parametrize("check", [nb01.check_total_dofs, nb01.check_joint_dofs, nb01.check_count_rotational_dofs])
@pytest.mark.parametrize("placeholder", [..., None])
def test_placeholder_asks_to_replace_it(check, placeholder):
    fb = check(placeholder)
    assert not fb and "replace the placeholder" in fb.message


def test_total_48_is_told_to_add_the_translations():
    fb = nb01.check_total_dofs(48)
    assert not fb and "3 translational" in fb.message


def test_total_54_is_told_the_root_rotation_is_already_counted():
    fb = nb01.check_total_dofs(54)
    assert not fb and "already" in fb.message


def test_total_other_numbers_show_expected():
    fb = nb01.check_total_dofs(50)
    assert not fb and "51" in fb.message
    assert not nb01.check_total_dofs("many")


def test_joint_dofs_template_with_dots_is_a_placeholder():
    fb = nb01.check_joint_dofs({"knee": ..., "wrist": ..., "shoulder": ...})
    assert not fb and "replace the placeholder" in fb.message


def test_joint_dofs_wrong_wrist_explains_the_wrist():
    fb = nb01.check_joint_dofs({"knee": 1, "wrist": 3, "shoulder": 3})
    assert not fb and "wrist" in fb.message and "two axes" in fb.message


def test_joint_dofs_missing_key_is_named():
    fb = nb01.check_joint_dofs({"knee": 1, "wrist": 2})
    assert not fb and "shoulder" in fb.message


def test_joint_dofs_match_rotlibs_humanoid():
    body = rl.humanoid()
    for name, n in nb01.solution_joint_dofs().items():
        assert body.joints[body.index(name + "_l")].n_dofs == n


def test_counting_joints_instead_of_dofs_is_named():
    fb = nb01.check_count_rotational_dofs(lambda chain: len(chain.joints))
    assert not fb and "number of joints" in fb.message


def test_counting_the_translations_too_is_named():
    fb = nb01.check_count_rotational_dofs(lambda chain: chain.n_total_dofs)
    assert not fb and "translational" in fb.message


def test_count_function_that_raises_is_reported():
    fb = nb01.check_count_rotational_dofs(lambda chain: chain.no_such_thing)
    assert not fb and "AttributeError" in fb.message


def test_count_given_a_number_asks_for_the_function():
    fb = nb01.check_count_rotational_dofs(48)
    assert not fb and "function" in fb.message


def test_count_with_unfinished_body_asks_to_finish_it():
    def count_rotational_dofs(chain):
        return ...
    fb = nb01.check_count_rotational_dofs(count_rotational_dofs)
    assert not fb and "replace the placeholder" in fb.message
