"""Container-ground contact: the law the paper prints, and the elastic shell it stands for.

- :mod:`decel.contact.printed`: the energies printed in Lyons et al. (2014) after Pauchard
  and Rica (1998), their coefficients ``a``, ``b``, ``c`` and critical deflection ``e_c``;
- :mod:`decel.contact.elastic`: the force-deflection curve of a thin elastic spherical shell
  pressed on a rigid plane, computed by an axisymmetric large-rotation shell model on its two
  branches (flattened and inverted), its inversion deflection, Reissner's small-deflection
  limit, and the tabulated curve the drop engine runs (``ground_law="table"``);
- :mod:`decel.contact.wall`: the payload-wall strike set by a measurable coefficient of
  restitution (the default wall law), and the book's earlier Hunt-Crossley law as a named
  entry.
"""

from __future__ import annotations

from decel.contact.elastic import (
    ShellCurve,
    elastic_ground_table,
    inversion_deflection,
    reissner_stiffness,
    shell_curve,
    universal_curve,
)
from decel.contact.liner import LinerStrike, strike
from decel.contact.printed import (
    critical_deflection,
    critical_ratio,
    crossover_deflection,
    energy,
    force,
    force_coefficients,
    friction_work,
    impact_time,
)
from decel.contact.wall import BOOK_WALL, book_wall, damping_factor

__all__ = [
    "force_coefficients",
    "critical_deflection",
    "critical_ratio",
    "energy",
    "force",
    "friction_work",
    "impact_time",
    "crossover_deflection",
    "ShellCurve",
    "shell_curve",
    "inversion_deflection",
    "reissner_stiffness",
    "universal_curve",
    "elastic_ground_table",
    "damping_factor",
    "BOOK_WALL",
    "book_wall",
    "strike",
    "LinerStrike",
]
