"""The payload suspension: four springs of stiffness ``k`` [N/m] and rest length ``l0`` [m].

- :mod:`decel.springs.static`: the force ``f(z)``, its series, potential, the equilibrium
  from the quartic, the linear stiffness and the printed approximations;
- :mod:`decel.springs.oscillation`: the free oscillation (periods, time integrals, harmonic
  balance, the printed frequency).

Their docstrings give the formulas; this face exports their public names.

Examples
--------
>>> from decel import springs
>>> round(springs.equilibrium(k=1200.0, m=0.5, l0=0.09, l1=0.09), 4)
-0.026
"""

from __future__ import annotations

from decel.springs.oscillation import (
    amplitude_from_speed,
    frequency_printed,
    harmonic_balance_frequency,
    period,
    period_from_speed,
    time_integral,
    time_integral_printed,
)
from decel.springs.static import (
    equilibrium,
    equilibrium_printed,
    equilibrium_small_limits,
    force,
    force_derivative,
    force_series_coefficients,
    linear_stiffness,
    potential,
    quartic_coefficients,
)

__all__ = [
    "force",
    "force_derivative",
    "potential",
    "force_series_coefficients",
    "quartic_coefficients",
    "equilibrium",
    "linear_stiffness",
    "equilibrium_printed",
    "equilibrium_small_limits",
    "amplitude_from_speed",
    "period",
    "period_from_speed",
    "time_integral",
    "time_integral_printed",
    "harmonic_balance_frequency",
    "frequency_printed",
]
