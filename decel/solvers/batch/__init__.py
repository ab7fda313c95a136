"""The batched engine: many drops as vectorized lanes of the algorithm of :func:`decel.simulate`.

- :mod:`decel.solvers.batch.model`: the right-hand side over lanes (:class:`LaneParams`);
- :mod:`decel.solvers.batch.stepper`: the vectorized Dormand-Prince step;
- :mod:`decel.solvers.batch.events`: guards and switches over lanes;
- :mod:`decel.solvers.batch.peaks`: the peak refinement over lanes;
- :mod:`decel.solvers.batch.lanes`: :func:`run_lanes`, the engine behind :func:`decel.sweep`.
"""

from __future__ import annotations

from decel.solvers.batch.lanes import (
    run_lanes,
)
from decel.solvers.batch.model import (
    LaneParams,
)

__all__ = [
    "run_lanes",
    "LaneParams",
]
