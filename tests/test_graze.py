"""Grazing wall contacts near the strike boundaries of the design tool's box (issue 19).

The design optimiser's optimum lies on a strike boundary (its active constraint is the wall):
there a drop's payload just touches the floor, for a fraction of a millisecond, and a check
of the guards at step ends alone jumped over such contacts. A seeded scan: designs drawn in
the box of the design chapter's problem (``decel.exercises.design.problem``), for each the
spring stiffness where its softest-ground 3 m drop starts to strike (bisection on decel's
wall events), then drops within 0.25 % of that stiffness on both sides, each run by decel
at its default tolerance and by the independent oracle (``tests/oracle.py``, 20 us steps).
Wherever the oracle's payload overlaps the floor by 1 um or more, decel must report the
strike, and the two peaks must agree within 1 %.
"""

from __future__ import annotations

import numpy as np
import oracle
import pytest

import decel
from decel.design.problem import scenario_drops
from decel.exercises import design as chapter

pytestmark = pytest.mark.slow  # 20 oracle drops of 0.3 s: about 30 s

DESIGNS = 4  # designs drawn in the box [-]
NEAR = (-0.0025, -0.001, -0.0003, 0.0005, 0.0015)  # offsets from the boundary stiffness [-]
TRUE_CONTACT = 1e-6  # overlap the oracle must show for a strike to be required [m]
PEAK_RTOL = 0.01  # decel's peak against the oracle's [-]
SAMPLE = 1e-5  # the oracle's sampling of the penetration [s]


def _graze_drop(prob, k, pretension, alpha):
    d = prob.design({"k": k, "pretension": pretension, "alpha": alpha})
    return scenario_drops(prob, d)[-1]  # the softest ground, from the largest height


def _strikes(p, t_end) -> bool:
    return any(e.kind == "wall" for e in decel.simulate(p, t_end=t_end).events)


def _boundary(prob, pretension, alpha) -> float | None:
    """The stiffness [N/m] above which the drop no longer strikes (bisection), or None."""
    lo, hi = prob.bounds["k"]
    t_end = prob.t_end
    if not _strikes(_graze_drop(prob, lo, pretension, alpha), t_end) or _strikes(
            _graze_drop(prob, hi, pretension, alpha), t_end):
        return None
    for _ in range(40):
        mid = np.sqrt(lo * hi)
        if _strikes(_graze_drop(prob, mid, pretension, alpha), t_end):
            lo = mid
        else:
            hi = mid
    return float(hi)


def _overlap(o, p) -> float:
    """The oracle's largest penetration of the floor or the top wall [m]."""
    e = np.clip(p.L0 - np.asarray(o.Z), 0.0, None)
    floor = e - p.clearance - np.asarray(o.z)
    top = np.asarray(o.z) - p.clearance
    return float(max(floor.max(), top.max()))


def test_grazing_contacts_near_strike_boundaries_are_reported():
    prob = chapter.problem()
    rng = np.random.default_rng(2019)
    checked = required = 0
    while checked < DESIGNS * len(NEAR):
        pretension = rng.uniform(*prob.bounds["pretension"])
        alpha = rng.uniform(*prob.bounds["alpha"])
        k_star = _boundary(prob, pretension, alpha)
        if k_star is None:
            continue
        for rel in NEAR:
            p = _graze_drop(prob, k_star * (1.0 + rel), pretension, alpha)
            r = decel.simulate(p, t_end=prob.t_end)
            o = oracle.drop(p, prob.t_end, t_eval=np.arange(0.0, prob.t_end, SAMPLE))
            where = f"k = {k_star * (1 + rel):.6g} N/m, l1/l0 = {pretension:.4f}, " \
                    f"alpha = {alpha:.4g} N s/m"
            if _overlap(o, p) >= TRUE_CONTACT:
                required += 1
                assert any(e.kind == "wall" for e in r.events), (
                    f"{where}: the oracle's payload overlaps the wall by "
                    f"{_overlap(o, p) * 1e6:.2f} um, decel reports no strike")
            assert r.peak_payload_acceleration == pytest.approx(o.peak_payload,
                                                                rel=PEAK_RTOL), where
            checked += 1
    assert required >= DESIGNS, f"only {required} drops near the boundaries strike truly"
