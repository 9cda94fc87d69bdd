r"""Preset kinematic chains: the lecture's arm and a humanoid with 3 + 48 DOFs.

Data only: each preset lists its :class:`rotlib.kinematics.Joint` s (bones,
DOF axes, limits) and builds a :class:`rotlib.kinematics.KinematicChain`.
Conventions are those of :mod:`rotlib.kinematics` (column vectors, radians,
a joint's ``dofs`` in multiplication order).

>>> import numpy as np
>>> arm = lecture_arm()
>>> arm.joint_positions([0, 0, 0], np.zeros(9))[-1].round(6) + 0.0
array([0.25, 2.4 , 0.  ])
"""

from __future__ import annotations

import numpy as np

from ._validation import check_array
from .kinematics import ConeTwistLimit, Joint, KinematicChain

__all__ = ["lecture_arm", "humanoid"]


def lecture_arm(h=(1.0, 0.8, 0.6, 0.25), limits: bool = True) -> KinematicChain:
    r"""The exact chain of the lecture's formula.

    .. math::

        \mathbf{p} = \mathbf{T}(x_0,y_0,z_0)\mathbf{R}(\theta_0)\mathbf{R}(\phi_0)\mathbf{R}(\sigma_0)
        \mathbf{T}(0,h_0,0)\mathbf{R}(\theta_1)\mathbf{R}(\phi_1)\mathbf{R}(\sigma_1)
        \mathbf{T}(0,h_1,0)\mathbf{R}(\theta_2)\mathbf{T}(0,h_2,0)\mathbf{R}(\theta_3)\mathbf{R}(\phi_3)\mathbf{x}

    Joints (angles vector ``[θ0, φ0, σ0, θ1, φ1, σ1, θ2, θ3, φ3]``):

    ========  ======  ========================  =======================================
    joint     dofs    bone (offset) before it   limits (``limits=True``)
    ========  ======  ========================  =======================================
    root      zxy     T(x0, y0, z0)             none
    shoulder  zxy     T(0, h0, 0)               cone 100° about +y, twist ±90°
    elbow     z       T(0, h1, 0)               θ2 in [0°, 150°]
    wrist     zy      T(0, h2, 0)               θ3 in [-70°, 70°], φ3 in [-30°, 30°]
    tip       (none)  T(h3, 0, 0)               the point x = (h3, 0, 0)
    ========  ======  ========================  =======================================

    θ is about z, φ about x, σ about y (the bone axis, so σ is the twist); the
    lecture leaves the axes unnamed. ``h = (h0, h1, h2, h3)``.

    Parameters
    ----------
    h : array_like, shape (4,), optional
        The bone lengths ``(h0, h1, h2, h3)``, default ``(1.0, 0.8, 0.6, 0.25)``.
        Their signs are not checked (a negative length points the bone the
        other way).
    limits : bool, optional
        Whether to attach the joint limits of the table (default ``True``);
        ``False`` leaves every joint unlimited.

    Returns
    -------
    KinematicChain
        5 joints, 3 translational + 9 rotational DOFs (``angles`` has shape (..., 9)).

    Raises
    ------
    ValueError
        If ``h`` is not 4 finite numbers.

    Examples
    --------
    >>> arm = lecture_arm()
    >>> arm.dof_names
    ('θ0', 'φ0', 'σ0', 'θ1', 'φ1', 'σ1', 'θ2', 'θ3', 'φ3')
    """
    h = check_array(h, (4,), "h", "bone lengths (h0, h1, h2, h3)")
    if h.shape != (4,):
        raise ValueError(f"Expected h = (h0, h1, h2, h3), 4 bone lengths, got shape {h.shape}")
    h0, h1, h2, h3 = h.tolist()
    d = np.deg2rad
    return KinematicChain(
        [
            Joint("root", None, (0, 0, 0), "zxy", dof_labels=("θ0", "φ0", "σ0")),
            Joint(
                "shoulder",
                "root",
                (0, h0, 0),
                "zxy",
                limits=ConeTwistLimit((0, 1, 0), d(100), -d(90), d(90)) if limits else None,
                dof_labels=("θ1", "φ1", "σ1"),
                offset_label="T(0, h0, 0)",
            ),
            Joint(
                "elbow",
                "shoulder",
                (0, h1, 0),
                "z",
                limits=[[0, d(150)]] if limits else None,
                dof_labels=("θ2",),
                offset_label="T(0, h1, 0)",
            ),
            Joint(
                "wrist",
                "elbow",
                (0, h2, 0),
                "zy",
                limits=[[-d(70), d(70)], [-d(30), d(30)]] if limits else None,
                dof_labels=("θ3", "φ3"),
                offset_label="T(0, h2, 0)",
            ),
            Joint("tip", "wrist", (h3, 0, 0), "", offset_label="T(h3, 0, 0)"),
        ],
        root_translation=True,
    )


def humanoid(limits: bool = True) -> KinematicChain:
    """A humanoid with the lecture's 3 translational + 48 rotational DOFs.

    y up, the figure faces +z, its left side is +x; lengths in metres, T-pose at
    zero angles. 27 joints, 22 of them with DOFs, plus 5 end sites:

    =====================================  =====  ====  ==============================
    joints                                 dofs   DOFs  note
    =====================================  =====  ====  ==============================
    pelvis (root)                          yxz    3     plus T(x0, y0, z0)
    spine_1, spine_2, spine_3              xzy    3×3   twist about the bone (y) last
    neck, head                             xzy    3×2
    clavicle_l, clavicle_r                 zy     2×2
    shoulder_l, shoulder_r                 zyx    3×2   cone 100° / twist ±85°
    elbow_l, elbow_r                       y      1×2   1-DOF hinge
    wrist_l, wrist_r                       zy     2×2   2-DOF
    hip_l, hip_r                           xzy    3×2
    knee_l, knee_r                         x      1×2   1-DOF hinge
    ankle_l, ankle_r                       xz     2×2
    toe_l, toe_r                           x      1×2
    head_end, hand_end_l/r, toe_end_l/r    --     0     end sites for drawing
    =====================================  =====  ====  ==============================

    3 + 9 + 6 + 4 + 6 + 2 + 4 + 6 + 2 + 4 + 2 = 48 rotational DOFs.

    Parameters
    ----------
    limits : bool, optional
        Whether to attach the joint limits (default ``True``): Euler ranges,
        and cone/twist limits on the shoulders; ``False`` leaves every joint
        unlimited.

    Returns
    -------
    KinematicChain
        27 joints, 3 translational + 48 rotational DOFs (``angles`` has shape (..., 48)).

    Examples
    --------
    >>> body = humanoid()
    >>> body.n_joints, body.n_dofs, body.n_total_dofs
    (27, 48, 51)
    """
    d = np.deg2rad

    def L(*ranges):
        return [list(map(d, r)) for r in ranges] if limits else None

    def cone(axis):
        return ConeTwistLimit(axis, d(100), -d(85), d(85)) if limits else None

    joints = [
        Joint("pelvis", None, (0, 0, 0), "yxz"),
        Joint("spine_1", "pelvis", (0, 0.10, 0), "xzy", L((-30, 45), (-25, 25), (-30, 30))),
        Joint("spine_2", "spine_1", (0, 0.12, 0), "xzy", L((-20, 30), (-20, 20), (-25, 25))),
        Joint("spine_3", "spine_2", (0, 0.12, 0), "xzy", L((-15, 25), (-15, 15), (-20, 20))),
        Joint("neck", "spine_3", (0, 0.16, 0), "xzy", L((-40, 50), (-35, 35), (-60, 60))),
        Joint("head", "neck", (0, 0.10, 0), "xzy", L((-30, 30), (-25, 25), (-30, 30))),
        Joint("head_end", "head", (0, 0.18, 0), ""),
    ]
    for side, sx in (("l", 1.0), ("r", -1.0)):
        # mirrored ranges: a rotation that moves the left limb outward moves the right one inward
        elbow = (-150, 0) if sx > 0 else (0, 150)
        joints += [
            Joint(
                f"clavicle_{side}",
                "spine_3",
                (0.02 * sx, 0.12, 0),
                "zy",
                L((-15, 30) if sx > 0 else (-30, 15), (-20, 20)),
            ),
            Joint(f"shoulder_{side}", f"clavicle_{side}", (0.16 * sx, 0, 0), "zyx", cone((sx, 0, 0))),
            Joint(f"elbow_{side}", f"shoulder_{side}", (0.28 * sx, 0, 0), "y", L(elbow)),
            Joint(
                f"wrist_{side}",
                f"elbow_{side}",
                (0.25 * sx, 0, 0),
                "zy",
                L((-70, 70), (-25, 35) if sx > 0 else (-35, 25)),
            ),
            Joint(f"hand_end_{side}", f"wrist_{side}", (0.18 * sx, 0, 0), ""),
        ]
    for side, sx in (("l", 1.0), ("r", -1.0)):
        joints += [
            Joint(
                f"hip_{side}",
                "pelvis",
                (0.09 * sx, -0.05, 0),
                "xzy",
                L((-120, 30), (-20, 45) if sx > 0 else (-45, 20), (-40, 40)),
            ),
            Joint(f"knee_{side}", f"hip_{side}", (0, -0.42, 0), "x", L((0, 150))),
            Joint(f"ankle_{side}", f"knee_{side}", (0, -0.42, 0), "xz", L((-40, 30), (-20, 20))),
            Joint(f"toe_{side}", f"ankle_{side}", (0, -0.07, 0.13), "x", L((-50, 30))),
            Joint(f"toe_end_{side}", f"toe_{side}", (0, 0, 0.05), ""),
        ]
    return KinematicChain(joints, root_translation=True)
