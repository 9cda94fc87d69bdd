"""Plumbing for notebook 05 (axis-angle): the side-by-side view of the lecture's interpolation and slerp.

The notebook keeps the math (the two paths, the gap between them, what the
readout shows); this module only builds the scene and moves its objects, so
the cell that builds the view, its controls and their link stays short.

>>> view = CompareView(np.linspace(0, 1, 101))       # doctest: +SKIP
>>> view.set_paths("general", q_lecture, q_slerp, gap_deg)   # doctest: +SKIP
>>> view.set_frame(50, q_lecture[50], q_slerp[50], axis_lecture, axis_slerp)  # doctest: +SKIP
"""

from __future__ import annotations

import numpy as np

from .geometry import BODY_COLOR
from .plot import line_plot
from .scene import arrow, body_with_triad, make_scene, orientation_trail
from .widgets import layout, readout

__all__ = ["CompareView", "LECTURE_COLOR", "SLERP_COLOR"]

#: Orange for the lecture's scheme, blue for slerp (bodies, axis arrows, trails, curves).
LECTURE_COLOR, SLERP_COLOR = "#d95f02", "#2171b5"


class CompareView:
    """Two bodies (orange: the lecture's scheme, blue: slerp), their axis arrows, nose trails and a gap plot.

    ``k_grid`` are the interpolation parameters of the precomputed paths.
    ``set_paths(key, q_lec, q_slp, gap_deg)`` redraws the trails and the plot (only when
    ``key`` changes, so a Play control can call it on every frame);
    ``set_frame(i, ...)`` moves bodies, arrows, trail markers and the plot's
    marker to sample ``i``. ``out`` is the readout, ``widget(controls)`` the
    whole layout.
    """

    def __init__(self, k_grid, width=440, height=360):
        self.k_grid = np.asarray(k_grid, dtype=float)
        self.scene = make_scene(width=width, height=height)
        self.lec_body = self.scene.add(body_with_triad(color=BODY_COLOR))
        self.slp_body = self.scene.add(body_with_triad(color="#6baed6", triad=False))
        self.lec_arrow = self.scene.add(arrow(color=LECTURE_COLOR, radius=0.03))
        self.slp_arrow = self.scene.add(arrow(color=SLERP_COLOR, radius=0.03))
        self.lec_trail = self.scene.add(orientation_trail(color=LECTURE_COLOR, marker_every=10, radius=1.25))
        self.slp_trail = self.scene.add(
            orientation_trail(color=SLERP_COLOR, marker_every=10, radius=1.25, sphere=False)
        )
        self.plot = line_plot(
            self.k_grid,
            {"apart (deg)": np.zeros_like(self.k_grid)},
            width=340,
            title="angle between the two rotations",
            xlabel="k",
            colors={"apart (deg)": "#444444"},
        )
        self.out = readout()
        self._key = None

    def set_paths(self, key, q_lec, q_slp, gap_deg):
        """Show the two whole paths (trails) and ``gap_deg`` (the angle between them) against k,
        once per ``key``."""
        if key == self._key:
            return
        self._key = key
        self.lec_trail.set_path(q_lec)
        self.slp_trail.set_path(q_slp)
        self.plot.update(curves={"apart (deg)": np.asarray(gap_deg, dtype=float)})

    def set_frame(self, i, q_lec, q_slp, axis_lec, axis_slp):
        """Put both bodies at sample ``i`` (rotations ``q_lec``, ``q_slp``) with their axes as arrows."""
        self.lec_body.set_quaternion(q_lec)
        self.slp_body.set_quaternion(q_slp)
        self.lec_arrow.set(1.7 * np.asarray(axis_lec, dtype=float))
        self.slp_arrow.set(1.7 * np.asarray(axis_slp, dtype=float))
        self.lec_trail.set_current(q_lec)
        self.slp_trail.set_current(q_slp)
        self.plot.update(marker_x=float(self.k_grid[int(i)]))

    def widget(self, controls=()):
        """The controls on top; below them the scene, with the plot and the readout on its right."""
        import ipywidgets as widgets

        top = [getattr(c, "widget", c) for c in controls]
        return widgets.VBox(top + [layout(self.scene, [self.plot.widget], self.out)])
