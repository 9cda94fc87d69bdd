"""Start-up progress and warm starts: what the page code ``site/course/startup.js`` needs to say
"loading Python", "packages n of m", "starting the kernel", and to keep the kernel's files in
the browser.

The build writes, into ``static/course/``:

- ``startup.json``, the start-up plan: every file Pyodide fetches while the kernel boots (its
  wasm, standard library and lock file: the "core"; and one file per package of the lock
  closure of ``loadPyodideOptions.packages``: the "packages", m of them), each with a cache key
  that changes when its content does (the lock's sha256, or Pyodide's version for Pyodide's own
  immutable files). Plus the name of JupyterLite's kernel worker script and of ours, and how
  long a step may go without a new file before the notice says so (``quiet_s``, ``stalled_s``).
- ``worker/kernel-files.js`` (copied from ``site/course/worker/``): a shim for the kernel's worker
  that reports those fetches to the page and keeps the files in Cache Storage.
- ``worker/kernel-worker.js`` (generated): the module the page starts instead of JupyterLite's
  ``comlink.worker.<hash>.js``: it imports the shim, then JupyterLite's worker unchanged.

Without these (or if JupyterLite's worker is not found), the page still shows the coarse steps
from the kernel's status.
"""

import hashlib
import json
import posixpath
import shutil
import urllib.parse

from .common import SITE, BuildError, log, pyodide_cdn_url, sha256_of
from .course import COURSE_DIR
from .lock import lock_closure

WORKER_SOURCES = SITE / "course" / "worker"  # a subfolder: course.py loads only site/course/*.js
SHIM = "kernel-files.js"
WORKER_MODULE = "kernel-worker.js"
PLAN = "startup.json"
KERNEL_STATIC = "extensions/@jupyterlite/pyodide-kernel-extension/static"
#: Pyodide's own files, in the folder of its pyodide.mjs, fetched while it boots (pyodide.mjs and
#: pyodide.asm.mjs are module imports, which a worker's fetch() does not see).
PYODIDE_CORE = ("pyodide.asm.wasm",)
#: The name of the Cache Storage cache (startup.js adds the site's path: one per site).
CACHE_NAME = "course-kernel-files-v1"
#: Seconds without a new file in a step before the notice says "Still loading" (an info), and
#: before it warns with what to check (never an error). startup.js falls back to the same numbers
#: without a plan; a plan may set others (the tests do, to wait seconds rather than minutes).
QUIET_S = 20
STALLED_S = 90


def site_path(file_name, base):
    """A lock ``file_name`` (relative to the lock's folder ``base``, or absolute) as a URL
    relative to the site's root, or absolute."""
    if urllib.parse.urlparse(file_name).scheme:
        return file_name
    path = posixpath.normpath(posixpath.join(base, file_name))
    if path.startswith("../"):
        raise BuildError(f"lock file name {file_name} points outside the site")
    return path


def kernel_worker(output):
    """JupyterLite's kernel worker script (``comlink.worker.<hash>.js``), or None."""
    found = sorted((output / KERNEL_STATIC).glob("comlink.worker.*.js"))
    if len(found) != 1:
        log(
            f"start-up progress: {len(found)} comlink.worker.*.js in {KERNEL_STATIC} (expected one); "
            f"the page shows the kernel's coarse steps only"
        )
        return None
    return found[0]


def startup_plan(output, lock, settings, version, worker=None):
    """The plan (see the module's doc) for a site whose kernel settings are ``settings``."""
    options = settings.get("loadPyodideOptions", {})
    core = [{"url": f"pyodide:{name}", "key": f"pyodide-{version}"} for name in PYODIDE_CORE]
    stdlib = options.get("stdLibURL")
    if stdlib:
        path = stdlib.removeprefix("./")
        core.append({"url": path, "key": "sha256-" + sha256_of(output / path)})
    else:
        core.append({"url": "pyodide:python_stdlib.zip", "key": f"pyodide-{version}"})
    packages = []
    lock_url = options.get("lockFileURL")
    if lock_url:
        lock_path = lock_url.removeprefix("./")
        core.append({"url": lock_path, "key": "sha256-" + sha256_of(output / lock_path)})
        base = posixpath.dirname(lock_path)
        for name in lock_closure(lock, options.get("packages", [])):
            entry = lock["packages"][name]
            packages.append(
                {
                    "name": entry["name"],
                    "url": site_path(entry["file_name"], base),
                    "key": "sha256-" + entry["sha256"],
                }
            )
    else:
        core.append({"url": "pyodide:pyodide-lock.json", "key": f"pyodide-{version}"})
    plan = {
        "pyodide_version": version,
        # the kernel's own default when the settings name no pyodideUrl (the CDN)
        "pyodide_url": settings.get("pyodideUrl") or pyodide_cdn_url(version),
        "cache": CACHE_NAME,
        "quiet_s": QUIET_S,
        "stalled_s": STALLED_S,
        "core": core,
        "packages": packages,
        "worker": None,
    }
    if worker is not None:
        plan["worker"] = {"replaces": worker.name, "url": worker_url(output)}
    return plan


def digest(path):
    return hashlib.sha256(path.read_bytes()).hexdigest()[:12]


def worker_url(output):
    module = output / COURSE_DIR / "worker" / WORKER_MODULE
    return f"{COURSE_DIR}/worker/{WORKER_MODULE}?v={digest(module)}"


def write_worker(output, worker):
    """The shim and the generated worker module, into static/course/worker/."""
    dest = output / COURSE_DIR / "worker"
    dest.mkdir(parents=True, exist_ok=True)
    shutil.copy2(WORKER_SOURCES / SHIM, dest / SHIM)
    original = posixpath.relpath(f"{KERNEL_STATIC}/{worker.name}", f"{COURSE_DIR}/worker")
    (dest / WORKER_MODULE).write_text(
        "// Written by site/coursesite/progress.py: the Pyodide kernel's worker as JupyterLite builds\n"
        "// it, after the course's shim (start-up progress, kernel files kept in the browser).\n"
        "// Static imports, evaluated in this order before the worker handles any message.\n"
        f"import './{SHIM}?v={digest(dest / SHIM)}';\n"
        f"import '{original}';\n"
    )


def add_startup_plan(output, lock, settings, version):
    """The build step: the worker shim and startup.json; returns the plan."""
    worker = kernel_worker(output)
    if worker is not None:
        write_worker(output, worker)
    plan = startup_plan(output, lock, settings, version, worker)
    (output / COURSE_DIR).mkdir(parents=True, exist_ok=True)
    (output / COURSE_DIR / PLAN).write_text(json.dumps(plan, indent=1))
    log(
        f"start-up plan: {len(plan['core'])} Pyodide files, {len(plan['packages'])} package files, "
        f"worker hook {'on' if worker else 'off'}"
    )
    return plan
