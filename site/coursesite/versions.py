"""Course versions: what the build records so that the page code (site/course/updates.js) can
tell a student's saved copy of a notebook from a newer published version.

A student's saved notebook lives in the browser's storage and shadows the site's file for good
(JupyterLite's layering). To notice that the course published a newer version, the page code
needs to know, for every saved copy, which published version it started from, and what the
current one is. The build records, per published notebook:

- ``sha256``: the hash of the file as published (``files/<path>``): the version's identity.
- ``published``: when that version was published (ISO 8601, UTC), see :func:`publication_times`.
- ``cells``: a short fingerprint of each cell (its type and source; :func:`cell_fingerprint`),
  so the page can show what changed cell by cell, and which cells are the student's own.

It writes them to two places:

- every notebook's entry in the contents index (``api/contents/**/all.json``) under the custom
  key ``course_version``. JupyterLite copies every field of that entry into the stored record
  on the student's first save and keeps it on later saves, copies and renames, so the saved
  copy remembers the version it came from without any code of ours at save time. (Not in the
  standard ``hash`` field: a non-null ``hash`` would switch off JupyterLab's check that another
  tab saved the file in between.)
- ``static/course/versions.json``: the current version of every notebook, which the page fetches
  uncached at start and whenever a notebook is opened.
"""

import datetime
import hashlib
import json
import os
import subprocess
from pathlib import Path

from .common import BuildError, log, sha256_of

VERSIONS_FILE = "static/course/versions.json"
INDEX_KEY = "course_version"  # the custom key in the contents index entries
FORMAT = 1


def cell_fingerprint(cell):
    """8 hex digits: FNV-1a (32 bit) of ``cell_type + "\\n" + source`` in UTF-8, line endings
    normalised to ``\\n``. The page computes the same in JavaScript (updates.js ``fingerprint``)
    for the student's cells. Only used to match cells for the diff: versions are told apart by
    the file's sha256."""
    source = cell.get("source", "")
    if isinstance(source, list):
        source = "".join(source)
    text = f"{cell.get('cell_type', '')}\n{source}".replace("\r\n", "\n")
    return fnv1a_32(text.encode("utf-8"))


def fnv1a_32(data):
    """FNV-1a, 32 bit, as 8 hex digits."""
    h = 0x811C9DC5
    for byte in data:
        h = ((h ^ byte) * 0x01000193) & 0xFFFFFFFF
    return f"{h:08x}"


def notebook_cells(path):
    """The fingerprints of a notebook file's cells."""
    try:
        nb = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        raise BuildError(f"{path}: not a readable notebook ({e})") from None
    return [cell_fingerprint(c) for c in nb.get("cells", [])]


def utc_iso(ts):
    return datetime.datetime.fromtimestamp(ts, datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")


def build_time():
    """SOURCE_DATE_EPOCH if set (reproducible builds), else now."""
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    return utc_iso(int(epoch)) if epoch and epoch.isdigit() else utc_iso(datetime.datetime.now().timestamp())


def git(cwd, *args):
    """stdout of a git command in ``cwd``, or None if git or the repository is not there."""
    try:
        proc = subprocess.run(["git", *args], cwd=cwd, capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return proc.stdout if proc.returncode == 0 else None


def publication_times(contents, paths):
    """{path: (time, source)} for notebook paths relative to ``contents``.

    File modification times are no use: every CI checkout sets them anew. So, per file:

    - ``"git"``: the commit time of the last commit that changed the file, when it is tracked
      and has no uncommitted change: the same on every rebuild of that commit. (In a shallow
      clone, such as actions/checkout's default depth of 1, that is the checked-out commit's
      time for every file: still stable for a commit, only later than the real change.)
    - ``"build"``: otherwise (not in git, or changed since the last commit): the build's time
      (SOURCE_DATE_EPOCH if set). The version's identity stays its sha256.
    """
    contents = Path(contents)
    fallback = build_time()
    times = {p: (fallback, "build") for p in paths}
    if git(contents, "rev-parse", "--is-inside-work-tree") is None:
        return times
    dirty = git(contents, "status", "--porcelain", "--untracked-files=all", "--", ".") or ""
    changed = {line[3:].strip().strip('"') for line in dirty.splitlines()}
    top = Path((git(contents, "rev-parse", "--show-toplevel") or "").strip() or contents).resolve()
    for p in paths:
        rel = (contents.resolve() / p).relative_to(top).as_posix()
        if rel in changed:
            continue
        stamp = (git(contents, "log", "-1", "--format=%ct", "--", p) or "").strip()
        if stamp.isdigit():
            times[p] = (utc_iso(int(stamp)), "git")
    return times


def published_notebooks(output):
    """Paths (relative to ``files/``, posix) of every notebook the site publishes."""
    files = Path(output) / "files"
    return sorted(
        p.relative_to(files).as_posix() for p in files.rglob("*.ipynb") if ".ipynb_checkpoints" not in p.parts
    )


def record_versions(output, contents):
    """{path: {sha256, published, published_from, cells}} of every published notebook."""
    output = Path(output)
    paths = published_notebooks(output)
    times = publication_times(contents, paths)
    versions = {}
    for p in paths:
        published, source = times[p]
        versions[p] = {
            "sha256": sha256_of(output / "files" / p),
            "published": published,
            "published_from": source,
            "cells": notebook_cells(output / "files" / p),
        }
    return versions


def stamp_index(output, versions):
    """Add ``course_version`` to each notebook's entry in the contents index files; returns the
    number of entries stamped. Every published notebook must have one."""
    stamped = set()
    for index in sorted((Path(output) / "api" / "contents").rglob("all.json")):
        data = json.loads(index.read_text())
        for entry in data.get("content") or []:
            version = versions.get(entry.get("path"))
            if entry.get("type") == "notebook" and version:
                entry[INDEX_KEY] = {k: version[k] for k in ("sha256", "published", "cells")}
                stamped.add(entry["path"])
        index.write_text(json.dumps(data, indent=2, sort_keys=True))
    missing = sorted(set(versions) - stamped)
    if missing:
        raise BuildError(f"no contents index entry for {', '.join(missing)}: jupyterlite-core changed?")
    return len(stamped)


def stamp_course_versions(output, contents):
    """The build step: versions.json and the index stamps; returns versions.json's content."""
    versions = record_versions(output, contents)
    stamp_index(output, versions)
    manifest = {
        "format": FORMAT,
        # one id for this set of versions: the page compares it with the one it started with,
        # to tell the student to reload when a new build was published while the page was open
        "id": hashlib.sha256(
            "".join(f"{p}\0{v['sha256']}\0" for p, v in versions.items()).encode()
        ).hexdigest()[:16],
        "notebooks": versions,
    }
    path = Path(output) / VERSIONS_FILE
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(manifest, indent=1, sort_keys=True))
    sources = sorted({v["published_from"] for v in versions.values()})
    log(f"course versions: {len(versions)} notebooks (publication times from {', '.join(sources) or '-'})")
    return manifest
