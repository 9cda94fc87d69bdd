"""Driving the built JupyterLite site in a real Chromium, as a student would.

- ``build_site(out, ...)``: run site/build.py into ``out`` (a real JupyterLite build).
- ``derive_site(root, dest, contents)``: that build with other notebooks (``--contents-only``);
  ``linked_copy(root, dest, copied)``: a copy of a build that links to its files but a few.
- ``SiteServer``: site/serve.py in a subprocess on a free port in 8100-8199.
- ``NetLog``: every response and failed request of a browser context.
- ``Lite``: a page of the site: open JupyterLab, create a notebook from the launcher, type and
  run cells through the editor, read outputs, wait for the kernel.
"""

import json
import os
import re
import shutil
import subprocess
import sys
import time
import urllib.parse
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tests"))

from browser_support import free_port, wait_for_http  # noqa: E402

BUILD_PY = REPO / "site" / "build.py"
SERVE_PY = REPO / "site" / "serve.py"
NOTEBOOKS = REPO / "notebooks"

#: A full Pyodide distribution (folder with pyodide.mjs, pyodide-lock.json and the wheels,
#: numpy's among them). Without it the test site gets the npm core + PyPI wheels only.
PYODIDE_DIR_ENV = "ROTLIB_PYODIDE_DIR"
NO_NUMPY_REASON = (
    "numpy's Pyodide wheel is not obtainable here (only PyPI and npm are reachable); "
    f"set {PYODIDE_DIR_ENV} to a full Pyodide distribution folder to run this step"
)


def full_pyodide_dir():
    value = os.environ.get(PYODIDE_DIR_ENV)
    return Path(value) if value else None


def labelled_site(spec):
    """(label, folder) of a benchmark's ``--site LABEL=DIR`` (the label defaults to the folder);
    exits with a message when the folder holds no built site."""
    label, _, folder = spec.rpartition("=")
    if not (Path(folder) / "site-build.json").is_file():
        raise SystemExit(f"--site {spec}: {folder} holds no built site (no site-build.json)")
    return label or folder, Path(folder).resolve()


def build_site(out, *extra):
    """Build the site into ``out`` with site/build.py; returns its site-build.json summary."""
    cmd = [sys.executable, str(BUILD_PY), "--output-dir", str(out), *extra]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    if proc.returncode != 0:
        raise RuntimeError(
            f"site build failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
        )
    return json.loads((Path(out) / "site-build.json").read_text())


#: What ``site/build.py --contents-only`` writes: copied into a derived build, not linked.
REPUBLISHED = ("files/", "api/", "static/course/", "index.html", "jupyter-lite.json", "site-build.json")


def linked_copy(root, dest, copied):
    """``dest``: the built site ``root`` as links to its files, but for the paths that start with
    one of ``copied``, which are real copies (to be rewritten without touching ``root``)."""
    root, dest = Path(root), Path(dest)

    def place(src, dst):
        if Path(src).relative_to(root).as_posix().startswith(tuple(copied)):
            shutil.copy2(src, dst)
        else:
            os.symlink(src, dst)

    shutil.copytree(root, dest, copy_function=place)
    return dest


def derive_site(root, dest, contents):
    """The built site at ``root`` republished with ``contents`` into ``dest``, as an instructor
    republishes a changed notebook (``site/build.py --contents-only``). ``dest`` links to root's
    files except those the step rewrites, so a derived build costs seconds and little disk."""
    linked_copy(root, dest, REPUBLISHED)
    cmd = [
        sys.executable,
        str(BUILD_PY),
        "--contents-only",
        "--output-dir",
        str(dest),
        "--contents",
        str(contents),
    ]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    if proc.returncode != 0:
        raise RuntimeError(
            f"--contents-only failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
        )
    return json.loads((dest / "site-build.json").read_text())


class SiteServer:
    """site/serve.py serving ``root`` on 127.0.0.1, in its own process."""

    def __init__(self, root, log_path):
        self.port = free_port(8100, 8199)
        self.base = f"http://127.0.0.1:{self.port}/"
        self.log = open(log_path, "w")
        self.proc = subprocess.Popen(
            [sys.executable, str(SERVE_PY), "--dir", str(root), "--port", str(self.port)],
            stdout=self.log,
            stderr=subprocess.STDOUT,
        )
        try:
            wait_for_http(self.base + "index.html", timeout=30, proc=self.proc)
        except Exception:
            self.stop()
            raise

    def requests(self):
        """(method, path, status) of every request the server answered so far."""
        self.log.flush()
        rx = re.compile(r'"(\w+) (\S+) HTTP/[\d.]+" (\d{3})')
        text = Path(self.log.name).read_text(errors="replace")
        return [(m.group(1), m.group(2), int(m.group(3))) for m in rx.finditer(text)]

    def error_requests(self):
        """Requests the server answered with 4xx/5xx: includes those a Playwright context does
        not report (the browser's own favicon fetch, service-worker fetches)."""
        return [r for r in self.requests() if r[2] >= 400]

    def stop(self):
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.log.close()


class NetLog:
    """Responses and failed requests of a browser context (pages and workers)."""

    def __init__(self, context, origin):
        self.origin = origin
        self.responses = []  # (status, url, bytes or None)
        self.failed = []  # (url, failure)
        context.on("response", self._on_response)
        context.on("requestfailed", lambda r: self.failed.append((r.url, r.failure)))

    def _on_response(self, response):
        self.responses.append((response.status, response.url))

    def own(self, url):
        return url.startswith(self.origin)

    def own_errors(self):
        bad = [f"{s} {u}" for s, u in self.responses if self.own(u) and s >= 400]
        bad += [f"failed {u}: {f}" for u, f in self.failed if self.own(u)]
        return bad

    def fetched_ok(self, pattern):
        rx = re.compile(pattern)
        return [u for s, u in self.responses if self.own(u) and s < 400 and rx.search(u)]


class DriveLog:
    """The kernel's /api/drive requests (its file system calls on the browser's files), as
    ``(method, path)``: the Pyodide kernel's DriveFS sends one synchronous POST per stat,
    look-up, listing, read or write under /drive; JupyterLite's service worker answers them."""

    def __init__(self, context):
        self.requests = []
        context.on("request", self._on_request)

    def _on_request(self, request):
        if "/api/drive" not in request.url:
            return
        try:
            data = json.loads(request.post_data or "{}").get("data", {})
        except ValueError:
            data = {}
        self.requests.append((data.get("method"), data.get("path")))

    def since(self, mark):
        return self.requests[mark:]


def upload(page, name, text):
    """Upload a file into the file browser's current folder, as a student does (the upload
    button), and bring the launcher back to the front (JupyterLab opens the uploaded file)."""
    button = page.locator(
        '.jp-FileBrowser [data-command="filebrowser:upload"], .jp-FileBrowser [title^="Upload"]'
    ).first
    with page.expect_file_chooser() as chooser:
        button.click()
    chooser.value.set_files(files=[{"name": name, "mimeType": "text/plain", "buffer": text.encode()}])
    page.wait_for_selector(f'.jp-DirListing-item:has-text("{name}")', timeout=30000)
    launcher = page.locator(".lm-DockPanel-tabBar .lm-TabBar-tab", has_text="Launcher")
    if launcher.count():
        launcher.first.click()


# jupyter-threejs driven from the kernel without the pythreejs package (which needs numpy):
# raw widget models of its JavaScript classes, a box geometry shown by its PreviewView.
THREE_WITHOUT_NUMPY = """\
import ipywidgets as W, traitlets as T
class _Three(W.Widget):
    _model_module = T.Unicode("jupyter-threejs").tag(sync=True)
    _model_module_version = T.Unicode("^2.4.1").tag(sync=True)
class Box(_Three):
    _model_name = T.Unicode("BoxGeometryModel").tag(sync=True)
    width = T.Float(1.0).tag(sync=True)
    height = T.Float(1.0).tag(sync=True)
    depth = T.Float(1.0).tag(sync=True)
class ShadowMap(_Three):
    _model_name = T.Unicode("WebGLShadowMapModel").tag(sync=True)
    enabled = T.Bool(False).tag(sync=True)
    type = T.Unicode("PCFShadowMap").tag(sync=True)
class Preview(W.DOMWidget):
    _model_module = T.Unicode("jupyter-threejs").tag(sync=True)
    _view_module = T.Unicode("jupyter-threejs").tag(sync=True)
    _model_module_version = T.Unicode("^2.4.1").tag(sync=True)
    _view_module_version = T.Unicode("^2.4.1").tag(sync=True)
    _model_name = T.Unicode("PreviewModel").tag(sync=True)
    _view_name = T.Unicode("PreviewView").tag(sync=True)
    _width = T.Int(240).tag(sync=True)
    _height = T.Int(160).tag(sync=True)
    shadowMap = T.Instance(W.Widget).tag(sync=True, **W.widget_serialization)
    child = T.Instance(W.Widget).tag(sync=True, **W.widget_serialization)
    _wire = T.Bool(False).tag(sync=True)
box = Box(width=0.6, height=0.6, depth=0.6)
preview = Preview(child=box, shadowMap=ShadowMap())
preview"""


NOTEBOOK = ".jp-NotebookPanel:not(.lm-mod-hidden)"

#: JavaScript, with ``sel`` = NOTEBOOK: ``w``, the notebook panel in front as JupyterLab's shell
#: holds it (its ``content.model.cells`` are the notebook's cells), or a falsy value.
FRONT_PANEL = """const node = document.querySelector(sel);
                 const w = node && window.jupyterapp &&
                           [...window.jupyterapp.shell.widgets('main')].find(w => w.node === node);"""

#: JavaScript: a student's stored record of a path (what a save put in browser storage), or null.
STORED_RECORD = (
    "async (p) => { const s = await window.jupyterapp.serviceManager.contents.defaultDrive.storage;\n"
    "                                 return await s.getItem(p); }"
)

#: Opens a notebook as JupyterLab's "Open With → Notebook (no kernel)" does. Returns nothing:
#: Playwright would serialise the widget the command resolves to, its whole object graph.
OPEN_WITHOUT_KERNEL = """async (path) => { await window.jupyterapp.commands.execute('docmanager:open',
    {path, kernelPreference: {shouldStart: false, shouldReuse: false}}); }"""


def add_cell(page, text):
    """A new cell under the open notebook's first one, typed in, as a student does (no save)."""
    page.locator(f"{NOTEBOOK} .jp-Cell").first.locator(".jp-InputArea-prompt").click()
    page.keyboard.press("Escape")
    page.keyboard.press("b")
    page.keyboard.press("Enter")
    page.keyboard.insert_text(text)
    page.keyboard.press("Escape")


def notebook_text(page):
    """The sources of the open notebook's cells, one after another: what the notebook in front
    holds. Read from its model, not from the page's text, which lags behind it (markdown is
    rendered and editors are created after the cells are attached)."""
    text = page.evaluate(
        f"""(sel) => {{ {FRONT_PANEL}
                      const cells = w && w.content && w.content.model && w.content.model.cells;
                      if (!cells) return null;
                      return Array.from({{length: cells.length}},
                                        (_, i) => cells.get(i).sharedModel.getSource()).join('\\n'); }}""",
        NOTEBOOK,
    )
    if text is None:
        raise AssertionError("no notebook is open in front")
    return text


def stored(page, path):
    """The student's stored record of ``path`` (its ``content`` is the notebook), or None if never saved."""
    return page.evaluate(STORED_RECORD, path)


class Lite:
    """One page of the site."""

    def __init__(self, page, base):
        self.page = page
        self.base = base
        self.page_errors = []
        self.console = []
        page.on("pageerror", lambda e: self.page_errors.append(str(e)))
        page.on("console", lambda m: self.console.append(f"{m.type}: {m.text}"))

    def matching_console(self, *needles):
        """Console messages and page errors containing any of ``needles``."""
        return [c for c in self.console + self.page_errors if any(n in c for n in needles)]

    # -- the application
    def open(self, url="", timeout=60):
        self.page.goto(self.base + url)
        self.wait_app(timeout)

    def wait_saved(self, timeout=60):
        """Wait until no tab is dirty (the save landed). A dialog in the way (File Changed, File
        Save Error) fails at once with its text and the course's notices, not by a timeout."""
        self.page.wait_for_function(
            "() => !document.querySelector('.lm-TabBar-tab.jp-mod-dirty')"
            " || document.querySelector('.jp-Dialog')",
            timeout=timeout * 1000,
        )
        dialog = self.page.locator(".jp-Dialog")
        if dialog.count():
            notices = self.page.locator("[data-course-notice]").all_inner_texts()
            raise AssertionError(
                f"a dialog instead of a save: {dialog.first.inner_text()!r}; notices: {notices}"
            )

    def wait_notebook_shown(self, timeout=120):
        """Wait until the open notebook's file is loaded and every cell of it is in the page.
        Before its content arrives a notebook panel holds one empty cell; then JupyterLab attaches
        a long notebook's cells over several frames, so right after the first cell shows, text
        further down may be missing (a check that a cell is there, or is not, would read a
        half-drawn notebook)."""
        self.page.wait_for_function(
            f"""(sel) => {{ {FRONT_PANEL}
                          const n = w && w.context && w.context.isReady && w.content.model.cells.length;
                          return !!n && node.querySelectorAll('.jp-Notebook .jp-Cell').length === n; }}""",
            arg=NOTEBOOK,
            timeout=timeout * 1000,
        )

    def open_notebook(self, path, kernel=False, same_page=False, timeout=120):
        """Open ``path`` in JupyterLab in a new page life and wait until all its cells are shown.

        ``kernel=True``: as a student's link does (``lab/index.html?path=``), which starts the
        notebook's Pyodide kernel. ``kernel=False``: as "Open With → Notebook (no kernel)" does, for
        tests of files, storage and notices, which need no Python: a kernel start is the slowest
        thing the site does. The layout an earlier page life left is cleared first (``?reset``):
        JupyterLab would reopen its notebooks, each with its kernel. ``same_page=True`` (no
        kernel only): in the page as it is, beside the notebooks already open."""
        if kernel:
            self.open("lab/index.html?path=" + urllib.parse.quote(path))
        else:
            if not same_page:
                self.open("lab/index.html?reset")
            self.page.evaluate(OPEN_WITHOUT_KERNEL, path)
        self.wait_notebook_shown(timeout)

    def wait_app(self, timeout=60):
        self.page.wait_for_selector(".jp-DirListing-content", timeout=timeout * 1000)

    def listed_files(self):
        self.page.wait_for_selector(".jp-DirListing-item", timeout=30000)
        return self.page.locator(".jp-DirListing-item .jp-DirListing-itemText").all_inner_texts()

    def config_data(self):
        """The merged #jupyter-config-data of the running app."""
        return json.loads(self.page.locator("#jupyter-config-data").text_content())

    # -- notebooks and the kernel
    def new_notebook(self, timeout=60):
        self.page.locator('.jp-LauncherCard[data-category="Notebook"]').first.click()
        self.page.wait_for_selector(f"{NOTEBOOK} .jp-Cell", timeout=timeout * 1000)

    def kernel_status(self):
        return self.page.evaluate(
            """(sel) => { const el = document.querySelector(sel + ' .jp-Notebook-ExecutionIndicator');
                          return el ? el.getAttribute('data-status') : null; }""",
            NOTEBOOK,
        )

    def wait_kernel_idle(self, timeout=120):
        """Seconds until the notebook's kernel reports idle (after having started)."""
        t0 = time.monotonic()
        self.page.wait_for_function(
            """(sel) => { const el = document.querySelector(sel + ' .jp-Notebook-ExecutionIndicator');
                          return el && el.getAttribute('data-status') === 'idle'; }""",
            arg=NOTEBOOK,
            timeout=timeout * 1000,
        )
        return time.monotonic() - t0

    def cells(self):
        return self.page.locator(f"{NOTEBOOK} .jp-Notebook .jp-Cell")

    def run_cell(self, code, timeout=120):
        """Type ``code`` into the last (empty) cell, Shift+Enter, return the output text."""
        cells = self.cells()
        n = cells.count()
        cell = cells.nth(n - 1)
        editor = cell.locator(".cm-content")
        editor.click()
        if editor.inner_text().strip():
            raise AssertionError(f"the last cell is not empty: {editor.inner_text()!r}")
        self.page.keyboard.insert_text(code)
        self.page.keyboard.press("Shift+Enter")
        prompt = cell.locator(".jp-InputPrompt")
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            text = prompt.inner_text().strip()
            if re.fullmatch(r"\[\d+\]:", text):
                break
            time.sleep(0.1)
        else:
            raise AssertionError(
                f"cell did not finish within {timeout} s: {code!r} (prompt {text!r})\n"
                + "\n".join(self.console[-30:])
            )
        # the new empty cell that Shift+Enter appended
        self.page.wait_for_function(
            "([sel, n]) => document.querySelectorAll(sel + ' .jp-Notebook .jp-Cell').length > n",
            arg=[NOTEBOOK, n],
            timeout=10000,
        )
        return cell

    def output_text(self, cell):
        return "\n".join(cell.locator(".jp-OutputArea-output").all_inner_texts()).strip()

    def wait_output(self, cell, predicate, timeout=20, what="output"):
        deadline = time.monotonic() + timeout
        text = ""
        while time.monotonic() < deadline:
            text = self.output_text(cell)
            if predicate(text):
                return text
            time.sleep(0.1)
        raise AssertionError(f"{what} not seen within {timeout} s; output is {text!r}")
