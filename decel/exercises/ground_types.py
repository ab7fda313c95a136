"""Answer checkers of the chapter "Ground types" (book/ground_types.ipynb).

Every answer is computed on demand with :mod:`decel.paper.grounds` and :func:`decel.simulate` from
the inputs stated in the exercise; no result is written here.

Examples
--------
>>> from decel.exercises import check
>>> bool(check("ground_types-ex1", EXERCISES["ground_types-ex1"].answer()))
True
"""

from __future__ import annotations

import numpy as np

from decel.constants import G
from decel.exercises.base import Exercise
from decel.paper.grounds import (
    TABLE_SYNCHRONISM,
    Ground,
    default_base,
    drag_coefficient,
    ground,
    on_ground,
    series_scale,
    synchronism_table,
)
from decel.solvers.drop import simulate

__all__ = ["EXERCISES", "EX1_RATIO", "EX1_POWER", "EX2_SCALE", "EX2_V0"]

EX1_RATIO = 8.0  # ground coefficient over the container's, exercise 1 [-]
EX1_POWER = 1.5  # power of the contact law (Hertz), exercise 1 [-]
EX2_SCALE = 0.25  # stiffness scale of the ground of exercise 2 [-]
EX2_V0 = 10.0  # impact speed of exercise 2 [m/s]
_EX2_T_END = 0.05  # long enough for the first contact of exercise 2 [s]


def _ex1() -> float:

    return series_scale(k_container=1.0, k_ground=EX1_RATIO, p=EX1_POWER)


def ex2_params():
    """The drop of exercise 2: the concrete-2m container, empty, linear contact ``K`` only,
    no damping, at ``EX2_V0``, on a ground of scale ``EX2_SCALE``."""

    base = default_base().replace(payload=False, a=0.0, b=0.0, c=0.0, A=0.0, Delta=0.0,
                                  V0=EX2_V0)
    return on_ground(base, Ground(name="sand", stiffness_scale=EX2_SCALE))


def _ex2() -> float:

    return simulate(ex2_params(), t_end=_EX2_T_END).peak_container_acceleration / G


def _ex3() -> float:

    return drag_coefficient(ground("water").drag, R=default_base().L0)


def _ex4() -> float:

    return float(np.sum(np.sign(synchronism_table()) == np.sign(TABLE_SYNCHRONISM)))


EXERCISES = {
    "ground_types-ex1": Exercise(answer=_ex1, unit="-", rtol=0.01, hint=(
        "In series both springs carry the same force F; add the two deflections "
        "(F/k)^(1/p) and solve for F.")),
    "ground_types-ex2": Exercise(answer=_ex2, unit="g", rtol=0.01, hint=(
        "Energy: (1/2) M V0^2 + M g e = (1/2) s K e^2 at the deepest point; the peak "
        "acceleration is s K e / M - g.")),
    "ground_types-ex3": Exercise(answer=_ex3, unit="-", rtol=0.01, hint=(
        "Equate the fitted drag B with (1/2) rho_w C pi R^2, R = L0 of the base.")),
    "ground_types-ex4": Exercise(answer=_ex4, unit="cells", rtol=0.01, hint=(
        "Compare np.sign of decel.paper.grounds.synchronism_table() with the printed table.")),
}
