"""Solving the model: the Dormand-Prince stepper, one drop, and many drops.

- :mod:`decel.solvers.stepper`: an explicit Dormand-Prince 5(4) integrator of one smooth
  segment with guard events (the same method and step control as scipy's ``RK45``);
- :mod:`decel.solvers.drop`: :func:`simulate`, the event-driven integration of one drop, and
  its :class:`DropResult`;
- :mod:`decel.solvers.peaks`: refinement of the peak accelerations between steps;
- :mod:`decel.solvers.sweeps`: :func:`sweep` and :func:`sweep_points`, many drops at once on
  the compiled kernel (:mod:`decel.solvers.kernel`);
- :mod:`decel.solvers.kernel`: the same event-driven algorithm compiled with numba, for one
  drop and for many (threads over the cores, or chunks on any executor);
- :mod:`decel.solvers.settings`: the contract of both paths (parameter order, event and
  status vocabularies, solver constants);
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
from decel.solvers.stepper import (
    SegmentResult,
    SolverError,
    integrate_segment,
)
from decel.solvers.sweeps import (
    SweepResult,
    sweep,
    sweep_points,
)

__all__ = [
    "SolverError",
    "integrate_segment",
    "SegmentResult",
    "simulate",
    "DropResult",
    "Segment",
    "Event",
    "initial_state",
    "sweep",
    "sweep_points",
    "SweepResult",
]
