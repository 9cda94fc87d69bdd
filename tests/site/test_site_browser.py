"""The built site in headless Chromium: the app, the Pyodide kernel, widgets, students' work.

One browser profile boots the kernel once (module fixture ``kernel``) and the kernel tests
share it: a cold Pyodide start is the slow part on this 2-core machine.
"""

import importlib.metadata
import re
import time

import pytest

from browser_support import canvas_is_nonblank, wait_until
from lite_support import (
    NO_NUMPY_REASON,
    NOTEBOOK,
    NOTEBOOKS,
    STORED_RECORD,
    THREE_WITHOUT_NUMPY,
    DriveLog,
    Lite,
    add_cell,
    notebook_text,
    stored,
    upload,
)
from conftest import new_context

WIDGET_EXTENSIONS = ("@jupyter-widgets/jupyterlab-manager", "jupyter-threejs", "jupyterlab-datawidgets")

KERNEL_BOOT_TIMEOUT = 300  # s: a cold Pyodide start under a loaded 2-core machine


def notebook_names():
    return sorted(p.name for p in NOTEBOOKS.glob("*.ipynb"))


def index_notebook():
    names = notebook_names()
    return next((n for n in names if n.startswith("00")), names[0] if names else None)


def navigation_noise(errors):
    """Page errors JupyterLite raises when a page is left while a kernel is still booting."""
    return [e for e in errors if not re.fullmatch(r"[0-9a-f-]{36} was disposed", e)]


# --------------------------------------------------------------------------- the application


def test_app_loads_with_the_index_notebook_and_no_failed_request(fresh, server, site):
    lite, net = fresh
    lite.page.goto(server.base)
    lite.wait_app()
    nb = site.summary["index_notebook"]
    if nb:
        tab = lite.page.locator(".lm-DockPanel-tabBar .lm-TabBar-tab.lm-mod-current")
        tab.wait_for()
        assert tab.inner_text().strip() == nb
        lite.wait_notebook_shown()
    lite.page.wait_for_load_state("networkidle")  # late requests (settings, translations, icons) landed
    # The root page replaces itself with the lab (window.location.replace): when that navigation
    # starts before the root document's request has settled, Chromium reports the root request as
    # aborted. That is the redirect working, not a failed resource; anything else still counts.
    root_redirect = f"failed {server.base}: net::ERR_ABORTED"
    assert [e for e in net.own_errors() if e != root_redirect] == []
    assert server.error_requests() == []
    assert navigation_noise(lite.page_errors) == []


def test_file_browser_lists_every_notebook(fresh):
    lite, _ = fresh
    lite.open("lab/index.html")
    listed = set(lite.listed_files())
    missing = [n for n in notebook_names() if n not in listed]
    assert notebook_names(), "notebooks/ is empty"
    assert missing == [], f"not in the file browser: {missing} (listed: {sorted(listed)})"


def test_notebook_interface_lists_every_notebook(fresh):
    lite, _ = fresh
    lite.page.goto(lite.base + "tree/index.html")
    lite.page.wait_for_selector(".jp-DirListing-item", timeout=60000)
    listed = set(lite.listed_files())
    assert [n for n in notebook_names() if n not in listed] == []


def test_widget_and_threejs_extensions_are_registered(fresh):
    lite, net = fresh
    lite.open("lab/index.html")
    config = lite.config_data()
    loaded = {e["name"]: e for e in config["federated_extensions"]}
    for name in WIDGET_EXTENSIONS:
        assert name in loaded, f"{name} not in the app's federated extensions: {sorted(loaded)}"
        entry = loaded[name]["load"].split("/")[-1]
        assert net.fetched_ok(re.escape(f"/extensions/{name}/static/{entry}")), f"{name}: {entry} not loaded"
    assert not lite.matching_console("is not registered", "Failed to load")


# --------------------------------------------------------------------------- the kernel


@pytest.fixture(scope="module")
def kernel(browser, server):
    """A new notebook whose Pyodide kernel has executed its first cell; a student's module
    (``my_answers.py``) was uploaded before, and the kernel's /api/drive requests are recorded
    from its start (``drive``, ``drive_mark``). One kernel start for every test of it: the
    slowest thing the site does."""
    ctx, net = new_context(browser, server)
    drive = DriveLog(ctx)
    lite = Lite(ctx.new_page(), server.base)
    lite.open("lab/index.html")
    upload(lite.page, "my_answers.py", "ANSWER = 6 * 7\n")
    lite.drive, lite.drive_mark = drive, len(drive.requests)
    lite.new_notebook()
    t0 = time.monotonic()
    lite.wait_kernel_idle(timeout=KERNEL_BOOT_TIMEOUT)
    lite.drive_at_start = drive.since(lite.drive_mark)
    first = lite.run_cell("import sys; print(sys.platform, 6 * 7)", timeout=KERNEL_BOOT_TIMEOUT)
    lite.boot_seconds = time.monotonic() - t0
    lite.drive_first_cell = drive.since(lite.drive_mark)[len(lite.drive_at_start) :]
    lite.first_cell = first
    lite.net = net
    yield lite
    ctx.close()


def test_kernel_reaches_idle_and_executes_a_cell(kernel):
    assert kernel.output_text(kernel.first_cell) == "emscripten 42"
    kernel.page.wait_for_function(
        "() => /\\|\\s*Idle/.test(document.querySelector('#jp-main-statusbar').innerText)", timeout=30000
    )
    cell = kernel.run_cell("sum(range(10))")
    assert kernel.output_text(cell) == "45"


def test_lecture_packages_are_preinstalled_without_pip(kernel):
    cell = kernel.run_cell(
        "import importlib.metadata as md\n"
        "print(*(md.version(p) for p in ('ipywidgets', 'comm', 'traittypes', 'jupyterlab_widgets')))"
    )
    expected = " ".join(
        importlib.metadata.version(p) for p in ("ipywidgets", "comm", "traittypes", "jupyterlab_widgets")
    )
    assert kernel.output_text(cell) == expected
    # nothing came from PyPI or a CDN: this machine cannot reach them, and the site needs neither
    foreign = [u for s, u in kernel.net.responses if not kernel.net.own(u) and not u.startswith("data:")]
    assert foreign == []
    assert [u for u, _ in kernel.net.failed if not kernel.net.own(u)] == []


def test_slider_round_trips_a_value_between_browser_and_python(kernel):
    page = kernel.page
    cell = kernel.run_cell("import ipywidgets as w\nslider = w.IntSlider(value=5, min=0, max=100)\nslider")
    readout = cell.locator(".widget-readout")
    readout.wait_for(timeout=30000)
    assert readout.inner_text().strip() == "5"
    # browser -> Python: type a value into the slider's readout, as a student can
    readout.click()
    page.keyboard.press("Control+a")
    page.keyboard.type("42")
    page.keyboard.press("Enter")
    out = kernel.run_cell("print(slider.value)")
    assert kernel.output_text(out) == "42"
    # ... and by keyboard on the handle
    cell.locator(".noUi-handle").focus()
    page.keyboard.press("ArrowRight")
    out = kernel.run_cell("print(slider.value)")
    assert kernel.output_text(out) == "43"
    # Python -> browser
    kernel.run_cell("slider.value = 17")
    page.wait_for_function(
        "(el) => el.innerText.trim() === '17'", arg=readout.element_handle(), timeout=10000
    )
    # an observer in Python sees front-end changes
    out = kernel.run_cell("seen = []\nslider.observe(lambda ch: seen.append(ch['new']), names='value')")
    readout.click()
    page.keyboard.press("Control+a")
    page.keyboard.type("64")
    page.keyboard.press("Enter")
    out = kernel.run_cell("print(seen)")
    assert kernel.output_text(out) == "[64]"


def test_threejs_front_end_renders_and_follows_the_kernel(kernel):
    """jupyter-threejs draws a WebGL canvas from kernel models and redraws when they change.

    (A size change from Python must reach the view: the WebGL canvas grows, and draws again
    when the student drags it.)"""
    cell = kernel.run_cell(THREE_WITHOUT_NUMPY)
    canvas = cell.locator(".jp-OutputArea-output canvas")
    canvas.wait_for(timeout=30000)
    wait_until(lambda: canvas_is_nonblank(canvas), timeout=30, what="the jupyter-threejs canvas to draw")
    width = canvas.bounding_box()["width"]
    kernel.run_cell("preview._width = 360")
    kernel.page.wait_for_function(
        "([el, w]) => el.getBoundingClientRect().width > w + 60",
        arg=[canvas.element_handle(), width],
        timeout=15000,
    )
    # the preview renders on demand: a drag (its orbit controls) redraws it at the new size
    box = canvas.bounding_box()
    page = kernel.page
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.mouse.down()
    page.mouse.move(box["x"] + box["width"] / 2 + 40, box["y"] + box["height"] / 2 + 10, steps=5)
    page.mouse.up()
    wait_until(lambda: canvas_is_nonblank(canvas), timeout=30, what="the resized canvas to draw after a drag")
    assert not kernel.matching_console(
        "Could not create a view", "can not be instantiated", "Error displaying widget", "is not registered"
    )


def test_rotlib_and_pythreejs_import_and_render(kernel, site):
    if not site.full:
        pytest.skip(NO_NUMPY_REASON)
    cell = kernel.run_cell(
        "import rotlib, numpy as np\nprint(np.round(rotlib.rot_z(np.pi / 2) @ [1, 0, 0], 6))"
    )
    assert kernel.output_text(cell) == "[0. 1. 0.]"
    cell = kernel.run_cell(
        "import pythreejs as p3\n"
        "cam = p3.PerspectiveCamera(position=[2, 2, 2], aspect=1.5)\n"
        "mesh = p3.Mesh(p3.BoxGeometry(1, 1, 1), p3.MeshBasicMaterial(color='orange'))\n"
        "scene = p3.Scene(children=[mesh, cam])\n"
        "p3.Renderer(camera=cam, scene=scene, controls=[p3.OrbitControls(controlling=cam)], "
        "width=240, height=160)"
    )
    canvas = cell.locator(".jp-OutputArea-output canvas")
    canvas.wait_for(timeout=60000)
    wait_until(lambda: canvas_is_nonblank(canvas), timeout=30, what="the pythreejs canvas to draw")


def test_kernel_start_makes_no_drive_request_and_a_students_module_still_imports(kernel):
    """The kernel runs in /drive, the browser's files, where each file-system call is a
    synchronous /api/drive request. Its start (piplite, IPython, pyodide_kernel) makes none
    (site/build.py's sitecustomize); afterwards the working directory is on sys.path again:
    a student's .py next to the notebook imports, and later calls reach the drive as before."""
    assert kernel.output_text(kernel.first_cell) == "emscripten 42"
    at_start = kernel.drive_at_start
    assert at_start == [], f"{len(at_start)} /api/drive requests while the kernel started: {at_start[:40]}"
    # the first cell: IPython's first run imports a few modules, and with '' first on sys.path
    # Python lists the folder once (then caches it), as it does for any first import there
    listings = [r for r in kernel.drive_first_cell if r[0] == "readdir"]
    assert len(listings) <= 1, (
        f"the first cell listed the folder {len(listings)} times: {kernel.drive_first_cell}"
    )
    cell = kernel.run_cell(
        "import sys, my_answers\nprint(my_answers.ANSWER, my_answers.__file__, sys.path[0] == '')"
    )
    assert kernel.output_text(cell) == "42 /drive/my_answers.py True"
    assert ("get", "/my_answers.py") in kernel.drive.since(kernel.drive_mark)
    # a module the student writes from Python, after the start, imports too
    cell = kernel.run_cell(
        "from pathlib import Path\nimport importlib\n"
        "Path('later.py').write_text('X = 5')\nimportlib.invalidate_caches()\n"
        "import later\nprint(later.X)"
    )
    assert kernel.output_text(cell) == "5"


def test_the_kernel_imports_its_start_up_modules_from_bytecode_and_tracebacks_keep_their_source(kernel):
    """The build ships .pyc for what the kernel imports at start (site/coursesite/bytecode.py):
    the standard library's modules load from them (zipimport names the .pyc as ``__file__``),
    IPython is one that does not import its terminal (prompt_toolkit), and a traceback through
    compiled code still shows each line of source."""
    cell = kernel.run_cell(
        "import sys, json, IPython\n"
        "print(json.decoder.__file__, IPython.__version__, 'prompt_toolkit' in sys.modules)"
    )
    decoder, version, terminal = kernel.output_text(cell).split()
    assert re.fullmatch(r"/lib/python3\d+\.zip/json/decoder\.pyc", decoder), decoder
    assert version == importlib.metadata.version("ipython") and terminal == "False"
    cell = kernel.run_cell("json.loads('{')")
    text = kernel.output_text(cell)
    assert "JSONDecodeError" in text, text
    assert "obj, end = self.raw_decode(s, idx=_w(s, 0).end())" in text, text  # json/decoder.py's line


def test_magics_display_and_an_offline_pip_say_plainly_what_they_do(kernel):
    """IPython's magics and rich display work in the site's kernel; %pip of a package the site
    ships is quiet (installed already), and of one it does not ship says plainly why, without a
    traceback through piplite."""
    cell = kernel.run_cell("%pip install nosuchpackage-xyz")
    text = kernel.output_text(cell)
    assert "nosuchpackage-xyz could not be installed" in text and "works offline" in text, text
    assert "Traceback" not in text and "piplite.py" not in text, text
    cell = kernel.run_cell("%pip install ipywidgets")
    assert "Error" not in kernel.output_text(cell), kernel.output_text(cell)
    cell = kernel.run_cell("%timeit -n1 -r1 sum(range(10))")
    assert "per loop" in kernel.output_text(cell), kernel.output_text(cell)
    cell = kernel.run_cell("from IPython.display import Markdown\nMarkdown('**bold** words')")
    assert cell.locator(".jp-RenderedMarkdown strong").inner_text() == "bold"


# --------------------------------------------------------------------------- students' work


def test_students_edit_survives_reload_download_and_reset(fresh):
    lite, _ = fresh
    page = lite.page
    nb = index_notebook()
    marker = "# my answer 4242"
    lite.open_notebook(nb)
    original_text = notebook_text(page)
    # edit: a new cell under the first one, then save (Ctrl+S) as docs/students.md says
    add_cell(page, marker)
    page.keyboard.press("Control+s")
    lite.wait_saved()

    lite.open_notebook(nb)  # a new page life
    assert marker in notebook_text(page)

    # download: File > Download gives the student's version
    page.locator(f"{NOTEBOOK} .jp-Cell").first.click()
    page.get_by_role("menuitem", name="File").click()
    with page.expect_download() as download:
        page.get_by_role("menuitem", name="Download", exact=True).click()
    assert download.value.suggested_filename == nb
    assert marker in open(download.value.path(), encoding="utf-8").read()

    # reset one notebook: delete it in the file browser, the course's original comes back
    page.locator(".jp-DirListing-item", has_text=nb).click(button="right")
    page.get_by_role("menuitem", name="Delete").click()
    page.locator(".jp-Dialog").get_by_role("button", name="Delete").click()
    page.locator(".jp-Dialog").wait_for(state="detached")
    # the deleted notebook's tab closes once the browser copy is gone
    page.wait_for_function(
        "(n) => ![...document.querySelectorAll('.lm-DockPanel-tabBar .lm-TabBar-tabLabel')]"
        ".some(e => e.innerText === n)",
        arg=nb,
        timeout=30000,
    )
    page.wait_for_function(f"async (p) => !(await ({STORED_RECORD})(p))", arg=nb, timeout=30000)
    lite.open_notebook(nb)
    assert notebook_text(page) == original_text


def test_clear_browser_data_resets_everything(fresh):
    lite, _ = fresh
    page = lite.page
    nb = index_notebook()
    marker = "# scratch 777"
    lite.open_notebook(nb)
    add_cell(page, marker)
    page.keyboard.press("Control+s")
    lite.wait_saved()
    # Help > Clear Browser Data > Clear (the page reloads by itself)
    page.get_by_role("menuitem", name="Help").click()
    page.get_by_role("menuitem", name="Clear Browser Data").click()
    with page.expect_navigation(timeout=60000):
        page.locator(".jp-Dialog").get_by_role("button", name="Clear").click()
    lite.wait_app()
    lite.open_notebook(nb)
    assert marker not in notebook_text(page)
    assert stored(page, nb) is None


def test_opening_a_notebook_does_not_mark_it_changed(fresh):
    """site/course/clean-open.js: the kernel's name and language_info, which JupyterLab writes
    into a notebook when it opens and when the kernel answers, leave an unchanged notebook
    unchanged, so autosave does not store a notebook the student only read (a stored copy
    would shadow the course's file); the first real edit marks it changed as before."""
    lite, _ = fresh
    page = lite.page
    lite.open("lab/index.html?path=05-axis-angle.ipynb")
    lite.wait_notebook_shown()
    state = """() => { const w = [...window.jupyterapp.shell.widgets('main')].find(w => w.model && w.context);
        return w && { dirty: w.model.dirty, spec: (w.model.getMetadata('kernelspec') || {}).name,
                      answered: !!(w.model.getMetadata('language_info') || {}).mimetype }; }"""
    # the kernel has answered: both writes have happened
    page.wait_for_function(
        f"() => {{ const s = ({state})(); return s && s.answered; }}", timeout=KERNEL_BOOT_TIMEOUT * 1000
    )
    lite.wait_kernel_idle()  # and the kernel's start is over
    now = page.evaluate(state)
    assert now["spec"] == "python", now  # the site's kernel was written into the notebook
    assert now["dirty"] is False, f"opening marked the notebook changed: {now}"
    assert page.locator(".lm-TabBar-tab.jp-mod-dirty").count() == 0
    add_cell(page, "# my edit 55")
    page.wait_for_function(f"() => ({state})().dirty === true", timeout=10000)
    assert page.locator(".lm-TabBar-tab.jp-mod-dirty").count() == 1
