"""Answer checkers of the chapter "Is it worth it?" (book/cushions.ipynb).

Examples
--------
>>> round(EXERCISES["cushions-ex1"].answer(), 3)
10.813
"""

from __future__ import annotations

from decel.constants import G
from decel.contact.liner import strike
from decel.exercises.base import Exercise

__all__ = ["EXERCISES", "EX1_SPEED", "EX1_STROKE", "EX2_MASS", "EX2_SPEED", "EX2_LIMIT",
           "EX2_STRESS", "EX2_USE"]

EX1_SPEED = 7.6  # exercise 1: a capsule's touchdown speed [m/s]
EX1_STROKE = 0.3  # exercise 1: its stroke [m]
EX2_MASS = 1000.0  # exercise 2: the load [kg]
EX2_SPEED = 8.7  # exercise 2: its touchdown speed [m/s]
EX2_LIMIT = 20.0  # exercise 2: the peak force over weight allowed [-]
EX2_STRESS = 2.0e5  # exercise 2: the honeycomb's crush stress [Pa]
EX2_USE = 0.75  # exercise 2: its usable share of the thickness [-]
_STIFF = 1e12  # an all but rigid honeycomb elastically [N/m]


def _ex1() -> float:
    """``G_min = 1 + v^2 / (2 g S)`` [-] for the capsule."""
    return 1.0 + EX1_SPEED**2 / (2.0 * G * EX1_STROKE)


def _ex2() -> float:
    """The honeycomb's thickness [m]: area for the limit, crush of the strike over its
    usable share."""
    area = EX2_LIMIT * EX2_MASS * G / EX2_STRESS
    s = strike(EX2_MASS, EX2_SPEED, stress=EX2_STRESS, area=area, thickness=1e3,
               densification=EX2_USE, stiffness=_STIFF)
    return s.crush / EX2_USE


EXERCISES = {
    "cushions-ex1": Exercise(answer=_ex1, unit="-", rtol=1e-3,
                             hint="1 + v^2 / (2 g S) with v = 7.6 m/s, S = 0.3 m"),
    "cushions-ex2": Exercise(answer=_ex2, unit="m", rtol=0.01,
                             hint="area = 20 m g / sigma; crush = (v^2 / 2 + g x) m / "
                                  "(sigma A - m g); thickness = crush / 0.75"),
}
