"""Answer checkers of the page "Interactive figures" (book/interactive.ipynb).

Every answer is computed by decel when a student checks a value; the parameters of each
exercise are named constants here and are quoted in the exercise text.

Examples
--------
>>> EXERCISES["interactive-ex1"].answer() > 0.0
True
"""

from __future__ import annotations

from decel import springs
from decel.constants import G
from decel.exercises.base import Exercise
from decel.paper.presets import PRESETS as presets
from decel.solvers import simulate

__all__ = ["EXERCISES", "EX1_SPRINGS", "EX2_K", "EX2_T_END"]

#: exercise 1: the suspension of the animation (k [N/m], l0 [m]) at pretension l1/l0 = 1.3
EX1_SPRINGS = {"k": 1200.0, "l0": 0.09, "l1": 0.09 * 1.3}
EX2_K = 2000.0  # exercise 2: spring stiffness [N/m] of the energy-balance drop
EX2_T_END = 0.15  # exercise 2: simulated time [s] (the sweep's)


def _ex1_answer() -> float:
    """Linear stiffness ``k1 = -f'(0)`` [N/m] of :data:`EX1_SPRINGS`."""
    return float(-springs.force_derivative(0.0, **EX1_SPRINGS))


def _ex2_answer() -> float:
    """Peak payload acceleration [g] of the energy-balance drop with k = :data:`EX2_K`."""
    r = simulate(presets["energy-balance"].replace(k=EX2_K), t_end=EX2_T_END)
    return r.peak_payload_acceleration / G


EXERCISES = {
    "interactive-ex1": Exercise(
        answer=_ex1_answer, unit="N/m", rtol=0.005,
        hint="differentiate f(z) at z = 0, or take the z term of its series"),
    "interactive-ex2": Exercise(
        answer=_ex2_answer, unit="g", rtol=0.01,
        hint="decel.simulate on presets['energy-balance'].replace(k=...) over 0.15 s, "
             "peak_payload_acceleration / G"),
}
