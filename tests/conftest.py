"""Session-wide test configuration: the hypothesis profile for CI, and the
fixtures shared by the browser suites (tests/browser and tests/site).

Playwright's sync API allows one running instance per process: two suites that
each started their own would collide ("using Playwright Sync API inside the
asyncio loop") when run in one pytest session, so the instance and the
Chromium it launches live here, once.

Two reports for whoever reads a run:

- the time of each tier (unit, notebooks, JupyterLab browser, site) at the end;
- a failed browser test's evidence: a screenshot of every page still open and the console
  of every browser context the test made, in tests/artifacts/failures/<test>/ (the folder is
  printed at the end of the run).
"""

import os
import re
import shutil
import sys
import time
from pathlib import Path

import pytest
from hypothesis import settings

# CI runs on a loaded 2-core machine and must be reproducible: derandomized
# examples and no per-example deadline. Locally hypothesis keeps exploring.
settings.register_profile("ci", derandomize=True, deadline=None, print_blob=True)
if os.environ.get("CI"):
    settings.load_profile("ci")

TESTS = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, TESTS)

BROWSER_DIRS = tuple(os.path.join(TESTS, d) + os.sep for d in ("browser", "site"))
FAILURES = Path(TESTS) / "artifacts" / "failures"


@pytest.hookimpl(tryfirst=True)  # before xdist reads the groups into the node ids
def pytest_collection_modifyitems(items):
    for item in items:
        path = str(item.fspath)
        if path.startswith(BROWSER_DIRS):
            item.add_marker(pytest.mark.browser)
            # make test runs two workers (pytest-xdist, --dist loadgroup): each browser tier stays
            # whole on one of them, so the site is built once and one JupyterLab server serves
            # every notebook, while the other worker runs the other tier, then the rest
            item.add_marker(pytest.mark.xdist_group("site" if path.startswith(BROWSER_DIRS[1]) else "lab"))


# --------------------------------------------------------------------------- time per tier

#: The tiers, in the order the README names them, and how a test's node id tells its tier.
TIERS = ("unit", "notebooks", "JupyterLab browser", "site")


def tier_of(nodeid, keywords=()):
    path = nodeid.split("::", 1)[0]
    if path.startswith("tests/site/"):
        return "site"
    if path.startswith("tests/browser/"):
        return "JupyterLab browser"
    if path.endswith(".ipynb") or "notebooks" in keywords:
        return "notebooks"
    return "unit"


class TierClock:
    """Adds up the setup, call and teardown time of every test per tier. A plugin object rather
    than conftest hooks: a conftest's hooks do not see the items of notebooks/ (nbmake's)."""

    def __init__(self):
        self.seconds = dict.fromkeys(TIERS, 0.0)
        self.tests = dict.fromkeys(TIERS, 0)
        self.started = time.monotonic()

    def pytest_runtest_logreport(self, report):
        tier = tier_of(report.nodeid, report.keywords)
        self.seconds[tier] += report.duration
        if report.when == "call" or (report.when == "setup" and report.skipped):
            self.tests[tier] += 1

    def pytest_terminal_summary(self, terminalreporter):
        if not any(self.tests.values()):
            return
        wall = time.monotonic() - self.started
        terminalreporter.section("time per tier")
        for tier in TIERS:
            if self.tests[tier]:
                terminalreporter.write_line(
                    f"{tier:>20}: {self.seconds[tier]:7.1f} s  ({self.tests[tier]} tests)"
                )
        terminalreporter.write_line(f"{'whole run':>20}: {wall:7.1f} s")
        if FAILURES.exists() and any(FAILURES.iterdir()):
            terminalreporter.write_line(
                f"evidence of failed browser tests (screenshots, console): {FAILURES}"
            )


def pytest_configure(config):
    config.pluginmanager.register(TierClock(), "rotlib-tier-clock")
    if not hasattr(config, "workerinput"):
        shutil.rmtree(FAILURES, ignore_errors=True)  # this run's evidence only


# --------------------------------------------------------------------------- the browser


@pytest.fixture(scope="session")
def playwright_instance():
    sync_api = pytest.importorskip(
        "playwright.sync_api", reason="playwright (python) is needed for the browser tests"
    )
    pw = sync_api.sync_playwright().start()
    yield pw
    pw.stop()


class RecordingBrowser:
    """The session's Chromium, recording what each browser context of the running test logs
    (console messages and uncaught errors), so that a failure can show it. Everything else is
    the Playwright Browser itself."""

    def __init__(self, browser):
        self._browser = browser
        self._contexts = 0
        self.log = []  # (context number, text) of the running test

    def __getattr__(self, name):
        return getattr(self._browser, name)

    def new_context(self, **kw):
        ctx = self._browser.new_context(**kw)
        self._contexts += 1
        n = self._contexts
        self.log.append((n, f"(context {n} opened)"))
        ctx.on("console", lambda m: self.log.append((n, f"{m.type}: {m.text}")))
        ctx.on("weberror", lambda e: self.log.append((n, f"uncaught: {e.error}")))
        return ctx

    def new_page(self, **kw):
        return self.new_context(**kw).new_page()


@pytest.fixture(scope="session")
def browser(playwright_instance):
    from browser_support import launch_chromium

    b = RecordingBrowser(launch_chromium(playwright_instance))
    yield b
    b.close()


@pytest.fixture(autouse=True)
def _browser_log_per_test(request):
    """Each test starts with an empty browser log (contexts of module fixtures log into the
    test that runs while they do)."""
    if "browser" in request.fixturenames:
        request.getfixturevalue("browser").log.clear()
    yield


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    if report.when not in ("setup", "call") or not report.failed or "browser" not in item.fixturenames:
        return
    b = item.funcargs.get("browser")
    if not isinstance(b, RecordingBrowser):
        return
    folder = FAILURES / re.sub(r"[^\w.-]+", "_", item.nodeid)[-150:]
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "console.txt").write_text("\n".join(f"[{n}] {t}" for n, t in b.log) + "\n", encoding="utf-8")
    shots = 0
    for c, ctx in enumerate(b.contexts, 1):
        for p, page in enumerate(ctx.pages, 1):
            try:
                page.screenshot(path=str(folder / f"context{c}-page{p}.png"), timeout=15000)
                shots += 1
            except Exception as exc:  # evidence is best effort: the failure itself is the report
                (folder / f"context{c}-page{p}.txt").write_text(f"no screenshot: {exc}\n")
    report.sections.append(("evidence", f"{shots} screenshot(s) and the console in {folder}"))
