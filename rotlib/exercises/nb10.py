"""Exercises for notebook 10, choosing a representation.

- :func:`check_gram_schmidt_lab` (a lab): re-orthonormalize a drifted matrix by Gram–Schmidt (no SVD), checked
  by its properties on 36 matrices: R^T R = I, det R = +1, the first column along M's first column, the second
  in the plane of M's first two.
- :func:`check_gimbal_lock`: what gimbal lock is (a letter from ``GIMBAL_LOCK_OPTIONS``).
- :func:`check_singular_representations`: which of ``REPRESENTATIONS`` have a configuration where a direction
  of motion is lost (gimbal lock or any other singular point).
- :func:`check_interpolation_schemes`: how interpolation works in each (letters from ``SCHEMES``).
- :func:`check_best_for`: a representation for each job in ``JOBS`` (the lecture's "choose a representation"
  table, applied). The lecture's own words count: "orientation matrix", "Euler angles", "exponential map", ...

A wrong answer gets a diagnosis and a hint, never the expected answer or the right option;
``solution("name")`` shows one.
"""

from __future__ import annotations

import re

import numpy as np

from ..matrix import rot_x, rot_y, rot_z
from ._core import (
    Feedback,
    as_dict,
    ask_for,
    check_choice,
    exercise,
    normalize_choice,
    not_answered,
    otherwise,
    predict,
    refuse_lab_answer,
    right,
    solutions,
    to_array,
    wrong,
)

__all__ = [
    "REPRESENTATIONS",
    "GIMBAL_LOCK_OPTIONS",
    "SCHEMES",
    "JOBS",
    "check_gram_schmidt_lab",
    "solution_gram_schmidt_lab",
    "gram_schmidt_lab_inputs",
    "check_gimbal_lock",
    "solution_gimbal_lock",
    "check_singular_representations",
    "solution_singular_representations",
    "check_interpolation_schemes",
    "solution_interpolation_schemes",
    "check_best_for",
    "solution_best_for",
    "solution",
    "predict",
]


solution = solutions(globals())


#: The names the answers use (the lecture's words are read as these, see :func:`representation_name`).
REPRESENTATIONS = ("matrix", "fixed", "euler", "axis_angle", "quaternion", "expmap")

#: The interpolation schemes, by letter, for :func:`check_interpolation_schemes`.
SCHEMES = {
    "A": "move along the great circle of the 4D unit sphere at constant angular velocity",
    "B": "interpolate each of the three angles separately",
    "C": "rotate the axis about A1 x A2 and interpolate the angle",
    "D": "interpolate every entry: the in-between matrices are not rotations",
    "E": "interpolate the 3-vector θ r",
}

_CANONICAL = {
    "rotation matrix": "matrix",
    "euler angle": "euler",
    "fixed angle": "fixed",
    "axis-angle": "axis_angle",
    "quaternion": "quaternion",
    "expmap": "expmap",
    "euler": "euler",
    "fixed": "fixed",
    "orientation matrices": "matrix",
    "fixed angles": "fixed",
    "moving angles": "euler",
    "moving axes": "euler",
    "fixed axes": "fixed",
}


def representation_name(text) -> str:
    """One of REPRESENTATIONS for the lecture's words
    ("orientation matrix", "Euler angles", "exp map", ...)."""
    s = normalize_choice(text)
    return _CANONICAL.get(s, _CANONICAL.get(normalize_choice(s.replace("-", " ")), s.replace(" ", "_")))


def _names(answer):
    if isinstance(answer, str):  # "euler, fixed" or "Euler angles and fixed angles"
        answer = [a for a in re.split(r"\s*(?:,|;|\band\b)\s*", answer.strip(" {}[]()")) if a]
    try:
        return {representation_name(a) for a in answer}
    except TypeError:
        return None


# --- lab: Gram–Schmidt ----------------------------------------------------------------------


def solution_gram_schmidt_lab(M):
    """c1 = m1/|m1|; c2 = the part of m2 perpendicular to c1, normalized; c3 = c1 x c2 (so det = +1)."""
    M = np.asarray(M, dtype=float)
    m1, m2 = M[:, 0], M[:, 1]
    c1 = m1 / np.linalg.norm(m1)
    u2 = m2 - (c1 @ m2) * c1
    c2 = u2 / np.linalg.norm(u2)
    return np.column_stack([c1, c2, np.cross(c1, c2)])


def _gs_no_normalization(M):
    m1, m2 = M[:, 0], M[:, 1]
    u2 = m2 - (m1 @ m2) / (m1 @ m1) * m1
    return np.column_stack([m1, u2, np.cross(m1, u2)])


def _gs_no_normalization_unit_projection(M):
    m1, m2 = M[:, 0], M[:, 1]
    u2 = m2 - (m1 @ m2) * m1
    return np.column_stack([m1, u2, np.cross(m1, u2)])


def _gs_no_projection(M):
    c1, c2 = M[:, 0] / np.linalg.norm(M[:, 0]), M[:, 1] / np.linalg.norm(M[:, 1])
    return np.column_stack([c1, c2, np.cross(c1, c2)])


def _gs_no_projection_third(M):
    c = M / np.linalg.norm(M, axis=0)
    return c


def _gs_wrong_cross(M):
    R = solution_gram_schmidt_lab(M)
    return np.column_stack([R[:, 0], R[:, 1], np.cross(R[:, 1], R[:, 0])])


def _gs_third_by_projection(M):
    R = solution_gram_schmidt_lab(M)
    m3 = M[:, 2]
    u3 = m3 - (R[:, 0] @ m3) * R[:, 0] - (R[:, 1] @ m3) * R[:, 1]
    return np.column_stack([R[:, 0], R[:, 1], u3 / np.linalg.norm(u3)])


def _gs_rows(M):
    return solution_gram_schmidt_lab(np.asarray(M).T).T


_GS_WRONG = [
    (
        _gs_third_by_projection,
        "you made the third column by a third Gram–Schmidt step: for this M (det M < 0) that "
        "gives a reflection, det R = -1. Take c3 = c1 × c2, which is right-handed by "
        "construction.",
    ),
    (
        _gs_wrong_cross,
        "the third column is c2 x c1: that is -(c1 x c2), so det R = -1, a reflection. The order "
        "matters: x × y = z for a right-handed frame.",
    ),
    (_gs_no_normalization, "the columns are perpendicular but not unit length: divide each by its norm."),
    (
        _gs_no_normalization_unit_projection,
        "no column is divided by its length: c1 must be m1/|m1|, and the "
        "projection (c1·m2) c1 is only right for a unit c1.",
    ),
    (
        _gs_no_projection,
        "the columns are unit length but not perpendicular: subtract from m2 its projection "
        "(c1·m2) c1 onto the first column before normalizing.",
    ),
    (
        _gs_no_projection_third,
        "you only normalized the columns: nothing made them perpendicular (subtract the "
        "projections onto the earlier columns).",
    ),
    (
        _gs_rows,
        "you orthonormalized the ROWS: in the lecture's column-vector convention the columns of R are the "
        "images of the axes; start from M's first column.",
    ),
]


def gram_schmidt_lab_inputs(n: int = 36, seed: int = 10) -> list:
    """Drifted rotations, scalings, shears and random matrices with det > 0, then two with det < 0."""
    rng = np.random.default_rng(seed)
    R = rot_z(0.7) @ rot_x(-0.4) @ rot_y(1.1)
    fixed = [
        np.eye(3),
        np.diag([2.0, 0.5, 3.0]),
        np.array([[1.0, 0.5, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),
        R + 1e-3 * rng.normal(size=(3, 3)),
        1.01 * R,
        R @ np.array([[1.0, 0.2, 0.1], [0.0, 1.0, 0.3], [0.0, 0.0, 1.0]]),
    ]
    out = list(fixed)
    while len(out) < n - 2:
        M = rng.normal(size=(3, 3))
        if np.linalg.det(M) > 0.05:
            out.append(M)
    out += [np.diag([1.0, 1.0, -1.0]) @ R.T, R @ np.diag([1.5, 0.8, -1.0])]
    return [(M,) for M in out]


def _property_failure(R, M):
    """Which defining property of Gram–Schmidt's result R fails for M (None if all hold)."""
    err = float(np.abs(R.T @ R - np.eye(3)).max())
    if err > 1e-6:
        lengths = np.linalg.norm(R, axis=0)
        if np.abs(lengths - 1).max() > 1e-6:
            return f"its columns are not unit length (lengths {np.round(lengths, 3).tolist()})."
        return f"its columns are not perpendicular: R^T R differs from I by up to {err:.3g}."
    if np.linalg.det(R) < 0:
        return "det R = -1: a reflection, not a rotation."
    m1, m2 = M[:, 0], M[:, 1]
    if np.linalg.norm(np.cross(R[:, 0], m1)) > 1e-6 * np.linalg.norm(m1) or R[:, 0] @ m1 < 0:
        return "its first column does not point along M's first column (Gram–Schmidt keeps that direction)."
    n = np.cross(m1, m2)
    if abs(R[:, 1] @ n) > 1e-6 * np.linalg.norm(n) or R[:, 1] @ m2 < 0:
        return "its second column is not in the plane of M's first two columns, on m2's side."
    return None


def check_gram_schmidt_lab(fn) -> Feedback:
    """Your ``fn(M)`` -> the Gram–Schmidt rotation of M, on 36 matrices
    (drifted, scaled, sheared, det < 0)."""
    what = "your gram_schmidt"
    key = "nb10-gram-schmidt"
    hints = [
        "c1 = m1/|m1|; c2 = (m2 - (c1·m2) c1) normalized; c3 = c1 × c2.",
        "np.cross(c1, c2) gives a right-handed third column; np.column_stack([c1, c2, c3]) builds R.",
        "Compare with solution('gram_schmidt_lab') if you are stuck.",
    ]
    refused = refuse_lab_answer(
        fn,
        what,
        [
            (
                r"svd|\bqr\b|orthonormalize|polar|scipy|(?<!def )\bsolution_\w*\(|expm",
                "do it with dot products, norms and one cross product: no SVD, QR, rl.orthonormalize or "
                "library shortcut (Gram–Schmidt is the point: it needs none of them).",
            )
        ],
        passing="gram_schmidt itself",
    )
    if refused is not None:
        return refused
    inputs = gram_schmidt_lab_inputs()
    for i, (M,) in enumerate(inputs):
        where = f"input {i + 1} of {len(inputs)}, M = {np.round(M, 3).tolist()}"
        try:
            with np.errstate(all="ignore"):
                got = fn(M.copy())
        except Exception as exc:  # the student's code: report it, do not crash the notebook
            return wrong(f"{what} raised {type(exc).__name__}: {exc} for {where}.", hints, key=key)
        if not_answered(got):
            return ask_for(f"the body of {what} (it must return a 3 x 3 matrix)")
        try:
            R = to_array(got)
        except (TypeError, ValueError):
            return Feedback(False, f"{what} returned {type(got).__name__}, expected a 3 x 3 matrix.")
        if R.shape != (3, 3):
            return Feedback(False, f"{what} returned shape {R.shape} for {where}; it should return 3 x 3.")
        if not np.isfinite(R).all():
            return wrong(
                f"{what} returned nan or inf for {where}: a division by a zero length?", hints, key=key
            )
        if np.allclose(R, solution_gram_schmidt_lab(M), atol=1e-6):
            continue
        for bad, message in _GS_WRONG:
            with np.errstate(all="ignore"):
                b = bad(M)
            if np.allclose(R, b, atol=1e-6):
                return wrong(f"{what} fails on {where}: {message}", hints, key=key)
        why = _property_failure(R, M) or "it differs from Gram–Schmidt's result."
        return wrong(f"{what} fails on {where}: {why}", hints, key=key)
    return right(
        f"all {len(inputs)} results are rotations (R^T R = I, det +1) with the first column along M's: "
        "Gram–Schmidt, with no SVD.",
        key=key,
    )


# --- gimbal lock --------------------------------------------------------------------------------

GIMBAL_LOCK_OPTIONS = {
    "a": "two of the three rotation axes line up, so the three angles control only two degrees of freedom",
    "b": "the rotation matrix stops being orthonormal",
    "c": "the quaternion becomes zero and cannot be normalized",
    "d": "some orientations cannot be reached by any choice of the three angles",
}
_GIMBAL_WHY = {
    "b": "every product of three elementary rotations is orthonormal; entry-wise interpolation breaks "
    "orthonormality (notebook 03), gimbal lock does not.",
    "c": "a unit quaternion never becomes zero; only a chord through the origin (nlerp of q to -q) does.",
    "d": (
        "every orientation is still reached (matrix_to_euler returns angles for it); look at the singular "
        "values printed above: what does a zero singular value say about small changes of the angles?"
    ),
}


def solution_gimbal_lock():
    return "a"


def check_gimbal_lock(answer) -> Feedback:
    """What is gimbal lock? A letter from GIMBAL_LOCK_OPTIONS."""
    return check_choice(
        answer,
        "a",
        "a letter from GIMBAL_LOCK_OPTIONS",
        "when two rotation axes point the same way the three angles lose one degree of freedom "
        "(the Jacobian's smallest singular value is 0).",
        wrong_explanations=_GIMBAL_WHY,
        options=list(GIMBAL_LOCK_OPTIONS),
        key="nb10-gimbal",
    )


# --- singular points ------------------------------------------------------------------------------

_SINGULAR = {"fixed", "euler", "axis_angle", "expmap"}


def solution_singular_representations():
    return ", ".join(sorted(_SINGULAR))  # a set of names, as text (a Python set works too)


def _representation_set(answer, what):
    names = _names(answer)
    if names is None:
        return None, Feedback(False, f"expected {what}, e.g. {{'matrix', 'quaternion'}}, got {answer!r}.")
    unknown = names - set(REPRESENTATIONS)
    if unknown:
        return None, Feedback(False, f"unknown names {sorted(unknown)}; use names from {REPRESENTATIONS}.")
    return names, None


def _what_is_off(names):
    missing, extra = _SINGULAR - names, names - _SINGULAR
    notes = []
    if extra & {"matrix", "quaternion"}:
        notes.append(
            f"{' and '.join(sorted(extra & {'matrix', 'quaternion'}))}: no small rotation is ever out of "
            "reach of a small change of the numbers (R -> dR R, q -> dq q); the extra numbers and their "
            "constraints are what buys that"
        )
    if missing:
        notes.append(
            f"{len(missing)} representation(s) with a singular point are missing: recall notebook 04 (two "
            "axes line up), 05 (an angle where the axis does nothing) and 09 (a shell where every direction "
            "gives the identity)"
        )
    return "; ".join(notes) + "."


@exercise(
    "a set of names from REPRESENTATIONS",
    solution_singular_representations,
    "every 3-parameter description has singular points: fixed and Euler angles (gimbal lock, 04), "
    "axis-angle (at θ = 0 the axis does nothing, 05), the exponential map (the 2π shell, 09). "
    "The matrix (9 numbers, 6 constraints) and the quaternion (4 numbers, 1 constraint) have none.",
    parse=_representation_set,
    accept=lambda names: names == _SINGULAR,
    mistakes=[otherwise(_what_is_off)],
    hints=(
        "a 3-parameter description of the 3D space of rotations always has singular points somewhere (05): "
        "count the parameters of each."
    ),
)
def check_singular_representations(answer) -> Feedback:
    """The names from REPRESENTATIONS with a configuration where a direction of motion is lost."""


# --- interpolation schemes --------------------------------------------------------------------------

_SCHEME_OF = {"matrix": "D", "fixed": "B", "euler": "B", "axis_angle": "C", "quaternion": "A", "expmap": "E"}


def solution_interpolation_schemes():
    return dict(_SCHEME_OF)


def _not_its_scheme(got):
    return [r for r in REPRESENTATIONS if got[r] != _SCHEME_OF[r]]


def _schemes_off(got):
    bad = _not_its_scheme(got)
    details = "; ".join(f"{r}: you said {got[r]} ({SCHEMES.get(got[r], 'not a scheme letter')})" for r in bad)
    return f"{len(bad)} not right yet: {details}."


@exercise(
    "a dict {representation: letter from SCHEMES}",
    solution_interpolation_schemes,
    "each scheme matches its representation; the side-by-side view below runs them all.",
    parse=as_dict(
        REPRESENTATIONS,
        representation_name,
        lambda v: str(v).strip().upper(),
        missing="give a letter for every representation; missing {missing}.",
    ),
    accept=lambda got: not _not_its_scheme(got),
    mistakes=[otherwise(_schemes_off)],
    hints=[
        "which numbers does each scheme change: angles, an axis and an angle, 4 numbers on a sphere, "
        "9 entries, or one 3-vector?"
    ],
)
def check_interpolation_schemes(answer) -> Feedback:
    """A dict {representation: letter from SCHEMES} for every name in REPRESENTATIONS."""


# --- which representation for the job -----------------------------------------------------------------

#: Jobs from an animation system; name the representation the lecture's table would pick for each.
JOBS = {
    "typing": "a level designer types a camera's heading, pitch and bank into three boxes",
    "limits": "an animator gives each joint a min and max for each of its three angles",
    "blending": "blend keyframe A into keyframe B along the shortest path at constant angular speed",
    "accumulating": (
        "apply 10 000 small rotation increments per second to a spinning body, renormalizing cheaply"
    ),
    "drawing": "hand the body's orientation to the GPU's vertex shader",
}
_JOB_ANSWERS = {
    "typing": {"euler", "fixed"},
    "limits": {"euler", "fixed"},
    "blending": {"quaternion"},
    "accumulating": {"quaternion", "matrix"},
    "drawing": {"matrix"},
}
_JOB_WHY = {
    "typing": {
        "_": "nine matrix entries (6 constraints), four quaternion numbers (1 constraint) or an axis plus an "
        "angle are not what a person types: which one is three independent, named angles?"
    },
    "limits": {
        "quaternion": (
            "possible (the cone and twist of 08) but the lecture calls it harder; the job "
            "hands you one range per angle."
        ),
        "axis_angle": "the limits here are given per angle, one range each, not as an axis and an angle.",
        "expmap": "a box on v's components is not a box on three angles: v's components are angles only for "
        "rotations about one axis.",
        "_": "the job hands you one min and max per angle: which representation's limits are three clips?",
    },
    "blending": {
        "expmap": "lerping v is close to the shortest path only for nearby keys; for far ones its speed "
        "and path differ (09).",
        "axis_angle": "the lecture's axis-angle scheme is not the shortest path at constant speed (05), and "
        "breaks when B = A1 x A2 = 0.",
        "_": "constant angular speed along the shortest path: which scheme has exactly that (07)?",
    },
    "accumulating": {
        "_": "composing needs a product, one per increment, and a cheap way back to an exact rotation: "
        "angles do not add, axis-angle and rotation vectors must be converted first (10)."
    },
    "drawing": {
        "quaternion": "the GPU does not take it as it is: it is converted first, into what the vertex shader "
        "multiplies every vertex by.",
        "_": "what does the GPU multiply every vertex by?",
    },
}


def solution_best_for():
    return {
        "typing": "euler",
        "limits": "euler",
        "blending": "quaternion",
        "accumulating": "quaternion",
        "drawing": "orientation matrix",
    }


_JOBS_GIVEN = as_dict(
    JOBS,
    value_of=lambda v: (v, representation_name(v)),
    missing="give a representation for every job; missing {missing}.",
)


def _jobs(answer, what):
    """{job: (the student's words, the representation they name)}; unknown names are told the known ones."""
    got, bad = _JOBS_GIVEN(answer, what)
    if bad is not None:
        return None, bad
    unknown = sorted({got[j][1] for j in JOBS} - set(REPRESENTATIONS))
    if unknown:
        return None, Feedback(
            False,
            f"unknown representations {unknown}; use names from {REPRESENTATIONS} or the "
            "lecture's words (orientation matrix, Euler angles, exponential map, ...).",
        )
    return got, None


def _badly_fitted(got):
    return [j for j in JOBS if got[j][1] not in _JOB_ANSWERS[j]]


def _jobs_off(got):
    bad = _badly_fitted(got)
    details = "; ".join(
        f"{j}: {got[j][0]!r} is not the best fit: {_JOB_WHY[j].get(got[j][1], _JOB_WHY[j]['_'])}" for j in bad
    )
    return f"{len(bad)} of {len(JOBS)} not right yet. {details}"


@exercise(
    "a dict {job: representation} for every job in JOBS",
    solution_best_for,
    "that is the lecture's table, applied: input in Euler angles, joint limits as angle ranges, slerp on "
    "quaternions, products of quaternions or matrices, the matrix for rendering.",
    parse=_jobs,
    accept=lambda got: not _badly_fitted(got),
    mistakes=[otherwise(_jobs_off)],
)
def check_best_for(answer) -> Feedback:
    """A dict {job: representation} for the jobs of JOBS; the lecture's words count
    ("orientation matrix", ...)."""
