"""Browser storage in Chromium: no usable storage, a failed save, two tabs on one notebook.

The session's site (fixtures ``site``, ``server``); each test has its own browser profile.

Storage made unusable with a real browser mechanism: the DevTools command
``Storage.overrideQuotaForOrigin`` gives the site's origin a quota of 1 byte, so Chromium's
quota manager refuses every IndexedDB write with a real ``QuotaExceededError``, exactly as when
the disk or the site's quota is full. Two observations shaped the tests: the override only takes
effect when it is set before the page first uses storage (set later in the page's life, writes
still succeed), and a Chromium private window is not a case of "no storage" (it has an in-memory
IndexedDB that works until the window closes), so a full quota is the real failure to test.
"""

import json

from lite_support import NOTEBOOK, Lite, add_cell, stored
from conftest import new_context

NB = "05-axis-angle.ipynb"


def open_notebook(lite, path=NB, kernel=False):
    lite.open_notebook(path, kernel=kernel)
    lite.page.wait_for_function("() => window.courseSite && window.courseSite.storage")
    lite.page.evaluate("() => window.courseSite.storage.ready")


def wait_saved(page):
    page.wait_for_function("() => !document.querySelector('.lm-TabBar-tab.jp-mod-dirty')", timeout=30000)


def stored_text(page, path=NB):
    record = stored(page, path)
    return json.dumps(record["content"]) if record else None


def notice(page, notice_id):
    return page.locator(f'[data-course-notice="{notice_id}"]')


def full_storage_page(browser, server):
    """A page whose origin has a 1-byte quota, set before it loads (see the module's docstring)."""
    ctx, _ = new_context(browser, server)
    page = ctx.new_page()
    ctx.new_cdp_session(page).send(
        "Storage.overrideQuotaForOrigin", {"origin": server.base.rstrip("/"), "quotaSize": 1}
    )
    return ctx, Lite(page, server.base)


def test_normal_storage_gives_no_warning(fresh):
    lite, _ = fresh
    open_notebook(lite)
    assert lite.page.evaluate("() => window.courseSite.storage.findings") == []
    assert lite.page.evaluate("() => window.courseSite.storage.driver") == "asyncStorage"
    assert notice(lite.page, "course-storage").count() == 0


def test_full_storage_is_said_at_start_and_notebooks_still_open(browser, server):
    ctx, lite = full_storage_page(browser, server)
    try:
        open_notebook(lite, kernel=True)
        page = lite.page
        warning = notice(page, "course-storage")
        warning.wait_for(timeout=30000)
        assert warning.get_attribute("data-course-storage") == "full"
        text = warning.inner_text()
        assert "saving fails" in text and "download" in text.lower() and "normal, not private, window" in text
        # JupyterLab's checkpoint on open fails too; without storage.js that is a
        # "File Load Error" and no kernel. The notebook opens, with its kernel.
        assert not page.locator(".jp-Dialog", has_text="File Load Error").count()
        page.wait_for_function(
            "(sel) => { const el = document.querySelector(sel + ' .jp-Notebook-ExecutionIndicator');"
            " return el && ['idle', 'busy', 'starting'].includes(el.getAttribute('data-status')); }",
            arg=NOTEBOOK,
            timeout=120000,
        )
    finally:
        ctx.close()


def test_a_browser_without_indexeddb_is_told_saving_is_limited_and_saves_to_local_storage(browser, server):
    """A page given no IndexedDB (as with Firefox's dom.indexedDB.enabled off, or older private
    windows): the API is removed before any page script runs. JupyterLite's localforage then
    falls back to localStorage without a word; storage.js says saving is limited (a warning,
    not "cannot be saved"), and a save lands in localStorage."""
    ctx, _ = new_context(browser, server)
    try:
        page = ctx.new_page()
        page.add_init_script(
            "Object.defineProperty(window, 'indexedDB', {value: undefined, configurable: true})"
        )
        lite = Lite(page, server.base)
        open_notebook(lite)
        warning = notice(page, "course-storage")
        warning.wait_for(timeout=30000)
        assert warning.get_attribute("data-course-storage") == "fallback"
        assert warning.get_attribute("data-level") == "warning"
        assert "Saving is limited in this browser" in warning.inner_text()
        assert page.evaluate("() => window.courseSite.storage.driver") == "localStorageWrapper"
        add_cell(page, "# saved without IndexedDB 31")
        page.keyboard.press("Control+s")
        wait_saved(page)
        assert "# saved without IndexedDB 31" in stored_text(page)
        in_local_storage = page.evaluate(
            "() => Object.keys(localStorage).filter("
            "k => localStorage.getItem(k).includes('# saved without IndexedDB 31'))"
        )
        assert in_local_storage, "the save is not in localStorage"
    finally:
        ctx.close()


def test_a_failed_save_says_what_to_do_and_the_download_keeps_the_edits(browser, server):
    ctx, lite = full_storage_page(browser, server)
    try:
        open_notebook(lite)
        page = lite.page
        add_cell(page, "# work that could not be saved 31")
        page.keyboard.press("Control+s")
        page.locator(".jp-Dialog", has_text="File Save Error").wait_for(timeout=30000)
        failed = notice(page, f"course-save-failed:{NB}")
        failed.wait_for(timeout=10000)
        text = failed.inner_text()
        assert f"{NB} was not saved" in text and "storage for this site is full" in text
        assert "download the notebook" in text
        page.locator(".jp-Dialog").get_by_role("button", name="Close").click()
        with page.expect_download() as download:
            failed.get_by_role("button", name="Download this notebook").click()
        assert download.value.suggested_filename == NB
        saved = json.loads(open(download.value.path(), encoding="utf-8").read())
        assert any("# work that could not be saved 31" in "".join(c["source"]) for c in saved["cells"])
        assert stored_text(page) is None  # nothing was stored: the download is the work
    finally:
        ctx.close()


def test_two_tabs_warn_early_and_jupyterlab_asks_before_overwriting(browser, server):
    """Two tabs (one profile, so one storage) on the same notebook. Our notices warn as soon as
    the second tab opens it and when the other tab saves; JupyterLab itself refuses to let the
    later save replace the other tab's silently ("File Changed"), and both of its answers do
    what they say."""
    ctx, _ = new_context(browser, server)
    try:
        a, b = Lite(ctx.new_page(), server.base), Lite(ctx.new_page(), server.base)
        for tab in (a, b):  # a tab in the background draws no frames, so its cells would not attach
            tab.page.bring_to_front()
            open_notebook(tab)
        for tab in (a, b):
            notice(tab.page, f"course-tab-open:{NB}").wait_for(timeout=15000)
        # B edits and saves; A hears of it
        add_cell(b.page, "# saved in tab B")
        b.page.keyboard.press("Control+s")
        wait_saved(b.page)
        notice(a.page, f"course-tab-saved:{NB}").wait_for(timeout=15000)
        assert "was just saved in another tab" in notice(a.page, f"course-tab-saved:{NB}").inner_text()
        # A edits and saves: JupyterLab asks, and Cancel keeps B's save
        add_cell(a.page, "# saved in tab A")
        a.page.keyboard.press("Control+s")
        dialog = a.page.locator(".jp-Dialog", has_text="File Changed")
        dialog.wait_for(timeout=15000)
        assert "has changed on disk" in dialog.inner_text()
        dialog.get_by_role("button", name="Cancel").click()
        assert "# saved in tab B" in stored_text(a.page) and "# saved in tab A" not in stored_text(a.page)
        # ... and Overwrite replaces it, on purpose
        a.page.keyboard.press("Control+s")
        dialog.wait_for(timeout=15000)
        dialog.get_by_role("button", name="Overwrite").click()
        wait_saved(a.page)
        assert "# saved in tab A" in stored_text(a.page) and "# saved in tab B" not in stored_text(a.page)
        notice(b.page, f"course-tab-saved:{NB}").wait_for(timeout=15000)
        # B loads A's version from its notice
        notice(b.page, f"course-tab-saved:{NB}").get_by_role(
            "button", name="Load the other tab’s version"
        ).click()
        b.page.wait_for_function("() => document.body.innerText.includes('# saved in tab A')", timeout=15000)
    finally:
        ctx.close()
