#!/usr/bin/env python
"""Build the course's JupyterLite site into site/_output (see site/coursesite/build.py).

Usage:

    .venv/bin/python site/build.py                      # deployable site, Pyodide from its CDN
    .venv/bin/python site/build.py --pyodide-tarball pyodide-314.0.6.tar.bz2   # self-hosted Pyodide
    .venv/bin/python site/build.py --pyodide-dir /srv/pyodide                 # self-hosted Pyodide
    .venv/bin/python site/build.py --offline-test-pyodide                     # core-only Pyodide for tests
    .venv/bin/python site/build.py --help
"""

import sys

from coursesite.build import main  # site/ is sys.path[0] when this file runs

if __name__ == "__main__":
    sys.exit(main())
