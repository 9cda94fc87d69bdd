"""Slider -> redraw in the JupyterLite site's own Pyodide kernel, hop by hop.

A rerunnable benchmark, not a test. It builds the site the tests serve (``--offline-test-pyodide``:
the Pyodide core without numpy, since numpy's Pyodide wheel cannot be fetched here), serves it,
opens a new notebook in headless Chromium and measures two round trips on one clock (epoch ms;
the worker's Python ``time.time()`` and the page's ``performance.timeOrigin + now()``):

- **echo**: an ipywidgets IntSlider observed in Python, which writes the value into an HTML
  widget; keydown -> the label's text changes in the page;
- **three**: the same slider driving a jupyter-threejs BoxGeometry's width from plain Python floats
  (raw widget models, since the pythreejs package needs numpy); keydown -> the next WebGL draw.

Hops, in ms after the keydown: ``recv`` the kernel dispatches the slider's message
(``Widget._handle_msg``), ``cb_end`` the observer returns, ``reply`` the kernel sends its first
message for the answer; then the page's ``seen`` (label changed) or ``draw``. Presses are spaced
(each waits for its answer and 250 ms): single-step latency, as bench_slider_latency.py's
default mode.

    .venv/bin/python benchmarks/bench_lite_latency.py [--samples 15] [--site-dir DIR]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve()
sys.path.insert(0, str(HERE.parents[1] / "tests"))
sys.path.insert(0, str(HERE.parents[1] / "tests" / "site"))

from playwright.sync_api import sync_playwright  # noqa: E402

from browser_support import launch_chromium  # noqa: E402
from lite_support import THREE_WITHOUT_NUMPY, Lite, SiteServer, build_site  # noqa: E402

HOOK = r"""import time, json, ipywidgets
HOPS, _cur = [], {}
_handle, _send = ipywidgets.Widget._handle_msg, ipywidgets.Widget._send
def _h(self, msg):
    data = msg["content"]["data"]
    rec = None
    if data.get("method") == "update" and "value" in data.get("state", {}):
        rec = _cur["r"] = {"recv": time.time() * 1000}
    try:
        return _handle(self, msg)
    finally:
        if rec is not None:
            rec["cb_end"] = time.time() * 1000
            HOPS.append(rec)
            _cur["r"] = None
def _s(self, msg, buffers=None):
    rec = _cur.get("r")
    if rec is not None and "reply" not in rec and self is not _cur.get("src"):
        rec["reply"] = time.time() * 1000
    return _send(self, msg, buffers)
ipywidgets.Widget._handle_msg, ipywidgets.Widget._send = _h, _s
print("hooked")"""

ECHO = """slider = ipywidgets.IntSlider(value=10, min=0, max=100, description="echo")
label = ipywidgets.HTML("10")
label.add_class("rl-echo")
slider.observe(lambda ch: setattr(label, "value", str(ch["new"])), names="value")
ipywidgets.HBox([slider, label])"""

THREE = (
    THREE_WITHOUT_NUMPY
    + """
s3 = ipywidgets.IntSlider(value=30, min=0, max=100, description="width")
s3.observe(lambda ch: setattr(box, "width", 0.3 + ch["new"] / 100), names="value")
ipywidgets.VBox([s3, preview])"""
)

PAGE_HOOK = """([kind, el]) => {
  window.__key = 0; window.__seen = 0;
  if (!window.__keyHooked) {
    document.addEventListener('keydown', e => {
      window.__key = performance.timeOrigin + e.timeStamp; window.__seen = 0;
    }, true);
    window.__keyHooked = true;
  }
  if (kind === 'echo') {
    const target = el.querySelector('.rl-echo');
    new MutationObserver(() => {
      if (window.__key && !window.__seen) window.__seen = performance.timeOrigin + performance.now();
    }).observe(target, {subtree: true, childList: true, characterData: true});
  } else {
    for (const c of el.querySelectorAll('canvas')) {
      const gl = c.getContext('webgl2') || c.getContext('webgl');
      if (!gl || gl.__hooked) continue;
      for (const name of ['drawElements', 'drawArrays']) {
        const orig = gl[name].bind(gl);
        gl[name] = (...a) => {
          if (window.__key && !window.__seen) window.__seen = performance.timeOrigin + performance.now();
          return orig(...a);
        };
      }
      gl.__hooked = true;
    }
  }
  return true;
}"""


def measure(lite, cell, kind, samples):
    page = lite.page
    page.evaluate(PAGE_HOOK, [kind, cell.element_handle()])  # the cell that shows the widgets
    handle = cell.locator(".noUi-handle").first
    handle.scroll_into_view_if_needed()
    handle.focus()
    keys, seen = [], []
    for i in range(samples):
        handle.press("ArrowRight" if (i // 20) % 2 == 0 else "ArrowLeft")
        page.wait_for_function("() => window.__key > 0 && window.__seen > window.__key", timeout=15000)
        k, s = page.evaluate("() => [window.__key, window.__seen]")
        keys.append(k)
        seen.append(s)
        time.sleep(0.25)
    return keys, seen


def hops_after(records, keys, seen):
    rows = []
    for k, s in zip(keys, seen):
        mine = [r for r in records if k - 1 <= r["recv"] <= s]
        row = {"seen": s - k}
        if mine:
            r = mine[0]
            row.update(recv=r["recv"] - k, cb_end=r["cb_end"] - k, reply=r.get("reply", float("nan")) - k)
        rows.append(row)
    return rows


def med(rows, key):
    vals = [r[key] for r in rows if key in r and r[key] == r[key]]
    return statistics.median(vals) if vals else float("nan")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=15)
    ap.add_argument(
        "--site-dir", type=Path, help="an already built site (default: build the offline-test site)"
    )
    args = ap.parse_args(argv)
    tmp = Path(tempfile.mkdtemp(prefix="bench-lite-"))
    root = args.site_dir
    if root is None:
        root = tmp / "_output"
        print("building the offline-test site ...", flush=True)
        build_site(root, "--offline-test-pyodide")
    server = SiteServer(root, tmp / "serve.log")
    try:
        with sync_playwright() as pw:
            browser = launch_chromium(pw)
            ctx = browser.new_context(viewport={"width": 1280, "height": 1000}, service_workers="allow")
            ctx.set_default_timeout(60000)
            lite = Lite(ctx.new_page(), server.base)
            lite.open("lab/index.html")
            lite.new_notebook()
            lite.run_cell("import sys; print(sys.platform)", timeout=180)
            lite.run_cell(HOOK)
            results = {}
            for kind, code in (("echo", ECHO), ("three", THREE)):
                cell = lite.run_cell(code)
                cell.locator(".noUi-handle").first.wait_for(timeout=30000)
                time.sleep(1.0)
                keys, seen = measure(lite, cell, kind, args.samples)
                out = lite.run_cell("print(json.dumps(HOPS)); HOPS.clear()")
                records = json.loads(lite.output_text(out))
                results[kind] = hops_after(records, keys, seen)
            browser.close()
    finally:
        server.stop()
    print(
        f"JupyterLite Pyodide kernel (no numpy), {args.samples} spaced presses; medians in ms after keydown"
    )
    print(
        f"{'round trip':34s} {'recv':>7s} {'cb_end':>7s} {'reply':>7s} "
        f"{'seen/draw':>10s} {'min':>6s} {'max':>6s}"
    )
    for kind, label in (
        ("echo", "ipywidgets echo (label text)"),
        ("three", "jupyter-threejs box (WebGL draw)"),
    ):
        rows = results[kind]
        s = [r["seen"] for r in rows]
        print(
            f"{label:34s} {med(rows, 'recv'):7.1f} {med(rows, 'cb_end'):7.1f} {med(rows, 'reply'):7.1f} "
            f"{statistics.median(s):10.1f} {min(s):6.1f} {max(s):6.1f}"
        )


if __name__ == "__main__":
    main()
