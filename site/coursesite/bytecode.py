"""The bytecode step: what the kernel imports when it starts, shipped compiled (``.pyc``).

Pyodide's standard library and the wheels the kernel loads hold Python source only, so each
kernel start compiles every module it imports: several seconds of a student's wait, at every
visit. The build compiles them once with the Python that runs them, Pyodide itself, booted
under Node (``pyodide_compile.mjs`` runs ``pyodide_compile.py``; see there for what is compiled
and how). Without Node (18 or newer) the build still works, ships source only and says so.
"""

import json
import re
import shutil
import subprocess
import tempfile
import urllib.parse
from pathlib import Path

from .common import LOCK_DIR, BuildError, log, run, sha256_of
from .lock import lock_closure

HERE = Path(__file__).resolve().parent
NODE_SCRIPT = HERE / "pyodide_compile.mjs"
NODE_MAJOR = 18  # the oldest Node that Pyodide supports


def find_node():
    """The ``node`` command if it is Node ``NODE_MAJOR`` or newer, else None."""
    node = shutil.which("node") or shutil.which("nodejs")
    if node is None:
        return None
    try:
        out = subprocess.run([node, "--version"], capture_output=True, text=True, timeout=60).stdout
    except (OSError, subprocess.TimeoutExpired):
        return None
    found = re.match(r"v(\d+)\.", out.strip())
    return node if found and int(found.group(1)) >= NODE_MAJOR else None


#: Where a build with a remote Pyodide keeps its own copies of the start-up wheels.
START_WHEELS_DIR = "static/pyodide-start"
PURE_WHEEL = re.compile(r"-py[23.]*(py3)?-none-any\.whl$")


def self_host_start_wheels(output, lock, packages, cache):
    """With Pyodide on a CDN: the pure-Python wheels loaded at start (IPython's closure, micropip…)
    from PyPI at the lock's versions into ``output``, and the lock pointed at them, so that the
    bytecode step can compile them. Compiled packages (numpy) stay on the CDN. Returns their names."""
    from .wheels import pip_download

    hosted = []
    for key in lock_closure(lock, packages):
        entry = lock["packages"][key]
        if not urllib.parse.urlparse(entry["file_name"]).scheme or not PURE_WHEEL.search(entry["file_name"]):
            continue
        wheel = pip_download(entry["name"], entry["version"], cache / "pyodide-pypi")
        (output / START_WHEELS_DIR).mkdir(parents=True, exist_ok=True)
        shutil.copy2(wheel, output / START_WHEELS_DIR / wheel.name)
        # the lock's folder is static/pyodide-lock: its file names are relative to it
        entry["file_name"] = f"../{START_WHEELS_DIR.removeprefix('static/')}/{wheel.name}"
        entry["sha256"] = sha256_of(wheel)
        hosted.append(key)
    return hosted


def start_wheels(output, lock, packages):
    """The site's own copies of the wheels loaded while Pyodide boots: [(lock key, path)]."""
    wheels = []
    for key in lock_closure(lock, packages):
        file_name = lock["packages"][key]["file_name"]
        if urllib.parse.urlparse(file_name).scheme or not file_name.endswith(".whl"):
            continue  # on the CDN (numpy, say): not the site's to rewrite
        path = (output / LOCK_DIR / file_name).resolve()
        if path.is_file():
            wheels.append((key, path))
    return wheels


def compile_start(output, lock, packages, stdlib, core_dir, remote_cache=None):
    """Compile the start-up modules of ``stdlib`` (bytes of python_stdlib.zip) and of the site's
    start wheels in ``output``, in place; the lock's (and piplite indexes') sha256 follow. With
    ``remote_cache`` (Pyodide on a CDN; the download cache) the start wheels are self-hosted first.

    Returns (the compiled stdlib's bytes, a summary for site-build.json); with no usable Node,
    (``stdlib`` unchanged, a summary that says so).
    """
    node = find_node()
    if node is not None and remote_cache is not None:
        hosted = self_host_start_wheels(output, lock, packages, remote_cache)
        log(
            f"bytecode: {len(hosted)} start-up wheels of the remote Pyodide self-hosted in {START_WHEELS_DIR}"
        )
    if node is None:
        log(
            f"no Node.js {NODE_MAJOR}+ on the PATH: the site ships Python source only, and the "
            f"kernel compiles it at every start (install Node.js for bytecode; Debian: nodejs)"
        )
        return stdlib, {"compiled": False, "why": f"no Node.js {NODE_MAJOR}+ at build time"}
    wheels = start_wheels(output, lock, packages)
    with tempfile.TemporaryDirectory(prefix="pyc-") as tmp:
        tmp = Path(tmp)
        (tmp / "stdlib.zip").write_bytes(stdlib)
        job = {
            "core": str(core_dir),
            "stdlib_in": str(tmp / "stdlib.zip"),
            "stdlib_out": str(tmp / "stdlib-pyc.zip"),
            "report": str(tmp / "report.json"),
            "imports": sorted({i for key in packages for i in lock["packages"][key]["imports"]}),
            "wheels": [
                {
                    "src": str(path),
                    "dst": str(tmp / f"{i}-{path.name}"),
                    "imports": lock["packages"][key]["imports"],
                }
                for i, (key, path) in enumerate(wheels)
            ],
        }
        (tmp / "job.json").write_text(json.dumps(job))
        try:
            run([node, NODE_SCRIPT, tmp / "job.json"], timeout=900)
        except BuildError as exc:
            raise BuildError(f"the bytecode step failed (Pyodide under Node): {exc}") from None
        report = json.loads((tmp / "report.json").read_text())
        renamed = {}
        for (key, path), w in zip(wheels, job["wheels"]):
            shutil.copyfile(w["dst"], path)
            lock["packages"][key]["sha256"] = sha256_of(path)
            renamed[path.name] = path
        update_piplite_indexes(output, renamed)
        compiled = (tmp / "stdlib-pyc.zip").read_bytes()
    pyc = sum(report["wheels"].values())
    for name, why in sorted(report["import_failed"].items()):
        log(f"bytecode: import {name} failed under Node ({why}); its wheel is compiled whole")
    log(
        f"bytecode: {report['stdlib_pyc']} standard-library modules and {pyc} modules of "
        f"{len(wheels)} wheels compiled for the kernel's start"
    )
    summary = {
        "compiled": True,
        "stdlib_pyc": report["stdlib_pyc"],
        "wheel_pyc": pyc,
        "wheels": len(wheels),
        "import_failed": sorted(report["import_failed"]),
    }
    return compiled, summary


def update_piplite_indexes(output, wheels):
    """Every piplite index (``all.json``) of ``output`` that lists one of ``wheels`` ({file name:
    path}) gets its new digests and size, so that ``%pip install`` accepts the rewritten file."""
    import hashlib

    for index in output.rglob("pypi/all.json"):
        data = json.loads(index.read_text())
        changed = False
        for releases in (p.get("releases", {}) for p in data.values() if isinstance(p, dict)):
            for files in releases.values():
                for f in files:
                    path = wheels.get(f.get("filename"))
                    if path is None:
                        continue
                    body = path.read_bytes()
                    md5 = hashlib.md5(body).hexdigest()
                    f["digests"] = {"md5": md5, "sha256": hashlib.sha256(body).hexdigest()}
                    f["md5_digest"], f["size"] = md5, len(body)
                    changed = True
        if changed:
            index.write_text(json.dumps(data, indent=2, sort_keys=True))
