"""Shared helpers for the browser tests (Playwright + headless Chromium).

Used by tests/browser/ (JupyterLab with a real kernel) and tests/site/ (the
JupyterLite build). Everything here is real: a real Chromium, real pixels.

- ``launch_chromium(playwright, **kw)``: Debian's /usr/bin/chromium when
  present (Playwright cannot download its own browser here), otherwise
  Playwright's bundled one; headless, with WebGL rendered by SwiftShader.
- ``free_port(lo, hi)``: a TCP port on 127.0.0.1 that nobody listens on.
- ``wait_for_http(url, timeout)``: poll until a server answers.
- ``wait_until(probe, done, timeout, what)``: poll until a condition holds; a time-out says what
  it waited for and what it saw.
- ``PageErrors``: collects ``pageerror`` events and console errors.
- ``png_to_array(png_bytes)``: decode a PNG (as Playwright screenshots it)
  into a numpy (h, w, channels) uint8 array, with zlib only (no PIL).
- ``canvas_pixels(locator)`` / ``canvas_is_nonblank(page_or_locator)``:
  screenshot an element and check that it shows more than one flat colour.
  A screenshot reads the composited page, so WebGL canvases need no
  ``preserveDrawingBuffer``.
"""

import os
import shutil
import socket
import struct
import time
import urllib.request
import zlib

import numpy as np

CHROMIUM_PATH = "/usr/bin/chromium"

CHROMIUM_ARGS = [
    "--no-sandbox",
    # WebGL without a GPU: ANGLE on SwiftShader (software Vulkan/GL).
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--ignore-gpu-blocklist",
    # Keep the browser quiet and offline apart from what the test loads.
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-default-apps",
    "--disable-extensions",
    "--no-first-run",
    "--no-default-browser-check",
    "--disable-quic",
    "--disable-dev-shm-usage",
    "--mute-audio",
]


def chromium_executable():
    """Path of Debian's Chromium, or None to use Playwright's own browser."""
    env = os.environ.get("ROTLIB_CHROMIUM")
    if env:
        return env
    if os.path.exists(CHROMIUM_PATH):
        return CHROMIUM_PATH
    found = shutil.which("chromium")
    return found


def launch_chromium(playwright, headless=True, args=(), **kw):
    """Launch headless Chromium with WebGL (SwiftShader) enabled.

    ``playwright`` is the object from ``sync_playwright().start()`` (or the
    ``with`` block). Extra Chromium flags go in ``args``; other keyword
    arguments are passed to ``playwright.chromium.launch``.
    """
    exe = chromium_executable()
    options = dict(headless=headless, args=CHROMIUM_ARGS + list(args))
    if exe:
        options["executable_path"] = exe
    options.update(kw)
    return playwright.chromium.launch(**options)


def free_port(lo=8200, hi=8299):
    """First port in [lo, hi] that can be bound on 127.0.0.1."""
    for port in range(lo, hi + 1):
        with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
            try:
                s.bind(("127.0.0.1", port))
            except OSError:
                continue
            return port
    raise RuntimeError(f"no free port in {lo}..{hi}")


def wait_for_http(url, timeout=60.0, proc=None):
    """Poll ``url`` until it answers (any HTTP status), or raise TimeoutError.

    If ``proc`` (a subprocess.Popen) exits meanwhile, raise RuntimeError.
    """
    deadline = time.monotonic() + timeout
    last = None
    while time.monotonic() < deadline:
        if proc is not None and proc.poll() is not None:
            raise RuntimeError(f"server exited with code {proc.returncode} before answering {url}")
        try:
            with urllib.request.urlopen(url, timeout=5) as r:
                return r.status
        except urllib.error.HTTPError as e:
            return e.code
        except OSError as e:
            last = e
        time.sleep(0.25)
    raise TimeoutError(f"{url} did not answer within {timeout:.0f} s (last error: {last})")


def wait_until(probe, done=bool, timeout=30.0, what="the condition", interval=0.2):
    """Call ``probe()`` until ``done(value)`` holds and return that value. On time-out, raise an
    AssertionError that says what was waited for and the last value seen."""
    deadline = time.monotonic() + timeout
    while True:
        value = probe()
        if done(value):
            return value
        if time.monotonic() > deadline:
            raise AssertionError(f"waited {timeout:g} s for {what}; last saw {value!r}")
        time.sleep(interval)


class PageErrors:
    """Collect uncaught page errors and console errors of a Playwright page.

    >>> errors = PageErrors(page)
    >>> ...
    >>> assert not errors.page_errors, errors.report()
    """

    def __init__(self, page):
        self.page_errors = []
        self.console_errors = []
        self.console_warnings = []
        page.on("pageerror", lambda exc: self.page_errors.append(str(exc)))
        page.on("console", self._on_console)

    def _on_console(self, msg):
        if msg.type == "error":
            self.console_errors.append(msg.text)
        elif msg.type == "warning":
            self.console_warnings.append(msg.text)

    def matching(self, *needles):
        """Console errors/page errors containing any of ``needles``."""
        return [t for t in self.page_errors + self.console_errors if any(n in t for n in needles)]

    def report(self):
        return "page errors: %r\nconsole errors: %r" % (self.page_errors, self.console_errors)


def png_to_array(data):
    """Decode PNG bytes (8-bit RGB/RGBA/grey, non-interlaced) to (h, w, c) uint8."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("png_to_array: data is not a PNG (bad signature)")
    pos, idat, header = 8, [], None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
        pos += 12 + length
    width, height, depth, color, _, _, interlace = header
    channels = {0: 1, 2: 3, 4: 2, 6: 4}.get(color)
    if depth != 8 or channels is None or interlace:
        raise ValueError(f"png_to_array: unsupported PNG (depth {depth}, colour type {color}, interlace {interlace})")
    raw = zlib.decompress(b"".join(idat))
    stride = width * channels
    out = bytearray(height * stride)
    prev = bytearray(stride)
    c = channels
    for y in range(height):
        base = y * (stride + 1)
        f = raw[base]
        line = raw[base + 1:base + 1 + stride]
        if f == 0:
            cur = bytearray(line)
        elif f == 2:
            cur = bytearray((a + b) & 0xFF for a, b in zip(line, prev))
        elif f == 1:
            cur = bytearray(line)
            for x in range(c, stride):
                cur[x] = (cur[x] + cur[x - c]) & 0xFF
        elif f == 3:
            cur = bytearray(line)
            for x in range(stride):
                a = cur[x - c] if x >= c else 0
                cur[x] = (cur[x] + ((a + prev[x]) >> 1)) & 0xFF
        elif f == 4:
            cur = bytearray(line)
            for x in range(stride):
                if x >= c:
                    a, cc = cur[x - c], prev[x - c]
                else:
                    a = cc = 0
                b = prev[x]
                pa, pb, pc = abs(b - cc), abs(a - cc), abs(a + b - 2 * cc)
                p = a if (pa <= pb and pa <= pc) else (b if pb <= pc else cc)
                cur[x] = (cur[x] + p) & 0xFF
        else:
            raise ValueError(f"png_to_array: bad filter type {f} in row {y}")
        out[y * stride:(y + 1) * stride] = cur
        prev = cur
    out = np.frombuffer(bytes(out), dtype=np.uint8)
    return out.reshape(height, width, channels)


def element_pixels(locator):
    """Screenshot one element (e.g. a WebGL canvas) as an (h, w, c) uint8 array."""
    return png_to_array(locator.screenshot(type="png", animations="disabled"))


def image_is_nonblank(img, min_colors=3, min_std=2.0):
    """True if ``img`` shows a picture rather than one flat fill.

    Needs at least ``min_colors`` distinct colours and, in at least one colour
    channel, a standard deviation above ``min_std`` (0-255 scale).
    """
    rgb = img.reshape(-1, img.shape[-1])[:, :3] if img.ndim == 3 else img.reshape(-1, 1)
    colors = np.unique(rgb, axis=0).shape[0]
    return colors >= min_colors and float(rgb.astype(float).std(axis=0).max()) > min_std


def canvas_is_nonblank(locator, **kw):
    """Screenshot ``locator`` (a canvas element) and test it with image_is_nonblank."""
    return image_is_nonblank(element_pixels(locator), **kw)


def images_differ(a, b, min_changed=20, threshold=8):
    """True if at least ``min_changed`` pixels differ by more than ``threshold``."""
    if a.shape != b.shape:
        return True
    diff = np.abs(a[..., :3].astype(int) - b[..., :3].astype(int)).max(axis=-1)
    return int((diff > threshold).sum()) >= min_changed
