"""Support for notebook 13: a T-handle to tumble, and the pose of a non-unit quaternion.

Only the drawing lives here; the notebook integrates Euler's equations and the
orientation (the math) and hands the quaternions to the body.

The T-handle lies in its body x-y plane: the crossbar along x (the axis of the
smallest moment of inertia: its mass is on that axis), the stem along y (the
middle one), z normal to the plane (the largest, I3 = I1 + I2 for a flat body).

>>> pose_matrix([2.0, 0, 0, 0], (1.0, 0, 0))[:3, :3].diagonal().tolist()   # |q|^2 = 4: scaled 4x
[4.0, 4.0, 4.0]
"""

from __future__ import annotations

import numpy as np

from ..quaternion import quat_to_matrix
from .geometry import BODY_COLOR

__all__ = ["t_handle", "pose_matrix", "update_plot"]


def t_handle(size=1.0, color=BODY_COLOR):
    """A :class:`rotlib.viz.Body` shaped like a T-handle (crossbar along x, stem along y) with its triad."""
    import pythreejs as three

    from .scene import Body, lambert_material

    s = float(size)
    body = Body(shape="none", size=s, triad=True, triad_length=0.75 * s)
    mat = lambert_material(color)
    bar = three.Mesh(three.BoxBufferGeometry(1.5 * s, 0.13 * s, 0.13 * s), mat, position=(0.0, 0.35 * s, 0.0))
    stem = three.Mesh(
        three.CylinderBufferGeometry(0.06 * s, 0.06 * s, 0.95 * s, 12), mat, position=(0.0, -0.12 * s, 0.0)
    )
    body.parts = [bar, stem]
    body.root.children = tuple([bar, stem] + list(body.root.children))
    return body


def pose_matrix(q, position=(0.0, 0.0, 0.0)):
    """The 4x4 transform that the sandwich ``q p q*`` applies, plus a translation.

    For a non-unit ``q`` the sandwich scales every point by ``|q|^2`` (what an
    Euler-integrated quaternion does to a body drawn without normalizing).
    """
    q = np.asarray(q, dtype=float)
    T = np.eye(4)
    T[:3, :3] = float(q @ q) * quat_to_matrix(q)
    T[:3, 3] = position
    return T


def update_plot(plot, **options):
    """``plot.update(**options)``, skipped while Play records the frames of a 3D view.

    A :class:`rotlib.viz.plot.LinePlot` is an HTML widget, not part of the clip
    that three.js plays, so redrawing it for every recorded frame only costs
    time (most of a Play press here); on pause the callback runs once more and
    the plot catches up.
    """
    from .animation import recording

    if not recording():
        plot.update(**options)
