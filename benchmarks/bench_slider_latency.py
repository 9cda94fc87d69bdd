"""Slider input -> re-rendered 3D canvas, measured on the real front end (target: < 50 ms median).

A rerunnable benchmark, not a test. It starts JupyterLab (this venv, CPython
kernel) on a free port in 8200-8299, opens a notebook in headless Chromium,
runs all cells, then repeatedly presses an arrow key on the first slider's
handle and measures, in the page, the time from the keydown event
(``event.timeStamp``) to the first WebGL draw call on any pythreejs canvas
after it (the draw calls are hooked on each canvas's context), and to the next
animation frame after that draw (the frame that shows the new picture). The
path is the whole round trip: slider model -> kernel -> Python callback ->
pythreejs trait update -> three.js render.

    .venv/bin/python benchmarks/bench_slider_latency.py            # the viz sample notebook
    .venv/bin/python benchmarks/bench_slider_latency.py --all      # + every notebook in notebooks/
    .venv/bin/python benchmarks/bench_slider_latency.py 04-euler-angles-and-gimbal-lock.ipynb

Two cases, printed with every result (they explain why two measurements
disagreed):

- ``--mode spaced`` (default): one press, wait for its draw and for the kernel
  to go idle (250 ms), then the next. This is the latency of a single step.
- ``--mode burst``: presses every ``--burst-gap`` ms (default 30, a held arrow
  key or a drag), measured from the *last* keydown of a burst of 8 to the draw
  that shows the final value. ipywidgets keeps one message in flight per model
  and sends the latest value when the reply comes, so a burst measures the
  queue, not one round trip.

Every hop is timestamped on one clock (epoch ms; the kernel writes its side to a
file through an IPython startup script, see KERNEL_HOOK):

    key      keydown in the page
    sent     the slider's comm message leaves on the websocket
    recv     the kernel dispatches it (ipywidgets Widget._handle_msg)
    cb       the rotlib.viz link callback starts / ends
    reply    the kernel sends its first / last jupyter-threejs message
    got      the page receives the first widget update (comm_msg, method update)
    got_last the page receives the last websocket message before the draw
    draw     the first WebGL draw call after the key

and the median of each hop is printed per notebook.
"""

from __future__ import annotations

import argparse
import json
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve()
sys.path.insert(0, str(HERE.parents[1] / "tests" / "browser"))
sys.path.insert(0, str(HERE.parents[1] / "tests"))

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
      window.__key = e.timeStamp; window.__draw = 0; window.__frame = 0;
      window.__sent = 0; window.__recv = [];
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
  // JupyterLab's kernel websocket protocol v1: uint64 count, uint64 offsets, then channel,
  // header, parent_header, metadata, content (JSON) and buffers. Keep the time and type of each.
  const parse = (data) => {
    try {
      if (!(data instanceof ArrayBuffer)) {
        const m = JSON.parse(data);
        return [m.header.msg_type, (m.content.data || {}).method];
      }
      const view = new DataView(data);
      const n = Number(view.getBigUint64(0, true));
      const off = i => Number(view.getBigUint64(8 * (i + 1), true));
      const dec = new TextDecoder();
      const part = i => dec.decode(
        new Uint8Array(data, off(i), (i + 1 < n ? off(i + 1) : data.byteLength) - off(i)));
      const header = JSON.parse(part(1));
      let method = undefined;
      if (header.msg_type === 'comm_msg') method = (JSON.parse(part(4)).data || {}).method;
      return [header.msg_type, method];
    } catch (e) { return ['?', undefined]; }
  };
  const desc = Object.getOwnPropertyDescriptor(WebSocket.prototype, 'onmessage');
  Object.defineProperty(WebSocket.prototype, 'onmessage', {
    set(fn) {
      desc.set.call(this, function (ev) {
        if (window.__key && window.__recv && !window.__draw) {
          const [type, method] = parse(ev.data);
          window.__recv.push([performance.now(), type, method]);
        }
        return fn.call(this, ev);
      });
    },
    get() { return desc.get.call(this); },
  });
})();"""

WAIT_DRAW = "() => window.__key > 0 && window.__draw > window.__key && window.__frame > 0"

# IPython startup script for the kernel: timestamps of the kernel's hops, one JSON line per
# slider message, appended to $ROTLIB_HOPS_FILE.
KERNEL_HOOK = r"""
import json as _json, os as _os, time as _time
def _rotlib_hops():
    import ipywidgets
    from rotlib.viz import widgets as _vw
    W, path, cur = ipywidgets.Widget, _os.environ["ROTLIB_HOPS_FILE"], {}
    handle, send, call = W._handle_msg, W._send, _vw.Link.__call__
    def _handle(self, msg):
        data = msg["content"]["data"]
        rec = None
        if data.get("method") == "update" and "value" in data.get("state", {}):
            rec = cur["rec"] = {"recv": _time.time() * 1000, "value": data["state"]["value"]}
        try:
            return handle(self, msg)
        finally:
            if rec is not None:
                rec["done"] = _time.time() * 1000
                cur["rec"] = None
                with open(path, "a") as f:
                    f.write(_json.dumps(rec) + "\n")
    def _send(self, msg, buffers=None):
        rec = cur.get("rec")
        if rec is not None and self._model_module == "jupyter-threejs":
            now = _time.time() * 1000
            rec.setdefault("reply_first", now)
            rec["reply_last"] = now
            rec["n_threejs"] = rec.get("n_threejs", 0) + 1
        return send(self, msg, buffers)
    def _call(self, change=None):
        rec = cur.get("rec")
        if rec is not None:
            rec.setdefault("cb_start", _time.time() * 1000)
        try:
            return call(self, change)
        finally:
            if rec is not None:
                rec["cb_end"] = _time.time() * 1000
    W._handle_msg, W._send, _vw.Link.__call__ = _handle, _send, _call
_rotlib_hops()
"""

EPOCH = "() => performance.timeOrigin"


def _kernel_hops(path: Path, since: int):
    lines = path.read_text().splitlines() if path.exists() else []
    return [json.loads(x) for x in lines[since:]], len(lines)


def measure(nb: LabNotebook, samples: int, hops_file: Path, mode: str = "spaced", burst_gap: float = 30.0):
    """Per sample: the hops in ms after the (last) keydown, as a dict."""
    page = nb.page
    hooked = page.evaluate(HOOK, PANEL)
    if not hooked:
        raise RuntimeError(f"{nb.name}: no WebGL canvas to hook")
    origin = page.evaluate(EPOCH)
    handle = nb.sliders()[0]
    handle.scroll_into_view_if_needed()
    handle.focus()
    out = []
    key = "ArrowRight"
    _, seen = _kernel_hops(hops_file, 0)
    for i in range(samples):
        presses = 8 if mode == "burst" else 1
        for _ in range(presses):
            before = handle.get_attribute("aria-valuenow")
            handle.press(key)
            if handle.get_attribute("aria-valuenow") == before:  # at the end of its range: turn round
                key = "ArrowLeft" if key == "ArrowRight" else "ArrowRight"
                handle.press(key)
            if presses > 1:
                time.sleep(burst_gap / 1000)
        page.wait_for_function(WAIT_DRAW, timeout=10000)
        k, d, f, snt, rcv = page.evaluate(
            "() => [window.__key, window.__draw, window.__frame, window.__sent, window.__recv]"
        )
        time.sleep(0.25)  # let the kernel go idle before the next sample
        kernel, seen = _kernel_hops(hops_file, seen)
        key_abs = origin + k
        updates = [t for t, typ, method in rcv if typ == "comm_msg" and method == "update"]
        row = {
            "draw": d - k,
            "frame": f - k,
            "sent": (snt - k) if snt else float("nan"),
            "got": (updates[0] - k) if updates else float("nan"),
            "got_last": (rcv[-1][0] - k) if rcv else float("nan"),
            "queued": len(kernel),
        }
        # the kernel record that answered this sample: the last one that started after the keydown
        after = [r for r in kernel if r["recv"] >= key_abs - 1]
        if after:
            r = after[-1]
            row.update(
                recv=r["recv"] - key_abs,
                cb_start=r.get("cb_start", float("nan")) - key_abs,
                cb_end=r.get("cb_end", float("nan")) - key_abs,
                reply_first=r.get("reply_first", float("nan")) - key_abs,
                reply_last=r.get("reply_last", float("nan")) - key_abs,
                n_threejs=r.get("n_threejs", 0),
            )
        out.append(row)
    return out


HOPS = ("sent", "recv", "cb_start", "cb_end", "reply_first", "reply_last", "got", "got_last", "draw")


def _median(rows, k):
    vals = [r[k] for r in rows if k in r and r[k] == r[k]]
    return statistics.median(vals) if vals else float("nan")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "notebooks", nargs="*", help="notebook file names in notebooks/ (default: the viz sample)"
    )
    ap.add_argument("--all", action="store_true", help="also every notebook in notebooks/")
    ap.add_argument("--samples", type=int, default=15)
    ap.add_argument(
        "--mode",
        choices=("spaced", "burst"),
        default="spaced",
        help="spaced: one press at a time, the kernel idle in between (a single step); "
        "burst: 8 presses --burst-gap ms apart, measured from the last one (a drag)",
    )
    ap.add_argument("--burst-gap", type=float, default=30.0, help="ms between presses in burst mode")
    ap.add_argument(
        "--stock-server",
        action="store_true",
        help="leave Nagle's algorithm on in jupyter_server's kernel websocket (its default); "
        "without this flag the server runs with TCP_NODELAY (lab_support.NODELAY_CONFIG)",
    )
    args = ap.parse_args(argv)

    names = list(args.notebooks)
    if args.all:
        names += [p.name for p in sorted((REPO / "notebooks").glob("*.ipynb"))]
    if not names or args.all:
        names.insert(0, SAMPLE)

    tmp = Path(tempfile.mkdtemp(prefix="bench-slider-"))
    root = tmp / "notebooks"
    shutil.copytree(REPO / "notebooks", root)  # with notebooks/data/
    nbformat.write(sample_notebook(), str(root / SAMPLE))
    ipython = tmp / "ipython"
    (ipython / "profile_default" / "startup").mkdir(parents=True)
    (ipython / "profile_default" / "startup" / "00-rotlib-hops.py").write_text(KERNEL_HOOK)
    hops_file = tmp / "hops.jsonl"
    server = LabServer(
        root,
        extra_env={"IPYTHONDIR": str(ipython), "ROTLIB_HOPS_FILE": str(hops_file)},
        nodelay=not args.stock_server,
    )
    case = (
        "spaced presses: one at a time, kernel idle in between"
        if args.mode == "spaced"
        else f"bursts: 8 presses {args.burst_gap:g} ms apart, from the last keydown"
    )
    tcp = "stock jupyter_server (Nagle on)" if args.stock_server else "TCP_NODELAY on the kernel websocket"
    print(f"JupyterLab (CPython kernel) on {server.base}, {tcp}; {args.samples} samples per notebook; {case}")
    print(
        f"{'notebook':40s} {'draw':>6s} {'min':>6s} {'max':>6s} | "
        + " ".join(f"{h:>8s}" for h in HOPS[:-1])
        + f" {'3js msgs':>8s}  (medians, ms after keydown)"
    )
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
                    rows = measure(nb, args.samples, hops_file, args.mode, args.burst_gap)
                    draws = [r["draw"] for r in rows]
                    print(
                        f"{name:40s} {statistics.median(draws):6.1f} {min(draws):6.1f} {max(draws):6.1f} | "
                        + " ".join(f"{_median(rows, h):8.1f}" for h in HOPS[:-1])
                        + f" {_median(rows, 'n_threejs'):8.0f}"
                    )
                except Exception as exc:
                    print(f"{name:40s} failed: {exc}")
                finally:
                    context.close()
                    server.shutdown_kernels()
            browser.close()
    finally:
        server.stop()
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
