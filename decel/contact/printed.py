"""Container-ground contact after Pauchard & Rica (1998), as printed in Lyons et al. (2014).

The axial deflection ``e`` [m] of the bottom of the thin spherical shell (radius ``R`` [m],
thickness ``h`` [m], Young's modulus ``E`` [Pa], Poisson ratio ``nu`` [-]) stores

- phase I (flattened cap, ``0 <= e <= e_c``):  ``U_I  = (2/3) a e^(3/2) + (b/3) e^3``
- phase II (buckled trough, ``e > e_c``):      ``U_II = (8/3) a e^(3/2) + c e``

with ``a = pi E h^(5/2) / (20 X R)``, ``b = pi E h / (48 R)``, ``c = pi E h^3 / (144 R)`` and
``X = (60 (1 - nu^2)^5)^(1/4)``. The restoring force on the container is ``dU/de`` (upward,
positive here); the paper writes it with the opposite sign, ``F = -a sqrt(e) - b e^2``.
The coefficients are derived symbolically in :mod:`decel.symbolic.contact`; the tests check
that the two agree.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

from decel import _validate as v

__all__ = [
    "force_coefficients",
    "critical_deflection",
    "critical_ratio",
    "energy",
    "force",
    "friction_work",
    "impact_time",
    "crossover_deflection",
]


def _x_factor(nu: float) -> float:
    """``X = (60 (1 - nu^2)^5)^(1/4)`` [-]."""
    return (60.0 * (1.0 - nu * nu) ** 5) ** 0.25


def force_coefficients(*, E: float, h: float, R: float, nu: float) -> tuple[float, float, float]:
    """Coefficients of the contact force ``F_I = a sqrt(e) + b e^2``, ``F_II = 4 a sqrt(e) + c``.

    Parameters
    ----------
    E : float
        Young's modulus of the shell [Pa], > 0.
    h : float
        Shell thickness [m], > 0.
    R : float
        Shell radius [m], > 0.
    nu : float
        Poisson ratio [-], in (-1, 0.5).

    Returns
    -------
    a : float
        Coefficient of ``sqrt(e)`` in ``F_I`` [N/m^(1/2)], ``pi E h^(5/2) / (20 X R)``.
    b : float
        Coefficient of ``e^2`` in ``F_I`` [N/m^2], ``pi E h / (48 R)``.
    c : float
        Constant force of ``F_II`` [N], ``pi E h^3 / (144 R)``.

    Examples
    --------
    >>> a, b, c = force_coefficients(E=4.75e7, h=4.78e-3, R=0.12, nu=0.35)
    >>> round(a, 2), round(b), round(c, 4)
    (41.55, 123837, 0.9432)
    """
    E = v.positive("E", E, "Pa")
    h = v.positive("h", h, "m")
    R = v.positive("R", R, "m")
    nu = v.in_range("nu", nu, -1.0, 0.5, "-")
    a = math.pi * E * h**2.5 / (20.0 * _x_factor(nu) * R)
    b = math.pi * E * h / (48.0 * R)
    c = math.pi * E * h**3 / (144.0 * R)
    return a, b, c


def critical_ratio(nu: float) -> float:
    """``e_c / h`` [-]: the positive root s of ``s^2 - (72/(5 X)) sqrt(s) - 1 = 0``.

    ``U_I = U_II`` reduces, after dividing by ``pi E h^3 e / (144 R)``, to this equation in
    ``s = e/h``; it depends on the Poisson ratio alone.

    Parameters
    ----------
    nu : float
        Poisson ratio [-], in (-1, 0.5).

    Returns
    -------
    float
        ``s = e_c / h`` [-], the positive root (found by ``brentq``, ``xtol = 1e-15``).

    Examples
    --------
    >>> round(critical_ratio(0.35), 6)
    3.527256
    """
    nu = v.in_range("nu", nu, -1.0, 0.5, "-")
    q = 72.0 / (5.0 * _x_factor(nu))
    # g(s) = s^2 - q sqrt(s) - 1 is negative at s = 0 and increasing past its minimum
    return brentq(lambda s: s * s - q * math.sqrt(s) - 1.0, 1e-12, 1.0 + q * q, xtol=1e-15)


def critical_deflection(*, h: float, nu: float) -> float:
    """Critical deflection ``e_c`` [m] of the phase I -> II transition (``U_I(e_c) = U_II(e_c)``).

    Parameters
    ----------
    h : float
        Shell thickness [m], > 0.
    nu : float
        Poisson ratio [-], in (-1, 0.5).

    Returns
    -------
    float
        ``e_c = h * critical_ratio(nu)`` [m] (:func:`critical_ratio`).

    Examples
    --------
    >>> round(critical_deflection(h=4.78e-3, nu=0.35) * 1e3, 2)   # mm, printed: 17.6
    16.86
    """
    h = v.positive("h", h, "m")
    return critical_ratio(nu) * h


def crossover_deflection(*, a: float, b: float) -> float:
    """Deflection [m] where the two terms of ``F_I`` are equal, ``a sqrt(e) = b e^2``.

    Parameters
    ----------
    a : float
        Coefficient of ``sqrt(e)`` in ``F_I`` [N/m^(1/2)], > 0.
    b : float
        Coefficient of ``e^2`` in ``F_I`` [N/m^2], > 0.

    Returns
    -------
    float
        The crossover deflection ``(a/b)^(2/3)`` [m].

    Examples
    --------
    >>> a, b, c = force_coefficients(E=4.75e7, h=4.78e-3, R=0.12, nu=0.35)
    >>> round(crossover_deflection(a=a, b=b) * 1e3, 4)   # mm
    4.8288
    """
    a = v.positive("a", a, "N/m^(1/2)")
    b = v.positive("b", b, "N/m^2")
    return (a / b) ** (2.0 / 3.0)


def energy(e, *, a: float, b: float, c: float, e_c: float):
    """Elastic energy U(e) [J] of the shell; ``min(U_I, U_II)``, continuous at ``e_c``.

    Parameters
    ----------
    e : float or array_like
        Deflection [m], finite and >= 0.
    a : float
        Coefficient [N/m^(1/2)] from :func:`force_coefficients` (not checked).
    b : float
        Coefficient [N/m^2] from :func:`force_coefficients` (not checked).
    c : float
        Coefficient [N] from :func:`force_coefficients` (not checked).
    e_c : float
        Critical deflection [m] (not checked): ``U_I`` is used for ``e <= e_c``, ``U_II``
        above; the energy is continuous only for the ``e_c`` of :func:`critical_deflection`.

    Returns
    -------
    numpy.float64 or numpy.ndarray
        ``U(e)`` [J], a scalar for scalar ``e``, else an array of the shape of ``e``.

    Examples
    --------
    >>> a, b, c = force_coefficients(E=4.75e7, h=4.78e-3, R=0.12, nu=0.35)
    >>> e_c = critical_deflection(h=4.78e-3, nu=0.35)
    >>> energy([0.0, 0.01, 0.03], a=a, b=b, c=c, e_c=e_c).round(6).tolist()   # J
    [0.0, 0.068981, 0.604074]
    """
    e = _deflection(e)
    u1 = 2.0 / 3.0 * a * e**1.5 + b / 3.0 * e**3
    u2 = 8.0 / 3.0 * a * e**1.5 + c * e
    return np.where(e <= e_c, u1, u2)[()]


def force(e, *, a: float, b: float, c: float, e_c: float):
    """Magnitude of the contact force dU/de [N] (pushes the container up).

    ``a sqrt(e) + b e^2`` for ``e <= e_c``, ``4 a sqrt(e) + c`` above; ``e`` [m] >= 0.

    Parameters
    ----------
    e : float or array_like
        Deflection [m], finite and >= 0.
    a : float
        Coefficient [N/m^(1/2)] from :func:`force_coefficients` (not checked).
    b : float
        Coefficient [N/m^2] from :func:`force_coefficients` (not checked).
    c : float
        Coefficient [N] from :func:`force_coefficients` (not checked).
    e_c : float
        Critical deflection [m] of the phase I -> II switch (not checked).

    Returns
    -------
    numpy.float64 or numpy.ndarray
        Force magnitude [N], >= 0; a scalar for scalar ``e``, else an array of the shape of
        ``e``.

    Examples
    --------
    >>> a, b, c = force_coefficients(E=4.75e7, h=4.78e-3, R=0.12, nu=0.35)
    >>> e_c = critical_deflection(h=4.78e-3, nu=0.35)
    >>> force([0.0, 0.01, 0.03], a=a, b=b, c=c, e_c=e_c).round(4).tolist()   # N
    [0.0, 16.539, 29.7321]
    """
    e = _deflection(e)
    s = np.sqrt(e)
    return np.where(e <= e_c, a * s + b * e * e, 4.0 * a * s + c)[()]


def _deflection(e):
    arr = np.asarray(e, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"e [m] = {e!r}: must be finite")
    if np.any(arr < 0.0):
        raise ValueError(f"e [m] = {e!r}: deflection must be >= 0")
    return arr


def friction_work(e, *, E: float, h: float, R: float, nu: float, mu: float):
    """Friction work W(e) [J] of the sliding fold, as printed (Eq. "dissipatedenergy").

    ``W = E mu pi h^(5/2) e / (20 (15 R^2 (1 - nu^2)^5)^(1/4))``; linear in the deflection.

    Parameters
    ----------
    e : float or array_like
        Deflection [m], finite and >= 0.
    E : float
        Young's modulus of the shell [Pa], > 0.
    h : float
        Shell thickness [m], > 0.
    R : float
        Shell radius [m], > 0.
    nu : float
        Poisson ratio [-], in (-1, 0.5).
    mu : float
        Friction coefficient [-], >= 0.

    Returns
    -------
    numpy.float64 or numpy.ndarray
        ``W(e)`` [J], a scalar for scalar ``e``, else an array of the shape of ``e``.

    Examples
    --------
    >>> round(float(friction_work(0.01, E=4.75e7, h=4.78e-3, R=0.12, nu=0.35, mu=0.3)), 6)
    0.061071
    """
    E = v.positive("E", E, "Pa")
    h = v.positive("h", h, "m")
    R = v.positive("R", R, "m")
    nu = v.in_range("nu", nu, -1.0, 0.5, "-")
    mu = v.nonnegative("mu", mu, "-")
    e = _deflection(e)
    denom = 20.0 * (15.0 * R * R * (1 - nu * nu) ** 5) ** 0.25
    return (E * mu * math.pi * h**2.5 * e / denom)[()]


def impact_time(*, V0: float, c: float, R: float, h: float) -> float:
    """Printed impact-time estimate ``tau = (|V0|/c)^(1/3) R^2 / (h c)`` [s].

    Parameters
    ----------
    V0 : float
        Impact velocity [m/s], finite and non-zero (sign ignored).
    c : float
        Speed of sound in the wall [m/s], > 0.
    R : float
        Shell radius [m], > 0.
    h : float
        Wall thickness [m], > 0.

    Returns
    -------
    float
        The printed estimate ``tau`` [s].

    Examples
    --------
    >>> round(impact_time(V0=-2.0, c=2745.0, R=0.12, h=4.78e-3) * 1e3, 3)  # ms; printed 62
    0.099
    """
    V0 = v.finite("V0", V0, "m/s")
    if V0 == 0.0:
        raise ValueError("V0 [m/s] = 0.0: impact velocity must be non-zero")
    c = v.positive("c", c, "m/s")
    R = v.positive("R", R, "m")
    h = v.positive("h", h, "m")
    return (abs(V0) / c) ** (1.0 / 3.0) * R * R / (h * c)
