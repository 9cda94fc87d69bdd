"""Slider input -> re-rendered 3D canvas, measured on the real front end (issue 4: target < 50 ms median).

A rerunnable benchmark, not a test. It starts JupyterLab (this venv, CPython
kernel) on a free port in 8200-8299, opens a notebook in headless Chromium,
runs all cells, then repeatedly presses an arrow key on the first slider's
handle and measures, in the page, the time from the keydown event
(``event.timeStamp``) to the first WebGL draw call on any pythreejs canvas
after it (the draw calls are hooked on each canvas's context), and to the next
animation frame after that draw (the frame that shows the new picture). The
path is the whole round trip: slider model -> kernel -> Python callback ->
pythreejs trait update -> three.js render.

    .venv/bin/python tests/benchmarks/bench_slider_latency.py            # the viz sample notebook
    .venv/bin/python tests/benchmarks/bench_slider_latency.py --all      # + every notebook in notebooks/
    .venv/bin/python tests/benchmarks/bench_slider_latency.py 04-euler-angles-and-gimbal-lock.ipynb

Prints one line per notebook: median / min / max over the samples, in ms,
of keydown -> first draw; the median of keydown -> next frame; and of
keydown -> the slider's message leaving for the kernel, and of keydown -> the
last kernel message before the draw (the reply that carries the new
orientation); draw minus reply is the front end's own share (widget manager,
pythreejs, three.js).
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve()
sys.path.insert(0, str(HERE.parents[1] / "browser"))
sys.path.insert(0, str(HERE.parents[1]))

import nbformat  # noqa: E402
from playwright.sync_api import sync_playwright  # noqa: E402

from browser_support import launch_chromium  # noqa: E402
from lab_support import PANEL, REPO, LabNotebook, LabServer, sample_notebook  # noqa: E402

SAMPLE = "zz-viz-building-blocks.ipynb"

HOOK = """PANEL => {
  window.__draw = 0; window.__key = 0;
  let n = 0;
  for (const c of document.querySelectorAll(PANEL + ' .jupyter-threejs canvas')) {
    const gl = c.getContext('webgl2') || c.getContext('webgl');
    if (!gl || gl.__hooked) continue;
    for (const name of ['drawElements', 'drawArrays']) {
      const orig = gl[name].bind(gl);
      gl[name] = (...a) => {
        if (window.__key && !window.__draw) {
          window.__draw = performance.now();
          requestAnimationFrame(t => { window.__frame = t; });
        }
        return orig(...a);
      };
    }
    gl.__hooked = true; n++;
  }
  if (!window.__keyHooked) {
    document.addEventListener('keydown', e => {
      window.__key = e.timeStamp; window.__draw = 0; window.__frame = 0; window.__sent = 0; window.__recv = [];
    }, true);
    // When the slider's new value leaves for the kernel (the widget comm message).
    const send = WebSocket.prototype.send;
    WebSocket.prototype.send = function (data) {
      if (window.__key && !window.__sent) window.__sent = performance.now();
      return send.call(this, data);
    };
    window.__keyHooked = true;
  }
  window.__recv = window.__recv || [];
  return n;
}"""

# Before the page loads: timestamp every websocket message that arrives after a key press.
RECV_HOOK = """(() => {
  const desc = Object.getOwnPropertyDescriptor(WebSocket.prototype, 'onmessage');
  Object.defineProperty(WebSocket.prototype, 'onmessage', {
    set(fn) {
      desc.set.call(this, function (ev) {
        if (window.__key && window.__recv && !window.__draw) window.__recv.push(performance.now());
        return fn.call(this, ev);
      });
    },
    get() { return desc.get.call(this); },
  });
})();"""

WAIT_DRAW = "() => window.__key > 0 && window.__draw > window.__key && window.__frame > 0"


def measure(nb: LabNotebook, samples: int):
    page = nb.page
    hooked = page.evaluate(HOOK, PANEL)
    if not hooked:
        raise RuntimeError(f"{nb.name}: no WebGL canvas to hook")
    handle = nb.sliders()[0]
    handle.scroll_into_view_if_needed()
    handle.focus()
    draws, frames, sends, recvs = [], [], [], []
    key = "ArrowRight"
    for i in range(samples):
        before = handle.get_attribute("aria-valuenow")
        handle.press(key)
        if handle.get_attribute("aria-valuenow") == before:  # at the end of its range: turn round
            key = "ArrowLeft" if key == "ArrowRight" else "ArrowRight"
            handle.press(key)
        page.wait_for_function(WAIT_DRAW, timeout=10000)
        k, d, f, snt, rcv = page.evaluate(
            "() => [window.__key, window.__draw, window.__frame, window.__sent, window.__recv]")
        draws.append(d - k)
        frames.append(f - k)
        sends.append(snt - k if snt else float("nan"))
        recvs.append(rcv[-1] - k if rcv else float("nan"))
        time.sleep(0.25)  # let the kernel go idle: measure single steps, not a backlog
    return draws, frames, sends, recvs


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("notebooks", nargs="*", help="notebook file names in notebooks/ (default: the viz sample)")
    ap.add_argument("--all", action="store_true", help="also every notebook in notebooks/")
    ap.add_argument("--samples", type=int, default=15)
    args = ap.parse_args(argv)

    names = list(args.notebooks)
    if args.all:
        names += [p.name for p in sorted((REPO / "notebooks").glob("*.ipynb"))]
    if not names or args.all:
        names.insert(0, SAMPLE)

    tmp = Path(tempfile.mkdtemp(prefix="bench-slider-"))
    root = tmp / "notebooks"
    root.mkdir()
    for p in (REPO / "notebooks").glob("*.ipynb"):
        shutil.copy(p, root / p.name)
    nbformat.write(sample_notebook(), str(root / SAMPLE))
    server = LabServer(root)
    print(f"JupyterLab on {server.base}; {args.samples} slider steps per notebook")
    print(f"{'notebook':44s} {'draw median':>11s} {'min':>6s} {'max':>6s} {'frame median':>13s} "
          f"{'sent median':>10s} {'reply median':>10s}  (ms after keydown)")
    try:
        with sync_playwright() as pw:
            browser = launch_chromium(pw)
            for name in names:
                context = browser.new_context(viewport={"width": 1280, "height": 1000})
                context.add_init_script(RECV_HOOK)
                page = context.new_page()
                nb = LabNotebook(page, server, name)
                try:
                    nb.open()
                    nb.run_all()
                    nb.wait_views_rendered()
                    draws, frames, sends, recvs = measure(nb, args.samples)
                    print(f"{name:44s} {statistics.median(draws):11.1f} {min(draws):6.1f} {max(draws):6.1f} "
                          f"{statistics.median(frames):13.1f} {statistics.median(sends):10.1f} "
                          f"{statistics.median(recvs):10.1f}")
                except Exception as exc:
                    print(f"{name:44s} failed: {exc}")
                finally:
                    context.close()
                    server.shutdown_kernels()
            browser.close()
    finally:
        server.stop()
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
