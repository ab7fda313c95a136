"""The payload suspension at rest: spring force, potential, equilibrium, stiffness.

The springs hold the payload at the centre of the container; ``l1`` [m] is each spring's
length when a massless payload sits in the equatorial plane (``l1 > l0``: pretension). For a
vertical displacement ``z`` [m] of the payload relative to the container the total force is

``f(z) = -4 k z (sqrt(z^2 + l1^2) - l0) / sqrt(z^2 + l1^2)``   [N]

with potential ``V(z) = 2 k (sqrt(z^2 + l1^2) - l0)^2 - 2 k (l1 - l0)^2`` [J] (``f = -V'``,
``V(0) = 0``).

Static equilibrium (:func:`equilibrium`): the payload at rest in a resting container obeys
``m z'' = -m g + f(z) = 0``, so ``f(z_eq) = +m g`` (the paper writes ``-m g``, a sign slip;
its printed quartic is the ``+m g`` one). ``k1 = 4 k (1 - l0/l1)`` and
``k3 = 2 k l0 / l1^3`` are the linear and cubic stiffnesses of the series
``f = -k1 z - k3 z^3 + ...`` (derived in :mod:`decel.symbolic.springs`). The free
oscillation is in :mod:`decel.springs.oscillation`; both are re-exported by
:mod:`decel.springs`.
"""

from __future__ import annotations

import cmath
import math
from math import comb

import numpy as np

from decel import _validate as v
from decel.constants import G

__all__ = [
    "force",
    "force_derivative",
    "potential",
    "force_series_coefficients",
    "quartic_coefficients",
    "equilibrium",
    "linear_stiffness",
    "equilibrium_printed",
    "equilibrium_small_limits",
]

_ROOT_IMAG_TOL = 1e-6  # |Im x| accepted for a real root of the scaled quartic [-]
_ROOT_RESIDUAL_TOL = 1e-9  # accepted |f(z_eq) - m g| / (m g) after polishing [-]
_NEWTON_STEPS = 8  # Newton polishing steps on f(z) = m g [-]


def _check_geometry(k: float, l0: float, l1: float) -> tuple[float, float, float]:
    k = v.positive("k", k, "N/m")
    l0 = v.positive("l0", l0, "m")
    l1 = v.positive("l1", l1, "m")
    return k, l0, l1


def _z(z):
    arr = np.asarray(z, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"z [m] = {z!r}: must be finite")
    return arr


def force(z, *, k: float, l0: float, l1: float):
    """Total vertical spring force ``f(z)`` [N] on the payload at relative position ``z`` [m].

    Parameters
    ----------
    z : float or array_like
        Payload position relative to the container [m], finite (up positive).
    k : float
        Stiffness of each of the four springs [N/m], > 0.
    l0 : float
        Rest length of each spring [m], > 0.
    l1 : float
        Length of each spring at ``z = 0`` [m], > 0.

    Returns
    -------
    numpy.float64 or numpy.ndarray
        ``f(z)`` [N] (up positive), a scalar for scalar ``z``, else an array of the shape
        of ``z``.

    Examples
    --------
    >>> round(float(force(0.01, k=740.0, l0=0.09, l1=0.09)), 6)
    -0.181041
    """
    k, l0, l1 = _check_geometry(k, l0, l1)
    z = _z(z)
    s = np.sqrt(z * z + l1 * l1)
    s_minus_l0 = (z * z + (l1 - l0) * (l1 + l0)) / (s + l0)  # no cancellation near s = l0
    return (-4.0 * k * z * s_minus_l0 / s)[()]


def force_derivative(z, *, k: float, l0: float, l1: float):
    """``f'(z)`` [N/m]; ``-f'(z_eq)`` is the linear stiffness of the suspension.

    ``f'(z) = -4 k (1 - l0 l1^2 / s^3)`` with ``s = sqrt(z^2 + l1^2)``.

    Parameters
    ----------
    z : float or array_like
        Payload position relative to the container [m], finite.
    k : float
        Stiffness of each of the four springs [N/m], > 0.
    l0 : float
        Rest length of each spring [m], > 0.
    l1 : float
        Length of each spring at ``z = 0`` [m], > 0.

    Returns
    -------
    numpy.float64 or numpy.ndarray
        ``df/dz`` [N/m], a scalar for scalar ``z``, else an array of the shape of ``z``.

    Examples
    --------
    >>> round(float(force_derivative(0.0, k=1200.0, l0=0.09, l1=0.1)), 6)   # -4 k (1 - l0/l1)
    -480.0
    """
    k, l0, l1 = _check_geometry(k, l0, l1)
    z = _z(z)
    s = np.sqrt(z * z + l1 * l1)
    s_minus_l1 = z * z / (s + l1)
    # 1 - l0 l1^2 / s^3 = ((s - l1)(s^2 + s l1 + l1^2) + l1^2 (l1 - l0)) / s^3, cancellation-free
    num = s_minus_l1 * (s * s + s * l1 + l1 * l1) + l1 * l1 * (l1 - l0)
    return (-4.0 * k * num / s**3)[()]


def potential(z, *, k: float, l0: float, l1: float):
    """Spring potential ``V(z)`` [J], zero at ``z = 0``, with ``f = -dV/dz``.

    Parameters
    ----------
    z : float or array_like
        Payload position relative to the container [m], finite.
    k : float
        Stiffness of each of the four springs [N/m], > 0.
    l0 : float
        Rest length of each spring [m], > 0.
    l1 : float
        Length of each spring at ``z = 0`` [m], > 0.

    Returns
    -------
    numpy.float64 or numpy.ndarray
        ``V(z) = 2 k (sqrt(z^2 + l1^2) - l0)^2 - 2 k (l1 - l0)^2`` [J], a scalar for scalar
        ``z``, else an array of the shape of ``z``.

    Examples
    --------
    >>> round(float(potential(0.01, k=740.0, l0=0.09, l1=0.09)) * 1e3, 6)   # mJ
    0.453992
    """
    k, l0, l1 = _check_geometry(k, l0, l1)
    z = _z(z)
    s = np.sqrt(z * z + l1 * l1)
    # (s - l0)^2 - (l1 - l0)^2 = d (d + 2 (l1 - l0)) with d = s - l1 = z^2 / (s + l1)
    d = z * z / (s + l1)
    return (2.0 * k * d * (d + 2.0 * (l1 - l0)))[()]


def _check_load(k, m, l0, l1, g):
    k, l0, l1 = _check_geometry(k, l0, l1)
    m = v.positive("m", m, "kg")
    g = v.positive("g", g, "m/s^2")
    return k, m, l0, l1, g


def _require_tension(l0: float, l1: float, consequence: str) -> None:
    if l1 < l0:
        raise ValueError(
            f"l1 [m] = {l1!r} < l0 [m] = {l0!r}: springs compressed at z = 0 "
            f"(z = 0 unstable); {consequence}, need l1 >= l0"
        )


def force_series_coefficients(*, k: float, l0: float, l1: float, order: int) -> np.ndarray:
    """Taylor coefficients ``c_j`` of ``f(z) = sum_j c_j z^j`` for ``j = 0..order``.

    ``c_j`` has unit [N/m^j]; only odd ``j`` are non-zero:
    ``c_1 = -4 k (1 - l0/l1)``, ``c_(2n+1) = 4 k l0 binom(-1/2, n) / l1^(2n+1)`` (n >= 1).

    Parameters
    ----------
    k : float
        Stiffness of each of the four springs [N/m], > 0.
    l0 : float
        Rest length of each spring [m], > 0.
    l1 : float
        Length of each spring at ``z = 0`` [m], > 0.
    order : int
        Highest power of ``z`` [-], an integer >= 1.

    Returns
    -------
    numpy.ndarray
        ``c_0, ..., c_order``, length ``order + 1``; ``c_j`` in [N/m^j].

    Examples
    --------
    >>> c = force_series_coefficients(k=1.0, l0=1.0, l1=1.0, order=7)
    >>> [float(x) for x in c]
    [0.0, 0.0, 0.0, -2.0, 0.0, 1.5, 0.0, -1.25]
    """
    k, l0, l1 = _check_geometry(k, l0, l1)
    if isinstance(order, bool) or not isinstance(order, int) or order < 1:
        raise ValueError(f"order [-] = {order!r}: must be an integer >= 1")
    c = np.zeros(order + 1)
    for n in range(order // 2 + 1):
        if 2 * n + 1 > order:
            break
        binom = (-1) ** n * comb(2 * n, n) / 4**n  # binom(-1/2, n)
        c[2 * n + 1] = 4.0 * k * l0 * binom / l1 ** (2 * n + 1)
    c[1] -= 4.0 * k
    return c


def quartic_coefficients(*, k: float, m: float, l0: float, l1: float, g: float = G) -> np.ndarray:
    """Coefficients (highest power first) of the printed quartic for ``z_eq`` [m^(4-j)].

    ``z^4 + (mg/2k) z^3 + (m^2 g^2/16k^2 + l1^2 - l0^2) z^2 + (mg l1^2/2k) z + m^2 g^2 l1^2/16k^2``,
    the square of ``f(z) = +m g`` (see :func:`decel.symbolic.springs.quartic_coefficients`).

    Parameters
    ----------
    k : float
        Stiffness of each of the four springs [N/m], > 0.
    m : float
        Payload mass [kg], > 0.
    l0 : float
        Rest length of each spring [m], > 0.
    l1 : float
        Length of each spring at ``z = 0`` [m], > 0 (``l1 < l0`` is not rejected here).
    g : float, optional
        Gravitational acceleration [m/s^2], > 0.

    Returns
    -------
    numpy.ndarray
        The 5 coefficients, highest power first; the coefficient of ``z^j`` is in
        [m^(4-j)] (the leading one is 1 [-]).

    Examples
    --------
    >>> [round(float(x), 6) for x in quartic_coefficients(k=2.0, m=1.0, l0=1.0, l1=1.0, g=4.0)]
    [1.0, 1.0, 0.25, 1.0, 0.25]
    """
    k, m, l0, l1, g = _check_load(k, m, l0, l1, g)
    w = m * g / k  # [m]
    return np.array([1.0, w / 2, w * w / 16 + l1 * l1 - l0 * l0, w * l1 * l1 / 2,
                     w * w * l1 * l1 / 16])


def equilibrium(*, k: float, m: float, l0: float, l1: float, g: float = G) -> float:
    """Static equilibrium ``z_eq`` [m] (< 0: below the centre), the root of ``f(z) = +m g``.

    Solved as the printed quartic (scaled by ``l1``) with :func:`numpy.roots`. Squaring adds
    a spurious root (in ``-m g/4k < z < 0``); the real root that satisfies ``f(z) = m g`` on
    substitution is kept and polished by Newton steps.

    Parameters
    ----------
    k : float
        Stiffness of each of the four springs [N/m], > 0.
    m : float
        Payload mass [kg], > 0.
    l0 : float
        Rest length of each spring [m], > 0.
    l1 : float
        Length of each spring at ``z = 0`` [m], >= l0.
    g : float, optional
        Gravitational acceleration [m/s^2], > 0.

    Returns
    -------
    float
        ``z_eq`` [m], below ``-m g / (4 k)``.

    Raises
    ------
    ValueError
        for a non-positive parameter, and for ``l1 < l0``: the springs are then compressed
        at ``z = 0``, which is unstable, and ``f = m g`` can have several roots (one below
        ``-sqrt(l0^2 - l1^2)``, up to two above ``z = 0``); the paper's "unique negative
        equilibrium" needs ``l1 >= l0``, where ``f`` is monotone.
    RuntimeError
        if the polished root does not satisfy ``f(z) = m g`` to a relative ``1e-9`` or is not
        below ``-m g/(4k)``.

    Examples
    --------
    >>> round(equilibrium(k=1200.0, m=0.5, l0=0.09, l1=0.09) * 1e3, 3)   # mm
    -26.004
    """
    k, m, l0, l1, g = _check_load(k, m, l0, l1, g)
    _require_tension(l0, l1, "no unique equilibrium")
    p, r = m * g / (k * l1), l0 / l1  # dimensionless load and rest length

    def resid(x):
        sig = math.sqrt(x * x + 1.0)
        sig_minus_r = (x * x + (1.0 - r) * (1.0 + r)) / (sig + r)  # no cancellation
        return -4.0 * x * sig_minus_r / sig - p, -4.0 * (1.0 - r / sig**3)

    coeffs = [1.0, p / 2, p * p / 16 + (1.0 - r) * (1.0 + r), p / 2, p * p / 16]
    cands = [z.real for z in np.roots(coeffs)
             if abs(z.imag) <= _ROOT_IMAG_TOL * max(1.0, abs(z)) and z.real < 0.0]
    if not cands:  # pragma: no cover - a negative real root always exists for l1 >= l0
        raise RuntimeError(f"no real negative root of the quartic {coeffs}")
    x = min(cands, key=lambda c: abs(resid(c)[0]))
    for _ in range(_NEWTON_STEPS):
        val, der = resid(x)
        if val == 0.0 or der == 0.0:
            break
        x -= val / der
    if abs(resid(x)[0]) > _ROOT_RESIDUAL_TOL * p or not x < -p / 4:
        raise RuntimeError(f"root selection failed: x = {x!r}, f/mg - 1 = {resid(x)[0] / p!r}")
    return float(x * l1)


def linear_stiffness(*, k: float, m: float, l0: float, l1: float, g: float = G) -> float:
    """Linear stiffness ``-f'(z_eq)`` [N/m] of the loaded suspension (not ``k``).

    Parameters
    ----------
    k : float
        Stiffness of each of the four springs [N/m], > 0.
    m : float
        Payload mass [kg], > 0.
    l0 : float
        Rest length of each spring [m], > 0.
    l1 : float
        Length of each spring at ``z = 0`` [m], >= l0 (as :func:`equilibrium`).
    g : float, optional
        Gravitational acceleration [m/s^2], > 0.

    Returns
    -------
    float
        ``-f'(z_eq)`` [N/m], with ``z_eq`` from :func:`equilibrium`.

    Examples
    --------
    >>> round(linear_stiffness(k=1200.0, m=0.5, l0=0.09, l1=0.09), 2)
    543.93
    """
    z_eq = equilibrium(k=k, m=m, l0=l0, l1=l1, g=g)
    return float(-force_derivative(z_eq, k=k, l0=l0, l1=l1))


def equilibrium_printed(*, k: float, m: float, l0: float, l1: float, g: float = G) -> complex:
    """The paper's printed approximation of ``z_eq`` [m], exactly as printed; WRONG.

    ``-(m g/4k) (1 + sqrt(1 - 4 k^2 (l1^2 - l0^2)/(m^2 g^2)))``. Returned as a complex number
    because with pretension the root is usually imaginary; for ``l1 = l0`` it is
    ``-m g/(2k)``, about ten times too small in magnitude. Use :func:`equilibrium`.

    Parameters
    ----------
    k : float
        Stiffness of each of the four springs [N/m], > 0.
    m : float
        Payload mass [kg], > 0.
    l0 : float
        Rest length of each spring [m], > 0.
    l1 : float
        Length of each spring at ``z = 0`` [m], > 0 (``l1 < l0`` is not rejected here).
    g : float, optional
        Gravitational acceleration [m/s^2], > 0.

    Returns
    -------
    complex
        The printed ``z_eq`` [m] (principal square root).

    Examples
    --------
    >>> equilibrium_printed(k=1200.0, m=0.5, l0=0.09, l1=0.09).real * 1e3   # mm; exact -26.0
    -2.04375
    """
    k, m, l0, l1, g = _check_load(k, m, l0, l1, g)
    w = m * g / (4.0 * k)
    return complex(-w * (1.0 + cmath.sqrt(1.0 - 4.0 * k * k * (l1 * l1 - l0 * l0) / (m * g) ** 2)))


def equilibrium_small_limits(*, k: float, m: float, l0: float, l1: float,
                             g: float = G) -> tuple[float, float]:
    """Small-load limits of ``z_eq`` [m]: ``(linear, cubic)``.

    ``linear = -m g / (4 k (1 - l0/l1))`` (the limit with pretension; ``-inf`` for
    ``l1 = l0``, where the linear stiffness vanishes) and ``cubic = -(m g / k3)^(1/3)``,
    ``k3 = 2 k l0/l1^3``, which is ``-(m g l0^2/(2k))^(1/3)`` for ``l1 = l0``.

    Parameters
    ----------
    k : float
        Stiffness of each of the four springs [N/m], > 0.
    m : float
        Payload mass [kg], > 0.
    l0 : float
        Rest length of each spring [m], > 0.
    l1 : float
        Length of each spring at ``z = 0`` [m], >= l0 (ValueError otherwise).
    g : float, optional
        Gravitational acceleration [m/s^2], > 0.

    Returns
    -------
    linear : float
        Linear small-load limit [m] (``-inf`` for ``l1 = l0``).
    cubic : float
        Cubic small-load limit [m].

    Examples
    --------
    >>> lin, cub = equilibrium_small_limits(k=1200.0, m=0.5, l0=0.09, l1=0.09)
    >>> lin, round(cub * 1e3, 3)
    (-inf, -25.486)
    """
    k, m, l0, l1, g = _check_load(k, m, l0, l1, g)
    _require_tension(l0, l1, "no unique equilibrium")
    k1 = 4.0 * k * (1.0 - l0 / l1)
    k3 = 2.0 * k * l0 / l1**3
    linear = -m * g / k1 if k1 > 0.0 else -math.inf
    return linear, -((m * g / k3) ** (1.0 / 3.0))
