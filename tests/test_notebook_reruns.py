"""Cells that survive editing and re-running.

Students run cells again, in any order. Executed for real in a Jupyter kernel
(nbclient, the engine nbmake uses), each notebook is run top to bottom once,
then every code cell is run twice in a row, then top to bottom once more (an
edited parameter cell, then "run all below"). After that, no cell may have
raised, and no control may carry more ``value`` observers than any control of
its kind and name did after the clean run: a stacked callback (a second
``observe`` on old controls, a link made twice) shows up as one more observer.
"""

from __future__ import annotations

import json
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

NOTEBOOKS = Path(__file__).resolve().parent.parent / "notebooks"

# Runs in the notebook's kernel: the largest number of `value` observers per
# control kind and description, over every widget still alive.
PROBE = r"""
import json as _json
from ipywidgets.widgets.widget import _instances as _rotlib_widgets
_counts = {}
for _w in list(_rotlib_widgets.values()):
    if "value" not in _w.trait_names():
        continue
    _n = sum(len(v) for v in _w._trait_notifiers.get("value", {}).values())
    _k = f"{type(_w).__name__}:{getattr(_w, 'description', '')}"
    _counts[_k] = max(_counts.get(_k, 0), _n)
print("ROTLIB-PROBE" + _json.dumps(_counts))
"""


# Runs in the notebook's kernel: press every linked Play once; what could not be baked into a
# browser-side clip (Play must not run Python per frame).
PLAY_PROBE = r"""
import gc as _gc, json as _json
from rotlib.viz.widgets import PlayControl as _PC
_report = []
for _p in [o for o in _gc.get_objects() if isinstance(o, _PC) and o._link is not None]:
    _p.button.value = True
    _p.button.value = False
    _report.append({"name": _p.slider.description,
                    "unbakeable": _p._baked.unbakeable if _p._baked else ["no bake"],
                    "actions": len(_p._baked.actions) if _p._baked else 0})
print("ROTLIB-PROBE" + _json.dumps(_report))
"""


def _paths():
    return sorted(NOTEBOOKS.glob("*.ipynb"))


def _probe(client, nb, code=PROBE):
    cell = nbformat.v4.new_code_cell(code)
    nb.cells.append(cell)
    client.execute_cell(cell, len(nb.cells) - 1)
    nb.cells.pop()
    text = "".join(o.get("text", "") for o in cell.outputs if o.get("output_type") == "stream")
    return json.loads(text.split("ROTLIB-PROBE", 1)[1])


def _errors(cell):
    return [f"{o.get('ename')}: {o.get('evalue')}" for o in cell.outputs if o.get("output_type") == "error"]


@pytest.mark.notebooks
@pytest.mark.parametrize("path", _paths(), ids=lambda p: p.stem)
def test_rerunning_cells_leaves_one_callback_per_control_and_no_error(path):
    nb = nbformat.read(path, as_version=4)
    code = [(i, c) for i, c in enumerate(nb.cells) if c.cell_type == "code"]
    client = NotebookClient(
        nb,
        timeout=300,
        kernel_name="python3",
        allow_errors=True,
        resources={"metadata": {"path": str(NOTEBOOKS)}},
    )
    with client.setup_kernel():
        for i, cell in code:
            client.execute_cell(cell, i)
            assert not _errors(cell), f"{path.name} cell {i} fails on a clean run: {_errors(cell)}"
        clean = _probe(client, nb)
        plays = _probe(client, nb, PLAY_PROBE)
        for i, cell in code:
            for _ in range(2):
                client.execute_cell(cell, i)
                assert not _errors(cell), f"{path.name} cell {i} fails when run again: {_errors(cell)}"
        for i, cell in code:
            client.execute_cell(cell, i)
            assert not _errors(cell), f"{path.name} cell {i} fails in a second run-all: {_errors(cell)}"
        after = _probe(client, nb)
    stacked = {k: (n, clean.get(k, 0)) for k, n in after.items() if n > max(clean.get(k, 0), 1)}
    assert not stacked, (
        f"{path.name}: controls with more observers after re-running than after a clean run "
        f"(after, clean): {stacked}"
    )
    python_driven = [p for p in plays if p["unbakeable"] or not p["actions"]]
    assert not python_driven, f"{path.name}: Play controls that would run Python per frame: {python_driven}"
