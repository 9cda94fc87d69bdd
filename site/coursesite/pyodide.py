"""Which Pyodide the site runs: the npm package ``pyodide`` (its lock file, its core files for
the offline test build), a self-hosted distribution (folder or tarball), integrity-checked."""

import base64
import hashlib
import json
import os
import re
import shutil
import tarfile
from pathlib import Path

from .common import REPO, BuildError, installed_version, log, run, sha256_of
from .lock import lock_closure
from .wheels import pip_download

#: Subresource Integrity of the npm package ``pyodide`` per version (``npm view pyodide@V dist.integrity``).
#: Every tarball, fetched by npm or by this script, must match before anything is read from it.
NPM_INTEGRITY = {
    "314.0.6": "sha512-BKDTJyIqFxC4BExLqeRS3f5xvXZIjOt8C3zGLN/Cc7tFxSwvKVhVkchQQ2AGLOtR4YrVOIFxbV8poyDOOmWwxQ==",  # noqa: E501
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
        raise BuildError(
            f"no pinned integrity for the npm package pyodide@{version}: add "
            f"`npm view pyodide@{version} dist.integrity` to NPM_INTEGRITY in site/build.py"
        )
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
    """Download ``name@version`` from an npm registry the way npm does
    (``<registry><name>/-/<name>-<v>.tgz``)."""
    import urllib.parse
    import urllib.request

    url = urllib.parse.urljoin(registry, f"{name}/-/{name}-{version}.tgz")
    log(f"fetching {url} (no npm needed) ...")
    tmp = dest.with_suffix(".part")
    try:
        with urllib.request.urlopen(url, timeout=120) as r, open(tmp, "wb") as f:
            shutil.copyfileobj(r, f)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise BuildError(
            f"could not fetch {url}: {exc}. Check the network, set NPM_CONFIG_REGISTRY, "
            "or pass --pyodide-dir/--pyodide-tarball"
        ) from exc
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
            raise BuildError(
                "fetching the npm package 'pyodide' needs npm or an npm registry: set "
                "NPM_CONFIG_REGISTRY (or a registry= line in .npmrc), install Node.js/npm, "
                "or pass --pyodide-dir/--pyodide-tarball"
            )
    if not tgz.exists():
        raise BuildError(f"npm pack pyodide@{version} did not produce {tgz}")
    if not integrity_ok(tgz, version):
        got = sri_of(tgz)
        tgz.unlink()
        raise BuildError(
            f"the npm package pyodide@{version} failed its integrity check: expected "
            f"{NPM_INTEGRITY[version]}, got {got}; the file was removed"
        )
    return tgz


def read_npm_lock(version, cache):
    with tarfile.open(npm_pyodide_tarball(version, cache)) as t:
        lock = json.load(t.extractfile("package/pyodide-lock.json"))
        pkg = json.load(t.extractfile("package/package.json"))
    if pkg["version"] != version:
        raise BuildError(f"npm package pyodide is {pkg['version']}, expected {version}")
    return lock


#: The files of the npm package ``pyodide`` a module worker needs (no classic pyodide.js, maps, docs).
OFFLINE_CORE_FILES = (
    "pyodide.mjs",
    "pyodide.asm.mjs",
    "pyodide.asm.wasm",
    "python_stdlib.zip",
    "pyodide-lock.json",
)


def extract_core(version, cache, out):
    """The core files (:data:`OFFLINE_CORE_FILES`) of the npm package ``pyodide`` into ``out``."""
    out.mkdir(parents=True, exist_ok=True)
    with tarfile.open(npm_pyodide_tarball(version, cache)) as t:
        for member in t.getmembers():
            name = member.name.removeprefix("package/")
            if member.isfile() and name in OFFLINE_CORE_FILES:
                with t.extractfile(member) as f:
                    (out / name).write_bytes(f.read())
    return out


def pyodide_core_dir(local_root, version, cache):
    """A folder with the Pyodide core files that can boot under Node: the self-hosted
    distribution, else the npm package's core (cached)."""
    if local_root:
        return local_root
    out = cache / "pyodide-core" / version
    stamp = out.parent / f"{version}.complete"
    if not stamp.exists():
        shutil.rmtree(out, ignore_errors=True)
        extract_core(version, cache, out)
        stamp.write_text("ok\n")
    return out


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
    extract_core(version, cache, out)
    lock_path = out / "pyodide-lock.json"
    lock = json.loads(lock_path.read_text())
    for name in lock_closure(lock, start_packages):
        entry = lock["packages"][name]
        if not re.search(r"-py[23.]*(py3)?-none-any\.whl$", entry["file_name"]):
            raise BuildError(
                f"{name} ({entry['file_name']}) is not a pure-Python wheel; the offline "
                f"test Pyodide can only hold wheels from PyPI"
            )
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
    raise BuildError(
        f"{what}: no directory with pyodide.mjs and pyodide-lock.json in {directory} "
        f"(expected a Pyodide distribution, e.g. pyodide-<version>.tar.bz2 from the "
        f"Pyodide releases)"
    )


def check_distribution_version(root, version):
    mjs = (root / "pyodide.mjs").read_text(errors="replace")
    found = re.search(r'var \w+="(\d+\.\d+\.\d+[^"]*)"', mjs)
    if found and found.group(1) != version:
        raise BuildError(
            f"the Pyodide distribution in {root} is version {found.group(1)}, but "
            f"jupyterlite-pyodide-kernel {installed_version('jupyterlite-pyodide-kernel')} "
            f"targets {version}"
        )


def pyodide_stdlib_zip(local_root, version, cache):
    """The bytes of ``python_stdlib.zip`` of the Pyodide the site uses: the self-hosted
    distribution's, else the (integrity-checked) npm package's of the same version."""
    if local_root:
        return (local_root / "python_stdlib.zip").read_bytes()
    with tarfile.open(npm_pyodide_tarball(version, cache)) as t:
        return t.extractfile("package/python_stdlib.zip").read()
