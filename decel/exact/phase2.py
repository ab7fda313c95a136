"""Exact solution of phase II of the undamped contact oscillator (mpmath).

``Z`` [m] is the deflection of the shell (>= 0); in phase II the force magnitude of
:mod:`decel.contact` gives ``m Z'' = -(4 a sqrt(Z) + c)``, entered at ``Z = Zc`` [m] with
speed ``Vc`` [m/s] (a magnitude, its sign is ignored); ``a`` [N/m^(1/2)], ``c`` [N],
``m`` [kg].

Phase II (``s = sqrt(Z)``, energy ``E2 = m Vc^2/2 + (8/3) a Zc^(3/2) + c Zc``)::

    t = sqrt(2 m) int s ds / sqrt(P(s)),   P = E2 - c s^2 - (8a/3) s^3
      = (8a/3) (x1 - s)(s^2 + beta s + gamma),   beta = x1 + 3c/(8a),  gamma = x1 beta,

``x1 = sqrt(Z_max)`` the only positive root. The substitution ``x1 - s = A (1 - cn)/(1 + cn)``,
``A^2 = x1 (3 x1 + 3c/(4a))``, ``k^2 = (1 + (x1 + beta/2)/A)/2`` (Byrd & Friedman 239.00) and
``int du/(1 + cn u) = u - E(u) + sn u dn u/(1 + cn u)`` give the time from ``s`` to the turning
point, with ``phi = 2 atan(sqrt((x1 - s)/A))`` and ``q = s^2 + beta s + gamma``::

    tau(s) = sqrt(2m) sqrt(3/(8 a A)) [(x1 - A) F(phi|k^2) + 2 A E(phi|k^2)
                                       - 2 sqrt(A (x1 - s) q) / (A + x1 - s)].

It holds for a complex pair of roots (``k^2 < 1``) and for three real roots (``k^2 > 1``; then
``k^2 sin^2 phi < 1`` along the path). For the printed phase-II formula see
:func:`phase2_time_printed`.

Precision is set per call with ``mpmath.workdps``. Re-exported by :mod:`decel.exact`.
"""

from __future__ import annotations

import mpmath

from decel import _validate as v
from decel.exact.phase1 import DPS, NEWTON_MAX, _dps, _snap

__all__ = [
    "phase2_max_deflection",
    "phase2_time",
    "phase2_time_printed",
]


# ----------------------------------------------------------------------------- phase II
def _phase2_args(a, c, m, Zc, Vc):
    a = v.positive("a", a, "N/m^(1/2)")
    c = v.nonnegative("c", c, "N")
    m = v.positive("m", m, "kg")
    Zc = v.nonnegative("Zc", Zc, "m")
    Vc = abs(v.finite("Vc", Vc, "m/s"))
    if Vc == 0.0:
        raise ValueError("Vc [m/s] = 0.0: entry speed must be non-zero")
    return a, c, m, Zc, Vc


def _cubic_root(a, c, e2):
    """Positive root x1 [m^(1/2)] of (8a/3) x^3 + c x^2 = e2 (mp, Newton from above)."""
    f = lambda x: (8 * a / 3 * x + c) * x * x - e2  # noqa: E731
    x = min(mpmath.cbrt(3 * e2 / (8 * a)), mpmath.sqrt(e2 / c) if c > 0 else mpmath.inf)
    for _ in range(NEWTON_MAX):   # f convex and increasing for x > 0: monotone convergence
        step = f(x) / ((8 * a * x + 2 * c) * x)
        x -= step
        if abs(step) <= abs(x) * mpmath.eps * 4:
            break
    return x


def _phase2_rest(s, a, c, x1, m):
    """Time [s] from s = sqrt(Z) to the phase-II turning point x1 = sqrt(Z_max) (mp)."""
    beta = x1 + 3 * c / (8 * a)
    big_a = mpmath.sqrt(x1 * (3 * x1 + 3 * c / (4 * a)))
    k2 = (1 + (x1 + beta / 2) / big_a) / 2
    d = max(mpmath.mpf(0), x1 - s)
    phi = 2 * mpmath.atan(mpmath.sqrt(d / big_a))
    q = s * s + beta * s + x1 * beta
    bracket = ((x1 - big_a) * mpmath.ellipf(phi, k2) + 2 * big_a * mpmath.ellipe(phi, k2)
               - 2 * mpmath.sqrt(big_a * d * q) / (big_a + d))
    return mpmath.sqrt(2 * m) * mpmath.sqrt(3 / (8 * a * big_a)) * bracket


def _phase2_setup(a, c, m, Zc, Vc):
    a_, c_, m_, zc, vc = (mpmath.mpf(x) for x in (a, c, m, Zc, Vc))
    e2 = m_ * vc * vc / 2 + 8 * a_ / 3 * zc**1.5 + c_ * zc
    return a_, c_, m_, zc, _cubic_root(a_, c_, e2)


def phase2_max_deflection(*, a: float, c: float, m: float, Zc: float, Vc: float,
                          dps: int = DPS) -> float:
    """Turning point [m] of phase II entered at ``Zc`` [m] with speed ``Vc`` [m/s].

    Parameters
    ----------
    a : float
        Coefficient of the phase-I ``sqrt(Z)`` term [N/m^(1/2)], > 0 (phase II has
        ``4 a sqrt(Z)``).
    c : float
        Constant force of phase II [N], >= 0.
    m : float
        Mass [kg], > 0.
    Zc : float
        Entry deflection [m], >= 0.
    Vc : float
        Entry speed [m/s], finite and non-zero (sign ignored).
    dps : int, optional
        mpmath working precision [decimal digits], an integer >= 15.

    Returns
    -------
    float
        ``Z_max`` [m], the root of ``(8/3) a Z^(3/2) + c Z = E2`` (module docstring).

    Examples
    --------
    >>> round(phase2_max_deflection(a=41.55, c=0.0, m=4.0, Zc=0.0, Vc=1.0), 6)  # (3m/(16a))^(2/3)
    0.068811
    """
    a, c, m, Zc, Vc = _phase2_args(a, c, m, Zc, Vc)
    with mpmath.workdps(_dps(dps)):
        x1 = _phase2_setup(a, c, m, Zc, Vc)[-1]
        return float(x1 * x1)


def phase2_time(Z: float, *, a: float, c: float, m: float, Zc: float, Vc: float,
                dps: int = DPS) -> float:
    """Time [s] from entering phase II at ``Zc`` [m] with speed ``Vc`` to deflection ``Z`` (exact).

    ``t = tau(sqrt(Zc)) - tau(sqrt(Z))`` with the Legendre-form ``tau`` of the module docstring
    (``mpmath.ellipf``/``ellipe``). The printed formula's energy term lacks the factor ``a``;
    this one is derived afresh and checked against quadrature in the tests.

    Parameters
    ----------
    Z : float
        Deflection [m], ``Zc <= Z <= Z_max`` (:func:`phase2_max_deflection`).
    a : float
        Coefficient of the phase-I ``sqrt(Z)`` term [N/m^(1/2)], > 0 (phase II has
        ``4 a sqrt(Z)``).
    c : float
        Constant force of phase II [N], >= 0.
    m : float
        Mass [kg], > 0.
    Zc : float
        Entry deflection [m], >= 0.
    Vc : float
        Entry speed [m/s], finite and non-zero (sign ignored).
    dps : int, optional
        mpmath working precision [decimal digits], an integer >= 15.

    Returns
    -------
    float
        Time ``t`` [s] from ``Zc`` to ``Z``, >= 0.

    Examples
    --------
    >>> zm = phase2_max_deflection(a=41.55, c=0.0, m=4.0, Zc=0.0, Vc=1.0)
    >>> round(phase2_time(zm, a=41.55, c=0.0, m=4.0, Zc=0.0, Vc=1.0) / zm, 10)  # as phase I, b=0
    1.7247397062
    """
    a, c, m, Zc, Vc = _phase2_args(a, c, m, Zc, Vc)
    with mpmath.workdps(_dps(dps)):
        a_, c_, m_, zc, x1 = _phase2_setup(a, c, m, Zc, Vc)
        Z = v.finite("Z", Z, "m")
        zmax = float(x1 * x1)
        if not Zc <= Z <= zmax:
            raise ValueError(f"Z [m] = {Z!r}: must lie in [Zc, Z_max] = [{Zc!r}, {zmax!r}] m")
        s = mpmath.sqrt(_snap(Z, x1 * x1))
        return float(_phase2_rest(mpmath.sqrt(zc), a_, c_, x1, m_)
                     - _phase2_rest(s, a_, c_, x1, m_))


def phase2_time_printed(Z: float, *, a: float, c: float, m: float, Zc: float, Vc: float,
                        reading: str = "literal", dps: int = DPS) -> complex:
    """The paper's printed implicit phase-II solution, evaluated under a stated reading [s].

    Printed: ``Xi32 Z1 Z2 Z3 [Xi13 E(asin sqrt(Z3/Xi23) | Xi23/Xi13) - Xi1 F(...)]^2
    / (Xi13 Xi23 (C1 - 2 c Z - 4 Z^(3/2)/3)) = +-(t + C2)/(16 sqrt(m))``, ``Zi = sqrt(Z) - Xi_i``,
    ``Xi_i`` the roots of ``-3 C1 + 3 c Xi^2 + 8 a Xi^3 = 0``. It cannot be evaluated without
    choices: its left side has units s^2/kg, the right s/kg^(1/2); ``C1`` is tied to no initial
    condition, and its cubic (``C1 = c Xi^2 + (8a/3) Xi^3``, the energy) and its denominator
    (``C1 - 2 c Z - ...``, twice the energy) use different normalisations; the ``Z^(3/2)`` term
    lacks ``a``; ``F``, ``E`` are incomplete (not complete) integrals. Common choices: ``C1`` makes
    the cubic's positive root ``Xi1`` the turning point (``C1 = E2``); ``Xi2, Xi3`` are the other
    roots sorted by decreasing real part, then increasing imaginary part; ``C2`` makes
    ``t(Zc) = 0``; principal branches, complex arithmetic (for real data two roots are complex).

    ``reading="literal"``: ``16 sqrt(m) (L(Z) - L(Zc))`` with the printed ``L``. Not a time.
    ``reading="repaired"``: denominator ``2 E2 - 2 c Z - (16 a/3) Z^(3/2)`` (= m Z'^2) and
    ``4 sqrt(m) (sqrt(-L(Z)) - sqrt(-L(Zc)))``, i.e. ``-L = ((t + C2)/(4 sqrt m))^2``. Its real part
    is ``+-`` :func:`phase2_time` (the printed ``+-``), its imaginary part ~ 0.

    Parameters
    ----------
    Z : float
        Deflection [m], ``Zc <= Z <= Z_max`` (:func:`phase2_max_deflection`).
    a : float
        Coefficient of the phase-I ``sqrt(Z)`` term [N/m^(1/2)], > 0.
    c : float
        Constant force of phase II [N], >= 0.
    m : float
        Mass [kg], > 0.
    Zc : float
        Entry deflection [m], >= 0.
    Vc : float
        Entry speed [m/s], finite and non-zero (sign ignored).
    reading : {"literal", "repaired"}, optional
        Which reading of the printed formula to evaluate (above).
    dps : int, optional
        mpmath working precision [decimal digits], an integer >= 15.

    Returns
    -------
    complex
        ``"repaired"``: a time [s] whose real part is ``+-`` :func:`phase2_time`.
        ``"literal"``: the printed expression evaluated on SI values; not a time, its units
        are inconsistent (above).

    Examples
    --------
    >>> kw = dict(a=41.55, c=0.9432, m=4.0, Zc=0.0169, Vc=4.0)
    >>> t = phase2_time(0.1, **kw)
    >>> abs(abs(phase2_time_printed(0.1, reading="repaired", **kw).real) - t) < 1e-12
    True
    """
    reading = v.choice("reading", reading, ("literal", "repaired"))
    a, c, m, Zc, Vc = _phase2_args(a, c, m, Zc, Vc)
    with mpmath.workdps(_dps(dps)):
        a_, c_, m_, zc, x1 = _phase2_setup(a, c, m, Zc, Vc)
        Z = v.finite("Z", Z, "m")
        if not Zc <= Z <= float(x1 * x1):
            raise ValueError(f"Z [m] = {Z!r}: must lie in [Zc, Z_max] = [{Zc!r}, "
                             f"{float(x1 * x1)!r}] m")
        e2 = m_ * Vc * Vc / 2 + 8 * a_ / 3 * zc**1.5 + c_ * zc
        beta = x1 + 3 * c_ / (8 * a_)
        disc = mpmath.sqrt(beta * beta - 4 * x1 * beta)
        rest = sorted([(-beta + disc) / 2, (-beta - disc) / 2],
                      key=lambda r: (-mpmath.re(r), mpmath.im(r)))
        xi = [x1, *rest]
        if reading == "literal":
            den = lambda z: e2 - 2 * c_ * z - mpmath.mpf(4) / 3 * z**1.5  # noqa: E731
        else:
            den = lambda z: 2 * (e2 - c_ * z - 8 * a_ / 3 * z**1.5)  # noqa: E731

        def lhs(z):
            s = mpmath.sqrt(z)
            z1, z2, z3 = (s - x for x in xi)
            x13, x23 = xi[0] - xi[2], xi[1] - xi[2]
            phi, k2 = mpmath.asin(mpmath.sqrt(z3 / x23)), x23 / x13
            br = x13 * mpmath.ellipe(phi, k2) - xi[0] * mpmath.ellipf(phi, k2)
            return -x23 * z1 * z2 * z3 * br**2 / (x13 * x23 * den(z))

        z = _snap(Z, x1 * x1)
        if reading == "literal":
            out = 16 * mpmath.sqrt(m_) * (lhs(z) - lhs(zc))
        else:
            out = 4 * mpmath.sqrt(m_) * (mpmath.sqrt(-lhs(z)) - mpmath.sqrt(-lhs(zc)))
        return complex(out)
