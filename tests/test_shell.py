"""Tests of decel.shell and decel.symbolic.shell (complete spherical shell modes).

Published benchmark: Code_Aster validation case SDLS07, "Eigenmodes of a thin spherical
envelope" (V2.03.007, EDF; section 1 "Reference problem": mean radius R = 2.5 m, thickness
t = 0.1 m, E = 200 000 MPa, nu = 0.3, rho = 7800 kg/m^3, free sphere; section 2.2 "Benchmark
results", the table of natural frequencies of the analytical solution after Hayek, JASA 40,
342 (1966)): i = 2..10 -> 237.25, 282.85, 305.24, 324.17, 346.76, 376.68, 416., 465.75,
526.20 Hz. These are the lower (bending) roots of the classical equation; the test asks for
agreement to half a unit of the last printed digit.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
import scipy.linalg
import sympy as sp
from _hyp import examples
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.polynomial import legendre

from decel import contact, shell
from decel.constants import SHEAR_FACTOR
from decel.symbolic import shell as sym

NUS = st.floats(min_value=-0.95, max_value=0.49)
TAUS = st.floats(min_value=1e-7, max_value=5e-2)
NS = st.integers(min_value=1, max_value=25)
FAST = settings(max_examples=examples(60), deadline=None)

SDLS07 = shell.SDLS07_SHELL
SDLS07_HZ = shell.SDLS07_PRINTED_HZ


def _omega2(n, nu, tau, theory="classical", kappa=SHEAR_FACTOR):
    return shell.dimensionless_roots(n, nu=nu, thickness=tau, theory=theory,
                                     shear_factor=kappa) ** 2


# ---------------------------------------------------------------- published benchmark
@pytest.mark.parametrize("n", sorted(SDLS07_HZ))
def test_sdls07_benchmark(n):
    printed, digits = SDLS07_HZ[n]
    f = shell.mode_frequencies(n, **SDLS07)[0]
    assert abs(f - printed) <= 0.5 * 10.0**-digits


DUFFEY = shell.DUFFEY2005_SHELL
DUFFEY_HZ = shell.DUFFEY2005_QUOTED_HZ


@pytest.mark.parametrize("n", sorted(DUFFEY_HZ))
def test_duffey2005_benchmark_with_rotary_inertia(n):
    """The shear theory (transverse shear and rotary inertia) gives the quoted frequencies of
    the Duffey et al. (2005) sphere to the whole hertz they are quoted with."""
    f = shell.mode_frequencies(n, **DUFFEY, theory="shear")[0]
    assert abs(f - DUFFEY_HZ[n]) <= 0.5


def test_duffey2005_benchmark_tells_the_theories_apart():
    """The benchmark is not met by the classical theory: its n = 3, 4 and 6 roots lie more
    than half a hertz from the quoted values, so the test above checks the shear theory's
    own terms, not only what it shares with the classical one."""
    missed = [n for n, quoted in DUFFEY_HZ.items()
              if abs(shell.mode_frequencies(n, **DUFFEY, theory="classical")[0] - quoted) > 0.5]
    assert missed == [3, 4, 6]


def test_duffey2005_hardly_depends_on_the_shear_factor():
    """What the chapter says of the check: on this thin sphere (h/R = 0.014) the shear factor
    from 2/3 to 1 moves the n = 6 root by about 0.1 Hz, a tenth of the 2.3 Hz by which the
    shear theory differs from the classical one there."""
    tau = shell.thickness_parameter(h=DUFFEY["h"], R=DUFFEY["R"])
    prefactor = shell.frequency_prefactor(E=DUFFEY["E"], rho=DUFFEY["rho"], nu=DUFFEY["nu"],
                                          R=DUFFEY["R"])
    f6 = [prefactor * shell.dimensionless_roots(6, nu=DUFFEY["nu"], thickness=tau,
                                                theory="shear", shear_factor=kappa)[0]
          for kappa in (2 / 3, 1.0)]
    gap = (shell.mode_frequencies(6, **DUFFEY, theory="classical")[0]
           - shell.mode_frequencies(6, **DUFFEY, theory="shear")[0])
    assert 0.05 < abs(f6[1] - f6[0]) < 0.15
    assert 2.2 < gap < 2.4


def test_duffey2005_inputs_in_si():
    """The US inputs converted: E = 28e6 psi, rho = 0.000751 lbf s^2/in^4, R = 4.4688 in,
    h = 0.0625 in."""
    assert DUFFEY["E"] == pytest.approx(193.053e9, rel=1e-5)
    assert DUFFEY["rho"] == pytest.approx(8025.86, rel=1e-5)
    assert DUFFEY["R"] == pytest.approx(0.11350752, rel=1e-9)
    assert DUFFEY["h"] == pytest.approx(1.5875e-3, rel=1e-9)


# ---------------------------------------------------------------- closed forms and limits
@FAST
@given(n=NS, nu=NUS)
def test_membrane_limit_closed_form(n, nu):
    L = n * (n + 1)
    b = L + 1 + 3 * nu
    disc = math.sqrt(b * b - 4 * (1 - nu * nu) * (L - 2))
    expected = np.sqrt([(b - disc) / 2, (b + disc) / 2])
    got = shell.dimensionless_roots(n, nu=nu, thickness=0.0)
    np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("theory", shell.THEORIES)
def test_thin_limit_is_membrane_first_order(theory):
    """Both theories tend to the membrane roots with an error proportional to tau."""
    for n in (2, 3, 5, 8):
        mem = _omega2(n, 0.3, 0.0)
        err = [np.max(np.abs(_omega2(n, 0.3, t, theory)[:2] / mem - 1)) for t in (1e-6, 1e-7)]
        assert err[0] / err[1] == pytest.approx(10.0, rel=0.05)


def test_shear_tends_to_classical():
    """Two lower branches: relative gap below 1e-3 for h/R = 0.01, n <= 10, and O(tau)."""
    tau = shell.thickness_parameter(h=0.01, R=1.0)
    for n in range(1, 11):
        a = shell.dimensionless_roots(n, nu=0.3, thickness=tau)
        b = shell.dimensionless_roots(n, nu=0.3, thickness=tau, theory="shear")
        if n == 1:
            assert b[0] == a[0] == 0.0
        else:
            assert abs(b[0] / a[0] - 1) < 1e-3
        assert abs(b[1] / a[1] - 1) < 1e-3
        gaps = [abs(_omega2(n, 0.3, t, "shear")[1] / _omega2(n, 0.3, t)[1] - 1)
                for t in (1e-7, 1e-8)]
        assert gaps[0] / gaps[1] == pytest.approx(10.0, rel=0.05)


def test_thickness_shear_cutoff_matches_lamb_plate():
    """With kappa = pi^2/12 the third branch tends to the exact 3-D cutoff omega = pi c_s / h."""
    nu, kappa = 0.3, math.pi**2 / 12
    exact = math.pi**2 * (1 - nu) / 24  # omega^2 = pi^2 G / (rho h^2) as Omega^2 tau
    err = [abs(_omega2(3, nu, t, "shear", kappa)[2] * t / exact - 1) for t in (1e-6, 1e-8)]
    assert err[1] < 1e-6
    assert err[0] / err[1] == pytest.approx(100.0, rel=0.05)  # error O(tau)


@FAST
@given(nu=NUS, tau=TAUS, theory=st.sampled_from(shell.THEORIES))
def test_rigid_body_translation(nu, tau, theory):
    roots = shell.dimensionless_roots(1, nu=nu, thickness=tau, theory=theory)
    assert roots[0] == 0.0
    assert np.all(roots[1:] > 0)
    if theory == "classical":
        assert roots[1] ** 2 == pytest.approx(3 * (1 + nu) * (1 + tau), rel=1e-12)


@FAST
@given(nu=NUS, tau=TAUS, theory=st.sampled_from(shell.THEORIES))
def test_breathing_mode(nu, tau, theory):
    roots = shell.dimensionless_roots(0, nu=nu, thickness=tau, theory=theory)
    assert roots.shape == (1,)
    assert roots[0] ** 2 == pytest.approx(2 * (1 + nu), rel=1e-14)
    # the classical determinant at L = 0 has this root and one negative (spurious) root
    x = np.sort(np.roots(shell._classical(0.0, nu, tau)).real)
    assert x[0] < 0 and x[1] == pytest.approx(2 * (1 + nu), rel=1e-12)


def test_breathing_mode_symbolic():
    for theory in sym.THEORIES:
        assert sp.simplify(sym.breathing_omega2(theory) - 2 * (1 + sym.nu)) == 0


@FAST
@given(n=st.integers(min_value=0, max_value=60), nu=NUS, tau=TAUS,
       theory=st.sampled_from(shell.THEORIES))
def test_ascending_and_positive(n, nu, tau, theory):
    roots = shell.dimensionless_roots(n, nu=nu, thickness=tau, theory=theory)
    expected = 1 if n == 0 else (2 if theory == "classical" else 3)
    assert roots.shape == (expected,)
    assert np.all(np.isfinite(roots))
    assert np.all(np.diff(roots) > 0)
    assert np.all(roots[1 if n == 1 else 0:] > 0)


# ---------------------------------------------------------------- independent Ritz check
def _ritz(n, nu, tau, theory, kappa=SHEAR_FACTOR):
    """Eigenvalues of K, M built by Gauss-Legendre integration of the energies (mu = cos)."""
    mu, wq = legendre.leggauss(n + 4)
    P = legendre.Legendre.basis(n)
    p0, p1, p2 = P(mu), P.deriv(1)(mu), P.deriv(2)(mu)
    s = np.sqrt(1 - mu**2)
    f, df, d2f = p0, -s * p1, s**2 * p2 - mu * p1
    cot_df = -mu * p1
    z = np.zeros_like(mu)
    m = 2 if theory == "classical" else 3
    pad = [z] * (m - 2)
    e1 = np.array([d2f, f, *pad])
    e2 = np.array([cot_df, f, *pad])
    if theory == "classical":
        k1, k2 = np.array([d2f, -d2f]), np.array([cot_df, -cot_df])
    else:
        k1, k2 = np.array([z, z, d2f]), np.array([z, z, cot_df])
        gam = np.array([-df, df, df])

    def quad(a, b):
        return np.einsum("iq,jq,q->ij", a, b, wq)

    K = quad(e1, e1) + quad(e2, e2) + nu * (quad(e1, e2) + quad(e2, e1))
    K += tau * (quad(k1, k1) + quad(k2, k2) + nu * (quad(k1, k2) + quad(k2, k1)))
    disp = [np.array([df, z, *pad]), np.array([z, f, *pad])]
    M = sum(quad(d, d) for d in disp)
    if theory == "shear":
        K += kappa * (1 - nu) / 2 * quad(gam, gam)
        M += tau * quad(np.array([z, z, df]), np.array([z, z, df]))
    return np.sort(scipy.linalg.eigh(K, M, eigvals_only=True))


@pytest.mark.parametrize("theory", shell.THEORIES)
@pytest.mark.parametrize("n", [1, 2, 3, 7, 15])
def test_roots_equal_ritz_quadrature_of_energy(n, theory):
    for nu, tau in ((0.3, 1e-3), (-0.5, 2e-2), (0.45, 1e-5)):
        x = _omega2(n, nu, tau, theory)
        np.testing.assert_allclose(_ritz(n, nu, tau, theory), x, rtol=1e-9, atol=1e-11)


# ---------------------------------------------------------------- SymPy against numeric
@pytest.mark.parametrize("theory", shell.THEORIES)
def test_handwritten_coefficients_equal_sympy_exactly(theory):
    if theory == "classical":
        hand = shell._classical(sym.L, sym.nu, sym.tau)
    else:
        hand = shell._shear(sym.L, sym.nu, sym.tau, sym.kappa)
    derived = sym.coefficients(theory)
    assert len(hand) == len(derived)
    for a, b in zip(hand, derived, strict=True):
        assert sp.expand(a - b) == 0


@pytest.fixture(scope="module")
def lambdified():
    args = (sym.L, sym.nu, sym.tau, sym.kappa)
    return {t: sp.lambdify(args, list(sym.coefficients(t)), "math") for t in sym.THEORIES}


@FAST
@given(n=st.integers(min_value=0, max_value=40), nu=NUS, tau=TAUS,
       kappa=st.floats(min_value=0.5, max_value=1.0), theory=st.sampled_from(shell.THEORIES))
def test_sympy_coefficients_against_numeric(lambdified, n, nu, tau, kappa, theory):
    expected = np.array(lambdified[theory](n * (n + 1), nu, tau, kappa), dtype=float)
    got = shell.polynomial_coefficients(n, nu=nu, thickness=tau, theory=theory,
                                        shear_factor=kappa)
    np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-12 * np.max(np.abs(got)))


def test_derived_classical_equation_equals_published_form():
    """The SymPy result is, term by term, the equation printed in SDLS07 section 2.1 (Hayek's
    form, a = tau, b = L) and Junger & Feit's form (as quoted, e.g., in eq. A2.3.1 of
    rjeans/thesis, Appendix 2); both are transcribed here only to compare."""
    a, b, nu, x = sym.tau, sym.L, sym.nu, sym.Omega2
    hayek = (x**2 - x * (1 + 3 * nu - a * (1 - nu) + b * (1 + a * nu + a * b))
             + a * b * (b**2 - 4 * b + 5 - nu**2) + (1 - nu**2) * (b - 2 * (1 + a)))
    junger_feit = (x**2 - (1 + 3 * nu + b - a * (1 - nu - b**2 - nu * b)) * x
                   + (b - 2) * (1 - nu**2)
                   + a * (b**3 - 4 * b**2 + b * (5 - nu**2) - 2 * (1 - nu**2)))
    derived = sym.frequency_polynomial("classical").as_expr()
    assert sp.expand(hayek - derived) == 0
    assert sp.expand(junger_feit - derived) == 0


def test_symbolic_structure():
    for theory in sym.THEORIES:
        K, M = sym.stiffness_mass(theory)
        W = sp.diag(*[sym.L, 1, sym.L][: K.shape[0]])
        assert sp.simplify(W * K - (W * K).T) == sp.zeros(*K.shape)  # self-adjoint
        assert sp.factor(sym.coefficients(theory)[-1]).has(sym.L - 2)  # rigid body at n = 1
        assert sym.frequency_polynomial(theory).LC() == M.det()


@settings(max_examples=examples(25), deadline=None)
@given(n=NS, nu=NUS, tau=st.floats(min_value=1e-9, max_value=5e-2),
       theory=st.sampled_from(shell.THEORIES))
def test_roots_against_mpmath(n, nu, tau, theory):
    coef = shell.polynomial_coefficients(n, nu=nu, thickness=tau, theory=theory)
    with mpmath.workdps(40):
        ref = sorted(float(mpmath.re(r)) for r in mpmath.polyroots(
            [mpmath.mpf(c) for c in coef], maxsteps=200, extraprec=200))
    np.testing.assert_allclose(_omega2(n, nu, tau, theory), ref, rtol=1e-8)


# ---------------------------------------------------------------- dimensions and tables
@FAST
@given(scale=st.floats(min_value=0.1, max_value=10.0), theory=st.sampled_from(shell.THEORIES))
def test_scaling(scale, theory):
    base = dict(E=3e9, rho=1190.0, nu=0.35, R=0.12, h=4.78e-3, theory=theory)
    f0 = shell.mode_frequencies(3, **base)
    stiff = shell.mode_frequencies(3, **{**base, "E": base["E"] * scale})
    big = shell.mode_frequencies(3, **{**base, "R": base["R"] * scale, "h": base["h"] * scale})
    np.testing.assert_allclose(stiff, f0 * math.sqrt(scale), rtol=1e-10)
    np.testing.assert_allclose(big, f0 / scale, rtol=1e-10)


@pytest.mark.parametrize("theory", shell.THEORIES)
def test_mode_table_layout(theory):
    p = dict(E=4.75e7, rho=1190.0, nu=0.35, R=0.12, h=4.78e-3)
    ns = [0, 1, 2, 3, 4, 5]
    table = shell.mode_table(ns, **p, theory=theory)
    assert table.shape == (2 if theory == "classical" else 3, len(ns))
    assert np.isnan(table[1:, 0]).all() and table[0, 1] == 0.0
    for j, n in enumerate(ns[1:], start=1):
        np.testing.assert_array_equal(table[:, j], shell.mode_frequencies(n, **p, theory=theory))
    tau = shell.thickness_parameter(h=p["h"], R=p["R"])
    pre = shell.frequency_prefactor(E=p["E"], rho=p["rho"], nu=p["nu"], R=p["R"])
    dimless = shell.dimensionless_table(ns, nu=p["nu"], thickness=tau, theory=theory)
    np.testing.assert_allclose(table, pre * dimless, rtol=1e-14)


def test_reexports():
    assert shell.critical_deflection is contact.critical_deflection
    assert shell.force_coefficients is contact.force_coefficients
    assert {"critical_deflection", "force_coefficients"} <= set(shell.__all__)


# ---------------------------------------------------------------- validation messages
P = dict(E=4.75e7, rho=1190.0, nu=0.35, R=0.12, h=4.78e-3)


@pytest.mark.parametrize("bad", [2.5, -1, True, "2", 2.0])
def test_bad_mode_index(bad):
    with pytest.raises(ValueError, match=r"n \[-\] = .*must be an integer >= 0"):
        shell.mode_frequencies(bad, **P)


def test_numpy_integer_mode_index_accepted():
    np.testing.assert_array_equal(shell.mode_frequencies(np.int64(3), **P),
                                  shell.mode_frequencies(3, **P))


def test_negative_E():
    with pytest.raises(ValueError, match=r"E \[Pa\] = -1\.0: must be > 0"):
        shell.mode_frequencies(2, **{**P, "E": -1.0})


@pytest.mark.parametrize("bad", [0.5, -1.0, 0.7, float("nan")])
def test_nu_out_of_range(bad):
    with pytest.raises(ValueError, match=r"nu \[-\] = "):
        shell.dimensionless_roots(2, nu=bad, thickness=1e-3)


def test_nu_message_names_interval():
    with pytest.raises(ValueError, match=r"nu \[-\] = 0\.5: must lie in \(-1\.0, 0\.5\)"):
        shell.frequency_prefactor(E=1e9, rho=1e3, nu=0.5, R=1.0)


def test_unknown_theory_lists_known():
    with pytest.raises(ValueError, match=r"theory = 'flugge': unknown; .*'classical', 'shear'"):
        shell.mode_frequencies(2, **P, theory="flugge")
    with pytest.raises(ValueError, match=r"'classical', 'shear'"):
        sym.frequency_polynomial("flugge")


def test_bad_thickness():
    with pytest.raises(ValueError, match=r"thickness \[-\] = -0\.1: must be >= 0"):
        shell.dimensionless_roots(2, nu=0.3, thickness=-0.1)
    with pytest.raises(ValueError, match=r"thickness \[-\] = 0\.0: must be > 0"):
        shell.dimensionless_roots(2, nu=0.3, thickness=0.0, theory="shear")
    with pytest.raises(ValueError, match=r"h \[m\] = 0\.0: must be > 0"):
        shell.mode_frequencies(2, **{**P, "h": 0.0})


def test_a_shell_thicker_than_its_radius_is_refused():
    with pytest.raises(ValueError, match=r"h \[m\] = 0.02: must be < R \[m\] = 0.01"):
        shell.mode_frequencies(2, E=3e9, rho=1190.0, nu=0.35, R=0.01, h=0.02)
    with pytest.raises(ValueError, match=r"h \[m\] = 0.01: must be < R"):
        shell.thickness_parameter(h=0.01, R=0.01)
