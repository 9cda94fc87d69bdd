"""What every build step shares: the repository's paths, the error a step raises, logging,
running a command, package names and hashes, and the versions the venv pins."""

import hashlib
import importlib.metadata
import re
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
SITE = REPO / "site"
DEFAULT_OUTPUT = SITE / "_output"
DEFAULT_CACHE = SITE / ".cache"
NOTEBOOKS = REPO / "notebooks"
KERNEL_PLUGIN = "@jupyterlite/pyodide-kernel-extension:kernel"
LOCK_DIR = "static/pyodide-lock"  # where the custom lock goes, relative to the output
APPS = ("lab", "tree", "notebooks")


class BuildError(RuntimeError):
    """A build step failed; the message says which and what to do."""


def log(msg):
    print(f"[site] {msg}", flush=True)


def canonical(name):
    return re.sub(r"[-_.]+", "-", name).lower()


def sha256_of(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def run(cmd, **kw):
    log("$ " + " ".join(str(c) for c in cmd))
    proc = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, **kw)
    if proc.returncode != 0:
        raise BuildError(
            f"command failed with exit code {proc.returncode}: {' '.join(map(str, cmd))}\n"
            f"--- stdout ---\n{proc.stdout[-4000:]}\n--- stderr ---\n{proc.stderr[-4000:]}"
        )
    return proc


def installed_version(dist):
    try:
        return importlib.metadata.version(dist)
    except importlib.metadata.PackageNotFoundError:
        raise BuildError(
            f"{dist} is not installed in {sys.executable}; run the build with the project's "
            f"venv (make site, or .venv/bin/python site/build.py) where pyproject's dev extra "
            f"is installed"
        ) from None


def pyodide_version():
    """The Pyodide version jupyterlite-pyodide-kernel targets (its CDN default)."""
    from jupyterlite_pyodide_kernel.constants import PYODIDE_VERSION

    return PYODIDE_VERSION


def pyodide_cdn_url(version):
    return f"https://cdn.jsdelivr.net/pyodide/v{version}/full/pyodide.mjs"
