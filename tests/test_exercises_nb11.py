"""Notebook 11's exercises: the solutions pass, wrong answers are diagnosed without giving the answer away,
and the lab (channels -> quaternion) is checked on the real clip and names the typical mistakes."""

import warnings

import numpy as np
import pytest

import rotlib as rl
from helpers import assert_no_leak
from rotlib import bvh
from rotlib.exercises import nb11

CHECKS = ["knee_lock_in_xzy", "flip_meaning", "resample_method", "right_shoulder_cone", "numbers_per_frame"]
E = {"X": [1.0, 0, 0], "Y": [0, 1.0, 0], "Z": [0, 0, 1.0]}


@pytest.mark.parametrize("name", CHECKS)
def test_solution_passes_and_placeholder_asks_for_an_answer(name):
    check, solution = getattr(nb11, f"check_{name}"), getattr(nb11, f"solution_{name}")
    assert check(solution())
    fb = check(...)
    assert not fb and "placeholder" in fb.message


def test_the_clip_is_the_shipped_real_capture():
    m = nb11.clip()
    assert m.n_frames == 455 and m.n_joints == 24


# --- the lab ----------------------------------------------------------------------------------------


def test_channels_lab_solution_passes_on_36_inputs_from_the_clip_and_other_orders():
    inputs = nb11.channels_to_quat_inputs()
    assert len(inputs) >= 30
    assert any(len(c) == 6 for c, _ in inputs) and any(
        len([x for x in c if "rotation" in x]) < 3 for c, _ in inputs
    )
    assert {"".join(x[0] for x in c if "rotation" in x) for c, _ in inputs} >= {
        "ZXY",
        "XYZ",
        "YXZ",
        "ZYX",
        "ZX",
    }
    fb = nb11.check_channels_to_quat(nb11.solution_channels_to_quat)
    assert fb and "36 inputs" in fb.message


def test_channels_lab_reference_agrees_with_the_reader_on_the_clip():
    m = nb11.clip()
    for j in (0, m.index("LeftKnee"), m.index("LeftHip")):
        for f in (0, 123, 343):
            ch = m.channels[j]
            ang = iter(m.euler_angles(j, degrees=True)[f])
            vals = [
                m.local_translations[f, j, "XYZ".index(c[0])] if c.endswith("position") else next(ang)
                for c in ch
            ]
            q = nb11.solution_channels_to_quat(ch, vals)
            assert (
                min(np.abs(q - m.local_quaternions[f, j]).max(), np.abs(q + m.local_quaternions[f, j]).max())
                < 1e-12
            )


def _compose(channels, values, turn, right=True):
    q = np.array([1.0, 0, 0, 0])
    for c, v in zip(channels, values):
        if c.endswith("rotation"):
            t = turn(c[0], v)
            q = rl.quat_multiply(q, t) if right else rl.quat_multiply(t, q)
    return q


def fixed_axes(channels, values):
    return _compose(channels, values, lambda a, v: rl.axis_angle_to_quat(E[a], np.radians(v)), right=False)


def no_radians(channels, values):
    return _compose(channels, values, lambda a, v: rl.axis_angle_to_quat(E[a], v))


def first_numbers(channels, values):
    rot = [c for c in channels if c.endswith("rotation")]
    return _compose(rot, list(values)[: len(rot)], lambda a, v: rl.axis_angle_to_quat(E[a], np.radians(v)))


def always_zxy(channels, values):
    ang = [v for c, v in zip(channels, values) if c.endswith("rotation")]
    return _compose(
        ["Zrotation", "Xrotation", "Yrotation"], ang, lambda a, v: rl.axis_angle_to_quat(E[a], np.radians(v))
    )


def full_angle(channels, values):
    return _compose(
        channels, values, lambda a, v: np.r_[np.cos(np.radians(v)), np.sin(np.radians(v)) * np.array(E[a])]
    )


@pytest.mark.parametrize(
    "impl, words",
    [
        (fixed_axes, "fixed (parent's) axes"),
        (no_radians, "degrees"),
        (first_numbers, "lists its positions first"),
        (always_zxy, "assumes every joint is Zrotation Xrotation Yrotation"),
        (full_angle, "half angle"),
    ],
)
def test_channels_lab_names_each_typical_mistake(impl, words):
    fb = nb11.check_channels_to_quat(impl)
    assert not fb and words in fb.message, fb.message


def test_channels_lab_rejects_the_euler_shortcut():
    def shortcut(channels, values):
        order = "".join(c[0] for c in channels if c.endswith("rotation"))
        return rl.euler_to_quat(np.radians([v for c, v in zip(channels, values) if "rotation" in c]), order)

    fb = nb11.check_channels_to_quat(shortcut)
    assert not fb and "euler_to_quat" in fb.message


def test_channels_lab_reports_an_exception_without_crashing():
    def broken(channels, values):
        raise KeyError(channels[0])

    fb = nb11.check_channels_to_quat(broken)
    assert not fb and "raised KeyError" in fb.message


def test_channels_lab_placeholder_body_asks_for_a_value():
    def empty(channels, values):
        return ...

    fb = nb11.check_channels_to_quat(empty)
    assert not fb and "placeholder" in fb.message


# --- the knee in XZY -------------------------------------------------------------------------------


def _lock(joint, seq):
    m = nb11.clip()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        b = rl.quat_to_euler(m.local_quaternions[:, m.index(joint)], seq)[:, 1]
    return float(np.degrees(np.min(np.pi / 2 - np.abs(b))))


def test_knee_in_xzy_is_far_from_lock_while_the_files_order_is_near_it():
    assert nb11.solution_knee_lock_in_xzy() > 80
    assert _lock("RightKnee", "ZXY") < 2
    d = bvh.gimbal_lock_distance(nb11.clip(), degrees=True)[:, nb11.clip().index("RightKnee")]
    assert d.min() == pytest.approx(_lock("RightKnee", "ZXY"), abs=1e-9)


@pytest.mark.parametrize(
    "make, words",
    [
        (lambda: _lock("RightKnee", "ZXY"), "file's own order"),
        (lambda: np.radians(nb11.solution_knee_lock_in_xzy()), "radians"),
        (lambda: _lock("LeftKnee", "XZY"), "left knee"),
        (lambda: _lock("RightKnee", "xzy"), "fixed axes"),
        (lambda: 90 - nb11.solution_knee_lock_in_xzy(), "90° minus"),
        (lambda: 45.0, "too small"),
    ],
)
def test_knee_in_xzy_names_the_mistake_without_the_answer(make, words):
    fb = nb11.check_knee_lock_in_xzy(make())
    assert not fb and words in fb.message, fb.message
    assert_no_leak(fb, nb11.solution_knee_lock_in_xzy())


def test_knee_in_xzy_accepts_a_string():
    assert nb11.check_knee_lock_in_xzy(f"{nb11.solution_knee_lock_in_xzy():.3f}")
    assert not nb11.check_knee_lock_in_xzy("ninety")


# --- choices ------------------------------------------------------------------------------------------


@pytest.mark.parametrize("answer", ["the pose jumps", "the file is corrupt"])
def test_flip_meaning_explains_a_wrong_option_without_naming_the_right_one(answer):
    fb = nb11.check_flip_meaning(answer)
    assert not fb and len(fb.message) > 40
    assert_no_leak(fb, nb11.solution_flip_meaning())


def test_flip_meaning_forgives_case_and_spaces():
    assert nb11.check_flip_meaning("  The quaternion jumps, the pose does not. ")


@pytest.mark.parametrize("answer, words", [("slerp", "kink"), ("nlerp", "kink"), ("euler lerp", "long way")])
def test_resample_method_names_what_each_wrong_method_lacks(answer, words):
    fb = nb11.check_resample_method(answer)
    assert not fb and words in fb.message
    assert_no_leak(fb, "squad")


def test_resample_method_refuses_an_unknown_option():
    fb = nb11.check_resample_method("cubic")
    assert not fb and "not one of the options" in fb.message


def test_resample_method_claim_holds_squad_passes_through_frames_with_continuous_velocity():
    m = nb11.clip().frames(slice(100, 110))
    for method in ("slerp", "squad"):
        r = m.resample(fps=8 / m.frame_time, method=method)
        q = bvh.hemisphere_align(r.local_quaternions[:, m.index("LeftElbow")])
        assert np.allclose(
            np.abs(
                np.sum(q[::8] * bvh.hemisphere_align(m.local_quaternions[:, m.index("LeftElbow")]), axis=1)
            ),
            1,
            atol=1e-9,
        )
        speed = rl.angular_distance(q[:-1], q[1:])
        jump = np.abs(speed[8 * 3] - speed[8 * 3 - 1])  # the step before and after an original frame
        if method == "slerp":
            slerp_jump = jump
        else:
            assert jump < 0.5 * slerp_jump


# --- the right shoulder's cone ---------------------------------------------------------------------------


def test_right_shoulder_cone_is_the_tightest_one():
    m = nb11.clip()
    j = m.index("RightShoulder")
    lim = bvh.fit_cone_twist(m, j)
    assert nb11.solution_right_shoulder_cone() == pytest.approx(np.degrees(lim.max_swing))
    assert rl.within_cone(m.local_quaternions[:, j], lim.axis, lim.max_swing).all()


@pytest.mark.parametrize(
    "make, words",
    [
        (lambda: np.degrees(bvh.fit_cone_twist(nb11.clip(), "LeftShoulder").max_swing), "left shoulder"),
        (lambda: np.radians(nb11.solution_right_shoulder_cone()), "radians"),
        (
            lambda: float(
                np.degrees(
                    np.max(
                        2
                        * np.arccos(
                            np.clip(
                                np.abs(
                                    nb11.clip().local_quaternions[:, nb11.clip().index("RightShoulder"), 0]
                                ),
                                0,
                                1,
                            )
                        )
                    )
                )
            ),
            "swing and twist together",
        ),
        (lambda: 10.0, "too small"),
    ],
)
def test_right_shoulder_cone_names_the_mistake_without_the_answer(make, words):
    fb = nb11.check_right_shoulder_cone(make())
    assert not fb and words in fb.message, fb.message
    assert_no_leak(fb, nb11.solution_right_shoulder_cone())


# --- storage ----------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "answer, words",
    [
        (76, "root also moves"),
        (60, "3 Euler angles"),
        (99, "End Sites"),
        (96, "End Sites"),
        (200, "too large"),
    ],
)
def test_numbers_per_frame_names_the_mistake_without_the_answer(answer, words):
    fb = nb11.check_numbers_per_frame(answer)
    assert not fb and words in fb.message, fb.message
    assert_no_leak(fb, nb11.solution_numbers_per_frame())


def test_numbers_per_frame_accepts_a_string_one_for_one():
    assert nb11.check_numbers_per_frame("79")
    assert nb11.solution_numbers_per_frame() == 79


def test_solutions_show_only_on_request_and_name_every_exercise():
    note = nb11.solution()
    for name in CHECKS + ["channels_to_quat"]:
        assert repr(name) in note.message
    lab = nb11.solution("channels_to_quat")
    assert "quat_multiply" in lab.code
