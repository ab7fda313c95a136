"""Answer checkers of the chapter "Exact solutions of the impact oscillators".

The shell is the paper's, as printed (:data:`decel.paper.presets.PRINTED_SHELL`), with the 4 kg
container of Fig. "pingpongmodel". Answers are computed by :mod:`decel.exact` when checked.

- ``exact_solutions-ex2``: time [s] from touch-down (``Z = 0``, speed ``V0 = 0.2 m/s``) to the
  largest phase-I deflection (which stays below ``e_c`` at this speed);
- ``exact_solutions-ex4``: local exponent ``p = d ln T / d ln Z0`` [-] of the period of the
  symmetric oscillator at the amplitude ``Z0 = 2 e_c``.

Examples
--------
>>> from decel.exercises import check
>>> bool(check("exact_solutions-ex2", 1.0))
False
"""

from __future__ import annotations

import math

from decel import contact, exact
from decel.exercises.base import Exercise
from decel.paper.presets import PRINTED_SHELL

__all__ = ["EXERCISES", "MASS", "SPEED", "AMPLITUDE_FACTOR", "shell"]

MASS = 4.0  # container mass of Fig. "pingpongmodel" [kg]
SPEED = 0.2  # impact speed of exercise 2 [m/s]
AMPLITUDE_FACTOR = 2.0  # amplitude of exercise 4 in units of e_c [-]
_STEP = 1e-4  # relative step of the log-derivative of exercise 4 [-]


def shell() -> dict[str, float]:
    """``a`` [N/m^(1/2)], ``b`` [N/m^2], ``c`` [N], ``e_c`` [m] of the printed shell.

    Returns
    -------
    dict of str to float
        ``{"a": [N/m^(1/2)], "b": [N/m^2], "c": [N], "e_c": [m]}`` of
        :func:`decel.contact.force_coefficients` and :func:`decel.contact.critical_deflection`.
    """
    s = PRINTED_SHELL
    a, b, c = contact.force_coefficients(E=s["E"], h=s["h"], R=s["R"], nu=s["nu"])
    return {"a": a, "b": b, "c": c, "e_c": contact.critical_deflection(h=s["h"], nu=s["nu"])}


def _time_to_max() -> float:
    k = shell()
    zmax = exact.phase1_max_deflection(a=k["a"], b=k["b"], m=MASS, V0=SPEED)
    return exact.phase1_time(zmax, a=k["a"], b=k["b"], m=MASS, V0=SPEED)


def _period_exponent() -> float:
    k = shell()
    A = AMPLITUDE_FACTOR * k["e_c"]
    up = exact.period(A * (1 + _STEP), m=MASS, **k)
    down = exact.period(A * (1 - _STEP), m=MASS, **k)
    return math.log(up / down) / math.log((1 + _STEP) / (1 - _STEP))


EXERCISES = {
    "exact_solutions-ex2": Exercise(
        answer=_time_to_max, unit="s", rtol=1e-3,
        hint="Z_max = Q1^(-2/3); at Z_max the Appell series converges badly: use the Gauss "
             "2F1 form of the quarter time, or quadrature with z = Z_max - s^2."),
    "exact_solutions-ex4": Exercise(
        answer=_period_exponent, unit="-", rtol=0.02,
        hint="T = 4 x (time from 0 to Z0 at the speed that stops at Z0); take "
             "ln(T(Z0 (1+d)) / T(Z0 (1-d))) / ln((1+d)/(1-d)) with a small d."),
}
