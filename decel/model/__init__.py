"""The coupled container-payload model: parameters, equations, events, energy, linearization.

- :mod:`decel.model.params`: :class:`DropParams`, the frozen parameters of one drop (SI);
- :mod:`decel.model.equations`: pure right-hand sides ``rhs(t, y, p, mode, variant)`` in the
  variants ``"paper"`` (as printed) and ``"consistent"``;
- :mod:`decel.model.layout`: the named layouts (state, parameter record, mode, outputs);
- :mod:`decel.model.events`: the one event table (guards and switches);
- :mod:`decel.model.energy`: the energy budget whose terms close;
- :mod:`decel.model.synchrony`: the paper's synchronism integral;
- :mod:`decel.model.linearize`: equilibrium, Jacobian and characteristic polynomials.

The solvers (:mod:`decel.solvers`) integrate these; nothing here integrates.
"""

from __future__ import annotations

from decel.model.energy import (
    DISSIPATION_KEYS,
    budget,
    shell_energy,
)
from decel.model.equations import (
    N_STATE,
    VARIANTS,
    Forces,
    Mode,
    contact_elastic,
    forces,
    rhs,
)
from decel.model.events import (
    EVENT_KINDS,
    EventKind,
    guards,
    sign,
    switch,
)
from decel.model.layout import State, param_record
from decel.model.params import (
    UNITS,
    DropParams,
    impact_speed,
)
from decel.model.synchrony import (
    Z_RESOLUTION,
    synchronism,
)

__all__ = [
    "DropParams",
    "impact_speed",
    "UNITS",
    "Mode",
    "Forces",
    "VARIANTS",
    "N_STATE",
    "forces",
    "rhs",
    "contact_elastic",
    "guards",
    "switch",
    "sign",
    "EventKind",
    "State",
    "param_record",
    "EVENT_KINDS",
    "DISSIPATION_KEYS",
    "shell_energy",
    "budget",
    "synchronism",
    "Z_RESOLUTION",
]
