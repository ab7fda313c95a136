"""The symmetric shell oscillator of Fig. "pingpongmodel": potential, period, trajectory.

``Z`` [m] is the deflection of the shell; the force magnitudes of :mod:`decel.contact`
(phase I below ``e_c``, phase II above; ``a`` [N/m^(1/2)], ``b`` [N/m^2], ``c`` [N],
``m`` [kg]) are extended oddly to ``Z < 0``. :func:`period` and :func:`oscillation` use
the exact phase-I and phase-II forms of :mod:`decel.exact.phase1` and
:mod:`decel.exact.phase2`; ``method="quad"`` uses :mod:`decel.exact.quadrature`.
Precision is set per call with ``mpmath.workdps``. Re-exported by :mod:`decel.exact`.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np

from decel import _validate as v
from decel.exact.phase1 import (
    DPS,
    NEWTON_MAX,
    SWITCH,
    _dps,
    _phase1_rest,
    _phase1_t,
    _phase1_tmax,
    _q_roots,
)
from decel.exact.phase2 import _phase2_rest
from decel.exact.quadrature import _time_quad_mp

__all__ = [
    "shell_potential",
    "shell_potential_mp",
    "period",
    "oscillation",
]


# ----------------------------------------------------------------------------- oscillator
def _shell_u(z, a, b, c, e_c):
    """U(|z|) = int_0^|z| F [J] (mp); continuous at e_c for any e_c."""
    z = abs(z)
    if z <= e_c:
        return 2 * a / 3 * z**1.5 + b / 3 * z**3
    u_c = 2 * a / 3 * e_c**1.5 + b / 3 * e_c**3
    return u_c + 8 * a / 3 * (z**1.5 - e_c**1.5) + c * (z - e_c)


def shell_potential_mp(*, a: float, b: float, c: float, e_c: float):
    """The shell potential ``U(|Z|)`` [J] as a function on mpmath numbers, for quadratures.

    The same potential as :func:`shell_potential` (phase I below ``e_c``, phase II above,
    continuous at ``e_c``), evaluated in mpmath's working precision so that it can serve as
    the ``potential`` of :func:`decel.exact.time_quad` and of ``mpmath.findroot``.

    Parameters
    ----------
    a : float
        Coefficient of the ``sqrt(e)`` term of the phase-I force [N/m^(1/2)], >= 0.
    b : float
        Coefficient of the ``e^2`` term of the phase-I force [N/m^2], >= 0.
    c : float
        Constant force of phase II [N], >= 0.
    e_c : float
        Critical deflection [m], > 0; ``math.inf`` for phase I only.

    Returns
    -------
    callable
        ``U(z)`` [J] of an mpmath number ``z`` [m] (any sign), returning an mpmath number.

    Examples
    --------
    >>> import math, mpmath
    >>> U = shell_potential_mp(a=1.0, b=0.0, c=0.0, e_c=math.inf)
    >>> float(U(mpmath.mpf("0.01")))     # 2/3 a e^(3/2)
    0.0006666666666666666
    """
    mp = tuple(mpmath.mpf(v.nonnegative(name, x, unit)) for name, x, unit in (
        ("a", a, "N/m^(1/2)"), ("b", b, "N/m^2"), ("c", c, "N")))
    ec = mpmath.mpf(v.positive("e_c", e_c, "m")) if math.isfinite(e_c) else mpmath.inf

    def potential(z):
        return _shell_u(z, mp[0], mp[1], mp[2], ec)

    return potential


def _osc_args(Z0, a, b, c, e_c, m):
    Z0 = v.finite("Z0", Z0, "m")
    if Z0 == 0.0:
        raise ValueError("Z0 [m] = 0.0: release point must be non-zero")
    a = v.nonnegative("a", a, "N/m^(1/2)")
    b = v.nonnegative("b", b, "N/m^2")
    c = v.nonnegative("c", c, "N")
    e_c = v.positive("e_c", e_c, "m")
    m = v.positive("m", m, "kg")
    if a == 0.0 and (b == 0.0 or abs(Z0) > e_c):
        raise ValueError(f"a [N/m^(1/2)] = {a!r}: must be > 0 unless b > 0 and |Z0| <= e_c")
    return Z0, a, b, c, e_c, m


def shell_potential(Z: float, *, a: float, b: float, c: float, e_c: float) -> float:
    """Potential ``U(|Z|) = int_0^|Z| F`` [J] of the symmetric shell oscillator (any sign of Z).

    Phase I below ``e_c`` [m], phase II above, continuous at ``e_c`` by construction; for the
    critical ``e_c`` of :func:`decel.contact.critical_deflection` it equals
    :func:`decel.contact.energy`. a [N/m^(1/2)], b [N/m^2], c [N] as in :mod:`decel.contact`.

    Parameters
    ----------
    Z : float
        Deflection [m], finite, either sign.
    a : float
        Coefficient of the phase-I ``sqrt(Z)`` force [N/m^(1/2)], >= 0.
    b : float
        Coefficient of the phase-I ``Z^2`` force [N/m^2], >= 0.
    c : float
        Constant force of phase II [N], >= 0.
    e_c : float
        Deflection of the phase I -> II switch [m], > 0.

    Returns
    -------
    float
        ``U(|Z|)`` [J], evaluated at the module's default precision ``DPS``.

    Examples
    --------
    >>> shell_potential(-0.01, a=1.0, b=0.0, c=0.0, e_c=1.0) == shell_potential(0.01, a=1.0,
    ...                 b=0.0, c=0.0, e_c=1.0)
    True
    """
    Z = v.finite("Z", Z, "m")
    a = v.nonnegative("a", a, "N/m^(1/2)")
    b = v.nonnegative("b", b, "N/m^2")
    c = v.nonnegative("c", c, "N")
    e_c = v.positive("e_c", e_c, "m")
    with mpmath.workdps(DPS):
        return float(_shell_u(*(mpmath.mpf(x) for x in (Z, a, b, c, e_c))))


class _QuarterMap:
    """Time tau(Z) [s] from the turning point A down to Z, on mp numbers (exact forms)."""

    def __init__(self, A, a, b, c, e_c, m):
        self.A, self.a, self.b, self.c, self.e_c, self.m = A, a, b, c, e_c, m
        self.uA = _shell_u(A, a, b, c, e_c)
        self.v0 = mpmath.sqrt(2 * self.uA / m)                     # speed at Z = 0 [m/s]
        if A <= e_c:   # Q's from the amplitude itself: Q1 A^(3/2) = 1 exactly
            self.q1, self.q2 = A ** (-mpmath.mpf(3) / 2), -b / (2 * a + b * A**1.5)
        else:
            self.q1, self.q2 = _q_roots(a, b, m, self.v0)
            self.tc = (_phase2_rest(mpmath.sqrt(e_c), a, c, mpmath.sqrt(A), m)
                       + _phase1_t(e_c, self.q1, self.q2, self.v0))
        self.quarter = self.tau(mpmath.mpf(0))

    def tau(self, z):
        if self.A > self.e_c:
            if z >= self.e_c:
                return _phase2_rest(mpmath.sqrt(z), self.a, self.c, mpmath.sqrt(self.A), self.m)
            return self.tc - _phase1_t(z, self.q1, self.q2, self.v0)
        if self.q1 * z**1.5 > SWITCH:
            return _phase1_rest(z, self.q1, self.q2, self.v0)
        return _phase1_tmax(self.q1, self.q2, self.v0) - _phase1_t(z, self.q1, self.q2, self.v0)

    def dtau_dw(self, w):
        """d tau / d w with Z = A (1 - w^2) [s]; finite at both ends."""
        z = self.A * (1 - w * w)
        du = self.uA - _shell_u(z, self.a, self.b, self.c, self.e_c)
        if du <= 0 or w < mpmath.mpf(10) ** (-6):   # turning-point limit sqrt(2 A m / F(A))
            f_a = (4 * self.a * mpmath.sqrt(self.A) + self.c if self.A > self.e_c
                   else self.a * mpmath.sqrt(self.A) + self.b * self.A**2)
            return mpmath.sqrt(2 * self.A * self.m / f_a)
        return 2 * self.A * w / mpmath.sqrt(2 * du / self.m)

    def invert(self, target):
        """Z with tau(Z) = target, 0 <= target <= quarter (safeguarded Newton in w)."""
        lo, hi = mpmath.mpf(0), mpmath.mpf(1)
        w = target / self.quarter
        tol = self.quarter * mpmath.eps * 2**8
        for _ in range(NEWTON_MAX):
            err = self.tau(self.A * (1 - w * w)) - target
            if abs(err) <= tol:
                break
            lo, hi = (w, hi) if err < 0 else (lo, w)
            w_new = w - err / self.dtau_dw(w)
            w = w_new if lo < w_new < hi else (lo + hi) / 2
        return self.A * (1 - w * w)


def period(Z0: float, *, a: float, b: float, c: float, e_c: float, m: float,
           method: str = "exact", dps: int = DPS) -> float:
    """Period [s] of the symmetric shell oscillator released from rest at ``Z0`` [m].

    ``m Z'' = -sign(Z) F(|Z|)``, F of :mod:`decel.contact` (phase I below ``e_c``, II above).
    The period is four quarter periods. ``method="exact"``: phase-I time to ``min(|Z0|, e_c)``
    (Appell/Gauss forms) plus, for ``|Z0| > e_c``, the phase-II elliptic time to ``|Z0|``.
    ``method="quad"``: :func:`time_quad` of ``int_0^|Z0| dZ/|Z'|``, split at ``e_c``.

    Parameters
    ----------
    Z0 : float
        Release deflection [m], finite and non-zero (sign irrelevant).
    a : float
        Coefficient of the phase-I ``sqrt(Z)`` force [N/m^(1/2)], >= 0; must be > 0 unless
        ``b > 0`` and ``|Z0| <= e_c``.
    b : float
        Coefficient of the phase-I ``Z^2`` force [N/m^2], >= 0.
    c : float
        Constant force of phase II [N], >= 0.
    e_c : float
        Critical deflection [m], > 0.
    m : float
        Mass [kg], > 0.
    method : {"exact", "quad"}, optional
        Exact phase-I/phase-II forms or :func:`time_quad` (above).
    dps : int, optional
        mpmath working precision [decimal digits], an integer >= 15.

    Returns
    -------
    float
        Period ``T`` [s].

    Examples
    --------
    >>> from math import gamma, pi, sqrt   # pure m x'' = -a sqrt|x| sign x: Beta-function form
    >>> T = period(0.01, a=40.0, b=0.0, c=0.0, e_c=1.0, m=4.0)
    >>> beta = gamma(2/3) * sqrt(pi) / gamma(7/6)             # B(2/3, 1/2)
    >>> Tc = 4 * sqrt(1.5 * 4.0 / (2 * 40.0)) * 0.01**0.25 * beta / 1.5
    >>> abs(T / Tc - 1) < 1e-13
    True
    """
    method = v.choice("method", method, ("exact", "quad"))
    Z0, a, b, c, e_c, m = _osc_args(Z0, a, b, c, e_c, m)
    with mpmath.workdps(_dps(dps)):
        A, a_, b_, c_, ec, m_ = (mpmath.mpf(x) for x in (abs(Z0), a, b, c, e_c, m))
        if method == "exact":
            return float(4 * _QuarterMap(A, a_, b_, c_, ec, m_).quarter)
        u = lambda z: _shell_u(z, a_, b_, c_, ec)  # noqa: E731
        v0 = mpmath.sqrt(2 * u(A) / m_)
        return float(4 * _time_quad_mp(A, u, m_, mpmath.mpf(0), v0, A, [ec]))


def oscillation(Z0: float, *, a: float, b: float, c: float, e_c: float, m: float, t,
                dps: int = 20) -> np.ndarray:
    """Trajectory ``Z(t)`` [m] of the symmetric shell oscillator released from rest at ``Z0``.

    Exact inversion of the quarter-period time map: for each time the quarter-period phase is
    found, and the deflection solving ``tau(Z) = phase`` (exact forms of :func:`period`) by a
    safeguarded Newton iteration in ``w = sqrt(1 - Z/|Z0|)`` (smooth at both ends), to about
    ``2^8 eps`` of the quarter period. Symmetry gives the other quarters:
    ``Z(T/2 - t) = -Z(t)``, ``Z(T - t) = Z(t)``.

    Parameters
    ----------
    Z0 : float
        Release deflection [m], finite and non-zero, either sign.
    a : float
        Coefficient of the phase-I ``sqrt(Z)`` force [N/m^(1/2)], >= 0; must be > 0 unless
        ``b > 0`` and ``|Z0| <= e_c`` (as :func:`period`).
    b : float
        Coefficient of the phase-I ``Z^2`` force [N/m^2], >= 0.
    c : float
        Constant force of phase II [N], >= 0.
    e_c : float
        Critical deflection [m], > 0.
    m : float
        Mass [kg], > 0.
    t : float or array_like
        Times [s] since the release, finite (any sign; reduced modulo the period).
    dps : int, optional
        mpmath working precision [decimal digits], an integer >= 15.

    Returns
    -------
    numpy.ndarray or numpy.float64
        ``Z(t)`` [m], of the shape of ``t`` (a scalar for scalar ``t``).

    Examples
    --------
    >>> T = period(0.008, a=41.55, b=123837.0, c=0.9432, e_c=0.0169, m=4.0)
    >>> z = oscillation(0.008, a=41.55, b=123837.0, c=0.9432, e_c=0.0169, m=4.0, t=[0, T/4, T/2])
    >>> [round(float(x) * 1e3, 9) + 0.0 for x in z]     # mm
    [8.0, 0.0, -8.0]
    """
    Z0, a, b, c, e_c, m = _osc_args(Z0, a, b, c, e_c, m)
    times = np.asarray(t, dtype=float)
    if not np.all(np.isfinite(times)):
        raise ValueError(f"t [s] = {t!r}: must be finite")
    out = np.empty(times.shape)
    with mpmath.workdps(_dps(dps)):
        qm = _QuarterMap(*(mpmath.mpf(x) for x in (abs(Z0), a, b, c, e_c, m)))
        qt = qm.quarter
        for i, ti in np.ndenumerate(times):
            theta = mpmath.mpf(ti) % (4 * qt)
            k = int(mpmath.floor(theta / qt))
            r = min(max(theta - k * qt, mpmath.mpf(0)), qt)
            z = qm.invert(r if k % 2 == 0 else qt - r)
            out[i] = float(z if k in (0, 3) else -z)
    return np.sign(Z0) * out
