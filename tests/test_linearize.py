"""Tests of decel.model.linearize and decel.symbolic.linear: physics, SymPy agreement,
validation."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from _hyp import examples
from hypothesis import given, settings
from hypothesis import strategies as st

from decel import springs
from decel.model import linearize as lin
from decel.model.equations import VARIANTS, Mode, contact_elastic, rhs
from decel.model.params import DropParams
from decel.symbolic import linear as sym

VARIANT = st.sampled_from(VARIANTS)
SIGN = st.sampled_from((-1, 0, 1))
SLIDE = st.sampled_from((-1, 1))


def _magnitude(hi: float, floor: float):
    """0 exactly, or a value in [floor, hi]: a coefficient that is either absent or of
    physical size (no subnormal, no 1e-300: their SymPy and numeric round-offs differ)."""
    return st.one_of(st.just(0.0), st.floats(floor, hi))


@st.composite
def drop_params(draw, payload=None, damped=None):
    """A physically sensible DropParams (SI); ``damped``: None any, True A, alpha > 0."""
    l0 = draw(st.floats(0.03, 0.15))
    if damped:
        A, alpha = draw(st.floats(0.1, 100.0)), draw(st.floats(0.01, 10.0))
    elif damped is None:
        A, alpha = draw(_magnitude(100.0, 1e-3)), draw(_magnitude(10.0, 1e-4))
    else:
        A = alpha = 0.0
    return DropParams(
        M=draw(st.floats(0.2, 5.0)), m=draw(st.floats(0.05, 2.0)),
        k=draw(st.floats(100.0, 2e4)), l0=l0, l1=l0 * draw(st.floats(1.0, 1.5)),
        L0=draw(st.floats(0.05, 0.3)), a=draw(st.floats(100.0, 1e4)),
        K=draw(_magnitude(1e5, 1.0)), b=draw(_magnitude(1e6, 1.0)), A=A, alpha=alpha,
        B=draw(_magnitude(10.0, 1e-4)), Ba=draw(_magnitude(1.0, 1e-5)),
        Delta=draw(_magnitude(10.0, 1e-4)), delta=draw(_magnitude(10.0, 1e-4)),
        payload=draw(st.booleans()) if payload is None else payload,
        payload_height=draw(st.floats(0.01, 0.05)),  # leaves rattle space for L0 >= 0.05 m
    )


def _has_rest(p):
    """True when a phase-I rest state exists (the contact force can carry (M + m) g)."""
    return contact_elastic(min(p.L0, p.e_c), p, 1) > (p.M + p.m) * p.g


REST = drop_params(payload=True).filter(_has_rest)
REST_UNDAMPED = drop_params(payload=True, damped=False).filter(_has_rest)
REST_DAMPED = drop_params(payload=True, damped=True).filter(_has_rest)


_NOISE = 1e3 * np.finfo(float).eps  # round-off allowance of one rhs evaluation [-]


def _fd_jacobian(p, y, mode, variant):
    """Fourth-order central differences of rhs[0:4] w.r.t. y[0:4], and their round-off bound."""
    y = np.asarray(y, dtype=float)
    e = p.L0 - y[0]
    steps = [1e-3 * e if mode.contact else 1e-6, 1e-4 * max(1.0, abs(y[1])),
             1e-4 * p.l1, 1e-4 * max(1.0, abs(y[3]))]
    J, noise = np.empty((4, 4)), np.empty((4, 4))
    for j, h in enumerate(steps):
        def f(d, j=j):
            yy = y.copy()
            yy[j] += d
            return np.array(rhs(0.0, np.concatenate([yy, np.zeros(7)]), p, mode, variant)[:4])
        fs = {d: f(d * h) for d in (-2, -1, 1, 2)}
        J[:, j] = (8 * (fs[1] - fs[-1]) - (fs[2] - fs[-2])) / (12 * h)
        noise[:, j] = _NOISE * (np.max(np.abs(list(fs.values())), axis=0) + p.g) / h
    return J, noise


def _assert_jac_close(J, ref, rtol, noise=0.0):
    scale = np.max(np.abs(ref), axis=1, keepdims=True)
    ok = np.abs(J - ref) <= rtol * np.abs(ref) + 1e-9 * scale + noise + 1e-12
    assert np.all(ok), (J, ref)


@settings(max_examples=examples(150), deadline=None)
@given(p=drop_params(), variant=VARIANT, contact=st.booleans(), phase=st.sampled_from((1, 2)),
       sZ=SIGN, sz=SIGN, u=st.floats(1e-4, 0.9), Zd=st.floats(-5.0, 5.0),
       z=st.floats(-0.05, 0.05), zd=st.floats(-5.0, 5.0))
def test_jacobian_matches_finite_differences(p, variant, contact, phase, sZ, sz, u, Zd, z, zd):
    Z = p.L0 * (1.0 - u) if contact else p.L0 * (1.0 + u)
    mode = Mode(contact, phase, sZ, sz)
    J = lin.jacobian(p, [Z, Zd, z, zd], variant=variant, mode=mode)
    ref, noise = _fd_jacobian(p, [Z, Zd, z, zd], mode, variant)
    _assert_jac_close(J, ref, 1e-6, noise)


@pytest.fixture(scope="module")
def sympy_jacobians():
    s = sym.symbols()
    args = (s.M, s.m, s.g, s.k, s.l0, s.l1, s.L0, s.a, s.K, s.b, s.A, s.alpha,
            s.Z, s.Zd, s.z, s.zd)
    return {var: sp.lambdify(args, sym.jacobian(var, s), "numpy") for var in VARIANTS}


@settings(max_examples=examples(60), deadline=None)
@given(p=drop_params(payload=True), variant=VARIANT, sZ=SLIDE, sz=SLIDE,
       u=st.floats(1e-4, 0.9), Zd=st.floats(-5.0, 5.0), z=st.floats(-0.05, 0.05),
       zd=st.floats(-5.0, 5.0))
def test_sympy_jacobian_equals_numeric(sympy_jacobians, p, variant, sZ, sz, u, Zd, z, zd):
    p = p.replace(B=0.0, Ba=0.0)  # the SymPy model leaves the quadratic drags out
    Z = p.L0 * (1.0 - u)
    J = lin.jacobian(p, [Z, Zd, z, zd], variant=variant, mode=Mode(True, 1, sZ, sz))
    ref = np.array(sympy_jacobians[variant](p.M, p.m, p.g, p.k, p.l0, p.l1, p.L0, p.a, p.K,
                                            p.b, p.A, p.alpha, Z, Zd, z, zd), dtype=float)
    _assert_jac_close(J, ref, 1e-10)


@pytest.mark.parametrize("variant", VARIANTS)
def test_sympy_full_jacobian_reduces_to_linear_form(variant):
    s = sym.symbols()
    kc, ks = sym.stiffnesses(s)
    diff = sym.jacobian(variant, s) - sym.linear_jacobian(variant, s).subs({s.kc: kc, s.ks: ks})
    assert sp.simplify(diff) == sp.zeros(4, 4)


@pytest.fixture(scope="module")
def sympy_linear():
    """Lambdified SymPy linear Jacobian and characteristic coefficients per variant."""
    s = sym.symbols()
    args = (s.M, s.m, s.kc, s.ks, s.A, s.alpha)
    return {var: (sp.lambdify(args, sym.linear_jacobian(var, s), "numpy"),
                  sp.lambdify(args, sym.char_poly(var, s).all_coeffs(), "numpy"))
            for var in VARIANTS}


def _linear_args(p):
    kc, ks = lin.linear_stiffnesses(p)
    return p.M, p.m, kc, ks, p.A, p.alpha


@settings(max_examples=examples(40), deadline=None)
@given(p=REST, variant=VARIANT)
def test_linear_matrix_matches_linearize_and_sympy(sympy_linear, p, variant):
    J, _ = lin.linearize(p, variant=variant)
    M, m, kc, ks, A, alpha = _linear_args(p)
    Jl = lin.linear_matrix(M=M, m=m, kc=kc, ks=ks, A=A, alpha=alpha, variant=variant)
    _assert_jac_close(J, Jl, 1e-12)
    Js = np.array(sympy_linear[variant][0](M, m, kc, ks, A, alpha), dtype=float)
    _assert_jac_close(J, Js, 1e-12)


@pytest.mark.parametrize("variant", VARIANTS)
def test_sympy_equilibrium_conditions(variant):
    s = sym.symbols()
    cond = sym.equilibrium_conditions(variant)
    assert sp.simplify(cond["C"] - (s.M + s.m) * s.g) == 0
    assert sp.simplify(cond["f"] - s.m * s.g) == 0


@settings(max_examples=examples(60), deadline=None)
@given(p=REST, variant=VARIANT)
def test_equilibrium_is_a_fixed_point(p, variant):
    p = p.replace(Delta=0.0, delta=0.0)  # Coulomb terms are dropped in the linearization
    Z, z = lin.equilibrium_state(p, variant=variant)
    assert 0.0 < Z < p.L0
    e = p.L0 - Z
    # Z is stored to one ulp of L0, so C is exact to about kc * ulp(L0)
    assert contact_elastic(e, p, 1) == pytest.approx((p.M + p.m) * p.g, rel=1e-9)
    f = springs.force(z, k=p.k, l0=p.l0, l1=p.l1)
    assert f == pytest.approx(p.m * p.g, rel=1e-9)
    for mode in (Mode(True, 1, 1, 1), Mode(True, 1, -1, -1)):
        r = rhs(0.0, [Z, 0.0, z, 0.0] + [0.0] * 7, p, mode, variant)
        assert abs(r[1]) <= 1e-9 * p.g and abs(r[3]) <= 1e-9 * p.g


def test_equilibrium_closed_form_hertz_only():
    p = DropParams(K=0.0, b=0.0, a=3000.0, M=2.0, m=0.7)
    Z, _ = lin.equilibrium_state(p, variant="paper")
    e_exact = ((p.M + p.m) * p.g / p.a) ** 2
    assert p.L0 - Z == pytest.approx(e_exact, rel=1e-9)
    kc, _ = lin.linear_stiffnesses(p)
    assert kc == pytest.approx(p.a**2 / (2 * (p.M + p.m) * p.g), rel=1e-9)


def _chain_frequencies(p):
    """Normal-mode angular frequencies [rad/s] of ground-kc-M-ks-m (absolute coordinates)."""
    kc, ks = lin.linear_stiffnesses(p)
    s = (kc + ks) / p.M + ks / p.m
    root = math.sqrt(s * s - 4 * kc * ks / (p.M * p.m))
    return math.sqrt((s - root) / 2), math.sqrt((s + root) / 2)


@settings(max_examples=examples(60), deadline=None)
@given(p=REST_UNDAMPED)
def test_undamped_consistent_eigenvalues_are_chain_modes(p):
    w = lin.eigenvalues(p, variant="consistent")
    lo, hi = _chain_frequencies(p)
    assert np.all(np.abs(w.real) <= 1e-7 * hi)
    np.testing.assert_allclose(w.imag, [-hi, -lo, lo, hi], rtol=1e-7)


@settings(max_examples=examples(60), deadline=None)
@given(p=REST_DAMPED, variant=VARIANT)
def test_damping_makes_all_modes_decay(p, variant):
    assert np.all(lin.eigenvalues(p, variant=variant).real < 0.0)


@pytest.mark.parametrize("variant", VARIANTS)
def test_coulomb_terms_do_not_enter(variant):
    p = DropParams()
    J0, x0 = lin.linearize(p.replace(Delta=0.0, delta=0.0), variant=variant)
    J1, x1 = lin.linearize(p.replace(Delta=50.0, delta=20.0), variant=variant)
    assert np.array_equal(J0, J1) and np.array_equal(x0, x1)


@settings(max_examples=examples(40), deadline=None)
@given(p=REST, variant=VARIANT)
def test_char_poly_matches_matrix_and_sympy(sympy_linear, p, variant):
    c = lin.char_poly(p, variant=variant)
    J, _ = lin.linearize(p, variant=variant)
    np.testing.assert_allclose(c, np.poly(J), rtol=1e-7, atol=1e-9 * np.max(np.abs(c)))
    cs = np.array(sympy_linear[variant][1](*_linear_args(p)), dtype=float)
    # a coefficient can vanish (no damping): an absolute tolerance at the polynomial's scale
    np.testing.assert_allclose(c, cs, rtol=1e-12, atol=1e-13 * np.max(np.abs(c)))


@pytest.mark.parametrize("variant", VARIANTS)
@pytest.mark.parametrize("alpha", [5e-324, 1e-300, 0.0])
def test_char_poly_with_a_vanishing_damping_coefficient(sympy_linear, variant, alpha):
    """The failure hypothesis once drew (alpha = 5e-324, a subnormal): the coefficients that
    damping makes are then ~1e-320 in SymPy and in numpy, equal only to an absolute
    tolerance at the polynomial's scale."""
    p = DropParams(A=0.0, alpha=alpha, payload=True)
    assert _has_rest(p)
    c = lin.char_poly(p, variant=variant)
    cs = np.array(sympy_linear[variant][1](*_linear_args(p)), dtype=float)
    np.testing.assert_allclose(c, cs, rtol=1e-12, atol=1e-13 * np.max(np.abs(c)))


def test_paper_variant_is_block_triangular():
    assert sym.is_block_triangular("paper")
    assert not sym.is_block_triangular("consistent")
    s = sym.symbols()
    top, bottom = sym.block_polys("paper")
    assert sp.cancel(top * bottom - sym.char_poly("paper", s).as_expr()) == 0
    assert sp.cancel(top * s.M - (s.M * s.lam**2 + s.A * s.lam + s.kc)) == 0
    assert sp.cancel(bottom * (s.M + s.m)
                     - ((s.M + s.m) * s.lam**2 + s.alpha * s.lam + s.ks)) == 0


@settings(max_examples=examples(40), deadline=None)
@given(p=REST)
def test_paper_eigenvalues_are_those_of_each_block(p):
    J, _ = lin.linearize(p, variant="paper")
    assert np.all(J[2:, :2] == 0.0)
    kc, ks = lin.linear_stiffnesses(p)
    blocks = np.concatenate([np.roots([p.M, p.A, kc]), np.roots([p.M + p.m, p.alpha, ks])])
    w = lin.eigenvalues(p, variant="paper")
    np.testing.assert_allclose(w, lin._sorted(blocks), rtol=1e-8, atol=1e-10 * np.abs(w).max())


def test_printed_polynomial_symbolic():
    s = sym.symbols()
    assert sym.printed_undamped_difference(corrected=True) == 0
    diff = sym.printed_undamped_difference(corrected=False)
    expected = (s.M - s.m) * (s.M + s.m) * s.ks * (s.M * s.lam**2 + s.kc) / (s.M**3 * s.m)
    assert sp.simplify(diff - expected) == 0
    resid = sym.damping_residual()
    assert sp.expand(resid + (s.A * s.alpha * s.lam**2
                              + (s.A * s.ks + s.alpha * s.kc) * s.lam) / s.M**2) == 0
    assert sym.damping_reading_solutions() == []


def test_partial_damping_readings():
    s = sym.symbols()
    eqs, (Ap, alp) = sym.damping_reading_equations()
    # l^1 for every kc, ks: only A_p = A/(M + m), alpha_p = alpha/m
    num1 = sp.Poly(sp.numer(eqs[1]), s.kc, s.ks)
    sol1 = sp.solve(num1.coeffs(), [Ap, alp], dict=True)
    assert sol1 == [{Ap: s.A / (s.M + s.m), alp: s.alpha / s.m}]
    # l^3 and l^2: the roots of x^2 - (A/M + alpha (M+m)/(M m)) x + A alpha/(M m)
    for sol in sym.damping_reading_solutions((3, 2)):
        assert sp.simplify(sol[Ap] + sol[alp] - s.A / s.M - s.alpha * (s.M + s.m)
                           / (s.M * s.m)) == 0
        assert sp.simplify(sol[Ap] * sol[alp] - s.A * s.alpha / (s.M * s.m)) == 0
    # the l^1 reading fails l^3 unless A = alpha = 0
    assert sp.simplify(eqs[3].subs(sol1[0])) != 0


@settings(max_examples=examples(40), deadline=None)
@given(p=REST)
def test_printed_polynomial_numeric(p):
    kw = lin.printed_arguments(p)
    kc, ks = lin.linear_stiffnesses(p)
    c = lin.char_poly(p, variant="consistent")
    pr = lin.char_poly_printed(corrected=True, **kw)
    resid = np.array([0.0, 0.0, -p.A * p.alpha, -(p.A * ks + p.alpha * kc), 0.0]) / p.M**2
    np.testing.assert_allclose(c, pr + resid, rtol=1e-10, atol=1e-12 * np.abs(c).max())
    c0 = lin.char_poly(p.replace(A=0.0, alpha=0.0), variant="consistent")
    kw0 = dict(kw, A=0.0, alpha=0.0)
    np.testing.assert_allclose(lin.char_poly_printed(corrected=True, **kw0), c0, rtol=1e-12)
    raw = lin.char_poly_printed(corrected=False, **kw0)
    extra = (p.M - p.m) * (p.M + p.m) * ks / (p.M**3 * p.m) * np.array([0, 0, p.M, 0, kc])
    np.testing.assert_allclose(c0 - raw, extra, rtol=1e-9, atol=1e-12 * np.abs(c0).max())


def test_printed_equals_consistent_when_masses_equal():
    p = DropParams(M=0.5, m=0.5, A=0.0, alpha=0.0)
    kw = lin.printed_arguments(p)
    np.testing.assert_allclose(lin.char_poly_printed(**kw),
                               lin.char_poly(p, variant="consistent"), rtol=1e-12)


@pytest.mark.parametrize("figure", lin.FIGURES)
@pytest.mark.parametrize("variant", VARIANTS)
def test_figure_sweep(figure, variant):
    p = lin.figure_params(figure)
    As = np.linspace(0.0, lin.FIGURE_A_MAX, 3)
    w = lin.eigenvalue_sweep(p, variant=variant, alphas=lin.FIGURE_ALPHAS, As=As)
    assert w.shape == (len(lin.FIGURE_ALPHAS), 3, 4)
    for i, al in enumerate(lin.FIGURE_ALPHAS):
        for j, a_ in enumerate(As):
            ref = lin.eigenvalues(p.replace(alpha=al, A=a_), variant=variant)
            np.testing.assert_allclose(w[i, j], ref, rtol=1e-12)
    assert np.all(np.abs(w[0, 0].real) <= 1e-9 * np.abs(w[0, 0]).max())  # undamped
    assert np.all(w[1:, 1:].real < 0.0)  # both dampers on


def test_printed_sweep_roots():
    As, alphas = [0.0, 2.0], [0.0, 1.0]
    w = lin.printed_eigenvalue_sweep(k=1e4, eps=6000.0, M=0.55, m=0.5, alphas=alphas, As=As)
    for i, al in enumerate(alphas):
        for j, a_ in enumerate(As):
            c = lin.char_poly_printed(k=1e4, eps=6000.0, M=0.55, m=0.5, alpha=al, A=a_)
            assert np.all(np.abs(np.polyval(c, w[i, j])) <= 1e-8 * np.abs(w[i, j]) ** 4)


def test_eigenvalues_are_sorted():
    w = lin.eigenvalues(DropParams(), variant="consistent")
    assert np.all(np.diff(w.imag) >= 0.0)
    assert np.all(w.imag[:2] < 0.0) and np.all(w.imag[2:] > 0.0)


def test_validation_messages():
    p = DropParams()
    with pytest.raises(ValueError, match=r"variant = 'exact': unknown; expected one of "
                                         r"'paper', 'consistent'"):
        lin.linearize(p, variant="exact")
    with pytest.raises(ValueError, match=r"variant = 'x'.*'paper', 'consistent'"):
        sym.linear_jacobian("x")
    with pytest.raises(ValueError, match=r"params = dict object: must be a DropParams"):
        lin.eigenvalues({"M": 1.0}, variant="paper")
    with pytest.raises(ValueError, match=r"Z \[m\] = 0.2: out of contact; a contact mode "
                                         r"needs 0 <= Z < L0 = 0.15 m"):
        lin.jacobian(p, [0.2, 0.0, 0.0, 0.0], variant="paper", mode=Mode(True, 1, 1, 1))
    with pytest.raises(ValueError, match=r"payload = False: .*needs payload=True"):
        lin.linearize(p.replace(payload=False), variant="consistent")
    with pytest.raises(ValueError, match=r"mode = .*: must be a decel.model.equations.Mode"):
        lin.jacobian(p, [0.1, 0.0, 0.0, 0.0], variant="paper", mode=Mode(True, 3, 1, 1))
    with pytest.raises(ValueError, match=r"state = .*: needs 4 finite entries"):
        lin.jacobian(p, [0.1, math.nan, 0.0, 0.0], variant="paper", mode=Mode(True, 1, 1, 1))
    with pytest.raises(ValueError, match=r"\(M \+ m\) g \[N\] = .*no phase-I rest state"):
        lin.equilibrium_state(p.replace(a=10.0, M=50.0), variant="paper")
    with pytest.raises(ValueError, match=r"no phase-I rest state"):
        lin.equilibrium_state(p.replace(e_c=1e-6), variant="paper")
    with pytest.raises(ValueError, match=r"As \[N s/m\] = .*finite values >= 0"):
        lin.eigenvalue_sweep(p, variant="paper", alphas=[0.0], As=[-1.0])
    with pytest.raises(ValueError, match=r"alphas \[1/s\] = .*non-empty"):
        lin.printed_eigenvalue_sweep(k=1.0, eps=1.0, M=1.0, m=1.0, alphas=[], As=[0.0])
    with pytest.raises(ValueError, match=r"eps \[N/m\] = -1.0: must be > 0"):
        lin.char_poly_printed(k=1.0, eps=-1.0, M=1.0, m=1.0, alpha=0.0, A=0.0)
    with pytest.raises(ValueError, match=r"ks \[N/m\] = 0.0: must be > 0"):
        lin.linear_matrix(M=1.0, m=1.0, kc=1.0, ks=0.0, A=0.0, alpha=0.0, variant="paper")
    with pytest.raises(ValueError, match=r"figure = 'D': unknown; expected one of 'A', 'B', "
                                         r"'C'"):
        lin.figure_params("D")
