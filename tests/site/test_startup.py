"""What a student sees while the site starts Python, and when it cannot (site/course/startup.js,
the kernel worker's shim site/course/worker/kernel-files.js, the plan static/course/startup.json).

One browser profile opens the root page twice (module fixture ``visits``): the first visit is a
cold start (empty profile), the second a warm one (same profile, a new page). Everything the
student sees in the start-up notice is recorded by a MutationObserver from the first script of
the page on. The failure test serves a copy of the session site whose configuration points
Pyodide at a closed port of 127.0.0.1: a real refused connection, the browser's path for a
blocked CDN or no network.
"""

import functools
import json
import re
import shutil
import sys
import threading
import time

import pytest

from browser_support import free_port
from conftest import new_context
from lite_support import REPO, Lite, SiteServer, linked_copy

sys.path.append(str(REPO / "site"))  # appended: site/build.py must not shadow PyPA's `build`
import serve  # noqa: E402  (site/serve.py's handler, for the holding server)

KERNEL_PLUGIN = "@jupyterlite/pyodide-kernel-extension:kernel"
START_TIMEOUT = 300  # s: a cold Pyodide start under a loaded 2-core machine
STEP_TITLES = [
    "Loading the interface",
    "Loading Python",
    "Loading packages",
    "Starting the kernel",
    "Python is ready",
]

#: Records every distinct state of the start-up notice: its text and data attributes.
RECORDER = """
window.__startupSeen = [];
new MutationObserver(() => {
  const el = document.querySelector('[data-course-notice="startup"]');
  const seen = el ? {text: el.innerText.replace(/\\s+/g, ' ').trim(), level: el.dataset.level,
                     step: el.dataset.step, n: Number(el.dataset.n), m: Number(el.dataset.m)}
                  : {text: null};
  const last = window.__startupSeen[window.__startupSeen.length - 1];
  if (!last || last.text !== seen.text) window.__startupSeen.push({t: performance.now() / 1000, ...seen});
}).observe(document, {subtree: true, childList: true, characterData: true, attributes: true});
"""

NOTICE = '[data-course-notice="startup"]'

KERNEL_STATUS = """() => {
  const app = window.jupyterapp;
  if (!app) return null;
  for (const w of app.shell.widgets('main')) {
    const k = w.sessionContext && w.sessionContext.session && w.sessionContext.session.kernel;
    if (k) return k.status;
  }
  return null;
}"""


def plan_of(site):
    return json.loads((site.root / "static" / "course" / "startup.json").read_text())


def visit(ctx, server):
    """Open the root page (the index notebook in JupyterLab) until its kernel is idle and the
    start-up notice has gone; returns what the student saw and the start's history."""
    page = ctx.new_page()
    lite = Lite(page, server.base)
    page.add_init_script(RECORDER)
    mark = len(server.requests())
    t0 = time.monotonic()
    page.goto(server.base)
    page.wait_for_function(
        "() => window.courseSite && courseSite.startup.history.some(h => h.step === 'ready')",
        timeout=START_TIMEOUT * 1000,
    )
    seconds = time.monotonic() - t0
    # ready was said on 'idle'; the kernel may be busy a moment later (the page's first requests)
    page.wait_for_function(f"() => ({KERNEL_STATUS})() === 'idle'", timeout=30000)
    status = page.evaluate(KERNEL_STATUS)
    page.wait_for_selector(NOTICE, state="detached", timeout=10000)
    result = dict(
        seconds=seconds,
        status=status,
        seen=page.evaluate("window.__startupSeen"),
        history=page.evaluate("courseSite.startup.history"),
        requests=server.requests()[mark:],
        errors=list(lite.page_errors),
    )
    page.close()
    return result


@pytest.fixture(scope="module")
def visits(browser, server):
    ctx, _ = new_context(browser, server)
    cold = visit(ctx, server)
    warm = visit(ctx, server)
    ctx.close()
    print(f"\nstart to kernel idle: cold {cold['seconds']:.1f} s, warm {warm['seconds']:.1f} s")
    return cold, warm


def first_index(seen, needle):
    return next((i for i, s in enumerate(seen) if s["text"] and s["text"].startswith(needle)), None)


# --------------------------------------------------------------------------- progress


def test_startup_names_each_step_in_order_until_the_kernel_is_idle(visits):
    cold, _ = visits
    seen = cold["seen"]
    at = [first_index(seen, title) for title in STEP_TITLES]
    assert None not in at, "steps seen: " + "\n".join(f"{s['t']:.1f} {s['text']}" for s in seen)
    assert at == sorted(at), f"steps out of order: {dict(zip(STEP_TITLES, at))}"
    # each step is numbered and timed while it runs
    for title, index in zip(STEP_TITLES[:4], at):
        assert re.search(rf"Step {STEP_TITLES.index(title) + 1} of 4 · \d+ s", seen[index]["text"]), seen[
            index
        ]
    assert cold["status"] == "idle"
    assert seen[-1]["text"] is None  # then the notice goes
    assert [s for s in seen if s.get("level") in ("warning", "error")] == []
    assert cold["errors"] == []


def test_startup_counts_the_package_files_up_to_all_of_them(visits, site):
    cold, _ = visits
    m = len(plan_of(site)["packages"])
    assert m >= 10  # the kernel's own packages at least (IPython, jedi, ...)
    counts = [(s["n"], s["m"]) for s in cold["seen"] if s.get("step") == "packages"]
    shown = [
        tuple(map(int, re.search(r"Packages: (\d+) of (\d+)", s["text"]).groups()))
        for s in cold["seen"]
        if s.get("step") == "packages"
    ]
    assert shown and {mm for _, mm in shown} == {m}, shown
    ns = [n for n, _ in shown]
    assert ns == sorted(ns) and ns[-1] > ns[0], ns  # n grows
    kernel = [s for s in cold["seen"] if s.get("step") == "kernel"]
    assert kernel and kernel[0]["n"] == m == kernel[0]["m"], kernel[:1]  # all m in before step 4
    assert counts and counts[-1][0] <= m


def test_plan_lists_the_files_the_kernel_really_fetched(visits, site):
    """m is not a guess: every package file of the plan was requested on the cold start, and
    every wheel the server sent while the kernel started is in the plan."""
    cold, _ = visits
    plan = plan_of(site)
    planned = {"/" + p["url"] for p in plan["packages"]}
    fetched = {
        path.split("?")[0] for _, path, status in cold["requests"] if path.split("?")[0].endswith(".whl")
    }
    assert planned - fetched == set()
    assert fetched - planned == set()


# --------------------------------------------------------------------------- warm start


def test_warm_start_reads_the_kernel_files_from_the_browser(visits, site):
    cold, warm = visits
    plan = plan_of(site)
    kept = {"/" + f["url"] for f in plan["core"] + plan["packages"] if not f["url"].startswith("pyodide:")}
    kept |= {
        "/static/pyodide/" + f["url"].removeprefix("pyodide:")
        for f in plan["core"]
        if f["url"].startswith("pyodide:")
    }
    cold_paths = {path.split("?")[0] for _, path, _ in cold["requests"]}
    assert (
        "/static/pyodide/pyodide.asm.wasm" in kept and kept & cold_paths == kept
    )  # the cold start fetched them all
    warm_paths = {path.split("?")[0] for _, path, _ in warm["requests"]}
    assert warm_paths & kept == set(), sorted(warm_paths & kept)
    ready = [h for h in warm["history"] if h["step"] == "ready"][-1]
    assert ready["fromCache"] == len(kept) and ready["fromNetwork"] == 0, ready
    assert any("from this browser's cache" in (s["text"] or "") for s in warm["seen"])
    assert warm["status"] == "idle" and warm["errors"] == []


# --------------------------------------------------------------------------- pages without a kernel


def test_file_list_page_shows_the_interface_step_only(fresh):
    lite, _ = fresh
    lite.page.add_init_script(RECORDER)
    lite.page.goto(lite.base + "tree/index.html")
    lite.page.wait_for_selector(".jp-DirListing-item", timeout=60000)
    lite.page.wait_for_selector(NOTICE, state="detached", timeout=15000)
    steps = [h["step"] for h in lite.page.evaluate("courseSite.startup.history")]
    assert steps == ["interface"]
    seen = lite.page.evaluate("window.__startupSeen")
    assert any((s["text"] or "").startswith("Loading the interface") for s in seen)


# --------------------------------------------------------------------------- Pyodide cannot load


@pytest.fixture(scope="module")
def blocked_site(site, tmp_path_factory):
    """The session site, its kernel's pyodideUrl at a port where nothing listens."""
    root = linked_copy(site.root, tmp_path_factory.mktemp("blocked") / "_output", ["jupyter-lite.json"])
    port = free_port(8300, 8399)  # free: nothing listens, the connection is refused
    config = json.loads((site.root / "jupyter-lite.json").read_text())
    settings = config["jupyter-config-data"]["litePluginSettings"][KERNEL_PLUGIN]
    settings["pyodideUrl"] = f"http://127.0.0.1:{port}/pyodide/pyodide.mjs"
    (root / "jupyter-lite.json").write_text(json.dumps(config))
    yield root, f"127.0.0.1:{port}"
    shutil.rmtree(root.parent, ignore_errors=True)


def test_pyodide_that_cannot_load_yields_a_message_with_what_to_do(browser, blocked_site, tmp_path):
    root, host = blocked_site
    server = SiteServer(root, tmp_path / "serve.log")
    ctx, _ = new_context(browser, server)
    try:
        page = ctx.new_page()
        lite = Lite(page, server.base)
        page.add_init_script(RECORDER)
        t0 = time.monotonic()
        page.goto(server.base)
        error = page.wait_for_selector(f'{NOTICE}[data-level="error"]', timeout=120000)
        seconds = time.monotonic() - t0
        text = " ".join(error.inner_text().split())
        assert error.get_attribute("role") == "alert"
        assert text.startswith("Python could not be loaded")
        assert f"could not load Python (Pyodide) from {host}" in text
        for advice in (
            "reload the page",
            "school or company network",
            "self-hosted site",
            "File → Download",
            "Jupyter on your computer",
        ):
            assert advice in text, f"{advice!r} not in {text!r}"
        # a real failure, not a slow start taken for one: the kernel never became idle
        assert page.evaluate(KERNEL_STATUS) != "idle"
        assert seconds < 90
        # its button downloads the open notebook
        with page.expect_download(timeout=30000) as download:
            error.query_selector('button:has-text("Download this notebook")').click()
        assert download.value.suggested_filename.endswith(".ipynb")
        assert error.query_selector('button:has-text("Reload the page")') is not None
        # it stays after the student's action (no "ready" after it)
        assert page.locator(f'{NOTICE}[data-level="error"]').count() == 1
        assert [h["step"] for h in page.evaluate("courseSite.startup.history")][-1] == "failed"
        # JupyterLite's own unhandled rejection of the kernel's start, nothing else
        assert [e for e in lite.page_errors if host not in e] == []
        print("\n" + text)
    finally:
        ctx.close()
        server.stop()


# --------------------------------------------------------------------------- a slow start


class HoldingServer:
    """site/serve.py's handler in this process, holding back one file until ``release()``: a
    connection that stalls on one download, as a congested school network does."""

    def __init__(self, root, held_path):
        self.held_path = held_path
        self.released = threading.Event()
        self.asked = threading.Event()
        outer = self

        class Handler(serve.SiteHandler):
            def do_GET(self):
                if self.path.split("?")[0] == outer.held_path:
                    outer.asked.set()
                    outer.released.wait(timeout=300)
                super().do_GET()

        port = free_port(8400, 8499)
        self.httpd = serve.SiteServer(("127.0.0.1", port), functools.partial(Handler, directory=str(root)))
        self.httpd.quiet = True
        threading.Thread(target=self.httpd.serve_forever, daemon=True).start()
        self.base = f"http://127.0.0.1:{port}/"

    def release(self):
        self.released.set()

    def stop(self):
        self.released.set()
        self.httpd.shutdown()
        self.httpd.server_close()


#: The plan's times for the stalled-download test: seconds, not the site's 20 and 90 (which
#: tests/test_site_progress.py checks the build writes); startup.js reads them from the plan.
QUICK = {"quiet_s": 5, "stalled_s": 15}


@pytest.fixture(scope="module")
def quick_site(site, tmp_path_factory):
    """The session site, its start-up plan with the QUICK times."""
    root = linked_copy(
        site.root, tmp_path_factory.mktemp("quick") / "_output", ["static/course/startup.json"]
    )
    plan = {**plan_of(site), **QUICK}
    (root / "static" / "course" / "startup.json").write_text(json.dumps(plan))
    return root


def test_a_stalled_download_says_still_loading_then_warns_and_the_start_then_completes(
    browser, site, quick_site
):
    """No file for quiet_s during a step: the notice says "Still loading" (an info), not before;
    after stalled_s it warns with what to check (never an error). Once the file arrives the
    warning goes and the start goes on to an idle kernel."""
    held = "/" + plan_of(site)["packages"][-1]["url"]
    quiet, stalled = QUICK["quiet_s"], QUICK["stalled_s"]
    server = HoldingServer(quick_site, held)
    ctx, _ = new_context(browser, server)
    try:
        page = ctx.new_page()
        lite = Lite(page, server.base)
        page.add_init_script(RECORDER)
        page.goto(server.base)
        assert server.asked.wait(timeout=START_TIMEOUT), f"{held} was never requested"
        still = page.wait_for_selector(
            f'{NOTICE}[data-step="packages"]:has-text("Still loading")', timeout=120000
        )
        assert still.get_attribute("data-level") == "info"
        stalled_notice = page.wait_for_selector(
            f'{NOTICE}[data-step="packages"]:has-text("Still not ready after")', timeout=150000
        )
        assert stalled_notice.get_attribute("data-level") == "warning"
        # not before its time, on the page's own clock: counted from the last file the page got
        # (the time n of m last grew), which may be before the held file was even asked for.
        # Only the packages step counts: on a loaded machine an earlier step may be slow enough
        # to earn its own notice at these short times.
        seen = page.evaluate("window.__startupSeen")
        for needle, after in (("Still loading", quiet), ("Still not ready after", stalled)):
            first = next(x for x in seen if x.get("step") == "packages" and needle in (x["text"] or ""))
            last_file = min(x["t"] for x in seen if x.get("step") == "packages" and x["n"] == first["n"])
            assert first["t"] - last_file >= after - 0.5, (
                f"{needle!r} {first['t'] - last_file:.1f} s after the last file"
            )
        assert "check the connection and reload the page" in " ".join(stalled_notice.inner_text().split())
        released_at = page.evaluate("performance.now() / 1000")
        server.release()
        page.wait_for_function(
            "() => courseSite.startup.history.some(h => h.step === 'ready')", timeout=START_TIMEOUT * 1000
        )
        page.wait_for_function(f"() => ({KERNEL_STATUS})() === 'idle'", timeout=30000)
        seen = page.evaluate("window.__startupSeen")
        assert [s for s in seen if s.get("level") == "error"] == [], seen
        # the warning goes with the file (a slow kernel step may later earn its own, at these times)
        arrived = [s for s in seen if s["t"] > released_at and s.get("n") == s.get("m")]
        assert arrived and arrived[0].get("level") != "warning", arrived[:2]
        assert lite.page_errors == []
    finally:
        ctx.close()
        server.stop()
