"""SymPy derivations for the Pauchard-Rica container contact (paper, Sec. "Container model").

Starting from the printed energies (Eq. "energymorefinal") of the axial deflection ``e`` [m]

- ``U_I  = E pi h^(5/2) e^(3/2) / (30 X R) + pi E h e^3 / (144 R)``
- ``U_II = 2 E pi h^(5/2) e^(3/2) / (15 X R) + pi E h^3 e / (144 R)``

with ``X = (60 (1 - nu^2)^5)^(1/4)``,

this module derives the forces ``dU/de`` and so the coefficients ``a, b, c`` of
``F_I = a sqrt(e) + b e^2``, ``F_II = 4 a sqrt(e) + c`` (magnitudes; the paper prints them with
a minus sign), the equation ``U_I = U_II`` reduced to ``s = e/h`` (it depends on ``nu`` only),
and the crossover ``a sqrt(e) = b e^2`` of the two terms of ``F_I``.
"""

from __future__ import annotations

import sympy as sp

__all__ = [
    "symbols",
    "x_factor",
    "energies",
    "forces",
    "force_coefficients",
    "critical_equation",
    "crossover_ratio",
]


def symbols() -> tuple[sp.Symbol, ...]:
    """``(e, E, h, R, nu)``: all positive except ``nu`` (real, in (-1, 1/2)).

    Returns
    -------
    e : sympy.Symbol
        Axial deflection [m], positive.
    E : sympy.Symbol
        Young's modulus [Pa], positive.
    h : sympy.Symbol
        Shell thickness [m], positive.
    R : sympy.Symbol
        Shell radius [m], positive.
    nu : sympy.Symbol
        Poisson ratio [-], real (the range (-1, 1/2) is not an assumption of the symbol).

    Examples
    --------
    >>> symbols()
    (e, E, h, R, nu)
    """
    e, E, h, R = sp.symbols("e E h R", positive=True)
    nu = sp.Symbol("nu", real=True)
    return e, E, h, R, nu


def x_factor() -> sp.Expr:
    """``X = (60 (1 - nu^2)^5)^(1/4)`` [-].

    Returns
    -------
    sympy.Expr
        ``X`` [-] in the symbol ``nu`` of :func:`symbols`.

    Examples
    --------
    >>> nu = symbols()[4]
    >>> sp.simplify(x_factor().subs(nu, 0) ** 4)
    60
    """
    nu = symbols()[4]
    return (60 * (1 - nu**2) ** 5) ** sp.Rational(1, 4)


def energies() -> tuple[sp.Expr, sp.Expr]:
    """The printed ``(U_I, U_II)`` [J] as SymPy expressions of ``e, E, h, R, nu``.

    Returns
    -------
    U_I : sympy.Expr
        Phase-I energy [J] (flattened cap).
    U_II : sympy.Expr
        Phase-II energy [J] (buckled trough).
    """
    e, E, h, R, nu = symbols()
    X = x_factor()
    u1 = E * sp.pi * h ** sp.Rational(5, 2) * e ** sp.Rational(3, 2) / (30 * X * R) + (
        sp.pi * E * h * e**3 / (144 * R)
    )
    u2 = 2 * E * sp.pi * h ** sp.Rational(5, 2) * e ** sp.Rational(3, 2) / (15 * X * R) + (
        sp.pi * E * h**3 * e / (144 * R)
    )
    return u1, u2


def forces() -> tuple[sp.Expr, sp.Expr]:
    """``(dU_I/de, dU_II/de)`` [N]: the upward push of the ground on the shell.

    Returns
    -------
    F_I : sympy.Expr
        Phase-I force magnitude [N].
    F_II : sympy.Expr
        Phase-II force magnitude [N].
    """
    e = symbols()[0]
    u1, u2 = energies()
    return sp.diff(u1, e), sp.diff(u2, e)


def force_coefficients() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """``(a, b, c)`` read off the derived forces.

    ``a`` [N/m^(1/2)] is the ``sqrt(e)`` coefficient of ``F_I``, ``b`` [N/m^2] its ``e^2``
    coefficient, ``c`` [N] the constant of ``F_II``; also checks that the ``sqrt(e)``
    coefficient of ``F_II`` is ``4 a`` (RuntimeError otherwise).

    Returns
    -------
    a : sympy.Expr
        ``sqrt(e)`` coefficient of ``F_I`` [N/m^(1/2)], factored.
    b : sympy.Expr
        ``e^2`` coefficient of ``F_I`` [N/m^2].
    c : sympy.Expr
        Constant of ``F_II`` [N].

    Examples
    --------
    >>> e, E, h, R, nu = symbols()
    >>> a, b, c = force_coefficients()
    >>> sp.simplify(b - sp.pi * E * h / (48 * R)), sp.simplify(c - sp.pi * E * h**3 / (144 * R))
    (0, 0)
    >>> sp.simplify(a - sp.pi * E * h**sp.Rational(5, 2) / (20 * x_factor() * R))
    0
    """
    e = symbols()[0]
    f1, f2 = forces()
    t = sp.Symbol("t", positive=True)  # t = sqrt(e)
    p1 = sp.Poly(sp.expand(f1.subs(e, t**2)), t)
    p2 = sp.Poly(sp.expand(f2.subs(e, t**2)), t)
    a, b, c = p1.coeff_monomial(t), p1.coeff_monomial(t**4), p2.coeff_monomial(1)
    if sp.simplify(p2.coeff_monomial(t) - 4 * a) != 0:  # pragma: no cover - derivation guard
        raise RuntimeError("F_II should have 4 a as its sqrt(e) coefficient")
    # factored form: (1 - nu^2)^5 expanded loses digits when lambdified near |nu| -> 1
    return sp.factor(sp.simplify(a)), sp.simplify(b), sp.simplify(c)


def critical_equation() -> tuple[sp.Expr, sp.Symbol]:
    """``(g(s), s)``: ``U_I = U_II`` for ``e = s h > 0`` as ``g(s) = 0``, free of E, h, R.

    ``U_I - U_II`` divided by ``-pi E h^3 e / (144 R)`` (that is by ``-c e``) gives
    ``g(s) = s^2 - (72/(5 X)) sqrt(s) - 1``; ``e_c = s h`` for its positive root.

    Returns
    -------
    g : sympy.Expr
        ``g(s)`` [-], in ``s`` and ``nu``.
    s : sympy.Symbol
        ``s = e/h`` [-], positive.

    Examples
    --------
    >>> g, s = critical_equation()
    >>> sp.simplify(g - (s**2 - 72 / (5 * x_factor()) * sp.sqrt(s) - 1))
    0
    """
    e, E, h, R, nu = symbols()
    s = sp.Symbol("s", positive=True)
    u1, u2 = energies()
    reduced = sp.simplify(((u1 - u2) / (sp.pi * E * h**3 * e / (144 * R))).subs(e, s * h))
    if reduced.free_symbols - {s, nu}:  # pragma: no cover - derivation guard
        raise RuntimeError(f"e_c/h should depend on nu only: {reduced}")
    t = sp.Symbol("t", positive=True)  # t = sqrt(s)
    poly = sp.Poly(sp.expand(reduced.subs(s, t**2)), t)
    coeffs = [sp.factor(sp.simplify(cf)) for cf in poly.all_coeffs()]
    return sum(cf * sp.sqrt(s) ** (len(coeffs) - 1 - i) for i, cf in enumerate(coeffs)), s


def crossover_ratio() -> sp.Expr:
    """``e_x / h`` with ``a sqrt(e_x) = b e_x^2``: ``(a/b)^(2/3) / h = (12/(5 X))^(2/3)``.

    Returns
    -------
    sympy.Expr
        ``e_x / h`` [-], in ``nu`` only.

    Examples
    --------
    >>> sp.simplify(crossover_ratio() - (sp.Rational(12, 5) / x_factor()) ** sp.Rational(2, 3))
    0
    """
    e, E, h, R, nu = symbols()
    a, b, _ = force_coefficients()
    # a sqrt(u h) = b (u h)^2  <=>  u^(3/2) = a / (b h^(3/2)) =: q > 0; u^(3/2) is monotone,
    # so u = q^(2/3) is the only positive root
    q = sp.simplify(a / (b * h ** sp.Rational(3, 2)))
    if q.has(h, E, R):  # pragma: no cover - derivation guard
        raise RuntimeError(f"e_x/h should depend on nu only: {q}")
    u = q ** sp.Rational(2, 3)
    if sp.simplify(a * sp.sqrt(u * h) - b * (u * h) ** 2) != 0:  # pragma: no cover
        raise RuntimeError("crossover does not satisfy a sqrt(e) = b e^2")
    return sp.factor(sp.simplify(u))
