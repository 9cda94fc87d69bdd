#!/usr/bin/env python
"""Check a CDN build's Pyodide lock against the lock the CDN itself serves.

    python site/check_cdn_lock.py [site/_output]

The build takes Pyodide's lock file from the npm package ``pyodide`` (npm is reachable where
the CDN may not be) and points its entries at the CDN. Pyodide checks every wheel's sha256
against the lock, so this script, run where the CDN is reachable (the Pages workflow), makes
sure the two locks agree on every file the site loads from the CDN. Exit code 1 if not.
"""

import json
import sys
import urllib.request
from pathlib import Path


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    out = Path(argv[0] if argv else Path(__file__).resolve().parent / "_output")
    summary = json.loads((out / "site-build.json").read_text())
    base = summary["pyodide"]
    if not base.startswith("http"):
        print(f"{out} self-hosts Pyodide; nothing to check against a CDN")
        return 0
    ours = json.loads((out / "static" / "pyodide-lock" / "pyodide-lock.json").read_text())["packages"]
    with urllib.request.urlopen(base + "pyodide-lock.json", timeout=60) as r:
        theirs = json.load(r)["packages"]
    bad = []
    for name, entry in ours.items():
        if not entry["file_name"].startswith(base):
            continue
        remote = theirs.get(name)
        if (
            remote is None
            or base + remote["file_name"] != entry["file_name"]
            or remote["sha256"] != entry["sha256"]
        ):
            bad.append(name)
    if bad:
        print(f"the CDN lock at {base} differs for: {', '.join(sorted(bad))}", file=sys.stderr)
        return 1
    print(f"lock OK: {sum(e['file_name'].startswith(base) for e in ours.values())} CDN entries match {base}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
