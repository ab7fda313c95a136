"""Phase locking of container and payload: measures of opposition over the first oscillation.

The measures on sampled series (ridge times, zero-lag correlation, the container's first
contact and the payload's first oscillation) and their definitions are in
:mod:`decel.analysis.locking.measures`; their application to a drop and to a sweep in
:mod:`decel.analysis.locking.sweeps`. The paper's contour panels are in
:mod:`decel.paper.contours`.
"""

from __future__ import annotations

from decel.analysis.locking.measures import (
    Z_RESOLUTION,
    correlation,
    first_contact,
    first_oscillation,
    ridge_time,
)
from decel.analysis.locking.sweeps import (
    Locking,
    drop_locking,
    sweep_locking,
)

__all__ = [
    "correlation",
    "ridge_time",
    "first_contact",
    "first_oscillation",
    "Z_RESOLUTION",
    "Locking",
    "drop_locking",
    "sweep_locking",
]
