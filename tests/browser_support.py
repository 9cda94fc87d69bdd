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
  into a numpy (h, w, channels) uint8 array.
- ``canvas_pixels(locator)`` / ``canvas_is_nonblank(page_or_locator)``:
  screenshot an element and check that it shows more than one flat colour.
  A screenshot reads the composited page, so WebGL canvases need no
  ``preserveDrawingBuffer``.
"""

import io
import os
import shutil
import socket
import time
import urllib.request

import numpy as np
from PIL import Image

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
    """Decode PNG bytes (as Playwright screenshots them) to an (h, w, c) uint8 array (Pillow's
    C decoder: the tests decode hundreds of screenshots)."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("png_to_array: data is not a PNG (bad signature)")
    with Image.open(io.BytesIO(data)) as img:
        img.load()
        return np.asarray(img)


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
