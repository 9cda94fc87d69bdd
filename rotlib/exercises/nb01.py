r"""Exercises for notebook 01: joints and degrees of freedom (DOFs).

The lecture's character has 3 translational DOFs (where the root is) and 48
rotational DOFs (its joint angles); each joint has 1 (knee), 2 (wrist) or 3
(shoulder) of them. :func:`rotlib.humanoid` is that character.

>>> bool(check_total_dofs(solution_total_dofs()))
True
>>> bool(check_joint_dofs(solution_joint_dofs()))
True
"""

from __future__ import annotations

from ..chain import Joint, KinematicChain, humanoid, lecture_arm
from ._core import Feedback, _placeholder_feedback, check_array, not_answered

__all__ = [
    "check_total_dofs",
    "solution_total_dofs",
    "check_joint_dofs",
    "solution_joint_dofs",
    "check_count_rotational_dofs",
    "solution_count_rotational_dofs",
]


# --- 1. the total ----------------------------------------------------------

def solution_total_dofs():
    """3 translational + 48 rotational."""
    return humanoid().n_total_dofs


def check_total_dofs(answer) -> Feedback:
    """The total number of DOFs of the lecture's character (rl.humanoid())."""
    what = "the total number of DOFs"
    if not_answered(answer):
        return _placeholder_feedback(what)
    try:
        a = float(answer)
    except (TypeError, ValueError):
        return Feedback(False, f"expected {what} as one number, got {type(answer).__name__}.")
    if a == 48:
        return Feedback(False, "48 are the rotational DOFs (joint angles). The root can also move: add its "
                               "3 translational DOFs, T(x0, y0, z0).")
    if a == 3:
        return Feedback(False, "3 are only the translational DOFs of the root; the joint angles are DOFs too.")
    if a == 54:
        return Feedback(False, "the root's orientation is already among the 48 rotational DOFs (the pelvis joint "
                               "has 3); only its 3 translations come on top.")
    return check_array(a, float(solution_total_dofs()), what,
                       hint="translational + rotational: see body.n_translational_dofs and body.n_dofs.")


# --- 2. DOFs per joint -------------------------------------------------------

_WHY = {
    "knee": "a hinge: it only bends and straightens (flexion/extension about one axis)",
    "wrist": "it bends up/down and side to side (two axes); turning the hand comes from the forearm, not the wrist",
    "shoulder": "a ball joint: it swings the arm forward/back and up/down and twists it about its length",
}


def solution_joint_dofs():
    return {"knee": 1, "wrist": 2, "shoulder": 3}


def check_joint_dofs(answer) -> Feedback:
    """A dict {"knee": n, "wrist": n, "shoulder": n} with each joint's number of rotational DOFs."""
    what = 'the dict {"knee": ..., "wrist": ..., "shoulder": ...}'
    if not_answered(answer):
        return _placeholder_feedback(what)
    if not isinstance(answer, dict):
        return Feedback(False, f"expected {what}, got {type(answer).__name__}.")
    expected = solution_joint_dofs()
    missing = [k for k in expected if k not in {str(key).lower() for key in answer}]
    if missing:
        return Feedback(False, f"the dict needs the keys {list(expected)}; missing {missing}.")
    given = {str(k).lower(): v for k, v in answer.items()}
    if any(not_answered(given[k]) for k in expected):
        return _placeholder_feedback("each ... in the dict with a number")
    wrong = [k for k in expected if given[k] != expected[k]]
    if wrong:
        k = wrong[0]
        return Feedback(False, f"the {k} does not have {given[k]} DOF(s) in the lecture: {_WHY[k]}. "
                               f"Try its slider(s) in the figure above.")
    return Feedback(True, "knee 1, wrist 2, shoulder 3: no joint needs more than 3 rotational DOFs, because 3 angles "
                          "already reach every orientation.")


# --- 3. counting the rotational DOFs of a chain -------------------------------

def solution_count_rotational_dofs(chain):
    """The sum of each joint's number of rotational DOFs."""
    return sum(j.n_dofs for j in chain.joints)


def _test_chains():
    leg = KinematicChain(
        [Joint("hip", None, (0, 0, 0), "xzy"), Joint("knee", "hip", (0, -0.4, 0), "x"),
         Joint("ankle", "knee", (0, -0.4, 0), "xz"), Joint("toe_end", "ankle", (0, 0, 0.1), "")],
    )
    return [("rl.humanoid()", humanoid(), 48), ("rl.lecture_arm()", lecture_arm(), 9),
            ("a leg hip (3) + knee (1) + ankle (2) + end site (0)", leg, 6)]


def check_count_rotational_dofs(fn) -> Feedback:
    """``fn(chain)`` must return the number of rotational DOFs (without using chain.n_dofs)."""
    what = "your count_rotational_dofs function"
    if not_answered(fn):
        return _placeholder_feedback(what)
    if not callable(fn):
        return Feedback(False, f"expected a function (pass count_rotational_dofs itself, without calling it), "
                               f"got {type(fn).__name__}.")
    for name, chain, expected in _test_chains():
        try:
            got = fn(chain)
        except Exception as exc:  # the student's code: report, do not crash the notebook
            return Feedback(False, f"your function raised {type(exc).__name__}: {exc} for {name}.")
        if not_answered(got):
            return _placeholder_feedback("the body of count_rotational_dofs (return a number)")
        if got == len(chain.joints):
            return Feedback(False, f"for {name} you returned {got}, the number of joints; a joint can have 0 to 3 "
                                   f"DOFs: add up joint.n_dofs instead.")
        if got == expected + chain.n_translational_dofs:
            return Feedback(False, f"for {name} you returned {got}: that includes the root's 3 translational DOFs; "
                                   f"count only the rotational ones.")
        if got != expected:
            return Feedback(False, f"for {name} you returned {got!r}, expected {expected}. Hint: "
                                   f"sum(joint.n_dofs for joint in chain.joints).")
    return Feedback(True, "48 for the humanoid, 9 for the lecture's arm, 6 for the leg.")
