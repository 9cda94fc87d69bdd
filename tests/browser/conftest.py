"""The JupyterLab browser tests need Playwright; its instance and Chromium are in tests/conftest.py."""

import pytest

pytest.importorskip("playwright.sync_api", reason="playwright (python) is needed for the browser tests")
