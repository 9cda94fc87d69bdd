r"""Exercises for notebook 01: joints and degrees of freedom (DOFs).

The lecture's character has 3 translational DOFs (where the root is) and 48
rotational DOFs (its joint angles); each joint has 1 (knee), 2 (wrist) or 3
(shoulder) of them. :func:`rotlib.humanoid` is that character.

Every check explains a wrong answer without giving the expected one away;
``solution("name")`` shows a reference solution on request.

>>> bool(check_joint_dofs(solution_joint_dofs()))
True
>>> bool(check_arm_forward(solution_arm_forward()))
True
>>> bool(check_formula_dofs(solution_formula_dofs()))
True
>>> bool(check_count_rotational_dofs(solution_count_rotational_dofs))
True
"""

from __future__ import annotations

import inspect
import io
import re
import tokenize

import numpy as np

from ..kinematics import Joint, KinematicChain
from ..presets import humanoid, lecture_arm
from ._core import (
    Feedback,
    Mistake,
    as_dict,
    ask_for,
    check_function,
    exercise,
    forget_attempts,
    function_source,
    not_answered,
    otherwise,
    parse_scalar,
    predict,
    right,
    solutions,
    wrong,
)

__all__ = [
    "predict",
    "solution",
    "check_joint_dofs",
    "solution_joint_dofs",
    "check_arm_forward",
    "solution_arm_forward",
    "check_formula_dofs",
    "solution_formula_dofs",
    "check_count_rotational_dofs",
    "solution_count_rotational_dofs",
]


solution = solutions(globals())


def _count(answer):
    """A DOF count given as 1, 1.0 or "1": the int, or None when it is not a whole number."""
    try:
        x = parse_scalar(answer) if isinstance(answer, str) else float(answer)
    except (TypeError, ValueError):
        return None
    return int(round(x)) if np.isfinite(x) and abs(x - round(x)) < 1e-9 else None


# --- 1. DOFs per joint (a prediction from your own body) --------------------------

_TOO_MANY = {
    "knee": [
        "keep your thigh still and the leg straight: can the shin swing sideways, or twist, on its own? "
        "Count only rotations about different axes that you can change independently.",
        "the knee is the lecture's example of a hinge, like a door: it bends and straightens, nothing else.",
    ],
    "wrist": [
        "turning the hand over (palm up, palm down) is not done by the wrist joint: it happens in the "
        "forearm. Count only what the wrist itself does.",
        "the wrist bends the hand towards the palm and back, and towards the thumb and the little finger.",
    ],
    "shoulder": [
        "a rigid body can turn in only so many independent directions, and the shoulder already uses them "
        "all; the counting section below shows why extra angles add no new direction of motion."
    ],
}
_TOO_FEW = {
    "knee": ["a joint with no DOF cannot move at all; your knee bends."],
    "wrist": [
        "besides bending the hand towards the palm and back, can you also move it sideways, "
        "towards the thumb and towards the little finger?"
    ],
    "shoulder": [
        "with the elbow bent, the upper arm can swing forward and back, and up and down, and it can also "
        "turn about its own length (the forearm swings like a windscreen wiper while the upper arm stays).",
        "forward/back, up/down and a twist about its own length: are these independent?",
    ],
}


def solution_joint_dofs():
    return {"knee": 1, "wrist": 2, "shoulder": 3}


_JOINTS = as_dict(solution_joint_dofs())


def _joint_counts(answer, what):
    """{joint: count} from the student's dict, or the Feedback that says what is missing or not a count."""
    given, bad = _JOINTS(answer, what)
    if bad is not None:
        return None, bad
    if any(not_answered(v) for v in given.values()):
        return None, ask_for("each ... in the dict with a number")
    counts = {k: _count(given[k]) for k in solution_joint_dofs()}
    wrong_joint = next((k for k, n in counts.items() if n is None or n < 0), None)
    if wrong_joint is not None:
        return None, Feedback(
            False,
            f"the {wrong_joint}'s entry {given[wrong_joint]!r} is not a count: give a whole "
            "number (0, 1, 2, ...).",
        )
    return counts, None


def check_joint_dofs(answer) -> Feedback:
    """A dict {"knee": n, "wrist": n, "shoulder": n} with each joint's number of rotational DOFs."""
    what = 'the dict {"knee": ..., "wrist": ..., "shoulder": ...}'
    if not_answered(answer):
        return ask_for(what)
    counts, bad = _joint_counts(answer, what)
    if bad is not None:
        return bad
    expected = solution_joint_dofs()
    off = [k for k in expected if counts[k] != expected[k]]
    if off:
        k = off[0]
        hints = _TOO_MANY[k] if counts[k] > expected[k] else _TOO_FEW[k]
        side = "fewer" if counts[k] > expected[k] else "more"
        # each joint counts its own attempts: its hints strengthen apart from the others'
        return wrong(
            f"the {k} does not have {counts[k]} rotational DOF(s); it has {side}.",
            hints,
            key=f"joint_dofs:{k}",
        )
    for k in expected:
        forget_attempts(f"joint_dofs:{k}")
    return right(
        "knee 1 (a hinge), wrist 2, shoulder 3. No joint needs more than 3 rotational DOFs: "
        "the orientations of a rigid body form a 3-dimensional space, so 3 angles are the fewest that "
        "can reach every orientation, and 3 about suitable axes (such as the shoulder's z, y, x) do. "
        "A 4th angle reaches no new orientation; it only adds redundancy, which is what keeps a direction of "
        "motion where 3 angles lock (section 3).",
        key="joint_dofs",
    )


# --- 2. point the arm forward (with the sliders) ------------------------------------


def _upper_arm_direction(degrees):
    body = humanoid()
    a = body.zero_angles()
    a[body.dof_slice("shoulder_l")] = np.radians(degrees)
    W = body.forward_kinematics([0.0, 0.0, 0.0], a)
    d = W[body.index("elbow_l"), :3, 3] - W[body.index("shoulder_l"), :3, 3]
    return d / np.linalg.norm(d)


_FORWARD = np.array([0.0, 0.0, 1.0])
_NAMES = {
    (-1, 0, 0): "-x (across the body)",
    (0, 1, 0): "+y (straight up)",
    (0, -1, 0): "-y (straight down)",
    (0, 0, -1): "-z (backward)",
}


def _describe(d):
    for axis, name in _NAMES.items():
        if np.dot(d, axis) > np.cos(np.radians(2)):
            return name
    return "(" + ", ".join(f"{c:.2f}" for c in d) + ")"


def solution_arm_forward():
    """shoulder_l (z, y, x) in degrees: R_y(-90°) turns the bone axis +x to +z; z and x may be anything."""
    return [0.0, -90.0, 0.0]


def _points_forward(degrees):
    return float(np.dot(_upper_arm_direction(degrees), _FORWARD)) > np.cos(np.radians(2))


def _still_along_x(degrees):
    return np.dot(_upper_arm_direction(degrees), [1.0, 0.0, 0.0]) > np.cos(np.radians(2))


@exercise(
    "the shoulder_l angles [z, y, x] in degrees",
    solution_arm_forward,
    "the upper arm points forward. Now, in this pose, drag the z slider and then the x slider: "
    "both only spin the arm about itself. R_y(-90°) has turned the x axis onto the z axis, so two of the "
    "shoulder's three axes line up and one direction of motion is gone: that is gimbal lock (section 3).",
    accept=_points_forward,
    hints=[
        "the upper arm lies along the shoulder's local x axis. R_x spins it about itself, so only the z and "
        "y sliders change where it points: which of the two can swing +x towards +z?",
        "R_z(α) R_y(β) R_x(γ) applied to (1, 0, 0): R_x leaves it alone, R_y(β) makes it (cos β, 0, -sin β), "
        "and R_z(α) then turns that about z. Which β makes the z component +1?",
    ],
    mistakes=[
        Mistake(
            lambda a: (
                np.all(np.abs(a) <= 2 * np.pi + 1e-9) and np.any(a != 0) and _points_forward(np.degrees(a))
            ),
            "these look like radians; the sliders (and this answer) are in degrees (np.degrees converts).",
            (),
        ),
        Mistake(
            _still_along_x,
            "the upper arm still points along +x, as in the T-pose: the bone lies on the "
            "shoulder's x axis, so R_x only spins it about itself.",
        ),
        otherwise(
            lambda a: (
                f"with these angles the upper arm points along {_describe(_upper_arm_direction(a))}, not "
                "forward (+z, the way the figure faces)."
            )
        ),
    ],
)
def check_arm_forward(answer) -> Feedback:
    """The left shoulder's three slider values [z, y, x] in degrees that point the upper arm forward (+z)."""


# --- 3. DOFs of the lecture's arm formula ------------------------------------------

_FORMULA_WRONG = {
    9: (
        "9 are the rotations R(θ), R(φ), R(σ). The root's T(x0, y0, z0) holds free numbers "
        "too: where the arm stands."
    ),
    3: "3 are the translational DOFs of T(x0, y0, z0); every R(...) carries a free angle as well.",
    13: (
        "that counts factors. T(x0, y0, z0) is one factor but three free numbers, and the bones T(0, h_i, 0) "
        "are factors without any free number."
    ),
    14: (
        "that counts the factors and x. Count free numbers instead: T(x0, y0, z0) holds three, "
        "a bone T(0, h_i, 0) none."
    ),
    10: "T(x0, y0, z0) is one factor but three free numbers: x0, y0 and z0 each move the arm on their own.",
}


def solution_formula_dofs():
    """T(x0, y0, z0): 3 translational; R(θ0..σ0), R(θ1..σ1), R(θ2), R(θ3)R(φ3): 3 + 3 + 1 + 2 rotational."""
    return lecture_arm().n_total_dofs


def _whole_number(answer, what):
    n = _count(answer)
    if n is None:
        return None, Feedback(
            False, f"expected {what} as one whole number, got {type(answer).__name__} {str(answer)[:40]!r}."
        )
    return n, None


@exercise(
    "the number of DOFs of the arm formula",
    solution_formula_dofs,
    "3 translational (x0, y0, z0) + 9 rotational (θ0 φ0 σ0, θ1 φ1 σ1, θ2, θ3 φ3). The h_i are bone lengths: "
    "fixed numbers, not DOFs, because bones do not stretch; x = (h3, 0, 0) is a fixed point of the hand.",
    parse=_whole_number,
    hints=[
        "a DOF is a number an animator can change: go through the product factor by factor and count "
        "the free numbers in each.",
        "the h_i are lengths of rigid bones, and x is a fixed point in the hand's frame.",
    ],
    mistakes=[
        *(Mistake(n, f"{n} is not it: {why}") for n, why in _FORMULA_WRONG.items()),
        Mistake(
            lambda n: n > solution_formula_dofs(),
            lambda n: (
                f"{n} is too many: did you count the bone lengths h_i, or the coordinates of x? They are "
                "fixed: bones do not stretch, and x is a fixed point of the hand."
            ),
        ),
        otherwise(
            lambda n: (
                f"{n} is too few: every R(...) carries one free angle, and T(x0, y0, z0) carries three "
                "numbers."
            )
        ),
    ],
)
def check_formula_dofs(answer) -> Feedback:
    """The total number of DOFs (translational + rotational) in the lecture's arm formula p = T(x0, y0, z0) R
    ... x."""


# --- 4. lab: count the rotational DOFs of any chain ------------------------------------

_DOF_STRINGS = [
    "",
    "x",
    "y",
    "z",
    "zx",
    "zy",
    "xy",
    "yz",
    "xz",
    "yx",
    "zyx",
    "xzy",
    "yxz",
    "zxy",
    "xyz",
    "xyx",
]


def _random_chain(rng, n_joints, root_translation):
    joints = []
    for i in range(n_joints):
        parent = None if i == 0 else int(rng.integers(0, i))
        dofs = _DOF_STRINGS[int(rng.integers(0, len(_DOF_STRINGS)))]
        joints.append(Joint(f"j{i}", parent, (0.0, 0.1 * i, 0.0), dofs))
    return KinematicChain(joints, root_translation=root_translation)


def _describe_chain(k, chain):
    dofs = " ".join(repr(j.dofs) for j in chain.joints)
    if len(dofs) > 120:
        dofs = dofs[:117] + "..."
    root = "root translates" if chain.root_translation else "root fixed in place"
    return f"chain {k}: {chain.n_joints} joint(s), dofs {dofs}; {root}"


def lab_chains(n: int = 40, seed: int = 1):
    """The chains the lab tries, edge cases first: ``[(description, KinematicChain), ...]``."""
    rng = np.random.default_rng(seed)
    leg = KinematicChain(
        [Joint("hip", None, (0, 0, 0), "xzy"), Joint("knee", "hip", (0, -0.4, 0), "x")],
        root_translation=False,
    )
    chains = [
        KinematicChain([Joint("tip", None, (0, 0, 0), "")], root_translation=False),  # 0 DOFs
        lecture_arm(),
        humanoid(),
        leg,
        KinematicChain([Joint("ball", None, (0, 0, 0), "zyx")], root_translation=False),
        KinematicChain([Joint("root", None, (0, 0, 0), "zy"), Joint("end", "root", (0, 1, 0), "")]),
    ]
    while len(chains) < n:
        chains.append(_random_chain(rng, int(rng.integers(1, 25)), bool(rng.integers(0, 2))))
    names = [
        "a single end site, root fixed",
        "rl.lecture_arm()",
        "rl.humanoid()",
        "a hip (xzy) and a knee (x), root fixed",
        "a single 3-DOF ball joint, root fixed",
        "a 2-DOF root (translating) and an end site",
    ]
    return [(names[k] if k < len(names) else _describe_chain(k + 1, c), c) for k, c in enumerate(chains)]


def solution_count_rotational_dofs(chain):
    """The sum of each joint's number of rotational DOFs (an end site has 0)."""
    return sum(joint.n_dofs for joint in chain.joints)


_CHAIN_SHORTCUTS = (
    r"n_dofs|n_total_dofs|dof_names|dof_slice|dof_ranges|zero_angles|_starts|_dof_axis|_slots|_lo|_hi"
)


def _code_only(src):
    """The source without comments and strings (so a comment that names a shortcut is not one)."""
    try:
        toks = [
            t
            for t in tokenize.generate_tokens(io.StringIO(src).readline)
            if t.type not in (tokenize.COMMENT, tokenize.STRING)
        ]
        return tokenize.untokenize((t.type, t.string) for t in toks)
    except (tokenize.TokenError, IndentationError, SyntaxError):
        return src


def _shortcut_in(fn):
    src = _code_only(function_source(fn))
    try:
        params = list(inspect.signature(fn).parameters)
    except (TypeError, ValueError):
        params = []
    chain = re.escape(params[0]) if params else "chain"
    m = re.search(rf"\b{chain}\s*\.\s*({_CHAIN_SHORTCUTS})\b", src) or re.search(
        r"\.\s*(n_total_dofs)\b", src
    )
    if m is None:
        m = re.search(rf"getattr\(\s*{chain}\s*,", function_source(fn))
        return "getattr(chain, ...)" if m else None
    return f"chain.{m.group(1)}"


def check_count_rotational_dofs(fn) -> Feedback:
    """Lab: ``fn(chain)`` returns the number of rotational DOFs, from ``chain.joints`` only."""
    what = "count_rotational_dofs"
    if not_answered(fn):
        return ask_for(f"your function {what}")
    if not callable(fn):
        return Feedback(
            False, f"expected a function (pass {what} itself, without calling it), got {type(fn).__name__}."
        )
    shortcut = _shortcut_in(fn)
    if shortcut:
        return Feedback(
            False,
            f"{shortcut} is rotlib's own count (or holds it): the point is to compute it. Use only "
            f"chain.joints, and for each joint its n_dofs (or its dofs string).",
        )
    chains = dict(lab_chains())

    def on(f):
        return lambda name: f(chains[name])

    wrong_impls = [
        (
            on(lambda c: len(c.joints)),
            "it returned the number of joints. A joint has 0 to 3 DOFs (an end site 0, a "
            "hinge 1, a ball joint 3): add up each joint's count instead.",
        ),
        (
            on(lambda c: sum(1 for j in c.joints if j.n_dofs)),
            "it counts the joints that move, one each: a 2- or 3-DOF joint counts 2 or 3.",
        ),
        (
            on(lambda c: 3 * len(c.joints)),
            "it counts 3 for every joint, as if all were ball joints; a knee has 1 and an end site 0.",
        ),
        (
            on(lambda c: solution_count_rotational_dofs(c) + c.n_translational_dofs),
            "that includes the root's 3 translational DOFs (this chain's root translates): "
            "count only the rotations.",
        ),
        (
            on(lambda c: sum(j.n_dofs for j in c.joints[1:])),
            "it leaves out the root joint: its rotations (the whole figure turning) are rotational DOFs too.",
        ),
        (
            on(lambda c: sum(j.n_dofs for j in c.joints[:-1])),
            "it leaves out the last joint (an off-by-one in a range?).",
        ),
        (
            on(lambda c: len(set("".join(j.dofs for j in c.joints)))),
            "it counts the distinct axis letters. Every joint turns about its own axes: two joints rotating "
            "about their own x are two DOFs.",
        ),
    ]
    return check_function(
        on(fn),
        on(solution_count_rotational_dofs),
        [(name,) for name in chains],
        f"your {what}",
        wrong_impls=wrong_impls,
        key=what,
        hint=[
            "each joint has .n_dofs (or .dofs, a string of axis letters); the chain has .joints.",
            "a for loop over chain.joints, adding up one number per joint.",
        ],
    )
