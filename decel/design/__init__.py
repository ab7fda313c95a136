"""Design of a decelerator: ``decel.design``.

- :class:`Problem`: a drop scenario (heights, grounds), design variables with bounds
  (spring stiffness, pretension, payload damping, shell thickness) and constraints (no wall
  strike, no bottoming out, a g limit);
- :func:`optimize`: the robust optimum (global batched search, then refinement), its active
  constraint and the Pareto front of peak g against rattle space, the optimum certified on
  the dense envelope of the scenarios;
- :func:`certify`: a design re-simulated with bounded steps on that envelope (heights every
  0.1 m, grounds between the listed ones), its margin to the wall [mm] and, on request,
  each variable's margin to the strike boundary;
- :func:`choose_cushion`: every cushion type of :mod:`decel.cushions` sized to an envelope
  of drops and judged against a g limit, best margin first;
- :func:`sensitivity`: Sobol' indices of the optimum's peak g to uncertain inputs, with
  bootstrap confidence intervals.

Examples
--------
>>> import decel
>>> from decel import design
>>> prob = design.Problem(base=decel.presets["concrete-2m"].replace(payload_height=0.05),
...                       variables={"k": (2000.0, 1e5)})
>>> prob.names
('k',)
"""

from decel.design.certify import Certificate, VariableMargin, certify, envelope
from decel.design.cushions import CushionChoice, choose_cushion
from decel.design.optimize import (
    Design,
    Evaluation,
    NoFeasibleDesign,
    ParetoPoint,
    evaluate,
    optimize,
)
from decel.design.problem import OBJECTIVES, VARIABLES, Problem, scenario_drops
from decel.design.sensitivity import Sensitivity, sensitivity

__all__ = ["Problem", "VARIABLES", "OBJECTIVES", "scenario_drops", "optimize", "Design",
           "ParetoPoint", "evaluate", "Evaluation", "NoFeasibleDesign", "sensitivity",
           "Sensitivity", "certify", "envelope", "Certificate", "VariableMargin",
           "choose_cushion", "CushionChoice"]
