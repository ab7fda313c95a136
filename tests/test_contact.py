"""Tests of the Pauchard-Rica container contact (decel.contact against decel.symbolic.contact)."""

from __future__ import annotations

import math
from functools import cache

import numpy as np
import pytest
import sympy as sp
from _hyp import examples
from hypothesis import given, settings
from hypothesis import strategies as st

from decel import contact as C
from decel.symbolic import contact as SC

PRINTED = {"E": 4.75e7, "h": 4.78e-3, "R": 0.12, "nu": 0.35}  # [Pa, m, m, -]

E_ = st.floats(1e6, 1e11)
h_ = st.floats(1e-4, 1e-2)
R_ = st.floats(1e-2, 1.0)
nu_ = st.floats(-0.9, 0.49)


@cache
def _num():
    """Lambdified SymPy results: coefficients, energies, forces, g(s), crossover ratio."""
    e, E, h, R, nu = SC.symbols()
    args = (E, h, R, nu)
    g, s = SC.critical_equation()
    return {
        "abc": sp.lambdify(args, SC.force_coefficients()),
        "U": sp.lambdify((e, *args), SC.energies()),
        "F": sp.lambdify((e, *args), SC.forces()),
        "g": sp.lambdify((s, nu), g),
        "x": sp.lambdify((nu,), SC.crossover_ratio()),
    }


def _setup(E, h, R, nu):
    a, b, c = C.force_coefficients(E=E, h=h, R=R, nu=nu)
    return {"a": a, "b": b, "c": c, "e_c": C.critical_deflection(h=h, nu=nu)}


# --------------------------------------------------------------- SymPy vs numeric
@settings(max_examples=examples(60), deadline=None)
@given(E=E_, h=h_, R=R_, nu=nu_)
def test_symbolic_coefficients_equal_numeric(E, h, R, nu):
    sym = _num()["abc"](E, h, R, nu)
    num = C.force_coefficients(E=E, h=h, R=R, nu=nu)
    assert np.allclose(sym, num, rtol=1e-12, atol=0.0)


@pytest.mark.parametrize("e", [1e-4, 5e-3, 0.03])
def test_symbolic_energies_and_forces_equal_numeric(e):
    p = _setup(**PRINTED)
    u1, u2 = _num()["U"](e, *PRINTED.values())
    f1, f2 = _num()["F"](e, *PRINTED.values())
    assert float(C.energy(e, **p)) == pytest.approx(u1 if e <= p["e_c"] else u2, rel=1e-12)
    assert float(C.force(e, **p)) == pytest.approx(f1 if e <= p["e_c"] else f2, rel=1e-12)


@settings(max_examples=examples(60), deadline=None)
@given(nu=nu_)
def test_critical_ratio_solves_reduced_equation(nu):
    s_c = C.critical_ratio(nu)
    g = _num()["g"]
    assert abs(g(s_c, nu)) < 1e-11 * (s_c * s_c + 1)
    grid = np.linspace(1e-9, s_c, 400)[:-1]
    assert np.all(g(grid, nu) < 0.0)  # no smaller positive root
    assert g(1.01 * s_c, nu) > 0.0


def test_critical_equation_is_free_of_E_h_R():
    g, s = SC.critical_equation()
    assert g.free_symbols == {s, SC.symbols()[4]}


@settings(max_examples=examples(40), deadline=None)
@given(E=E_, h=h_, R=R_, nu=nu_)
def test_e_c_is_smallest_positive_root_of_energy_equality(E, h, R, nu):
    e_c = C.critical_deflection(h=h, nu=nu)
    U = _num()["U"]
    u1, u2 = U(e_c, E, h, R, nu)
    assert u1 == pytest.approx(u2, rel=1e-10)
    below = np.linspace(1e-6, 1.0 - 1e-6, 200) * e_c
    above = np.linspace(1.0 + 1e-6, 10.0, 200) * e_c
    d_below = np.subtract(*U(below, E, h, R, nu))
    d_above = np.subtract(*U(above, E, h, R, nu))
    assert np.all(d_below < 0.0)  # U_I < U_II below e_c
    assert np.all(d_above > 0.0)  # U_II < U_I above e_c


def test_crossover_symbolic_vs_numeric():
    for nu in (-0.5, 0.0, 0.35, 0.49):
        a, b, _ = C.force_coefficients(E=1e9, h=3e-3, R=0.2, nu=nu)
        e_x = C.crossover_deflection(a=a, b=b)
        assert e_x / 3e-3 == pytest.approx(_num()["x"](nu), rel=1e-12)
        assert a * math.sqrt(e_x) == pytest.approx(b * e_x**2, rel=1e-12)


# --------------------------------------------------------- energy / force structure
def test_energy_continuous_at_e_c_and_force_jumps_down():
    p = _setup(**PRINTED)
    e_c, a, c = p["e_c"], p["a"], p["c"]
    d = 1e-10
    assert float(C.energy(e_c + d, **p)) == pytest.approx(float(C.energy(e_c - d, **p)),
                                                          rel=1e-7)
    # the derived jump: F_II - F_I at e_c = -(3 a sqrt(e_c) + 2 c), a drop (snap-through)
    jump = float(C.force(e_c + d, **p)) - float(C.force(e_c - d, **p))
    assert jump == pytest.approx(-(3 * a * math.sqrt(e_c) + 2 * c), rel=1e-6)


@pytest.mark.parametrize("frac", [0.05, 0.3, 0.7, 0.95, 1.05, 1.5, 3.0])
def test_force_is_derivative_of_energy(frac):
    p = _setup(**PRINTED)
    e = frac * p["e_c"]
    h = 1e-7 * p["e_c"]
    fd = (float(C.energy(e + h, **p)) - float(C.energy(e - h, **p))) / (2 * h)
    assert float(C.force(e, **p)) == pytest.approx(fd, rel=1e-7)


@settings(max_examples=examples(80))
@given(E=E_, h=h_, R=R_, nu=nu_, u1=st.floats(0.0, 5.0), u2=st.floats(0.0, 5.0))
def test_force_monotone_within_each_phase(E, h, R, nu, u1, u2):
    p = _setup(E, h, R, nu)
    lo, hi = sorted((u1, u2))
    if hi - lo < 1e-6 or lo <= 1.0 < hi:  # e = e_c itself is still phase I
        return  # the phase change (a drop of the force) is tested separately
    e1, e2 = lo * p["e_c"], hi * p["e_c"]
    assert float(C.force(e1, **p)) < float(C.force(e2, **p))
    assert float(C.energy(e1, **p)) < float(C.energy(e2, **p))  # energy monotone everywhere


def test_array_input_matches_scalars():
    p = _setup(**PRINTED)
    es = np.array([0.0, 1e-3, p["e_c"], 0.03])
    assert np.allclose(C.force(es, **p), [float(C.force(x, **p)) for x in es], rtol=1e-15)
    assert np.allclose(C.energy(es, **p), [float(C.energy(x, **p)) for x in es], rtol=1e-15)


# ------------------------------------------------------------- friction, impact time
@given(e1=st.floats(0.0, 0.05), e2=st.floats(0.0, 0.05), mu=st.floats(0.0, 2.0))
def test_friction_work_linear_in_deflection(e1, e2, mu):
    def w(e):
        return float(C.friction_work(e, mu=mu, **PRINTED))

    assert w(e1 + e2) == pytest.approx(w(e1) + w(e2), rel=1e-12, abs=1e-300)
    assert w(0.0) == 0.0


def test_friction_work_printed_form_equals_mu_a_sqrt_2R_e():
    # the printed W = E mu pi h^(5/2) e / (20 (15 R^2 (1-nu^2)^5)^(1/4)) is mu a sqrt(2R) e
    a, _, _ = C.force_coefficients(**PRINTED)
    e, mu = 0.01, 0.4
    assert float(C.friction_work(e, mu=mu, **PRINTED)) == pytest.approx(
        mu * a * math.sqrt(2 * PRINTED["R"]) * e, rel=1e-12)


def test_impact_time_scaling():
    base = {"c": 2745.0, "R": 0.12, "h": 4.78e-3}
    t1 = C.impact_time(V0=-2.0, **base)
    assert C.impact_time(V0=-16.0, **base) == pytest.approx(2 * t1, rel=1e-14)  # |V0|^(1/3)
    assert C.impact_time(V0=2.0, **base) == t1  # sign ignored
    assert C.impact_time(V0=-2.0, **{**base, "R": 0.24}) == pytest.approx(4 * t1, rel=1e-14)
    assert C.impact_time(V0=-2.0, **{**base, "h": 2 * 4.78e-3}) == pytest.approx(t1 / 2)
    assert C.impact_time(V0=-2.0, **{**base, "c": 8 * 2745.0}) == pytest.approx(t1 / 16)


# ----------------------------------------------------------------------- validation
@pytest.mark.parametrize("name, unit", [("E", "Pa"), ("h", "m"), ("R", "m")])
@pytest.mark.parametrize("bad", [0.0, -2.0])
def test_coefficient_validation(name, unit, bad):
    pars = {**PRINTED, name: bad}
    with pytest.raises(ValueError, match=rf"{name} \[{unit}\] = {bad!r}: must be > 0"):
        C.force_coefficients(**pars)
    with pytest.raises(ValueError, match=rf"{name} \[{unit}\] = {bad!r}: must be > 0"):
        C.friction_work(0.01, mu=0.3, **pars)


@pytest.mark.parametrize("nu", [0.5, -1.0, 0.7])
def test_poisson_validation(nu):
    msg = rf"nu \[-\] = {nu!r}: must lie in \(-1.0, 0.5\)"
    with pytest.raises(ValueError, match=msg):
        C.force_coefficients(**{**PRINTED, "nu": nu})
    with pytest.raises(ValueError, match=msg):
        C.critical_ratio(nu)
    with pytest.raises(ValueError, match=msg):
        C.critical_deflection(h=1e-3, nu=nu)
    with pytest.raises(ValueError, match=msg):
        C.friction_work(0.01, mu=0.3, **{**PRINTED, "nu": nu})


def test_other_validation():
    p = _setup(**PRINTED)
    with pytest.raises(ValueError, match=r"h \[m\] = -1.0: must be > 0"):
        C.critical_deflection(h=-1.0, nu=0.3)
    with pytest.raises(ValueError, match=r"a \[N/m\^\(1/2\)\] = 0.0: must be > 0"):
        C.crossover_deflection(a=0.0, b=1.0)
    with pytest.raises(ValueError, match=r"b \[N/m\^2\] = -1.0: must be > 0"):
        C.crossover_deflection(a=1.0, b=-1.0)
    for fn in (C.energy, C.force):
        with pytest.raises(ValueError, match=r"e \[m\] = -0.001: deflection must be >= 0"):
            fn(-0.001, **p)
        with pytest.raises(ValueError, match=r"e \[m\] = nan: must be finite"):
            fn(math.nan, **p)
    with pytest.raises(ValueError, match=r"e \[m\] = -0.001: deflection must be >= 0"):
        C.friction_work(-0.001, mu=0.3, **PRINTED)
    with pytest.raises(ValueError, match=r"mu \[-\] = -0.1: must be >= 0"):
        C.friction_work(0.01, mu=-0.1, **PRINTED)
    base = {"c": 2745.0, "R": 0.12, "h": 4.78e-3}
    with pytest.raises(ValueError, match=r"V0 \[m/s\] = 0.0: impact velocity must be non-zero"):
        C.impact_time(V0=0.0, **base)
    with pytest.raises(ValueError, match=r"V0 \[m/s\] = inf: must be finite"):
        C.impact_time(V0=math.inf, **base)
    for name, unit in (("c", "m/s"), ("R", "m"), ("h", "m")):
        with pytest.raises(ValueError, match=rf"{name} \[{unit}\] = 0.0: must be > 0"):
            C.impact_time(V0=-2.0, **{**base, name: 0.0})
