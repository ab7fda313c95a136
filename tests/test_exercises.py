"""The exercise checkers (decel.exercises): every exercise of the book, one set of checks.

A checker compares a student's value with the answer computed by ``decel``. What can go wrong,
and is tested here for every exercise: the answer is not a finite number, the tolerance is so
wide that a wrong value passes (off by three tolerances, the wrong sign), no hint is given, an
exercise used in the book has no checker, or a checker is used by no page.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import pytest

from decel.exercises import chapter_modules, check, known
from decel.exercises.base import Exercise

ROOT = Path(__file__).resolve().parents[1]
IDS = known()


def _exercise(key: str) -> Exercise:
    return next(mod.EXERCISES[key] for mod in chapter_modules() if key in mod.EXERCISES)


@pytest.mark.parametrize("key", IDS)
def test_answer_is_finite_and_tolerance_is_tight(key):
    ex = _exercise(key)
    answer = float(ex.answer())
    assert math.isfinite(answer) and answer != 0.0
    assert 0.0 < ex.rtol <= 0.05, f"{key}: tolerance {ex.rtol} lets a rough guess pass"
    assert ex.unit and ex.hint


@pytest.mark.parametrize("key", IDS)
def test_checker_rejects_values_off_by_three_tolerances_or_of_the_wrong_sign(key):
    ex = _exercise(key)
    answer = float(ex.answer())
    assert check(key, answer)  # the computed answer itself (and the same value once more)
    for wrong in (answer * (1.0 + 3.0 * ex.rtol), answer * (1.0 - 3.0 * ex.rtol), -answer):
        verdict = check(key, wrong)
        assert not verdict, f"{key}: {wrong!r} accepted"
        assert "Hint" in repr(verdict)


def test_checker_rejects_bad_values():
    key = IDS[0]
    for bad in ("x", float("nan"), None):
        with pytest.raises(ValueError, match="value"):
            check(key, bad)


def _ids_used_in_the_book() -> set[str]:
    used = set()
    for nb in (ROOT / "book").glob("*.ipynb"):
        for cell in json.loads(nb.read_text(encoding="utf8"))["cells"]:
            used |= set(re.findall(r"check\(\s*\"([\w-]+)\"", "".join(cell["source"])))
    return used


def test_every_checker_is_used_and_every_used_id_has_a_checker():
    used = _ids_used_in_the_book()
    assert used - set(IDS) == set(), "ids checked in the book without a checker"
    assert set(IDS) - used == set(), "checkers no page uses"


def test_a_pure_number_is_shown_without_a_unit():
    """The verdict prints a dimensionless answer as a bare number ("(3.527)", not "(3.527 -)");
    an answer with a unit keeps it."""
    from decel.exercises import _registry, check

    reg = _registry()
    pure = next(k for k, ex in reg.items() if ex.unit == "-")
    dimensional = next(k for k, ex in reg.items() if ex.unit not in ("-", ""))
    message = check(pure, 1.0).message
    assert "(1)" in message and " -)" not in message, message
    assert f"(1 {reg[dimensional].unit})" in check(dimensional, 1.0).message
