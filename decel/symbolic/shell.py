"""Frequency equations of a complete spherical shell, derived in SymPy from the shell energy.

Nothing here is transcribed from a paper. For each theory the module

1. writes the strain-energy and kinetic-energy densities of an axisymmetric, torsion-free
   spherical shell (:func:`energy_densities`),
2. takes the Euler-Lagrange equations of ``sin(theta) (V - Omega^2 T)`` (harmonic motion,
   Hamilton's principle; ``sin(theta)`` is the area element of the unit sphere),
3. substitutes the ansatz ``u = U f'``, ``w = W f``, ``psi = Psi f'`` with ``f = P_n(cos theta)``
   and ``' = d/dtheta``, and removes every ``f''``, ``f'''``, ... with Legendre's equation
   ``f'' = -cot(theta) f' - L f``, ``L = n (n + 1)``; each equation then is a constant times
   ``sin(theta) f'`` (u and psi equations) or ``sin(theta) f`` (w equation), which is checked,
   not assumed (:func:`modal_equations`),
4. reads off the stiffness and mass matrices ``K``, ``M`` (:func:`stiffness_mass`) and the
   frequency polynomial ``det(Omega^2 M - K)`` (:func:`frequency_polynomial`).

Scaling: lengths in units of the radius R, energies per unit area in units of the membrane
stiffness ``C = E h / (1 - nu^2)``, so the bending stiffness is ``tau = h^2 / (12 R^2)`` (the
"thickness" parameter), the transverse shear stiffness is ``kappa (1 - nu) / 2`` and the
frequency is ``Omega = omega R / c_p`` with ``c_p = sqrt(E / (rho (1 - nu^2)))``.

Strains (w outward, u along increasing colatitude theta, Love/Kraus first approximation):
membrane ``e1 = u' + w``, ``e2 = u cot + w``; classical rotation ``beta = u - w'`` and
curvature changes ``k1 = beta'``, ``k2 = beta cot``. The shear theory replaces ``beta`` in the
curvatures by an independent rotation ``psi`` and adds the shear strain ``gamma = psi - beta``
with energy ``kappa (1 - nu) gamma^2 / 4`` and rotary inertia ``tau psi^2 / 2``.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

__all__ = [
    "L",
    "nu",
    "tau",
    "kappa",
    "Omega2",
    "THEORIES",
    "energy_densities",
    "modal_equations",
    "stiffness_mass",
    "frequency_polynomial",
    "coefficients",
    "breathing_omega2",
]

L, nu, tau, kappa, Omega2 = sp.symbols("L nu tau kappa Omega2")
THEORIES = ("classical", "shear")

_theta = sp.Symbol("theta")
_U, _W, _Psi = sp.symbols("U W Psi")


def _check(theory: str) -> str:
    if theory not in THEORIES:
        known = ", ".join(repr(t) for t in THEORIES)
        raise ValueError(f"theory = {theory!r}: unknown; expected one of {known}")
    return theory


def energy_densities(theory: str) -> tuple[sp.Expr, sp.Expr, tuple[sp.Function, ...]]:
    """Strain and kinetic energy per unit area, ``(V, T, fields)``, in the scaled units above.

    ``fields`` are ``(u, w)`` (classical) or ``(u, w, psi)`` (shear), functions of theta.
    ``T`` multiplies ``Omega^2`` (harmonic motion).

    Parameters
    ----------
    theory : {"classical", "shear"}
        Shell theory (ValueError otherwise).

    Returns
    -------
    V : sympy.Expr
        Strain energy per unit area [-], in units of ``C`` (lengths in units of ``R``), in
        the fields and the symbols ``nu``, ``tau`` (and ``kappa``).
    T : sympy.Expr
        Kinetic energy per unit area divided by ``Omega^2`` [-], same units.
    fields : tuple of sympy.Function
        The displacement fields [-] (in units of ``R``; ``psi`` a rotation [rad]), applied
        to the colatitude ``theta`` [rad].

    Examples
    --------
    >>> V, T, fields = energy_densities("classical")
    >>> [str(f) for f in fields]
    ['u(theta)', 'w(theta)']
    """
    _check(theory)
    th = _theta
    cot = sp.cos(th) / sp.sin(th)
    u, w, psi = (sp.Function(s)(th) for s in ("u", "w", "psi"))
    e1 = sp.diff(u, th) + w
    e2 = u * cot + w
    beta = u - sp.diff(w, th)
    rot = beta if theory == "classical" else psi
    k1 = sp.diff(rot, th)
    k2 = rot * cot
    V = (e1**2 + e2**2 + 2 * nu * e1 * e2) / 2 + tau * (k1**2 + k2**2 + 2 * nu * k1 * k2) / 2
    T = (u**2 + w**2) / 2
    if theory == "classical":
        return V, T, (u, w)
    V += kappa * (1 - nu) * (psi - beta) ** 2 / 4
    T += tau * psi**2 / 2
    return V, T, (u, w, psi)


def _legendre_reduce(expr: sp.Expr, f: sp.Expr) -> sp.Expr:
    """Replace every derivative of ``f`` of order >= 2 using Legendre's equation."""
    th = _theta
    second = -sp.cos(th) / sp.sin(th) * sp.diff(f, th) - L * f
    while True:
        orders = [d.derivative_count for d in expr.atoms(sp.Derivative) if d.expr == f]
        top = max(orders, default=1)
        if top < 2:
            return expr
        expr = expr.subs(sp.Derivative(f, (th, top)), sp.diff(second, th, top - 2))


def _split(expr: sp.Expr, f: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """Write ``expr = A f + B f'`` and return ``(A, B)`` as rational functions of sin, cos."""
    th = _theta
    s, c, f0, f1 = sp.symbols("s c F0 F1")
    e = expr.subs(sp.diff(f, th), f1).subs(f, f0).xreplace({sp.sin(th): s, sp.cos(th): c})
    e = sp.expand(e)
    out = []
    for basis in (f0, f1):
        num, den = sp.fraction(sp.together(e.coeff(basis)))
        num = sp.rem(sp.Poly(sp.expand(num), c), sp.Poly(c**2 + s**2 - 1, c)).as_expr()
        out.append(sp.factor(sp.cancel(num / den)).subs(s, sp.sin(th)))
    return out[0], out[1]


@cache
def modal_equations(theory: str) -> tuple[sp.Expr, ...]:
    """Euler-Lagrange equations reduced by the Legendre ansatz, linear in ``U, W (, Psi)``.

    Equation i is the Euler-Lagrange expression of field i divided by ``sin(theta) f'`` (u,
    psi) or ``sin(theta) f`` (w); a ValueError is raised if the division leaves any theta.

    Parameters
    ----------
    theory : {"classical", "shear"}
        Shell theory (ValueError otherwise).

    Returns
    -------
    tuple of sympy.Expr
        One expression per field [-] (2 classical, 3 shear), linear in the amplitudes
        ``U, W`` (and ``Psi``), in ``L``, ``nu``, ``tau``, ``Omega2`` (and ``kappa``).
        Cached: repeated calls return the same tuple.

    Examples
    --------
    >>> eqs = modal_equations("classical")
    >>> len(eqs)
    2
    """
    V, T, fields = energy_densities(_check(theory))
    th = _theta
    f = sp.Function("f")(th)
    lag = sp.sin(th) * (V - Omega2 * T)
    ansatz = {fields[0]: _U * sp.diff(f, th), fields[1]: _W * f}
    if len(fields) == 3:
        ansatz[fields[2]] = _Psi * sp.diff(f, th)
    rows = []
    for i, eq in enumerate(sp.euler_equations(lag, fields, th)):
        expr = _legendre_reduce(eq.lhs.subs(ansatz).doit(), f)
        a_f, a_df = _split(expr, f)
        keep, drop = (a_f, a_df) if i == 1 else (a_df, a_f)
        row = sp.simplify(keep / sp.sin(th))
        if drop != 0 or row.has(th):
            raise ValueError(f"ansatz does not separate the equation of {fields[i]}")
        rows.append(sp.expand(row))
    return tuple(rows)


@cache
def stiffness_mass(theory: str) -> tuple[sp.Matrix, sp.Matrix]:
    """``(K, M)`` with modal equations ``(K - Omega^2 M) a = 0``, ``a = (U, W[, Psi])``.

    ``diag(L, 1[, L]) K`` is symmetric (the Galerkin norms of ``f'`` and ``f``).

    Parameters
    ----------
    theory : {"classical", "shear"}
        Shell theory (ValueError otherwise).

    Returns
    -------
    K : sympy.Matrix
        Stiffness matrix [-], 2x2 (classical) or 3x3 (shear), in ``L``, ``nu``, ``tau``
        (and ``kappa``).
    M : sympy.Matrix
        Mass matrix [-], of the same size. Both cached.

    Examples
    --------
    >>> K, M = stiffness_mass("shear")
    >>> M
    Matrix([
    [1, 0,   0],
    [0, 1,   0],
    [0, 0, tau]])
    """
    rows = modal_equations(_check(theory))
    amps = (_U, _W, _Psi)[: len(rows)]
    A = sp.Matrix([[sp.expand(r).coeff(a) for a in amps] for r in rows])
    K = A.subs(Omega2, 0)
    M = -A.diff(Omega2)
    return K, M


@cache
def frequency_polynomial(theory: str) -> sp.Poly:
    """``det(Omega2 M - K)`` as a Poly in ``Omega2``; leading coefficient ``det M > 0``.

    Parameters
    ----------
    theory : {"classical", "shear"}
        Shell theory (ValueError otherwise).

    Returns
    -------
    sympy.Poly
        Polynomial [-] in ``Omega2`` of degree 2 (classical) or 3 (shear), coefficients in
        ``L``, ``nu``, ``tau`` (and ``kappa``). Cached.

    Examples
    --------
    >>> frequency_polynomial("classical").degree(), frequency_polynomial("shear").degree()
    (2, 3)
    """
    K, M = stiffness_mass(_check(theory))
    return sp.Poly(sp.expand((Omega2 * M - K).det()), Omega2)


def coefficients(theory: str) -> tuple[sp.Expr, ...]:
    """Coefficients of :func:`frequency_polynomial`, highest power of ``Omega2`` first.

    Parameters
    ----------
    theory : {"classical", "shear"}
        Shell theory (ValueError otherwise).

    Returns
    -------
    tuple of sympy.Expr
        The 3 (classical) or 4 (shear) coefficients [-], each factored.

    Examples
    --------
    >>> c = coefficients("classical")
    >>> sp.factor(c[2].subs(L, 2))
    0
    """
    return tuple(sp.factor(c) for c in frequency_polynomial(theory).all_coeffs())


def breathing_omega2(theory: str) -> sp.Expr:
    """``Omega^2`` of the n = 0 breathing mode: ``K_ww / M_ww`` at ``L = 0``.

    For n = 0, ``f' = 0``, so u and psi vanish and only the w equation is left.

    Parameters
    ----------
    theory : {"classical", "shear"}
        Shell theory (ValueError otherwise).

    Returns
    -------
    sympy.Expr
        ``Omega^2`` [-] of the breathing mode, in ``nu``.

    Examples
    --------
    >>> breathing_omega2("classical")
    2*nu + 2
    """
    K, M = stiffness_mass(_check(theory))
    return sp.expand(K[1, 1].subs(L, 0) / M[1, 1])
