"""Whether Play is recording a view's frames right now (see :mod:`rotlib.viz.animation`).

A flag of its own, with no pythreejs import, so that the ipywidgets-only parts
(readouts, plots) can skip work that is not part of the clip three.js plays:
they are drawn again when the recording ends.
"""

#: The flag, true while bake records; a list so that animation.py's assignment reaches every reader.
RECORDING = [False]


def recording() -> bool:
    """True while :func:`rotlib.viz.animation.bake` records frames."""
    return RECORDING[0]
