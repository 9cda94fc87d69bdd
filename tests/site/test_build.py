"""The built site's files: what `make site` produces and what the tests serve."""

import hashlib
import io
import importlib.metadata
import json
import re
import sys
import tarfile
import zipfile
from pathlib import Path

import pytest

from lite_support import NOTEBOOKS, REPO

sys.path.append(str(REPO / "site"))  # appended: site/build.py must not shadow PyPA's `build`
import coursesite.pyodide  # noqa: E402
import coursesite.startup  # noqa: E402

KERNEL_PLUGIN = "@jupyterlite/pyodide-kernel-extension:kernel"
CDN = "https://cdn.jsdelivr.net/pyodide/v{}/full/"
NEEDS_NUMPY = {"rotlib", "pythreejs", "ipydatawidgets"}
LECTURE_PACKAGES = {
    "rotlib",
    "ipywidgets",
    "pythreejs",
    "ipydatawidgets",
    "traittypes",
    "comm",
    "jupyterlab-widgets",
    "widgetsnbextension",
}


def sha256(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def lite_config(root):
    return json.loads((root / "jupyter-lite.json").read_text())["jupyter-config-data"]


def kernel_settings(root):
    return lite_config(root)["litePluginSettings"][KERNEL_PLUGIN]


def lock_of(root):
    url = kernel_settings(root)["loadPyodideOptions"]["lockFileURL"]
    path = root / url.removeprefix("./")
    return path, json.loads(path.read_text())


def pyodide_version():
    from jupyterlite_pyodide_kernel.constants import PYODIDE_VERSION

    return PYODIDE_VERSION


def pyodide_python():
    from jupyterlite_pyodide_kernel.constants import PYODIDE_PYTHON_VERSION

    return PYODIDE_PYTHON_VERSION


def test_the_build_ships_no_source_maps(site):
    maps = [str(p.relative_to(site.root)) for p in site.root.rglob("*.map")]
    assert maps == [], f"source maps in {site.root}: {maps[:10]}"


def test_piplite_index_holds_rotlib_and_the_widget_wheels_at_pinned_versions(site):
    index = json.loads((site.root / "pypi" / "all.json").read_text())
    assert LECTURE_PACKAGES <= set(index), sorted(index)
    for name in LECTURE_PACKAGES - {"rotlib"}:
        assert importlib.metadata.version(name) in index[name]["releases"], (
            name,
            index[name]["releases"].keys(),
        )
    for name, entry in index.items():
        for version, releases in entry["releases"].items():
            for release in releases:
                wheel = site.root / "pypi" / release["filename"]
                assert wheel.is_file(), wheel
                assert release["digests"]["sha256"] == sha256(wheel), f"{wheel.name}: index sha256 is stale"
    # the site's index comes first, before the kernel extension's own
    urls = kernel_settings(site.root)["pipliteUrls"]
    assert urls[0].startswith("./pypi/all.json"), urls


def test_rotlib_wheel_is_built_from_this_repository(site):
    wheel = next((site.root / "pypi").glob("rotlib-*-py3-none-any.whl"))
    with zipfile.ZipFile(wheel) as z:
        names = set(z.namelist())
        for source in (REPO / "rotlib").rglob("*.py"):
            if "__pycache__" in source.parts:
                continue
            rel = source.relative_to(REPO).as_posix()
            assert rel in names, f"{rel} missing from {wheel.name}"
            assert z.read(rel) == source.read_bytes(), f"{rel} in {wheel.name} differs from the repository"


def test_kernel_wheels_carry_no_front_end_assets(site):
    """The kernel never reads JavaScript; the browser gets it from the federated extensions."""
    for wheel in (site.root / "pypi").glob("*.whl"):
        with zipfile.ZipFile(wheel) as z:
            assert z.testzip() is None, f"{wheel.name} is corrupt"
            names = z.namelist()
            heavy = [n for n in names if n.endswith((".js", ".map")) or ".data/" in n]
            assert heavy == [], f"{wheel.name}: {heavy[:5]}"
            record = next(n for n in names if n.endswith(".dist-info/RECORD"))
            listed = {row.split(",")[0] for row in z.read(record).decode().splitlines() if row}
            assert listed == set(names), f"{wheel.name}: RECORD does not match the files"
    with zipfile.ZipFile(next((site.root / "pypi").glob("pythreejs-*.whl"))) as z:
        assert "pythreejs/__init__.py" in z.namelist()


def test_lock_preinstalls_the_lecture_packages_when_pyodide_starts(site):
    settings = kernel_settings(site.root)
    assert settings["disablePyPIFallback"] is True
    packages = set(settings["loadPyodideOptions"]["packages"])
    path, lock = lock_of(site.root)
    for name in LECTURE_PACKAGES | {"pyodide-kernel", "piplite", "ipykernel", "ipython", "micropip"}:
        entry = lock["packages"][name]
        if entry["file_name"].startswith("../"):
            wheel = (path.parent / entry["file_name"]).resolve()
            assert wheel.is_file(), f"{name}: {wheel} missing"
            assert sha256(wheel) == entry["sha256"], f"{name}: lock sha256 does not match {wheel.name}"
    assert lock["packages"]["rotlib"]["depends"] == ["numpy"]
    assert set(lock["packages"]["pythreejs"]["depends"]) == {
        "ipywidgets",
        "ipydatawidgets",
        "numpy",
        "traitlets",
    }
    if site.full:
        assert LECTURE_PACKAGES <= packages
        assert site.summary["not_preloaded"] == {}
    else:
        # numpy cannot be had here: exactly the packages that need it wait, and say why
        assert LECTURE_PACKAGES - NEEDS_NUMPY <= packages
        assert set(site.summary["not_preloaded"]) == NEEDS_NUMPY
        assert all("numpy" in why for why in site.summary["not_preloaded"].values())
        assert not packages & NEEDS_NUMPY


def test_kernel_start_step_is_pyodides_stdlib_plus_our_sitecustomize(site):
    """The start-up step (no /api/drive request while the kernel starts) as built: the kernel
    loads the standard library of its own Pyodide version from the site, with one file added,
    sitecustomize.py. (The deployable build's settings: tests/test_site_build.py.)"""
    options = kernel_settings(site.root)["loadPyodideOptions"]
    assert options["stdLibURL"] == "./static/pyodide-stdlib/python_stdlib.zip"
    assert options["env"] == {"PYTHONSAFEPATH": "1"}
    ours = site.root / "static" / "pyodide-stdlib" / "python_stdlib.zip"
    original = zipfile.ZipFile(
        io.BytesIO(
            coursesite.pyodide.pyodide_stdlib_zip(
                site.root / "static" / "pyodide", pyodide_version(), REPO / "site" / ".cache"
            )
        )
    )
    with zipfile.ZipFile(ours) as z:
        added = set(z.namelist()) - set(original.namelist())
        # the bytecode step's .pyc sit beside their sources (test_the_kernels_start_up_modules_...)
        assert added - {"sitecustomize.py"} == {n + "c" for n in original.namelist() if n + "c" in added}
        for name in original.namelist():
            assert z.read(name) == original.read(name), name
        assert z.read("sitecustomize.py").decode() == coursesite.startup.STARTUP_SITECUSTOMIZE


def pyc_header(data):
    """(magic number, PEP 552 flags) of a .pyc."""
    return data[:4], int.from_bytes(data[4:8], "little")


def test_the_kernels_start_up_modules_ship_as_unchecked_bytecode_beside_their_sources(site):
    """What the kernel imports when it starts, compiled at build time by Pyodide's own Python
    under Node: standard library and wheels alike, each .pyc next to the source it was made from."""
    assert site.summary["bytecode"]["compiled"] is True, site.summary["bytecode"]
    # every preloaded package imported under Node (a CDN build's rotlib, whose numpy is on the
    # CDN, would not, and is compiled whole: tests/test_site_build.py)
    assert site.summary["bytecode"]["import_failed"] == []
    magics = set()
    with zipfile.ZipFile(site.root / "static" / "pyodide-stdlib" / "python_stdlib.zip") as z:
        names = set(z.namelist())
        for module in ("json/__init__.py", "json/decoder.py", "encodings/__init__.py", "inspect.py"):
            assert module in names and module + "c" in names, module
        for name in (n for n in names if n.endswith(".pyc")):
            magic, flags = pyc_header(z.read(name))
            magics.add(magic)
            assert flags == 0b01, f"{name}: not an unchecked hash-based .pyc (flags {flags})"
    path, lock = lock_of(site.root)
    tag = "cpython-" + pyodide_python().replace(".", "")
    for key, module in (
        ("ipython", "IPython/__init__"),
        ("traitlets", "traitlets/__init__"),
        ("pyodide-kernel", "pyodide_kernel/__init__"),
        ("comm", "comm/__init__"),
    ):
        wheel = (path.parent / lock["packages"][key]["file_name"]).resolve()
        folder, _, stem = module.rpartition("/")
        with zipfile.ZipFile(wheel) as z:
            pyc = f"{folder}/__pycache__/{stem}.{tag}.pyc"
            assert module + ".py" in z.namelist() and pyc in z.namelist(), f"{wheel.name}: no {pyc}"
            record = z.read(next(n for n in z.namelist() if n.endswith(".dist-info/RECORD"))).decode()
            assert any(row.startswith(pyc + ",sha256=") for row in record.splitlines())
            magics.add(pyc_header(z.read(pyc))[0])
    assert len(magics) == 1, f"bytecode of more than one Python: {magics}"


def test_the_kernels_ipython_defers_its_terminal_imports(site):
    """IPython 9.17 and later do not import IPython.terminal (and prompt_toolkit) when imported:
    the site's lock carries the venv's pinned IPython, not Pyodide's older one."""
    _, lock = lock_of(site.root)
    version = lock["packages"]["ipython"]["version"]
    assert tuple(int(p) for p in version.split(".")[:2]) >= (9, 17), version
    assert version == importlib.metadata.version("ipython")
    assert "ipython" in kernel_settings(site.root)["loadPyodideOptions"]["packages"]


def test_a_self_hosted_pyodide_is_served_from_the_site(site):
    """The session site self-hosts Pyodide (static/pyodide): JupyterLite points the kernel there."""
    assert kernel_settings(site.root)["pyodideUrl"] == "./static/pyodide/pyodide.mjs"
    assert (site.root / "static" / "pyodide" / "pyodide.asm.wasm").is_file()
    _, lock = lock_of(site.root)
    assert lock["packages"]["traitlets"]["file_name"].startswith("../pyodide/")


def test_widget_and_threejs_extensions_are_in_the_build(site):
    exts = {e["name"]: e for e in lite_config(site.root)["federated_extensions"]}
    for name in (
        "@jupyter-widgets/jupyterlab-manager",
        "jupyter-threejs",
        "jupyterlab-datawidgets",
        "@jupyterlite/pyodide-kernel-extension",
    ):
        assert name in exts, sorted(exts)
        load = exts[name]["load"]
        assert "\\" not in load, f"{name}: {load}"
        assert (site.root / "extensions" / name / load).is_file(), f"{name}: {load} missing"


def test_every_notebook_is_in_the_site_contents(site):
    listing = json.loads((site.root / "api" / "contents" / "all.json").read_text())
    listed = {item["name"] for item in listing["content"]}
    for nb in sorted(NOTEBOOKS.glob("*.ipynb")):
        assert nb.name in listed, f"{nb.name} not in the site's contents"
        assert (site.root / "files" / nb.name).read_bytes() == nb.read_bytes()


def test_root_page_opens_the_index_notebook_in_jupyterlab(site):
    notebooks = sorted(p.name for p in NOTEBOOKS.glob("*.ipynb"))
    expected = next((n for n in notebooks if n.startswith("00")), notebooks[0] if notebooks else None)
    assert site.summary["index_notebook"] == expected
    html = (site.root / "index.html").read_text()
    assert f"./lab/index.html?path={expected}" in html
    # the apps read the root configuration from this element
    assert re.search(r'<script id="jupyter-config-data"[^>]*data-jupyter-lite-root="\."', html)
    for app in ("lab", "tree", "notebooks"):
        assert (site.root / app / "index.html").is_file(), f"the {app} interface is missing"


# --- no npm needed to fetch Pyodide --------------------------


def _registry_from_npm():
    import shutil
    import subprocess

    npm = shutil.which("npm")
    assert npm, "this test needs npm once, to learn the registry URL it then fetches from without npm"
    return subprocess.run(
        [npm, "config", "get", "registry"], capture_output=True, text=True, check=True
    ).stdout.strip()


def test_pyodide_npm_package_is_fetched_without_npm_and_checked_against_its_integrity(tmp_path, monkeypatch):
    build = coursesite.pyodide
    monkeypatch.setenv("NPM_CONFIG_REGISTRY", _registry_from_npm())
    real_which = build.shutil.which
    monkeypatch.setattr(build.shutil, "which", lambda name: None if name == "npm" else real_which(name))
    version = pyodide_version()
    tgz = build.npm_pyodide_tarball(version, tmp_path)
    assert build.sri_of(tgz) == build.NPM_INTEGRITY[version]
    with tarfile.open(tgz) as t:
        assert json.load(t.extractfile("package/package.json"))["version"] == version


def test_a_tampered_pyodide_tarball_is_refetched_and_a_wrong_pin_is_refused(tmp_path, monkeypatch):
    build = coursesite.pyodide
    monkeypatch.setenv("NPM_CONFIG_REGISTRY", _registry_from_npm())
    real_which = build.shutil.which
    monkeypatch.setattr(build.shutil, "which", lambda name: None if name == "npm" else real_which(name))
    version = pyodide_version()
    (tmp_path / "npm").mkdir()
    (tmp_path / "npm" / f"pyodide-{version}.tgz").write_bytes(b"not the package")
    tgz = build.npm_pyodide_tarball(version, tmp_path)  # the bad cache entry is replaced
    assert build.integrity_ok(tgz, version)
    tgz.unlink()
    monkeypatch.setitem(build.NPM_INTEGRITY, version, "sha512-" + "A" * 86 + "==")
    with pytest.raises(build.BuildError, match="failed its integrity check"):
        build.npm_pyodide_tarball(version, tmp_path)
    assert not tgz.exists()


def test_without_npm_or_a_registry_the_build_says_what_to_do(tmp_path, monkeypatch):
    build = coursesite.pyodide
    for var in ("NPM_CONFIG_REGISTRY", "npm_config_registry"):
        monkeypatch.delenv(var, raising=False)
    monkeypatch.setenv("HOME", str(tmp_path))
    monkeypatch.setattr(build, "REPO", tmp_path)
    monkeypatch.setattr(build.shutil, "which", lambda name: None)
    with pytest.raises(build.BuildError, match="NPM_CONFIG_REGISTRY"):
        build.npm_pyodide_tarball(pyodide_version(), tmp_path)


def test_the_site_ships_the_motion_capture_clip_beside_the_notebooks(site):
    # notebook 11 reads notebooks/data/test_mocapbank.bvh by its relative path: the site must hold it
    clip = site.root / "files" / "data" / "test_mocapbank.bvh"
    assert clip.is_file() and clip.read_bytes() == (NOTEBOOKS / "data" / "test_mocapbank.bvh").read_bytes()
    listing = json.loads((site.root / "api" / "contents" / "data" / "all.json").read_text())
    assert "test_mocapbank.bvh" in {c["name"] for c in listing["content"]}
