"""Kinematic chains: the model (:mod:`rotlib.kinematics`) and the presets (:mod:`rotlib.presets`), together.

The old module path: ``from rotlib.chain import Joint, KinematicChain, humanoid, lecture_arm``
keeps working. It sits above both (the presets build chains of the model), so
neither imports it.
"""

from .kinematics import ConeTwistLimit, Joint, KinematicChain, compose_terms  # noqa: F401
from .presets import humanoid, lecture_arm  # noqa: F401

__all__ = ["ConeTwistLimit", "Joint", "KinematicChain", "compose_terms", "lecture_arm", "humanoid"]
