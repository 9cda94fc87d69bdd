"""Exercises for notebook 10, choosing a representation: the lecture's summary questions.

- :func:`check_gimbal_lock`: what gimbal lock is (a letter from ``GIMBAL_LOCK_OPTIONS``).
- :func:`check_gimbal_lock_representations`: which of ``REPRESENTATIONS`` suffer from it.
- :func:`check_interpolation_schemes`: how interpolation works in each (letters from ``SCHEMES``).
- :func:`check_best_for`: the lecture's table, task -> representation.
"""

from __future__ import annotations

from ._core import Feedback, _placeholder_feedback, check_choice, not_answered

__all__ = [
    "REPRESENTATIONS", "GIMBAL_LOCK_OPTIONS", "SCHEMES", "TASKS",
    "check_gimbal_lock", "solution_gimbal_lock",
    "check_gimbal_lock_representations", "solution_gimbal_lock_representations",
    "check_interpolation_schemes", "solution_interpolation_schemes",
    "check_best_for", "solution_best_for",
]

#: The names the answers use.
REPRESENTATIONS = ("matrix", "fixed", "euler", "axis_angle", "quaternion", "expmap")

GIMBAL_LOCK_OPTIONS = {
    "a": "two of the three rotation axes line up, so the three angles control only two degrees of freedom",
    "b": "the rotation matrix stops being orthonormal",
    "c": "the quaternion becomes zero and cannot be normalized",
    "d": "some orientations cannot be reached by any choice of the three angles",
}
_GIMBAL_WHY = {
    "b": "every product of three elementary rotations is orthonormal; entry-wise interpolation breaks orthonormality (notebook 03), not gimbal lock.",
    "c": "a unit quaternion never becomes zero; only a chord through the origin (nlerp of q to -q) does.",
    "d": "every orientation is still reached (matrix_to_euler returns angles for it); what is lost is a direction "
         "of motion: near the lock no small change of the angles moves the body about the missing axis.",
}

SCHEMES = {
    "A": "move along the great circle of the 4D unit sphere at constant angular velocity",
    "B": "interpolate each of the three angles separately",
    "C": "rotate the axis about A1 x A2 and interpolate the angle",
    "D": "interpolate every entry: the in-between matrices are not rotations",
    "E": "interpolate the 3-vector θ r",
}
_SCHEME_OF = {"matrix": "D", "fixed": "B", "euler": "B", "axis_angle": "C", "quaternion": "A", "expmap": "E"}

#: The lecture's "Choose a representation" table; several answers count where the lecture lists several.
TASKS = {
    "input": {"euler", "fixed"},
    "joint limits": {"euler", "fixed", "quaternion"},
    "interpolation": {"axis_angle", "quaternion", "expmap"},
    "compositing": {"quaternion", "matrix"},
    "rendering": {"matrix"},
}


def solution_gimbal_lock():
    return "a"


def check_gimbal_lock(answer) -> Feedback:
    """What is gimbal lock? A letter from GIMBAL_LOCK_OPTIONS."""
    what = "a letter from GIMBAL_LOCK_OPTIONS"
    if not_answered(answer):
        return _placeholder_feedback(what)
    key = str(answer).strip().lower()
    if key not in GIMBAL_LOCK_OPTIONS:
        return Feedback(False, f"expected one of {sorted(GIMBAL_LOCK_OPTIONS)}, got {answer!r}.")
    if key == "a":
        return check_choice(key, "a", what, "when two rotational axes point the same way the rotation loses one "
                                            "degree of freedom (the Jacobian's smallest singular value is 0).")
    return Feedback(False, f"({key}) is not it: {_GIMBAL_WHY[key]}")


def _names(answer):
    if isinstance(answer, str):
        answer = [answer]
    try:
        return {str(a).strip().lower().replace("-", "_").replace(" ", "_") for a in answer}
    except TypeError:
        return None


def solution_gimbal_lock_representations():
    return {"fixed", "euler"}


def check_gimbal_lock_representations(answer) -> Feedback:
    """The set of names from REPRESENTATIONS that are subject to gimbal lock."""
    what = "a set of names from REPRESENTATIONS"
    if not_answered(answer):
        return _placeholder_feedback(what)
    names = _names(answer)
    if names is None:
        return Feedback(False, f"expected {what}, e.g. {{'matrix', 'expmap'}}, got {answer!r}.")
    unknown = names - set(REPRESENTATIONS)
    if unknown:
        return Feedback(False, f"unknown names {sorted(unknown)}; use names from {REPRESENTATIONS}.")
    expected = {"fixed", "euler"}
    missing, extra = expected - names, names - expected
    if not missing and not extra:
        return Feedback(True, "fixed angles and Euler angles: three rotations about axes that can line up. The "
                              "others do the 3D orientation in one step.")
    notes = []
    if missing:
        notes.append(f"missing {sorted(missing)}: three sequential rotations about (fixed or moving) axes lose a DOF when two axes align")
    if "expmap" in extra:
        notes.append("expmap has singular shells at |v| = 2π, but they are avoided by reparameterizing; that is not gimbal lock")
    if "quaternion" in extra or "matrix" in extra or "axis_angle" in extra:
        notes.append("matrices, axis-angle and quaternions describe the whole rotation at once: no axes to line up")
    return Feedback(False, "; ".join(notes) + ".")


def solution_interpolation_schemes():
    return dict(_SCHEME_OF)


def check_interpolation_schemes(answer) -> Feedback:
    """A dict {representation: letter from SCHEMES} for every name in REPRESENTATIONS."""
    what = "a dict {representation: letter from SCHEMES}"
    if not_answered(answer):
        return _placeholder_feedback(what)
    if not isinstance(answer, dict):
        return Feedback(False, f"expected {what}, got {type(answer).__name__}.")
    got = {str(k).strip().lower(): str(v).strip().upper() for k, v in answer.items()}
    missing = [r for r in REPRESENTATIONS if r not in got]
    if missing:
        return Feedback(False, f"give a letter for every representation; missing {missing}.")
    wrong = [r for r in REPRESENTATIONS if got[r] != _SCHEME_OF[r]]
    if not wrong:
        return Feedback(True, "each scheme matches its representation; notebook 10's side-by-side view shows them all.")
    details = "; ".join(f"{r}: you said {got[r]} ({SCHEMES.get(got[r], 'not a scheme letter')})" for r in wrong)
    return Feedback(False, f"{len(wrong)} not right yet: {details}.")


def solution_best_for():
    return {"input": "euler", "joint limits": "euler", "interpolation": "quaternion",
            "compositing": "quaternion", "rendering": "matrix"}


def check_best_for(answer) -> Feedback:
    """A dict {task: representation} for the tasks of TASKS (the lecture's table)."""
    what = "a dict {task: representation} for every task in TASKS"
    if not_answered(answer):
        return _placeholder_feedback(what)
    if not isinstance(answer, dict):
        return Feedback(False, f"expected {what}, got {type(answer).__name__}.")
    got = {str(k).strip().lower(): (_names([v]) or {""}).pop() for k, v in answer.items()}
    missing = [t for t in TASKS if t not in got]
    if missing:
        return Feedback(False, f"give a representation for every task; missing {missing}.")
    wrong = [t for t in TASKS if got[t] not in TASKS[t]]
    if not wrong:
        return Feedback(True, "that is the lecture's table. (Quaternions can be rendered too: the GPU gets their matrix.)")
    details = "; ".join(f"{t}: {got[t]!r} (the lecture says {' or '.join(sorted(TASKS[t]))})" for t in wrong)
    return Feedback(False, details + ".")
