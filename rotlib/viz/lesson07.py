"""Support for notebook 07: the chord-vs-arc picture on a circle, as inline SVG.

The notebook computes the points (the math); this module only draws them.
Points are 2D coordinates ``(n, 2)`` in the plane through the origin that holds
both end points, where the unit circle is the great circle of the 4D sphere.

>>> import numpy as np
>>> t = np.linspace(0, 1, 3)
>>> chord = np.stack([1 - t + t * np.cos(1.0), t * np.sin(1.0)], axis=1)
>>> svg = chord_arc_svg(chord, chord / np.linalg.norm(chord, axis=1, keepdims=True), chord)
>>> svg.startswith("<svg") and svg.count("<circle") >= 7
True
"""

from __future__ import annotations

import html

import numpy as np

__all__ = ["chord_arc_svg", "chord_arc_picture"]

LERP, NLERP, SLERP = "#ff7f0e", "#ff7f0e", "#9467bd"


def chord_arc_svg(chord, projected, arc, size: int = 340, labels=("q₀", "q₁"), title: str = "") -> str:
    """An SVG of the unit circle, the chord, and three sets of points on it.

    ``chord``: the lerp points on the straight chord (hollow orange);
    ``projected``: the same points pushed out to the circle along rays from the
    centre, i.e. nlerp (filled orange, the rays drawn thin);
    ``arc``: the slerp points (purple, on a slightly larger circle so that both
    sets stay visible where they coincide).
    """
    chord, projected, arc = (np.asarray(p, dtype=float).reshape(-1, 2) for p in (chord, projected, arc))
    top = 24 if title else 6
    r = (size - 2 * 36) / 2.0
    cx, cy = size / 2.0, top + r + 24

    def sx(p):
        return cx + r * p[0], cy - r * p[1]

    h = int(cy + r + 70)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{size}" height="{h}" viewBox="0 0 {size} {h}" '
           'style="font:12px sans-serif;background:white">']
    if title:
        out.append(f'<text x="{size / 2:.1f}" y="16" text-anchor="middle" font-weight="bold">{html.escape(title)}</text>')
    out.append(f'<circle cx="{cx:.1f}" cy="{cy:.1f}" r="{r:.1f}" fill="none" stroke="#999"/>')
    out.append(f'<circle cx="{cx:.1f}" cy="{cy:.1f}" r="2" fill="#444"/>')
    (x0, y0), (x1, y1) = sx(chord[0]), sx(chord[-1])
    out.append(f'<line x1="{x0:.1f}" y1="{y0:.1f}" x2="{x1:.1f}" y2="{y1:.1f}" stroke="{LERP}" stroke-width="1.5"/>')
    for p in projected:
        x, y = sx(p)
        out.append(f'<line x1="{cx:.1f}" y1="{cy:.1f}" x2="{x:.1f}" y2="{y:.1f}" stroke="#bbb" stroke-width="0.8"/>')
    for p in chord:
        x, y = sx(p)
        out.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="3.5" fill="white" stroke="{LERP}" stroke-width="1.5"/>')
    for p in projected:
        x, y = sx(p)
        out.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="3.5" fill="{NLERP}"/>')
    for p in arc:
        x, y = sx(1.07 * p)
        out.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="3.5" fill="{SLERP}"/>')
    for p, name, side in zip((chord[0], chord[-1]), labels, (-1.0, 1.0)):
        tangent = np.array([-p[1], p[0]])           # label beside the end point, away from the arc
        x, y = sx(p + side * 0.13 * tangent)
        out.append(f'<text x="{x:.1f}" y="{y + 4:.1f}" text-anchor="middle">{html.escape(name)}</text>')
    legend = [(LERP, "white", "lerp: equal steps on the chord"), (NLERP, NLERP, "nlerp: projected onto the circle"),
              (SLERP, SLERP, "slerp: equal steps on the arc (drawn just outside)")]
    for i, (stroke, fill, text) in enumerate(legend):
        y = h - 8 - 15 * (len(legend) - 1 - i)
        out.append(f'<circle cx="12" cy="{y - 4}" r="3.5" fill="{fill}" stroke="{stroke}" stroke-width="1.5"/>')
        out.append(f'<text x="22" y="{y}">{html.escape(text)}</text>')
    out.append("</svg>")
    return "".join(out)


def chord_arc_picture(chord, projected, arc, **kw):
    """:func:`chord_arc_svg` in an ``ipywidgets.HTML`` (display it, or put it in a layout)."""
    import ipywidgets as widgets  # lazily: the SVG itself needs numpy only

    return widgets.HTML(chord_arc_svg(chord, projected, arc, **kw))
