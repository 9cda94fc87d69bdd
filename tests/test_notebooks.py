"""Static checks of the lecture notebooks (issue 3).

Per notebook: stored without outputs, has at least one ipywidgets control and
one pythreejs renderer (through rotlib.viz), covers its lecture topics, and
stays runnable in the JupyterLite Pyodide kernel (no file system, network,
threads, input() or sleep loops). Executing them is nbmake's job
(``pytest --nbmake notebooks``), the browser tests drive them for real.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

NOTEBOOKS = Path(__file__).resolve().parent.parent / "notebooks"

# Each lecture section, and the phrases (case-insensitive regexes) that show
# its topics are covered. Drawn from issue 3's list.
TOPICS = {
    "00-index": [r"01-joints", r"10-choosing", r"jupyterlite|in the browser", r"download"],
    "01-joints-and-dofs": [r"knee", r"wrist", r"shoulder", r"48", r"3 translational", r"humanoid"],
    "02-homogeneous-transforms": [r"translation", r"scaling", r"\[x, y, z, 1\]|\\begin\{bmatrix\} x \\\\ y \\\\ z \\\\ 1", r"T\(0, ?h_?0, ?0\)|T\(0,h_0,0\)", r"order matters"],
    "03-rotation-matrices": [r"diag", r"determinant|det", r"orthonormal", r"re-?orthonormali[sz]"],
    "04-euler-angles-and-gimbal-lock": [r"fixed", r"moving", r"12", r"gimbal lock", r"singular value", r"jacobian", r"joint limit"],
    "05-axis-angle": [r"A_1 \\times A_2|A_1 \\times \\mathbf\{A\}_2|B = A", r"slerp", r"composition|compose"],
    "06-quaternion-algebra": [r"conjugate", r"inverse", r"transpose", r"\|q\|\^2|\|\\mathbf\{q\}\|\^2", r"q_2 ?q_1|q_3", r"non-?commutative", r"associative"],
    "07-quaternion-interpolation": [r"nlerp", r"slerp", r"angular velocity", r"double cover|-q", r"squad", r"Play|animation"],
    "08-quaternion-constraints": [r"swing", r"twist", r"cone", r"\\tan\(\\theta ?/ ?2\)|tan\(θ/2\)", r"clamp"],
    "09-exponential-map": [r"rotation vector", r"2\\pi|2π", r"reparameteri[sz]", r"log", r"slerp"],
    "10-choosing-a-representation": [r"input", r"joint limits", r"interpolation", r"composit", r"rendering", r"gimbal lock", r"exercise"],
}

FORBIDDEN = {
    r"\binput\(": "input() blocks: there is no stdin in JupyterLite",
    r"\btime\.sleep\(": "animate in the browser (Play widget), not with sleep loops",
    r"\bimport threading\b|\bfrom threading\b": "Pyodide has no threads",
    r"\bopen\(": "no file system access: notebooks must run unchanged in the browser",
    r"urllib|requests\.get|http://|https://(?!jupyterlite|pyodide)": "no network access at run time",
    r"%pip|!pip": "everything is preinstalled; no pip cells",
}


def notebook_paths():
    return sorted(NOTEBOOKS.glob("*.ipynb"))


def load(path):
    return json.loads(path.read_text(encoding="utf-8"))


def source(cell):
    src = cell.get("source", "")
    return "".join(src) if isinstance(src, list) else src


def test_every_lecture_section_has_a_notebook():
    stems = {p.stem for p in notebook_paths()}
    missing = sorted(set(TOPICS) - stems)
    assert not missing, f"missing notebooks: {missing}"


@pytest.mark.parametrize("path", notebook_paths(), ids=lambda p: p.stem)
def test_notebook_is_stored_without_outputs(path):
    dirty = [i for i, c in enumerate(load(path)["cells"]) if c["cell_type"] == "code" and (c.get("outputs") or c.get("execution_count"))]
    assert not dirty, f"{path.name}: cells {dirty} carry outputs or execution counts; clear them before committing"


@pytest.mark.parametrize("path", notebook_paths(), ids=lambda p: p.stem)
def test_notebook_has_widgets_and_a_3d_view(path):
    code = "\n".join(source(c) for c in load(path)["cells"] if c["cell_type"] == "code")
    assert re.search(r"rotlib\.viz|from rotlib import viz|pythreejs", code), f"{path.name}: no pythreejs view (rotlib.viz)"
    assert re.search(r"slider|Slider|Play|Dropdown|ToggleButtons|Checkbox|widgets\.", code), f"{path.name}: no ipywidgets control"


@pytest.mark.parametrize("path", notebook_paths(), ids=lambda p: p.stem)
def test_notebook_covers_its_lecture_topics(path):
    if path.stem not in TOPICS:
        pytest.fail(f"{path.name} is not a known lecture section; add its topics to TOPICS")
    text = "\n".join(source(c) for c in load(path)["cells"])
    missing = [t for t in TOPICS[path.stem] if not re.search(t, text, re.IGNORECASE)]
    assert not missing, f"{path.name} does not cover: {missing}"


@pytest.mark.parametrize("path", notebook_paths(), ids=lambda p: p.stem)
def test_notebook_runs_in_the_browser_kernel(path):
    code = "\n".join(source(c) for c in load(path)["cells"] if c["cell_type"] == "code")
    problems = [why for pat, why in FORBIDDEN.items() if re.search(pat, code)]
    assert not problems, f"{path.name}: {problems}"


@pytest.mark.parametrize("path", notebook_paths(), ids=lambda p: p.stem)
def test_notebook_code_cells_are_short(path):
    long_cells = [i for i, c in enumerate(load(path)["cells"]) if c["cell_type"] == "code" and len(source(c).splitlines()) > 25]
    assert not long_cells, f"{path.name}: code cells {long_cells} exceed 25 lines; move plumbing into rotlib.viz"


@pytest.mark.parametrize("path", notebook_paths(), ids=lambda p: p.stem)
def test_notebook_imports_in_one_cell_at_the_top(path):
    cells = [c for c in load(path)["cells"] if c["cell_type"] == "code"]
    assert cells, f"{path.name}: no code"
    later = [i for i, c in enumerate(cells[1:], 1) if re.search(r"^\s*(import|from \S+ import)\s", source(c), re.M)]
    assert not later, f"{path.name}: code cells {later} import; keep every import (exercise modules too) in the first code cell"
