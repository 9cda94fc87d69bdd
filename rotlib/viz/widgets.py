"""ipywidgets helpers: angle sliders, a numeric readout, a layout, a Play control.

Sliders show degrees (what students read on the slides); pass
``np.radians(value)`` to rotlib. The readout formats matrices, quaternions,
vectors and angles as small HTML tables, updated in place.

Animations run in the browser: :func:`play_control` links an
``ipywidgets.Play`` to a slider with ``jslink`` (client side), so the front
end drives the frames; Python only answers each slider change.
"""

from __future__ import annotations

import html

import ipywidgets as widgets
import numpy as np

__all__ = ["angle_slider", "Readout", "readout", "layout", "PlayControl", "play_control", "link"]


def angle_slider(description="θ", value=0.0, min=-180.0, max=180.0, step=1.0, **kw) -> widgets.FloatSlider:
    """A FloatSlider in degrees that updates continuously while dragged."""
    style = kw.pop("style", {"description_width": "initial"})
    layout_ = kw.pop("layout", widgets.Layout(width="320px"))
    return widgets.FloatSlider(
        value=float(value), min=float(min), max=float(max), step=float(step), description=description,
        continuous_update=True, readout_format=".0f", style=style, layout=layout_, **kw,
    )


def _num(v, digits):
    v = float(v)
    if abs(v) < 0.5 * 10.0 ** (-digits):
        v = 0.0  # no "-0.000"
    return f"{v:.{digits}f}"


_TABLE = ("<table style='border-collapse:collapse;font-family:monospace;font-size:13px;"
          "border-left:2px solid #444;border-right:2px solid #444;margin:2px 0'>{rows}</table>")


def _matrix_html(M, digits):
    rows = "".join(
        "<tr>" + "".join(f"<td style='padding:1px 6px;text-align:right'>{_num(v, digits)}</td>" for v in row) + "</tr>"
        for row in np.atleast_2d(M)
    )
    return _TABLE.format(rows=rows)


def _block(label, body):
    return (f"<div style='display:flex;align-items:center;gap:6px;margin:3px 0'>"
            f"<span style='font-family:serif;font-style:italic;white-space:nowrap'>{html.escape(label)} =</span>"
            f"{body}</div>")


class Readout:
    """Numbers beside the picture, kept in step with it.

    ``show_matrix(M)``, ``show_quat(q)``, ``show_vector(v)``,
    ``show_angles(angles_deg)``, ``show_text(s)`` replace the content;
    ``show(**named)`` shows several at once, choosing the format by shape
    (e.g. ``out.show(R=R, q=q)``). ``.widget`` is an ``ipywidgets.HTML``.
    """

    def __init__(self, digits=3, width="320px"):
        self.digits = int(digits)
        self.widget = widgets.HTML(value="", layout=widgets.Layout(width=width))

    def _repr_mimebundle_(self, **kwargs):
        return self.widget._repr_mimebundle_(**kwargs)

    @property
    def value(self):
        return self.widget.value

    def _format(self, label, value):
        if isinstance(value, str):
            return _block(label, html.escape(value))
        a = np.asarray(value, dtype=float)
        if a.ndim == 2:
            return _block(label, _matrix_html(a, self.digits))
        if a.ndim == 1 and a.shape[0] == 4 and label.lower().startswith("q"):
            head = "".join(f"<td style='padding:0 6px;text-align:right;color:#888;font-size:11px'>{c}</td>"
                           for c in "wxyz")
            vals = "".join(f"<td style='padding:0 6px;text-align:right'>{_num(c, self.digits)}</td>" for c in a)
            return _block(label, "<table style='border-collapse:collapse;font-family:monospace;font-size:13px'>"
                                 f"<tr>{head}</tr><tr>{vals}</tr></table>")
        if a.ndim == 1:
            return _block(label, "<code>[" + ", ".join(_num(c, self.digits) for c in a) + "]</code>")
        return _block(label, f"<code>{_num(a, self.digits)}</code>")

    def show(self, **named):
        self.widget.value = "".join(self._format(k, v) for k, v in named.items())

    def show_matrix(self, M, label="R"):
        self.show(**{label: np.asarray(M, dtype=float)})

    def show_quat(self, q, label="q"):
        a = np.asarray(q, dtype=float)
        if a.shape != (4,):
            raise ValueError(f"Expected q of shape (4,) [w, x, y, z], got {a.shape}")
        self.widget.value = self._format(label if label.lower().startswith("q") else "q " + label, a)

    def show_vector(self, v, label="v"):
        self.show(**{label: np.asarray(v, dtype=float).ravel()})

    def show_angles(self, angles_deg, names=("α", "β", "γ"), label="angles"):
        parts = ", ".join(f"{html.escape(n)} = {float(a):.1f}°" for n, a in zip(names, np.ravel(angles_deg)))
        self.widget.value = _block(label, f"<code>{parts}</code>")

    def show_text(self, text, label=""):
        self.widget.value = _block(label, html.escape(text)) if label else f"<div>{html.escape(text)}</div>"


def readout(digits=3, **kw) -> Readout:
    """A :class:`Readout` (an HTML widget for matrices, quaternions, angles)."""
    return Readout(digits=digits, **kw)


def _widget(x):
    return x.widget if hasattr(x, "widget") and not isinstance(x, widgets.Widget) else x


def layout(view, controls=(), readout=None):
    """The 3D view on the left, controls and the readout stacked on the right (an HBox)."""
    if isinstance(controls, widgets.Widget) or hasattr(controls, "widget"):
        controls = [controls]
    right = [_widget(c) for c in controls] + ([_widget(readout)] if readout is not None else [])
    return widgets.HBox([_widget(view), widgets.VBox(right, layout=widgets.Layout(padding="0 0 0 12px"))])


class PlayControl:
    """An ``ipywidgets.Play`` jslinked to an IntSlider: the browser runs the clock.

    ``.play``, ``.slider`` (observe it, or call ``.observe(fn)`` with
    ``fn(value)``), ``.value``, ``.widget`` (an HBox of the two).
    """

    def __init__(self, min=0, max=100, step=1, interval=40, value=0, description="t", loop=True):
        self.play = widgets.Play(value=value, min=min, max=max, step=step, interval=interval, repeat=loop,
                                 description=description)
        self.slider = widgets.IntSlider(value=value, min=min, max=max, step=step, description=description,
                                        continuous_update=True)
        self.link = widgets.jslink((self.play, "value"), (self.slider, "value"))
        self.widget = widgets.HBox([self.play, self.slider])

    def _repr_mimebundle_(self, **kwargs):
        return self.widget._repr_mimebundle_(**kwargs)

    @property
    def value(self):
        return self.slider.value

    def observe(self, fn, call_now=False):
        """Call ``fn(value)`` whenever the frame changes (from Play or the slider).

        Like :func:`link` (which it uses), a second call replaces the first.
        """
        return link([self], fn, call_now=call_now)


def play_control(n_frames=101, interval=40, description="t", **kw) -> PlayControl:
    """A :class:`PlayControl` over frames ``0 .. n_frames-1`` (``t = frame / (n_frames-1)``)."""
    return PlayControl(min=0, max=int(n_frames) - 1, interval=interval, description=description, **kw)


class Link:
    """One callback observing the ``value`` of a few controls (see :func:`link`)."""

    def __init__(self, sources, fn):
        self.sources, self.fn = list(sources), fn

    def __call__(self, _change=None):
        return self.fn(*(s.value for s in self.sources))

    def _connect(self):
        for s in self.sources:
            s.observe(self, names="value")
            s._rotlib_link = self

    def unlink(self):
        """Stop observing every control of this link."""
        for s in self.sources:
            try:
                s.unobserve(self, names="value")
            except ValueError:  # already gone
                pass
            if getattr(s, "_rotlib_link", None) is self:
                s._rotlib_link = None


def link(controls, fn, call_now=True) -> Link:
    """Call ``fn(*values)`` with the controls' current values whenever any of them changes.

    ``link([a, b, c], lambda a, b, c: gimbal.set_angles(*np.radians([a, b, c])))``.
    ``call_now`` runs it once immediately so the picture matches the sliders.

    A control has at most one such callback: linking it again (a re-run cell,
    an edited callback) first removes the earlier link from *all* of that
    link's controls, so the old callback can neither fire twice nor keep
    drawing with stale values. To drive two things from one control, do both
    in one callback.
    """
    if isinstance(controls, widgets.Widget) or hasattr(controls, "slider"):
        controls = [controls]
    sources = [c.slider if isinstance(c, PlayControl) else c for c in controls]
    for s in sources:
        if not isinstance(s, widgets.ValueWidget) and not hasattr(s, "value"):
            raise ValueError(f"Expected controls with a .value (sliders, dropdowns, play_control), got "
                             f"{type(s).__name__}")
        old = getattr(s, "_rotlib_link", None)
        if old is not None:
            old.unlink()
    handle = Link(sources, fn)
    handle._connect()
    if call_now:
        handle()
    return handle
