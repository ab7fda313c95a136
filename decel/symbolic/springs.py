"""SymPy derivations for the four-spring payload suspension (paper, Sec. "Payload").

The force is ``f(z) = -4 k z (sqrt(z^2 + l1^2) - l0) / sqrt(z^2 + l1^2)`` [N]. This module
derives, without numbers:

- :func:`force_series`: its Taylor series (the printed series is right through ``z^5``; the
  next term is ``-(5/4) k l0 z^7 / l1^7``);
- :func:`quartic_coefficients`: the quartic in ``z_eq`` obtained by squaring
  ``f(z_eq) = +m g`` (the payload hangs at rest, ``m z'' = -m g + f(z) = 0``; the paper writes
  ``-m g``, a sign slip; its printed quartic is the ``+m g`` one);
- :func:`equilibrium_small_limits`: the leading small-load behaviour of ``z_eq``, by dominant
  balance on the series: ``-m g / (4 k (1 - l0/l1))`` with pretension and
  ``-(m g l0^2 / (2 k))^(1/3)`` for ``l1 = l0``.

Every function builds its own symbols (no work at import time); :func:`symbols` returns them.
"""

from __future__ import annotations

import sympy as sp

__all__ = [
    "symbols",
    "force_expr",
    "potential_expr",
    "force_series",
    "force_series_printed",
    "quartic_coefficients",
    "equilibrium_small_limits",
]


def symbols() -> tuple[sp.Symbol, ...]:
    """The symbols ``(z, k, m, l0, l1, g)``: ``z`` real, the others positive.

    Returns
    -------
    z : sympy.Symbol
        Payload position relative to the container [m], real.
    k : sympy.Symbol
        Stiffness of each of the four springs [N/m], positive.
    m : sympy.Symbol
        Payload mass [kg], positive.
    l0 : sympy.Symbol
        Rest length of each spring [m], positive.
    l1 : sympy.Symbol
        Length of each spring at ``z = 0`` [m], positive.
    g : sympy.Symbol
        Gravitational acceleration [m/s^2], positive.
    """
    z = sp.Symbol("z", real=True)
    k, m, l0, l1, g = sp.symbols("k m l0 l1 g", positive=True)
    return z, k, m, l0, l1, g


def force_expr() -> sp.Expr:
    """``f(z)`` [N] as a SymPy expression of ``z, k, l0, l1``.

    Returns
    -------
    sympy.Expr
        ``f(z)`` [N] (up positive) in the symbols of :func:`symbols`.

    Examples
    --------
    >>> z, k, m, l0, l1, g = symbols()
    >>> sp.simplify(force_expr().subs(z, 0))
    0
    """
    z, k, _, l0, l1, _ = symbols()
    s = sp.sqrt(z**2 + l1**2)
    return -4 * k * z * (s - l0) / s


def potential_expr() -> sp.Expr:
    """``V(z) = 2 k (sqrt(z^2 + l1^2) - l0)^2 - 2 k (l1 - l0)^2`` [J], ``f = -V'``.

    Returns
    -------
    sympy.Expr
        ``V(z)`` [J] in the symbols of :func:`symbols`.

    Examples
    --------
    >>> z = symbols()[0]
    >>> sp.simplify(force_expr() + sp.diff(potential_expr(), z))
    0
    """
    z, k, _, l0, l1, _ = symbols()
    s = sp.sqrt(z**2 + l1**2)
    return 2 * k * (s - l0) ** 2 - 2 * k * (l1 - l0) ** 2


def force_series(order: int = 7) -> sp.Expr:
    """Taylor polynomial of ``f(z)`` about ``z = 0`` through ``z**order`` (no O-term).

    Parameters
    ----------
    order : int, optional
        Highest power of ``z`` kept [-], an integer >= 1 (ValueError otherwise).

    Returns
    -------
    sympy.Expr
        The Taylor polynomial [N] in ``z``, ``k``, ``l0``, ``l1``; only odd powers of ``z``.

    Examples
    --------
    >>> z, k, m, l0, l1, g = symbols()
    >>> sp.expand(force_series(3) - (-4*k*(1 - l0/l1)*z - 2*k*l0*z**3/l1**3))
    0
    """
    if isinstance(order, bool) or not isinstance(order, int) or order < 1:
        raise ValueError(f"order [-] = {order!r}: must be an integer >= 1")
    z = symbols()[0]
    return sp.series(force_expr(), z, 0, order + 1).removeO()


def force_series_printed() -> sp.Expr:
    """The series exactly as printed (Eq. "seriesForceSprings"), without its O-term.

    ``-4 k (1 - l0/l1) z - 2 k l0 z^3 / l1^3 + 3 k l0 z^5 / (2 l1^5)``.

    Returns
    -------
    sympy.Expr
        The printed series [N] in ``z``, ``k``, ``l0``, ``l1``.

    Examples
    --------
    >>> sp.expand(force_series(5) - force_series_printed())   # right through z^5
    0
    """
    z, k, _, l0, l1, _ = symbols()
    return (
        -4 * k * (1 - l0 / l1) * z
        - 2 * k * l0 / l1**3 * z**3
        + 3 * k * l0 / (2 * l1**5) * z**5
    )


def quartic_coefficients() -> list[sp.Expr]:
    """Coefficients (highest power first) of the monic quartic satisfied by ``z_eq``.

    ``f(z) = m g`` with ``s = sqrt(z^2 + l1^2)`` is ``s (4 k z + m g) = 4 k l0 z``; squaring
    gives ``(z^2 + l1^2)(4 k z + m g)^2 - 16 k^2 l0^2 z^2 = 0``, divided here by ``16 k^2``.
    Squaring also admits the roots of ``s (4 k z + m g) = -4 k l0 z`` (the spring length
    ``-s``), which lie in ``-m g/(4 k) < z < 0``; the physical root has ``z < -m g/(4 k)``.

    Returns
    -------
    list of sympy.Expr
        The 5 coefficients, highest power of ``z`` first; that of ``z^j`` is in [m^(4-j)]
        (the leading one is 1).

    Examples
    --------
    >>> z, k, m, l0, l1, g = symbols()
    >>> quartic_coefficients()[1]
    g*m/(2*k)
    """
    z, k, m, l0, l1, g = symbols()
    squared = (z**2 + l1**2) * (4 * k * z + m * g) ** 2 - 16 * k**2 * l0**2 * z**2
    poly = sp.Poly(sp.expand(squared / (16 * k**2)), z)
    return [sp.simplify(cf) for cf in poly.all_coeffs()]


def equilibrium_small_limits() -> tuple[sp.Expr, sp.Expr]:
    """Leading small-load terms of ``z_eq``: ``(with pretension, for l1 = l0)``.

    Dominant balance: the lowest non-vanishing term ``c_n z^n`` of the series equals ``m g``
    and ``z < 0``. With pretension ``n = 1``; for ``l1 = l0`` the linear term vanishes and
    ``n = 3``.

    Returns
    -------
    linear : sympy.Expr
        ``-m g / (4 k (1 - l0/l1))`` [m], the limit with pretension.
    cubic : sympy.Expr
        ``-(m g l0^2 / (2 k))^(1/3)`` [m], the limit for ``l1 = l0``.

    Examples
    --------
    >>> z, k, m, l0, l1, g = symbols()
    >>> lin, cub = equilibrium_small_limits()
    >>> sp.simplify(lin + m*g/(4*k*(1 - l0/l1)))
    0
    >>> sp.simplify(cub + sp.cbrt(m*g*l0**2/(2*k)))
    0
    """
    z, k, m, l0, l1, g = symbols()
    u = sp.Symbol("u", positive=True)  # u = -z > 0 below the centre
    series = force_series(3)
    c1 = series.coeff(z, 1)
    linear = sp.solve(sp.Eq(c1 * (-u), m * g), u)
    series_eq = series.subs(l1, l0)
    c3 = sp.simplify(series_eq.coeff(z, 3))
    if sp.simplify(series_eq.coeff(z, 1)) != 0:  # pragma: no cover - derivation guard
        raise RuntimeError("linear term should vanish for l1 = l0")
    cubic = sp.solve(sp.Eq(c3 * (-u) ** 3, m * g), u)
    return sp.simplify(-linear[0]), sp.simplify(-cubic[0])
