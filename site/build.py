#!/usr/bin/env python
"""Build the course's JupyterLite site into site/_output.

    .venv/bin/python site/build.py                      # deployable site, Pyodide from its CDN
    .venv/bin/python site/build.py --pyodide-tarball pyodide-314.0.6.tar.bz2   # self-hosted Pyodide
    .venv/bin/python site/build.py --pyodide-dir /srv/pyodide                 # self-hosted Pyodide
    .venv/bin/python site/build.py --offline-test-pyodide                     # core-only Pyodide for tests

What the site holds (see site/README.md for why each piece is there):

- JupyterLab and Jupyter Notebook interfaces (apps ``lab``, ``tree``, ``notebooks``) with the
  federated extensions of the venv: the Pyodide kernel, @jupyter-widgets/jupyterlab-manager,
  jupyter-threejs and jupyterlab-datawidgets. Contents: every file of ``notebooks/``.
  The root ``index.html`` opens the index notebook (``notebooks/00-*.ipynb``) in JupyterLab.
- Kernel-side wheels in the site's piplite index (``pypi/all.json``): rotlib, built from this
  repository, and ipywidgets, comm, jupyterlab_widgets, widgetsnbextension, pythreejs,
  ipydatawidgets and traittypes at the versions installed in this venv (pinned by pyproject).
  Their front-end assets (JavaScript, source maps, ``share/jupyter`` data) are stripped from the
  kernel copies: the browser gets them from the federated extensions instead.
- A Pyodide lock file (``static/pyodide-lock/pyodide-lock.json``): Pyodide's own lock plus entries
  for those wheels and for the kernel's piplite/pyodide-kernel wheels. The kernel setting
  ``loadPyodideOptions`` points Pyodide at it (``lockFileURL``) and names every package to load
  while Pyodide boots (``packages``): that is what preinstalls rotlib, ipywidgets and pythreejs,
  so no notebook needs ``%pip install``. ``disablePyPIFallback`` is on: nothing comes from PyPI at
  run time.
- A kernel start-up step (``static/pyodide-stdlib/python_stdlib.zip``, ``loadPyodideOptions.stdLibURL``):
  Pyodide's standard library plus a ``sitecustomize`` that keeps the browser's drive, the
  kernel's working directory, off ``sys.path`` until the kernel exists, so that its start makes
  no synchronous /api/drive request (see STARTUP_SITECUSTOMIZE and site/README.md).
- No source maps anywhere in the output.

Downloads (PyPI wheels, the npm ``pyodide`` package) are cached in site/.cache.
"""

import argparse
import base64
import csv
import hashlib
import html
import importlib.metadata
import io
import json
import os
import re
import shutil
import subprocess
import sys
import tarfile
import tempfile
import urllib.parse
import zipfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SITE = REPO / "site"
DEFAULT_OUTPUT = SITE / "_output"
DEFAULT_CACHE = SITE / ".cache"
NOTEBOOKS = REPO / "notebooks"

KERNEL_PLUGIN = "@jupyterlite/pyodide-kernel-extension:kernel"
LOCK_DIR = "static/pyodide-lock"          # where the custom lock goes, relative to the output
APPS = ("lab", "tree", "notebooks")

#: Kernel-side Python packages shipped with the site, besides rotlib. Versions are the ones
#: installed in this venv, i.e. pinned by pyproject.toml / .ci/constraints.txt.
KERNEL_PACKAGES = (
    "comm",
    "ipywidgets",
    "jupyterlab_widgets",
    "widgetsnbextension",
    "traittypes",
    "ipydatawidgets",
    "pythreejs",
)

#: Loaded while Pyodide boots, in this order of importance. The first group is what the
#: kernel itself needs (it would otherwise ``piplite.install`` them one after the other);
#: the rest is what the lecture imports.
PRELOAD = (
    "micropip", "piplite", "pyodide-kernel", "ipykernel", "comm", "ipython", "jedi",
    "widgetsnbextension", "jupyterlab-widgets", "ipywidgets",
    "traittypes", "ipydatawidgets", "pythreejs", "rotlib",
)

#: Files of a kernel-side wheel the kernel never reads: front-end bundles and their maps
#: (served by the federated extensions) and ``*.data/`` (share/jupyter, etc/jupyter).
STRIP_PATTERNS = (
    re.compile(r"^[^/]+\.data/"),
    re.compile(r"\.js(\.map)?$"),
    re.compile(r"\.mjs$"),
    re.compile(r"\.css$"),
    re.compile(r"\.js\.LICENSE\.txt$"),
    re.compile(r"\.map$"),
)

#: Environment markers of the Pyodide runtime, to read a wheel's Requires-Dist.
PYODIDE_MARKERS = {
    "sys_platform": "emscripten",
    "platform_system": "Emscripten",
    "os_name": "posix",
    "platform_machine": "wasm32",
    "implementation_name": "cpython",
    "platform_python_implementation": "CPython",
    "extra": "",
}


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


# --------------------------------------------------------------------------- versions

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


# --------------------------------------------------------------------------- wheels

def wheel_metadata(path):
    """(name, version, requires, top-level import names) of a wheel."""
    with zipfile.ZipFile(path) as z:
        names = z.namelist()
        meta_name = next(n for n in names if re.match(r"^[^/]+\.dist-info/METADATA$", n))
        meta = z.read(meta_name).decode("utf-8")
        top_level_name = meta_name.replace("METADATA", "top_level.txt")
        top = None
        if top_level_name in names:
            top = [t.strip() for t in z.read(top_level_name).decode().splitlines() if t.strip()]
    headers = {}
    requires = []
    for line in meta.split("\n\n", 1)[0].splitlines():
        if ":" not in line or line.startswith(" "):
            continue
        key, value = line.split(":", 1)
        if key == "Requires-Dist":
            requires.append(value.strip())
        else:
            headers.setdefault(key, value.strip())
    if not top:
        top = sorted({
            n.split("/")[0].removesuffix(".py")
            for n in names
            if not n.split("/")[0].endswith((".dist-info", ".data"))
            and (n.endswith(".py") or "/" in n)
        })
    return headers["Name"], headers["Version"], requires, top


def runtime_requirements(requires):
    """Canonical names of the Requires-Dist that apply in Pyodide (no extras)."""
    from packaging.requirements import Requirement

    out = []
    for spec in requires:
        req = Requirement(spec)
        if req.marker is not None and not req.marker.evaluate(PYODIDE_MARKERS):
            continue
        out.append(canonical(req.name))
    return out


def find_cached_wheel(directory, dist, version):
    want = canonical(dist)
    for whl in sorted(Path(directory).glob("*.whl")):
        parts = whl.name.split("-")
        if canonical(parts[0]) == want and parts[1] == version:
            return whl
    return None


def pip_download(dist, version, dest):
    """A pure-Python wheel of dist==version from PyPI, cached in dest."""
    dest.mkdir(parents=True, exist_ok=True)
    cached = find_cached_wheel(dest, dist, version)
    if cached:
        return cached
    # The wheels are for the Pyodide kernel: judge Requires-Python by its Python, not ours.
    from jupyterlite_pyodide_kernel.constants import PYODIDE_PYTHON_VERSION

    run([sys.executable, "-m", "pip", "download", "--quiet", "--no-deps", "--only-binary=:all:",
         "--python-version", PYODIDE_PYTHON_VERSION, "--dest", dest, f"{dist}=={version}"])
    found = find_cached_wheel(dest, dist, version)
    if not found:
        raise BuildError(f"pip download of {dist}=={version} produced no wheel in {dest}")
    return found


def slim_wheel(src, dest_dir):
    """Copy of wheel ``src`` without the files only a browser front end reads.

    Keeps the file name (the distribution and version are unchanged) and rewrites RECORD so the
    wheel stays valid for micropip. Returns ``src`` itself when nothing would be stripped.
    """
    with zipfile.ZipFile(src) as z:
        infos = z.infolist()
        dropped = [i for i in infos if any(p.search(i.filename) for p in STRIP_PATTERNS)]
        if not dropped:
            return src
        record_name = next(i.filename for i in infos if i.filename.endswith(".dist-info/RECORD"))
        dest = Path(dest_dir) / Path(src).name
        dropped_names = {i.filename for i in dropped}
        rows = []
        with zipfile.ZipFile(dest, "w", compression=zipfile.ZIP_DEFLATED) as out:
            for info in infos:
                if info.filename in dropped_names or info.filename == record_name:
                    continue
                data = z.read(info.filename)
                out.writestr(info, data, compress_type=zipfile.ZIP_DEFLATED)
                digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=")
                rows.append((info.filename, "sha256=" + digest.decode(), str(len(data))))
            rows.append((record_name, "", ""))
            buf = io.StringIO()
            csv.writer(buf, lineterminator="\n").writerows(rows)
            out.writestr(z.getinfo(record_name), buf.getvalue(), compress_type=zipfile.ZIP_DEFLATED)
    return dest


def source_digest(paths):
    h = hashlib.sha256()
    for p in sorted(paths):
        h.update(str(p.relative_to(REPO)).encode())
        h.update(p.read_bytes())
    return h.hexdigest()[:16]


def build_rotlib_wheel(cache):
    """rotlib as a wheel, built from a clean copy of the repository's sources (cached by hash)."""
    sources = [p for p in (REPO / "rotlib").rglob("*.py") if "__pycache__" not in p.parts]
    extra = [REPO / "pyproject.toml"] + [p for p in (REPO / "README.md", REPO / "LICENSE") if p.exists()]
    digest = source_digest(sources + extra)
    out_dir = cache / "rotlib" / digest
    wheels = sorted(out_dir.glob("rotlib-*.whl"))
    if wheels:
        log(f"rotlib wheel (cached, sources {digest}): {wheels[0].name}")
        return wheels[0]
    with tempfile.TemporaryDirectory(prefix="rotlib-src-") as tmp:
        tmp = Path(tmp)
        for p in extra:
            shutil.copy2(p, tmp / p.name)
        shutil.copytree(REPO / "rotlib", tmp / "rotlib",
                        ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        run([sys.executable, "-m", "build", "--wheel", "--outdir", out_dir, tmp])
    wheels = sorted(out_dir.glob("rotlib-*.whl"))
    if len(wheels) != 1 or not wheels[0].name.endswith("-py3-none-any.whl"):
        raise BuildError(f"expected one pure-Python rotlib wheel in {out_dir}, found {wheels}")
    log(f"rotlib wheel: {wheels[0].name}")
    return wheels[0]


def collect_kernel_wheels(cache, work):
    """Slimmed copies of the kernel-side wheels (and rotlib's), in ``work``."""
    work.mkdir(parents=True, exist_ok=True)
    wheels = []
    for dist in KERNEL_PACKAGES:
        version = installed_version(dist)
        original = pip_download(dist, version, cache / "pypi")
        wheels.append(slim_wheel(original, work))
    rotlib = build_rotlib_wheel(cache)
    wheels.append(Path(shutil.copy2(rotlib, work / rotlib.name)))
    for w in wheels:
        if w.parent != work:
            shutil.copy2(w, work / w.name)
    return sorted(work / w.name for w in wheels)


# --------------------------------------------------------------------------- pyodide

#: Subresource Integrity of the npm package ``pyodide`` per version (``npm view pyodide@V dist.integrity``).
#: Every tarball, fetched by npm or by this script, must match before anything is read from it.
NPM_INTEGRITY = {
    "314.0.6": "sha512-BKDTJyIqFxC4BExLqeRS3f5xvXZIjOt8C3zGLN/Cc7tFxSwvKVhVkchQQ2AGLOtR4YrVOIFxbV8poyDOOmWwxQ==",
}


def sri_of(path, algorithm="sha512"):
    """The Subresource Integrity string (``sha512-<base64>``) of a file."""
    h = hashlib.new(algorithm)
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return f"{algorithm}-{base64.b64encode(h.digest()).decode()}"


def integrity_ok(path, version):
    expected = NPM_INTEGRITY.get(version)
    if expected is None:
        raise BuildError(f"no pinned integrity for the npm package pyodide@{version}: add "
                         f"`npm view pyodide@{version} dist.integrity` to NPM_INTEGRITY in site/build.py")
    return sri_of(path, expected.split("-", 1)[0]) == expected


def npm_registry():
    """The npm registry to fetch from without npm: $NPM_CONFIG_REGISTRY, else a ``registry=`` line
    of the project's or the user's .npmrc (the same settings npm reads)."""
    for var in ("NPM_CONFIG_REGISTRY", "npm_config_registry"):
        if os.environ.get(var):
            return os.environ[var].rstrip("/") + "/"
    for rc in (REPO / ".npmrc", Path.home() / ".npmrc"):
        if rc.is_file():
            m = re.search(r"^\s*registry\s*=\s*(\S+)", rc.read_text(), re.M)
            if m:
                return m.group(1).rstrip("/") + "/"
    return None


def fetch_npm_tarball(name, version, dest, registry):
    """Download ``name@version`` from an npm registry the way npm does (``<registry><name>/-/<name>-<v>.tgz``)."""
    import urllib.request

    url = urllib.parse.urljoin(registry, f"{name}/-/{name}-{version}.tgz")
    log(f"fetching {url} (no npm needed) ...")
    tmp = dest.with_suffix(".part")
    try:
        with urllib.request.urlopen(url, timeout=120) as r, open(tmp, "wb") as f:
            shutil.copyfileobj(r, f)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise BuildError(f"could not fetch {url}: {exc}. Check the network, set NPM_CONFIG_REGISTRY, "
                         "or pass --pyodide-dir/--pyodide-tarball") from exc
    tmp.replace(dest)


def npm_pyodide_tarball(version, cache):
    """The npm package ``pyodide@version`` (core files and pyodide-lock.json), cached and integrity-checked.

    With npm on the PATH, ``npm pack`` fetches it; without, this script downloads it from the npm
    registry itself (:func:`npm_registry`). Either way it must match :data:`NPM_INTEGRITY`.
    """
    dest = cache / "npm"
    dest.mkdir(parents=True, exist_ok=True)
    tgz = dest / f"pyodide-{version}.tgz"
    if tgz.exists() and not integrity_ok(tgz, version):
        log(f"{tgz} does not match its pinned integrity; fetching it again")
        tgz.unlink()
    if not tgz.exists():
        npm = shutil.which("npm")
        registry = None if npm else npm_registry()
        if npm:
            run([npm, "pack", f"pyodide@{version}", "--pack-destination", dest, "--silent"])
        elif registry:
            fetch_npm_tarball("pyodide", version, tgz, registry)
        else:
            raise BuildError("fetching the npm package 'pyodide' needs npm or an npm registry: set "
                             "NPM_CONFIG_REGISTRY (or a registry= line in .npmrc), install Node.js/npm, "
                             "or pass --pyodide-dir/--pyodide-tarball")
    if not tgz.exists():
        raise BuildError(f"npm pack pyodide@{version} did not produce {tgz}")
    if not integrity_ok(tgz, version):
        got = sri_of(tgz)
        tgz.unlink()
        raise BuildError(f"the npm package pyodide@{version} failed its integrity check: expected "
                         f"{NPM_INTEGRITY[version]}, got {got}; the file was removed")
    return tgz


def read_npm_lock(version, cache):
    with tarfile.open(npm_pyodide_tarball(version, cache)) as t:
        lock = json.load(t.extractfile("package/pyodide-lock.json"))
        pkg = json.load(t.extractfile("package/package.json"))
    if pkg["version"] != version:
        raise BuildError(f"npm package pyodide is {pkg['version']}, expected {version}")
    return lock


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


#: The files of the npm package ``pyodide`` a module worker needs (no classic pyodide.js, maps, docs).
OFFLINE_CORE_FILES = ("pyodide.mjs", "pyodide.asm.mjs", "pyodide.asm.wasm", "python_stdlib.zip",
                      "pyodide-lock.json")


def prepare_offline_pyodide(version, cache, start_packages):
    """A Pyodide 'distribution' that boots without the CDN: core + pure wheels from PyPI.

    The core files come from the npm package ``pyodide`` at the kernel's version. The pure-Python
    wheels the kernel loads at start-up (the lock closure of ``start_packages``) come from PyPI at
    the lock's versions; Pyodide rebuilds its wheels, so their sha256 entries in
    ``pyodide-lock.json`` are rewritten for the PyPI files. Compiled packages (numpy) are not
    obtainable this way and stay absent. Returns the directory.
    """
    out = cache / "pyodide-offline" / version
    stamp = out.parent / f"{version}.complete"
    if stamp.exists():
        return out
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    with tarfile.open(npm_pyodide_tarball(version, cache)) as t:
        for member in t.getmembers():
            name = member.name.removeprefix("package/")
            if member.isfile() and name in OFFLINE_CORE_FILES:
                with t.extractfile(member) as f:
                    (out / name).write_bytes(f.read())
    lock_path = out / "pyodide-lock.json"
    lock = json.loads(lock_path.read_text())
    for name in lock_closure(lock, start_packages):
        entry = lock["packages"][name]
        if not re.search(r"-py[23.]*(py3)?-none-any\.whl$", entry["file_name"]):
            raise BuildError(f"{name} ({entry['file_name']}) is not a pure-Python wheel; the offline "
                             f"test Pyodide can only hold wheels from PyPI")
        whl = pip_download(entry["name"], entry["version"], cache / "pyodide-pypi")
        shutil.copy2(whl, out / whl.name)
        entry["file_name"] = whl.name
        entry["sha256"] = sha256_of(whl)
    lock_path.write_text(json.dumps(lock, indent=2))
    stamp.write_text("ok\n")
    return out


def extract_pyodide_tarball(tarball, cache):
    """Unpack a Pyodide distribution tarball (.tar.bz2/.tar.gz/.tgz) into the cache."""
    tarball = Path(tarball).resolve()
    if not tarball.is_file():
        raise BuildError(f"--pyodide-tarball: {tarball} is not a file")
    # one slot per tarball name, re-extracted when the file changes
    key = f"{tarball}:{tarball.stat().st_size}:{tarball.stat().st_mtime_ns}"
    dest = cache / "pyodide-dist" / tarball.name
    stamp = dest.parent / f"{dest.name}.complete"
    if not stamp.exists() or stamp.read_text() != key:
        if dest.exists():
            shutil.rmtree(dest)
        stamp.unlink(missing_ok=True)
        dest.mkdir(parents=True)
        log(f"extracting {tarball} ...")
        with tarfile.open(tarball) as t:
            try:
                t.extractall(dest, filter="data")
            except TypeError:  # Python < 3.11.4 has no extraction filters
                t.extractall(dest)
        stamp.write_text(key)
    return find_pyodide_root(dest, f"--pyodide-tarball {tarball}")


def find_pyodide_root(directory, what):
    directory = Path(directory).resolve()
    for candidate in [directory, *sorted(p.parent for p in directory.rglob("pyodide.mjs"))]:
        if (candidate / "pyodide.mjs").is_file() and (candidate / "pyodide-lock.json").is_file():
            return candidate
    raise BuildError(f"{what}: no directory with pyodide.mjs and pyodide-lock.json in {directory} "
                     f"(expected a Pyodide distribution, e.g. pyodide-<version>.tar.bz2 from the "
                     f"Pyodide releases)")


def check_distribution_version(root, version):
    mjs = (root / "pyodide.mjs").read_text(errors="replace")
    found = re.search(r'var \w+="(\d+\.\d+\.\d+[^"]*)"', mjs)
    if found and found.group(1) != version:
        raise BuildError(f"the Pyodide distribution in {root} is version {found.group(1)}, but "
                         f"jupyterlite-pyodide-kernel {installed_version('jupyterlite-pyodide-kernel')} "
                         f"targets {version}")


# --------------------------------------------------------------------------- kernel start

#: Where the build puts Pyodide's standard library with our ``sitecustomize`` (``stdLibURL``).
STDLIB_DIR = "static/pyodide-stdlib"

#: Environment of the kernel's Python (``loadPyodideOptions.env``): with PYTHONSAFEPATH, IPython's
#: shell does not add the working directory to sys.path a second time (STARTUP_SITECUSTOMIZE puts
#: Pyodide's own entry back once the kernel exists).
STARTUP_ENV = {"PYTHONSAFEPATH": "1"}

#: Run by Python's ``site`` when Pyodide starts, before the kernel mounts the drive.
STARTUP_SITECUSTOMIZE = '''\
"""Course site, written by site/build.py (see site/README.md, "Kernel start").

JupyterLite's Pyodide kernel mounts the browser's files at /drive and chdir()s there before it
imports piplite, IPython and pyodide_kernel. Pyodide puts '' (the working directory) first on
sys.path, and on that file system every stat and directory listing is a synchronous request to
the page (/api/drive): about 100 of them while the kernel starts (one per top-level import, one
per importlib.metadata look-up, a listing of the folder). So, from the first import in /drive
until pyodide_kernel has made its kernel, sys.path holds a stand-in for '' that finds nothing;
at the first import after that, '' is back in its place and searched as before: a student's own
.py next to the notebook imports as in any Python.
"""

import os
import sys

_DRIVE = "/drive"                                  # where the kernel mounts the browser's files
_STAND_IN = "/.cwd-while-the-kernel-starts"        # in sys.path instead of '' meanwhile


def _kernel_ready():
    kernel = sys.modules.get("pyodide_kernel")
    return kernel is not None and hasattr(kernel, "kernel_instance")


def _cwd_finder():
    """What Python's PathFinder uses for '': the finder of the working directory."""
    path = os.getcwd()
    if path not in sys.path_importer_cache:
        finder = None
        for hook in sys.path_hooks:
            try:
                finder = hook(path)
                break
            except ImportError:
                continue
        sys.path_importer_cache[path] = finder
    return sys.path_importer_cache[path]


class _WhileTheKernelStarts:
    """Finder of /drive and of the stand-in: finds nothing until the kernel is ready."""

    @staticmethod
    def _settle():
        """The cwd finder once the kernel is ready ('' back in sys.path), else None."""
        if sys.path_importer_cache.get(_DRIVE) is _WhileTheKernelStarts:
            del sys.path_importer_cache[_DRIVE]
            if "" in sys.path and os.getcwd() == _DRIVE:
                # the first import in the drive: '' makes way for the stand-in (same length,
                # so PathFinder's loop over sys.path, at this entry now, is not disturbed)
                sys.path[sys.path.index("")] = _STAND_IN
                sys.path_importer_cache[_STAND_IN] = _WhileTheKernelStarts
        if not _kernel_ready():
            return None
        if _STAND_IN in sys.path:
            sys.path[sys.path.index(_STAND_IN)] = ""
        sys.path_importer_cache.pop(_STAND_IN, None)
        return _cwd_finder()

    @classmethod
    def find_spec(cls, fullname, target=None):
        finder = cls._settle()
        return finder.find_spec(fullname, target) if finder is not None else None

    @classmethod
    def iter_modules(cls, prefix=""):  # pkgutil, e.g. IPython's completion of `import `
        finder = cls._settle()
        if finder is not None:
            import pkgutil

            yield from pkgutil.iter_importer_modules(finder, prefix)

    @staticmethod
    def invalidate_caches():
        pass


sys.path_importer_cache[_DRIVE] = _WhileTheKernelStarts
'''


def pyodide_stdlib_zip(local_root, version, cache):
    """The bytes of ``python_stdlib.zip`` of the Pyodide the site uses: the self-hosted
    distribution's, else the (integrity-checked) npm package's of the same version."""
    if local_root:
        return (local_root / "python_stdlib.zip").read_bytes()
    with tarfile.open(npm_pyodide_tarball(version, cache)) as t:
        return t.extractfile("package/python_stdlib.zip").read()


def write_startup_stdlib(stdlib, dest):
    """Pyodide's standard library zip plus our ``sitecustomize.py`` (STARTUP_SITECUSTOMIZE)."""
    dest.parent.mkdir(parents=True, exist_ok=True)
    dest.write_bytes(stdlib)
    with zipfile.ZipFile(dest, "a", compression=zipfile.ZIP_DEFLATED) as z:
        if "sitecustomize.py" in z.namelist():
            raise BuildError("Pyodide's python_stdlib.zip has a sitecustomize.py of its own; "
                             "site/build.py's start-up step would replace it: merge them first")
        info = zipfile.ZipInfo("sitecustomize.py", date_time=(2020, 1, 1, 0, 0, 0))
        info.external_attr = 0o644 << 16
        z.writestr(info, STARTUP_SITECUSTOMIZE, compress_type=zipfile.ZIP_DEFLATED)
    return dest


# --------------------------------------------------------------------------- lock

def kernel_extension_wheels():
    """The piplite, pyodide-kernel, ipykernel (shim) wheels shipped inside the kernel extension."""
    from jupyter_core.paths import ENV_JUPYTER_PATH

    for base in ENV_JUPYTER_PATH:
        pypi = Path(base) / "labextensions" / "@jupyterlite" / "pyodide-kernel-extension" / "static" / "pypi"
        if pypi.is_dir():
            return pypi, {canonical(w.name.split("-")[0]): w for w in pypi.glob("*.whl")
                          if not w.name.startswith("widgetsnbextension-")}
    raise BuildError("the @jupyterlite/pyodide-kernel-extension labextension is not installed in this venv")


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
    missing = sorted({
        f"{key} needs {dep}"
        for key, entry in lock["packages"].items()
        for dep in entry["depends"]
        if canonical(dep) not in lock["packages"]
    })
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


# --------------------------------------------------------------------------- site

def index_notebook(contents):
    notebooks = sorted(p.name for p in Path(contents).glob("*.ipynb"))
    if not notebooks:
        return None
    index = [n for n in notebooks if n.startswith("00")]
    return (index or notebooks)[0]


ROOT_INDEX = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{title}</title>
<meta name="viewport" content="width=device-width, initial-scale=1">
<link rel="icon" type="image/x-icon" href="./lab/favicon.ico">
<!-- The apps' config-utils.js read this root configuration: keep it. -->
<script id="jupyter-config-data" type="application/json" data-jupyter-lite-root=".">
{config}
</script>
<noscript><meta http-equiv="refresh" content="0; url={lab_url}"></noscript>
<script>window.location.replace({lab_url_js});</script>
</head>
<body>
<p>Opening the course in JupyterLab&hellip;</p>
<ul>
<li><a href="{lab_url}">JupyterLab</a></li>
<li><a href="{tree_url}">Jupyter Notebook</a></li>
</ul>
</body>
</html>
"""


def write_root_index(output, notebook, title):
    """Root page: opens the index notebook in JupyterLab (JupyterLite's own page opens the
    bare appUrl). The root ``#jupyter-config-data`` script, which the apps read, is kept."""
    index = output / "index.html"
    original = index.read_text()
    found = re.search(r'<script id="jupyter-config-data"[^>]*>(.*?)</script>', original, re.S)
    if not found:
        raise BuildError(f"{index} has no #jupyter-config-data script; jupyterlite-core changed?")
    config = json.dumps(json.loads(found.group(1)))
    if notebook:
        lab_url = "./lab/index.html?path=" + urllib.parse.quote(notebook)
    else:
        lab_url = "./lab/index.html"
    index.write_text(ROOT_INDEX.format(
        title=html.escape(title), config=config, lab_url=html.escape(lab_url),
        lab_url_js=json.dumps(lab_url), tree_url="./tree/index.html"))


def fix_extension_paths(output):
    """pythreejs' package.json was written on Windows: 'static\\\\remoteEntry...'; use '/'."""
    for cfg in [output / "jupyter-lite.json", *(output / a / "jupyter-lite.json" for a in APPS)]:
        if not cfg.exists():
            continue
        data = json.loads(cfg.read_text())
        exts = data.get("jupyter-config-data", {}).get("federated_extensions", [])
        changed = False
        for ext in exts:
            for key in ("load", "extension", "style"):
                if isinstance(ext.get(key), str) and "\\" in ext[key]:
                    ext[key] = ext[key].replace("\\", "/")
                    changed = True
        if changed:
            cfg.write_text(json.dumps(data, indent=2, sort_keys=True))


def remove_source_maps(output):
    maps = list(output.rglob("*.map"))
    for m in maps:
        m.unlink()
    return len(maps)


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


def prepare_output(output):
    output = Path(output).resolve()
    if output.exists():
        if any(output.iterdir()) and not (output / "jupyter-lite.json").exists():
            raise BuildError(f"refusing to delete {output}: it is not empty and not a JupyterLite build")
        shutil.rmtree(output)
    return output


def build(args):
    cache = Path(args.cache_dir).resolve()
    cache.mkdir(parents=True, exist_ok=True)
    contents = Path(args.contents).resolve()
    if not contents.is_dir():
        raise BuildError(f"--contents: {contents} is not a directory")
    output = prepare_output(args.output_dir)
    version = pyodide_version()
    log(f"jupyterlite-core {installed_version('jupyterlite-core')}, jupyterlite-pyodide-kernel "
        f"{installed_version('jupyterlite-pyodide-kernel')} -> Pyodide {version}")

    with tempfile.TemporaryDirectory(prefix="lite-", dir=cache) as tmp:
        lite = Path(tmp)
        site_wheels = collect_kernel_wheels(cache, lite / "wheels")
        ext_dir, ext_wheels = kernel_extension_wheels()

        # Which Pyodide: remote (CDN or --pyodide-url) or a local one in lite/static/pyodide.
        local_root = None
        if args.offline_test_pyodide:
            start = [n for n in PRELOAD if n in ("micropip", "ipython", "jedi")]
            local_root = prepare_offline_pyodide(version, cache, start)
        elif args.pyodide_dir:
            local_root = find_pyodide_root(args.pyodide_dir, f"--pyodide-dir {args.pyodide_dir}")
        elif args.pyodide_tarball:
            local_root = extract_pyodide_tarball(args.pyodide_tarball, cache)

        settings = {"disablePyPIFallback": not args.allow_pypi}
        if local_root:
            check_distribution_version(local_root, version)
            (lite / "static").mkdir()
            (lite / "static" / "pyodide").symlink_to(local_root, target_is_directory=True)
            base_lock = json.loads((local_root / "pyodide-lock.json").read_text())
            base_url = "../pyodide/"
            def available(entry):
                fn = entry["file_name"]
                return fn.startswith("../../") or (local_root / fn.removeprefix(base_url)).is_file()
            log(f"self-hosted Pyodide from {local_root}")
        else:
            pyodide_url = args.pyodide_url or pyodide_cdn_url(version)
            if not pyodide_url.endswith(".mjs"):
                pyodide_url = pyodide_url.rstrip("/") + "/pyodide.mjs"
            if args.pyodide_url:
                settings["pyodideUrl"] = pyodide_url
            base_lock = read_npm_lock(version, cache)
            base_url = pyodide_url.rsplit("/", 1)[0] + "/"
            available = lambda entry: True  # noqa: E731 - the remote distribution is full
            log(f"Pyodide from {base_url}")

        lock = make_lock(base_lock, base_url, site_wheels, sorted(ext_wheels.values()))
        packages, dropped = preload_list(lock, available)
        # Our start-up step (STARTUP_SITECUSTOMIZE), unless the comparison build asks for none.
        stdlib = None if args.plain_kernel_start else pyodide_stdlib_zip(local_root, version, cache)
        for name, absent in dropped.items():
            log(f"NOT preloaded: {name} (needs {', '.join(absent)}, absent from this Pyodide)")
        if args.no_preload:
            # JupyterLite's plain behaviour, for comparison: the kernel piplite-installs
            # its own packages one by one and the lecture's need %pip install.
            packages, dropped = [], {n: ["--no-preload"] for n in PRELOAD}
        else:
            settings["loadPyodideOptions"] = {
                "lockFileURL": f"./{LOCK_DIR}/pyodide-lock.json",
                "packages": packages,
            }
            if stdlib is not None:
                settings["loadPyodideOptions"]["stdLibURL"] = f"./{STDLIB_DIR}/python_stdlib.zip"
                settings["loadPyodideOptions"]["env"] = dict(STARTUP_ENV)
        config = {
            "jupyter-lite-schema-version": 0,
            "jupyter-config-data": {
                "appName": args.title,
                "litePluginSettings": {KERNEL_PLUGIN: settings},
            },
        }
        (lite / "jupyter-lite.json").write_text(json.dumps(config, indent=2))
        overrides = SITE / "overrides.json"
        cmd = [
            sys.executable, "-m", "jupyterlite_core", "build",
            "--lite-dir", lite,
            "--output-dir", output,
            "--contents", contents,
            "--piplite-wheels", lite / "wheels",
            "--no-sourcemaps",
            "--no-unused-shared-packages",
        ]
        for app in APPS:
            cmd += ["--apps", app]
        if overrides.exists():
            cmd += ["--settings-overrides", overrides]
        run(cmd, cwd=lite)

    (output / LOCK_DIR).mkdir(parents=True, exist_ok=True)
    (output / LOCK_DIR / "pyodide-lock.json").write_text(json.dumps(lock, indent=1, sort_keys=True))
    if stdlib is not None and not args.no_preload:
        write_startup_stdlib(stdlib, output / STDLIB_DIR / "python_stdlib.zip")
    verify_lock(output)
    fix_extension_paths(output)
    stray = remove_source_maps(output)
    notebook = index_notebook(contents)
    write_root_index(output, notebook, args.title)
    # Browsers ask every origin for /favicon.ico before any page script runs.
    if (output / "lab" / "favicon.ico").exists():
        shutil.copy2(output / "lab" / "favicon.ico", output / "favicon.ico")
    summary = {
        "pyodide_version": version,
        "pyodide": "local" if local_root else base_url,
        "index_notebook": notebook,
        "preloaded": packages,
        "not_preloaded": dropped,
        "stdlib": (f"{STDLIB_DIR}/python_stdlib.zip (with the start-up sitecustomize)"
                   if stdlib is not None and not args.no_preload else "Pyodide's own"),
        "wheels": [w.name for w in site_wheels],
    }
    (output / "site-build.json").write_text(json.dumps(summary, indent=2))
    size = sum(p.stat().st_size for p in output.rglob("*") if p.is_file())
    log(f"built {output} ({size / 1e6:.1f} MB, {stray} stray source maps removed); "
        f"index notebook: {notebook}; preloaded: {', '.join(packages)}")
    return output


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--output-dir", default=DEFAULT_OUTPUT, help="where to build (default: site/_output)")
    p.add_argument("--cache-dir", default=DEFAULT_CACHE, help="download cache (default: site/.cache)")
    p.add_argument("--contents", default=NOTEBOOKS, help="the folder shown in the file browser (default: notebooks/)")
    p.add_argument("--title", default="3D orientation", help="the application name")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--pyodide-url", metavar="URL_OR_PATH",
                       help="Pyodide to use: a URL of pyodide.mjs (or of its folder) serving a full "
                            "Pyodide distribution of the kernel's version; a local folder or "
                            "tarball means --pyodide-dir / --pyodide-tarball. Default: the kernel's "
                            "CDN (jsdelivr)")
    where.add_argument("--pyodide-dir", metavar="DIR",
                       help="self-host this Pyodide distribution folder (the one with pyodide.mjs "
                            "and pyodide-lock.json) under static/pyodide")
    where.add_argument("--pyodide-tarball", metavar="FILE",
                       help="self-host the Pyodide distribution in this tarball "
                            "(pyodide-<version>.tar.bz2 from the Pyodide releases)")
    where.add_argument("--offline-test-pyodide", action="store_true",
                       help="for tests on machines without the Pyodide CDN: the core files of the "
                            "npm package 'pyodide' and the pure-Python wheels the kernel needs, "
                            "from PyPI (no numpy: rotlib and pythreejs are then not preloaded)")
    p.add_argument("--no-preload", action="store_true",
                   help="do not preload anything at kernel start (plain JupyterLite; for the "
                        "benchmark's comparison only: the lecture then needs %%pip install)")
    p.add_argument("--plain-kernel-start", action="store_true",
                   help="no start-up step: Pyodide's own standard library, whose imports search the "
                        "browser's drive while the kernel starts (about 100 synchronous /api/drive "
                        "requests; for the benchmark's comparison only)")
    p.add_argument("--allow-pypi", action="store_true",
                   help="let piplite fall back to PyPI for packages the site does not ship")
    args = p.parse_args(argv)
    if args.pyodide_url and not re.match(r"^https?://", args.pyodide_url):
        local = Path(args.pyodide_url)
        if local.is_dir():
            args.pyodide_dir, args.pyodide_url = str(local), None
        elif local.is_file():
            args.pyodide_tarball, args.pyodide_url = str(local), None
        else:
            p.error(f"--pyodide-url {args.pyodide_url}: neither an http(s) URL nor an existing folder or file")
    return args


def main(argv=None):
    args = parse_args(argv)
    try:
        build(args)
    except BuildError as e:
        print(f"[site] build failed: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
