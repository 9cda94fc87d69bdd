"""Self-check exercises for the lecture notebooks.

One module per notebook (``rotlib.exercises.nb03`` for notebook 03, ...). Each
exercise has a ``check_<name>(answer)`` function that returns a
:class:`Feedback`, which prints as a short helpful message in the notebook: what
was expected, what came back and a hint, never just ``False``. Each module also
carries its reference solutions (``solution_<name>()``) so the tests can prove
that the right answer passes and typical wrong answers get a useful message.

Notebooks import these lazily (``from rotlib.exercises import nb03``); ``import
rotlib`` does not load them.
"""

from ._core import Feedback, check_array, check_choice, check_rotation, not_answered, parse_numbers  # noqa: F401
