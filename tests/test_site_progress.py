"""The start-up plan build step (site/coursesite/progress.py), without a browser or a JupyterLite
build: startup.json (the files Pyodide fetches while the kernel boots, with their cache keys) and
the generated kernel worker module. The browser side is tests/site/test_startup.py."""

import hashlib
import json
import re
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
if str(REPO / "site") not in sys.path:
    sys.path.append(str(REPO / "site"))  # appended: site/build.py must not shadow PyPA's `build`

from coursesite import course, progress  # noqa: E402
from coursesite.common import BuildError, pyodide_cdn_url  # noqa: E402
from coursesite.lock import lock_closure  # noqa: E402

WORKER = "comlink.worker.0123456789abcdef.js"


def lock():
    """Pyodide's entries rebased on ../pyodide/ (a self-hosted Pyodide), a site wheel in pypi/,
    one on a CDN, and one package nobody asks for."""
    return {
        "info": {},
        "packages": {
            "ipython": {
                "name": "ipython",
                "file_name": "../pyodide/ipython-9-py3-none-any.whl",
                "depends": ["traitlets", "pygments"],
                "sha256": "1" * 64,
            },
            "traitlets": {
                "name": "traitlets",
                "file_name": "../pyodide/traitlets-5-py3-none-any.whl",
                "depends": [],
                "sha256": "2" * 64,
            },
            "pygments": {
                "name": "Pygments",
                "file_name": "https://cdn.example/pygments-2-py3-none-any.whl",
                "depends": [],
                "sha256": "3" * 64,
            },
            "rotlib": {
                "name": "rotlib",
                "file_name": "../../pypi/rotlib-0.1.0-py3-none-any.whl",
                "depends": ["traitlets"],
                "sha256": "4" * 64,
            },
            "numpy": {
                "name": "numpy",
                "file_name": "../pyodide/numpy-2-cp313-wasm32.whl",
                "depends": [],
                "sha256": "5" * 64,
            },
        },
    }


def settings(**options):
    base = {
        "lockFileURL": "./static/pyodide-lock/pyodide-lock.json",
        "packages": ["ipython", "rotlib"],
        "stdLibURL": "./static/pyodide-stdlib/python_stdlib.zip",
    }
    base.update(options)
    return {
        "disablePyPIFallback": True,
        "loadPyodideOptions": {k: v for k, v in base.items() if v is not None},
    }


@pytest.fixture
def output(tmp_path):
    """An output folder with what the step reads: the lock, the stdlib zip, the kernel's worker."""
    out = tmp_path / "_output"
    (out / "static" / "pyodide-lock").mkdir(parents=True)
    (out / "static" / "pyodide-lock" / "pyodide-lock.json").write_text(json.dumps(lock()))
    (out / "static" / "pyodide-stdlib").mkdir(parents=True)
    (out / "static" / "pyodide-stdlib" / "python_stdlib.zip").write_bytes(b"zip")
    (out / progress.KERNEL_STATIC).mkdir(parents=True)
    (out / progress.KERNEL_STATIC / WORKER).write_text("// JupyterLite's worker\n")
    return out


def sha(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def test_lock_file_names_become_site_root_paths():
    base = "static/pyodide-lock"
    assert (
        progress.site_path("../pyodide/x-1-py3-none-any.whl", base) == "static/pyodide/x-1-py3-none-any.whl"
    )
    assert (
        progress.site_path("../../pypi/rotlib-0.1.0-py3-none-any.whl", base)
        == "pypi/rotlib-0.1.0-py3-none-any.whl"
    )
    assert progress.site_path("y.whl", base) == "static/pyodide-lock/y.whl"
    assert progress.site_path("https://cdn.example/z.whl", base) == "https://cdn.example/z.whl"
    with pytest.raises(BuildError, match="outside the site"):
        progress.site_path("../../../z.whl", base)


def test_packages_are_the_lock_closure_of_the_preloaded_packages_keyed_by_sha256(output):
    plan = progress.startup_plan(output, lock(), settings(), "314.0.6")
    names = [p["name"] for p in plan["packages"]]
    assert sorted(names) == ["Pygments", "ipython", "rotlib", "traitlets"]  # no numpy
    assert len(names) == len(lock_closure(lock(), ["ipython", "rotlib"]))
    by_name = {p["name"]: p for p in plan["packages"]}
    assert by_name["rotlib"] == {
        "name": "rotlib",
        "url": "pypi/rotlib-0.1.0-py3-none-any.whl",
        "key": "sha256-" + "4" * 64,
    }
    assert by_name["traitlets"]["url"] == "static/pyodide/traitlets-5-py3-none-any.whl"
    assert by_name["Pygments"]["url"] == "https://cdn.example/pygments-2-py3-none-any.whl"


def test_a_changed_wheel_gets_a_new_cache_key(output):
    """rotlib-0.1.0 keeps its name from build to build: its key is the lock's sha256."""
    changed = lock()
    changed["packages"]["rotlib"]["sha256"] = "9" * 64
    before = progress.startup_plan(output, lock(), settings(), "314.0.6")
    after = progress.startup_plan(output, changed, settings(), "314.0.6")
    key = lambda plan: {p["name"]: p["key"] for p in plan["packages"]}  # noqa: E731
    assert key(before)["rotlib"] != key(after)["rotlib"]
    assert key(before)["traitlets"] == key(after)["traitlets"]


def test_core_files_are_the_wasm_the_stdlib_and_the_lock(output):
    plan = progress.startup_plan(output, lock(), settings(), "314.0.6")
    assert plan["core"] == [
        {"url": "pyodide:pyodide.asm.wasm", "key": "pyodide-314.0.6"},  # beside pyodide.mjs, immutable
        {
            "url": "static/pyodide-stdlib/python_stdlib.zip",
            "key": "sha256-" + sha(output / "static/pyodide-stdlib/python_stdlib.zip"),
        },
        {
            "url": "static/pyodide-lock/pyodide-lock.json",
            "key": "sha256-" + sha(output / "static/pyodide-lock/pyodide-lock.json"),
        },
    ]
    assert plan["pyodide_url"] == pyodide_cdn_url("314.0.6")  # the kernel's default
    custom = progress.startup_plan(
        output, lock(), {**settings(), "pyodideUrl": "https://mirror/p/pyodide.mjs"}, "314.0.6"
    )
    assert custom["pyodide_url"] == "https://mirror/p/pyodide.mjs"


def test_without_a_lock_or_stdlib_setting_pyodides_own_files_are_planned(output):
    """--no-preload / --plain-kernel-start: Pyodide's own lock and stdlib, no packages."""
    plan = progress.startup_plan(output, lock(), {"loadPyodideOptions": {}}, "314.0.6")
    assert plan["packages"] == []
    assert [f["url"] for f in plan["core"]] == [
        "pyodide:pyodide.asm.wasm",
        "pyodide:python_stdlib.zip",
        "pyodide:pyodide-lock.json",
    ]
    assert {f["key"] for f in plan["core"]} == {"pyodide-314.0.6"}


def test_the_step_writes_the_plan_and_a_worker_that_imports_the_shim_then_jupyterlites(output):
    plan = progress.add_startup_plan(output, lock(), settings(), "314.0.6")
    assert json.loads((output / "static/course/startup.json").read_text()) == plan
    worker_dir = output / "static" / "course" / "worker"
    module = (worker_dir / progress.WORKER_MODULE).read_text()
    imports = re.findall(r"^import '([^']+)';$", module, re.M)
    shim, original = imports
    assert shim == f"./{progress.SHIM}?v={sha(worker_dir / progress.SHIM)[:12]}"
    assert (worker_dir / progress.SHIM).read_text() == (progress.WORKER_SOURCES / progress.SHIM).read_text()
    assert (worker_dir / original).resolve() == (output / progress.KERNEL_STATIC / WORKER).resolve()
    assert plan["worker"] == {
        "replaces": WORKER,
        "url": f"static/course/worker/kernel-worker.js?v={sha(worker_dir / 'kernel-worker.js')[:12]}",
    }


def test_the_plan_says_still_loading_after_20_s_and_warns_after_90_s(output):
    """The times docs/students.md promises; startup.js falls back to the same without a plan."""
    plan = progress.startup_plan(output, lock(), settings(), "314.0.6")
    assert (plan["quiet_s"], plan["stalled_s"]) == (20, 90)
    script = (progress.SITE / "course" / "startup.js").read_text()
    assert "(plan && plan.quiet_s) || 20" in script and "(plan && plan.stalled_s) || 90" in script


@pytest.mark.parametrize("workers", [[], [WORKER, "comlink.worker.fedcba9876543210.js"]])
def test_no_single_kernel_worker_means_no_hook(output, workers):
    for old in (output / progress.KERNEL_STATIC).glob("comlink.worker.*.js"):
        old.unlink()
    for name in workers:
        (output / progress.KERNEL_STATIC / name).write_text("")
    plan = progress.add_startup_plan(output, lock(), settings(), "314.0.6")
    assert plan["worker"] is None  # the page shows the coarse steps
    assert not (output / "static/course/worker" / progress.WORKER_MODULE).exists()
    assert len(plan["packages"]) == 4


def test_worker_files_are_not_loaded_as_page_scripts():
    """course.py puts every site/course/*.js into the pages: the shim lives in a subfolder."""
    names = [p.name for p in course.course_scripts()]
    assert "startup.js" in names and progress.SHIM not in names
    assert (progress.WORKER_SOURCES / progress.SHIM).is_file()
