"""The exercise and the verdict of a check (SI units stated per exercise)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

__all__ = ["Exercise", "Verdict"]


@dataclass(frozen=True)
class Exercise:
    """A numeric exercise: how to compute the answer, its unit, the tolerance and a hint."""

    answer: Callable[[], float]
    unit: str
    rtol: float
    hint: str


@dataclass(frozen=True)
class Verdict:
    """The outcome of :func:`check`; prints as one sentence."""

    exercise: str
    correct: bool
    message: str

    def __repr__(self) -> str:
        return self.message

    def __bool__(self) -> bool:
        return self.correct
