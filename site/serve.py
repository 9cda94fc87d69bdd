#!/usr/bin/env python
"""Serve the built site (site/_output) on http://127.0.0.1:8000.

    .venv/bin/python site/serve.py [--port 8000] [--host 127.0.0.1] [--dir site/_output]

A plain static server, as GitHub Pages would be: no caching tricks, but the MIME types a
JupyterLite site needs (WebAssembly must be application/wasm for streaming compilation,
ES modules a JavaScript type, the service worker a JavaScript type). Ctrl-C stops it.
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

    def log_message(self, fmt, *args):
        if self.server.quiet:
            return
        super().log_message(fmt, *args)


class SiteServer(http.server.ThreadingHTTPServer):
    daemon_threads = True
    allow_reuse_address = True
    quiet = False


def make_server(directory, host="127.0.0.1", port=8000, quiet=False):
    """A SiteServer for ``directory`` (port 0 picks a free port); call serve_forever()."""
    directory = Path(directory).resolve()
    if not (directory / "index.html").is_file():
        raise FileNotFoundError(f"{directory} has no index.html: build the site first (make site)")
    handler = functools.partial(SiteHandler, directory=str(directory))
    server = SiteServer((host, port), handler)
    server.quiet = quiet
    return server


def main(argv=None):
    p = argparse.ArgumentParser(description="Serve the built JupyterLite site.")
    p.add_argument("--dir", default=DEFAULT_DIR, help="the build to serve (default: site/_output)")
    p.add_argument("--host", default="127.0.0.1")
    p.add_argument("--port", type=int, default=8000)
    p.add_argument("--quiet", action="store_true", help="do not log requests")
    args = p.parse_args(argv)
    try:
        server = make_server(args.dir, args.host, args.port, args.quiet)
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
