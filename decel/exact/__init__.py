"""Exact solutions of the undamped contact oscillators of the container (mpmath).

``Z`` [m] is the deflection of the shell (>= 0); with the force magnitudes of
:mod:`decel.contact`, phase I is ``m Z'' = -(a sqrt(Z) + b Z^2)`` from ``Z(0) = 0``,
``Z'(0) = V0`` (Appell F1, :mod:`decel.exact.phase1`), phase II ``m Z'' = -(4 a sqrt(Z) + c)``
entered at ``Z = Zc`` with speed ``Vc`` (elliptic integrals, :mod:`decel.exact.phase2`);
the derivations and the paper's printed slips are in those modules' docstrings. The
symmetric oscillator of Fig. "pingpongmodel" is in :mod:`decel.exact.oscillator`, the
quadrature reference in :mod:`decel.exact.quadrature`.
"""

from __future__ import annotations

from decel.exact.oscillator import (
    oscillation,
    period,
    shell_potential,
    shell_potential_mp,
)
from decel.exact.phase1 import (
    phase1_max_deflection,
    phase1_time,
    phase1_time_printed,
)
from decel.exact.phase2 import (
    phase2_max_deflection,
    phase2_time,
    phase2_time_printed,
)
from decel.exact.quadrature import (
    time_quad,
)

__all__ = [
    "phase1_max_deflection",
    "phase1_time",
    "phase1_time_printed",
    "phase2_max_deflection",
    "phase2_time",
    "phase2_time_printed",
    "shell_potential",
    "shell_potential_mp",
    "period",
    "oscillation",
    "time_quad",
]
