"""Tests of decel.exact: closed forms against quadrature, limits, symmetries, validation."""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
from _hyp import examples
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp
from scipy.special import beta as beta_fn
from scipy.special import betainc

from decel import contact
from decel import exact as ex
from decel.exact import phase1

PAPER = dict(E=4.75e7, h=4.78e-3, R=0.12, nu=0.35)
M = 4.0  # container mass of Fig. "pingpongmodel" [kg]
REL = 1e-12  # agreement of exact forms with quadrature [-]


def _coeffs():
    a, b, c = contact.force_coefficients(**PAPER)
    return a, b, c, contact.critical_deflection(h=PAPER["h"], nu=PAPER["nu"])


def _u1(a, b):
    return lambda z: 2 * mpmath.mpf(a) / 3 * z**1.5 + mpmath.mpf(b) / 3 * z**3


def _u2(a, c):
    return lambda z: 8 * mpmath.mpf(a) / 3 * z**1.5 + mpmath.mpf(c) * z


def _zmax1_mp(a, b, m, V0):
    """Turning point of phase I by root finding on the energy (independent of Q1) [m]."""
    with mpmath.workdps(40):
        u = _u1(a, b)
        e = mpmath.mpf(m) * mpmath.mpf(V0) ** 2 / 2
        return mpmath.findroot(lambda z: u(z) - e, mpmath.mpf(ex.phase1_max_deflection(
            a=a, b=b, m=m, V0=V0)))


PHASE1_CASES = [  # (a, b, m, V0): paper shell at two speeds, Hertz-dominated, b only
    (*_coeffs()[:2], M, 4.43),
    (*_coeffs()[:2], M, 0.1),
    (50.0, 1.0, 1.0, 0.5),
    (0.0, 2.0e5, 2.0, 1.0),
]


# --------------------------------------------------------------------------- phase I
@pytest.mark.parametrize("a, b, m, V0", PHASE1_CASES)
@pytest.mark.parametrize("frac", [0.05, 0.3, 0.62, 0.9, 0.999, 1 - 1e-9, 1.0])
def test_phase1_against_quadrature(a, b, m, V0, frac):
    zt = _zmax1_mp(a, b, m, V0)
    assert abs(ex.phase1_max_deflection(a=a, b=b, m=m, V0=V0) / zt - 1) < 1e-14
    Z = float(zt) * frac
    t = ex.phase1_time(Z, a=a, b=b, m=m, V0=V0)
    ref = ex.time_quad(Z, potential=_u1(a, b), m=m, Z0=0.0, V0=V0, Z_turn=zt, dps=30)
    assert t == pytest.approx(ref, rel=REL)


def test_quadrature_converges_with_precision():
    a, b, m, V0 = PHASE1_CASES[0]
    zt = _zmax1_mp(a, b, m, V0)
    lo, hi = (ex.time_quad(float(zt), potential=_u1(a, b), m=m, Z0=0.0, V0=V0, Z_turn=zt,
                           dps=d) for d in (20, 40))
    assert lo == pytest.approx(hi, rel=1e-15)


def test_phase1_branches_meet_at_switch():
    """Direct F1 below SWITCH, turning-point form above: continuous across Q1 Z^(3/2) = SWITCH."""
    a, b, m, V0 = PHASE1_CASES[0]
    zs = ex.phase1_max_deflection(a=a, b=b, m=m, V0=V0) * phase1.SWITCH ** (2 / 3)
    lo, hi = (ex.phase1_time(zs * f, a=a, b=b, m=m, V0=V0) for f in (1 - 1e-10, 1 + 1e-10))
    zdot = math.sqrt(V0**2 - 2 * float(_u1(a, b)(mpmath.mpf(zs))) / m)
    assert hi - lo == pytest.approx(2e-10 * zs / zdot, rel=1e-4)   # no jump, just dt = dZ/Z'


@pytest.mark.parametrize("frac", [0.1, 0.5, 0.8, 1.0])
def test_phase1_hertz_closed_form(frac):
    """b = 0: t = (2/(3 V0)) Q1^(-2/3) B(X; 2/3, 1/2), X = Q1 Z^(3/2), Q1 = 4a/(3 m V0^2)."""
    a, m, V0 = 41.55, 4.0, 2.0
    q1 = 4 * a / (3 * m * V0**2)
    zmax = q1 ** (-2 / 3)
    assert ex.phase1_max_deflection(a=a, b=0.0, m=m, V0=V0) == pytest.approx(zmax, rel=1e-14)
    Z = frac * zmax
    x = min(q1 * Z**1.5, 1.0)
    closed = 2 / (3 * V0) * zmax * betainc(2 / 3, 0.5, x) * beta_fn(2 / 3, 0.5)
    assert ex.phase1_time(Z, a=a, b=0.0, m=m, V0=V0) == pytest.approx(closed, rel=1e-13)


def test_phase1_time_is_dt_dz_consistent():
    """dt/dZ = 1/Z' with Z'^2 = V0^2 - 2 U_I(Z)/m (central differences)."""
    a, b, m, V0 = PHASE1_CASES[0]
    zmax = ex.phase1_max_deflection(a=a, b=b, m=m, V0=V0)
    for frac in (0.2, 0.55, 0.8):
        Z, dz = frac * zmax, 1e-6 * zmax
        slope = (ex.phase1_time(Z + dz, a=a, b=b, m=m, V0=V0)
                 - ex.phase1_time(Z - dz, a=a, b=b, m=m, V0=V0)) / (2 * dz)
        zdot = math.sqrt(V0**2 - 2 * float(_u1(a, b)(mpmath.mpf(Z))) / m)
        assert slope == pytest.approx(1 / zdot, rel=1e-8)


def test_phase1_speed_sign_is_ignored():
    a, b, m, V0 = PHASE1_CASES[0]
    assert ex.phase1_time(0.01, a=a, b=b, m=m, V0=-V0) == ex.phase1_time(0.01, a=a, b=b, m=m,
                                                                          V0=V0)


@settings(max_examples=examples(25), deadline=None)
@given(a=st.floats(1.0, 1e3), b=st.floats(0.0, 1e6), m=st.floats(0.1, 10.0),
       V0=st.floats(0.05, 10.0), f1=st.floats(0.0, 1.0), f2=st.floats(0.0, 1.0))
def test_phase1_time_monotone(a, b, m, V0, f1, f2):
    zmax = ex.phase1_max_deflection(a=a, b=b, m=m, V0=V0)
    lo, hi = sorted((f1, f2))
    t_lo, t_hi = (ex.phase1_time(f * zmax, a=a, b=b, m=m, V0=V0) for f in (lo, hi))
    assert 0.0 <= t_lo <= t_hi
    if hi - lo > 1e-6:
        assert t_lo < t_hi


# --------------------------------------------------------------------------- printed phase I
def test_printed_phase1_slips_at_first_order():
    """Printed/correct - 1 = (2/5)(s' - 3a/2) Z^(3/2)/(m V0^2) + O(Z^3), s' = sqrt(a^2 + b m V0^2).

    So the printed formula is right only to first order in Z; at half the printed range it is
    off by several per cent for the paper's shell.
    """
    a, b, m, V0 = PHASE1_CASES[0]
    slope = 0.4 * (math.sqrt(a * a + b * m * V0 * V0) - 1.5 * a) / (m * V0 * V0)
    for Z in (1e-5, 1e-4):
        ratio = (ex.phase1_time_printed(Z, a=a, b=b, m=m, V0=V0)
                 / ex.phase1_time(Z, a=a, b=b, m=m, V0=V0))
        assert (ratio - 1) / Z**1.5 == pytest.approx(slope, rel=5 * slope * Z**1.5)
    zmax = ex.phase1_max_deflection(a=a, b=b, m=m, V0=V0)
    zp = zmax * 0.5
    rel = ex.phase1_time_printed(zp, a=a, b=b, m=m, V0=V0) / ex.phase1_time(zp, a=a, b=b, m=m,
                                                                            V0=V0) - 1
    assert rel > 0.05


def test_printed_phase1_domain_ends_before_zmax():
    a, b, m, V0 = PHASE1_CASES[0]
    zmax = ex.phase1_max_deflection(a=a, b=b, m=m, V0=V0)
    with pytest.raises(ValueError, match=r"Z \[m\] = .*printed formula is real only"):
        ex.phase1_time_printed(0.99 * zmax, a=a, b=b, m=m, V0=V0)
    with pytest.raises(ValueError, match=r"b \[N/m\^2\] = 0.0: the printed Q1"):
        ex.phase1_time_printed(1e-3, a=a, b=0.0, m=m, V0=V0)


# --------------------------------------------------------------------------- phase II
PHASE2_CASES = [  # (a, c, m, Zc, Vc): complex root pair (paper shell), three real roots, c = 0
    (_coeffs()[0], _coeffs()[2], M, _coeffs()[3], 4.0),
    (1.0, 50.0, 1.0, 1e-4, 1e-3),
    (41.55, 0.0, 4.0, 0.01, 1.0),
]


@pytest.mark.parametrize("a, c, m, Zc, Vc", PHASE2_CASES)
@pytest.mark.parametrize("frac", [0.0, 0.3, 0.9, 0.999, 1.0])
def test_phase2_against_quadrature(a, c, m, Zc, Vc, frac):
    zmax = ex.phase2_max_deflection(a=a, c=c, m=m, Zc=Zc, Vc=Vc)
    e2 = m * Vc**2 / 2 + float(_u2(a, c)(mpmath.mpf(Zc)))
    assert float(_u2(a, c)(mpmath.mpf(zmax))) == pytest.approx(e2, rel=1e-14)
    with mpmath.workdps(40):
        zt = mpmath.findroot(lambda z: _u2(a, c)(z) - mpmath.mpf(m) * mpmath.mpf(Vc) ** 2 / 2
                             - _u2(a, c)(mpmath.mpf(Zc)), mpmath.mpf(zmax))
    Z = min(Zc + frac * (zmax - Zc), zmax)
    t = ex.phase2_time(Z, a=a, c=c, m=m, Zc=Zc, Vc=Vc)
    ref = ex.time_quad(Z, potential=_u2(a, c), m=m, Z0=Zc, V0=Vc, Z_turn=zt, dps=30)
    assert t == pytest.approx(ref, rel=REL, abs=1e-300)


def test_phase2_c0_equals_hertz_phase1():
    """c = 0, Zc = 0: m Z'' = -4a sqrt(Z) is phase I with a -> 4a, b = 0 (elliptic vs 2F1)."""
    a, m, V = 41.55, 4.0, 1.5
    zmax = ex.phase2_max_deflection(a=a, c=0.0, m=m, Zc=0.0, Vc=V)
    assert zmax == pytest.approx(ex.phase1_max_deflection(a=4 * a, b=0.0, m=m, V0=V), rel=1e-14)
    for frac in (0.2, 0.7, 1.0):
        assert ex.phase2_time(frac * zmax, a=a, c=0.0, m=m, Zc=0.0, Vc=V) == pytest.approx(
            ex.phase1_time(frac * zmax, a=4 * a, b=0.0, m=m, V0=V), rel=1e-13)


def test_phase2_time_is_dt_dz_consistent():
    a, c, m, Zc, Vc = PHASE2_CASES[0]
    zmax = ex.phase2_max_deflection(a=a, c=c, m=m, Zc=Zc, Vc=Vc)
    for Z in (Zc + 0.3 * (zmax - Zc), Zc + 0.8 * (zmax - Zc)):
        dz = 1e-6 * Z
        slope = (ex.phase2_time(Z + dz, a=a, c=c, m=m, Zc=Zc, Vc=Vc)
                 - ex.phase2_time(Z - dz, a=a, c=c, m=m, Zc=Zc, Vc=Vc)) / (2 * dz)
        du = float(_u2(a, c)(mpmath.mpf(Z)) - _u2(a, c)(mpmath.mpf(Zc)))
        assert slope == pytest.approx(1 / math.sqrt(Vc**2 - 2 * du / m), rel=1e-8)


@pytest.mark.parametrize("a, c, m, Zc, Vc", PHASE2_CASES[:2])
def test_phase2_printed_readings(a, c, m, Zc, Vc):
    """The repaired reading reproduces phase2_time (up to the printed +-); the literal does not."""
    zmax = ex.phase2_max_deflection(a=a, c=c, m=m, Zc=Zc, Vc=Vc)
    for frac in (0.3, 0.9):
        Z = Zc + frac * (zmax - Zc)
        t = ex.phase2_time(Z, a=a, c=c, m=m, Zc=Zc, Vc=Vc)
        rep = ex.phase2_time_printed(Z, a=a, c=c, m=m, Zc=Zc, Vc=Vc, reading="repaired")
        assert abs(rep.real) == pytest.approx(t, rel=1e-10)
        assert abs(rep.imag) < 1e-10 * t
        lit = ex.phase2_time_printed(Z, a=a, c=c, m=m, Zc=Zc, Vc=Vc)
        assert abs(lit - t) > 0.1 * t


# --------------------------------------------------------------------------- oscillator
def _power_period(Z0, k, p, m):
    """Period [s] of m x'' = -k sign(x)|x|^p from rest at Z0: Beta-function closed form."""
    n = p + 1
    return 4 * math.sqrt(m * n / (2 * k)) * Z0 ** ((1 - p) / 2) * beta_fn(1 / n, 0.5) / n


@pytest.mark.parametrize("Z0", [1e-4, 3e-3, 0.02])
def test_period_pure_powers(Z0):
    kw = dict(c=0.0, e_c=1.0, m=M)
    assert ex.period(Z0, a=41.55, b=0.0, **kw) == pytest.approx(
        _power_period(Z0, 41.55, 0.5, M), rel=1e-13)
    assert ex.period(-Z0, a=0.0, b=1.2e5, **kw) == pytest.approx(
        _power_period(Z0, 1.2e5, 2.0, M), rel=1e-13)


def test_period_scales_as_quarter_power_for_hertz():
    kw = dict(a=41.55, b=0.0, c=0.0, e_c=1.0, m=M)
    assert ex.period(16e-4, **kw) / ex.period(1e-4, **kw) == pytest.approx(2.0, rel=1e-13)


def test_period_small_amplitude_limit():
    """T/T_Hertz - 1 -> 0 like Z0^(3/2) (ratio b Z0^2 / (a sqrt Z0)) for the paper's shell."""
    a, b, c, e_c = _coeffs()
    dev = [ex.period(z, a=a, b=b, c=c, e_c=e_c, m=M) / _power_period(z, a, 0.5, M) - 1
           for z in (1e-6, 4e-6)]
    assert dev[0] < 0 and dev[1] < 0   # the b Z^2 term stiffens: shorter period
    assert dev[1] / dev[0] == pytest.approx(8.0, rel=1e-3)


@pytest.mark.parametrize("Z0", [8e-3, 0.012, 0.02, 0.04])
def test_period_exact_against_quadrature(Z0):
    a, b, c, e_c = _coeffs()
    kw = dict(a=a, b=b, c=c, e_c=e_c, m=M)
    assert ex.period(Z0, **kw) == pytest.approx(ex.period(Z0, method="quad", dps=30, **kw),
                                                rel=REL)


def test_shell_potential_matches_contact_energy():
    a, b, c, e_c = _coeffs()
    for z in (1e-3, e_c, 0.03):
        u = float(contact.energy(z, a=a, b=b, c=c, e_c=e_c))
        assert ex.shell_potential(z, a=a, b=b, c=c, e_c=e_c) == pytest.approx(u, rel=1e-12)
        assert ex.shell_potential(-z, a=a, b=b, c=c, e_c=e_c) == pytest.approx(u, rel=1e-12)
    below, above = (ex.shell_potential(0.005 * (1 + s), a=a, b=b, c=c, e_c=0.005)
                    for s in (-1e-12, 1e-12))
    assert above - below == pytest.approx(0.0, abs=1e-9 * above)


@pytest.mark.parametrize("Z0", [8e-3, -0.025])
def test_oscillation_symmetry_and_period(Z0):
    a, b, c, e_c = _coeffs()
    kw = dict(a=a, b=b, c=c, e_c=e_c, m=M)
    T = ex.period(Z0, **kw)
    z = ex.oscillation(Z0, t=[0.0, T / 4, T / 2, 3 * T / 4, T, 3.3 * T], **kw)
    z_ref = ex.oscillation(Z0, t=[0.3 * T], **kw)[0]
    assert z[:5] == pytest.approx([Z0, 0.0, -Z0, 0.0, Z0], abs=1e-12 * abs(Z0))
    assert z[5] == pytest.approx(z_ref, abs=1e-12 * abs(Z0))
    assert ex.oscillation(Z0, t=[0.2 * T + T / 2], **kw)[0] == pytest.approx(
        -ex.oscillation(Z0, t=[0.2 * T], **kw)[0], abs=1e-12 * abs(Z0))


@pytest.mark.parametrize("Z0", [8e-3, 0.025])
def test_oscillation_conserves_energy(Z0):
    a, b, c, e_c = _coeffs()
    kw = dict(a=a, b=b, c=c, e_c=e_c, m=M)
    T = ex.period(Z0, **kw)
    u0 = ex.shell_potential(Z0, a=a, b=b, c=c, e_c=e_c)
    dt = 1e-6 * T
    for t in np.array([0.07, 0.19, 0.33, 0.61, 0.9]) * T:
        zm, z, zp = ex.oscillation(Z0, t=[t - dt, t, t + dt], **kw)
        vel = (zp - zm) / (2 * dt)
        e = M * vel**2 / 2 + ex.shell_potential(z, a=a, b=b, c=c, e_c=e_c)
        assert e == pytest.approx(u0, rel=1e-7)


def test_oscillation_against_ode_integration():
    """Independent check: DOP853 at rtol 1e-12 with an event-split at |Z| = e_c."""
    a, b, c, e_c = _coeffs()
    kw = dict(a=a, b=b, c=c, e_c=e_c, m=M)
    Z0 = 0.025
    T = ex.period(Z0, **kw)

    def rhs(_t, y):
        f = contact.force(abs(y[0]), a=a, b=b, c=c, e_c=e_c)
        return [y[1], -math.copysign(float(f), y[0]) / M]

    times = np.linspace(0.0, T, 9)[1:-1]
    sol = solve_ivp(rhs, (0.0, T), [Z0, 0.0], method="DOP853", rtol=1e-12, atol=1e-15,
                    t_eval=times)
    assert ex.oscillation(Z0, t=times, **kw) == pytest.approx(sol.y[0], abs=1e-7 * Z0)


@settings(max_examples=examples(10), deadline=None)
@given(Z0=st.floats(1e-4, 0.05), frac=st.floats(0.0, 1.0))
def test_oscillation_bounded_by_amplitude(Z0, frac):
    a, b, c, e_c = _coeffs()
    kw = dict(a=a, b=b, c=c, e_c=e_c, m=M)
    z = ex.oscillation(Z0, t=[frac * ex.period(Z0, **kw)], **kw)[0]
    assert abs(z) <= Z0 * (1 + 1e-14)


# --------------------------------------------------------------------------- validation
def test_validation_messages():
    a, b, c, e_c = _coeffs()
    zmax = ex.phase1_max_deflection(a=a, b=b, m=M, V0=2.0)
    with pytest.raises(ValueError, match=r"Z \[m\] = .*maximum deflection Z_max"):
        ex.phase1_time(1.01 * zmax, a=a, b=b, m=M, V0=2.0)
    with pytest.raises(ValueError, match=r"Z \[m\] = -0.001"):
        ex.phase1_time(-1e-3, a=a, b=b, m=M, V0=2.0)
    with pytest.raises(ValueError, match=r"V0 \[m/s\] = 0.0"):
        ex.phase1_time(1e-3, a=a, b=b, m=M, V0=0.0)
    with pytest.raises(ValueError, match=r"a \[N/m\^\(1/2\)\] = -1.0: must be >= 0"):
        ex.phase1_time(1e-3, a=-1.0, b=b, m=M, V0=2.0)
    with pytest.raises(ValueError, match=r"must not vanish"):
        ex.phase1_max_deflection(a=0.0, b=0.0, m=M, V0=2.0)
    with pytest.raises(ValueError, match=r"dps \[digits\] = 5"):
        ex.phase1_time(1e-3, a=a, b=b, m=M, V0=2.0, dps=5)
    with pytest.raises(ValueError, match=r"Z \[m\] = 0.001: must lie in \[Zc, Z_max\]"):
        ex.phase2_time(1e-3, a=a, c=c, m=M, Zc=e_c, Vc=1.0)
    with pytest.raises(ValueError, match=r"Vc \[m/s\] = 0.0"):
        ex.phase2_time(e_c, a=a, c=c, m=M, Zc=e_c, Vc=0.0)
    with pytest.raises(ValueError, match=r"reading = 'as-is': unknown"):
        ex.phase2_time_printed(e_c, a=a, c=c, m=M, Zc=e_c, Vc=1.0, reading="as-is")
    with pytest.raises(ValueError, match=r"Z0 \[m\] = 0.0"):
        ex.period(0.0, a=a, b=b, c=c, e_c=e_c, m=M)
    with pytest.raises(ValueError, match=r"method = 'rk4': unknown"):
        ex.period(0.01, a=a, b=b, c=c, e_c=e_c, m=M, method="rk4")
    with pytest.raises(ValueError, match=r"a \[N/m\^\(1/2\)\] = 0.0: must be > 0 unless"):
        ex.period(0.03, a=0.0, b=b, c=c, e_c=e_c, m=M)
    with pytest.raises(ValueError, match=r"t \[s\] = .*must be finite"):
        ex.oscillation(0.01, a=a, b=b, c=c, e_c=e_c, m=M, t=[0.0, np.nan])
    with pytest.raises(ValueError, match=r"Z \[m\] = 0.0: must be >= Z0"):
        ex.time_quad(0.0, potential=_u1(a, b), m=M, Z0=0.01, V0=1.0)
    with pytest.raises(ValueError, match=r"Z \[m\] = 0.02: must be <= Z_turn"):
        ex.time_quad(0.02, potential=_u1(a, b), m=M, Z0=0.0, V0=1.0, Z_turn=0.01)
