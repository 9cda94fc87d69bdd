"""Small line plots for the notebooks, drawn as inline SVG.

matplotlib is not part of the browser stack (it is a large download in
Pyodide), and the lecture's plots are simple: a few curves against t or an
angle. :func:`svg_line_plot` builds the SVG text with numpy alone (so it is
testable without a front end); :class:`LinePlot` shows it in an
``ipywidgets.HTML`` that a slider callback can ``update`` in place.

>>> svg = svg_line_plot([0, 1, 2], {"det": [1, 0, 1]}, title="det R(t)")
>>> svg.startswith("<svg") and "det R(t)" in svg
True
"""

from __future__ import annotations

import html

import numpy as np

from ._recording import recording

#: Colours for successive curves; the first three follow the axes' x, y, z convention.
PALETTE = ("#d62728", "#2ca02c", "#1f77b4", "#9467bd", "#ff7f0e", "#8c564b", "#17becf")


def _nice_range(lo: float, hi: float) -> tuple[float, float]:
    if not np.isfinite(lo) or not np.isfinite(hi):
        return 0.0, 1.0
    if hi - lo < 1e-12:
        pad = max(abs(hi), 1.0) * 0.5
        return lo - pad, hi + pad
    pad = 0.05 * (hi - lo)
    return lo - pad, hi + pad


def svg_line_plot(
    x,
    curves: dict,
    title: str = "",
    xlabel: str = "",
    ylabel: str = "",
    width: int = 420,
    height: int = 260,
    ylim: tuple[float, float] | None = None,
    marker_x: float | None = None,
    colors: dict | None = None,
) -> str:
    """Return an SVG string plotting each ``curves[label]`` against ``x``.

    ``marker_x`` draws a vertical line (e.g. the current slider value);
    ``colors`` maps labels to CSS colours, so a curve can match its 3D trail
    (the default palette starts with the axes' red, green, blue).
    Non-finite samples break the curve instead of corrupting the plot.
    """
    x = np.asarray(x, dtype=float).ravel()
    if x.size < 2:
        raise ValueError(f"Expected at least 2 x samples for a line plot, got {x.size}")
    ys = {}
    for label, y in curves.items():
        y = np.asarray(y, dtype=float).ravel()
        if y.shape != x.shape:
            raise ValueError(f"Expected curve {label!r} with {x.size} samples like x, got {y.size}")
        ys[label] = y
    finite = np.concatenate([y[np.isfinite(y)] for y in ys.values()] or [np.zeros(1)])
    y0, y1 = (
        ylim
        if ylim is not None
        else _nice_range(float(finite.min(initial=0.0)), float(finite.max(initial=1.0)))
    )
    x0, x1 = float(x.min()), float(x.max())
    left, right, top, bottom = 52, 12, 26 if title else 10, 34
    pw, ph = width - left - right, height - top - bottom

    def sx(v):
        return left + (v - x0) / (x1 - x0) * pw

    def sy(v):
        return top + (1 - (v - y0) / (y1 - y0)) * ph

    out = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
        f'viewBox="0 0 {width} {height}" style="font:11px sans-serif;background:white">'
    ]
    if title:
        out.append(
            f'<text x="{width / 2:.1f}" y="16" text-anchor="middle" font-weight="bold">'
            f"{html.escape(title)}</text>"
        )
    out.append(f'<rect x="{left}" y="{top}" width="{pw}" height="{ph}" fill="none" stroke="#999"/>')
    for frac in (0.0, 0.5, 1.0):
        yv = y0 + frac * (y1 - y0)
        out.append(f'<text x="{left - 4}" y="{sy(yv) + 4:.1f}" text-anchor="end">{yv:.3g}</text>')
        xv = x0 + frac * (x1 - x0)
        out.append(f'<text x="{sx(xv):.1f}" y="{top + ph + 14}" text-anchor="middle">{xv:.3g}</text>')
    if xlabel:
        out.append(
            f'<text x="{left + pw / 2:.1f}" y="{height - 4}" text-anchor="middle">'
            f"{html.escape(xlabel)}</text>"
        )
    if ylabel:
        out.append(
            f'<text x="12" y="{top + ph / 2:.1f}" text-anchor="middle" '
            f'transform="rotate(-90 12 {top + ph / 2:.1f})">{html.escape(ylabel)}</text>'
        )
    for i, (label, y) in enumerate(ys.items()):
        colour = (colors or {}).get(label, PALETTE[i % len(PALETTE)])
        ok = np.isfinite(y)
        segments, current = [], []
        for xi, yi, good in zip(x, np.clip(y, y0, y1), ok):
            if good:
                current.append(f"{sx(xi):.1f},{sy(yi):.1f}")
            elif current:
                segments.append(current)
                current = []
        if current:
            segments.append(current)
        for seg in segments:
            out.append(f'<polyline fill="none" stroke="{colour}" stroke-width="2" points="{" ".join(seg)}"/>')
        out.append(
            f'<text x="{left + 6}" y="{top + 14 + 13 * i}" fill="{colour}">{html.escape(str(label))}</text>'
        )
    if marker_x is not None and x0 <= marker_x <= x1:
        out.append(
            f'<line x1="{sx(marker_x):.1f}" x2="{sx(marker_x):.1f}" y1="{top}" y2="{top + ph}" '
            'stroke="#444" stroke-dasharray="4 3"/>'
        )
    out.append("</svg>")
    return "".join(out)


class LinePlot:
    """An updatable SVG line plot widget (``.widget`` is an ``ipywidgets.HTML``).

    >>> p = LinePlot([0, 1], {"y": [0, 1]})          # doctest: +SKIP
    >>> p.update(marker_x=0.5)                        # doctest: +SKIP
    """

    def __init__(self, x, curves: dict, **options):
        import ipywidgets as widgets  # lazily: rotlib itself needs numpy only

        self._x, self._curves, self._options = x, dict(curves), options
        self.widget = widgets.HTML(svg_line_plot(x, self._curves, **options))

    def update(self, x=None, curves: dict | None = None, **options):
        """Redraw with new data and/or options (e.g. ``marker_x``)."""
        if x is not None:
            self._x = x
        if curves is not None:
            self._curves = dict(curves)
        self._options.update(options)
        if recording():  # not part of the clip three.js plays: drawn again when the recording ends
            return
        self.widget.value = svg_line_plot(self._x, self._curves, **self._options)

    def _ipython_display_(self):
        from IPython.display import display

        display(self.widget)


def line_plot(x, curves: dict, **options) -> LinePlot:
    """Make a :class:`LinePlot`; display it or put ``.widget`` in a layout."""
    return LinePlot(x, curves, **options)
