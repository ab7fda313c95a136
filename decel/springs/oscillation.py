"""Free oscillation of the payload suspension: amplitude, period, time integral, frequency.

The relative motion ``m z'' = f(z)`` [N] of the payload (mass ``m`` [kg]) about ``z = 0``
[m] without gravity, as in the paper's time integral, with the spring force ``f`` and
potential ``V`` [J] of :mod:`decel.springs.static` (four springs of stiffness ``k``
[N/m], rest length ``l0`` [m], length ``l1`` [m] at ``z = 0``). ``k1 = 4 k (1 - l0/l1)``
and ``k3 = 2 k l0 / l1^3`` are the linear and cubic stiffnesses of the series
``f = -k1 z - k3 z^3 + ...``. Re-exported by :mod:`decel.springs`.
"""

from __future__ import annotations

import math

from scipy.integrate import quad

from decel import _validate as v
from decel.springs.static import _check_geometry, _require_tension

__all__ = [
    "amplitude_from_speed",
    "period",
    "period_from_speed",
    "time_integral",
    "time_integral_printed",
    "harmonic_balance_frequency",
    "frequency_printed",
]

_QUAD_EPSREL = 1e-11  # relative tolerance of the period quadratures [-]
_NO_OSCILLATION = "no oscillation about z = 0"


def amplitude_from_speed(V0: float, *, k: float, m: float, l0: float, l1: float) -> float:
    """Amplitude [m] of ``m z'' = f(z)`` from ``z(0) = 0``, ``z'(0) = V0`` [m/s] (energy).

    ``V(A) = m V0^2/2`` gives ``sqrt(A^2 + l1^2) = l0 + sqrt((l1 - l0)^2 + m V0^2/(4k))``.

    Parameters
    ----------
    V0 : float
        Initial relative speed of the payload [m/s], finite and non-zero (only ``V0^2``
        enters).
    k : float
        Stiffness of each of the four springs [N/m], > 0.
    m : float
        Payload mass [kg], > 0.
    l0 : float
        Rest length of each spring [m], > 0.
    l1 : float
        Length of each spring at ``z = 0`` [m], > 0.

    Returns
    -------
    float
        Amplitude ``A`` [m], > 0.

    Examples
    --------
    >>> round(amplitude_from_speed(1.0, k=1200.0, m=0.5, l0=0.09, l1=0.09), 6)   # m
    0.04406
    """
    k, l0, l1 = _check_geometry(k, l0, l1)
    m = v.positive("m", m, "kg")
    V0 = v.finite("V0", V0, "m/s")
    if V0 == 0.0:
        raise ValueError("V0 [m/s] = 0.0: must be non-zero")
    d = math.sqrt((l1 - l0) ** 2 + m * V0 * V0 / (4.0 * k))
    # A^2 = (l0 + d)^2 - l1^2, written without cancellation
    return math.sqrt((l0 + d - l1) * (l0 + d + l1))


def _s_minus_l0(z: float, l0: float, l1: float) -> float:
    """``sqrt(z^2 + l1^2) - l0`` [m] without cancellation."""
    return (z * z + (l1 - l0) * (l1 + l0)) / (math.sqrt(z * z + l1 * l1) + l0)


def _quarter_integral(theta_end: float, A: float, k: float, m: float, l0: float,
                      l1: float) -> float:
    """``sqrt(m/2) int_0^z dz / sqrt(V(A) - V(z))`` [s], ``z = A sin(theta)``, smooth form.

    ``V(A) - V(z) = 2k A^2 cos^2(theta) (dA + dz) / (sA + sz)`` with ``d = s - l0``, so the
    endpoint singularity cancels against ``dz = A cos(theta) dtheta``.
    """
    sa, da = math.sqrt(A * A + l1 * l1), _s_minus_l0(A, l0, l1)

    def integrand(th):
        zs = A * math.sin(th)
        return math.sqrt((sa + math.sqrt(zs * zs + l1 * l1)) / (da + _s_minus_l0(zs, l0, l1)))

    val, _ = quad(integrand, 0.0, theta_end, epsabs=0.0, epsrel=_QUAD_EPSREL, limit=200)
    return math.sqrt(m / (4.0 * k)) * val


def period(amplitude: float, *, k: float, m: float, l0: float, l1: float) -> float:
    """Exact period [s] of ``m z'' = f(z)`` released from rest at ``z = amplitude`` [m].

    No gravity: the relative oscillation of the suspension about ``z = 0``. Quadrature of
    ``T = 4 sqrt(m/2) int_0^A dz / sqrt(V(A) - V(z))`` after ``z = A sin(theta)``. Tends to
    ``2 pi sqrt(m/k1)`` as ``A -> 0`` with pretension; for ``l1 = l0`` to the pure-cubic
    ``4 K(1/2) sqrt(m/k3) / A``.

    Parameters
    ----------
    amplitude : float
        Release position ``A`` [m], > 0.
    k : float
        Stiffness of each of the four springs [N/m], > 0.
    m : float
        Payload mass [kg], > 0.
    l0 : float
        Rest length of each spring [m], > 0.
    l1 : float
        Length of each spring at ``z = 0`` [m], >= l0 (ValueError otherwise).

    Returns
    -------
    float
        Period ``T`` [s].

    Examples
    --------
    >>> round(period(0.02, k=1200.0, m=0.5, l0=0.09, l1=0.09), 4)   # s
    0.4887
    """
    k, l0, l1 = _check_geometry(k, l0, l1)
    m = v.positive("m", m, "kg")
    A = v.positive("amplitude", amplitude, "m")
    _require_tension(l0, l1, _NO_OSCILLATION)
    return 4.0 * _quarter_integral(math.pi / 2, A, k, m, l0, l1)


def period_from_speed(V0: float, *, k: float, m: float, l0: float, l1: float) -> float:
    """Exact period [s] of ``m z'' = f(z)`` with ``z(0) = 0``, ``z'(0) = V0`` [m/s].

    Parameters
    ----------
    V0 : float
        Initial relative speed of the payload [m/s], finite and non-zero (only ``V0^2``
        enters).
    k : float
        Stiffness of each of the four springs [N/m], > 0.
    m : float
        Payload mass [kg], > 0.
    l0 : float
        Rest length of each spring [m], > 0.
    l1 : float
        Length of each spring at ``z = 0`` [m], >= l0 (ValueError otherwise).

    Returns
    -------
    float
        Period ``T`` [s]: :func:`period` at the amplitude of :func:`amplitude_from_speed`.

    Examples
    --------
    >>> round(period_from_speed(1.0, k=1200.0, m=0.5, l0=0.09, l1=0.09), 6)   # s
    0.233361
    """
    _require_tension(v.positive("l0", l0, "m"), v.positive("l1", l1, "m"), _NO_OSCILLATION)
    A = amplitude_from_speed(V0, k=k, m=m, l0=l0, l1=l1)
    return period(A, k=k, m=m, l0=l0, l1=l1)


def time_integral(z: float, *, V0: float, k: float, m: float, l0: float, l1: float) -> float:
    """Time [s] to go from 0 to ``z`` [m] with ``z'(0) = V0`` [m/s] (first passage, |z| <= A).

    The correct form of the printed integral: ``sqrt(m/2) int_0^z ds / sqrt(K0 - V(s))`` with
    the initial kinetic energy ``K0 = m V0^2/2``.

    Parameters
    ----------
    z : float
        Payload position relative to the container [m], ``|z| <= A`` with ``A`` the amplitude
        of :func:`amplitude_from_speed` (ValueError otherwise).
    V0 : float
        Initial relative speed [m/s], finite and non-zero (only ``V0^2`` enters).
    k : float
        Stiffness of each of the four springs [N/m], > 0.
    m : float
        Payload mass [kg], > 0.
    l0 : float
        Rest length of each spring [m], > 0.
    l1 : float
        Length of each spring at ``z = 0`` [m], >= l0 (ValueError otherwise).

    Returns
    -------
    float
        Time [s], >= 0. It is computed from ``|z|`` alone (the signs of ``z`` and ``V0`` are
        not used; ``V`` is even): the time to reach ``|z|`` moving away from 0.

    Examples
    --------
    >>> kw = dict(k=1200.0, m=0.5, l0=0.09, l1=0.09)
    >>> A = amplitude_from_speed(1.0, **kw)
    >>> round(4 * time_integral(A, V0=1.0, **kw) / period_from_speed(1.0, **kw), 9)
    1.0
    """
    z = v.finite("z", z, "m")
    _require_tension(v.positive("l0", l0, "m"), v.positive("l1", l1, "m"), _NO_OSCILLATION)
    A = amplitude_from_speed(V0, k=k, m=m, l0=l0, l1=l1)
    if abs(z) > A:
        raise ValueError(f"z [m] = {z!r}: beyond the amplitude {A!r} m reached with V0")
    return _quarter_integral(math.asin(abs(z) / A), A, k, m, l0, l1)


def time_integral_printed(z: float, *, k: float, m: float, l0: float, l1: float) -> float:
    """The printed time integral (Eq. "force4springs1", ``C1 = 0``, + sign) [s], as printed.

    ``sqrt(m/2) int_0^z ds / sqrt(-2k l1^2 - 2k s^2 + 4k l0 sqrt(s^2 + l1^2))``. The radicand
    is ``K0* - V(s)`` with the fixed ``K0* = 2 k l1 (2 l0 - l1)`` in place of the initial
    kinetic energy: real only for ``l1 < 2 l0`` and ``|z| < sqrt(4 l0^2 - l1^2)``, and
    independent of ``V0``. Equal to :func:`time_integral` for ``V0 = sqrt(2 K0*/m)``.

    Parameters
    ----------
    z : float
        Upper limit of the integral [m], finite, ``|z| < sqrt(4 l0^2 - l1^2)`` (ValueError
        otherwise).
    k : float
        Stiffness of each of the four springs [N/m], > 0.
    m : float
        Payload mass [kg], > 0.
    l0 : float
        Rest length of each spring [m], > 0.
    l1 : float
        Length of each spring at ``z = 0`` [m], > 0 and ``< 2 l0`` (ValueError otherwise).

    Returns
    -------
    float
        The printed integral [s], with the sign of ``z``.

    Examples
    --------
    >>> import math
    >>> K0 = 2 * 1200.0 * 0.09 * (2 * 0.09 - 0.09)   # K0* = 2 k l1 (2 l0 - l1) [J]
    >>> tp = time_integral_printed(0.05, k=1200.0, m=0.5, l0=0.09, l1=0.09)
    >>> t = time_integral(0.05, V0=math.sqrt(2 * K0 / 0.5), k=1200.0, m=0.5, l0=0.09, l1=0.09)
    >>> round(tp * 1e3, 6), round(t * 1e3, 6)   # ms
    (5.682428, 5.682428)
    """
    k, l0, l1 = _check_geometry(k, l0, l1)
    m = v.positive("m", m, "kg")
    z = v.finite("z", z, "m")
    if l1 >= 2.0 * l0:
        raise ValueError(f"l1 [m] = {l1!r} >= 2 l0: the printed radicand is negative")
    A = math.sqrt((2.0 * l0 - l1) * (2.0 * l0 + l1))
    if abs(z) >= A:
        raise ValueError(f"z [m] = {z!r}: printed radicand not positive for |z| >= {A!r} m")
    return math.copysign(_quarter_integral(math.asin(abs(z) / A), A, k, m, l0, l1), z)


def harmonic_balance_frequency(amplitude: float, *, k: float, m: float, l0: float,
                               l1: float) -> float:
    """Duffing (harmonic-balance) frequency [Hz]: ``sqrt((k1 + 3/4 k3 A^2)/m) / (2 pi)``.

    One-harmonic balance on the cubic truncation ``-k1 z - k3 z^3`` of ``f``, amplitude
    ``A`` [m]. Exact as ``A -> 0`` with pretension; for ``l1 = l0`` it is ``sqrt(3) K(1/2)/pi
    - 1 = 2.2 %`` high at small ``A``, and the neglected softening ``z^5`` term raises the
    error with ``A`` (within 5 % of :func:`period` up to ``A ~ 0.25 l1``).

    Parameters
    ----------
    amplitude : float
        Amplitude ``A`` [m], > 0.
    k : float
        Stiffness of each of the four springs [N/m], > 0.
    m : float
        Payload mass [kg], > 0.
    l0 : float
        Rest length of each spring [m], > 0.
    l1 : float
        Length of each spring at ``z = 0`` [m], >= l0 (ValueError otherwise).

    Returns
    -------
    float
        Frequency [Hz].

    Examples
    --------
    >>> round(harmonic_balance_frequency(0.02, k=1200.0, m=0.5, l0=0.09, l1=0.09), 4)
    2.1221
    """
    k, l0, l1 = _check_geometry(k, l0, l1)
    m = v.positive("m", m, "kg")
    A = v.positive("amplitude", amplitude, "m")
    _require_tension(l0, l1, _NO_OSCILLATION)
    k1 = 4.0 * k * (1.0 - l0 / l1)
    k3 = 2.0 * k * l0 / l1**3
    return math.sqrt((k1 + 0.75 * k3 * A * A) / m) / (2.0 * math.pi)


def frequency_printed(amplitude: float, *, k: float, l0: float, l1: float) -> float:
    """The printed cubic-approximation "frequency" (Eq. "frequency4springscubicapprox").

    ``2 sqrt(2 k l1 (2 l0 - l1)^(3/2)) / (A [2 (4 l0 - l1) + (l1 - l0) A^2 / (3 l1^2)])``,
    exactly as printed. It contains no mass, so it is not a frequency: its unit is
    N^(1/2) m^(-5/4) = kg^(1/2) m^(-3/4) s^(-1), not Hz. Real only for ``l1 <= 2 l0``
    (ValueError otherwise).

    Parameters
    ----------
    amplitude : float
        Amplitude ``A`` [m], > 0.
    k : float
        Stiffness of each of the four springs [N/m], > 0.
    l0 : float
        Rest length of each spring [m], > 0.
    l1 : float
        Length of each spring at ``z = 0`` [m], > 0 and ``<= 2 l0``.

    Returns
    -------
    float
        The printed expression [kg^(1/2) m^(-3/4) s^(-1)] (not a frequency).

    Examples
    --------
    >>> round(frequency_printed(0.02, k=1200.0, l0=0.09, l1=0.09), 1)   # "Hz"; HB gives 2.12
    447.2
    """
    k, l0, l1 = _check_geometry(k, l0, l1)
    A = v.positive("amplitude", amplitude, "m")
    if l1 > 2.0 * l0:
        raise ValueError(f"l1 [m] = {l1!r} > 2 l0: (2 l0 - l1)^(3/2) is not real")
    den = A * (2.0 * (4.0 * l0 - l1) + (l1 - l0) * A * A / (3.0 * l1 * l1))
    return 2.0 * math.sqrt(2.0 * k * l1 * (2.0 * l0 - l1) ** 1.5) / den
