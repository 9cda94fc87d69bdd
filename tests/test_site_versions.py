"""site/coursesite/versions.py: what the build records to tell notebook versions apart
(no JupyterLite build, no browser; a few seconds)."""

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
if str(REPO / "site") not in sys.path:
    sys.path.append(str(REPO / "site"))  # appended: site/build.py must not shadow PyPA's `build`

from coursesite import versions  # noqa: E402
from coursesite.common import BuildError  # noqa: E402

UPDATES_JS = REPO / "site" / "course" / "updates.js"

CELLS = [
    {"cell_type": "markdown", "source": "# Title"},
    {"cell_type": "code", "source": ["import math\n", "print(math.pi)"]},
    {"cell_type": "code", "source": "print(math.pi)\r\n"},
    {"cell_type": "markdown", "source": "Überall: θ, ψ, φ — 🙂"},
    {"cell_type": "raw"},
]


def notebook(*sources):
    return {
        "cells": [{"cell_type": "markdown", "metadata": {}, "source": s} for s in sources],
        "metadata": {},
        "nbformat": 4,
        "nbformat_minor": 5,
    }


def write_notebook(path, *sources):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(notebook(*sources)), encoding="utf-8")


def test_cell_fingerprint_is_fnv1a_of_type_and_source():
    # the reference vectors of FNV-1a 32
    assert [versions.fnv1a_32(s) for s in (b"", b"a", b"foobar")] == ["811c9dc5", "e40c292c", "bf9cf968"]
    assert versions.cell_fingerprint({"cell_type": "code", "source": "x = 1"}) == versions.fnv1a_32(
        b"code\nx = 1"
    )
    fps = [versions.cell_fingerprint(c) for c in CELLS]
    assert all(re.fullmatch(r"[0-9a-f]{8}", f) for f in fps)
    assert len(set(fps)) == len(fps)
    # a list source is the same as its joined string; CRLF the same as LF; the type counts
    assert versions.cell_fingerprint(
        {"cell_type": "code", "source": ["a\n", "b"]}
    ) == versions.cell_fingerprint({"cell_type": "code", "source": "a\nb"})
    assert versions.cell_fingerprint({"cell_type": "code", "source": "a\r\nb"}) == versions.cell_fingerprint(
        {"cell_type": "code", "source": "a\nb"}
    )
    assert versions.cell_fingerprint({"cell_type": "markdown", "source": "a"}) != versions.cell_fingerprint(
        {"cell_type": "code", "source": "a"}
    )


@pytest.mark.skipif(shutil.which("node") is None, reason="node is needed to run updates.js's fingerprint")
def test_cell_fingerprint_is_the_same_as_updates_js():
    """The page computes the fingerprints of the student's cells itself: same function."""
    source = UPDATES_JS.read_text()
    body = re.search(
        r"  const encoder = new TextEncoder\(\);\n  function fingerprint\(cell\) \{.*?\n  \}\n", source, re.S
    )
    assert body, "fingerprint() not found in updates.js"
    script = body.group(0) + f"console.log(JSON.stringify({json.dumps(CELLS)}.map(fingerprint)));"
    out = subprocess.run(
        ["node", "-e", script], capture_output=True, text=True, timeout=30, check=True
    ).stdout
    assert json.loads(out) == [versions.cell_fingerprint(c) for c in CELLS]


def git(cwd, *args, date=None):
    env = {
        **os.environ,
        "GIT_AUTHOR_NAME": "t",
        "GIT_AUTHOR_EMAIL": "t@example.org",
        "GIT_COMMITTER_NAME": "t",
        "GIT_COMMITTER_EMAIL": "t@example.org",
    }
    if date:
        env["GIT_COMMITTER_DATE"] = env["GIT_AUTHOR_DATE"] = date
    subprocess.run(["git", *args], cwd=cwd, env=env, check=True, capture_output=True)


@pytest.fixture
def course(tmp_path):
    """A git repository with a committed notebooks folder (two commits on different days)."""
    if shutil.which("git") is None:
        pytest.skip("git is needed")
    repo = tmp_path / "repo"
    nbs = repo / "notebooks"
    write_notebook(nbs / "a.ipynb", "A")
    write_notebook(nbs / "sub" / "b.ipynb", "B")
    git(repo, "init", "-q")
    git(repo, "add", ".")
    git(repo, "commit", "-q", "-m", "one", date="2026-01-05T10:00:00+00:00")
    write_notebook(nbs / "a.ipynb", "A, corrected")
    git(repo, "commit", "-q", "-am", "two", date="2026-02-07T12:30:00+00:00")
    return nbs


def test_publication_time_is_the_last_commit_of_the_file(course):
    times = versions.publication_times(course, ["a.ipynb", "sub/b.ipynb"])
    assert times == {
        "a.ipynb": ("2026-02-07T12:30:00Z", "git"),
        "sub/b.ipynb": ("2026-01-05T10:00:00Z", "git"),
    }


def test_publication_time_of_an_uncommitted_change_is_the_build_time(course, monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1767225600")  # 2026-01-01T00:00:00Z
    write_notebook(course / "a.ipynb", "A, changed and not committed")
    write_notebook(course / "new.ipynb", "untracked")
    times = versions.publication_times(course, ["a.ipynb", "new.ipynb", "sub/b.ipynb"])
    assert times["a.ipynb"] == times["new.ipynb"] == ("2026-01-01T00:00:00Z", "build")
    assert times["sub/b.ipynb"] == ("2026-01-05T10:00:00Z", "git")


def test_publication_time_outside_git_is_the_build_time(tmp_path, monkeypatch):
    monkeypatch.delenv("SOURCE_DATE_EPOCH", raising=False)
    write_notebook(tmp_path / "x.ipynb", "X")
    ((published, source),) = versions.publication_times(tmp_path, ["x.ipynb"]).values()
    assert source == "build" and re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", published)


def fake_output(root, contents):
    """A built site's files/ and contents index (all.json per folder) as jupyterlite writes them."""
    out = root / "out"
    for src in contents.rglob("*.ipynb"):
        rel = src.relative_to(contents)
        (out / "files" / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(src, out / "files" / rel)
    folders = {p.parent.relative_to(out / "files") for p in (out / "files").rglob("*.ipynb")} | {Path(".")}
    for folder in folders:
        entries = []
        for item in sorted((out / "files" / folder).iterdir()):
            path = (folder / item.name).as_posix().removeprefix("./")
            entries.append(
                {
                    "name": item.name,
                    "path": path,
                    "hash": None,
                    "content": None,
                    "type": "directory" if item.is_dir() else "notebook",
                }
            )
        index = out / "api" / "contents" / folder / "all.json"
        index.parent.mkdir(parents=True, exist_ok=True)
        index.write_text(json.dumps({"content": entries, "path": folder.as_posix()}))
    return out


def test_stamp_course_versions_writes_the_manifest_and_the_index(course, tmp_path):
    out = fake_output(tmp_path, course)
    manifest = versions.stamp_course_versions(out, course)
    assert json.loads((out / versions.VERSIONS_FILE).read_text()) == manifest
    assert set(manifest["notebooks"]) == {"a.ipynb", "sub/b.ipynb"}
    a = manifest["notebooks"]["a.ipynb"]
    assert a["sha256"] == versions.sha256_of(out / "files" / "a.ipynb")
    assert a["published"] == "2026-02-07T12:30:00Z" and a["published_from"] == "git"
    assert a["cells"] == [versions.cell_fingerprint({"cell_type": "markdown", "source": "A, corrected"})]
    for index, path in (
        (out / "api/contents/all.json", "a.ipynb"),
        (out / "api/contents/sub/all.json", "sub/b.ipynb"),
    ):
        entry = next(e for e in json.loads(index.read_text())["content"] if e["path"] == path)
        version = manifest["notebooks"][path]
        assert entry[versions.INDEX_KEY] == {k: version[k] for k in ("sha256", "published", "cells")}
        assert entry["hash"] is None  # the standard field stays null (two-tab check)
    folder = next(
        e for e in json.loads((out / "api/contents/all.json").read_text())["content"] if e["name"] == "sub"
    )
    assert versions.INDEX_KEY not in folder


def test_the_manifest_id_changes_with_any_notebook_and_only_then(course, tmp_path):
    first = versions.stamp_course_versions(fake_output(tmp_path / "1", course), course)["id"]
    again = versions.stamp_course_versions(fake_output(tmp_path / "2", course), course)["id"]
    write_notebook(course / "sub" / "b.ipynb", "B, corrected")
    changed = versions.stamp_course_versions(fake_output(tmp_path / "3", course), course)["id"]
    assert first == again != changed


def test_a_published_notebook_missing_from_the_index_is_an_error(course, tmp_path):
    out = fake_output(tmp_path, course)
    (out / "api/contents/sub/all.json").write_text(json.dumps({"content": []}))
    with pytest.raises(BuildError, match="sub/b.ipynb"):
        versions.stamp_course_versions(out, course)
