"""The checking machinery shared by every exercise module."""

from __future__ import annotations

import html

import numpy as np


class Feedback:
    """The outcome of a check: ``ok`` plus a message for the student.

    Truthy when the answer is right, so tests can ``assert check(...)``; shows
    as a coloured box in Jupyter and as plain text elsewhere.
    """

    def __init__(self, ok: bool, message: str):
        self.ok = bool(ok)
        self.message = message

    def __bool__(self) -> bool:
        return self.ok

    def __repr__(self) -> str:
        return ("Correct! " if self.ok else "Not yet: ") + self.message

    def _repr_html_(self) -> str:
        colour, mark = ("#e6f4ea", "&#10004; Correct!") if self.ok else ("#fdecea", "&#10008; Not yet:")
        return (
            f'<div style="background:{colour};padding:6px 10px;border-radius:4px">'
            f"<b>{mark}</b> {html.escape(self.message)}</div>"
        )


def not_answered(answer) -> bool:
    """True for the placeholders an exercise cell ships with (``None`` or ``...``)."""
    return answer is None or answer is Ellipsis


def parse_numbers(answer, n: int, what: str, hint: str = ""):
    """``(array, None)`` for an answer of ``n`` finite numbers, else ``(None, Feedback)`` saying what is wrong."""
    try:
        a = np.asarray(answer, dtype=float)
    except (TypeError, ValueError):
        return None, Feedback(False, f"expected {what} as {n} numbers{hint}, got {type(answer).__name__}.")
    if a.shape != (n,) or not np.isfinite(a).all():
        return None, Feedback(False, f"expected {what}: {n} finite numbers{hint}, got shape {a.shape}.")
    return a, None


def _placeholder_feedback(what: str) -> Feedback:
    return Feedback(False, f"replace the placeholder (... or None) with {what}, then run the cell again.")


def check_array(answer, expected, what: str, hint: str = "", atol: float = 1e-6) -> Feedback:
    """Compare a numeric answer with the expected array; explain a mismatch."""
    if not_answered(answer):
        return _placeholder_feedback(what)
    try:
        a = np.asarray(answer, dtype=float)
    except (TypeError, ValueError):
        return Feedback(False, f"expected {what} as numbers, got {type(answer).__name__}. {hint}".strip())
    e = np.asarray(expected, dtype=float)
    if a.shape != e.shape:
        return Feedback(False, f"expected {what} with shape {e.shape}, got shape {a.shape}. {hint}".strip())
    err = float(np.max(np.abs(a - e))) if e.size else 0.0
    if not np.isfinite(a).all() or err > atol:
        return Feedback(
            False,
            f"{what} is off by up to {err:.3g} (tolerance {atol:g}). "
            f"Expected {np.round(e, 4).tolist()}, got {np.round(a, 4).tolist()}. {hint}".strip(),
        )
    return Feedback(True, f"{what} matches.")


def check_rotation(answer, expected, what: str, hint: str = "", atol: float = 1e-6) -> Feedback:
    """Like :func:`check_array`, but a quaternion answer may differ by sign (q and -q are one rotation)."""
    if not_answered(answer):
        return _placeholder_feedback(what)
    e = np.asarray(expected, dtype=float)
    try:
        a = np.asarray(answer, dtype=float)
    except (TypeError, ValueError):
        return check_array(answer, expected, what, hint, atol)
    if e.shape[-1:] == (4,) and a.shape == e.shape and np.max(np.abs(a + e)) <= atol:
        return Feedback(True, f"{what} matches (as -q, which is the same rotation).")
    return check_array(answer, expected, what, hint, atol)


def check_choice(answer, expected, what: str, explanation: str) -> Feedback:
    """A multiple-choice / short-answer check; ``explanation`` teaches why."""
    if not_answered(answer):
        return _placeholder_feedback(what)
    norm = lambda s: str(s).strip().lower()  # noqa: E731
    options = expected if isinstance(expected, (set, frozenset, list, tuple)) else {expected}
    if norm(answer) in {norm(o) for o in options}:
        return Feedback(True, explanation)
    return Feedback(False, f"{answer!r} is not it. {explanation}")
