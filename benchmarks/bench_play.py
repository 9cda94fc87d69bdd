"""Play, per notebook: messages Python sends to three.js while playing, and frames the browser draws.

A rerunnable benchmark, not a test. JupyterLab with a CPython kernel on a free port,
headless Chromium. For each notebook: run all cells, press the first Play button, wait for the
recording, then for ``--seconds`` count

- on the kernel side, comm messages sent to jupyter-threejs models (an IPython startup script
  wraps ``ipywidgets.Widget._send``; goal 0 while playing), from 1 s after the clip's "play"
  message (the recording before it is silent, then sends each changed widget once), and
- in the page, animation frames in which at least one WebGL draw call happened (the draw calls
  of every pythreejs canvas are hooked).

Each notebook is measured twice in the same run: the browser-played clip (rotlib.viz's
PlayControl, the default) and the old Python-driven frames (``PlayControl.in_browser = False``:
an ipywidgets Play jslinked to the slider, the callback run per frame).

    .venv/bin/python benchmarks/bench_play.py                 # every notebook with a Play
    .venv/bin/python benchmarks/bench_play.py 07-quaternion-interpolation.ipynb --seconds 5
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve()
sys.path.insert(0, str(HERE.parents[1] / "tests" / "browser"))
sys.path.insert(0, str(HERE.parents[1] / "tests"))

from playwright.sync_api import sync_playwright  # noqa: E402

from browser_support import launch_chromium  # noqa: E402
from lab_support import PANEL, REPO, LabNotebook, LabServer  # noqa: E402

KERNEL_HOOK = r"""
import json as _json, os as _os
def _rotlib_play_hook():
    import ipywidgets
    from rotlib.viz import widgets as _vw
    _vw.PlayControl.in_browser = _os.environ.get("ROTLIB_PLAY_MODE", "browser") == "browser"
    W, path, send = ipywidgets.Widget, _os.environ["ROTLIB_PLAY_FILE"], ipywidgets.Widget._send
    def _send(self, msg, buffers=None):
        if self._model_module == "jupyter-threejs":
            keys = ",".join(sorted(msg.get("state", {}))) or msg.get("content", {}).get("type", "")
            if msg.get("method") == "custom":
                keys = msg.get("content", {}).get("type", "")
            with open(path, "a") as f:
                f.write(f"{self._model_name} {msg.get('method')} {keys}\n")
        return send(self, msg, buffers)
    W._send = _send
_rotlib_play_hook()
"""

FRAME_HOOK = """PANEL => {
  window.__frames = 0; let drew = false;
  for (const c of document.querySelectorAll(PANEL + ' .jupyter-threejs canvas')) {
    const gl = c.getContext('webgl2') || c.getContext('webgl');
    if (!gl || gl.__playHooked) continue;
    for (const name of ['drawElements', 'drawArrays']) {
      const orig = gl[name].bind(gl);
      gl[name] = (...a) => { drew = true; return orig(...a); };
    }
    gl.__playHooked = true;
  }
  const tick = () => { if (drew) { window.__frames++; drew = false; } requestAnimationFrame(tick); };
  if (!window.__ticking) { window.__ticking = true; requestAnimationFrame(tick); }
  return true;
}"""


def _count(path: Path) -> int:
    return len(path.read_text().splitlines()) if path.exists() else 0


def notebooks_with_play():
    out = []
    for p in sorted((REPO / "notebooks").glob("*.ipynb")):
        if "play_control(" in p.read_text():
            out.append(p.name)
    return out


def measure(server, browser, name, counter: Path, seconds: float, settle: bool = True):
    context = browser.new_context(viewport={"width": 1280, "height": 1000})
    page = context.new_page()
    nb = LabNotebook(page, server, name)
    try:
        nb.open()
        nb.run_all()
        nb.wait_views_rendered()
        # PlayControl's button (a ToggleButtons' options have the same class, but not this title)
        buttons = page.locator(f"{PANEL} .jp-OutputArea-output button[title='play (in the browser)']")
        if not buttons.count():
            return None
        buttons.first.scroll_into_view_if_needed()
        page.evaluate(FRAME_HOOK, PANEL)
        buttons.first.click()
        # The recording is silent (every widget's sync is held), then flushes each changed widget
        # once and starts the clip with a custom "play" message: count from 1 s after that message.
        # (Python-driven frames start at once: give them 2 s.)
        deadline = time.monotonic() + (120 if settle else 2)
        while time.monotonic() < deadline:
            if settle and counter.exists() and "AnimationActionModel custom play" in counter.read_text():
                time.sleep(1.0)
                break
            time.sleep(0.25)
        sent0, frames0 = _count(counter), page.evaluate("() => window.__frames")
        time.sleep(seconds)
        sent1, frames1 = _count(counter), page.evaluate("() => window.__frames")
        buttons.first.click()
        lines = counter.read_text().splitlines()[sent0:sent1] if counter.exists() else []
        top = {}
        for line in lines:
            top[line] = top.get(line, 0) + 1
        if top:
            print(
                f"  {name}: sent while playing: "
                + "; ".join(f"{k} x{v}" for k, v in sorted(top.items(), key=lambda kv: -kv[1])[:4])
            )
        return (sent1 - sent0) / seconds, (frames1 - frames0) / seconds
    finally:
        context.close()
        server.shutdown_kernels()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("notebooks", nargs="*", help="notebook file names (default: every notebook with a Play)")
    ap.add_argument("--seconds", type=float, default=4.0, help="how long to count while playing")
    args = ap.parse_args(argv)
    names = args.notebooks or notebooks_with_play()
    tmp = Path(tempfile.mkdtemp(prefix="bench-play-"))
    root = tmp / "notebooks"
    shutil.copytree(REPO / "notebooks", root)
    results = {}
    try:
        with sync_playwright() as pw:
            browser = launch_chromium(pw)
            for mode in ("browser", "python"):
                ipython = tmp / f"ipython-{mode}"
                (ipython / "profile_default" / "startup").mkdir(parents=True)
                (ipython / "profile_default" / "startup" / "00-rotlib-play.py").write_text(KERNEL_HOOK)
                counter = tmp / f"sent-{mode}.txt"
                server = LabServer(
                    root,
                    extra_env={
                        "IPYTHONDIR": str(ipython),
                        "ROTLIB_PLAY_FILE": str(counter),
                        "ROTLIB_PLAY_MODE": mode,
                    },
                )
                try:
                    for name in names:
                        try:
                            results[(name, mode)] = measure(
                                server, browser, name, counter, args.seconds, settle=mode == "browser"
                            )
                        except Exception as exc:
                            print(f"{name} ({mode}) failed: {exc}")
                finally:
                    server.stop()
            browser.close()
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"While playing ({args.seconds:g} s per notebook, JupyterLab + CPython kernel, headless Chromium):")
    print(
        f"{'notebook':40s} {'3js msgs/s':>11s} {'frames/s':>9s} | "
        f"{'python-driven: msgs/s':>22s} {'frames/s':>9s}"
    )
    for name in names:
        b, p = results.get((name, "browser")), results.get((name, "python"))
        fmt = lambda r: ("-", "-") if r is None else (f"{r[0]:.1f}", f"{r[1]:.1f}")  # noqa: E731
        print(f"{name:40s} {fmt(b)[0]:>11s} {fmt(b)[1]:>9s} | {fmt(p)[0]:>22s} {fmt(p)[1]:>9s}")
    print(json.dumps({f"{n}|{m}": r for (n, m), r in results.items()}))


if __name__ == "__main__":
    main()
