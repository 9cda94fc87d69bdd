"""The kernel-side wheels the site ships: downloaded at the venv's versions, built from this
repository (rotlib), read (metadata, requirements) and slimmed of what only a browser reads."""

import base64
import csv
import hashlib
import io
import re
import shutil
import sys
import tempfile
import zipfile
from pathlib import Path

from .common import REPO, BuildError, canonical, installed_version, log, run

#: Kernel-side Python packages shipped with the site, besides rotlib. Versions are the ones
#: installed in this venv, i.e. pinned by pyproject.toml / .ci/constraints.txt.
KERNEL_PACKAGES = (
    "comm",
    "ipython",
    "ipython_pygments_lexers",
    "ipywidgets",
    "jupyterlab_widgets",
    "widgetsnbextension",
    "traittypes",
    "ipydatawidgets",
    "pythreejs",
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
        top = sorted(
            {
                n.split("/")[0].removesuffix(".py")
                for n in names
                if not n.split("/")[0].endswith((".dist-info", ".data")) and (n.endswith(".py") or "/" in n)
            }
        )
    return headers["Name"], headers["Version"], requires, top


def runtime_requirements(requires):
    """Canonical names of the Requires-Dist that apply in Pyodide (no extras)."""
    from packaging.requirements import Requirement

    from jupyterlite_pyodide_kernel.constants import PYODIDE_PYTHON_VERSION

    # the kernel's Python, not this one (``typing_extensions; python_version < "3.12"``); the
    # full version as its first release: markers on the patch level are not in these wheels
    env = {
        **PYODIDE_MARKERS,
        "python_version": PYODIDE_PYTHON_VERSION,
        "python_full_version": f"{PYODIDE_PYTHON_VERSION}.0",
    }
    out = []
    for spec in requires:
        req = Requirement(spec)
        if req.marker is not None and not req.marker.evaluate(env):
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

    run(
        [
            sys.executable,
            "-m",
            "pip",
            "download",
            "--quiet",
            "--no-deps",
            "--only-binary=:all:",
            "--python-version",
            PYODIDE_PYTHON_VERSION,
            "--dest",
            dest,
            f"{dist}=={version}",
        ]
    )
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
        shutil.copytree(
            REPO / "rotlib", tmp / "rotlib", ignore=shutil.ignore_patterns("__pycache__", "*.pyc")
        )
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


def kernel_extension_wheels():
    """The piplite, pyodide-kernel, ipykernel (shim) wheels shipped inside the kernel extension."""
    from jupyter_core.paths import ENV_JUPYTER_PATH

    for base in ENV_JUPYTER_PATH:
        pypi = Path(base) / "labextensions" / "@jupyterlite" / "pyodide-kernel-extension" / "static" / "pypi"
        if pypi.is_dir():
            return pypi, {
                canonical(w.name.split("-")[0]): w
                for w in pypi.glob("*.whl")
                if not w.name.startswith("widgetsnbextension-")
            }
    raise BuildError("the @jupyterlite/pyodide-kernel-extension labextension is not installed in this venv")
