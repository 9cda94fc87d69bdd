"""rotlib.bvh: BVH in and out, posed through KinematicChain, and the motion tools.

The independent reference is tests/bvh_reference.py (str.split, numpy and
scipy.spatial.transform, a loop over the joints), checked on the real clip
(ZXY everywhere) and on generated clips with other channel orders, 6-channel
non-root joints, 2-channel joints, tabs, CRLF and odd names.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import rotlib as rl
from bvh_reference import read_reference, world_poses_reference, world_positions_reference
from helpers import assert_quat_close
from rotlib import bvh

CLIP = Path(__file__).resolve().parent.parent / "notebooks" / "data" / "test_mocapbank.bvh"


@pytest.fixture(scope="module")
def clip():
    return rl.read_bvh(CLIP)


@pytest.fixture(scope="module")
def clip_text():
    return CLIP.read_text(encoding="utf-8")


# A second clip, generated: other channel orders per joint, a non-root joint with 6 channels,
# a joint with 2 rotation channels, tabs, CRLF and names with spaces and colons.
ODD = [
    # name, parent, channels
    ("mixamo:Hips", -1, "Xposition Yposition Zposition Yrotation Xrotation Zrotation"),
    ("Spine 1", 0, "Zrotation Yrotation Xrotation"),
    ("neck.ü", 1, "Xrotation Yrotation Zrotation"),
    ("Left Arm", 1, "Xposition Yposition Zposition Xrotation Zrotation Yrotation"),
    ("left-fore/arm", 3, "Zrotation Xrotation"),
    ("RightUpLeg", 0, "Yrotation Zrotation Xrotation"),
    ("RightLeg", 5, "Zrotation Xrotation Yrotation"),
]


def make_clip(joints=ODD, n_frames=40, seed=3, eol="\r\n", indent="\t", amplitude=150.0, end_sites=True):
    """BVH text for ``joints`` (name, parent, channels) in depth-first order with smooth random motion."""
    rng = np.random.default_rng(seed)
    kids = {i: [k for k, (_, p, _) in enumerate(joints) if p == i] for i in range(len(joints))}
    lines = ["HIERARCHY"]

    def emit(j, depth):
        pad = indent * depth
        name, _, ch = joints[j]
        off = rng.normal(0, 6, 3) if j else np.zeros(3)
        lines.extend(
            [
                f"{pad}{'ROOT' if j == 0 else 'JOINT'} {name}",
                f"{pad}{{",
                f"{pad}{indent}OFFSET\t{off[0]:.5f} {off[1]:.5f}\t{off[2]:.5f}",
                f"{pad}{indent}CHANNELS {len(ch.split())} {ch}",
            ]
        )
        for k in kids[j]:
            emit(k, depth + 1)
        if not kids[j] and end_sites:
            lines.extend(
                [
                    f"{pad}{indent}End Site",
                    f"{pad}{indent}{{",
                    f"{pad}{indent * 2}OFFSET 0.0 3.5 1.0",
                    f"{pad}{indent}}}",
                ]
            )
        lines.append(f"{pad}}}")

    emit(0, 0)
    n_ch = sum(len(ch.split()) for _, _, ch in joints)
    t = np.arange(n_frames)[:, None]
    values = amplitude * np.sin(rng.uniform(0.05, 0.4, n_ch) * t + rng.uniform(0, 6.3, n_ch))
    lines += ["MOTION", f"Frames:\t{n_frames}", "Frame Time: 0.0416667"]
    lines += ["\t".join(f"{v:.6f}" for v in row) for row in values]
    return eol.join(lines) + eol


def _rel(a, b):
    return float(np.abs(np.asarray(a) - np.asarray(b)).max() / max(np.abs(b).max(), 1.0))


# ========================================================================== reading: the contract


def test_clip_has_the_documented_skeleton_and_members(clip):
    assert clip.n_frames == 455 and clip.frame_time == pytest.approx(1 / 30, rel=1e-4)
    assert clip.joint_names[:3] == ("Hips", "Chest", "Chest2")
    assert len(clip.joint_names) == 19 + 5 and clip.joint_names[-5:] == (
        "LeftWrist_end",
        "RightWrist_end",
        "Head_end",
        "LeftAnkle_end",
        "RightAnkle_end",
    )
    assert clip.parents[0] == -1 and clip.joint_names[clip.parents[clip.index("Head_end")]] == "Head"
    assert clip.offsets.shape == (24, 3)
    assert clip.channels[0] == ("Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation", "Yrotation")
    assert all(c == ("Zrotation", "Xrotation", "Yrotation") for c in clip.channels[1:19])
    assert clip.channels[19:] == ((),) * 5
    assert clip.local_quaternions.shape == (455, 24, 4)
    assert clip.local_translations.shape == (455, 24, 3)
    assert clip.world_positions().shape == (455, 24, 3)
    assert clip.world_quaternions().shape == (455, 24, 4)
    assert clip.euler_angles("LeftKnee").shape == (455, 3)
    assert clip.rotation_order("Hips") == "ZXY"


def test_euler_angles_are_the_files_numbers_in_channel_order(clip, clip_text):
    first = [float(x) for x in clip_text.split("Frame Time:")[1].splitlines()[1].split()]
    np.testing.assert_allclose(clip.euler_angles("Hips", degrees=True)[0], first[3:6])
    np.testing.assert_allclose(clip.euler_angles("Chest")[0], np.radians(first[6:9]))


def test_rotation_channels_compose_in_listed_order_about_moving_axes(clip):
    """``Zrotation Xrotation Yrotation`` is rotlib's "ZXY": R = R_z(a) R_x(b) R_y(c)."""
    a = clip.euler_angles("LeftShoulder")
    j = clip.index("LeftShoulder")
    R = rl.rot_z(a[:, 0]) @ rl.rot_x(a[:, 1]) @ rl.rot_y(a[:, 2])
    np.testing.assert_allclose(rl.quat_to_matrix(clip.local_quaternions[:, j]), R, atol=1e-12)
    np.testing.assert_allclose(R, rl.euler_to_matrix(a, "ZXY"), atol=1e-12)


def test_position_channels_replace_the_offset_they_do_not_add_to_it():
    text = """HIERARCHY
ROOT root
{
  OFFSET 10 20 30
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT arm
  {
    OFFSET 100 200 300
    CHANNELS 4 Yposition Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 1 0
    }
  }
}
MOTION
Frames: 1
Frame Time: 0.1
1 2 3 0 0 0 5 0 0 0
"""
    m = rl.read_bvh(text)
    P = m.world_positions()[0]
    np.testing.assert_allclose(P[0], [1, 2, 3])  # not (11, 22, 33)
    np.testing.assert_allclose(P[1], [1 + 100, 2 + 5, 3 + 300])  # Yposition replaces only the y of the offset
    np.testing.assert_allclose(m.local_translations[0, :2], [[1, 2, 3], [100, 5, 300]])


def test_read_accepts_a_path_a_pathlike_and_the_text(clip, clip_text):
    for src in (str(CLIP), CLIP, clip_text, clip_text.replace("\r\n", "\n")):
        m = rl.read_bvh(src)
        np.testing.assert_array_equal(m.world_positions(), clip.world_positions())


def test_text_with_tabs_crlf_odd_names_and_mixed_3_and_6_channel_joints_is_read_as_written():
    text = make_clip()
    m = rl.read_bvh(text)
    assert m.joint_names[:7] == tuple(n for n, _, _ in ODD)
    assert m.joint_names[7:] == ("neck.ü_end", "left-fore/arm_end", "RightLeg_end")
    assert [len(c) for c in m.channels[:7]] == [6, 3, 3, 6, 2, 3, 3]
    assert m.rotation_order("left-fore/arm") == "ZX" and m.rotation_order("RightLeg") == "ZXY"
    assert m.euler_angles("left-fore/arm").shape == (40, 2)


# ========================================================================== the independent reference


@pytest.mark.parametrize(
    "which",
    [
        "real clip (ZXY)",
        "generated (YXZ, ZYX, XYZ, XZY, ZX, YZX, ZXY, 6-channel joint)",
        "generated, LF and spaces, no end sites",
    ],
)
def test_world_positions_and_rotations_agree_with_a_scipy_reference(which, clip_text):
    if which.startswith("real"):
        text = clip_text
    elif "LF" in which:
        text = make_clip(seed=11, eol="\n", indent="   ", end_sites=False)
    else:
        text = make_clip(seed=5)
    m = rl.read_bvh(text)
    joints, frame_time, values = read_reference(text)
    P, world = world_poses_reference(joints, values)
    assert [j["name"] for j in joints] == list(m.joint_names)
    assert m.frame_time == frame_time
    assert _rel(m.world_positions(), P) < 1e-12
    W = m.world_quaternions()
    for j, r in enumerate(world):
        assert_quat_close(W[:, j], np.roll(r.as_quat(), 1, axis=-1), atol=1e-9)


# ========================================================================== one forward kinematics: the chain


def test_motion_poses_rotlibs_kinematic_chain_and_world_positions_come_from_it(clip):
    chain = clip.to_chain()
    assert isinstance(chain, rl.KinematicChain) and chain.joint_names == clip.joint_names
    assert chain.n_dofs == 3 * 19 and chain.joints[1].dofs == "zxy"
    W = chain.forward_kinematics(None, clip.chain_angles(), offsets=clip.local_translations)
    np.testing.assert_array_equal(W, clip.forward_kinematics())
    np.testing.assert_array_equal(W[..., :3, 3], clip.world_positions())


def test_a_motion_built_from_quaternions_poses_the_same_chain_the_same_way(clip):
    rebuilt = rl.Motion(
        clip.joint_names,
        clip.parents,
        clip.offsets,
        clip.channels,
        clip.frame_time,
        clip.local_quaternions,
        clip.local_translations,
    )
    assert _rel(rebuilt.world_positions(), clip.world_positions()) < 1e-12


def test_chain_forward_kinematics_without_the_new_keywords_is_unchanged():
    arm = rl.lecture_arm()
    a = np.random.default_rng(1).uniform(-1, 1, (5, arm.n_dofs))
    W = arm.forward_kinematics([1, 2, 3], a)
    same = arm.forward_kinematics([1, 2, 3], None, rotations=arm.local_rotations(a))
    np.testing.assert_allclose(same, W, atol=1e-14)
    offs = np.broadcast_to(np.array([j.offset for j in arm.joints]), (5, arm.n_joints, 3))
    np.testing.assert_allclose(arm.forward_kinematics([1, 2, 3], a, offsets=offs), W, atol=1e-14)
    with pytest.raises(ValueError, match="angles=None"):
        arm.forward_kinematics(None, a, rotations=arm.local_rotations(a))
    with pytest.raises(ValueError, match="offsets with shape"):
        arm.forward_kinematics(None, a, offsets=np.zeros((5, 2, 3)))


# ========================================================================== writing


@pytest.mark.parametrize("order", [None, "XYZ", "yxz", {"LeftKnee": "YZX"}])
def test_write_then_read_gives_the_same_poses_to_1e_6_relative(clip, tmp_path, order):
    path = tmp_path / "out.bvh"
    rl.write_bvh(clip, path, order=order)
    back = rl.read_bvh(path)
    assert back.joint_names == clip.joint_names and back.n_frames == clip.n_frames
    assert back.frame_time == pytest.approx(clip.frame_time, rel=1e-9)
    assert _rel(back.world_positions(), clip.world_positions()) < 1e-6
    assert_quat_close(back.local_quaternions, clip.local_quaternions, atol=1e-6)
    if order == "XYZ" or order == "yxz":  # fixed-axes "yxz" is moving-axes "ZXY" reversed ... = "ZXY"
        want = "XYZ" if order == "XYZ" else "ZXY"
        assert all(back.rotation_order(j) == want for j in range(19))
    if isinstance(order, dict):
        assert back.rotation_order("LeftKnee") == "YZX" and back.rotation_order("RightKnee") == "ZXY"


def test_write_then_read_round_trips_the_generated_clip_with_its_channel_orders(tmp_path):
    m = rl.read_bvh(make_clip(seed=8))
    rl.write_bvh(m, tmp_path / "odd.bvh")
    back = rl.read_bvh(tmp_path / "odd.bvh")
    assert back.channels == m.channels and back.joint_names == m.joint_names
    assert _rel(back.world_positions(), m.world_positions()) < 1e-6


def test_written_euler_angles_are_continuous_even_where_the_file_jumps_by_360_degrees(clip, tmp_path):
    jumps = np.abs(np.diff(clip.euler_angles("LeftHip", degrees=True), axis=0)).max()
    assert jumps > 180  # the capture file itself wraps
    rl.write_bvh(clip, tmp_path / "c.bvh")
    back = rl.read_bvh(tmp_path / "c.bvh")
    for j in range(19):
        step = np.abs(np.diff(back.euler_angles(j, degrees=True), axis=0)).max()
        assert step < 90, f"{back.joint_names[j]}: a jump of {step:.1f} deg between frames"


def test_a_joint_spinning_through_many_turns_is_written_without_jumps(tmp_path):
    F = 200
    ang = np.linspace(0, 6 * np.pi, F)  # three full turns about z, with a tilt
    q = np.zeros((F, 2, 4))
    q[:, 0] = rl.euler_to_quat(np.stack([ang, 0.3 + 0 * ang, 0.5 * np.sin(ang)], -1), "ZXY")
    q[:, 1] = [1, 0, 0, 0]
    m = rl.Motion(
        ["r", "r_end"],
        [-1, 0],
        [[0, 0, 0], [0, 1, 0]],
        [("Zrotation", "Xrotation", "Yrotation"), ()],
        0.01,
        q,
    )
    rl.write_bvh(m, tmp_path / "spin.bvh")
    back = rl.read_bvh(tmp_path / "spin.bvh")
    e = back.euler_angles("r")
    assert np.abs(np.diff(e, axis=0)).max() < 0.2
    assert e[-1, 0] - e[0, 0] == pytest.approx(6 * np.pi, abs=1e-6)
    assert_quat_close(back.local_quaternions, m.local_quaternions, atol=1e-8)


def test_written_file_adds_the_channels_a_new_motion_needs(tmp_path):
    """A joint moved off its offset gains position channels; a 1-axis joint turned about others gains axes."""
    q = np.zeros((3, 3, 4))
    q[..., 0] = 1
    q[:, 1] = rl.axis_angle_to_quat([1, 1, 0], np.array([0.1, 0.2, 0.3]))
    t = np.zeros((3, 3, 3))
    t[:, 1] = [[0, 1, 0], [0, 1.5, 0], [0.2, 1, 0]]
    t[:, 2] = [0, 1, 0]
    m = rl.Motion(
        ["a", "b", "b_end"],
        [-1, 0, 1],
        [[0, 0, 0], [0, 1, 0], [0, 1, 0]],
        [("Zrotation",), ("Zrotation",), ()],
        0.1,
        q,
        t,
    )
    rl.write_bvh(m, tmp_path / "new.bvh")
    back = rl.read_bvh(tmp_path / "new.bvh")
    assert back.channels[1] == ("Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation", "Yrotation")
    assert back.channels[0] == ("Zrotation",)
    assert _rel(back.world_positions(), m.world_positions()) < 1e-9


# ========================================================================== bad files

GOOD = make_clip(n_frames=3, seed=1, eol="\n", indent="  ")


def _lines():
    return GOOD.split("\n")


def _line_of(prefix):
    return next(i for i, line in enumerate(_lines()) if line.strip().startswith(prefix)) + 1


def _replace(lineno, new):
    lines = _lines()
    lines[lineno - 1] = new
    return "\n".join(lines)


def _motion_start():
    return _line_of("Frame Time") + 1


BAD = {
    "truncated motion data": (
        lambda: (
            "\n".join(_lines()[: _motion_start() + 1])
            + "\n"
            + " ".join(_lines()[_motion_start() + 1].split()[:10])
            + "\n"
        ),
        lambda: _motion_start() + 2,
        "truncated",
    ),
    "truncated: fewer frame lines than Frames": (
        lambda: "\n".join(_lines()[: _motion_start() + 1]) + "\n",
        lambda: _motion_start() + 1,
        "truncated",
    ),
    "frame count larger than the data": (
        lambda: GOOD + GOOD.strip().split("\n")[-1] + "\n",
        lambda: _motion_start() + 3,
        "Frames: 3",
    ),
    "a frame line with a value too many": (
        lambda: _replace(_motion_start(), _lines()[_motion_start() - 1] + " 1.0"),
        lambda: _motion_start(),
        "expected 26",
    ),
    "unknown channel": (
        lambda: _replace(
            _line_of("CHANNELS 3 Zrotation Yrotation"), "    CHANNELS 3 Zrotation Yrot Xrotation"
        ),
        lambda: _line_of("CHANNELS 3 Zrotation Yrotation"),
        "unknown channel 'Yrot'",
    ),
    "unbalanced braces: one '}' missing": (
        lambda: "\n".join(line for i, line in enumerate(_lines(), 1) if i != _line_of("MOTION") - 1),
        lambda: _line_of("MOTION") - 1,
        "unbalanced braces",
    ),
    "unbalanced braces: one '}' too many": (
        lambda: _replace(_line_of("MOTION"), "}\nMOTION"),
        lambda: _line_of("MOTION"),
        "unbalanced braces",
    ),
    "non-numeric motion value": (
        lambda: _replace(
            _motion_start() + 1,
            _lines()[_motion_start()].replace(" ", " abc ", 1)
            if " " in _lines()[_motion_start()]
            else _lines()[_motion_start()].replace("\t", "\tabc\t", 1),
        ),
        lambda: _motion_start() + 1,
        "'abc'",
    ),
    "non-numeric offset": (
        lambda: _replace(_line_of("OFFSET"), "  OFFSET 0 zero 0"),
        lambda: _line_of("OFFSET"),
        "'zero'",
    ),
    "nan in the motion": (
        lambda: _replace(
            _motion_start(),
            "nan" + _lines()[_motion_start() - 1][len(_lines()[_motion_start() - 1].split()[0]) :],
        ),
        lambda: _motion_start(),
        "finite",
    ),
    "non-numeric frame count": (
        lambda: _replace(_line_of("Frames"), "Frames: many"),
        lambda: _line_of("Frames"),
        "whole number",
    ),
    "empty file": (lambda: "", lambda: 1, "empty"),
    "blank file": (lambda: "\n\n  \r\n", lambda: 1, "empty"),
    "not a BVH file": (lambda: "hello\nworld\n", lambda: 1, "HIERARCHY"),
}


@pytest.mark.parametrize("case", list(BAD))
def test_bad_file_raises_a_value_error_naming_the_line_and_what_was_expected(case, tmp_path):
    make_text, line, words = BAD[case]
    text = make_text()
    with pytest.raises(ValueError) as info:
        rl.read_bvh(text)
    msg = str(info.value)
    assert f"line {line()}:" in msg, msg
    assert words in msg, msg
    assert "expected" in msg, msg
    path = tmp_path / "bad.bvh"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(ValueError, match=rf"bad\.bvh: line {line()}:"):  # from a path: the file is named too
        rl.read_bvh(path)


def test_the_good_file_of_the_bad_file_tests_is_good():
    assert rl.read_bvh(GOOD).n_frames == 3


def test_a_missing_path_is_a_value_error_that_says_so(tmp_path):
    with pytest.raises(ValueError, match="not a file"):
        rl.read_bvh(tmp_path / "nope.bvh")


# ========================================================================== tools


def test_hemisphere_align_removes_sign_flips_and_keeps_the_rotations():
    rng = np.random.default_rng(0)
    q = rl.slerp([1, 0, 0, 0], rl.random_quat(rng=1), np.linspace(0, 1, 50))
    signs = np.where(rng.uniform(size=50) < 0.3, -1.0, 1.0)
    flipped = q * signs[:, None]
    assert bvh.count_sign_flips(flipped) > 0
    fixed = bvh.hemisphere_align(flipped)
    assert bvh.count_sign_flips(fixed) == 0
    assert_quat_close(fixed, q)
    np.testing.assert_array_equal(fixed[0], flipped[0])


@pytest.mark.parametrize("method", bvh.RESAMPLE_METHODS)
def test_resampling_to_4x_the_rate_passes_through_the_original_frames(clip, method):
    r = clip.resample(fps=4 / clip.frame_time, method=method)
    assert r.n_frames == 4 * (clip.n_frames - 1) + 1
    assert r.frame_time == pytest.approx(clip.frame_time / 4)
    assert_quat_close(r.local_quaternions[::4], clip.local_quaternions, atol=1e-9)
    np.testing.assert_allclose(r.local_translations[::4], clip.local_translations, atol=1e-9)


def test_euler_lerp_goes_the_long_way_where_the_file_wraps_and_slerp_does_not(clip):
    j = clip.index("LeftHip")
    e = clip.euler_angles(j, degrees=True)
    f = int(np.argmax(np.abs(np.diff(e, axis=0)).max(axis=1)))  # a frame where the file jumps by ~360 deg
    slerped = clip.frames(slice(f, f + 2)).resample(fps=4 / clip.frame_time, method="slerp")
    lerped = clip.frames(slice(f, f + 2)).resample(fps=4 / clip.frame_time, method="euler")
    step = np.degrees(rl.angular_distance(clip.local_quaternions[f, j], clip.local_quaternions[f + 1, j]))
    mid_s = np.degrees(rl.angular_distance(slerped.local_quaternions[2, j], clip.local_quaternions[f, j]))
    mid_e = np.degrees(rl.angular_distance(lerped.local_quaternions[2, j], clip.local_quaternions[f, j]))
    assert step < 20 and mid_s <= step
    assert mid_e > 90


def test_gimbal_lock_distance_is_90_minus_the_middle_angle_for_tait_bryan(clip):
    d = bvh.gimbal_lock_distance(clip)
    b = clip.euler_angles("LeftKnee")[:, 1]
    ok = np.abs(b) <= np.pi / 2
    np.testing.assert_allclose(d[ok, clip.index("LeftKnee")], np.pi / 2 - np.abs(b[ok]), atol=1e-12)
    assert np.isnan(d[:, clip.index("Head_end")]).all()
    assert np.nanmin(d) < np.radians(2)  # this clip gets within 2 degrees of lock


def test_gimbal_lock_distance_is_nan_for_a_joint_with_two_rotation_channels():
    m = rl.read_bvh(make_clip(seed=2))
    d = bvh.gimbal_lock_distance(m)
    assert np.isnan(d[:, m.index("left-fore/arm")]).all() and np.isfinite(d[:, m.index("RightLeg")]).all()


def test_a_channel_listed_twice_in_a_joint_is_refused_with_its_line():
    text = GOOD.replace(
        "CHANNELS 3 Zrotation Yrotation Xrotation", "CHANNELS 3 Xrotation Zrotation Xrotation", 1
    )
    with pytest.raises(ValueError, match=r"line \d+: channel Xrotation twice"):
        rl.read_bvh(text)


def test_fitted_cone_twist_limit_holds_every_frame_and_is_tight(clip):
    lim = bvh.fit_cone_twist(clip, "LeftShoulder")
    q = clip.local_quaternions[:, clip.index("LeftShoulder")]
    assert rl.within_cone(q, lim.axis, lim.max_swing).all()
    assert rl.within_twist(q, lim.axis, lim.twist_min, lim.twist_max).all()
    np.testing.assert_allclose(
        lim.axis,
        clip.offsets[clip.index("LeftElbow")] / np.linalg.norm(clip.offsets[clip.index("LeftElbow")]),
    )
    assert np.max(rl.cone_angle(q, lim.axis)) == pytest.approx(lim.max_swing)
    assert np.min(rl.twist_angle(q, lim.axis)) == pytest.approx(lim.twist_min)


def test_clamping_a_motion_moves_only_the_frames_outside_and_puts_them_on_the_limit(clip):
    j = clip.index("LeftShoulder")
    full = bvh.fit_cone_twist(clip, j)
    tight = rl.ConeTwistLimit(full.axis, 0.6 * full.max_swing, 0.5 * full.twist_min, 0.5 * full.twist_max)
    out = bvh.clamp_to_limits(clip, {"LeftShoulder": tight})
    q, r = clip.local_quaternions[:, j], out.local_quaternions[:, j]
    assert rl.within_cone(r, tight.axis, tight.max_swing).all()
    assert rl.within_twist(r, tight.axis, tight.twist_min, tight.twist_max, tol=1e-7).all()
    inside = rl.within_cone(q, tight.axis, tight.max_swing) & rl.within_twist(
        q, tight.axis, tight.twist_min, tight.twist_max
    )
    assert inside.any() and (~inside).any()
    np.testing.assert_allclose(r[inside], q[inside], atol=1e-15)
    others = np.delete(np.arange(clip.n_joints), j)
    np.testing.assert_allclose(
        out.local_quaternions[:, others], clip.local_quaternions[:, others], atol=1e-15
    )


def test_quat_to_continuous_euler_reproduces_the_rotations_in_every_sequence():
    rng = np.random.default_rng(4)
    q = rl.slerp(rl.random_quat(rng=2), rl.random_quat(rng=3), np.linspace(0, 1, 300))
    q = q + 0.02 * rng.normal(size=q.shape)
    for seq in ("ZXY", "XYZ", "YZX", "ZXZ", "XYX"):
        e = bvh.quat_to_continuous_euler(q, seq)
        assert np.abs(np.diff(e, axis=0)).max() < np.pi / 2, seq
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            assert_quat_close(rl.euler_to_quat(e, seq), q, atol=1e-9, normalize=True)


def test_reference_reader_is_independent_of_rotlib():
    src = (Path(__file__).parent / "bvh_reference.py").read_text()
    assert "rotlib" not in src.replace("rotlib.bvh", "").replace("rotlib numbers", "")
    assert Rotation is not None and world_positions_reference is not None


def test_module_docstring_examples_run():
    import doctest

    result = doctest.testmod(bvh)
    assert result.failed == 0 and result.attempted >= 4


def _two_frame_motion(frame_time=0.1):
    q = np.zeros((2, 2, 4))
    q[..., 0] = 1
    return rl.Motion(["r", "r_end"], [-1, 0], [[0, 0, 0], [0, 1, 0]], [("Zrotation",), ()], frame_time, q)


def test_resample_rejects_a_non_positive_fps_with_a_value_error():
    m = _two_frame_motion()
    for bad in (0, -30, float("nan"), float("inf"), "30", [30]):
        with pytest.raises(
            ValueError, match=r"Expected fps to be a positive finite number of frames per second"
        ):
            bvh.resample(m, fps=bad)
    with pytest.raises(ValueError, match=r"Expected frame_time to be a positive finite number of seconds"):
        m.resample(frame_time=0)
    with pytest.raises(ValueError, match=r"Expected 1 / fps to be a positive finite number of seconds"):
        m.resample(fps=1e-320)
    assert m.resample(fps=20).n_frames == 3


def test_motion_rejects_a_frame_time_that_is_not_a_positive_number_of_seconds_with_a_value_error():
    for bad in (None, 0, 0.0, -0.1, float("nan"), float("inf"), "0.1", [0.1], True):
        with pytest.raises(
            ValueError, match=r"Expected frame_time to be a positive finite number of seconds"
        ):
            _two_frame_motion(bad)
    assert _two_frame_motion(np.float32(0.5)).frame_time == 0.5
    assert type(_two_frame_motion(np.array(2)).frame_time) is float


def test_channels_to_rotation_order_reads_a_whitespace_separated_string_as_motion_does():
    assert bvh.channels_to_rotation_order("Zrotation Xrotation") == "ZX"
    assert (
        bvh.channels_to_rotation_order("Xposition Yposition Zposition\tZrotation  Xrotation Yrotation")
        == "ZXY"
    )
    assert bvh.channels_to_rotation_order("") == ""


def test_count_sign_flips_rejects_a_single_quaternion_with_a_value_error():
    for f in (bvh.count_sign_flips, bvh.hemisphere_align):
        with pytest.raises(
            ValueError, match=r"Expected a sequence of quaternions q with shape \(F, \.\.\., 4\)"
        ):
            f([1, -1, 0, 0])
    assert bvh.count_sign_flips([[1, 0, 0, 0], [-1, 0, 0, 0], [1, 0, 0, 0]]) == 2
