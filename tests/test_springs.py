"""Tests of the four-spring payload suspension (decel.springs, decel.symbolic.springs)."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
import sympy as sp
from _hyp import examples
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad, solve_ivp
from scipy.optimize import brentq
from scipy.special import ellipk, gamma

from decel import springs as S
from decel.symbolic import springs as SS

PAPER = {"k": 1200.0, "l0": 0.09, "l1": 0.09}  # fluid example of the paper [N/m, m, m]
G = 9.81

pos = st.floats(min_value=1e-3, max_value=1e3)
ratio = st.floats(min_value=0.05, max_value=1.0)  # l0 / l1


def _geom(k, l1, r):
    return {"k": k, "l0": r * l1, "l1": l1}


# ----------------------------------------------------------------------------- series
def test_sympy_series_matches_numeric_coefficients():
    z, k, m, l0, l1, g = SS.symbols()
    poly = sp.Poly(SS.force_series(9), z)
    vals = {k: 730.0, l0: 0.07, l1: 0.11}
    num = S.force_series_coefficients(k=730.0, l0=0.07, l1=0.11, order=9)
    for j in range(10):
        assert float(poly.coeff_monomial(z**j).subs(vals)) == pytest.approx(num[j], rel=1e-13,
                                                                             abs=1e-9)


def test_printed_series_is_right_through_z5_and_next_term():
    z, k, m, l0, l1, g = SS.symbols()
    assert sp.simplify(SS.force_series(6) - SS.force_series_printed()) == 0
    z7 = SS.force_series(7).coeff(z, 7)
    assert sp.simplify(z7 + sp.Rational(5, 4) * k * l0 / l1**7) == 0


def test_series_truncation_error_scales_as_next_power():
    geom = {"k": 500.0, "l0": 0.08, "l1": 0.1}
    c = S.force_series_coefficients(order=7, **geom)
    errs = []
    for zz in (0.02, 0.01, 0.005):
        exact = float(S.force(zz, **geom))
        errs.append(abs(exact - np.polyval(c[::-1], zz)))
    # next non-zero term is z^9: halving z divides the error by ~2^9
    assert errs[0] / errs[1] == pytest.approx(2**9, rel=0.05)
    assert errs[1] / errs[2] == pytest.approx(2**9, rel=0.05)


def test_sympy_force_and_potential_match_numeric():
    z, k, m, l0, l1, g = SS.symbols()
    f = sp.lambdify((z, k, l0, l1), SS.force_expr())
    V = sp.lambdify((z, k, l0, l1), SS.potential_expr())
    assert sp.simplify(sp.diff(SS.potential_expr(), z) + SS.force_expr()) == 0
    for zz in (-0.05, 0.013, 0.2):
        assert f(zz, 900.0, 0.08, 0.1) == pytest.approx(float(S.force(zz, k=900.0, l0=0.08,
                                                                      l1=0.1)), rel=1e-13)
        assert V(zz, 900.0, 0.08, 0.1) == pytest.approx(float(S.potential(zz, k=900.0, l0=0.08,
                                                                          l1=0.1)), rel=1e-12)


# ---------------------------------------------------------------- force properties
@given(k=pos, l1=pos, r=st.floats(0.01, 3.0), zz=st.floats(-1e3, 1e3))
def test_force_is_odd(k, l1, r, zz):
    g = _geom(k, l1, r)
    assert float(S.force(-zz, **g)) == -float(S.force(zz, **g))


@given(k=pos, l1=pos, r=ratio, z1=st.floats(-10.0, 10.0), dz=st.floats(1e-3, 10.0))
def test_force_monotone_decreasing_with_tension(k, l1, r, z1, dz):
    g = _geom(k, l1, r)
    assert float(S.force(z1 + dz, **g)) < float(S.force(z1, **g))
    assert float(S.force_derivative(z1, **g)) <= 0.0


@pytest.mark.parametrize("zz", [-0.13, -0.02, 0.004, 0.05, 0.3])
@pytest.mark.parametrize("l1", [0.09, 0.12, 0.06])
def test_force_is_minus_potential_gradient_and_derivative(zz, l1):
    g = {"k": 1200.0, "l0": 0.09, "l1": l1}
    h = 1e-6
    fd_v = (float(S.potential(zz + h, **g)) - float(S.potential(zz - h, **g))) / (2 * h)
    assert float(S.force(zz, **g)) == pytest.approx(-fd_v, rel=1e-7, abs=1e-7)
    fd_f = (float(S.force(zz + h, **g)) - float(S.force(zz - h, **g))) / (2 * h)
    assert float(S.force_derivative(zz, **g)) == pytest.approx(fd_f, rel=1e-7, abs=1e-6)


@pytest.mark.parametrize("zz", [1e-3, 1e-6, -1e-8])
def test_small_z_leading_terms_without_cancellation(zz):
    # l1 = l0: f ~ -k3 z^3, f' ~ -3 k3 z^2, V ~ k3 z^4 / 4 with k3 = 2 k / l0^2
    k3 = 2 * PAPER["k"] / PAPER["l0"] ** 2
    tol = 1e-9 + 2 * (zz / PAPER["l0"]) ** 2  # relative size of the next series term
    assert float(S.force(zz, **PAPER)) == pytest.approx(-k3 * zz**3, rel=tol)
    assert float(S.force_derivative(zz, **PAPER)) == pytest.approx(-3 * k3 * zz**2, rel=tol)
    assert float(S.potential(zz, **PAPER)) == pytest.approx(k3 * zz**4 / 4, rel=tol)


# ---------------------------------------------------------------------- equilibrium
def test_quartic_coefficients_sympy_vs_numeric():
    z, k, m, l0, l1, g = SS.symbols()
    sym = SS.quartic_coefficients()
    vals = {k: 800.0, m: 0.7, l0: 0.08, l1: 0.1, g: 9.81}
    num = S.quartic_coefficients(k=800.0, m=0.7, l0=0.08, l1=0.1, g=9.81)
    assert [float(c.subs(vals)) for c in sym] == pytest.approx(list(num), rel=1e-13)


@settings(max_examples=examples(300))
@given(k=st.floats(1.0, 1e5), m=st.floats(1e-4, 1e3), l1=st.floats(1e-3, 1.0), r=ratio,
       g=st.floats(0.1, 100.0))
def test_equilibrium_root_selection(k, m, l1, r, g):
    geom = _geom(k, l1, r)
    z_eq = S.equilibrium(m=m, g=g, **geom)
    w = m * g
    assert z_eq < -w / (4 * k) < 0.0  # physical branch, below the spurious one
    assert float(S.force(z_eq, **geom)) == pytest.approx(w, rel=1e-8)
    # it is a root of the (printed) quartic ...
    q = S.quartic_coefficients(m=m, g=g, **geom)
    scale = np.abs(q) * np.abs(z_eq) ** np.arange(4, -1, -1)
    assert abs(np.polyval(q, z_eq)) <= 1e-8 * scale.sum()
    # ... and the unique root of f = m g, bracketed independently
    ref = brentq(lambda x: float(S.force(x, **geom)) - w, -(w / (4 * k) + geom["l0"]) * 1.01,
                 -w / (4 * k), xtol=1e-15, rtol=1e-14)
    assert z_eq == pytest.approx(ref, rel=1e-8)


def test_quartic_has_a_spurious_root():
    geom = {"k": 1200.0, "l0": 0.09, "l1": 0.1}
    roots = np.roots(S.quartic_coefficients(m=0.5, g=G, **geom))
    real = [x.real for x in roots if abs(x.imag) < 1e-12]
    residual = [abs(float(S.force(x, **geom)) - 0.5 * G) for x in real]
    assert len(real) >= 2 and max(residual) > 0.1 * 0.5 * G  # one real root fails f = m g


def test_linear_stiffness_is_minus_slope_at_equilibrium():
    z_eq = S.equilibrium(m=0.5, **PAPER)
    h = 1e-7
    slope = (float(S.force(z_eq + h, **PAPER)) - float(S.force(z_eq - h, **PAPER))) / (2 * h)
    assert S.linear_stiffness(m=0.5, **PAPER) == pytest.approx(-slope, rel=1e-6)
    assert S.linear_stiffness(m=0.5, **PAPER) != pytest.approx(PAPER["k"], rel=0.05)


def test_linear_stiffness_tends_to_k1_with_pretension():
    geom = {"k": 1000.0, "l0": 0.08, "l1": 0.1}
    k1 = 4 * 1000.0 * (1 - 0.08 / 0.1)
    assert S.linear_stiffness(m=1e-6, **geom) == pytest.approx(k1, rel=1e-9)


@pytest.mark.parametrize("geom", [{"k": 1000.0, "l0": 0.08, "l1": 0.1}, PAPER])
def test_exact_equilibrium_tends_to_small_limits(geom):
    errs = []
    for m in (1e-2, 1e-3, 1e-4):
        lin, cub = S.equilibrium_small_limits(m=m, **geom)
        limit = lin if geom["l1"] > geom["l0"] else cub
        errs.append(abs(S.equilibrium(m=m, **geom) / limit - 1.0))
    assert errs[2] < errs[1] < errs[0] and errs[2] < 1e-2


def test_small_limits_sympy_vs_numeric():
    z, k, m, l0, l1, g = SS.symbols()
    lin_s, cub_s = SS.equilibrium_small_limits()
    lin, _ = S.equilibrium_small_limits(k=1000.0, m=0.3, l0=0.08, l1=0.1, g=9.81)
    _, cub = S.equilibrium_small_limits(k=1000.0, m=0.3, l0=0.08, l1=0.08, g=9.81)
    assert float(lin_s.subs({k: 1000.0, m: 0.3, l0: 0.08, l1: 0.1, g: 9.81})) == pytest.approx(lin)
    assert float(cub_s.subs({k: 1000.0, m: 0.3, l0: 0.08, g: 9.81})) == pytest.approx(cub)
    assert S.equilibrium_small_limits(k=1000.0, m=0.3, l0=0.08, l1=0.08)[0] == -math.inf


def test_printed_equilibrium_formula_and_its_failures():
    # l1 = l0: the printed value is -mg/(2k), far smaller than the exact root
    pr = S.equilibrium_printed(m=0.5, **PAPER)
    assert isinstance(pr, complex) and pr.imag == 0.0
    assert pr.real == pytest.approx(-0.5 * G / (2 * PAPER["k"]))
    assert abs(S.equilibrium(m=0.5, **PAPER)) > 5 * abs(pr.real)
    # pretension with 4 k^2 (l1^2 - l0^2) > (m g)^2: complex, not NaN
    pr = S.equilibrium_printed(k=1200.0, m=0.5, l0=0.09, l1=0.1)
    assert pr.imag != 0.0 and math.isfinite(pr.real) and math.isfinite(pr.imag)


# ----------------------------------------------------------------------- oscillation
def _ode_period(A, k, m, l0, l1):
    def rhs(t, y):
        return [y[1], float(S.force(y[0], k=k, l0=l0, l1=l1)) / m]

    def cross(t, y):
        return y[0]

    cross.terminal, cross.direction = True, -1
    sol = solve_ivp(rhs, (0, 100.0), [A, 0.0], events=cross, rtol=1e-11, atol=1e-14 * A)
    return 4 * sol.t_events[0][0]


@pytest.mark.parametrize("A, l1", [(0.02, 0.09), (0.15, 0.09), (0.05, 0.12), (0.3, 0.1)])
def test_period_matches_direct_integration(A, l1):
    pars = {"k": 1200.0, "m": 0.5, "l0": 0.09, "l1": l1}
    assert S.period(A, **pars) == pytest.approx(_ode_period(A, **pars), rel=1e-7)


def test_period_small_amplitude_limit_with_pretension():
    pars = {"k": 1200.0, "m": 0.5, "l0": 0.09, "l1": 0.11}
    t_lin = 2 * math.pi * math.sqrt(0.5 / (4 * 1200.0 * (1 - 0.09 / 0.11)))
    errs = [abs(S.period(A, **pars) / t_lin - 1) for A in (1e-2, 5e-3, 2.5e-3)]
    assert errs[0] / errs[1] == pytest.approx(4.0, rel=0.02)  # O(A^2) correction
    # Lindstedt: T = T_lin (1 - 3 k3 A^2 / (8 k1) + O(A^4))
    k1, k3 = 4 * 1200.0 * (1 - 0.09 / 0.11), 2 * 1200.0 * 0.09 / 0.11**3
    A = 1e-3
    shift = (1 - S.period(A, **pars) / t_lin) / A**2
    assert shift == pytest.approx(3 * k3 / (8 * k1), rel=1e-2)


def test_period_pure_cubic_limit():
    m, k, l0 = 0.5, 1200.0, 0.09
    k3 = 2 * k / l0**2
    k_half = gamma(0.25) ** 2 / (4 * math.sqrt(math.pi))  # K(m = 1/2), closed form
    assert k_half == pytest.approx(ellipk(0.5), rel=1e-14)
    const = 4 * k_half * math.sqrt(m / k3)  # T * A of m x'' = -k3 x^3
    errs = [abs(S.period(A, m=m, **PAPER) * A / const - 1) for A in (4e-3, 2e-3, 1e-3)]
    assert errs[0] / errs[1] == pytest.approx(4.0, rel=0.02)
    assert errs[2] < 1e-4


@pytest.mark.parametrize("l1", [0.09, 0.1, 0.13])
@pytest.mark.parametrize("frac", [0.05, 0.15, 0.25])
def test_harmonic_balance_within_a_few_percent(frac, l1):
    pars = {"k": 1200.0, "m": 0.5, "l0": 0.09, "l1": l1}
    A = frac * l1  # moderate amplitude
    f_exact = 1.0 / S.period(A, **pars)
    assert S.harmonic_balance_frequency(A, **pars) == pytest.approx(f_exact, rel=0.05)


def test_harmonic_balance_error_of_the_pure_cubic():
    # for m x'' = -k3 x^3 harmonic balance overestimates the frequency by sqrt(3) K(1/2) / pi
    A = 1e-4
    ratio = S.harmonic_balance_frequency(A, m=0.5, **PAPER) * S.period(A, m=0.5, **PAPER)
    assert ratio == pytest.approx(math.sqrt(3) * ellipk(0.5) / math.pi, rel=1e-6)


def test_harmonic_balance_exact_for_small_amplitude_with_pretension():
    pars = {"k": 1200.0, "m": 0.5, "l0": 0.09, "l1": 0.11}
    A = 1e-3
    assert S.harmonic_balance_frequency(A, **pars) * S.period(A, **pars) == pytest.approx(
        1.0, rel=1e-5)


def test_period_from_speed_and_time_integral_consistent():
    pars = {"k": 1200.0, "m": 0.5, "l0": 0.09, "l1": 0.1}
    V0 = 1.7
    A = S.amplitude_from_speed(V0, **pars)
    # energy: V(A) = m V0^2 / 2
    assert float(S.potential(A, k=1200.0, l0=0.09, l1=0.1)) == pytest.approx(0.5 * 0.5 * V0**2)
    assert S.period_from_speed(V0, **pars) == pytest.approx(S.period(A, **pars), rel=1e-12)
    assert 4 * S.time_integral(A, V0=V0, **pars) == pytest.approx(S.period(A, **pars), rel=1e-10)
    # first passage time to z = A/2 against direct integration from z = 0
    def rhs(t, y):
        return [y[1], float(S.force(y[0], k=1200.0, l0=0.09, l1=0.1)) / 0.5]

    def hit(t, y):
        return y[0] - A / 2

    hit.terminal = True
    sol = solve_ivp(rhs, (0, 10.0), [0.0, V0], events=hit, rtol=1e-11, atol=1e-14)
    assert S.time_integral(A / 2, V0=V0, **pars) == pytest.approx(sol.t_events[0][0], rel=1e-7)


def test_printed_time_integral_is_the_fixed_energy_case():
    pars = {"k": 1200.0, "m": 0.5, "l0": 0.09, "l1": 0.1}
    zz = 0.05
    # direct quadrature of the printed integrand (no singularity for this z)
    k, m, l0, l1 = 1200.0, 0.5, 0.09, 0.1
    direct = math.sqrt(m / 2) * quad(
        lambda s: 1 / math.sqrt(-2 * k * l1**2 - 2 * k * s**2 + 4 * k * l0 * math.hypot(s, l1)),
        0, zz, epsrel=1e-12)[0]
    assert S.time_integral_printed(zz, **pars) == pytest.approx(direct, rel=1e-9)
    assert S.time_integral_printed(-zz, **pars) == pytest.approx(-direct, rel=1e-9)
    v_star = math.sqrt(2 * 2 * k * l1 * (2 * l0 - l1) / m)  # K0* = 2 k l1 (2 l0 - l1)
    assert S.time_integral(zz, V0=v_star, **pars) == pytest.approx(direct, rel=1e-9)
    # it does not depend on V0, the correct integral does
    assert S.time_integral(zz, V0=2 * v_star, **pars) != pytest.approx(direct, rel=1e-3)


def test_printed_frequency_formula_has_wrong_dimensions():
    A = 0.02
    val = S.frequency_printed(A, **PAPER)
    k, l0, l1 = PAPER["k"], PAPER["l0"], PAPER["l1"]
    assert val == pytest.approx(
        2 * math.sqrt(2 * k * l1 * (2 * l0 - l1) ** 1.5)
        / (A * (2 * (4 * l0 - l1) + (l1 - l0) * A**2 / (3 * l1**2))))
    # a true frequency is invariant when every length is scaled; the printed one scales as
    # lambda^(-3/4)
    lam = 3.0
    scaled = {"k": k, "l0": lam * l0, "l1": lam * l1}
    hb = S.harmonic_balance_frequency(A, m=0.5, **PAPER)
    assert S.harmonic_balance_frequency(lam * A, m=0.5, **scaled) == pytest.approx(hb)
    assert S.frequency_printed(lam * A, **scaled) == pytest.approx(val * lam**-0.75)


# ------------------------------------------------------------------------ validation
@pytest.mark.parametrize("name, unit", [("k", "N/m"), ("m", "kg"), ("l0", "m"), ("l1", "m"),
                                         ("g", "m/s^2")])
@pytest.mark.parametrize("bad", [0.0, -1.0])
def test_equilibrium_validation(name, unit, bad):
    pars = {"k": 1200.0, "m": 0.5, "l0": 0.09, "l1": 0.09, "g": G}
    pars[name] = bad
    msg = re.escape(f"{name} [{unit}] = {bad!r}: must be > 0")
    for fn in (S.equilibrium, S.quartic_coefficients, S.linear_stiffness,
               S.equilibrium_printed, S.equilibrium_small_limits):
        with pytest.raises(ValueError, match=msg):
            fn(**pars)


def test_no_equilibrium_with_compressed_springs():
    for fn in (S.equilibrium, S.linear_stiffness, S.equilibrium_small_limits):
        with pytest.raises(ValueError, match=r"l1 \[m\] = 0.08 < l0 \[m\] = 0.09: .*no unique "
                                             r"equilibrium"):
            fn(k=1200.0, m=0.5, l0=0.09, l1=0.08)


def test_oscillation_validation():
    pars = {"k": 1200.0, "m": 0.5, "l0": 0.09, "l1": 0.09}
    for fn in (S.period, S.harmonic_balance_frequency):
        with pytest.raises(ValueError, match=r"amplitude \[m\] = 0.0: must be > 0"):
            fn(0.0, **pars)
        with pytest.raises(ValueError, match=r"m \[kg\] = -1.0: must be > 0"):
            fn(0.01, **{**pars, "m": -1.0})
        with pytest.raises(ValueError, match=r"l1 \[m\] = 0.08 < l0 \[m\] = 0.09: springs comp"):
            fn(0.01, **{**pars, "l1": 0.08})
    with pytest.raises(ValueError, match=r"V0 \[m/s\] = 0.0: must be non-zero"):
        S.period_from_speed(0.0, **pars)
    with pytest.raises(ValueError, match=r"V0 \[m/s\] = inf: must be finite"):
        S.amplitude_from_speed(math.inf, **pars)
    with pytest.raises(ValueError, match=r"l1 \[m\] = 0.08 < l0 \[m\] = 0.09"):
        S.period_from_speed(1.0, **{**pars, "l1": 0.08})
    with pytest.raises(ValueError, match=r"z \[m\] = 1.0: beyond the amplitude"):
        S.time_integral(1.0, V0=1.0, **pars)
    with pytest.raises(ValueError, match=r"z \[m\] = nan: must be finite"):
        S.time_integral(math.nan, V0=1.0, **pars)
    with pytest.raises(ValueError, match=r"l1 \[m\] = 0.2 >= 2 l0: the printed radicand"):
        S.time_integral_printed(0.01, k=1200.0, m=0.5, l0=0.09, l1=0.2)
    with pytest.raises(ValueError, match=r"z \[m\] = 0.2: printed radicand not positive"):
        S.time_integral_printed(0.2, **pars)
    with pytest.raises(ValueError, match=r"l1 \[m\] = 0.2 > 2 l0: \(2 l0 - l1\)\^\(3/2\)"):
        S.frequency_printed(0.01, k=1200.0, l0=0.09, l1=0.2)
    with pytest.raises(ValueError, match=r"amplitude \[m\] = -0.01: must be > 0"):
        S.frequency_printed(-0.01, k=1200.0, l0=0.09, l1=0.09)


@pytest.mark.parametrize("order", [0, -2, 2.5, True])
def test_series_order_validation(order):
    with pytest.raises(ValueError, match=r"order \[-\] = .*: must be an integer >= 1"):
        S.force_series_coefficients(k=1.0, l0=1.0, l1=1.0, order=order)
    with pytest.raises(ValueError, match=r"order \[-\] = .*: must be an integer >= 1"):
        SS.force_series(order)


def test_force_rejects_nonfinite_z():
    with pytest.raises(ValueError, match=r"z \[m\] = nan: must be finite"):
        S.force(math.nan, **PAPER)
