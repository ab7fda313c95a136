"""Answer checkers of the chapter "Contact energy and the phase transition" (book/contact.ipynb).

Every answer is computed on demand with :mod:`decel.contact` and :mod:`decel.exact` from the
inputs stated in the exercise; no result is written here.

Examples
--------
>>> from decel.exercises import check
>>> bool(check("contact-ex1", EXERCISES["contact-ex1"].answer()))
True
"""

from __future__ import annotations

import math

from decel.contact import (
    critical_deflection,
    critical_ratio,
    crossover_deflection,
    force,
    force_coefficients,
)
from decel.exact import period
from decel.exercises.base import Exercise
from decel.paper.presets import PRINTED_SHELL

__all__ = ["EXERCISES", "BALL", "NU_EX1", "M_CONTAINER", "E_PROBE", "F_PRINTED", "T_PRINTED"]

NU_EX1 = 0.3  # Poisson ratio of exercise 1 [-]
#: exercise 2: a 40 mm table-tennis ball (radius [m], wall [m], modulus [Pa], Poisson ratio [-])
BALL = {"R": 0.020, "h": 0.4e-3, "E": 2.4e9, "nu": 0.4}
M_CONTAINER = 4.0  # container mass of the paper's Fig. "pingpongmodel" example [kg]
E_PROBE = 0.008  # deflection of the printed 465 N and 33.2 ms statements [m]
F_PRINTED = 465.0  # printed peak force at E_PROBE [N]
T_PRINTED = 33.2e-3  # printed oscillation period at E_PROBE [s]


def _printed_shell(E: float | None = None) -> dict[str, float]:
    """a, b, c, e_c of the printed shell, with another modulus E [Pa] if given."""
    s = PRINTED_SHELL
    a, b, c = force_coefficients(E=s["E"] if E is None else E, h=s["h"], R=s["R"], nu=s["nu"])
    return {"a": a, "b": b, "c": c, "e_c": critical_deflection(h=s["h"], nu=s["nu"])}


def _ex2_crossover_mm() -> float:
    a, b, _ = force_coefficients(E=BALL["E"], h=BALL["h"], R=BALL["R"], nu=BALL["nu"])
    return 1e3 * crossover_deflection(a=a, b=b)


def _ex3_relative_drop_percent() -> float:
    k = _printed_shell()
    before = float(force(k["e_c"], **k))                        # phase-I side of e_c [N]
    after = 4.0 * k["a"] * math.sqrt(k["e_c"]) + k["c"]          # phase-II side of e_c [N]
    return 100.0 * (before - after) / before


def _ex4_mass_kg() -> float:
    k = _printed_shell()
    e_force = PRINTED_SHELL["E"] * F_PRINTED / float(force(E_PROBE, **k))  # F is linear in E
    t = period(E_PROBE, m=M_CONTAINER, **_printed_shell(e_force))
    return M_CONTAINER * (T_PRINTED / t) ** 2                   # T ~ sqrt(m)


EXERCISES = {
    "contact-ex1": Exercise(
        answer=lambda: critical_ratio(NU_EX1), unit="-", rtol=0.002,
        hint="divide U_I - U_II by pi E h^3 e / (144 R), put e = s h, and solve "
             "s^2 - (72/(5X)) sqrt(s) - 1 = 0 with X = (60 (1 - nu^2)^5)^(1/4) at nu = 0.3"),
    "contact-ex2": Exercise(
        answer=_ex2_crossover_mm, unit="mm", rtol=0.01,
        hint="e_x = (a/b)^(2/3); E and R cancel in a/b, so e_x/h depends on nu alone"),
    "contact-ex3": Exercise(
        answer=_ex3_relative_drop_percent, unit="%", rtol=0.01,
        hint="(F_I - F_II)/F_I at e_c = (3 a sqrt(e_c) + 2 c) / (a sqrt(e_c) + b e_c^2); "
             "write e_c = s h and every term scales as E h^3 / R"),
    "contact-ex4": Exercise(
        answer=_ex4_mass_kg, unit="kg", rtol=0.02,
        hint="first the E that gives 465 N at 8 mm (F is linear in E), then the period at that "
             "E for 4 kg, then use T ~ sqrt(m/E)"),
}
