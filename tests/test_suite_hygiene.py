"""Rules for the test suite itself: no test without an assertion.

A test passes when nothing raises, so a test that only calls functions proves
little more than "no exception". Every test function in ``tests/*.py`` must
contain an ``assert``, a ``pytest.raises`` / ``pytest.warns``, an
``np.testing.assert_*`` or ``assert_*`` helper call (``tests/helpers.py``), a
``raise AssertionError``, or call a function of its own file that does
(transitively). The scan is static (ast), so it also covers tests that are
deselected or skipped in a given run.
"""

from __future__ import annotations

import ast
from pathlib import Path

TESTS = Path(__file__).resolve().parent


def _is_assert_call(call: ast.Call) -> bool:
    f = call.func
    if isinstance(f, ast.Attribute):
        if (
            f.attr in ("raises", "warns", "deprecated_call", "fail")
            and isinstance(f.value, ast.Name)
            and f.value.id == "pytest"
        ):
            return True
        return f.attr.startswith("assert")  # np.testing.assert_allclose, helpers.assert_quat_close, ...
    return isinstance(f, ast.Name) and f.id.startswith("assert")


def _asserts_directly(fn: ast.AST) -> bool:
    for node in ast.walk(fn):
        if isinstance(node, ast.Assert):
            return True
        if isinstance(node, ast.Raise) and node.exc is not None:
            exc = node.exc.func if isinstance(node.exc, ast.Call) else node.exc
            if getattr(exc, "id", None) == "AssertionError":
                return True
        if isinstance(node, ast.Call) and _is_assert_call(node):
            return True
    return False


def _called_names(fn: ast.AST) -> set:
    return {
        node.func.id
        for node in ast.walk(fn)
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
    }


def assertion_free_tests(source: str) -> list:
    """Names of the ``test*`` functions of ``source`` that assert nothing, directly or through a local
    helper."""
    tree = ast.parse(source)
    local = {n.name: n for n in tree.body if isinstance(n, ast.FunctionDef)}
    asserting = {name for name, fn in local.items() if _asserts_directly(fn)}
    grew = True
    while grew:  # helpers that call asserting helpers assert too
        grew = False
        for name, fn in local.items():
            if name not in asserting and _called_names(fn) & asserting:
                asserting.add(name)
                grew = True
    return [name for name, fn in local.items() if name.startswith("test") and name not in asserting]


def test_the_scan_catches_a_test_that_only_calls_functions():
    source = (
        "import pytest\n"
        "def _check(x):\n    assert x\n"
        "def _run(x):\n    return x + 1\n"
        "def test_only_calls():\n    _run(1)\n"
        "def test_via_helper():\n    _check(_run(1))\n"
        "def test_raises():\n    with pytest.raises(ValueError):\n        int('a')\n"
        "def test_np():\n    np.testing.assert_allclose(1, 1)\n"
    )
    assert assertion_free_tests(source) == ["test_only_calls"]


def test_every_test_asserts_something():
    offenders = [
        f"{path.name}::{name}"
        for path in sorted(TESTS.glob("*.py"))
        for name in assertion_free_tests(path.read_text())
    ]
    assert not offenders, f"tests without any assertion: {offenders}"
