"""Solving the model: the Dormand-Prince stepper, one drop, and many drops.

- :mod:`decel.solvers.stepper`: an explicit Dormand-Prince 5(4) integrator of one smooth
  segment with guard events (the same method and step control as scipy's ``RK45``);
- :mod:`decel.solvers.drop`: :func:`simulate`, the event-driven integration of one drop, and
  its :class:`DropResult`;
- :mod:`decel.solvers.peaks`: refinement of the peak accelerations between steps;
- :mod:`decel.solvers.sweeps`: :func:`sweep` and :func:`sweep_points`, many drops at once on
  the batched engine (:mod:`decel.solvers.batch`).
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
