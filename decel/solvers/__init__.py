"""Solving the model: the Dormand-Prince stepper, one drop, and many drops.

- :mod:`decel.solvers.stepper`: the compiled Dormand-Prince 5(4) step, its dense output and
  the location of events on it (the method and step control of scipy's ``RK45``);
- :mod:`decel.solvers.drop`: :func:`simulate`, the event-driven integration of one drop, and
  its :class:`DropResult`;
- :mod:`decel.solvers.peaks`: refinement of the peak accelerations between steps;
- :mod:`decel.solvers.sweeps`: :func:`sweep` and :func:`sweep_points`, many drops at once on
  the compiled kernel (:mod:`decel.solvers.kernel`);
- :mod:`decel.solvers.kernel`: the compiled drivers of the event-driven algorithm, for one
  drop and for many (threads over the cores, or chunks on any executor);
- :mod:`decel.solvers.settings`: the solver's vocabularies (events, statuses) and constants;
- :mod:`decel.solvers.naive`: plain ``solve_ivp`` with ``sign()`` terms, for comparison.
"""

from __future__ import annotations

from decel.solvers.drop import (
    DropResult,
    Event,
    Segment,
    initial_state,
    simulate,
)
from decel.solvers.stepper import SolverError
from decel.solvers.sweeps import (
    SweepResult,
    sweep,
    sweep_points,
)

__all__ = [
    "SolverError",
    "simulate",
    "DropResult",
    "Segment",
    "Event",
    "initial_state",
    "sweep",
    "sweep_points",
    "SweepResult",
]
