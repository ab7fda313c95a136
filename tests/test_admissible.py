"""The consistent variant stays admissible on random valid drops, not only on the presets.

Issue 19: a census of random drops around the presets once broke an invariant about one time
in five while reporting success (the container below the ground, the payload outside the
container, the ground pulling, the budget open). Here, over drops drawn around
``energy-balance`` and ``concrete-2m`` (spring stiffness, drop height, damping, drag and the
contact law scaled by 0.01-20), every successful drop must satisfy, with stated tolerances:

- in flight (no contact) the container's centre is at or above its contact height,
  ``Z >= L0 (1 - 1e-5)``;
- the payload is inside the container: its penetration of the floor or the top wall is at
  most what the penalty wall can store of the drop's energy, ``sqrt(2 E0 / k_wall)``;
- the ground only pushes: ``N >= -tol`` where ``tol`` is what the step's error tolerance
  leaves at a release, ten times ``|dN/dZ| (atol_Z + rtol |Z|) + |dN/dZ'| (atol_Z' + rtol
  |Z'|)`` at the sample: the zero of ``N`` is found on the step's dense output and reached by
  a true step, whose state differs by about the error tolerance, and ``N`` is steep near
  lift-off (``dN/de = a / (2 sqrt(e))`` for the square-root law);
- the energy budget closes to ``1e-5`` of the initial energy.

A drop may fail only for a named physical reason: bottoming out (the container's shell
flattened to its centre) or a crushed payload (the deflection closed the rattle space, so
floor and top wall would hold the payload at once); the tests count the failures, so they
cannot pass by failing.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from _hyp import examples
from hypothesis import assume, event, given, settings
from hypothesis import strategies as st

import decel
from decel.solvers.drop import initial_state
from decel.solvers.settings import Status

#: the failures allowed, each a named physical reason: the shell flattened to the container's
#: centre, or the deflection closed the rattle space (the payload crushed)
PHYSICAL = (Status.bottomed_out.message, Status.crushed.message)

BASES = ("energy-balance", "concrete-2m")
T_END = 0.3  # simulated time of each drop [s]
RTOL = 1e-8  # the default relative tolerance [-]
FLIGHT_RTOL = 1e-5  # Z >= L0 (1 - FLIGHT_RTOL) in flight [-]
BUDGET_RTOL = 1e-5  # budget residual / initial energy [-]
GROUND_SAFETY = 10.0  # of the ground force's error bound at a release [-]
MIN_SUCCESS = 100  # drops of the census that must run to the end (118 of 160 on 2026-12-24;
                   # the others crush their payload: soft laws dropped from up to 20 m) [-]
CENSUS = 160  # drops in the seeded census [-]


def _drop(base: str, k_scale: float, H: float, damp: float, drag: float, law: float):
    p = decel.presets[base]
    return p.replace(k=p.k * k_scale, V0=decel.impact_speed(H), A=p.A * damp,
                     alpha=p.alpha * damp, Ba=drag, a=p.a * law, K=p.K * law, b=p.b * law,
                     c=p.c * law)


def _starts_inside(p) -> bool:
    return abs(initial_state(p)[2]) < p.clearance


def _ground_tolerance(r, i: int) -> float:
    """What the step's error tolerance leaves of the ground force at sample ``i`` [N]."""
    p = r.params
    e = max(p.L0 - float(r.Z[i]), 1e-300)
    phase2 = int(r.phase[i]) == 2
    stiffness = (2.0 * p.a / math.sqrt(e) + p.K if phase2 else
                 0.5 * p.a / math.sqrt(e) + p.K + 2.0 * p.b * e)  # |dN/dZ| [N/m]
    speed = abs(float(r.Zdot[i]))
    damping = p.A + 2.0 * p.B * speed  # |dN/dZ'| [N s/m]
    return GROUND_SAFETY * (stiffness * (RTOL * p.L0 + RTOL * abs(float(r.Z[i])))
                            + damping * (RTOL * p.V0 + RTOL * speed))


def _check(r) -> None:
    """The four invariants of one successful drop (see the module's docstring)."""
    p = r.params
    flight = np.ones(r.t.size, dtype=bool)
    for seg in r.segments:  # samples of a contact segment (the event samples included)
        if seg.mode.contact:
            flight &= ~((r.t >= seg.t0) & (r.t <= seg.t1))
    assert np.all(r.Z[flight] >= p.L0 * (1.0 - FLIGHT_RTOL)), (
        f"container below its contact height in flight: Z = {r.Z[flight].min():.6g} m")
    e0 = float(r.energy["total"][0])
    deflection = np.clip(p.L0 - r.Z, 0.0, None)
    floor = deflection - p.clearance - r.z  # penetration of the floor [m]
    top = r.z - p.clearance  # of the top wall [m]
    reach = math.sqrt(2.0 * e0 / p.k_wall)
    assert max(floor.max(), top.max()) <= reach, (
        f"payload {max(floor.max(), top.max()):.3g} m into the wall, more than the "
        f"{reach:.3g} m the drop's energy can push it")
    i = int(np.argmin(r.ground_force))
    assert r.ground_force[i] >= -_ground_tolerance(r, i), (
        f"the ground pulls: N = {r.ground_force[i]:.4g} N at t = {r.t[i]:.6g} s")
    residual = float(np.abs(r.energy["residual"]).max())
    assert residual <= BUDGET_RTOL * e0, f"budget open: {residual:.3g} J of {e0:.4g} J"


@settings(max_examples=examples(60), deadline=None)
@given(base=st.sampled_from(BASES), k_scale=st.floats(0.3, 20.0), H=st.floats(0.2, 20.0),
       damp=st.floats(0.0, 5.0), drag=st.floats(0.0, 0.05),
       law=st.floats(0.01, 20.0))
def test_random_drops_stay_admissible(base, k_scale, H, damp, drag, law):
    p = _drop(base, k_scale, H, damp, drag, law)
    assume(_starts_inside(p))  # simulate refuses the others (tests/test_drop.py)
    try:
        r = decel.simulate(p, t_end=T_END, rtol=RTOL)
    except decel.SolverError as err:
        assert any(reason in str(err) for reason in PHYSICAL), str(err)
        event("bottomed out" if PHYSICAL[0] in str(err) else "crushed")
        assume(False)
        return
    _check(r)


def test_a_seeded_census_of_sweeps_stays_admissible():
    """The same distributions, drawn by a seeded generator, run as one batched sweep: the
    sweep's own reductions (lowest ground force, budget closure) must hold too, and at
    least MIN_SUCCESS of the drops must run to the end."""
    rng = np.random.default_rng(19)
    drops = []
    while len(drops) < CENSUS:
        p = _drop(BASES[rng.integers(2)], rng.uniform(0.3, 20.0), rng.uniform(0.2, 20.0),
                  rng.uniform(0.0, 5.0), rng.uniform(0.0, 0.05),
                  math.exp(rng.uniform(math.log(0.01), math.log(20.0))))
        if _starts_inside(p):
            drops.append(p)
    s = decel.sweep_points(drops, t_end=T_END, rtol=RTOL)
    status = np.asarray(s.status)
    ok = status == "success"
    failures = sorted(set(status[~ok]))
    assert all(any(reason in f for reason in PHYSICAL) for f in failures), failures
    assert ok.sum() >= MIN_SUCCESS, f"only {ok.sum()} of {CENSUS} drops ran: {failures[:3]}"
    weight = np.array([(p.M + p.m) * p.g for p in drops])
    assert np.all(np.asarray(s.lowest_ground_force)[ok] >= -1e-3 * weight[ok])
    e0 = np.asarray(s.energy["initial"])[ok]
    assert np.all(np.abs(np.asarray(s.energy["closure"])[ok]) <= BUDGET_RTOL * e0)
    # and each drop, run alone, keeps the invariants the sweep does not reduce
    for i in np.flatnonzero(ok)[::8]:
        _check(decel.simulate(drops[i], t_end=T_END, rtol=RTOL))


@pytest.mark.parametrize("change, t_end", [
    ({"base": "concrete-2m", "B": 1e3}, 3.0),
    ({"base": "concrete-2m", "H": 20.0}, 0.3),
    ({"base": "energy-balance", "a": 1.0}, 0.3),
])
def test_the_issues_reproducers_are_admissible(change, t_end):
    """The three drops of issue 19 that broke an invariant while reporting success."""
    change = dict(change)
    p = decel.presets[change.pop("base")]
    if "H" in change:
        p = p.replace(V0=decel.impact_speed(change.pop("H")))
    _check(decel.simulate(p.replace(**change), t_end=t_end, rtol=RTOL))
