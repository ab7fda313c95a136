"""Other cushions on the same footing as the decelerator: ``decel.cushions``.

Each model takes the payload's mass [kg], its touchdown speed [m/s] and the room it has
(a stroke, a pad's thickness, a bag's height) and returns a :class:`CushionResult`: the peak
deceleration as **force over weight** ``F / (m g)`` (the airdrop convention; a payload at
rest reads 1) and as the **kinematic** acceleration ``F / (m g) - 1`` in g (the convention
of the rest of the book, free fall -1), the stroke used and whether it bottoms out.

- :mod:`decel.cushions.bounds`: the ideal constant force (the lower bound of any passive
  absorber), a linear spring and a power-law spring sized to use the whole stroke;
- :mod:`decel.cushions.pad`: a crushable pad (honeycomb or foam), the law of the book's
  liner (:mod:`decel.contact.liner`);
- :mod:`decel.cushions.airbag`: a sealed or vented airbag (adiabatic gas, orifice outflow,
  choked above the critical pressure ratio);
- :mod:`decel.cushions.decelerator`: the book's decelerator, its admissible model;
- :mod:`decel.cushions.compare`: all of them sized to one design point and dropped over a
  range of speeds;
- :mod:`decel.cushions.footprint`: the mass and volume of each one's hardware;
- :mod:`decel.cushions.grounded`: each cushion in the decelerator's container on a ground
  (rigid, water, soil), with :func:`ground_sensitivity` for a whole comparison.

Examples
--------
>>> from decel.cushions import ideal
>>> round(ideal(100.0, 8.0, 0.3).peak_force_over_weight, 2)   # 1 + v^2 / (2 g S)
11.87
"""

from decel.cushions.airbag import AIR, Airbag
from decel.cushions.base import CushionResult, stroke_efficiency
from decel.cushions.bounds import ideal, linear_spring, power_spring
from decel.cushions.compare import Comparison, GroundSensitivity, compare, ground_sensitivity
from decel.cushions.decelerator import decelerator
from decel.cushions.footprint import Footprint, footprints
from decel.cushions.grounded import ConstantForce, GroundedDrop, Spring, airbag, drop
from decel.cushions.pad import Pad, pad

__all__ = ["CushionResult", "stroke_efficiency", "ideal", "linear_spring", "power_spring",
           "Pad", "pad", "Airbag", "airbag", "AIR", "decelerator", "compare", "Comparison",
           "Footprint", "footprints", "ConstantForce", "Spring", "drop", "GroundedDrop",
           "ground_sensitivity", "GroundSensitivity"]
