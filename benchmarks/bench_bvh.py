"""Benchmark: read a 7000-frame, 20-joint BVH clip and compute every world position.

rotlib (``rotlib.read_bvh(text).world_positions()``) against a plain
implementation of the same job (tests/bvh_reference.py: a ``str.split``
parser, ``scipy.spatial.transform.Rotation.from_euler`` and a loop over the
joints), measured in the same run: process CPU time, best of N interleaved
repeats, so the ratio holds on a busy machine. The clip is generated here
(a root with 6 channels, 19 joints with 3, in several channel orders, angles
and positions written with 4 decimals as capture files are). The target:
ratio <= 1.5, and rotlib should beat it (ratio < 1).

    .venv/bin/python benchmarks/bench_bvh.py [--frames 7000] [--joints 20] [--repeats 7]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import rotlib  # noqa: E402
from bvh_reference import world_positions_reference  # noqa: E402

ORDERS = ("ZXY", "ZYX", "XYZ", "YXZ")


def make_clip(n_frames=7000, n_joints=20, seed=0) -> str:
    """A clip of smooth random motion: a spine of 5 joints and limbs branching from it."""
    rng = np.random.default_rng(seed)
    lines = ["HIERARCHY"]
    parents = [-1]
    for j in range(1, n_joints):
        parents.append(j - 1 if j < 5 or j % 3 else max(1, j % 5))
    children = {j: [k for k, p in enumerate(parents) if p == j] for j in range(n_joints)}

    def emit(j, depth):
        pad = "\t" * depth
        order = ORDERS[j % len(ORDERS)]
        rot = " ".join(f"{a}rotation" for a in order)
        lines.append(f"{pad}{'ROOT' if j == 0 else 'JOINT'} joint_{j}")
        lines.append(f"{pad}{{")
        off = rng.normal(0, 5, 3) if j else np.zeros(3)
        lines.append(f"{pad}\tOFFSET {off[0]:.4f} {off[1]:.4f} {off[2]:.4f}")
        lines.append(
            f"{pad}\tCHANNELS 6 Xposition Yposition Zposition {rot}" if j == 0 else f"{pad}\tCHANNELS 3 {rot}"
        )
        for k in children[j]:
            emit(k, depth + 1)
        if not children[j]:
            lines.extend(
                [f"{pad}\tEnd Site", f"{pad}\t{{", f"{pad}\t\tOFFSET 0.0000 4.0000 0.0000", f"{pad}\t}}"]
            )
        lines.append(f"{pad}}}")

    emit(0, 0)
    t = np.arange(n_frames) / 30.0
    n_ch = 3 + 3 * n_joints
    freq = rng.uniform(0.1, 1.5, n_ch)
    phase = rng.uniform(0, 2 * np.pi, n_ch)
    amp = np.r_[20.0, 5.0, 20.0, rng.uniform(10, 80, n_ch - 3)]
    values = amp * np.sin(freq * t[:, None] + phase)
    lines += ["MOTION", f"Frames: {n_frames}", "Frame Time: 0.033333"]
    row = " ".join(["%.4f"] * n_ch)
    lines += [row % tuple(r) for r in values.tolist()]
    return "\r\n".join(lines) + "\r\n"


def run_rotlib(text):
    return rotlib.read_bvh(text).world_positions()


def run_reference(text):
    return world_positions_reference(text)


def measure(fn, text):
    t0 = time.process_time()
    out = fn(text)
    return time.process_time() - t0, out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=7000)
    ap.add_argument("--joints", type=int, default=20)
    ap.add_argument("--repeats", type=int, default=7)
    args = ap.parse_args(argv)
    text = make_clip(args.frames, args.joints)
    best = {"rotlib": np.inf, "reference": np.inf}
    for _ in range(args.repeats):
        for name, fn in (("rotlib", run_rotlib), ("reference", run_reference)):
            dt, out = measure(fn, text)
            best[name] = min(best[name], dt)
            if name == "rotlib":
                mine = out
            else:
                theirs = out
    err = float(np.abs(mine - theirs).max() / np.abs(theirs).max())
    ratio = best["rotlib"] / best["reference"]
    print(f"clip: {args.frames} frames, {args.joints} joints (+ end sites), {len(text) / 1e6:.1f} MB of text")
    print(
        f"rotlib.read_bvh + world_positions: {best['rotlib'] * 1e3:7.1f} ms "
        f"(best of {args.repeats}, CPU time)"
    )
    print(f"str.split + scipy from_euler + loop: {best['reference'] * 1e3:7.1f} ms")
    print(
        f"ratio rotlib / reference = {ratio:.2f}  (target <= 1.5, should be < 1); "
        f"max relative difference of the positions {err:.1e}"
    )
    return 0 if ratio <= 1.5 and err < 1e-9 else 1


if __name__ == "__main__":
    sys.exit(main())
