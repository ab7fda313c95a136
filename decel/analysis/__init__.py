"""Analysis of computed drops: impact phases, phase locking, ground models, dissipation rates.

- :mod:`decel.analysis.phases`: phases I-IV, bounces, payload oscillations, wall contact;
- :mod:`decel.analysis.locking`: phase-locking measures of a drop and of a sweep;
- :mod:`decel.analysis.ground`: the project's own ground models (concrete, grass, sand, water);
- :mod:`decel.analysis.dissipation`: the power of every loss channel along a drop.
"""

from __future__ import annotations

__all__ = [
]
