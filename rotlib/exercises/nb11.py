"""Exercises for notebook 11, motion capture (a real BVH clip, ``notebooks/data/test_mocapbank.bvh``).

- :func:`check_channels_to_quat`: the LAB, one joint's channels and one frame's numbers (degrees) to its
  local quaternion, checked on frames of the real clip and on other channel orders.
- :func:`check_knee_lock_in_xzy`: the RightKnee re-expressed in another channel order, its closest approach
  to gimbal lock (degrees): a step the notebook does not show.
- :func:`check_flip_meaning`: what a quaternion sign flip between two frames means for the pose.
- :func:`check_resample_method`: which resampling method passes through every frame with a continuous
  angular velocity.
- :func:`check_right_shoulder_cone`: the cone fitted to the *right* shoulder (the notebook fits the left).
- :func:`check_numbers_per_frame`: storage of this clip as quaternions.

No checker prints the expected answer; ``solution("name")`` shows it on request. The clip is read once,
lazily, from the notebook folder (or given with :func:`use_clip`).
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np

from ..axis_angle import axis_angle_to_quat
from ..bvh import fit_cone_twist, read_bvh
from ..euler import GimbalLockWarning, euler_to_quat, quat_to_euler
from ..quaternion import quat_multiply
from ._core import Feedback, Mistake, check_choice, exercise, lab, predict, sized, solutions

__all__ = [
    "CLIP_PATH",
    "use_clip",
    "clip",
    "check_channels_to_quat",
    "solution_channels_to_quat",
    "channels_to_quat_inputs",
    "check_knee_lock_in_xzy",
    "solution_knee_lock_in_xzy",
    "check_flip_meaning",
    "solution_flip_meaning",
    "check_resample_method",
    "solution_resample_method",
    "check_right_shoulder_cone",
    "solution_right_shoulder_cone",
    "check_numbers_per_frame",
    "solution_numbers_per_frame",
    "solution",
    "predict",
]

#: The clip, as the notebook reads it (relative to the notebook's folder), and as the tests find it.
CLIP_PATH = "data/test_mocapbank.bvh"
_REPO_CLIP = Path(__file__).resolve().parents[2] / "notebooks" / CLIP_PATH
_CLIP = {}


def use_clip(motion):
    """Tell the checkers which Motion the notebook loaded (so they need not read it again)."""
    _CLIP["motion"] = motion
    return motion


def clip():
    """The real clip: the one given to :func:`use_clip`, else read from the notebook folder."""
    if "motion" not in _CLIP:
        path = Path(CLIP_PATH)
        _CLIP["motion"] = read_bvh(path if path.is_file() else _REPO_CLIP)
    return _CLIP["motion"]


solution = solutions(globals())


# --- the lab: channels to a quaternion -----------------------------------------------------------

_E = {"X": np.array([1.0, 0, 0]), "Y": np.array([0, 1.0, 0]), "Z": np.array([0, 0, 1.0])}


def solution_channels_to_quat(channels, values):
    """One joint, one frame: the rotation channels in the order listed, about moving axes (q = q1 q2 q3)."""
    q = np.array([1.0, 0.0, 0.0, 0.0])
    for name, value in zip(channels, values):
        if name.endswith("rotation"):  # position channels move the joint, they do not turn it
            axis = _E[name[0]]
            q = quat_multiply(
                q, axis_angle_to_quat(axis, np.radians(value))
            )  # moving axes: multiply on the right
    return q


def _fixed_axes(channels, values):
    q = np.array([1.0, 0.0, 0.0, 0.0])
    for name, value in zip(channels, values):
        if name.endswith("rotation"):
            q = quat_multiply(axis_angle_to_quat(_E[name[0]], np.radians(value)), q)
    return q


def _degrees_as_radians(channels, values):
    q = np.array([1.0, 0.0, 0.0, 0.0])
    for name, value in zip(channels, values):
        if name.endswith("rotation"):
            q = quat_multiply(q, axis_angle_to_quat(_E[name[0]], value))
    return q


def _first_three(channels, values):
    """Reads the first three numbers as the angles, whatever the channels say."""
    rot = [c for c in channels if c.endswith("rotation")]
    return solution_channels_to_quat(rot, list(values)[: len(rot)])


def _always_zxy(channels, values):
    ang = [v for c, v in zip(channels, values) if c.endswith("rotation")]
    if len(ang) != 3:
        return np.full(4, np.nan)
    return euler_to_quat(np.radians(ang), "ZXY")


def _full_angle(channels, values):
    q = np.array([1.0, 0.0, 0.0, 0.0])
    for name, value in zip(channels, values):
        if name.endswith("rotation"):
            t = np.radians(value)
            q = quat_multiply(q, np.r_[np.cos(t), np.sin(t) * _E[name[0]]])
    return q


def channels_to_quat_inputs(n=36, seed=11):
    """The lab's inputs: frames of the real clip (6- and 3-channel joints, the frames near gimbal lock and at
    the file's ±180° wraps), then other channel orders and joints with fewer rotation channels."""
    m = clip()
    rng = np.random.default_rng(seed)
    out = []
    picks = [
        (0, 0),
        (0, 200),
        (m.index("LeftKnee"), 343),
        (m.index("LeftHip"), 124),
        (m.index("LeftShoulder"), 135),
    ]
    jumps = np.flatnonzero(np.abs(np.diff(m.euler_angles("LeftHip", degrees=True), axis=0)).max(axis=1) > 180)
    picks += [(m.index("LeftHip"), int(f)) for f in jumps[:2]]
    while len(picks) < 20:
        picks.append((int(rng.integers(0, 19)), int(rng.integers(0, m.n_frames))))
    for j, f in picks:
        ch = m.channels[j]
        angles = iter(m.euler_angles(j, degrees=True)[f].tolist())  # the file's numbers, degrees
        out.append(
            (
                list(ch),
                [
                    float(m.local_translations[f, j, "XYZ".index(c[0])])
                    if c.endswith("position")
                    else next(angles)
                    for c in ch
                ],
            )
        )
    orders = [
        ("Xrotation", "Yrotation", "Zrotation"),
        ("Yrotation", "Xrotation", "Zrotation"),
        ("Zrotation", "Yrotation", "Xrotation"),
        ("Xrotation", "Zrotation", "Yrotation"),
        ("Zrotation", "Xrotation"),
        ("Yrotation",),
        ("Xposition", "Yposition", "Zposition", "Yrotation", "Zrotation", "Xrotation"),
        ("Zrotation", "Xposition", "Xrotation", "Yposition", "Yrotation", "Zposition"),
    ]
    while len(out) < n:
        ch = orders[(len(out) - 20) % len(orders)]
        out.append((list(ch), rng.uniform(-180, 180, len(ch)).round(4).tolist()))
    return out


@lab(
    "channels_to_quat",
    solution_channels_to_quat,
    channels_to_quat_inputs,
    hints=[
        "Start from q = [1, 0, 0, 0]; for each rotation channel in order, multiply "
        "by the turn about its axis.",
        "q = q ⊗ axis_angle_to_quat(axis, np.radians(value)) for each rotation "
        "channel; skip position channels.",
    ],
    forbidden=[
        (
            r"euler_to_(quat|matrix)",
            "write the step yourself: no rl.euler_to_quat / euler_to_matrix "
            "(rl.axis_angle_to_quat and rl.quat_multiply are fine).",
        ),
        (
            r"read_bvh|channels_to_quaternions|from_euler|local_quaternions",
            "write the step yourself from the channel names and values, without a BVH reader.",
        ),
    ],
    up_to_sign=True,
    mistakes=[
        (
            _fixed_axes,
            "that composes the rotations about the fixed (parent's) axes, q3 q2 q1. BVH turns about "
            "the moving axes in the order listed: R = R_c1 R_c2 R_c3, so each new turn multiplies on "
            "the right.",
        ),
        (
            _degrees_as_radians,
            "the file's angles are degrees; axis_angle_to_quat wants radians (np.radians).",
        ),
        (
            _first_three,
            "that reads the first numbers of the frame as the angles, but a 6-channel joint lists its "
            "positions first: pair each value with its own channel name.",
        ),
        (
            _always_zxy,
            "that assumes every joint is Zrotation Xrotation Yrotation, as in this clip; read the order "
            "from the channel names.",
        ),
        (_full_angle, "a turn by θ is [cos(θ/2), sin(θ/2) axis]: the half angle."),
    ],
)
def check_channels_to_quat(fn) -> Feedback:
    """The lab: ``fn(channels, values)`` -> the joint's local quaternion [w, x, y, z] for one frame."""


# --- the knee in another channel order -------------------------------------------------------------


def solution_knee_lock_in_xzy():
    m = clip()
    q = m.local_quaternions[:, m.index("RightKnee")]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", GimbalLockWarning)
        b = quat_to_euler(q, "XZY")[:, 1]  # the middle angle of the new order (about z)
    return float(np.degrees(np.min(np.pi / 2 - np.abs(b))))


def _lock_min(joint, seq, m):
    q = m.local_quaternions[:, m.index(joint)]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", GimbalLockWarning)
        b = quat_to_euler(q, seq)[:, 1]
    return float(np.degrees(np.min(np.pi / 2 - np.abs(b))))


def _knee_mistakes():
    m, e = clip(), solution_knee_lock_in_xzy()
    return [
        Mistake(
            np.radians(e),
            "that looks like radians; the question asks for degrees (np.degrees).",
            (),
            atol=1e-3,
        ),
        Mistake(
            _lock_min("RightKnee", "ZXY", m),
            "that is the distance in the file's own order, ZXY. Re-express the "
            "knee's rotations (its local quaternions) in XZY first.",
            [
                "rl.quat_to_euler(q, 'XZY') gives the new angles.",
                "The middle angle is column 1; lock is at ±90°.",
            ],
        ),
        Mistake(
            _lock_min("LeftKnee", "XZY", m), "that is the left knee; the question is about the RightKnee.", ()
        ),
        Mistake(
            _lock_min("RightKnee", "xzy", m),
            "lowercase 'xzy' is fixed axes; BVH channels turn about moving axes: 'XZY'.",
            (),
        ),
        Mistake(90.0 - e, "that is the largest |middle angle|; the distance to lock is 90° minus it.", ()),
    ]


@exercise(
    "the RightKnee's smallest distance to gimbal lock in XZY, in degrees",
    solution_knee_lock_in_xzy,
    "with the hinge's axis (x) first, the knee's big bend is the first angle and the middle angle stays "
    "small: the same rotations, far from lock. Gimbal lock belongs to the order chosen, not to the motion.",
    mistakes=_knee_mistakes,
    atol=0.05,
    fallback=sized,
    hints=[
        "Take m.local_quaternions[:, m.index('RightKnee')] and convert them with rl.quat_to_euler(q, 'XZY').",
        "The distance is 90° - |middle angle|, smallest over all frames.",
    ],
)
def check_knee_lock_in_xzy(answer) -> Feedback:
    """The RightKnee's rotations written as XZY Euler angles:
    their closest approach to gimbal lock, in degrees."""


# --- a sign flip ------------------------------------------------------------------------------------

_FLIP_OPTIONS = ["the pose jumps", "the quaternion jumps, the pose does not", "the file is corrupt"]


def solution_flip_meaning():
    return "the quaternion jumps, the pose does not"


def check_flip_meaning(answer) -> Feedback:
    """Between two frames q jumps to (nearly) -q. What does that say about the pose?"""
    return check_choice(
        answer,
        solution_flip_meaning(),
        f"what a sign flip means (one of {_FLIP_OPTIONS})",
        "q and -q are the same rotation (the double cover): the joint barely moves, only the numbers jump. "
        "An interpolator that does not check q0·q1 < 0 then turns the long way round.",
        wrong_explanations={
            "the pose jumps": (
                "compare the rotations, not the numbers: the angle between q and -q as "
                "rotations is 2 acos|q·(-q)| = 0."
            ),
            "the file is corrupt": (
                "the file stores Euler angles, and the angles there are fine "
                "(the wrap from +180° to -180° is the same angle). The flip comes from the conversion."
            ),
        },
        hint="what rotation does -q describe?",
        options=_FLIP_OPTIONS,
        key="nb11-flip",
    )


# --- which resampling method -------------------------------------------------------------------------

_METHODS = ["euler lerp", "nlerp", "slerp", "squad"]


def solution_resample_method():
    return "squad"


def check_resample_method(answer) -> Feedback:
    """Which method passes through every frame AND keeps the angular velocity continuous at the frames?"""
    kink = (
        "it passes through every frame, but it goes from frame to frame on its own, so the angular velocity "
        "changes abruptly at each frame (a kink)."
    )
    return check_choice(
        answer,
        solution_resample_method(),
        f"the method (one of {_METHODS})",
        "squad's control points make the spline's angular velocity continuous at every keyframe (C¹), and it "
        "still passes through each frame.",
        wrong_explanations={
            "slerp": kink + " Constant speed between frames is not smoothness across them.",
            "nlerp": kink + " Its speed is not even constant between frames.",
            "euler lerp": kink + " And where the file wraps by 360° it turns the long way.",
        },
        hint="which of them looks at more than two neighbouring frames?",
        options=_METHODS,
        key="nb11-resample",
    )


# --- the right shoulder's cone -----------------------------------------------------------------------


def solution_right_shoulder_cone():
    lim = fit_cone_twist(clip(), "RightShoulder")  # bone axis: toward the RightElbow
    return float(np.degrees(lim.max_swing))


def _largest_rotation_deg(m, joint):
    q = m.local_quaternions[:, m.index(joint)]
    return float(np.degrees(np.max(2 * np.arccos(np.clip(np.abs(q[:, 0]), 0, 1)))))


def _cone_mistakes():
    m, e = clip(), solution_right_shoulder_cone()
    return [
        Mistake(np.radians(e), "that looks like radians; answer in degrees.", (), atol=1e-3),
        Mistake(
            np.degrees(fit_cone_twist(m, "LeftShoulder").max_swing),
            "that is the left shoulder's cone, the one fitted above; fit the RightShoulder.",
            (),
        ),
        Mistake(
            _largest_rotation_deg(m, "RightShoulder"),
            "that is the largest rotation angle of the joint, swing and twist together; the cone limits the "
            "swing of the bone alone (rl.cone_angle about the bone axis).",
            (),
        ),
    ]


@exercise(
    "the right shoulder's cone half-angle in degrees",
    solution_right_shoulder_cone,
    "the cone holds every frame of the right shoulder, and no smaller one does.",
    mistakes=_cone_mistakes,
    atol=0.05,
    fallback=sized,
    hints=[
        "bvh.fit_cone_twist(motion, 'RightShoulder') fits it; .max_swing is in radians.",
        "The bone axis is the direction to the RightElbow (bvh.bone_axis).",
    ],
)
def check_right_shoulder_cone(answer) -> Feedback:
    """The half-angle (degrees) of the tightest cone about its bone
    that holds the RightShoulder in every frame."""


# --- storage ----------------------------------------------------------------------------------------------


def solution_numbers_per_frame():
    m = clip()
    rotating = sum(1 for ch in m.channels if any(c.endswith("rotation") for c in ch))  # 19 joints
    return 4 * rotating + 3  # + the root position


def _storage_mistakes():
    m, e = clip(), solution_numbers_per_frame()
    end_sites = "End Sites do not rotate: they have no channels, so they store nothing."
    return [
        Mistake(e - 3, "the root also moves: its position channels are stored too.", ()),
        Mistake(
            sum(len(c) for c in m.channels),
            "that is the file's count, with 3 Euler angles per joint; a quaternion takes 4.",
            (),
        ),
        Mistake(4 * m.n_joints + 3, end_sites, ()),
        Mistake(4 * m.n_joints, end_sites, ()),
    ]


@exercise(
    "the count of numbers per frame",
    solution_numbers_per_frame,
    "4 per rotating joint and 3 for the root's position: a third more than the file's Euler channels, for no "
    "singularities and no wraps.",
    mistakes=_storage_mistakes,
    fallback=sized,
    hints="count the joints that have rotation channels (not the End Sites), 4 numbers each, then the root.",
)
def check_numbers_per_frame(answer) -> Feedback:
    """How many numbers per frame store this clip as unit quaternions
    (one per rotating joint) plus the root position?"""
