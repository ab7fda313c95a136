"""The exercise and the verdict of a check (SI units stated per exercise)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

__all__ = ["Exercise", "Verdict"]


@dataclass(frozen=True)
class Exercise:
    """A numeric exercise: how to compute the answer, its unit, the tolerance and a hint.

    Attributes
    ----------
    answer : callable
        Called without arguments, computes the answer, in ``unit``.
    unit : str
        Unit of the answer, e.g. ``"N/m"`` or ``"-"`` for a pure number.
    rtol : float
        Relative tolerance of a check [-].
    hint : str
        Shown when a checked value is not right.
    """

    answer: Callable[[], float]
    unit: str
    rtol: float
    hint: str


@dataclass(frozen=True)
class Verdict:
    """The outcome of :func:`check`; prints as one sentence.

    Attributes
    ----------
    exercise : str
        The exercise id.
    correct : bool
        Whether the value was right (also the verdict's truth value).
    message : str
        One sentence: the value with its unit, and the hint if it was not right.
    """

    exercise: str
    correct: bool
    message: str

    def __repr__(self) -> str:
        return self.message

    def __bool__(self) -> bool:
        return self.correct
