"""Benchmark rotlib against scipy.spatial.transform, in the same run.

Rerunnable, not part of the pass/fail test suite (pytest collects
``test_*.py`` only; this file is ``bench_*.py``). Run from the repository root:

    .venv/bin/python benchmarks/bench_rotlib.py            # batches 1, 1e3, 1e6
    .venv/bin/python benchmarks/bench_rotlib.py --quick    # batches 1, 1e3, 1e5, fewer repeats

Each timing is the best of several ``timeit`` repeats (the minimum is the
least disturbed by other processes on the machine), rotlib's and scipy's
repeats interleaved, measured in process CPU time by default (``--wall`` for
wall-clock time): on a shared machine wall time mostly measures the neighbours. Both sides produce the
same array (e.g. scipy's ``from_quat(...).as_matrix()`` against
``rotlib.quat_to_matrix``), so the conversions in and out of scipy's
``Rotation`` object are part of its time, as they are for a user holding
numpy arrays. The table prints time per call and the ratio rotlib/scipy
(< 1 means rotlib is faster). The import time of rotlib is measured in fresh
subprocesses.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import subprocess
import sys
import time
import timeit

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

import numpy as np  # noqa: E402
import scipy  # noqa: E402
from scipy.spatial.transform import Rotation, Slerp  # noqa: E402

import rotlib  # noqa: E402


#: Clock for the timings: CPU time of this process by default (robust on a shared, loaded machine, where
#: wall time mostly measures the other processes); ``--wall`` switches to ``time.perf_counter``.
CLOCK = time.process_time


def calibrate(fn, min_total: float) -> int:
    """Calls per repeat so that one repeat lasts about ``min_total`` seconds."""
    timer = timeit.Timer(fn, timer=CLOCK)
    number = 1
    while True:
        t = timer.timeit(number)
        if t >= min_total / 4 or number >= 1_000_000:
            return number
        number *= 4 if t < min_total / 40 else 2


def best_times(ours, theirs, min_total: float = 0.2, repeat: int = 7) -> tuple[float, float]:
    """Best time per call (s) of each, with the repeats of the two interleaved.

    Interleaving exposes both to the same background load (this machine is
    shared), and the minimum over repeats is the least disturbed estimate.
    """
    timers = [timeit.Timer(ours, timer=CLOCK), timeit.Timer(theirs, timer=CLOCK)]
    numbers = [calibrate(ours, min_total), calibrate(theirs, min_total)]
    best = [float("inf"), float("inf")]
    for _ in range(repeat):
        for i in (0, 1):
            best[i] = min(best[i], timers[i].timeit(numbers[i]) / numbers[i])
    return best[0], best[1]


def fmt_time(t: float) -> str:
    if t < 1e-3:
        return f"{t * 1e6:.2f} µs"
    if t < 1:
        return f"{t * 1e3:.2f} ms"
    return f"{t:.2f} s"


def make_cases(n: int, rng: np.random.Generator):
    """(name, rotlib callable or None with reason, scipy callable) for a batch of n
    (n == 1: single, unbatched)."""
    shape = () if n == 1 else (n,)
    q = rng.normal(size=shape + (4,))
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    q1 = rng.normal(size=shape + (4,))
    q1 /= np.linalg.norm(q1, axis=-1, keepdims=True)
    R = Rotation.from_quat(q, scalar_first=True).as_matrix()
    v = rng.normal(size=shape + (3,))
    e = rng.uniform(-1.5, 1.5, size=shape + (3,))
    t = rng.uniform(size=shape)
    cases = []

    cases.append(
        (
            "quat → matrix",
            lambda: rotlib.quat_to_matrix(q),
            lambda: Rotation.from_quat(q, scalar_first=True).as_matrix(),
        )
    )
    cases.append(
        (
            "matrix → quat",
            lambda: rotlib.matrix_to_quat(R),
            lambda: Rotation.from_matrix(R).as_quat(scalar_first=True),
        )
    )
    if hasattr(rotlib, "euler_to_matrix"):
        cases.append(
            (
                "Euler 'xyz' → matrix",
                lambda: rotlib.euler_to_matrix(e, "xyz"),
                lambda: Rotation.from_euler("xyz", e).as_matrix(),
            )
        )
    else:
        cases.append(("Euler 'xyz' → matrix", "rotlib.euler_to_matrix not implemented yet", None))
    rv = v * 0.5
    cases.append(
        (
            "rotation vector → matrix",
            lambda: rotlib.expmap_to_matrix(rv),
            lambda: Rotation.from_rotvec(rv).as_matrix(),
        )
    )
    cases.append(
        (
            "rotate vectors (quat)",
            lambda: rotlib.quat_rotate(q, v),
            lambda: Rotation.from_quat(q, scalar_first=True).apply(v),
        )
    )
    if hasattr(rotlib, "slerp"):
        # N independent pairs (q_i, q1_i) at parameters t_i; scipy has no pairwise slerp, so its
        # Rotation algebra is used: q0 * exp(t log(q0^-1 q1)).
        def scipy_pairs():
            r0 = Rotation.from_quat(q, scalar_first=True)
            r1 = Rotation.from_quat(q1, scalar_first=True)
            rel = (r0.inv() * r1).as_rotvec()
            return (r0 * Rotation.from_rotvec(rel * np.asarray(t)[..., None])).as_quat(scalar_first=True)

        cases.append(("slerp, N pairs", lambda: rotlib.slerp(q, q1, t), scipy_pairs))
        # One pair of key rotations, N parameters: scipy's Slerp class, built once outside the timing.
        k0, k1 = q.reshape(-1, 4)[0], q1.reshape(-1, 4)[0]
        key = Slerp([0.0, 1.0], Rotation.from_quat(np.stack([k0, k1]), scalar_first=True))
        tt = t if n > 1 else float(t)
        cases.append(
            (
                "slerp, 1 pair × N t",
                lambda: rotlib.slerp(k0, k1, tt),
                lambda: key(tt).as_quat(scalar_first=True),
            )
        )
    else:
        cases.append(("slerp", "rotlib.slerp not implemented yet", None))
    return cases


def check_agreement(name: str, a, b) -> None:
    """Guard against benchmarking a wrong answer: both sides must agree (quaternions up to sign)."""
    a, b = np.asarray(a), np.asarray(b)
    if a.shape[-1:] == (4,):
        err = np.minimum(np.abs(a - b).max(axis=-1), np.abs(a + b).max(axis=-1)).max()
    else:
        err = np.abs(a - b).max()
    if not err < 1e-8:
        raise SystemExit(f"{name}: rotlib and scipy disagree by {err:.3g}")


def import_times(runs: int = 7) -> dict[str, float]:
    """Median CPU time of ``import numpy`` / ``import rotlib`` / scipy's Rotation in fresh interpreters."""
    code = {
        "numpy": "import time; t=time.process_time(); import numpy; print(time.process_time()-t)",
        "rotlib (numpy already imported)": (
            "import numpy, time; t=time.process_time(); import rotlib; print(time.process_time()-t)"
        ),
        "rotlib (incl. numpy)": (
            "import time; t=time.process_time(); import rotlib; print(time.process_time()-t)"
        ),
        "scipy.spatial.transform (incl. numpy)": (
            "import time; t=time.process_time(); import scipy.spatial.transform; print(time.process_time()-t)"
        ),
    }
    env = dict(os.environ, PYTHONPATH=ROOT + os.pathsep + os.environ.get("PYTHONPATH", ""))
    out = {}
    for label in code:
        vals = []
        for _ in range(runs):
            res = subprocess.run(
                [sys.executable, "-c", code[label]], capture_output=True, text=True, env=env, cwd=ROOT
            )
            if res.returncode != 0:
                raise SystemExit(f"import failed: {res.stderr}")
            vals.append(float(res.stdout.strip()))
        out[label] = statistics.median(vals)
    # rotlib must not pull in scipy or the viz stack
    res = subprocess.run(
        [
            sys.executable,
            "-c",
            "import sys, rotlib; "
            "print(sorted(m for m in ('scipy', 'pythreejs', 'ipywidgets') if m in sys.modules))",
        ],
        capture_output=True,
        text=True,
        env=env,
        cwd=ROOT,
    )
    out["_heavy_modules"] = res.stdout.strip()
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="batches 1, 1e3, 1e5 and fewer repeats")
    ap.add_argument("--sizes", type=int, nargs="*", help="batch sizes (1 means a single, unbatched rotation)")
    ap.add_argument("--no-import", action="store_true", help="skip the import-time measurement")
    ap.add_argument(
        "--wall", action="store_true", help="time with the wall clock instead of process CPU time"
    )
    args = ap.parse_args(argv)
    global CLOCK
    if args.wall:
        CLOCK = time.perf_counter
    sizes = args.sizes or ([1, 1000, 100_000] if args.quick else [1, 1000, 1_000_000])
    repeat = 3 if args.quick else 7
    min_total = 0.05 if args.quick else 0.2

    print(
        f"rotlib {rotlib.__version__} vs scipy {scipy.__version__} (numpy {np.__version__}), "
        f"Python {platform.python_version()} on {platform.machine()}, best of {repeat} interleaved repeats, "
        f"{'wall-clock' if args.wall else 'process CPU'} time, load average {os.getloadavg()[0]:.1f} "
        f"on {os.cpu_count()} CPUs\n"
    )
    rng = np.random.default_rng(20261214)
    rows = []
    notes = []
    for n in sizes:
        for name, ours, theirs in make_cases(n, rng):
            if theirs is None:
                if n == sizes[0]:
                    notes.append(f"skipped {name}: {ours}")
                continue
            check_agreement(name, ours(), theirs())
            t_ours, t_theirs = best_times(ours, theirs, min_total, repeat)
            rows.append((name, n, t_ours, t_theirs))
            print(
                f"  {name:24s} N={n:<8d} rotlib {fmt_time(t_ours):>10s}  scipy {fmt_time(t_theirs):>10s}",
                file=sys.stderr,
            )

    print("| operation | N | rotlib | scipy | rotlib / scipy | rotlib per rotation |")
    print("|---|---:|---:|---:|---:|---:|")
    for name, n, a, b in rows:
        per = fmt_time(a / n) if n > 1 else fmt_time(a)
        print(f"| {name} | {n:,} | {fmt_time(a)} | {fmt_time(b)} | {a / b:.2f} | {per} |")
    for note in notes:
        print(f"\n_{note}_")

    if not args.no_import:
        it = import_times(3 if args.quick else 7)
        heavy = it.pop("_heavy_modules")
        print("\n| import (fresh interpreter, median CPU time) | time |")
        print("|---|---:|")
        for label, t in it.items():
            print(f"| {label} | {t * 1e3:.1f} ms |")
        print(f"\nheavy modules loaded by `import rotlib`: {heavy}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
