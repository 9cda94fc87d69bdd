"""Build the course's JupyterLite site into site/_output.

    .venv/bin/python site/build.py                      # deployable site, Pyodide from its CDN
    .venv/bin/python site/build.py --pyodide-tarball pyodide-314.0.6.tar.bz2   # self-hosted Pyodide
    .venv/bin/python site/build.py --pyodide-dir /srv/pyodide                 # self-hosted Pyodide
    .venv/bin/python site/build.py --offline-test-pyodide                     # core-only Pyodide for tests
    .venv/bin/python site/build.py --contents-only      # a changed notebook into the last build

What the site holds (see docs/instructors.md for why each piece is there;
the steps are in :func:`build`):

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
  no synchronous /api/drive request (see STARTUP_SITECUSTOMIZE and docs/instructors.md).
- No source maps anywhere in the output.

Downloads (PyPI wheels, the npm ``pyodide`` package) are cached in site/.cache.
"""

import argparse
import importlib.metadata
import json
import re
import shutil
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

from .bytecode import compile_start
from .common import (
    APPS,
    DEFAULT_CACHE,
    DEFAULT_OUTPUT,
    KERNEL_PLUGIN,
    LOCK_DIR,
    NOTEBOOKS,
    SITE,
    BuildError,
    installed_version,
    log,
    pyodide_cdn_url,
    pyodide_version,
    run,
)
from .course import add_course_pages
from .lock import PRELOAD, make_lock, preload_list, verify_lock
from .pages import fix_extension_paths, index_notebook, remove_source_maps, write_root_index
from .progress import add_startup_plan
from .pyodide import (
    check_distribution_version,
    extract_pyodide_tarball,
    find_pyodide_root,
    prepare_offline_pyodide,
    pyodide_core_dir,
    pyodide_stdlib_zip,
    read_npm_lock,
)
from .startup import STARTUP_ENV, STDLIB_DIR, write_startup_stdlib
from .versions import stamp_course_versions
from .wheels import collect_kernel_wheels, kernel_extension_wheels


def republish(args):
    """Only the steps that depend on the notebooks, into an existing build: the contents, the
    root page's index notebook and the course versions. What an instructor runs after editing a
    notebook (seconds, not a whole build), and how the tests publish new versions of the course."""
    cache, contents, _ = prepare_folders(args, empty_output=False)
    output = Path(args.output_dir).resolve()
    summary_path = output / "site-build.json"
    if not summary_path.is_file():
        raise BuildError(
            f"--contents-only: {output} holds no built site (no site-build.json); "
            f"build the whole site there first"
        )
    replace_contents(output, contents, cache)
    notebook = index_notebook(contents)
    write_root_index(output, notebook, args.title)
    versions = stamp_course_versions(output, contents)
    summary = json.loads(summary_path.read_text())
    summary.update(index_notebook=notebook, course_versions=version_summary(versions))
    summary_path.write_text(json.dumps(summary, indent=2))
    log(f"republished {contents} into {output}; index notebook: {notebook}")
    return output


def build(args):
    """The whole build: each line below is one step."""
    cache, contents, output = prepare_folders(args)
    version = pyodide_version()
    log(
        f"jupyterlite-core {installed_version('jupyterlite-core')}, jupyterlite-pyodide-kernel "
        f"{installed_version('jupyterlite-pyodide-kernel')} -> Pyodide {version}"
    )
    with tempfile.TemporaryDirectory(prefix="lite-", dir=cache) as tmp:
        lite = Path(tmp)
        site_wheels = collect_kernel_wheels(cache, lite / "wheels")
        _, ext_wheels = kernel_extension_wheels()
        pyodide = choose_pyodide(args, version, cache)
        pyodide.place_in(lite)
        lock = make_lock(pyodide.base_lock, pyodide.base_url, site_wheels, sorted(ext_wheels.values()))
        packages, dropped = preload_plan(lock, pyodide, no_preload=args.no_preload)
        stdlib = startup_stdlib(args, pyodide, version, cache)
        settings = kernel_settings(
            pyodide, packages, stdlib is not None, no_preload=args.no_preload, allow_pypi=args.allow_pypi
        )
        write_lite_config(lite, args.title, settings)
        run_jupyterlite(lite, output, contents)
    stdlib, bytecode = bytecode_step(args, output, lock, packages, stdlib, pyodide, version, cache)
    write_kernel_files(output, lock, stdlib)
    notebook, stray = finish_pages(output, contents, args.title)
    scripts = add_course_pages(output)
    add_startup_plan(output, lock, settings, version)
    versions = stamp_course_versions(output, contents)
    write_summary(
        output,
        version=version,
        pyodide=pyodide,
        notebook=notebook,
        packages=packages,
        dropped=dropped,
        stdlib=stdlib is not None,
        wheels=site_wheels,
        scripts=scripts,
        versions=versions,
        bytecode=bytecode,
    )
    size = sum(p.stat().st_size for p in output.rglob("*") if p.is_file())
    log(
        f"built {output} ({size / 1e6:.1f} MB, {stray} stray source maps removed); "
        f"index notebook: {notebook}; preloaded: {', '.join(packages)}"
    )
    return output


# --------------------------------------------------------------------------- the steps


def prepare_folders(args, empty_output=True):
    """(cache, contents, output) as absolute paths; the output emptied (only an earlier build),
    or None with ``empty_output=False``."""
    cache = Path(args.cache_dir).resolve()
    cache.mkdir(parents=True, exist_ok=True)
    contents = Path(args.contents).resolve()
    if not contents.is_dir():
        raise BuildError(f"--contents: {contents} is not a directory")
    return cache, contents, prepare_output(args.output_dir) if empty_output else None


def prepare_output(output):
    output = Path(output).resolve()
    if output.exists():
        if any(output.iterdir()) and not (output / "jupyter-lite.json").exists():
            raise BuildError(f"refusing to delete {output}: it is not empty and not a JupyterLite build")
        shutil.rmtree(output)
    return output


@dataclass
class PyodideSource:
    """Where the kernel's Pyodide comes from: a local distribution (copied into the site as
    ``static/pyodide``) or a remote one (the CDN, or ``--pyodide-url``)."""

    base_lock: dict
    base_url: str  # what relative file names of base_lock are relative to
    local_root: Path | None = None
    url: str | None = None  # pyodide.mjs of a remote Pyodide
    custom_url: bool = False  # the kernel setting pyodideUrl is needed (not the CDN default)
    settings: dict = field(default_factory=dict)

    def available(self, entry):
        """Whether the site can serve this lock entry's file (a remote distribution is full)."""
        if self.local_root is None:
            return True
        fn = entry["file_name"]
        return fn.startswith("../../") or (self.local_root / fn.removeprefix(self.base_url)).is_file()

    def place_in(self, lite):
        """Link a local distribution into the lite folder, as ``static/pyodide``."""
        if self.local_root is not None:
            (lite / "static").mkdir(exist_ok=True)
            (lite / "static" / "pyodide").symlink_to(self.local_root, target_is_directory=True)


def choose_pyodide(args, version, cache):
    """The Pyodide the options ask for: offline test core, a folder, a tarball, else remote."""
    local_root = None
    if args.offline_test_pyodide:
        start = [n for n in PRELOAD if n in ("micropip", "ipython", "jedi")]
        local_root = prepare_offline_pyodide(version, cache, start)
    elif args.pyodide_dir:
        local_root = find_pyodide_root(args.pyodide_dir, f"--pyodide-dir {args.pyodide_dir}")
    elif args.pyodide_tarball:
        local_root = extract_pyodide_tarball(args.pyodide_tarball, cache)
    if local_root:
        check_distribution_version(local_root, version)
        log(f"self-hosted Pyodide from {local_root}")
        return PyodideSource(
            json.loads((local_root / "pyodide-lock.json").read_text()), "../pyodide/", local_root=local_root
        )
    return remote_pyodide(version, read_npm_lock(version, cache), args.pyodide_url)


def remote_pyodide(version, npm_lock, pyodide_url=None):
    """A remote Pyodide: ``pyodide_url`` (pyodide.mjs or its folder), else the kernel's CDN."""
    url = pyodide_url or pyodide_cdn_url(version)
    if not url.endswith(".mjs"):
        url = url.rstrip("/") + "/pyodide.mjs"
    base_url = url.rsplit("/", 1)[0] + "/"
    log(f"Pyodide from {base_url}")
    return PyodideSource(npm_lock, base_url, url=url, custom_url=bool(pyodide_url))


def preload_plan(lock, pyodide, no_preload=False):
    """(packages loaded while Pyodide boots, {package: why not}); none with ``no_preload``."""
    packages, dropped = preload_list(lock, pyodide.available)
    for name, absent in dropped.items():
        log(f"NOT preloaded: {name} (needs {', '.join(absent)}, absent from this Pyodide)")
    if no_preload:
        # JupyterLite's plain behaviour, for comparison: the kernel piplite-installs
        # its own packages one by one and the lecture's need %pip install.
        return [], {n: ["--no-preload"] for n in PRELOAD}
    return packages, dropped


def startup_stdlib(args, pyodide, version, cache):
    """Pyodide's stdlib zip for our start-up step, or None (no step: --plain-kernel-start, or
    --no-preload, whose comparison build is JupyterLite's plain start)."""
    if args.plain_kernel_start or args.no_preload:
        return None
    return pyodide_stdlib_zip(pyodide.local_root, version, cache)


def bytecode_step(args, output, lock, packages, stdlib, pyodide, version, cache):
    """(the start-up stdlib, compiled where Node can, and a summary): the standard-library and
    wheel modules the kernel imports at start as ``.pyc`` (site/coursesite/bytecode.py). Not with
    ``--no-bytecode`` or without the start-up step (the benchmark's comparison builds)."""
    if stdlib is None or args.no_bytecode:
        return stdlib, {"compiled": False, "why": "--no-bytecode" if args.no_bytecode else "no start-up step"}
    return compile_start(
        output,
        lock,
        packages,
        stdlib,
        pyodide_core_dir(pyodide.local_root, version, cache),
        remote_cache=None if pyodide.local_root else cache,
    )


def kernel_settings(pyodide, packages, startup_step, no_preload=False, allow_pypi=False):
    """The Pyodide kernel plugin's settings (``litePluginSettings``)."""
    settings = {"disablePyPIFallback": not allow_pypi}
    if pyodide.custom_url:
        settings["pyodideUrl"] = pyodide.url
    if no_preload:
        return settings
    options = {"lockFileURL": f"./{LOCK_DIR}/pyodide-lock.json", "packages": list(packages)}
    if startup_step:
        options["stdLibURL"] = f"./{STDLIB_DIR}/python_stdlib.zip"
        options["env"] = dict(STARTUP_ENV)
    settings["loadPyodideOptions"] = options
    return settings


def write_lite_config(lite, title, settings):
    config = {
        "jupyter-lite-schema-version": 0,
        "jupyter-config-data": {
            "appName": title,
            # window.jupyterapp: how the course's page code (site/course/*.js) reaches the app
            "exposeAppInBrowser": True,
            "litePluginSettings": {KERNEL_PLUGIN: settings},
        },
    }
    (lite / "jupyter-lite.json").write_text(json.dumps(config, indent=2))


def jupyterlite_build(lite, output, contents, *options):
    """``jupyter lite build`` of the lite folder into output, with ``contents`` in the file browser."""
    run(
        [
            sys.executable,
            "-m",
            "jupyterlite_core",
            "build",
            "--lite-dir",
            lite,
            "--output-dir",
            output,
            "--contents",
            contents,
            *options,
        ],
        cwd=lite,
    )


def run_jupyterlite(lite, output, contents):
    """The whole JupyterLite build of the lite folder (config, wheels, local Pyodide) into output."""
    options = ["--piplite-wheels", lite / "wheels", "--no-sourcemaps", "--no-unused-shared-packages"]
    for app in APPS:
        options += ["--apps", app]
    overrides = SITE / "overrides.json"
    if overrides.exists():
        options += ["--settings-overrides", overrides]
    jupyterlite_build(lite, output, contents, *options)


def replace_contents(output, contents, cache):
    """JupyterLite's contents step alone (its ``contents`` addon, every other addon disabled):
    ``files/`` and the contents index ``api/contents/`` of a built site made anew from ``contents``."""
    others = sorted(
        e.name for e in importlib.metadata.entry_points(group="jupyterlite.addon.v0") if e.name != "contents"
    )
    for old in (output / "files", output / "api" / "contents"):
        shutil.rmtree(old, ignore_errors=True)
    with tempfile.TemporaryDirectory(prefix="lite-contents-", dir=cache) as tmp:
        jupyterlite_build(Path(tmp), output, contents, *(f"--disable-addons={name}" for name in others))


def write_kernel_files(output, lock, stdlib):
    """The lock (checked against the files it names) and the start-up stdlib, into the output."""
    (output / LOCK_DIR).mkdir(parents=True, exist_ok=True)
    (output / LOCK_DIR / "pyodide-lock.json").write_text(json.dumps(lock, indent=1, sort_keys=True))
    if stdlib is not None:
        write_startup_stdlib(stdlib, output / STDLIB_DIR / "python_stdlib.zip")
    verify_lock(output)


def finish_pages(output, contents, title):
    """Extension paths fixed, source maps removed, the root page; returns (index notebook,
    number of source maps removed)."""
    fix_extension_paths(output)
    stray = remove_source_maps(output)
    notebook = index_notebook(contents)
    write_root_index(output, notebook, title)
    # Browsers ask every origin for /favicon.ico before any page script runs.
    if (output / "lab" / "favicon.ico").exists():
        shutil.copy2(output / "lab" / "favicon.ico", output / "favicon.ico")
    return notebook, stray


def version_summary(versions):
    return versions and {"id": versions["id"], "notebooks": len(versions["notebooks"])}


def write_summary(
    output,
    *,
    version,
    pyodide,
    notebook,
    packages,
    dropped,
    stdlib,
    wheels,
    scripts,
    versions=None,
    bytecode=None,
):
    """site-build.json: what this build holds (read by the tests and the benchmark)."""
    summary = {
        "pyodide_version": version,
        "pyodide": "local" if pyodide.local_root else pyodide.base_url,
        "index_notebook": notebook,
        "preloaded": packages,
        "not_preloaded": dropped,
        "stdlib": (
            f"{STDLIB_DIR}/python_stdlib.zip (with the start-up sitecustomize)" if stdlib else "Pyodide's own"
        ),
        "wheels": [w.name for w in wheels],
        "course_scripts": scripts,
        "course_versions": version_summary(versions),
        "bytecode": bytecode,
    }
    (output / "site-build.json").write_text(json.dumps(summary, indent=2))


# --------------------------------------------------------------------------- command line


def parse_args(argv=None):
    p = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter
    )
    p.add_argument("--output-dir", default=DEFAULT_OUTPUT, help="where to build (default: site/_output)")
    p.add_argument("--cache-dir", default=DEFAULT_CACHE, help="download cache (default: site/.cache)")
    p.add_argument(
        "--contents", default=NOTEBOOKS, help="the folder shown in the file browser (default: notebooks/)"
    )
    p.add_argument("--title", default="3D orientation", help="the application name")
    p.add_argument(
        "--contents-only",
        action="store_true",
        help="republish the notebooks into an existing build at --output-dir: only the "
        "contents, the root page and the course versions are made anew (seconds; "
        "the other options are not used)",
    )
    where = p.add_mutually_exclusive_group()
    where.add_argument(
        "--pyodide-url",
        metavar="URL_OR_PATH",
        help="Pyodide to use: a URL of pyodide.mjs (or of its folder) serving a full "
        "Pyodide distribution of the kernel's version; a local folder or "
        "tarball means --pyodide-dir / --pyodide-tarball. Default: the kernel's "
        "CDN (jsdelivr)",
    )
    where.add_argument(
        "--pyodide-dir",
        metavar="DIR",
        help="self-host this Pyodide distribution folder (the one with pyodide.mjs "
        "and pyodide-lock.json) under static/pyodide",
    )
    where.add_argument(
        "--pyodide-tarball",
        metavar="FILE",
        help="self-host the Pyodide distribution in this tarball "
        "(pyodide-<version>.tar.bz2 from the Pyodide releases)",
    )
    where.add_argument(
        "--offline-test-pyodide",
        action="store_true",
        help="for tests on machines without the Pyodide CDN: the core files of the "
        "npm package 'pyodide' and the pure-Python wheels the kernel needs, "
        "from PyPI (no numpy: rotlib and pythreejs are then not preloaded)",
    )
    p.add_argument(
        "--no-preload",
        action="store_true",
        help="do not preload anything at kernel start (plain JupyterLite; for the "
        "benchmark's comparison only: the lecture then needs %%pip install)",
    )
    p.add_argument(
        "--plain-kernel-start",
        action="store_true",
        help="no start-up step: Pyodide's own standard library, whose imports search the "
        "browser's drive while the kernel starts (about 100 synchronous /api/drive "
        "requests; for the benchmark's comparison only)",
    )
    p.add_argument(
        "--no-bytecode",
        action="store_true",
        help="ship the kernel's start-up modules as source only, as Pyodide does (each start "
        "compiles them; for the benchmark's comparison only)",
    )
    p.add_argument(
        "--allow-pypi",
        action="store_true",
        help="let piplite fall back to PyPI for packages the site does not ship",
    )
    args = p.parse_args(argv)
    if args.pyodide_url and not re.match(r"^https?://", args.pyodide_url):
        local = Path(args.pyodide_url)
        if local.is_dir():
            args.pyodide_dir, args.pyodide_url = str(local), None
        elif local.is_file():
            args.pyodide_tarball, args.pyodide_url = str(local), None
        else:
            p.error(
                f"--pyodide-url {args.pyodide_url}: neither an http(s) URL nor an existing folder or file"
            )
    return args


def main(argv=None):
    args = parse_args(argv)
    try:
        (republish if args.contents_only else build)(args)
    except BuildError as e:
        print(f"[site] build failed: {e}", file=sys.stderr)
        return 1
    return 0
