#!/usr/bin/env python
"""Measure the JupyterLite site: size, first-load bytes, time to UI ready and to a live kernel.

    .venv/bin/python benchmarks/bench_site.py [--runs 3] [--no-compare] [--importtime]
    .venv/bin/python benchmarks/bench_site.py --cold-warm [--runs 3] [--no-compare] [--site LABEL=DIR ...]

Not part of the test run (nothing here passes or fails). It builds, into a temporary folder:

1. the deployable site (`make site`: Pyodide from its CDN): size, files, source maps;
2. the site the tests serve (``--offline-test-pyodide``, or ``--pyodide-dir $ROTLIB_PYODIDE_DIR``)
   and, for comparison, the same without the kernel start-up step (``--plain-kernel-start``:
   Pyodide's own stdlib, whose imports search the browser's drive while the kernel starts) and
   without preloading (plain JupyterLite: the kernel piplite-installs its packages one by one,
   ipywidgets needs ``%pip install``).

The kernel start is split into its steps: the JupyterLite kernel worker's own steps
(initRuntime = Pyodide boot + the preloaded packages, initPackageManager = ``import piplite``,
initKernel = ``import pyodide_kernel``, which imports and sets up IPython, initGlobals), timed by
console markers the benchmark inserts into the worker script as the browser fetches it (the
site's files are not changed), and Pyodide's "Loading ..."/"Loaded ..." messages; the kernel's
/api/drive requests (one synchronous round trip through the page per file-system call in /drive)
are counted. ``--importtime`` adds a run per variant with PYTHONPROFILEIMPORTTIME set (through
the same interception of jupyter-lite.json) and prints the cumulative import time of IPython,
pyodide_kernel, piplite, ... (each with what it imports first; slower than a plain run: its own
overhead).

Then, per run, in a new browser profile (cold cache, empty storage), headless Chromium opens
JupyterLab, creates a notebook, runs ``6 * 7`` (kernel ready = its result is back), shows an
ipywidgets slider (working widget) and a jupyter-threejs view. Bytes and responses are counted
by the server (every file it sent, also those fetched by the service worker, which Playwright
does not report), and the gzip size of the same files is given as what a compressing host
(GitHub Pages) would send. Medians over the runs; the machine's load average is printed
because this 2-core machine is shared.

``--cold-warm`` measures only the start a student sees, first visit against later ones, on the
test site served with GitHub Pages' caching header (``serve.py --max-age 600``). Per run, in
one new browser profile, the root page (the index notebook in JupyterLab) is opened three times,
each until the result of a first cell, ``1 + 1``, is back:
cold (empty profile), warm (same profile: HTTP cache, service worker and the course's kernel-file
cache in Cache Storage), and warm with the course's cache emptied first (HTTP cache only: what
the kernel files cost without site/course/worker/kernel-files.js). Side by side: seconds from
page open to the first result and to kernel idle, the steps of the start-up notice, and what
the server sent. The sites measured, interleaved in the same run: this build, the same with its
start-up modules as source only (``--no-bytecode``; not with ``--no-compare``), and every
``--site LABEL=DIR`` (a site built from another commit, say).
"""

import argparse
import gzip
import json
import os
import re
import statistics
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests"))
sys.path.insert(0, str(REPO / "tests" / "site"))

from browser_support import launch_chromium  # noqa: E402
from lite_support import (  # noqa: E402
    THREE_WITHOUT_NUMPY,
    DriveLog,
    Lite,
    NetLog,
    SiteServer,
    build_site,
    full_pyodide_dir,
    labelled_site,
)

SLIDER = "import ipywidgets as w\nslider = w.IntSlider(value=5)\nslider"
COMPRESSIBLE = {".js", ".mjs", ".css", ".json", ".html", ".svg", ".ipynb", ".txt", ".wasm", ".map"}


def tree_size(root):
    files = [p for p in root.rglob("*") if p.is_file()]
    return sum(p.stat().st_size for p in files), len(files)


def size_table(root):
    total, count = tree_size(root)
    maps = list(root.rglob("*.map"))
    parts = sorted(((tree_size(p)[0], p.name) for p in root.iterdir() if p.is_dir()), reverse=True)
    return total, count, maps, parts


class Served:
    """Bytes the static server sent for a slice of its request log."""

    def __init__(self, root):
        self.root = Path(root)
        self._gz = {}

    def path_of(self, url_path):
        rel = url_path.split("?", 1)[0].split("#", 1)[0].lstrip("/")
        p = self.root / rel
        return p / "index.html" if p.is_dir() else p

    def gz_size(self, p):
        if p not in self._gz:
            data = p.read_bytes()
            self._gz[p] = len(gzip.compress(data, 6)) if p.suffix in COMPRESSIBLE else len(data)
        return self._gz[p]

    def totals(self, requests):
        raw = gz = n = 0
        for _, path, status in requests:
            n += 1
            p = self.path_of(path)
            if status == 200 and p.is_file():
                raw += p.stat().st_size
                gz += self.gz_size(p)
        return n, raw, gz


#: The kernel worker's start-up steps (JupyterLite's PyodideRemoteKernel.initialize), in order.
WORKER_STEPS = ("initRuntime", "initFilesystem", "initPackageManager", "initKernel", "initGlobals")
STEP_LABELS = {
    "spawn": "new notebook -> kernel worker starts",
    "boot": "Pyodide boot (wasm, stdlib)",
    "packages": "preloaded packages (fetch, install)",
    "initFilesystem": "mount the drive",
    "initPackageManager": "import piplite",
    "initKernel": "import pyodide_kernel (IPython: import, shell)",
    "initGlobals": "kernel globals",
    "first_execute": "first execute (6 * 7) -> result",
}


def instrument_worker(js):
    """The kernel worker script with a console marker at the start of each step (the page's copy
    only: the site's files are untouched)."""
    for step in ("initialize", *WORKER_STEPS):  # every definition: subclasses override some
        js = js.replace(
            f"async {step}(e){{", f"async {step}(e){{console.log('BENCHSTEP {step} '+Date.now());"
        )
    return js.replace(
        "null==(t=this._initializer)||t.resolve()",
        "console.log('BENCHSTEP ready '+Date.now()),null==(t=this._initializer)||t.resolve()",
    )


def with_env(config_text, env):
    """jupyter-lite.json with extra loadPyodideOptions.env entries."""
    data = json.loads(config_text)
    for settings in data.get("jupyter-config-data", {}).get("litePluginSettings", {}).values():
        options = settings.setdefault("loadPyodideOptions", {})
        options["env"] = {**options.get("env", {}), **env}
    return json.dumps(data)


def step_times(marks, t_click, t_result):
    """Seconds per start-up step from the worker's markers and Pyodide's messages."""
    at = {}
    for t, name in marks:
        at.setdefault(name, t)
    if any(name not in at for name in ("initialize", *WORKER_STEPS, "ready")):
        return {}
    out = {"spawn": at["initialize"] - t_click}
    loading = at.get("loading")
    loaded = at.get("loaded")
    if loading and loaded and at["initRuntime"] <= loading <= loaded <= at["initFilesystem"]:
        out["boot"] = loading - at["initRuntime"]
        out["packages"] = at["initFilesystem"] - loading
    else:
        out["boot"] = at["initFilesystem"] - at["initRuntime"]
    names = [*WORKER_STEPS, "ready"]
    for a, b in zip(names[1:], names[2:]):
        out[a] = at[b] - at[a]
    out["first_execute"] = t_result - at["ready"]
    return {k: v / 1000 for k, v in out.items()}


IMPORTTIME = re.compile(r"import time:\s+(\d+) \|\s+(\d+) \| (\s*)(\S+)")


def one_run(browser, server, served, plain=False, importtime=False):
    ctx = browser.new_context(viewport={"width": 1400, "height": 900}, service_workers="allow")
    ctx.set_default_timeout(120000)
    net = NetLog(ctx, server.base.rstrip("/"))
    drive = DriveLog(ctx)
    marks = []  # (ms since the epoch, step) from the worker
    imports = {}  # top-level module -> cumulative import seconds (with --importtime)

    def worker_script(route):
        response = route.fetch()
        route.fulfill(response=response, body=instrument_worker(response.text()))

    def lite_config(route):
        response = route.fetch()
        route.fulfill(response=response, body=with_env(response.text(), {"PYTHONPROFILEIMPORTTIME": "1"}))

    def on_worker_console(message):
        text = message.text
        m = re.match(r"BENCHSTEP (\w+) (\d+)", text)
        if m:
            marks.append((int(m.group(2)), m.group(1)))
        elif text.startswith("Loading ") and not any(n == "loading" for _, n in marks):
            marks.append((time.time() * 1000, "loading"))
        elif text.startswith("Loaded "):
            marks.append((time.time() * 1000, "loaded"))
        elif importtime:
            for m in IMPORTTIME.finditer(text):  # each module once, nested under its importer
                imports.setdefault(m.group(4), int(m.group(2)) / 1e6)

    ctx.route(re.compile(r"/comlink\.worker\.[0-9a-f]+\.js(\?.*)?$"), worker_script)
    if importtime:
        ctx.route(re.compile(r"/jupyter-lite\.json(\?.*)?$"), lite_config)
    lite = Lite(ctx.new_page(), server.base)
    lite.page.on("worker", lambda w: w.on("console", on_worker_console))
    start = len(server.requests())
    r = {}
    t0 = time.monotonic()
    try:
        lite.page.goto(server.base + "lab/index.html")
        lite.page.wait_for_selector('.jp-LauncherCard[data-category="Notebook"]', timeout=120000)
        r["ui_ready"] = time.monotonic() - t0
        drive_mark = len(drive.requests)
        t_click = time.time() * 1000
        lite.new_notebook()
        t1 = time.monotonic()
        cell = lite.run_cell("6 * 7", timeout=600)
        assert lite.output_text(cell) == "42", lite.output_text(cell)
        r["kernel_ready"] = time.monotonic() - t0
        r["kernel_from_new_notebook"] = time.monotonic() - t1
        r["steps"] = step_times(marks, t_click, time.time() * 1000)
        r["drive_at_start"] = len(drive.since(drive_mark))
        r["imports"] = imports
        if importtime:
            return r
        code = ("%pip install -q ipywidgets\n" if plain else "") + SLIDER
        cell = lite.run_cell(code, timeout=600)
        cell.locator(".widget-slider").wait_for(timeout=120000)
        r["widget"] = time.monotonic() - t0
        lite.page.wait_for_timeout(500)
        r["to_widget"] = served.totals(server.requests()[start:])
        r["pw_responses"] = len(net.responses)
        cell = lite.run_cell(THREE_WITHOUT_NUMPY, timeout=300)
        cell.locator(".jp-OutputArea-output canvas").wait_for(timeout=120000)
        lite.page.wait_for_timeout(500)
        r["threejs"] = time.monotonic() - t0
        r["to_threejs"] = served.totals(server.requests()[start:])
    finally:
        ctx.close()
    return r


def measure(browser, variants, runs, log_dir, importtime=False):
    """Runs of each (label, root, plain) variant, interleaved so that they share the machine's
    load alike; with ``importtime`` one more run each, with PYTHONPROFILEIMPORTTIME."""
    servers = {
        label: (SiteServer(root, log_dir / f"serve-{label}.log"), Served(root), plain)
        for label, root, plain in variants
    }
    results = {label: [] for label in servers}
    imports = {}
    try:
        for i in range(runs):
            for label, (server, served, plain) in servers.items():
                r = one_run(browser, server, served, plain=plain)
                steps = ", ".join(f"{k} {v:.1f}" for k, v in r["steps"].items())
                print(
                    f"  {label} run {i + 1}: UI {r['ui_ready']:.1f} s, kernel {r['kernel_ready']:.1f} s "
                    f"({r['kernel_from_new_notebook']:.1f} s after new notebook: {steps}), "
                    f"{r['drive_at_start']} /api/drive requests at start, "
                    f"widget {r['widget']:.1f} s, {r['to_widget'][1] / 1e6:.1f} MB in "
                    f"{r['to_widget'][0]} responses  (load {os.getloadavg()[0]:.1f})",
                    flush=True,
                )
                results[label].append(r)
        if importtime:
            for label, (server, served, plain) in servers.items():
                r = one_run(browser, server, served, plain=plain, importtime=True)
                imports[label] = r
                print(
                    f"  {label} importtime run: kernel {r['kernel_from_new_notebook']:.1f} s after new "
                    f"notebook, slowest imports "
                    + ", ".join(
                        f"{k} {v:.2f} s" for k, v in sorted(r["imports"].items(), key=lambda kv: -kv[1])[:8]
                    )
                    + f"  (load {os.getloadavg()[0]:.1f})",
                    flush=True,
                )
    finally:
        for server, _, _ in servers.values():
            server.stop()
    return results, imports


class CachingSiteServer(SiteServer):
    """site/serve.py with ``--max-age`` (GitHub Pages sends Cache-Control: max-age=600)."""

    def __init__(self, root, log_path, max_age=600):
        import subprocess
        from browser_support import free_port, wait_for_http
        from lite_support import SERVE_PY

        self.port = free_port(8100, 8199)
        self.base = f"http://127.0.0.1:{self.port}/"
        self.log = open(log_path, "w")
        self.proc = subprocess.Popen(
            [
                sys.executable,
                str(SERVE_PY),
                "--dir",
                str(root),
                "--port",
                str(self.port),
                "--max-age",
                str(max_age),
            ],
            stdout=self.log,
            stderr=subprocess.STDOUT,
        )
        wait_for_http(self.base + "index.html", timeout=30, proc=self.proc)


#: The start-up notice's steps (site/course/startup.js), in order.
START_STEPS = ("interface", "python", "packages", "kernel", "ready")
EMPTY_COURSE_CACHE = """async () => {
  for (const name of await caches.keys()) {
    if (name.startsWith('course-kernel-files')) await caches.delete(name);
  }
}"""


#: Runs ``1 + 1`` in the notebook in front, as its first cell would: resolves when the result is back.
FIRST_RESULT = """async () => {
  const widget = window.jupyterapp.shell.currentWidget;
  const kernel = widget.context.sessionContext.session.kernel;
  let result = null;
  const future = kernel.requestExecute({ code: '1 + 1' });
  future.onIOPub = (msg) => {
    if (msg.header.msg_type === 'execute_result') result = msg.content.data['text/plain'];
  };
  await future.done;
  return result;
}"""


def start_visit(ctx, server, served, empty_course_cache=False):
    """Open the root page until the first cell's result is back: seconds (to kernel idle and to
    the result), the start-up notice's steps, what the server sent."""
    page = ctx.new_page()
    if empty_course_cache:
        page.goto(server.base + "static/course/startup.json")  # an origin page to reach Cache Storage
        page.evaluate(EMPTY_COURSE_CACHE)
    mark = len(server.requests())
    t0 = time.monotonic()
    page.goto(server.base)
    page.wait_for_function(
        "() => window.courseSite && courseSite.startup.history.some(h => h.step === 'ready')",
        timeout=600000,
        polling=50,
    )
    seconds = time.monotonic() - t0
    result = page.evaluate(FIRST_RESULT)
    first_result = time.monotonic() - t0
    if result != "2":
        raise RuntimeError(f"the first cell, 1 + 1, gave {result!r}")
    history = page.evaluate("courseSite.startup.history")
    page.wait_for_load_state("networkidle")  # late requests (settings, icons) and cache writes land
    page.close()
    at = {}
    for h in history:
        at.setdefault(h["step"], h["at"])
    steps = {a: at[b] - at[a] for a, b in zip(START_STEPS, START_STEPS[1:]) if a in at and b in at}
    ready = [h for h in history if h["step"] == "ready"][-1]
    return {
        "seconds": seconds,
        "first_result": first_result,
        "steps": steps,
        "served": served.totals(server.requests()[mark:]),
        "from_cache": ready["fromCache"],
        "from_network": ready["fromNetwork"],
    }


def cold_warm_sites(args, tmp):
    """[(label, built site)] to compare: this build and, unless --no-compare, the same with its
    start-up modules as source only (--no-bytecode); then every --site LABEL=DIR."""
    others = [labelled_site(spec) for spec in args.site]  # checked before the builds
    full = full_pyodide_dir()
    flavour = ["--pyodide-dir", str(full)] if full else ["--offline-test-pyodide"]
    builds = [("this build", tmp / "test" / "_output", [])]
    if not args.no_compare:
        builds.append(("source only (--no-bytecode)", tmp / "source" / "_output", ["--no-bytecode"]))
    for _, root, extra in builds:
        build_site(root, *flavour, *extra)
    return [(label, root) for label, root, _ in builds] + others, ("full" if full else "offline-test")


def cold_warm(args):
    """The --cold-warm measurement (see the module's doc)."""
    from playwright.sync_api import sync_playwright

    load0 = os.getloadavg()
    kinds = ("cold", "warm", "warm, HTTP cache only")
    with tempfile.TemporaryDirectory(prefix="bench-site-") as tmp:
        tmp = Path(tmp)
        sites, flavour = cold_warm_sites(args, tmp)
        results = {(label, k): [] for label, _ in sites for k in kinds}
        servers = [
            (label, CachingSiteServer(root, tmp / f"serve-{i}.log"), Served(root))
            for i, (label, root) in enumerate(sites)
        ]
        try:
            with sync_playwright() as pw:
                browser = launch_chromium(pw)
                try:
                    for i in range(args.runs):
                        for label, server, served in servers:  # interleaved: they share the load alike
                            ctx = browser.new_context(
                                viewport={"width": 1400, "height": 900}, service_workers="allow"
                            )
                            try:
                                for kind in kinds:
                                    r = start_visit(
                                        ctx, server, served, empty_course_cache=kind.endswith("only")
                                    )
                                    results[label, kind].append(r)
                                    steps = ", ".join(f"{k} {v:.1f}" for k, v in r["steps"].items())
                                    print(
                                        f"  run {i + 1} {label}, {kind}: "
                                        f"first result {r['first_result']:.1f} s, "
                                        f"kernel idle {r['seconds']:.1f} s ({steps}); "
                                        f"{r['served'][1] / 1e6:.1f} MB in {r['served'][0]} responses; "
                                        f"kernel files {r['from_cache']} from the course cache, "
                                        f"{r['from_network']} from the network  "
                                        f"(load {os.getloadavg()[0]:.1f})",
                                        flush=True,
                                    )
                            finally:
                                ctx.close()
                finally:
                    browser.close()
        finally:
            for _, server, _ in servers:
                server.stop()
    load1 = os.getloadavg()

    print()
    print(
        f"{flavour} Pyodide, served with Cache-Control: max-age=600 (GitHub Pages); {args.runs} runs, "
        f"each a new profile per site; medians"
    )
    for label, _ in sites:
        print(f"\n**{label}**\n")
        print("| | " + " | ".join(kinds) + " |")
        print("|---|" + "---|" * len(kinds))

        def row(name, fmt):
            print(f"| {name} | " + " | ".join(fmt(results[label, k]) for k in kinds) + " |")

        def median(rs, key):
            return statistics.median(r[key] for r in rs)

        row("page open -> first cell's result", lambda rs: f"{median(rs, 'first_result'):.1f} s")
        row("each run", lambda rs: ", ".join(f"{r['first_result']:.1f}" for r in rs))
        row("page open -> kernel idle", lambda rs: f"{median(rs, 'seconds'):.1f} s")
        for a in START_STEPS[:-1]:
            row(f"step '{a}'", lambda rs, a=a: f"{statistics.median(r['steps'].get(a, 0) for r in rs):.1f} s")
        row(
            "sent by the server",
            lambda rs: (
                f"{statistics.median(r['served'][1] for r in rs) / 1e6:.1f} MB in "
                f"{statistics.median(r['served'][0] for r in rs):.0f} responses"
            ),
        )
        row(
            "kernel files from the course cache / the network",
            lambda rs: f"{median(rs, 'from_cache'):.0f} / {median(rs, 'from_network'):.0f}",
        )
    print(f"\nload average (1 min) before / after: {load0[0]:.1f} / {load1[0]:.1f} (2 cores)")


def med(results, key, idx=None):
    vals = [r[key] if idx is None else r[key][idx] for r in results]
    return statistics.median(vals)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument(
        "--no-compare", action="store_true", help="skip the comparisons (no start-up step; plain JupyterLite)"
    )
    ap.add_argument("--no-deploy", action="store_true", help="skip the deployable (CDN) build's size")
    ap.add_argument(
        "--importtime",
        action="store_true",
        help="one more run per variant with PYTHONPROFILEIMPORTTIME: import IPython etc.",
    )
    ap.add_argument(
        "--cold-warm",
        action="store_true",
        help="only the start-up: first visit (cold) against a second one in the same profile "
        "(warm), time from page open to kernel idle, with GitHub Pages' max-age=600",
    )
    ap.add_argument(
        "--site",
        action="append",
        default=[],
        metavar="LABEL=DIR",
        help="with --cold-warm: also measure this built site (e.g. one built from another commit)",
    )
    args = ap.parse_args(argv)
    if args.cold_warm:
        return cold_warm(args)

    from playwright.sync_api import sync_playwright

    load0 = os.getloadavg()
    with tempfile.TemporaryDirectory(prefix="bench-site-") as tmp:
        tmp = Path(tmp)
        t = time.monotonic()
        deploy = tmp / "deploy" / "_output"
        if not args.no_deploy:
            build_site(deploy)
            build_s = time.monotonic() - t
            total, count, maps, parts = size_table(deploy)

        full = full_pyodide_dir()
        flavour = ["--pyodide-dir", str(full)] if full else ["--offline-test-pyodide"]
        test_site = tmp / "test" / "_output"
        build_site(test_site, *flavour)
        plain_site = tmp / "plain" / "_output"
        before_site = tmp / "before" / "_output"
        if not args.no_compare:
            build_site(before_site, *flavour, "--plain-kernel-start")
            build_site(plain_site, *flavour, "--no-preload")

        variants = [("preloaded", test_site, False)]
        if not args.no_compare:
            variants.append(("preloaded, no start-up step", before_site, False))
            variants.append(("plain JupyterLite", plain_site, True))
        print(
            f"{'full' if full else 'offline-test'} Pyodide; 'plain JupyterLite' = no preloading, "
            f"%pip install ipywidgets"
        )
        with sync_playwright() as pw:
            browser = launch_chromium(pw)
            try:
                results, imports = measure(browser, variants, args.runs, tmp, args.importtime)
            finally:
                browser.close()
        test_total, _, test_maps, _ = size_table(test_site)

    load1 = os.getloadavg()
    print()
    print("| measure | value |")
    print("|---|---|")
    if not args.no_deploy:
        print(
            f"| deployable build (`make site`, CDN Pyodide): size | {total / 1e6:.1f} MB in {count} files |"
        )
        print(f"| deployable build: source maps | {len(maps)} |")
        print(f"| deployable build: time | {build_s:.0f} s |")
        print(
            "| deployable build: largest parts | "
            + ", ".join(f"{n} {s / 1e6:.1f} MB" for s, n in parts[:5])
            + " |"
        )
    print(
        f"| test build (with local Pyodide core): size, source maps "
        f"| {test_total / 1e6:.1f} MB, {len(test_maps)} |"
    )
    print(f"| runs per variant (cold cache, new profile each, interleaved) | {args.runs} |")

    def rows(label, results):
        n, raw, gz = (med(results, "to_widget", i) for i in range(3))
        print(
            f"| {label}: first load to a working slider | {raw / 1e6:.1f} MB ({gz / 1e6:.1f} MB gzip) "
            f"in {n:.0f} responses |"
        )
        if "to_threejs" in results[0]:
            n3, raw3, gz3 = (med(results, "to_threejs", i) for i in range(3))
            print(
                f"| {label}: ... plus a jupyter-threejs view | {raw3 / 1e6:.1f} MB ({gz3 / 1e6:.1f} MB gzip) "
                f"in {n3:.0f} responses |"
            )
        print(f"| {label}: UI ready (median) | {med(results, 'ui_ready'):.1f} s |")
        print(
            f"| {label}: kernel ready, first result back (median, from page open) | "
            f"{med(results, 'kernel_ready'):.1f} s |"
        )
        print(
            f"| {label}: kernel ready from 'new notebook' click (median) | "
            f"{med(results, 'kernel_from_new_notebook'):.1f} s |"
        )
        print(f"| {label}: working slider (median, from page open) | {med(results, 'widget'):.1f} s |")
        print(
            f"| {label}: /api/drive requests from 'new notebook' to the first result (median) | "
            f"{med(results, 'drive_at_start'):.0f} |"
        )
        steps = [r["steps"] for r in results if r["steps"]]
        if steps:
            total = statistics.median(sum(st.values()) for st in steps)
            for key, what in STEP_LABELS.items():
                vals = [st[key] for st in steps if key in st]
                if vals:
                    v = statistics.median(vals)
                    print(
                        f"| {label}: kernel start step: {what} (median) "
                        f"| {v:.2f} s ({100 * v / total:.0f} %) |"
                    )
        if label in imports:
            top = sorted(imports[label]["imports"].items(), key=lambda kv: -kv[1])
            wanted = [
                kv
                for kv in top
                if kv[0] in ("IPython", "pyodide_kernel", "piplite", "micropip", "ipykernel", "comm", "jedi")
            ]
            print(
                f"| {label}: cumulative import time (one PYTHONPROFILEIMPORTTIME run, kernel "
                f"{imports[label]['kernel_from_new_notebook']:.1f} s) | "
                + ", ".join(f"{k} {v:.2f} s" for k, v in wanted)
                + " |"
            )

    for label, res in results.items():
        rows(label, res)
    print(f"| load average (1 min) before / after | {load0[0]:.1f} / {load1[0]:.1f} (2 cores) |")
    print(
        "\nNot measurable here: the numpy, rotlib-with-numpy and pythreejs kernel start (numpy's "
        "Pyodide wheel cannot be fetched) unless ROTLIB_PYODIDE_DIR points at a full Pyodide."
    )


if __name__ == "__main__":
    main()
