"""Tests of decel.model.equations: forces and right-hand sides of the "paper" and "consistent"
variants.

Free fall, Newton's third law, stuck (Coulomb) modes, the contact force against
decel.contact, and the power balance: along any state the rate of change of the mechanical
energy plus the dissipation rates (minus the paper variant's coupling power) vanishes.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from _hyp import examples
from hypothesis import given, settings
from hypothesis import strategies as st

from decel import contact, springs
from decel.model.equations import N_STATE, VARIANTS, Mode, contact_elastic, forces, rhs
from decel.model.params import DropParams

# a parameter set with every force switched on (shell with a phase II, linear K, air drag)
FULL = DropParams(M=1.3, m=0.7, k=900.0, l0=0.08, l1=0.095, L0=0.12, a=2600.0, b=7.8e6,
                  c=60.0, e_c=0.0169, K=5000.0, A=40.0, B=3.0, Delta=2.5, Ba=0.02,
                  alpha=0.8, delta=1.5, payload_start="unloaded")


def _state(Z, Zd, z, zd):
    return [Z, Zd, z, zd] + [0.0] * (N_STATE - 4)


def _spring(z, p):
    return float(springs.force(z, k=p.k, l0=p.l0, l1=p.l1))


def _elastic(Z, p, phase):
    """Independent contact force: a sqrt(e) + K e + b e^2 (I) or 4 a sqrt(e) + K e + c (II)."""
    e = max(p.L0 - Z, 0.0)
    if phase == 1:
        return p.a * math.sqrt(e) + p.K * e + p.b * e * e
    return 4 * p.a * math.sqrt(e) + p.K * e + p.c


def _external(y, p, mode):
    """External forces on container + payload except the ground Coulomb force [N]."""
    Z, Zd = y[0], y[1]
    F = -(p.M + p.m) * p.g - p.Ba * Zd * abs(Zd)
    if mode.contact:
        F += _elastic(Z, p, mode.phase) - p.A * Zd - p.B * Zd * abs(Zd)
    return F


# ----------------------------------------------------------------------------- strategies

L_Z = st.floats(1e-3, 10.0)  # speed magnitudes [m/s]


@st.composite
def states_and_modes(draw, p=FULL, allow_stuck=True):
    contact_on = draw(st.booleans())
    phase = draw(st.sampled_from([1, 2])) if contact_on else 1
    sZ = draw(st.sampled_from([-1, 0, 1] if (contact_on and allow_stuck) else [-1, 1]))
    sz = draw(st.sampled_from([-1, 0, 1] if allow_stuck else [-1, 1]))
    if contact_on:
        Z = draw(st.floats(0.2 * p.L0, p.L0))
    else:
        Z = draw(st.floats(p.L0 * (1 + 1e-9), 3.0))
    Zd = sZ * draw(L_Z)
    z = draw(st.floats(-0.05, 0.05))
    zd = sz * draw(L_Z)
    return _state(Z, Zd, z, zd), Mode(contact_on, phase, sZ, sz)


# ----------------------------------------------------------------------------- free fall

FREE = DropParams(delta=0.0, alpha=0.7, payload_start="unloaded")


@pytest.mark.parametrize("sz", [-1, 1])
def test_free_fall_consistent_has_no_relative_motion(sz):
    fr = forces(_state(1.0, -3.0, 0.0, 0.0), FREE, Mode(False, 1, -1, sz), "consistent")
    assert fr.Zdd == pytest.approx(-FREE.g, rel=1e-15)
    assert fr.zdd == 0.0
    assert fr.elastic == 0.0 and fr.spring == 0.0


def test_free_fall_paper_relative_coordinate_sags():
    """Printed payload equation: (M + m) z'' = -m g in free fall, so z'' = -m g / (M + m)."""
    fr = forces(_state(1.0, -3.0, 0.0, 0.0), FREE, Mode(False, 1, -1, -1), "paper")
    assert fr.Zdd == pytest.approx(-FREE.g, rel=1e-15)
    assert fr.zdd == pytest.approx(-FREE.m * FREE.g / (FREE.M + FREE.m), rel=1e-15)


def test_free_fall_payload_stuck_by_coulomb_holds_with_zero_force():
    p = DropParams(delta=3.0, payload_start="unloaded")
    fr = forces(_state(1.0, -3.0, 0.0, 0.0), p, Mode(False, 1, -1, 0), "consistent")
    assert fr.Zdd == pytest.approx(-p.g) and fr.zdd == 0.0
    assert fr.phi_z == pytest.approx(0.0, abs=1e-12)  # weightless: nothing to hold


def test_empty_container_ignores_payload():
    p = FULL.replace(payload=False)
    y = _state(0.9 * p.L0, -2.0, 0.03, 1.0)
    fr = forces(y, p, Mode(True, 1, -1, 1), "consistent")
    # moving down at 2 m/s: A, B, Ba and Delta all push up (-B Zd |Zd| = +4 B)
    expected = (-p.M * p.g + _elastic(y[0], p, 1) + p.A * 2.0 + p.B * 4.0 + p.Delta
                + p.Ba * 4.0) / p.M
    assert fr.Zdd == pytest.approx(expected, rel=1e-13)
    assert fr.zdd == 0.0
    d = rhs(0.0, y, p, Mode(True, 1, -1, 1), "paper")
    assert d[1] == pytest.approx(expected, rel=1e-13)
    assert d[8] == d[9] == d[10] == 0.0


# ----------------------------------------------------------------------------- Newton


@settings(max_examples=examples(200), deadline=None)
@given(states_and_modes())
def test_consistent_momentum_balance(sm):
    """M Zdd + m (Zdd + zdd) = all external forces (gravity, contact, damping, air)."""
    y, mode = sm
    fr = forces(y, FULL, mode, "consistent")
    lhs = FULL.M * fr.Zdd + FULL.m * (fr.Zdd + fr.zdd)
    rhs_ = _external(y, FULL, mode) + fr.phi_Z
    scale = (FULL.M + FULL.m) * FULL.g + abs(_external(y, FULL, mode)) + FULL.Delta
    assert lhs == pytest.approx(rhs_, abs=1e-12 * scale)
    if mode.sZ != 0:
        assert fr.phi_Z == (-FULL.Delta * mode.sZ if mode.contact else 0.0)


@settings(max_examples=examples(200), deadline=None)
@given(states_and_modes())
def test_payload_equation_both_variants(sm):
    y, mode = sm
    z, zd = y[2], y[3]
    P = _spring(z, FULL) - FULL.alpha * zd
    cons = forces(y, FULL, mode, "consistent")
    pap = forces(y, FULL, mode, "paper")
    scale = FULL.m * FULL.g + abs(P) + FULL.delta
    assert cons.spring == pytest.approx(_spring(z, FULL), rel=1e-13, abs=1e-13)
    # consistent: m (Zdd + zdd) = -m g + P + phi_z ; paper: (M + m) zdd = -m g + P + phi_z
    assert FULL.m * (cons.Zdd + cons.zdd) == pytest.approx(
        -FULL.m * FULL.g + P + cons.phi_z, abs=1e-12 * scale)
    assert (FULL.M + FULL.m) * pap.zdd == pytest.approx(
        -FULL.m * FULL.g + P + pap.phi_z, abs=1e-12 * scale)
    # paper container: one-way reaction f(z), no damping reaction
    if mode.sZ != 0:
        F = _external(y, FULL, mode) + FULL.m * FULL.g  # container's own external forces
        assert FULL.M * pap.Zdd == pytest.approx(F + pap.phi_Z - _spring(z, FULL),
                                                 abs=1e-12 * (abs(F) + scale))
    if mode.sz != 0:
        assert cons.phi_z == -FULL.delta * mode.sz == pap.phi_z


# ----------------------------------------------------------------------------- stuck modes


@pytest.mark.parametrize("variant", VARIANTS)
def test_both_stuck_hold_exactly(variant):
    p = FULL
    y = _state(0.9 * p.L0, 0.0, -0.02, 0.0)
    fr = forces(y, p, Mode(True, 1, 0, 0), variant)
    assert fr.Zdd == 0.0 and fr.zdd == 0.0
    el, f = _elastic(y[0], p, 1), _spring(y[2], p)
    # payload: 0 = -m g + f + phi_z ; container: 0 = -M g + C - (reaction) + phi_Z
    assert fr.phi_z == pytest.approx(p.m * p.g - f, rel=1e-13)
    if variant == "consistent":
        assert fr.phi_Z == pytest.approx((p.M + p.m) * p.g - el, rel=1e-13)
    else:
        assert fr.phi_Z == pytest.approx(p.M * p.g - el + f, rel=1e-13)
    d = rhs(0.0, y, p, Mode(True, 1, 0, 0), variant)
    assert d[:4] == [0.0, 0.0, 0.0, 0.0]


@pytest.mark.parametrize("variant", VARIANTS)
def test_container_stuck_payload_sliding(variant):
    p = FULL
    y = _state(0.93 * p.L0, 0.0, 0.01, -0.4)
    mode = Mode(True, 2, 0, -1)
    fr = forces(y, p, mode, variant)
    assert fr.Zdd == 0.0
    P = _spring(y[2], p) - p.alpha * y[3] + p.delta  # sz = -1: friction pushes up
    el = _elastic(y[0], p, 2)
    if variant == "consistent":
        assert fr.zdd == pytest.approx((-p.m * p.g + P) / p.m, rel=1e-13)
        assert fr.phi_Z == pytest.approx(p.M * p.g - el + P, rel=1e-13)
    else:
        assert fr.zdd == pytest.approx((-p.m * p.g + P) / (p.M + p.m), rel=1e-13)
        assert fr.phi_Z == pytest.approx(p.M * p.g - el + _spring(y[2], p), rel=1e-13)


def test_payload_stuck_container_sliding_consistent():
    """Payload stuck: the pair moves as one body of mass M + m."""
    p = FULL
    y = _state(0.95 * p.L0, -1.5, -0.01, 0.0)
    fr = forces(y, p, Mode(True, 1, -1, 0), "consistent")
    assert fr.zdd == 0.0
    assert fr.Zdd == pytest.approx((_external(y, p, Mode(True, 1, -1, 0)) + p.Delta)
                                   / (p.M + p.m), rel=1e-13)
    P0 = _spring(y[2], p)
    assert p.m * fr.Zdd == pytest.approx(-p.m * p.g + P0 + fr.phi_z, rel=1e-12)


# ----------------------------------------------------------------------------- contact force


def test_contact_elastic_matches_shell_force():
    E, h, R, nu = 3.0e9, 4.78e-3, 0.12, 0.35
    a, b, c = contact.force_coefficients(E=E, h=h, R=R, nu=nu)
    e_c = contact.critical_deflection(h=h, nu=nu)
    p = DropParams(a=a, b=b, c=c, e_c=e_c, L0=R, K=0.0)
    for e in np.linspace(0.0, 3 * e_c, 31):
        phase = 1 if e <= e_c else 2
        ref = float(contact.force(e, a=a, b=b, c=c, e_c=e_c))
        assert contact_elastic(e, p, phase) == pytest.approx(ref, rel=1e-13, abs=1e-12)
    # the printed jump at the phase change: F_II - F_I = 3 a sqrt(e_c) + c - b e_c^2
    jump = contact_elastic(e_c, p, 2) - contact_elastic(e_c, p, 1)
    assert jump == pytest.approx(3 * a * math.sqrt(e_c) + c - b * e_c**2, rel=1e-12)
    # a linear K adds K e in both phases
    pk = p.replace(K=1234.0)
    for phase in (1, 2):
        diff = contact_elastic(0.01, pk, phase) - contact_elastic(0.01, p, phase)
        assert diff == pytest.approx(12.34, rel=1e-12)


@pytest.mark.parametrize("variant", VARIANTS)
def test_forces_report_contact_force_only_in_contact(variant):
    y = _state(0.9 * FULL.L0, -1.0, 0.0, 1.0)
    on = forces(y, FULL, Mode(True, 1, -1, 1), variant)
    off = forces(y, FULL, Mode(False, 1, -1, 1), variant)
    assert on.elastic == pytest.approx(_elastic(y[0], FULL, 1), rel=1e-14)
    assert off.elastic == 0.0 and off.phi_Z == 0.0


# ----------------------------------------------------------------------------- power balance


@settings(max_examples=examples(150), deadline=None)
@given(states_and_modes(), st.sampled_from(VARIANTS))
def test_dissipation_rates_nonnegative(sm, variant):
    y, mode = sm
    d = rhs(0.0, y, FULL, mode, variant)
    assert len(d) == N_STATE
    assert d[0] == y[1] and d[2] == y[3]
    assert all(x >= 0.0 for x in d[4:10]), d[4:10]
    # each channel is its named power
    Zd, zd = y[1], y[3]
    on = mode.contact
    assert d[4] == pytest.approx(FULL.A * Zd * Zd if on else 0.0, rel=1e-13)
    assert d[5] == pytest.approx(FULL.B * abs(Zd) ** 3 if on else 0.0, rel=1e-13)
    assert d[6] == pytest.approx(FULL.Delta * abs(Zd) if on else 0.0, rel=1e-13)
    assert d[7] == pytest.approx(FULL.Ba * abs(Zd) ** 3, rel=1e-13)
    assert d[8] == pytest.approx(FULL.alpha * zd * zd, rel=1e-13)
    assert d[9] == pytest.approx(FULL.delta * abs(zd), rel=1e-13)


def _mech_energy_rate(y, d, p, mode, variant):
    """d/dt of the mechanical energy of decel.model.energy along the rhs ``d``."""
    Z, Zd, z, zd = y[:4]
    Zdd, zdd = d[1], d[3]
    el = _elastic(Z, p, mode.phase) if mode.contact else 0.0
    f = _spring(z, p)
    if variant == "consistent":
        return (p.M * Zd * Zdd + p.m * (Zd + zd) * (Zdd + zdd) + p.M * p.g * Zd
                + p.m * p.g * (Zd + zd) - f * zd - el * Zd)
    return (p.M * Zd * Zdd + (p.M + p.m) * zd * zdd + p.M * p.g * Zd + p.m * p.g * zd
            - f * zd - el * Zd)


@settings(max_examples=examples(200), deadline=None)
@given(states_and_modes(), st.sampled_from(VARIANTS))
def test_power_balance(sm, variant):
    """dE/dt + sum of dissipation rates - coupling power = 0 at every state and mode."""
    y, mode = sm
    d = rhs(0.0, y, FULL, mode, variant)
    dE = _mech_energy_rate(y, d, FULL, mode, variant)
    total = dE + sum(d[4:10]) - d[10]
    scale = sum(abs(x) for x in d[4:10]) + (FULL.M + FULL.m) * FULL.g * 10.0 + abs(d[10])
    scale += abs(_elastic(y[0], FULL, mode.phase)) * 10.0
    assert total == pytest.approx(0.0, abs=1e-11 * scale)
    if variant == "consistent":
        assert d[10] == 0.0
    else:
        assert d[10] == pytest.approx(-_spring(y[2], FULL) * y[1], rel=1e-13, abs=1e-15)


def test_rhs_is_pure():
    y = _state(0.9 * FULL.L0, -1.0, 0.01, 0.5)
    y_copy = list(y)
    mode = Mode(True, 1, -1, 1)
    a = rhs(0.0, y, FULL, mode, "consistent")
    b = rhs(123.0, np.array(y), FULL, mode, "consistent")
    assert y == y_copy
    assert a == pytest.approx(b, rel=0, abs=0)
