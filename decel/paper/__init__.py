"""The paper (Lyons et al. 2014): its parameter sets, its claims, and their judgement.

- :mod:`decel.paper.presets`: the paper's parameter sets, each with a note on how its
  ambiguous symbols were read (behind ``decel.presets``);
- :mod:`decel.paper.claims`: the paper's numeric claims, one module per chapter, each with
  the code that recomputes it;
- :mod:`decel.paper.ledger`: :class:`~decel.paper.ledger.Claim` and the computed statuses
  (behind ``decel.claims``); :mod:`decel.paper.report`: the report's tables;
- :mod:`decel.paper.grounds`: the ground tables of the paper and the open calibration of
  the project's ground models to them; :mod:`decel.paper.contours`: the contour panels of
  Fig. "diffgeomfluid342534".
"""
