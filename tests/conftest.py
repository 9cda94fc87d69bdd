"""Session-wide test configuration: the hypothesis profile for CI, and the
fixtures shared by the browser suites (tests/browser and tests/site).

Playwright's sync API allows one running instance per process: two suites that
each started their own would collide ("using Playwright Sync API inside the
asyncio loop") when run in one pytest session, so the instance and the
Chromium it launches live here, once.
"""

import os
import sys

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


def pytest_collection_modifyitems(items):
    for item in items:
        if str(item.fspath).startswith(BROWSER_DIRS):
            item.add_marker(pytest.mark.browser)


@pytest.fixture(scope="session")
def playwright_instance():
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright (python) is needed for the browser tests")
    pw = sync_api.sync_playwright().start()
    yield pw
    pw.stop()


@pytest.fixture(scope="session")
def browser(playwright_instance):
    from browser_support import launch_chromium

    b = launch_chromium(playwright_instance)
    yield b
    b.close()
