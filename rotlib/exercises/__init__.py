"""Self-check exercises for the lecture notebooks.

One module per notebook (``rotlib.exercises.nb03`` for notebook 03, ...). Each
exercise has a ``check_<name>(answer)`` function that returns a
:class:`Feedback`, which prints as a short helpful message in the notebook: what
is wrong and a hint, never the expected answer and never just ``False``. Each
module also carries its reference solutions (``solution_<name>()``), shown to
a student only on request (``nb07.solution("slerp_quarter")``), so the tests
can prove that the right answer passes and typical wrong answers get a
useful message. Labs (``check_function``) test a student's function on many
inputs against rotlib. Each module declares its exercises as data (:class:`Exercise`, :class:`Lab`);
see :mod:`rotlib.exercises._core` for the rules.

Notebooks import these lazily (``from rotlib.exercises import nb03``); ``import
rotlib`` does not load them.
"""

from ._core import (  # noqa: F401
    Exercise,
    Feedback,
    Lab,
    Mistake,
    Note,
    check_array,
    check_choice,
    check_function,
    check_rotation,
    diagnose,
    not_answered,
    parse_number,
    parse_numbers,
    parse_scalar,
    refuse_lab_answer,
    predict,
    random_axis_angles,
    random_quaternions,
    solution_of,
    to_array,
)
