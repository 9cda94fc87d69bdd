"""An independent BVH reader for the tests and the benchmark: str.split, numpy, scipy.spatial.transform.

Written from the format's description, sharing no code with rotlib.bvh: the
hierarchy by tokens, the motion table by one ``str.split``, each joint's
rotation by ``scipy.spatial.transform.Rotation.from_euler`` (uppercase =
intrinsic, in channel order, degrees) and the world poses by a loop over the
joints, ``p_j = p_parent + R_parent t_j``, ``R_j = R_parent R_local``, where
``t_j`` is the OFFSET with position channels replacing its components.
Joints are numbered as rotlib numbers them: ROOT and JOINTs in file order,
then the End Sites.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation


def read_reference(text):
    """``(joints, frame_time, values)``: joints as dicts (name, parent, offset, channels); values (F, C)."""
    lines = text.splitlines()
    joints, ends, stack = [], [], []
    i = 0
    while True:
        tokens = lines[i].split()
        i += 1
        if not tokens:
            continue
        key = tokens[0]
        if key in ("ROOT", "JOINT"):
            name = lines[i - 1].strip().split(None, 1)[1].strip()
            joints.append(
                {"name": name, "parent": stack[-1][1] if stack else -1, "offset": None, "channels": []}
            )
            stack.append(("joint", len(joints) - 1))
        elif key == "End":
            ends.append({"parent": stack[-1][1], "offset": None})
            stack.append(("end", len(ends) - 1))
        elif key == "OFFSET":
            kind, k = stack[-1]
            (joints if kind == "joint" else ends)[k]["offset"] = np.array([float(x) for x in tokens[1:4]])
        elif key == "CHANNELS":
            joints[stack[-1][1]]["channels"] = tokens[2 : 2 + int(tokens[1])]
        elif key == "}":
            stack.pop()
        elif key == "MOTION":
            break
    n_frames = int(lines[i].split(":")[1])
    frame_time = float(lines[i + 1].split(":")[1])
    n_channels = sum(len(j["channels"]) for j in joints)
    values = np.array(" ".join(lines[i + 2 :]).split(), dtype=float).reshape(n_frames, n_channels)
    for e in ends:
        joints.append(
            {
                "name": joints[e["parent"]]["name"] + "_end",
                "parent": e["parent"],
                "offset": e["offset"],
                "channels": [],
            }
        )
    return joints, frame_time, values


def world_poses_reference(joints, values):
    """``(positions (F, J, 3), world rotations list of scipy Rotation)`` by a loop over the joints."""
    F = values.shape[0]
    positions = np.empty((F, len(joints), 3))
    world = []
    c = 0
    for j, joint in enumerate(joints):
        t = np.tile(joint["offset"], (F, 1))
        axes, cols = "", []
        for name in joint["channels"]:
            if name.endswith("position"):
                t[:, "XYZ".index(name[0])] = values[:, c]
            else:
                axes += name[0]
                cols.append(c)
            c += 1
        local = Rotation.from_euler(axes, values[:, cols], degrees=True) if axes else Rotation.identity(F)
        p = joint["parent"]
        if p < 0:
            positions[:, j] = t
            world.append(local)
        else:
            positions[:, j] = positions[:, p] + world[p].apply(t)
            world.append(world[p] * local)
    return positions, world


def world_positions_reference(text):
    """Read the text and compute every joint's world position, (F, J, 3)."""
    joints, _, values = read_reference(text)
    return world_poses_reference(joints, values)[0]
