"""decel: the nonlinear payload decelerator of Lyons et al. (2014), as tested models.

The package is layered; each layer imports only from the layers above it in this list
(``tests/test_layers.py`` walks the import graph and fails on an import the other way):

1. physics of the parts: :mod:`decel.shell` (complete spherical shell modes),
   :mod:`decel.contact` (Pauchard-Rica contact energies and forces), :mod:`decel.springs`
   (the four-spring payload suspension), :mod:`decel.exact` (mpmath exact solutions of the
   contact oscillators) and :mod:`decel.symbolic` (their SymPy derivations);
2. the coupled model, :mod:`decel.model`: parameters, pure right-hand sides in the variants
   ``"paper"`` and ``"consistent"``, the event table, the energy budget, linearization;
3. solving, :mod:`decel.solvers`: the Dormand-Prince stepper, :func:`simulate` (one drop,
   event-driven), :func:`sweep` and :func:`sweep_points` (many drops, batched);
4. analysis of runs, :mod:`decel.analysis`: impact phases, phase locking, ground models,
   dissipation rates; and, on the same layer, design (:mod:`decel.design`: robust optimum,
   Pareto front, certificates, sensitivity, the choice of a cushion), calibration on measured
   drops (:mod:`decel.fit`) and other cushions on the decelerator's footing
   (:mod:`decel.cushions`);
5. the paper, :mod:`decel.paper`: parameter sets (``decel.presets``), claims, the ledger
   (``decel.claims``), the report;
6. the book's layer: :mod:`decel.figures`, :mod:`decel.exercises`, :mod:`decel.widgets`.

``python -m decel.bench`` is a tool on top of all of them. Importing decel does no
computation: presets and claims are evaluated when asked for.

Examples
--------
>>> import decel
>>> r = decel.simulate(decel.presets["energy-balance"], t_end=0.05)
>>> r.status
'success'
"""

from decel import contact, exact, shell, springs
from decel.model import DropParams, impact_speed
from decel.paper.claims import LEDGER
from decel.paper.presets import PRESETS
from decel.solvers import DropResult, SolverError, SweepResult, simulate, sweep, sweep_points

presets = PRESETS
claims = LEDGER

__all__ = [
    "simulate", "DropResult", "DropParams", "SolverError", "impact_speed", "presets", "claims",
    "sweep", "sweep_points", "SweepResult", "contact", "exact", "shell", "springs",
]
__version__ = "0.1.0"
