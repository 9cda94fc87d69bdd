"""The site build's steps, without a browser and without a JupyterLite build (seconds).

``site/coursesite`` is imported with ``site/`` appended to ``sys.path``. The deployable
(CDN) configuration is checked here from its steps, so the session builds one site only
(tests/site). The npm package ``pyodide`` (its real lock and standard library) comes from
site/.cache, fetched from the npm registry the first time.
"""

import base64
import csv
import hashlib
import io
import json
import sys
import tarfile
import zipfile
from pathlib import Path
from types import SimpleNamespace

import pytest

REPO = Path(__file__).resolve().parents[1]
if str(REPO / "site") not in sys.path:
    sys.path.append(str(REPO / "site"))  # appended: site/build.py must not shadow PyPA's `build`

from coursesite import build as steps  # noqa: E402
from coursesite import bytecode, lock, pages, pyodide, pyodide_compile, startup, wheels  # noqa: E402
from coursesite.common import BuildError, pyodide_version  # noqa: E402

CACHE = REPO / "site" / ".cache"


def make_wheel(directory, name, version, files, requires=(), top_level=None):
    """A small valid wheel: METADATA, RECORD (with sha256 of every file), optional top_level.txt."""
    info = f"{name}-{version}.dist-info"
    meta = f"Metadata-Version: 2.1\nName: {name}\nVersion: {version}\n"
    meta += "".join(f"Requires-Dist: {r}\n" for r in requires) + "\nA description: not a header.\n"
    entries = dict(files)
    entries[f"{info}/METADATA"] = meta
    entries[f"{info}/WHEEL"] = "Wheel-Version: 1.0\nRoot-Is-Purelib: true\nTag: py3-none-any\n"
    if top_level is not None:
        entries[f"{info}/top_level.txt"] = "\n".join(top_level) + "\n"
    rows = []
    for path, text in entries.items():
        data = text.encode()
        digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
        rows.append((path, f"sha256={digest}", str(len(data))))
    rows.append((f"{info}/RECORD", "", ""))
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerows(rows)
    entries[f"{info}/RECORD"] = buf.getvalue()
    path = Path(directory) / f"{name}-{version}-py3-none-any.whl"
    with zipfile.ZipFile(path, "w") as z:
        for name_, text in entries.items():
            z.writestr(name_, text)
    return path


def small_lock():
    return {
        "info": {},
        "packages": {
            "numpy": {
                "name": "numpy",
                "version": "2.0",
                "file_name": "numpy-2.0-cp313-wasm32.whl",
                "depends": [],
                "sha256": "0" * 64,
            },
            "traitlets": {
                "name": "traitlets",
                "version": "5",
                "file_name": "traitlets-5-py3-none-any.whl",
                "depends": [],
                "sha256": "1" * 64,
            },
            "ipython": {
                "name": "ipython",
                "version": "9",
                "file_name": "https://elsewhere/ipython.whl",
                "depends": ["traitlets"],
                "sha256": "2" * 64,
            },
        },
    }


# --------------------------------------------------------------------------- wheels


def test_wheel_metadata_reads_name_version_requirements_and_import_names(tmp_path):
    whl = make_wheel(
        tmp_path,
        "demo_pkg",
        "1.2",
        {"demo/__init__.py": "", "demo_extra.py": ""},
        requires=["numpy>=1", 'pywin32; sys_platform == "win32"'],
    )
    assert wheels.wheel_metadata(whl) == (
        "demo_pkg",
        "1.2",
        ["numpy>=1", 'pywin32; sys_platform == "win32"'],
        ["demo", "demo_extra"],
    )
    listed = make_wheel(tmp_path / "", "listed", "1", {"a/__init__.py": ""}, top_level=["a", "b"])
    assert wheels.wheel_metadata(listed)[3] == ["a", "b"]


def test_runtime_requirements_are_judged_by_pyodides_platform_markers():
    requires = [
        "Numpy>=1",
        'pywin32; sys_platform == "win32"',
        'pyodide-http; sys_platform == "emscripten"',
        'pytest; extra == "test"',
    ]
    assert wheels.runtime_requirements(requires) == ["numpy", "pyodide-http"]


def test_a_cached_wheel_is_found_by_canonical_name_and_exact_version(tmp_path):
    whl = make_wheel(tmp_path, "jupyterlab_widgets", "3.0.17", {"w/__init__.py": ""})
    assert wheels.find_cached_wheel(tmp_path, "jupyterlab-widgets", "3.0.17") == whl
    assert wheels.find_cached_wheel(tmp_path, "jupyterlab-widgets", "3.0.1") is None


def test_slim_wheel_drops_front_end_files_and_rewrites_a_valid_record(tmp_path):
    src = make_wheel(
        tmp_path,
        "viz",
        "1",
        {
            "viz/__init__.py": "x = 1\n",
            "viz/static/index.js": "js",
            "viz/static/index.js.map": "{}",
            "viz/style.css": "a{}",
            "viz-1.data/data/share/jupyter/labextensions/x/package.json": "{}",
        },
    )
    out_dir = tmp_path / "slim"
    out_dir.mkdir()
    slim = wheels.slim_wheel(src, out_dir)
    assert slim.name == src.name and slim.parent == out_dir
    with zipfile.ZipFile(slim) as z:
        names = set(z.namelist())
        assert "viz/__init__.py" in names
        assert not any(n.endswith((".js", ".map", ".css")) or ".data/" in n for n in names), names
        record = list(csv.reader(io.StringIO(z.read("viz-1.dist-info/RECORD").decode())))
        assert {row[0] for row in record} == names
        for path, digest, size in record:
            if digest:
                data = z.read(path)
                assert (
                    digest
                    == "sha256="
                    + base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
                )
                assert int(size) == len(data)


def test_slim_wheel_keeps_a_wheel_with_nothing_to_strip(tmp_path):
    src = make_wheel(tmp_path, "plain", "1", {"plain/__init__.py": ""})
    assert wheels.slim_wheel(src, tmp_path / "unused") == src


# --------------------------------------------------------------------------- lock


def test_lock_closure_follows_dependencies_and_names_an_unknown_package():
    base = small_lock()
    assert sorted(lock.lock_closure(base, ["IPython"])) == ["ipython", "traitlets"]
    base["packages"]["ipython"]["depends"].append("missing_pkg")
    with pytest.raises(BuildError, match="missing-pkg is not in the Pyodide lock"):
        lock.lock_closure(base, ["ipython"])


def test_make_lock_rebases_pyodide_files_and_adds_the_sites_wheels(tmp_path):
    site_whl = make_wheel(tmp_path, "rotlib", "0.1.0", {"rotlib/__init__.py": ""}, requires=["numpy>=1.24"])
    ext_whl = make_wheel(tmp_path, "piplite", "0.8", {"piplite/__init__.py": ""}, requires=["traitlets"])
    base = small_lock()
    made = lock.make_lock(base, "https://cdn.example/full/", [site_whl], [ext_whl])
    assert base["packages"]["numpy"]["file_name"] == "numpy-2.0-cp313-wasm32.whl", (
        "the input lock was changed"
    )
    assert made["packages"]["numpy"]["file_name"] == "https://cdn.example/full/numpy-2.0-cp313-wasm32.whl"
    assert made["packages"]["ipython"]["file_name"] == "https://elsewhere/ipython.whl"  # absolute: kept
    rot = made["packages"]["rotlib"]
    assert rot["file_name"] == "../../pypi/" + site_whl.name
    assert rot["depends"] == ["numpy"] and rot["imports"] == ["rotlib"]
    assert rot["sha256"] == hashlib.sha256(site_whl.read_bytes()).hexdigest()
    assert made["packages"]["piplite"]["file_name"].startswith(
        "../../extensions/@jupyterlite/pyodide-kernel-extension/static/pypi/"
    )


def test_make_lock_refuses_a_wheel_whose_dependency_pyodide_lacks(tmp_path):
    whl = make_wheel(tmp_path, "needy", "1", {"needy/__init__.py": ""}, requires=["scipy"])
    with pytest.raises(BuildError, match="needy needs scipy"):
        lock.make_lock(small_lock(), "../pyodide/", [whl], [])


def test_preload_list_keeps_order_and_says_why_a_package_waits():
    made = {"packages": {canon: {"depends": [], "file_name": canon} for canon in (*lock.PRELOAD, "numpy")}}
    made["packages"]["rotlib"]["depends"] = ["numpy"]
    made["packages"]["pythreejs"]["depends"] = ["numpy", "ipywidgets"]
    keep, dropped = lock.preload_list(made, lambda entry: entry["file_name"] != "numpy")
    assert keep == [n for n in lock.PRELOAD if n not in ("rotlib", "pythreejs")]
    assert dropped == {"pythreejs": ["numpy"], "rotlib": ["numpy"]}


def test_verify_lock_names_a_file_whose_sha256_differs(tmp_path):
    lock_dir = tmp_path / "static" / "pyodide-lock"
    lock_dir.mkdir(parents=True)
    (tmp_path / "pypi").mkdir()
    (tmp_path / "pypi" / "a.whl").write_bytes(b"wheel")
    good = hashlib.sha256(b"wheel").hexdigest()
    entry = {"file_name": "../../pypi/a.whl", "sha256": good}
    (lock_dir / "pyodide-lock.json").write_text(json.dumps({"packages": {"a": entry}}))
    lock.verify_lock(tmp_path)
    entry["sha256"] = "f" * 64
    (lock_dir / "pyodide-lock.json").write_text(json.dumps({"packages": {"a": entry}}))
    with pytest.raises(BuildError, match="a: sha256 of .*a.whl differs from the lock"):
        lock.verify_lock(tmp_path)


# --------------------------------------------------------------------------- the deployable build


@pytest.fixture(scope="module")
def npm_lock():
    return pyodide.read_npm_lock(pyodide_version(), CACHE)


def test_deployable_build_takes_pyodide_from_its_cdn_and_preloads_everything(npm_lock):
    """What `make site` configures (no --pyodide-* option), from the real npm lock of the version."""
    version = pyodide_version()
    cdn = f"https://cdn.jsdelivr.net/pyodide/v{version}/full/"
    source = steps.remote_pyodide(version, npm_lock)
    assert (source.url, source.base_url, source.local_root) == (cdn + "pyodide.mjs", cdn, None)
    made = lock.make_lock(source.base_lock, source.base_url, [], [])
    assert made["packages"]["numpy"]["file_name"].startswith(cdn)
    import numpy

    assert made["packages"]["numpy"]["version"] == numpy.__version__, (
        "the notebooks are tested with another numpy than the one Pyodide ships"
    )
    settings = steps.kernel_settings(source, ["micropip", "rotlib"], startup_step=True)
    assert "pyodideUrl" not in settings, "the kernel's default is the CDN of its own version"
    assert settings == {
        "disablePyPIFallback": True,
        "loadPyodideOptions": {
            "lockFileURL": "./static/pyodide-lock/pyodide-lock.json",
            "packages": ["micropip", "rotlib"],
            "stdLibURL": "./static/pyodide-stdlib/python_stdlib.zip",
            "env": {"PYTHONSAFEPATH": "1"},
        },
    }
    assert all(source.available(e) for e in made["packages"].values())


def test_another_pyodide_url_is_named_in_the_settings_as_its_pyodide_mjs(npm_lock):
    source = steps.remote_pyodide(pyodide_version(), npm_lock, "https://mirror.example/pyodide/")
    assert source.base_url == "https://mirror.example/pyodide/"
    assert (
        steps.kernel_settings(source, [], True)["pyodideUrl"] == "https://mirror.example/pyodide/pyodide.mjs"
    )
    plain = steps.kernel_settings(source, ["micropip"], True, no_preload=True, allow_pypi=True)
    assert plain == {"disablePyPIFallback": False, "pyodideUrl": "https://mirror.example/pyodide/pyodide.mjs"}


def test_the_deployable_start_up_stdlib_is_the_npm_packages_plus_our_sitecustomize(tmp_path):
    original = pyodide.pyodide_stdlib_zip(None, pyodide_version(), CACHE)
    ours = startup.write_startup_stdlib(original, tmp_path / "python_stdlib.zip")
    with zipfile.ZipFile(io.BytesIO(original)) as o, zipfile.ZipFile(ours) as z:
        assert sorted(z.namelist()) == sorted(o.namelist() + ["sitecustomize.py"])
        assert all(z.read(n) == o.read(n) for n in o.namelist())
        text = z.read("sitecustomize.py").decode()
    assert text == startup.STARTUP_SITECUSTOMIZE
    compile(text, "sitecustomize.py", "exec")


def test_a_self_hosted_tarball_is_unpacked_checked_and_linked_as_static_pyodide(tmp_path):
    version = pyodide_version()
    dist = tmp_path / "dist" / "pyodide"
    dist.mkdir(parents=True)
    (dist / "pyodide.mjs").write_text(f'var X="{version}";export{{X}};')
    (dist / "pyodide-lock.json").write_text(json.dumps(small_lock()))
    (dist / "traitlets-5-py3-none-any.whl").write_bytes(b"w")
    tarball = tmp_path / f"pyodide-{version}.tar.gz"
    with tarfile.open(tarball, "w:gz") as t:
        t.add(dist, arcname="pyodide")
    args = SimpleNamespace(offline_test_pyodide=False, pyodide_dir=None, pyodide_tarball=str(tarball))
    source = steps.choose_pyodide(args, version, tmp_path / "cache")
    assert source.local_root.name == "pyodide" and source.base_url == "../pyodide/"
    assert not source.custom_url
    made = lock.make_lock(source.base_lock, source.base_url, [], [])
    assert source.available(made["packages"]["traitlets"])
    assert not source.available(made["packages"]["numpy"]), "a file the distribution lacks"
    lite = tmp_path / "lite"
    lite.mkdir()
    source.place_in(lite)
    assert (lite / "static" / "pyodide" / "pyodide.mjs").read_text().startswith("var X")

    (dist / "pyodide.mjs").write_text('var X="0.1.0";')
    args.pyodide_tarball, args.pyodide_dir = None, str(dist)
    with pytest.raises(BuildError, match=rf"version 0\.1\.0, but .* targets {version}"):
        steps.choose_pyodide(args, version, tmp_path / "cache")


def test_the_root_page_opens_the_index_notebook_and_keeps_the_apps_configuration(tmp_path):
    (tmp_path / "index.html").write_text(
        '<html><script id="jupyter-config-data" type="application/json">{"appName": "x"}</script></html>'
    )
    pages.write_root_index(tmp_path, "00 index.ipynb", "3D <orientation>")
    page = (tmp_path / "index.html").read_text()
    assert "./lab/index.html?path=00%20index.ipynb" in page
    assert '{"appName": "x"}' in page and "3D &lt;orientation&gt;" in page
    (tmp_path / "index.html").write_text("<html></html>")
    with pytest.raises(BuildError, match="no #jupyter-config-data"):
        pages.write_root_index(tmp_path, None, "t")


def test_contents_only_refuses_a_folder_that_holds_no_built_site(tmp_path):
    """``site/build.py --contents-only`` republishes into an existing build, never into nothing."""
    contents = tmp_path / "notebooks"
    contents.mkdir()
    args = steps.parse_args(
        [
            "--contents-only",
            "--output-dir",
            str(tmp_path / "empty"),
            "--contents",
            str(contents),
            "--cache-dir",
            str(tmp_path / "cache"),
        ]
    )
    with pytest.raises(BuildError, match="holds no built site .* build the whole site there first"):
        steps.republish(args)
    assert (
        steps.main(
            [
                "--contents-only",
                "--output-dir",
                str(tmp_path / "empty"),
                "--contents",
                str(contents),
                "--cache-dir",
                str(tmp_path / "cache"),
            ]
        )
        == 1
    )


# --------------------------------------------------------------------------- bytecode
def test_runtime_requirements_are_judged_by_the_kernels_python_version_not_this_one():
    requires = ['typing_extensions; python_version < "3.12"', 'tomli; python_version >= "3.11"']
    assert wheels.runtime_requirements(requires) == ["tomli"]  # the kernel's Python is 3.12+


def test_without_node_the_build_ships_source_and_says_so(monkeypatch, capsys, tmp_path):
    monkeypatch.setattr(bytecode.shutil, "which", lambda name: None)
    stdlib = b"PK\x05\x06" + bytes(18)  # an empty zip: untouched
    out, summary = bytecode.compile_start(tmp_path, small_lock(), ["ipython"], stdlib, tmp_path)
    assert out is stdlib
    assert summary == {"compiled": False, "why": "no Node.js 18+ at build time"}
    assert "ships Python source only" in capsys.readouterr().out


def test_start_wheels_are_the_sites_own_files_of_the_preloaded_closure(tmp_path):
    (tmp_path / "static" / "pyodide").mkdir(parents=True)
    (tmp_path / "static" / "pyodide" / "traitlets-5-py3-none-any.whl").write_bytes(b"")
    test_lock = small_lock()
    test_lock["packages"]["traitlets"]["file_name"] = "../pyodide/traitlets-5-py3-none-any.whl"
    found = bytecode.start_wheels(tmp_path, test_lock, ["ipython"])
    # ipython is on another host (not the site's to rewrite); numpy is not in the closure
    assert found == [
        ("traitlets", (tmp_path / "static" / "pyodide" / "traitlets-5-py3-none-any.whl").resolve())
    ]


@pytest.fixture
def compiled_wheel(tmp_path, monkeypatch):
    """A wheel with two modules, rewritten with bytecode for one of them (on this Python)."""
    monkeypatch.setattr(pyodide_compile, "HOST", "")
    src = make_wheel(
        tmp_path, "demo", "1.0", {"demo/__init__.py": "VALUE = 'compiled'\n", "demo/other.py": "X = 1\n"}
    )
    dst = tmp_path / "out" / src.name
    dst.parent.mkdir()
    n = pyodide_compile.rewrite(
        str(src), str(dst), "/site/", {"demo/__init__.py"}.__contains__, pyodide_compile.wheel_pyc_name
    )
    return n, dst


def test_the_compiler_writes_an_unchecked_hash_pyc_beside_each_chosen_source(compiled_wheel):
    n, dst = compiled_wheel
    tag = sys.implementation.cache_tag
    with zipfile.ZipFile(dst) as z:
        names = set(z.namelist())
        pyc = z.read(f"demo/__pycache__/__init__.{tag}.pyc")
        record = z.read("demo-1.0.dist-info/RECORD").decode()
    assert n == 1
    assert {"demo/__init__.py", "demo/other.py", f"demo/__pycache__/__init__.{tag}.pyc"} <= names
    assert f"demo/__pycache__/other.{tag}.pyc" not in names  # not chosen: source only
    assert int.from_bytes(pyc[4:8], "little") == 0b01  # PEP 552: hash-based, unchecked
    digest = base64.urlsafe_b64encode(hashlib.sha256(pyc).digest()).rstrip(b"=").decode()
    assert f"demo/__pycache__/__init__.{tag}.pyc,sha256={digest},{len(pyc)}" in record.splitlines()


def test_an_unpacked_module_runs_from_its_pyc_whatever_its_sources_time_stamp(compiled_wheel, tmp_path):
    import subprocess

    _, dst = compiled_wheel
    site = tmp_path / "unpacked"
    zipfile.ZipFile(dst).extractall(site)  # as Pyodide unpacks a wheel: no time stamps kept
    # a source that differs from what was compiled shows which one the import ran
    (site / "demo" / "__init__.py").write_text("VALUE = 'source'\n")
    out = subprocess.run(
        [sys.executable, "-c", "import demo; print(demo.VALUE)"],
        cwd=site,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.strip()
    assert out == "compiled"


def test_piplite_indexes_get_the_rewritten_wheels_digests_and_size(tmp_path):
    whl = make_wheel(tmp_path, "demo", "1.0", {"demo/__init__.py": ""})
    index = tmp_path / "pypi" / "all.json"
    index.parent.mkdir()
    entry = {"filename": whl.name, "digests": {"md5": "0", "sha256": "0"}, "md5_digest": "0", "size": 1}
    index.write_text(json.dumps({"demo": {"releases": {"1.0": [entry]}}}))
    (tmp_path / "api").mkdir()
    (tmp_path / "api" / "all.json").write_text("[]")  # the contents index: not piplite's
    bytecode.update_piplite_indexes(tmp_path, {whl.name: whl})
    got = json.loads(index.read_text())["demo"]["releases"]["1.0"][0]
    body = whl.read_bytes()
    assert got["digests"] == {
        "md5": hashlib.md5(body).hexdigest(),
        "sha256": hashlib.sha256(body).hexdigest(),
    }
    assert got["size"] == len(body) and got["md5_digest"] == got["digests"]["md5"]


def test_with_pyodide_on_a_cdn_the_start_wheels_are_self_hosted_for_the_bytecode_step(npm_lock, tmp_path):
    """The deployable build compiles what the kernel imports at start, so it serves its own copies
    of the pure-Python start-up wheels (from PyPI at the lock's versions); numpy stays on the CDN."""
    version = pyodide_version()
    source = steps.remote_pyodide(version, npm_lock)
    made = lock.make_lock(source.base_lock, source.base_url, [], [])
    hosted = bytecode.self_host_start_wheels(tmp_path, made, ["traitlets", "numpy"], CACHE)
    assert hosted == ["traitlets"]
    entry = made["packages"]["traitlets"]
    assert entry["file_name"] == f"../pyodide-start/traitlets-{entry['version']}-py3-none-any.whl"
    wheel = (tmp_path / "static" / "pyodide-lock" / entry["file_name"]).resolve()
    assert wheel.is_file() and hashlib.sha256(wheel.read_bytes()).hexdigest() == entry["sha256"]
    assert made["packages"]["numpy"]["file_name"].startswith(source.base_url)
