"""The site's Pyodide lock file: Pyodide's own lock plus entries for the site's wheels, the
packages to preload at kernel start, and the check that the written lock matches its files."""

import json
import urllib.parse

from .common import LOCK_DIR, BuildError, canonical, sha256_of
from .wheels import runtime_requirements, wheel_metadata

#: Loaded while Pyodide boots, in this order of importance. The first group is what the
#: kernel itself needs (it would otherwise ``piplite.install`` them one after the other);
#: the rest is what the lecture imports.
PRELOAD = (
    "micropip",
    "piplite",
    "pyodide-kernel",
    "ipykernel",
    "comm",
    "ipython",
    "jedi",
    "widgetsnbextension",
    "jupyterlab-widgets",
    "ipywidgets",
    "traittypes",
    "ipydatawidgets",
    "pythreejs",
    "rotlib",
)


def lock_closure(lock, names):
    packages = lock["packages"]
    seen, stack = [], [canonical(n) for n in names]
    while stack:
        name = stack.pop()
        if name in seen:
            continue
        if name not in packages:
            raise BuildError(f"{name} is not in the Pyodide lock file")
        seen.append(name)
        stack.extend(canonical(d) for d in packages[name]["depends"])
    return seen


def lock_entry(wheel, file_name):
    name, version, requires, imports = wheel_metadata(wheel)
    return canonical(name), {
        "name": name,
        "version": version,
        "file_name": file_name,
        "install_dir": "site",
        "sha256": sha256_of(wheel),
        "package_type": "package",
        "imports": imports,
        "depends": runtime_requirements(requires),
        "unvendored_tests": False,
    }


def make_lock(base_lock, base_url, site_wheels, ext_wheels):
    """Pyodide's lock with our wheels added; relative Pyodide entries re-based on ``base_url``.

    ``site_wheels`` are in ``pypi/``, ``ext_wheels`` in the kernel extension's folder; both
    file names are relative to the lock's own folder (``static/pyodide-lock/``), which Pyodide
    uses as the base for relative file names.
    """
    lock = json.loads(json.dumps(base_lock))
    for entry in lock["packages"].values():
        if not urllib.parse.urlparse(entry["file_name"]).scheme:
            entry["file_name"] = base_url + entry["file_name"]
    for wheel in site_wheels:
        key, entry = lock_entry(wheel, f"../../pypi/{wheel.name}")
        lock["packages"][key] = entry
    ext_rel = "../../extensions/@jupyterlite/pyodide-kernel-extension/static/pypi/"
    for wheel in ext_wheels:
        key, entry = lock_entry(wheel, ext_rel + wheel.name)
        lock["packages"][key] = entry
    missing = sorted(
        {
            f"{key} needs {dep}"
            for key, entry in lock["packages"].items()
            for dep in entry["depends"]
            if canonical(dep) not in lock["packages"]
        }
    )
    if missing:
        raise BuildError("the Pyodide lock misses dependencies: " + "; ".join(missing))
    return lock


def preload_list(lock, available):
    """PRELOAD minus the packages whose lock closure needs a file that is not ``available``."""
    keep, dropped = [], {}
    for name in PRELOAD:
        absent = [n for n in lock_closure(lock, [name]) if not available(lock["packages"][n])]
        if absent:
            dropped[name] = absent
        else:
            keep.append(name)
    return keep, dropped


def verify_lock(output):
    lock_path = output / LOCK_DIR / "pyodide-lock.json"
    lock = json.loads(lock_path.read_text())
    problems = []
    for key, entry in lock["packages"].items():
        if urllib.parse.urlparse(entry["file_name"]).scheme:
            continue
        path = (lock_path.parent / entry["file_name"]).resolve()
        if not path.is_file():
            continue  # a file a partial (test) Pyodide does not hold; reported by preload_list
        if sha256_of(path) != entry["sha256"]:
            problems.append(f"{key}: sha256 of {path} differs from the lock")
    if problems:
        raise BuildError("inconsistent lock: " + "; ".join(problems))
