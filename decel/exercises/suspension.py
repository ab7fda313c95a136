"""Answer checkers of the chapter "The payload suspension" (book/suspension.ipynb).

Every answer is computed by :mod:`decel.springs` when a student checks a value; the
parameters of each exercise are named constants here and are quoted in the exercise text.

Examples
--------
>>> from decel.exercises import check
>>> check("suspension-ex3", 0.0).correct
False
"""

from __future__ import annotations

from decel import springs
from decel.exercises.base import Exercise

__all__ = ["EXERCISES", "EX2_PARAMS", "EX3_PARAMS"]

#: exercise 2: a payload on springs without pretension (k [N/m], m [kg], l0 = l1 [m])
EX2_PARAMS = {"k": 500.0, "m": 0.3, "l0": 0.07, "l1": 0.07}
#: exercise 3: a pretensioned suspension (k [N/m], m [kg], l0 [m], l1 [m])
EX3_PARAMS = {"k": 900.0, "m": 0.6, "l0": 0.08, "l1": 0.085}

_RTOL_LIMIT = 0.005  # accepted relative error of the small-load limit [-]
_RTOL_ROOT = 0.002  # accepted relative error of z_eq [-]


def _ex2_answer() -> float:
    """Small-load (cubic) limit of ``z_eq`` [m] for :data:`EX2_PARAMS`."""
    return springs.equilibrium_small_limits(**EX2_PARAMS)[1]


def _ex3_answer() -> float:
    """Exact ``z_eq`` [m] for :data:`EX3_PARAMS`."""
    return springs.equilibrium(**EX3_PARAMS)


EXERCISES = {
    "suspension-ex2": Exercise(
        answer=_ex2_answer, unit="m", rtol=_RTOL_LIMIT,
        hint="with l1 = l0 the linear term vanishes: balance -2 k z^3 / l0^2 against m g; "
             "z_eq is negative (below the centre) and given in metres.",
    ),
    "suspension-ex3": Exercise(
        answer=_ex3_answer, unit="m", rtol=_RTOL_ROOT,
        hint="solve f(z) = +m g (not -m g) for z < 0, e.g. with a bracketing root finder on "
             "[-(m g / 4k + l0), 0]; if you squared, keep the root that satisfies f = m g.",
    ),
}
