"""Tests of decel.solvers.drop.simulate: closed forms, conservation, budget closure, events,
validation.

Every expected value is computed here from physics (free fall, a linear spring with gravity,
energy conservation, scipy's solve_ivp), never copied from a run of simulate.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from _hyp import examples
from hypothesis import example, given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

import decel
from decel import contact, springs
from decel.design import Problem, evaluate
from decel.model.energy import DISSIPATION_INDEX, DISSIPATION_KEYS
from decel.model.equations import N_STATE, VARIANTS, forces, rhs
from decel.model.params import UNITS, DropParams
from decel.solvers.drop import DropResult, simulate

# c_wall = 0 (and restitution 1): the payload-wall contact is then elastic (its k_wall d^2/2
# is stored)
NO_DISSIPATION = dict(A=0.0, B=0.0, Delta=0.0, Ba=0.0, alpha=0.0, delta=0.0, c_wall=0.0,
                      wall_restitution=1.0)


def _kinetic0(p: DropParams) -> float:
    """Initial kinetic energy [J], the energy scale of the drop."""
    return 0.5 * (p.M + (p.m if p.payload else 0.0)) * p.V0**2


def _event_index(r: DropResult, t_event: float) -> tuple[int, int]:
    """Indices (before, after) of the repeated time of an event in the result arrays."""
    idx = np.flatnonzero(r.t == t_event)
    assert idx.size >= 2, f"event time {t_event} does not repeat in r.t"
    return int(idx[0]), int(idx[-1])


def _events(r: DropResult, kind: str) -> list[float]:
    return [e.t for e in r.events if e.kind == kind]


# ----------------------------------------------------------------------------- free fall


@pytest.mark.parametrize("payload", [False, True])
def test_free_fall_touch_time_and_speed(payload):
    p = DropParams(V0=1.5, gap=0.4, payload=payload, payload_start="unloaded", Ba=0.0)
    r = simulate(p, t_end=0.3, rtol=1e-10)
    g, V0, gap = p.g, p.V0, p.gap
    t_touch = (-V0 + math.sqrt(V0 * V0 + 2 * g * gap)) / g  # gap = V0 t + g t^2 / 2
    assert r.events[0].kind == "touch"
    assert r.events[0].t == pytest.approx(t_touch, rel=1e-10)
    i, _ = _event_index(r, r.events[0].t)
    assert r.Zdot[i] == pytest.approx(-math.sqrt(V0 * V0 + 2 * g * gap), rel=1e-10)
    assert r.Z[i] == pytest.approx(p.L0, rel=1e-12)
    # consistent variant: the unloaded payload falls with the container (no relative motion)
    assert np.all(r.z[: i + 1] == 0.0) and np.all(r.zdot[: i + 1] == 0.0)
    assert np.allclose(r.Zddot[:i], -g, rtol=1e-14)


def test_free_fall_with_air_drag():
    """Quadratic drag: v = -vt tanh(th0 + g t / vt), fallen distance (vt^2/g) ln(cosh/cosh)."""
    p = DropParams(payload=False, V0=1.0, gap=2.0, Ba=0.02)
    r = simulate(p, t_end=1.0, rtol=1e-11)
    vt = math.sqrt(p.M * p.g / p.Ba)
    th0 = math.atanh(p.V0 / vt)
    t_touch = vt / p.g * (math.acosh(math.cosh(th0) * math.exp(p.g * p.gap / vt**2)) - th0)
    assert r.events[0].kind == "touch"
    assert r.events[0].t == pytest.approx(t_touch, rel=1e-9)
    i, _ = _event_index(r, r.events[0].t)
    assert r.Zdot[i] == pytest.approx(-vt * math.tanh(th0 + p.g * t_touch / vt), rel=1e-9)


def test_free_fall_paper_payload_sags():
    """Printed payload equation: z'' = -m g / (M + m) while the springs are nearly unloaded."""
    p = DropParams(V0=6.0, gap=0.05, payload_start="unloaded", delta=0.0, alpha=0.0)
    r = simulate(p, t_end=0.02, variant="paper", rtol=1e-11)
    t_touch = r.events[0].t
    i, _ = _event_index(r, t_touch)
    expected = -p.m * p.g / (p.M + p.m) * t_touch**2 / 2
    assert r.z[i] == pytest.approx(expected, rel=1e-6)  # cubic spring force ~ z^3: negligible


# ----------------------------------------------------------------------------- linear contact


def _linear_contact(K=1.0e5, M=1.0, V0=2.0):
    p = DropParams(payload=False, a=0.0, b=0.0, K=K, M=M, V0=V0, **NO_DISSIPATION)
    w = math.sqrt(K / M)
    phi = math.atan(p.g / (w * V0))
    # deflection x = g/w^2 (1 - cos wt) + (V0/w) sin wt returns to 0 at (pi + 2 phi)/w
    return p, w, (math.pi + 2.0 * phi) / w


def test_contact_stiffness_required():
    with pytest.raises(ValueError, match=r"a, b, K: at least one contact stiffness must be > 0"):
        DropParams(a=0.0, b=0.0, K=0.0)
    with pytest.raises(ValueError, match=r"at least one contact stiffness"):
        DropParams(a=0.0, b=0.0, c=5.0, K=0.0)  # c alone is a constant force, no stiffness


def test_linear_contact_half_sine():
    p, w, t_c = _linear_contact()
    r = simulate(p, t_end=1.5 * t_c, rtol=1e-11)
    assert [e.kind for e in r.events] == ["lift"]
    assert r.events[0].t == pytest.approx(t_c, rel=1e-8)
    _, j = _event_index(r, r.events[0].t)
    assert r.Zdot[j] == pytest.approx(p.V0, rel=1e-8)  # elastic: rebound speed = V0
    tt = r.t[r.t <= t_c]
    x = p.g / w**2 * (1 - np.cos(w * tt)) + p.V0 / w * np.sin(w * tt)
    np.testing.assert_allclose(r.Z[: tt.size], p.L0 - x, rtol=0, atol=1e-9 * p.V0 / w)
    t_lift = r.events[0].t
    assert np.all(r.phase[r.t < t_lift] == 1) and np.all(r.phase[r.t > t_lift] == 0)


def test_linear_contact_ballistic_flight_after_rebound():
    p, _, t_c = _linear_contact()
    t_flight = 2 * p.V0 / p.g
    r = simulate(p, t_end=t_c + t_flight + 0.5 * t_c, rtol=1e-11)
    assert [e.kind for e in r.events] == ["lift", "touch"]
    assert r.events[1].t == pytest.approx(t_c + t_flight, rel=1e-9)
    i, _ = _event_index(r, r.events[1].t)
    assert r.Zdot[i] == pytest.approx(-p.V0, rel=1e-8)
    # energy: no sample rises above the apex L0 + V0^2 / (2 g)
    assert r.Z.max() <= (p.L0 + p.V0**2 / (2 * p.g)) * (1 + 1e-9)


# ----------------------------------------------------------------------------- conservation

CONSERVATIVE = DropParams(payload_start="unloaded", **NO_DISSIPATION)


def _drift(variant, rtol, p=CONSERVATIVE, t_end=0.1):
    r = simulate(p, t_end=t_end, variant=variant, rtol=rtol)
    assert np.all(r.energy["dissipated"] == 0.0)
    if variant == "consistent":
        assert np.all(r.energy["coupling_work"] == 0.0)
    # residual = total + dissipated - coupling_work - total(0)
    return float(np.max(np.abs(r.energy["residual"]))) / _kinetic0(p)


@pytest.mark.parametrize("variant", VARIANTS)
def test_energy_conserved_without_dissipation(variant):
    """Relative drift < 1e-8 at rtol = 1e-11 (measured: ~1.5e-9 consistent, ~3e-9 paper)."""
    assert _drift(variant, 1e-11) < 1e-8


@pytest.mark.parametrize("variant", VARIANTS)
def test_energy_drift_converges_with_rtol(variant):
    drifts = [_drift(variant, rtol) for rtol in (1e-7, 1e-9, 1e-11)]
    for d1, d2 in zip(drifts, drifts[1:], strict=False):
        assert d2 < 0.1 * d1, drifts  # 100x tighter tolerance: >= 10x smaller drift


def test_energy_drift_is_a_small_multiple_of_rtol():
    p = CONSERVATIVE.replace(payload=False)
    assert _drift("consistent", 1e-8, p=p) < 50 * 1e-8


def test_paper_variant_needs_the_coupling_work():
    """Without W the paper variant's energy does not balance; with it, it does."""
    p = CONSERVATIVE.replace(k=12000.0, l0=0.08, l1=0.09)  # a stiff, pretensioned suspension
    r = simulate(p, t_end=0.05, variant="paper", rtol=1e-11)
    en = r.energy
    W = en["coupling_work"]
    no_w = np.max(np.abs(en["total"] - en["total"][0]))
    assert np.max(np.abs(W)) > 1e-3 * _kinetic0(p)
    assert no_w > 1e4 * np.max(np.abs(en["residual"]))
    # W is -int f(z) Zd dt: its rate has the sign of -f Zd, so W rises where -f Zd > 0
    f = springs.force(r.z, k=p.k, l0=p.l0, l1=p.l1)
    rate = -f * r.Zdot
    dW = np.diff(W)
    sure = (rate[1:] * rate[:-1] > 0) & (np.abs(dW) > 1e-9 * _kinetic0(p))
    assert np.all(np.sign(dW[sure]) == np.sign(rate[1:][sure]))


# ----------------------------------------------------------------------------- budget closure


@settings(max_examples=examples(8), deadline=None)
@example(A=30.0, B=37.0, Delta=8.0, Ba=0.0, alpha=2.625, delta=10.0, variant="consistent")
@example(A=11.282, B=48.143, Delta=10.8, Ba=0.0387, alpha=2.646, delta=6.116,
         variant="consistent")
@given(
    A=st.floats(0.0, 150.0), B=st.floats(0.0, 50.0), Delta=st.floats(0.0, 20.0),
    Ba=st.floats(0.0, 0.05), alpha=st.floats(0.0, 5.0), delta=st.floats(0.0, 10.0),
    variant=st.sampled_from(VARIANTS),
)
def test_energy_budget_closes_with_dissipation(A, B, Delta, Ba, alpha, delta, variant):
    # rtol 1e-10, bound 1e-6 E0 (= 1e4 rtol): the two xfail'd step errors at touch and lift
    # (~200 and up to ~2000 rtol) limit the closure; at rtol 1e-9 the second example fails
    p = DropParams(A=A, B=B, Delta=Delta, Ba=Ba, alpha=alpha, delta=delta)
    r = simulate(p, t_end=0.06, variant=variant, rtol=1e-10)
    E0 = _kinetic0(p)
    en = r.energy
    assert np.max(np.abs(en["residual"])) < 1e-6 * E0
    for key in DISSIPATION_KEYS:
        assert np.all(np.diff(en[key]) >= -1e-12 * E0), key
        assert en[key][0] == 0.0
    np.testing.assert_allclose(en["dissipated"], sum(en[k] for k in DISSIPATION_KEYS),
                               rtol=1e-12, atol=1e-12 * E0)
    mech = en["total"] if variant == "consistent" else en["total"] - en["coupling_work"]
    assert np.max(np.diff(mech)) < 1e-6 * E0


# ----------------------------------------------------------------------------- shell phase change


def _shell_params(**kw):
    E, h, R, nu = 3.0e9, 4.78e-3, 0.12, 0.35  # acrylic-like modulus: e_c is passed
    a, b, c = contact.force_coefficients(E=E, h=h, R=R, nu=nu)
    e_c = contact.critical_deflection(h=h, nu=nu)
    return DropParams(payload=False, a=a, b=b, c=c, e_c=e_c, L0=R, **kw)


def test_phase_change_jump_and_continuity():
    p = _shell_params(**NO_DISSIPATION)
    r = simulate(p, t_end=0.02, rtol=1e-10)
    kinds = [e.kind for e in r.events]
    assert kinds[:3] == ["phase", "phase", "lift"]
    jump = 3 * p.a * math.sqrt(p.e_c) + p.c - p.b * p.e_c**2  # F_II - F_I at e_c
    u1 = 2 / 3 * p.a * p.e_c**1.5 + p.b / 3 * p.e_c**3
    # speed at e = e_c from energy: M V^2/2 = M V0^2/2 + M g e_c - U_I(e_c)
    v_c = math.sqrt(p.V0**2 + 2 * p.g * p.e_c - 2 * u1 / p.M)
    for n, t_ev in enumerate(_events(r, "phase")):
        i, j = _event_index(r, t_ev)
        assert r.Z[i] == r.Z[j] and r.Zdot[i] == r.Zdot[j]  # state continuous
        assert p.L0 - r.Z[j] == pytest.approx(p.e_c, rel=1e-9)
        sign = 1 if n == 0 else -1  # I -> II on the way down, II -> I on the way up
        assert (r.phase[i], r.phase[j]) == ((1, 2) if n == 0 else (2, 1))
        assert r.contact_force[j] - r.contact_force[i] == pytest.approx(sign * jump, rel=1e-9)
        assert r.Zddot[j] - r.Zddot[i] == pytest.approx(sign * jump / p.M, rel=1e-9)
        # 1e-6: the first contact step's energy error (see the xfail test above) dominates
        assert r.Zdot[i] == pytest.approx(-sign * v_c, rel=1e-6)
    # the shell energy is continuous at e_c, so the conservative drop keeps its energy
    assert np.max(np.abs(r.energy["residual"])) < 1e-6 * _kinetic0(p)
    assert np.max(np.abs(np.diff(r.energy["shell"]))) < 0.2 * _kinetic0(p)


# ----------------------------------------------------------------------------- payload start


@pytest.mark.parametrize("l1", [0.09, 0.1])
def test_equilibrium_start_balances_weight(l1):
    p = DropParams(l1=l1, payload_start="equilibrium", delta=0.0)
    r = simulate(p, t_end=1e-4)
    z_eq = r.z[0]
    assert z_eq < 0.0 and r.zdot[0] == 0.0
    assert float(springs.force(z_eq, k=p.k, l0=p.l0, l1=l1)) == pytest.approx(p.m * p.g,
                                                                             rel=1e-9)
    # in a container held at rest the payload at z_eq has no relative acceleration
    fr = forces([p.L0, 0.0, z_eq, 0.0] + [0.0] * (N_STATE - 4), p,
                r.segments[0].mode._replace(sZ=0, sz=1), "consistent")
    assert abs(fr.zdd) < 1e-9 * p.g


def test_unloaded_start_is_centred():
    r = simulate(DropParams(payload_start="unloaded"), t_end=1e-4)
    assert r.z[0] == 0.0 and r.zdot[0] == 0.0


# ----------------------------------------------------------------------------- Coulomb stick


def _segment_slices(r: DropResult) -> list[slice]:
    """Sample ranges of each segment: every segment stores its start and end point."""
    out, start = [], 0
    for s in r.segments:
        end = start + 1 + int(np.flatnonzero(r.t[start + 1:] == s.t1)[0])
        out.append(slice(start, end + 1))
        start = end + 1
    assert start == r.t.size
    return out


def _holding_forces(r: DropResult):
    """Ground Coulomb force phi_Z [N] at every sample of the stuck segments."""
    out = []
    for s, sl in zip(r.segments, _segment_slices(r), strict=True):
        if s.mode.sZ != 0:
            continue
        for i in range(sl.start, sl.stop):
            y = [r.Z[i], r.Zdot[i], r.z[i], r.zdot[i]]
            out.append(forces(y, r.params, s.mode, r.variant).phi_Z)
    return np.array(out)


@pytest.mark.parametrize("payload", [False, True])
def test_resting_container_sticks(payload):
    p = DropParams(V0=0.05, Delta=30.0, delta=0.0, payload=payload)
    r = simulate(p, t_end=0.1, rtol=1e-9)
    assert [e.kind for e in r.events] == ["Z-turn"]
    assert r.segments[-1].mode.sZ == 0
    _, j = _event_index(r, r.events[0].t)
    assert np.all(r.Zdot[j:] == 0.0) and np.all(r.Z[j:] == r.Z[j])
    held = _holding_forces(r)
    assert held.size > 3 and np.all(np.abs(held) <= p.Delta)
    # independent holding force of an empty container: M g - C(e)
    if not payload:
        e = p.L0 - r.Z[j]
        assert held[0] == pytest.approx(p.M * p.g - p.a * math.sqrt(e), rel=1e-12)


def test_fast_container_slides_back_at_turn():
    """At the turn the holding force M g - C(e) far exceeds Delta: no stick, it rebounds.

    Rising, the ground pushes with ``a sqrt(e) - Delta``: it would pull below
    ``e = (Delta / a)^2``, so the container leaves the ground there (``release``) and
    then clears ``Z = L0`` (``lift``); the paper's equations instead pull until ``e = 0``."""
    p = DropParams(payload=False, A=0.0, Delta=1.13)
    r = simulate(p, t_end=0.03, rtol=1e-9)
    assert [e.kind for e in r.events][:3] == ["Z-turn", "release", "lift"]
    k, _ = _event_index(r, r.events[1].t)
    assert p.L0 - r.Z[k] == pytest.approx((p.Delta / p.a) ** 2, rel=1e-6)
    assert [e.kind for e in simulate(p, t_end=0.03, rtol=1e-9, variant="paper").events][:2] \
        == ["Z-turn", "lift"]
    i, _ = _event_index(r, r.events[0].t)
    e = p.L0 - r.Z[i]
    assert abs(p.M * p.g - p.a * math.sqrt(e)) > p.Delta
    assert r.segments[1].mode.sZ == 1


def test_stuck_container_released_when_holding_force_reaches_delta():
    p = DropParams(V0=0.01, Delta=6.0, delta=0.0, alpha=0.0, A=0.0, payload_start="unloaded",
                   k=12000.0, l0=0.08, l1=0.09)
    r = simulate(p, t_end=0.08, rtol=1e-9)
    rel = _events(r, "Z-release")
    assert rel, [e.kind for e in r.events]
    i, j = _event_index(r, rel[0])
    seg = next(s for s in r.segments if s.t1 == rel[0] and s.mode.sZ == 0)
    y = [r.Z[i], r.Zdot[i], r.z[i], r.zdot[i]]
    held = forces(y, p, seg.mode, r.variant).phi_Z
    assert abs(held) == pytest.approx(p.Delta, rel=1e-8)
    assert np.all(np.abs(_holding_forces(r)) <= p.Delta * (1 + 1e-9))
    nxt = next(s for s in r.segments if s.t0 == rel[0])
    assert nxt.mode.sZ == -np.sign(held)  # slides along the net force


# ----------------------------------------------------------------------------- against solve_ivp


def _replay(r: DropResult):
    """Integrate rhs with solve_ivp over simulate's own segments and modes."""
    y = None
    for s in r.segments:
        if y is None:
            y = np.array([r.Z[0], r.Zdot[0], r.z[0], r.zdot[0]] + [0.0] * (N_STATE - 4))
        if s.mode.sZ == 0:
            y[1] = 0.0  # Z-turn: the driver sets the velocity to exactly 0
        if s.mode.sz == 0:
            y[3] = 0.0
        if s.t1 > s.t0:
            sol = solve_ivp(rhs, (s.t0, s.t1), y, method="RK45", rtol=1e-11,
                            atol=1e-13, args=(r.params, s.mode, r.variant))
            assert sol.success
            y = sol.y[:, -1].copy()
        kinds = [e.kind for e in r.events if e.t == s.t1]
        if "Z-turn" in kinds:
            y[1] = 0.0
        if "z-turn" in kinds:
            y[3] = 0.0
    return y


@pytest.mark.parametrize("variant", VARIANTS)
def test_matches_solve_ivp_segment_by_segment(variant):
    p = DropParams()
    r = simulate(p, t_end=0.05, variant=variant, rtol=1e-11)
    assert len(r.segments) >= 3
    y = _replay(r)
    scale = np.array([p.L0, p.V0, p.l1, p.V0])
    mine = np.array([r.Z[-1], r.Zdot[-1], r.z[-1], r.zdot[-1]])
    np.testing.assert_allclose(mine / scale, y[:4] / scale, rtol=0, atol=1e-7)
    # D_release is not integrated but filled in from the states (release_losses)
    integrated = [i for k, i in DISSIPATION_INDEX.items() if k != "release"]
    resid = (r.energy["dissipated"][-1] - r.energy["release"][-1]) - sum(y[i] for i in integrated)
    assert abs(resid) < 1e-7 * _kinetic0(p)
    assert abs(r.energy["coupling_work"][-1] - y[10]) < 1e-7 * _kinetic0(p)


# ----------------------------------------------------------------------------- limits


@pytest.mark.parametrize("variant", VARIANTS)
def test_tiny_payload_equals_empty_container(variant):
    base = DropParams(payload_start="equilibrium")
    r0 = simulate(base.replace(payload=False), t_end=0.05, variant=variant, rtol=1e-10)
    r1 = simulate(base.replace(m=1e-9), t_end=0.05, variant=variant, rtol=1e-10)
    assert [e.kind for e in r1.events if e.kind[0] != "z"] == [e.kind for e in r0.events]
    for e0, e1 in zip(r0.events, [e for e in r1.events if e.kind[0] != "z"], strict=True):
        assert e1.t == pytest.approx(e0.t, abs=1e-7)
    assert r1.Z[-1] == pytest.approx(r0.Z[-1], abs=1e-7 * base.L0)
    assert r1.Zdot[-1] == pytest.approx(r0.Zdot[-1], abs=1e-7 * base.V0)


def test_rigidly_held_payload_is_one_body():
    """Consistent variant, payload never slips (huge delta): a container of mass M + m."""
    base = DropParams(delta=1e6, Ba=0.01)
    r1 = simulate(base, t_end=0.05, rtol=1e-10)
    assert all(s.mode.sz == 0 for s in r1.segments)
    r0 = simulate(base.replace(payload=False, M=base.M + base.m), t_end=0.05, rtol=1e-10)
    assert [e.kind for e in r1.events] == [e.kind for e in r0.events]
    assert r1.Z[-1] == pytest.approx(r0.Z[-1], rel=1e-8)
    assert r1.Zdot[-1] == pytest.approx(r0.Zdot[-1], rel=1e-7, abs=1e-8)


# ----------------------------------------------------------------------------- result object

_ARRAYS = ["Z", "z", "Zdot", "zdot", "Zddot", "zddot", "payload_acceleration", "contact_force"]


@pytest.fixture()
def result():
    return simulate(DropParams(), t_end=0.02)


@pytest.mark.parametrize(
    "name", _ARRAYS + [pytest.param("t"),
                       pytest.param("phase")])
def test_result_arrays_read_only(result, name):
    arr = getattr(result, name)
    assert arr.shape == result.t.shape
    with pytest.raises(ValueError, match="read-only"):
        arr[0] = 1.0


def test_result_is_immutable(result):
    with pytest.raises(dataclasses.FrozenInstanceError):
        result.Z = np.zeros(3)
    with pytest.raises(TypeError):
        result.energy["total"] = np.zeros(3)
    for key, arr in result.energy.items():
        with pytest.raises(ValueError, match="read-only"):
            arr[0] = 1.0
        assert arr.shape == result.t.shape, key
    assert np.all(np.diff(result.t) >= 0.0)
    np.testing.assert_array_equal(result.payload_acceleration, result.Zddot + result.zddot)
    assert result.status == "success" and result.variant == "consistent"


# ----------------------------------------------------------------------------- validation


@pytest.mark.parametrize("t_end", [0.0, -1.0, math.inf, math.nan])
def test_simulate_rejects_bad_t_end(t_end):
    with pytest.raises(ValueError, match=r"t_end \[s\] = "):
        simulate(DropParams(), t_end=t_end)


def test_simulate_rejects_unknown_variant():
    with pytest.raises(ValueError, match=r"variant = 'printed': unknown; expected one of "
                                         r"'paper', 'consistent'"):
        simulate(DropParams(), t_end=0.01, variant="printed")


@pytest.mark.parametrize("rtol", [0.0, -1e-8, 0.1, 0.5, math.nan])
def test_simulate_rejects_bad_rtol(rtol):
    with pytest.raises(ValueError, match=r"rtol \[-\] = .*must"):
        simulate(DropParams(), t_end=0.01, rtol=rtol)


@pytest.mark.parametrize("params", [None, {"M": 1.0}, "DropParams()"])
def test_simulate_rejects_non_dropparams(params):
    with pytest.raises(ValueError, match=r"params = .*: must be a decel.DropParams"):
        simulate(params, t_end=0.01)


@pytest.mark.parametrize("name", ["M", "m", "k", "l0", "L0", "V0", "g"])
@pytest.mark.parametrize("value", [0.0, -1.0])
def test_dropparams_positive_fields(name, value):
    kw = {name: value}
    with pytest.raises(ValueError, match=rf"^{name} \[{_re(UNITS[name])}\] = {value!r}: "
                                         r"must be > 0$"):
        DropParams(**kw)


@pytest.mark.parametrize("name", ["a", "b", "c", "K", "A", "B", "Delta", "Ba", "alpha",
                                  "delta", "gap"])
def test_dropparams_nonnegative_fields(name):
    with pytest.raises(ValueError, match=rf"^{name} \[{_re(UNITS[name])}\] = -2.0: "
                                         r"must be >= 0$"):
        DropParams(**{name: -2.0})


@pytest.mark.parametrize("name", ["M", "k", "l1", "a", "Delta", "V0"])
@pytest.mark.parametrize("value", [math.inf, math.nan])
def test_dropparams_non_finite(name, value):
    with pytest.raises(ValueError, match=rf"^{name} \[{_re(UNITS[name])}\] = {value!r}: "
                                         r"must be finite$"):
        DropParams(**{name: value})


def test_dropparams_l1_below_l0():
    with pytest.raises(ValueError, match=r"l1 \[m\] = 0.05 < l0 \[m\] = 0.09: .*need l1 >= l0"):
        DropParams(l1=0.05)
    DropParams(l1=0.05, payload=False)  # no springs in an empty container


@pytest.mark.parametrize("value", [0.0, -0.01, math.nan])
def test_dropparams_bad_e_c(value):
    with pytest.raises(ValueError, match=r"e_c \[m\] = .*: must be > 0 \(or inf"):
        DropParams(e_c=value)


@pytest.mark.parametrize("value", [None, "abc"])
def test_dropparams_e_c_not_a_number(value):
    with pytest.raises(ValueError, match=r"e_c \[m\]"):
        DropParams(e_c=value)


def test_dropparams_choices():
    with pytest.raises(ValueError, match=r"payload_start = 'rest': unknown; expected one of "
                                         r"'equilibrium', 'unloaded'"):
        DropParams(payload_start="rest")
    with pytest.raises(ValueError, match=r"payload = 1: must be True or False"):
        DropParams(payload=1)
    with pytest.raises(ValueError, match=r"unknown DropParams field\(s\) \['mass'\]"):
        DropParams().replace(mass=2.0)


def _re(unit: str) -> str:
    """Escape a unit string for a regular expression."""
    import re

    return re.escape(unit)


# ----------------------------------------------------------------------------- admissibility

ADMISSIBLE = sorted(decel.presets)


@pytest.mark.parametrize("name", ADMISSIBLE)
def test_consistent_ground_never_pulls_and_payload_stays_inside(name):
    """Consistent variant, every preset: the ground pushes or is absent (N >= 0 up to the
    event location's rounding), the payload never passes the walls by more than the penalty
    law's small penetration, and the budget still closes."""
    p = decel.presets[name]
    try:
        r = simulate(p, t_end=0.3)
    except decel.SolverError as exc:  # a container that bottoms out: said, not hidden
        assert "deflection reached L0" in str(exc)
        return
    scale = max(float(np.max(r.ground_force)), 1.0)
    assert np.min(r.ground_force) >= -1e-9 * scale
    assert np.all(r.ground_force[r.phase == 0] == 0.0)
    e0 = r.energy["total"][0]
    assert np.max(np.abs(r.energy["residual"])) < 1e-5 * e0
    if p.payload:
        c = p.clearance
        e = np.clip(p.L0 - r.Z, 0.0, None)
        # the penetration the penalty allows: the payload's momentum against k_wall
        d_max = p.V0 * math.sqrt(p.m / p.k_wall) * 1.5
        assert np.all(r.z <= c + d_max) and np.all(e - c - r.z <= d_max)
        strikes = [ev for ev in r.events if ev.kind == "wall"]
        assert all(ev.speed is not None and ev.speed > 0.0 for ev in strikes)


def test_the_damped_contour_drop_lifts_off():
    r = simulate(decel.presets["contour-eps6000-H1-damped"], t_end=0.3)
    kinds = [e.kind for e in r.events]
    assert "release" in kinds and "lift" in kinds
    assert np.any(r.Z > r.params.L0)  # in flight after the release


def test_the_paper_variant_pulls_as_printed():
    """The printed equations keep contact until Z = L0: the ground pulls (N < 0)."""
    r = simulate(decel.presets["contour-eps6000-H1-damped"], t_end=0.3, variant="paper")
    assert np.min(r.ground_force) < -1.0
    assert "release" not in [e.kind for e in r.events]


def test_wall_strike_is_a_penalty_impact():
    """An undamped wall is elastic: the payload leaves it as fast as it came (the book's earlier
    law with c_wall = 0, and the restitution law at e = 1)."""
    for p in (decel.presets["energy-balance"].replace(wall_law="hunt-crossley", c_wall=0.0,
                                                      alpha=0.0, delta=0.0),
              decel.presets["energy-balance"].replace(wall_law="restitution",
                                                      wall_restitution=1.0, alpha=0.0,
                                                      delta=0.0)):
        _elastic_strike(p)


def _elastic_strike(p):
    r = simulate(p, t_end=0.05, rtol=1e-10)
    on = [e for e in r.events if e.kind == "wall"][0]
    off = [e for e in r.events if e.kind == "wall-off" and e.t > on.t][0]
    assert r.energy["wall_damping"][-1] == 0.0
    i, _ = _event_index(r, off.t)
    assert np.max(r.wall_force) > 0.0
    # strike duration of a stiff spring: about pi sqrt(m / k_wall) (the springs are soft)
    assert off.t - on.t == pytest.approx(math.pi * math.sqrt(p.m / p.k_wall), rel=0.2)


def test_budget_closes_across_consecutive_off_ground_segments():
    """On grass at 10 m/s the container leaves the ground and the payload strikes the wall
    while it is off: two off-the-ground segments in a row, one release loss."""
    from decel.analysis.ground import Ground
    from decel.paper import grounds as gr

    # a stiff, damped grass (the calibration of the wall-less model): the container is
    # released while still deflected, and the payload strikes before it has lifted off
    grass = Ground(name="grass", stiffness_scale=10.0, damping=475.409)
    p = gr.on_ground(gr.default_base(), grass).replace(V0=10.0)
    r = simulate(p, t_end=0.1, rtol=gr.RTOL)
    kinds = [e.kind for e in r.events]
    i = kinds.index("release")
    assert kinds[i + 1] == "wall"  # the wall strike splits the off-the-ground stretch
    assert np.max(np.abs(r.energy["residual"])) < 1e-5 * r.energy["total"][0]
    assert np.all(np.diff(r.energy["release"]) >= 0.0)


@pytest.mark.parametrize("k", [10.0, 50.0])
def test_a_start_with_the_payload_inside_the_wall_is_refused(k):
    """Issue 19: with soft springs the payload's equilibrium lies outside the rattle space; the
    consistent variant would start it inside the wall (the wall never acts). A ValueError
    naming the suspension's inputs, the start and the clearance, in simulate and in sweep."""
    p = decel.presets["energy-balance"].replace(k=k)
    z0 = decel.solvers.drop.initial_state(p)[2]
    assert abs(z0) >= p.clearance
    with pytest.raises(ValueError, match=rf"k \[N/m\] = {k:g}.*outside the rattle space"):
        simulate(p, t_end=0.05)
    with pytest.raises(ValueError, match=r"point 1 \(and 0 more\) of 2: k \[N/m\]"):
        decel.sweep(decel.presets["energy-balance"], over={"k": [1200.0, k]}, t_end=0.05)
    assert simulate(p, t_end=0.05, variant="paper").status == "success"  # no wall there
    unloaded = p.replace(payload_start="unloaded")  # z(0) = 0: inside the rattle space
    assert simulate(unloaded, t_end=0.05).status == "success"


def test_an_inadmissible_start_is_an_infeasible_design():
    prob = Problem(base=decel.presets["energy-balance"], variables={"k": (5.0, 5000.0)},
                   heights=(1.0, 2.0))
    e = evaluate(prob, [[10.0], [1200.0]])
    assert not e.ok[0] and not e.feasible[0] and np.isinf(e.peak_g[0])
    assert e.ok[1] and np.isfinite(e.peak_g[1])


def test_a_floor_strike_on_the_ground_goes_into_the_ground():
    """The rule for a floor strike while the container is on the ground: the flattened wall
    under the payload is backed by the ground, so the strike's force passes into the ground
    (the payload feels it, the container's shell does not). Then the momentum balance of
    container and payload is d/dt (M Z' + m (Z' + z')) = N + W_floor - (M + m) g (no air
    drag in this preset): the change of the total momentum equals the ground's impulse, the
    floor strike's included, plus gravity's. Were the strike applied to the container
    instead, W_floor would drop out and the balance would fail by the strike's impulse."""
    p = decel.presets["concrete-2m"]
    assert p.Ba == 0.0
    r = decel.simulate(p, t_end=0.05, max_step=2e-6)
    on_ground = np.zeros(r.t.size, dtype=bool)  # samples of segments in contact, on the floor
    for seg in r.segments:
        if seg.mode.contact and seg.mode.wall < 0:
            on_ground |= (r.t >= seg.t0) & (r.t <= seg.t1)
    assert on_ground.any()  # the drop has a floor strike on the ground
    momentum = p.M * r.Zdot + p.m * (r.Zdot + r.zdot)
    floor = np.where(on_ground, r.wall_force, 0.0)
    external = r.ground_force + floor - (p.M + p.m) * p.g

    def integral(f):
        return float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(r.t)))

    scale = (p.M + p.m) * p.V0  # the impact momentum [N s]
    assert abs(momentum[-1] - momentum[0] - integral(external)) < 1e-5 * scale
    strike = integral(floor)
    assert strike > 0.05 * scale  # the strike's impulse is not negligible
    assert abs(momentum[-1] - momentum[0] - (integral(external) - strike)) > 0.04 * scale


def test_a_linear_spring_oscillates_at_its_closed_form_in_free_flight():
    """Suspension "linear" (issue 21): in free flight gravity cancels from the relative
    motion, so a payload released at its static equilibrium -m g / k oscillates about 0 as
    z = -(m g / k) cos(w t), w = sqrt(k (M + m) / (M m)); its linearization has ks = k."""
    from decel.model.linearize import linear_stiffnesses

    p = decel.presets["energy-balance"].replace(suspension="linear", k=1700.0, gap=5.0,
                                                alpha=0.0, delta=0.0)
    r = simulate(p, t_end=0.2, rtol=1e-11, max_step=1e-3)
    assert not any(e.kind == "touch" for e in r.events)
    w = math.sqrt(p.k * (p.M + p.m) / (p.M * p.m))
    np.testing.assert_allclose(r.z, -(p.m * p.g / p.k) * np.cos(w * r.t), atol=1e-9)
    assert linear_stiffnesses(p.replace(gap=0.0))[1] == pytest.approx(p.k)
    with pytest.raises(ValueError, match="suspension"):
        p.replace(suspension="leaf")
