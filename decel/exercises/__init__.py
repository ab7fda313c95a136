"""Answer checkers for the book's exercises: ``decel.exercises.check("ch3-ex2", value)``.

Each chapter module of this package defines ``EXERCISES``, a dict ``id -> Exercise``; the
book's registry (:mod:`decel.chapters`) names each chapter's module, and
:func:`chapter_modules` gives them in the book's order. An exercise's answer is *computed*
by ``decel`` when a student checks a value, so no answer is written in the book's sources,
student edition included.
"""

from __future__ import annotations

import math
from types import ModuleType

from decel import chapters
from decel.exercises import (
    calibration,
    concrete,
    contact,
    coupled_model,
    cushions,
    design,
    energy_balance,
    exact_solutions,
    ground_types,
    interactive,
    introduction,
    linearization,
    phase_locking,
    project,
    shell_modes,
    suspension,
)
from decel.exercises.base import Exercise, Verdict

__all__ = ["Exercise", "Verdict", "check", "known", "chapter_modules"]

#: every exercise module of the package (the book's registry orders them)
_MODULES = (calibration, concrete, contact, coupled_model, cushions, design, energy_balance,
            exact_solutions, ground_types, interactive, introduction, linearization,
            phase_locking, project, shell_modes, suspension)


def chapter_modules() -> tuple[ModuleType, ...]:
    """The exercise modules of the book's chapters, in the book's order.

    Returns
    -------
    tuple of module
        The module named by the ``exercises`` field of each entry of
        ``decel/chapters.toml`` that has one (:func:`decel.chapters.modules`); each defines
        ``EXERCISES``.
    """
    return chapters.modules("exercises", _MODULES)


def _registry() -> dict[str, Exercise]:
    out: dict[str, Exercise] = {}
    for mod in chapter_modules():
        for key, ex in mod.EXERCISES.items():
            if key in out:
                raise ValueError(f"exercise id {key!r} is defined twice")
            out[key] = ex
    return out


def known() -> list[str]:
    """Ids of every exercise with a checker.

    Returns
    -------
    list of str
        The exercise ids of every chapter of :func:`chapter_modules`, sorted.
    """
    return sorted(_registry())


def check(exercise: str, value: float) -> Verdict:
    """Say whether ``value`` answers ``exercise`` (within its tolerance), with a hint if not.

    Parameters
    ----------
    exercise : str
        The exercise id (see :func:`known`), e.g. ``"concrete-ex1"``.
    value : float
        The proposed answer, finite, in the exercise's unit (``Exercise.unit``, named in the
        verdict's message).

    Returns
    -------
    Verdict
        Correct if ``|value - answer| <= rtol |answer|`` with the exercise's relative
        tolerance ``rtol`` [-]; its message repeats the value and, if it is not right, gives
        the hint.

    Examples
    --------
    >>> check("no-such-exercise", 1.0)
    Traceback (most recent call last):
    ...
    ValueError: exercise 'no-such-exercise': unknown; see decel.exercises.known()
    """
    reg = _registry()
    if exercise not in reg:
        raise ValueError(f"exercise {exercise!r}: unknown; see decel.exercises.known()")
    ex = reg[exercise]
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"value = {value!r}: must be a number in {ex.unit}") from None
    if not math.isfinite(x):
        raise ValueError(f"value [{ex.unit}] = {value!r}: must be finite")
    target = float(ex.answer())
    ok = abs(x - target) <= ex.rtol * abs(target)
    shown = f"{x:.4g}" if ex.unit == "-" else f"{x:.4g} {ex.unit}"  # a pure number: no unit
    if ok:
        return Verdict(exercise, True, f"{exercise}: right ({shown}).")
    return Verdict(exercise, False, f"{exercise}: not yet ({shown}). Hint: {ex.hint}")
