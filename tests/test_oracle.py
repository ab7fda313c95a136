"""decel's drops against an independent oracle (``tests/oracle.py``).

The oracle integrates the same model with none of decel's engine: scipy's DOP853 at rtol
1e-12 with a 2e-5 s step cap, its own force algebra, event table, mode switches and energy
integrals. Every preset, and three drops for what no preset does (:data:`EXTRA`), is run in
both variants by ``decel.simulate(..., rtol=1e-10)`` and by the oracle, and compared on the
event sequence, the event times, the peak accelerations and the states at decel's sample
times. The oracle itself is checked on its energy budget and on the closed form of a linear
contact.

Tolerances, with the largest differences measured over the 24 preset cases in brackets
(decel at commits 2775c3f, 50d4c93 and 5d3dd71 alike; the extra drops stay well within):

- event times 1e-7 s [5.6e-10 s, contour-eps3500-H10 consistent];
- peak accelerations 1e-5 relative [6.8e-7, eigen-B paper]: decel's own error (its peak at
  rtol 1e-12 moves towards the oracle's, which changes by < 1e-9 between rtol 1e-10 and 1e-12
  or max_step 2e-5 and 5e-6);
- states 1e-6 L0 for positions and 1e-6 V0 for velocities [Z 4.1e-8 L0 in
  contour-eps6000-H10-damped paper, a small velocity error carried through 0.28 s of flight;
  Z' 5.0e-8 V0, z 2.2e-8 L0 and z' 1.5e-7 V0 in contour-eps3500-H10 consistent, whose
  payload strikes the wall eight times]: decel's global error at rtol 1e-10 (at rtol 1e-12
  it falls to ~1e-10), grown by the stiff wall strikes (k_wall = 1e6 N/m);
- the oracle's budget residual 1e-6 E0 [3.0e-12 E0].

"stuck-release" checks that a container stuck on the ground moves off when released (decel
at commit 50d4c93 kept it stuck in the air: it fails there; fixed in 5d3dd71).
"""

from __future__ import annotations

import functools
import math
import re

import numpy as np
import pytest
from oracle import drop

import decel

RTOL = 1e-10  # decel's relative tolerance in the comparisons [-]
T_END = 0.3  # compared span of a drop [s]
#: presets whose deflection reaches L0 (the contact model ends): compared up to this [s]
BOTTOMED = {"pingpong-4kg-H1": 0.02, "pingpong-4kg-H1.5": 0.02}
EVENT_TIME_TOL = 1e-7  # [s]
PEAK_RTOL = 1e-5  # [-]
STATE_RTOL = 1e-6  # positions in units of L0, velocities in units of V0 [-]
BUDGET_RTOL = 1e-6  # oracle's energy residual in units of E0 [-]
#: decel's event names -> the oracle's
KIND = {"touch": "touch", "lift": "lift", "bottom": "bottom", "phase": "phase",
        "Z-turn": "Z_turn", "Z-release": "Z_release", "z-turn": "z_turn",
        "z-release": "z_release", "release": "release", "regrip": "regrip", "wall": "wall",
        "wall-off": "wall_off", "crush": "crush"}
VARIANTS = ("consistent", "paper")
_BASE = decel.presets["energy-balance"]
#: drops beyond the presets, for what no preset does
EXTRA = {
    # the container touches down again with its payload stuck: the damping force's jump
    # makes the payload slip at once (z-release at the touch, a guard violated at the start)
    "slip-at-touch": _BASE.replace(Delta=20.0, delta=20.0, k=6500.0, A=80.0, V0=4.6, m=0.34),
    # Rayleigh damping and air drag (B, Ba > 0): turns in flight, rebounds
    "rayleigh-air": _BASE.replace(B=20.0, Ba=0.05, A=300.0, Delta=50.0, delta=2.0, k=1400.0,
                                  V0=6.2),
    # the container sticks on the ground (Delta = 2600 N) and is released at rest: it moves
    # off, up (z-turn at 0.0441041 s, lift at 0.045477 s)
    "stuck-release": _BASE.replace(Delta=2600.0, delta=40.0, k=6500.0, A=80.0, V0=4.6, m=0.34),
    # one linear spring instead of the cross (a suspension as built), striking the floor
    "linear-spring": _BASE.replace(suspension="linear", k=1700.0, m=0.52),
    # the book's earlier wall law (Hunt-Crossley, constant damping) and a lossy restitution
    "hunt-crossley-wall": _BASE.replace(wall_law="hunt-crossley"),
    "restitution-0.2": _BASE.replace(wall_restitution=0.2),
}
CASES = [(name, variant) for name in [*decel.presets, *EXTRA] for variant in VARIANTS]


def _params(name: str):
    return EXTRA[name] if name in EXTRA else decel.presets[name]


@functools.cache
def _pair(name: str, variant: str):
    """decel's run, the first index of each distinct sample time, and the oracle's run."""
    p = _params(name)
    t_end = BOTTOMED.get(name, T_END)
    r = decel.simulate(p, t_end=t_end, variant=variant, rtol=RTOL)
    t, first = np.unique(r.t, return_index=True)
    o = drop(p, t_end, variant, t_eval=t)
    assert o.t_final == t_end, f"the oracle ended at {o.t_final} s"
    return p, r, first, o


@pytest.mark.parametrize("name,variant", CASES)
def test_event_sequence_and_times(name, variant):
    _, r, _, o = _pair(name, variant)
    kinds = tuple(KIND[e.kind] for e in r.events)
    assert kinds == o.kinds
    if kinds:
        dt = np.abs(np.array([e.t for e in r.events]) - o.times)
        assert dt.max() <= EVENT_TIME_TOL, (kinds[int(dt.argmax())], dt.max())


@pytest.mark.parametrize("name,variant", CASES)
def test_peak_accelerations(name, variant):
    _, r, _, o = _pair(name, variant)
    assert r.peak_container_acceleration == pytest.approx(o.peak_container, rel=PEAK_RTOL)
    assert r.peak_payload_acceleration == pytest.approx(o.peak_payload, rel=PEAK_RTOL)


@pytest.mark.parametrize("name,variant", CASES)
def test_states_at_common_times(name, variant):
    p, r, first, o = _pair(name, variant)
    assert o.t.size == first.size
    for label, ours, theirs, scale in (("Z", o.Z, r.Z, p.L0), ("Zdot", o.Zdot, r.Zdot, p.V0),
                                       ("z", o.z, r.z, p.L0), ("zdot", o.zdot, r.zdot, p.V0)):
        diff = np.abs(theirs[first] - ours)
        k = int(diff.argmax())
        assert diff[k] <= STATE_RTOL * scale, f"{label} differs by {diff[k]:.3g} at {o.t[k]} s"


@pytest.mark.parametrize("name,variant", CASES)
def test_oracle_energy_budget(name, variant):
    """The oracle's own check: its budget closes, and it starts from decel's energy."""
    _, r, _, o = _pair(name, variant)
    assert o.residual <= BUDGET_RTOL * o.E0
    assert o.E0 == pytest.approx(float(r.energy["total"][0]), rel=1e-12)


@pytest.mark.parametrize("name,variant", [c for c in CASES if c[0] in BOTTOMED])
def test_bottom_out_time(name, variant):
    """Both find the deflection reaching L0 at the same time (decel raises there)."""
    p = decel.presets[name]
    with pytest.raises(decel.SolverError, match="deflection reached L0") as info:
        decel.simulate(p, t_end=0.1, variant=variant, rtol=RTOL)
    t_decel = float(re.match(r"t = (\S+) s", str(info.value)).group(1))  # 9 digits
    o = drop(p, 0.1, variant)
    assert o.kinds[-1] == "bottom"
    assert abs(o.times[-1] - t_decel) <= EVENT_TIME_TOL


def _linear_container(**changes):
    """An empty container on a linear contact law K e only, without any damping or drag."""
    base = dict(M=1.0, L0=0.15, K=2.0e5, a=0.0, b=0.0, c=0.0, e_c=math.inf, A=0.0, B=0.0,
                Delta=0.0, Ba=0.0, payload=False, V0=3.0)
    return decel.DropParams(**(base | changes))


@pytest.mark.parametrize("variant", VARIANTS)
def test_oracle_half_sine_contact(variant):
    """Negligible gravity: a half sine of duration pi sqrt(M/K), rebound at V0."""
    p = _linear_container(g=1e-9)
    t_contact = math.pi * math.sqrt(p.M / p.K)  # [s]
    o = drop(p, 1.2 * t_contact, variant, t_eval=[1.1 * t_contact])
    assert o.kinds == ("lift",)
    assert o.times[0] == pytest.approx(t_contact, abs=1e-12)
    assert o.Zdot[0] == pytest.approx(p.V0, rel=1e-10)
    assert o.peak_container == pytest.approx(p.V0 * math.sqrt(p.K / p.M), rel=1e-10)
    assert o.residual <= 1e-10 * o.E0


@pytest.mark.parametrize("variant", VARIANTS)
def test_oracle_linear_contact_with_gravity_and_gap(variant):
    """Start 1 cm up: touch at the free-fall time, e(t) = (g/w^2)(1 - cos wt) + (V/w) sin wt
    in contact, which ends after (pi + 2 atan(g / (V w))) / w; rebound at the impact speed."""
    p = _linear_container(gap=0.01)
    w = math.sqrt(p.K / p.M)  # [rad/s]
    v_hit = math.sqrt(p.V0**2 + 2.0 * p.g * p.gap)  # [m/s]
    t_touch = (v_hit - p.V0) / p.g  # [s]
    t_lift = t_touch + (math.pi + 2.0 * math.atan(p.g / (v_hit * w))) / w
    o = drop(p, t_lift + 1e-3, variant, t_eval=[t_lift])
    assert o.kinds == ("touch", "lift")
    assert o.times == pytest.approx([t_touch, t_lift], abs=1e-12)
    assert o.Zdot[0] == pytest.approx(v_hit, rel=1e-10)
    assert o.residual <= 1e-10 * o.E0


def test_a_turn_and_turn_back_inside_one_step_is_on_time():
    """The container comes to rest (Z-turn), starts back and turns again within one step of
    the next segment: its Z-turn guard starts on its boundary (shifted by its band) and the
    true crossing is on the way down inside that step. Found from the interpolant
    (``decel.solvers.stepper.rise_on_step``) it agrees with the oracle to 1e-8 s; the shifted
    guard alone fired 1.1e-5 s late (decel 54ed21a)."""
    p = decel.presets["energy-balance"].replace(Delta=858.78, delta=8.0, k=5887.87, A=0.0,
                                               V0=8.662, m=0.7718)
    r = decel.simulate(p, t_end=0.3)
    o = drop(p, 0.3)
    kinds = [e.kind.replace("-", "_") for e in r.events]
    assert kinds == list(o.kinds)
    assert kinds[:2] == ["Z_turn", "Z_turn"]
    assert abs(r.events[1].t - o.times[1]) < 1e-8
    np.testing.assert_allclose([e.t for e in r.events], o.times, rtol=0, atol=1e-6)
