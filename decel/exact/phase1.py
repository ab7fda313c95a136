"""Exact solution of phase I of the undamped contact oscillator (mpmath).

``Z`` [m] is the deflection of the shell (>= 0). With the force magnitudes of
:mod:`decel.contact`:

- phase I:  ``m Z'' = -(a sqrt(Z) + b Z^2)``, ``Z(0) = 0``, ``Z'(0) = V0``;
- phase II: ``m Z'' = -(4 a sqrt(Z) + c)``, entered at ``Z = Zc`` with speed ``Vc``.

``a`` [N/m^(1/2)], ``b`` [N/m^2], ``c`` [N], ``m`` [kg]. The paper writes the impact velocity as
``-V0``; here every speed is a magnitude (its sign is ignored) pointing into the shell.

Phase I (from energy conservation, ``u = Z^(3/2)``)::

    Z'^2 = V0^2 (1 - Q1 u)(1 - Q2 u),   Q1,2 = b / (-a +- sqrt(a^2 + 3 b m V0^2 / 2))
    t(Z) = (Z / V0) F1(2/3; 1/2, 1/2; 5/3; Q1 u, Q2 u),   Z_max = Q1^(-2/3).

The paper prints ``3 b m V0^2 / 3`` under the root (``/2`` follows) and ``-Q2 u`` as the second
argument (``+Q2 u`` follows); :func:`phase1_time_printed` evaluates the printed form. ``F1``
converges slowly near its singular point ``Q1 u = 1``, so for ``Q1 u > 1/2`` the time is
``t_max - t_rest`` with both parts exact: ``t_max = (Z_max/V0) Gamma(5/3) Gamma(1/2)/Gamma(7/6)
2F1(2/3, 1/2; 7/6; Y)``, ``Y = Q2/Q1``, and (substituting ``u = u_max (1 - r)``)
``t_rest = (4 Z_max/(3 V0)) (1 - Y)^(-1/2) sqrt(r0) F1(1/2; 1/3, 1/2; 3/2; r0, w r0)`` with
``r0 = 1 - Q1 u``, ``w = Y/(Y - 1)``; every series then converges at least like ``2^-n``.

Shared by :mod:`decel.exact.phase2` and :mod:`decel.exact.oscillator`: the working
precision ``DPS``, its check and the turning-point snap. Precision is set per call with
``mpmath.workdps``. Re-exported by :mod:`decel.exact`.
"""

from __future__ import annotations

import mpmath
import numpy as np

from decel import _validate as v

__all__ = [
    "phase1_max_deflection",
    "phase1_time",
    "phase1_time_printed",
]

DPS = 25  # default working precision of mpmath [decimal digits]
SWITCH = 0.5  # Q1 Z^(3/2) above which phase I uses the turning-point form [-]
NEWTON_MAX = 60  # iteration cap of the time-map inversion [-]
SNAP = 4  # float ulps within which a deflection is taken as the turning point [-]
_EPS64 = float(np.finfo(float).eps)  # double-precision epsilon [-]


def _dps(dps: int) -> int:
    if isinstance(dps, bool) or not isinstance(dps, int) or dps < 15:
        raise ValueError(f"dps [digits] = {dps!r}: must be an integer >= 15")
    return dps


# ----------------------------------------------------------------------------- phase I
def _q_roots(a, b, m, V0):
    """Correct ``Q1 > 0 >= Q2`` [m^(-3/2)] (mp numbers at the caller's precision)."""
    s = mpmath.sqrt(a * a + mpmath.mpf(3) / 2 * b * m * V0 * V0)
    return 2 * (a + s) / (3 * m * V0 * V0), -b / (a + s)


def _phase1_args(a, b, m, V0):
    a = v.nonnegative("a", a, "N/m^(1/2)")
    b = v.nonnegative("b", b, "N/m^2")
    if a == 0.0 and b == 0.0:
        raise ValueError("a [N/m^(1/2)] = 0.0 and b [N/m^2] = 0.0: the force must not vanish")
    m = v.positive("m", m, "kg")
    V0 = abs(v.finite("V0", V0, "m/s"))
    if V0 == 0.0:
        raise ValueError("V0 [m/s] = 0.0: impact speed must be non-zero")
    return a, b, m, V0


def _phase1_tmax(Q1, Q2, V0):
    """Time [s] from Z = 0 to the turning point (mp)."""
    zmax = Q1 ** (-mpmath.mpf(2) / 3)
    g = mpmath.gamma(mpmath.mpf(5) / 3) * mpmath.sqrt(mpmath.pi) / mpmath.gamma(mpmath.mpf(7) / 6)
    return zmax / V0 * g * mpmath.hyp2f1(mpmath.mpf(2) / 3, 0.5, mpmath.mpf(7) / 6, Q2 / Q1)


def _phase1_rest(Z, Q1, Q2, V0):
    """Time [s] from deflection Z to the turning point (mp), exact, no cancellation."""
    zmax = Q1 ** (-mpmath.mpf(2) / 3)
    r0 = max(mpmath.mpf(0), 1 - Q1 * Z**1.5)
    y = Q2 / Q1
    if Q2 == 0:
        f = mpmath.hyp2f1(0.5, mpmath.mpf(1) / 3, 1.5, r0)
    else:
        f = mpmath.appellf1(0.5, mpmath.mpf(1) / 3, 0.5, 1.5, r0, y / (y - 1) * r0)
    return 4 * zmax / (3 * V0) / mpmath.sqrt(1 - y) * mpmath.sqrt(r0) * f


def _phase1_t(Z, Q1, Q2, V0):
    """Time [s] from 0 to Z (mp), F1 directly below SWITCH, turning-point form above."""
    x = Q1 * Z**1.5
    if x > SWITCH:
        return _phase1_tmax(Q1, Q2, V0) - _phase1_rest(Z, Q1, Q2, V0)
    if Q2 == 0:
        return Z / V0 * mpmath.hyp2f1(0.5, mpmath.mpf(2) / 3, mpmath.mpf(5) / 3, x)
    third = mpmath.mpf(1) / 3
    return Z / V0 * mpmath.appellf1(2 * third, 0.5, 0.5, 5 * third, x, Q2 * Z**1.5)


def phase1_max_deflection(*, a: float, b: float, m: float, V0: float, dps: int = DPS) -> float:
    """Maximum deflection [m] of phase I, ``Z_max = Q1^(-2/3)`` (where ``Z' = 0``).

    Parameters
    ----------
    a : float
        Coefficient of ``sqrt(Z)`` in the phase-I force [N/m^(1/2)], >= 0.
    b : float
        Coefficient of ``Z^2`` in the phase-I force [N/m^2], >= 0 (not both ``a`` and ``b``
        zero).
    m : float
        Mass [kg], > 0.
    V0 : float
        Impact speed [m/s], finite and non-zero (sign ignored).
    dps : int, optional
        mpmath working precision [decimal digits], an integer >= 15.

    Returns
    -------
    float
        ``Z_max`` [m].

    Examples
    --------
    >>> round(phase1_max_deflection(a=41.55, b=0.0, m=4.0, V0=1.0), 6)   # (3 m V0^2/(4a))^(2/3)
    0.173394
    """
    a, b, m, V0 = _phase1_args(a, b, m, V0)
    with mpmath.workdps(_dps(dps)):
        q1, _ = _q_roots(mpmath.mpf(a), mpmath.mpf(b), mpmath.mpf(m), mpmath.mpf(V0))
        return float(q1 ** (-mpmath.mpf(2) / 3))


def _check_z(Z, zmax, what):
    Z = v.finite("Z", Z, "m")
    if not 0.0 <= Z <= zmax:
        raise ValueError(f"Z [m] = {Z!r}: must lie in [0, {zmax!r}] m ({what})")
    return Z


def _snap(Z, zmax):
    """mp ``Z``, taken as ``zmax`` within SNAP float ulps: t ~ sqrt(Z_max - Z) there."""
    z = mpmath.mpf(Z)
    return zmax if abs(z - zmax) <= SNAP * _EPS64 * zmax else min(z, zmax)


def phase1_time(Z: float, *, a: float, b: float, m: float, V0: float, dps: int = DPS) -> float:
    """Time [s] to reach deflection ``Z`` [m] in the first compression of phase I (exact).

    ``t = (Z/V0) F1(2/3; 1/2, 1/2; 5/3; Q1 Z^(3/2), Q2 Z^(3/2))`` (``mpmath.appellf1``; for
    ``b = 0`` it is ``2F1(1/2, 2/3; 5/3; Q1 Z^(3/2))``); near ``Z_max`` the exact turning-point
    form of the module docstring is used. ``Z`` within SNAP float ulps of ``Z_max`` is taken as
    ``Z_max`` (there ``t`` varies like ``sqrt(Z_max - Z)``, so an ulp of ``Z`` moves ``t`` ~1e-8).

    Parameters
    ----------
    Z : float
        Deflection [m], ``0 <= Z <= Z_max`` (:func:`phase1_max_deflection`).
    a : float
        Coefficient of ``sqrt(Z)`` in the phase-I force [N/m^(1/2)], >= 0.
    b : float
        Coefficient of ``Z^2`` in the phase-I force [N/m^2], >= 0 (not both ``a`` and ``b``
        zero).
    m : float
        Mass [kg], > 0.
    V0 : float
        Impact speed [m/s], finite and non-zero (sign ignored).
    dps : int, optional
        mpmath working precision [decimal digits], an integer >= 15.

    Returns
    -------
    float
        Time ``t`` [s] from ``Z = 0`` to ``Z``, in ``[0, t(Z_max)]``.

    Examples
    --------
    >>> zmax = phase1_max_deflection(a=41.55, b=0.0, m=4.0, V0=1.0)
    >>> round(phase1_time(zmax, a=41.55, b=0.0, m=4.0, V0=1.0) / zmax, 10)  # sqrt(pi)G(5/3)/G(7/6)
    1.7247397062
    """
    a, b, m, V0 = _phase1_args(a, b, m, V0)
    with mpmath.workdps(_dps(dps)):
        q1, q2 = _q_roots(mpmath.mpf(a), mpmath.mpf(b), mpmath.mpf(m), mpmath.mpf(V0))
        zmax = q1 ** (-mpmath.mpf(2) / 3)
        Z = _check_z(Z, float(zmax), "the maximum deflection Z_max of phase I")
        return float(_phase1_t(_snap(Z, zmax), q1, q2, mpmath.mpf(V0)))


def phase1_time_printed(Z: float, *, a: float, b: float, m: float, V0: float,
                        dps: int = DPS) -> float:
    """The paper's printed implicit phase-I solution, evaluated as printed: ``sqrt(t^2)`` [s].

    ``t^2 = 3 m Z^2 (1 - Q1 u)(1 - Q2 u) F1(2/3; 1/2, 1/2; 5/3; Q1 u, -Q2 u)^2
    / (3 V0^2 m - 4 a u - 2 b u^2)``, ``u = Z^(3/2)``, with the printed
    ``Q1,2 = b/(-a +- sqrt(a^2 + 3 b m V0^2/3))``. It agrees with :func:`phase1_time` only to
    first order in ``Z``. Real only for ``Z < Q1^(-2/3)`` (printed Q1, below the true ``Z_max``);
    ``b > 0`` is needed (the printed Q1 is 0/0 at ``b = 0``).

    Parameters
    ----------
    Z : float
        Deflection [m], ``0 <= Z < Q1^(-2/3)`` with the printed ``Q1`` (ValueError otherwise).
    a : float
        Coefficient of ``sqrt(Z)`` in the phase-I force [N/m^(1/2)], >= 0.
    b : float
        Coefficient of ``Z^2`` in the phase-I force [N/m^2], > 0.
    m : float
        Mass [kg], > 0.
    V0 : float
        Impact speed [m/s], finite and non-zero (sign ignored).
    dps : int, optional
        mpmath working precision [decimal digits], an integer >= 15.

    Returns
    -------
    float
        ``sqrt(t^2)`` [s] of the printed form.

    Examples
    --------
    >>> t_p = phase1_time_printed(1e-3, a=41.55, b=1.24e5, m=4.0, V0=1.0)
    >>> t = phase1_time(1e-3, a=41.55, b=1.24e5, m=4.0, V0=1.0)
    >>> round(t_p / t - 1, 4)   # the slip shows already at 1 mm
    0.002
    """
    a, b, m, V0 = _phase1_args(a, b, m, V0)
    if b == 0.0:
        raise ValueError("b [N/m^2] = 0.0: the printed Q1 = b/(-a + a) is 0/0; need b > 0")
    with mpmath.workdps(_dps(dps)):
        a_, b_, m_, v_ = (mpmath.mpf(x) for x in (a, b, m, V0))
        root = mpmath.sqrt(a_ * a_ + 3 * b_ * m_ * v_ * v_ / 3)   # as printed
        p1, p2 = b_ / (-a_ + root), b_ / (-a_ - root)
        zlim = float(p1 ** (-mpmath.mpf(2) / 3))
        Z = v.finite("Z", Z, "m")
        if not 0.0 <= Z < zlim:
            raise ValueError(f"Z [m] = {Z!r}: the printed formula is real only for "
                             f"0 <= Z < {zlim!r} m (printed Q1^(-2/3))")
        z = mpmath.mpf(Z)
        u = z**1.5
        third = mpmath.mpf(1) / 3
        f1 = mpmath.appellf1(2 * third, 0.5, 0.5, 5 * third, p1 * u, -p2 * u)
        num = 3 * m_ * z * z * (1 - p1 * u) * (1 - p2 * u) * f1**2
        den = 3 * v_ * v_ * m_ - 4 * a_ * u - 2 * b_ * u * u
        return float(mpmath.sqrt(num / den))
