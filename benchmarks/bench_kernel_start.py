#!/usr/bin/env python
"""The kernel's start without a browser: what each build's Pyodide spends booting, loading the
preloaded wheels and importing the kernel (piplite, pyodide_kernel and so IPython), under Node.

    .venv/bin/python benchmarks/bench_kernel_start.py [--runs 5] [--site LABEL=DIR ...]

Not part of the test run. It builds, into a temporary folder, the offline test site twice: as
the build makes it (start-up modules compiled to .pyc) and with ``--no-bytecode`` (source only,
as Pyodide ships it); every ``--site LABEL=DIR`` (a site built from another commit, say) is
measured too. The sites' runs are interleaved, so they share the machine's load alike; medians.
This is the CPU a student's browser pays at every kernel start, without the page, the network
and JupyterLab (``bench_site.py --cold-warm`` measures those, from page open to a first result).
"""

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests"))
sys.path.insert(0, str(REPO / "tests" / "site"))

from lite_support import build_site, labelled_site  # noqa: E402

SCRIPT = Path(__file__).with_name("kernel_start.mjs")
STEPS = ("boot", "packages", "imports", "total")


def start_once(node, site):
    out = subprocess.run([node, SCRIPT, site], capture_output=True, text=True, timeout=600, check=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument(
        "--site",
        action="append",
        default=[],
        metavar="LABEL=DIR",
        help="also measure this built offline-test site",
    )
    args = ap.parse_args(argv)
    node = shutil.which("node")
    if node is None:
        raise SystemExit("needs Node.js on the PATH (Debian: apt-get install nodejs)")
    others = [labelled_site(spec) for spec in args.site]  # checked before the builds
    load0 = os.getloadavg()
    with tempfile.TemporaryDirectory(prefix="bench-kernel-") as tmp:
        sites = [("this build (.pyc)", Path(tmp) / "pyc"), ("--no-bytecode (source)", Path(tmp) / "src")]
        for (_, root), extra in zip(sites, ([], ["--no-bytecode"])):
            build_site(root, "--offline-test-pyodide", *extra)
        sites += others
        results = {label: [] for label, _ in sites}
        for i in range(args.runs):
            for label, root in sites:
                r = start_once(node, root)
                results[label].append(r)
                print(
                    f"  run {i + 1} {label}: "
                    + ", ".join(f"{k} {r[k] / 1000:.2f} s" for k in STEPS)
                    + f", {r['modules']} modules  (load {os.getloadavg()[0]:.1f})",
                    flush=True,
                )
    load1 = os.getloadavg()
    print(
        f"\nNode {subprocess.run([node, '--version'], capture_output=True, text=True).stdout.strip()}, "
        f"medians of {args.runs}, interleaved\n"
    )
    print("| site | " + " | ".join(STEPS) + " | modules at start |")
    print("|---|" + "---|" * (len(STEPS) + 1))
    for label, rs in results.items():
        cells = [f"{statistics.median(r[k] for r in rs) / 1000:.2f} s" for k in STEPS]
        print(f"| {label} | " + " | ".join(cells) + f" | {statistics.median(r['modules'] for r in rs):.0f} |")
    print(f"\nload average (1 min) before / after: {load0[0]:.1f} / {load1[0]:.1f} (2 cores)")


if __name__ == "__main__":
    main()
