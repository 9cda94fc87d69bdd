#!/usr/bin/env python
"""Serve the built site (site/_output) on http://127.0.0.1:8000.

    .venv/bin/python site/serve.py [--port 8000] [--host 127.0.0.1] [--dir site/_output] [--max-age 600]

A plain static server: no caching tricks, but the MIME types a JupyterLite site needs
(WebAssembly must be application/wasm for streaming compilation, ES modules a JavaScript type,
the service worker a JavaScript type). Ctrl-C stops it.

Caching: like any static host it sends Last-Modified and answers If-Modified-Since with 304.
``--max-age N`` adds ``Cache-Control: max-age=N`` to every response, as GitHub Pages does
(max-age=600): a stand-in for the deployed site's HTTP caching, which the benchmark's cold/warm
start uses (benchmarks/bench_site.py --cold-warm). It is off by default because the tests
replace files under a running server and expect the next load to see them at once (a browser
may reuse a response for max-age seconds without asking). The site does not depend on either:
the kernel's files are kept by the course's own cache (site/course/worker/kernel-files.js).
"""

import argparse
import functools
import http.server
import sys
from pathlib import Path

DEFAULT_DIR = Path(__file__).resolve().parent / "_output"

MIME_TYPES = {
    ".wasm": "application/wasm",
    ".mjs": "text/javascript",
    ".js": "text/javascript",
    ".json": "application/json",
    ".ipynb": "application/json",
    ".webmanifest": "application/manifest+json",
    ".whl": "application/octet-stream",
    ".zip": "application/zip",
    ".svg": "image/svg+xml",
    ".css": "text/css",
    ".html": "text/html",
    ".woff2": "font/woff2",
    ".woff": "font/woff",
    ".ttf": "font/ttf",
}


class SiteHandler(http.server.SimpleHTTPRequestHandler):
    extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map, **MIME_TYPES}

    def end_headers(self):
        if self.server.max_age is not None:
            self.send_header("Cache-Control", f"max-age={self.server.max_age}")
        super().end_headers()

    def log_message(self, fmt, *args):
        if self.server.quiet:
            return
        super().log_message(fmt, *args)


class SiteServer(http.server.ThreadingHTTPServer):
    daemon_threads = True
    allow_reuse_address = True
    quiet = False
    max_age = None  # seconds for Cache-Control: max-age, or None: no such header


def make_server(directory, host="127.0.0.1", port=8000, quiet=False, max_age=None):
    """A SiteServer for ``directory`` (port 0 picks a free port); call serve_forever()."""
    directory = Path(directory).resolve()
    if not (directory / "index.html").is_file():
        raise FileNotFoundError(f"{directory} has no index.html: build the site first (make site)")
    handler = functools.partial(SiteHandler, directory=str(directory))
    server = SiteServer((host, port), handler)
    server.quiet = quiet
    server.max_age = max_age
    return server


def main(argv=None):
    p = argparse.ArgumentParser(description="Serve the built JupyterLite site.")
    p.add_argument("--dir", default=DEFAULT_DIR, help="the build to serve (default: site/_output)")
    p.add_argument("--host", default="127.0.0.1")
    p.add_argument("--port", type=int, default=8000)
    p.add_argument("--quiet", action="store_true", help="do not log requests")
    p.add_argument(
        "--max-age",
        type=int,
        default=None,
        metavar="SECONDS",
        help="send Cache-Control: max-age=SECONDS, as GitHub Pages does (600); default: none",
    )
    args = p.parse_args(argv)
    try:
        server = make_server(args.dir, args.host, args.port, args.quiet, args.max_age)
    except (FileNotFoundError, OSError) as e:
        print(f"serve.py: {e}", file=sys.stderr)
        return 1
    host, port = server.server_address[:2]
    print(f"Serving {Path(args.dir).resolve()} at http://{host}:{port}/  (Ctrl-C to stop)", flush=True)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        server.server_close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
