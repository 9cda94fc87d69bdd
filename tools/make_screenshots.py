"""Regenerate the README's screenshots (docs/screenshots/) from the browser test's artifacts.

The JupyterLab browser test (tests/browser/test_jupyterlab.py), with ROTLIB_SCREENSHOTS=1, saves, for every
notebook after "run all", a full screenshot tests/artifacts/screenshots/<nb>.png
and one of its first 3D view with its controls, <nb>-view.png. This script
copies the view screenshots of the lecture notebooks to docs/screenshots/<nb>.png.

    .venv/bin/python tools/make_screenshots.py          # copy the existing artifacts
    .venv/bin/python tools/make_screenshots.py --run    # run the browser test first (needs Chromium)
    .venv/bin/python tools/make_screenshots.py --full   # copy the full-notebook screenshots instead
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
ARTIFACTS = REPO / "tests" / "artifacts" / "screenshots"
DOCS = REPO / "docs" / "screenshots"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--run", action="store_true", help="run tests/browser/test_jupyterlab.py first")
    ap.add_argument("--full", action="store_true", help="copy whole-notebook screenshots, not the 3D views")
    args = ap.parse_args(argv)
    if args.run:
        r = subprocess.run(
            [sys.executable, "-m", "pytest", "-q", "-p", "no:xdist", "tests/browser/test_jupyterlab.py"],
            cwd=REPO,
            env={**os.environ, "ROTLIB_SCREENSHOTS": "1"},
        )
        if r.returncode:
            print("browser test failed; copying whatever screenshots it saved", file=sys.stderr)
    notebooks = sorted((REPO / "notebooks").glob("*.ipynb"))
    DOCS.mkdir(parents=True, exist_ok=True)
    copied, missing = [], []
    for nb in notebooks:
        src = ARTIFACTS / (nb.stem + (".png" if args.full else "-view.png"))
        if src.exists():
            shutil.copyfile(src, DOCS / (nb.stem + ".png"))
            copied.append(nb.stem)
        else:
            missing.append(nb.stem)
    print(f"copied {len(copied)} screenshots to {DOCS.relative_to(REPO)}")
    if missing:
        print(
            "no screenshot for: " + ", ".join(missing) + " (run with --run, or run the browser test)",
            file=sys.stderr,
        )
    return 1 if missing and not copied else 0


if __name__ == "__main__":
    sys.exit(main())
