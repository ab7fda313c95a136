"""The constant-force bound and springs sized to a stroke, in closed form.

A payload of mass ``m`` [kg] touching down at ``v`` [m/s] with a stroke ``S`` [m] must lose
``m v^2 / 2 + m g S`` over the stroke (gravity works on it all the way). No passive absorber
does it with a smaller peak than the constant force ``F = m g + m v^2 / (2 S)``:

``G_min = 1 + v^2 / (2 g S)`` (force over weight).

A spring ``F = c x^n`` sized so that the payload stops exactly at ``S`` stores
``c S^(n+1) / (n + 1)``, so ``c S^n = (n + 1)(m v^2 / (2 S) + m g)``:

``G = (n + 1)(1 + v^2 / (2 g S))``: ``2 + v^2 / (g S)`` for a linear spring (n = 1),
``2.5 + 1.25 v^2 / (g S)`` for a Hertz-like law (n = 3/2).
"""

from __future__ import annotations

import math

from decel import _validate as v
from decel.constants import G
from decel.cushions.base import CushionResult

__all__ = ["ideal", "linear_spring", "power_spring"]


def _inputs(mass, speed, stroke, g):
    return (v.positive("mass", mass, "kg"), v.positive("speed", speed, "m/s"),
            v.positive("stroke", stroke, "m"), v.positive("g", g, "m/s^2"))


def ideal(mass: float, speed: float, stroke: float, *, g: float = G) -> CushionResult:
    """The constant-force cushion that uses the whole stroke: the lower bound of the peak.

    Parameters
    ----------
    mass : float
        Payload mass [kg].
    speed : float
        Touchdown speed [m/s].
    stroke : float
        Stroke available [m].
    g : float, optional
        Gravity [m/s^2].

    Returns
    -------
    CushionResult
        ``1 + v^2 / (2 g S)`` over the whole stroke.

    Examples
    --------
    >>> ideal(10.0, 5.0, 0.1).peak_kinematic_g == 5.0**2 / (2 * 9.81 * 0.1)
    True
    """
    m, u, s, g = _inputs(mass, speed, stroke, g)
    return CushionResult("ideal constant force", 1.0 + u * u / (2.0 * g * s), s, False)


def power_spring(mass: float, speed: float, stroke: float, *, exponent: float,
                 coefficient: float | None = None, g: float = G) -> CushionResult:
    """A spring ``F = c x^n`` [N, x in m]: sized to stop the payload at the stroke's end
    (``coefficient`` None), or a given ``c``, which may bottom out.

    Parameters
    ----------
    mass, speed, stroke : float
        Payload mass [kg], touchdown speed [m/s] and stroke [m].
    exponent : float
        ``n`` [-], > 0 (1: linear; 1.5: Hertz-like).
    coefficient : float or None, optional
        ``c`` [N/m^n]; None (default) sizes it to the stroke.
    g : float, optional
        Gravity [m/s^2].

    Returns
    -------
    CushionResult
        The peak force over weight at the largest compression, the compression, and
        whether it exceeds the stroke (then it bottoms out: the peak is ``inf``).

    Examples
    --------
    >>> r = power_spring(10.0, 5.0, 0.1, exponent=1.5)
    >>> round(r.peak_force_over_weight, 6) == round(2.5 + 1.25 * 25 / (9.81 * 0.1), 6)
    True
    """
    m, u, s, g = _inputs(mass, speed, stroke, g)
    n = v.positive("exponent", exponent, "-")
    if coefficient is None:
        c = (n + 1.0) * (0.5 * m * u * u + m * g * s) / s ** (n + 1.0)
        return CushionResult(f"spring x^{n:g}", c * s**n / (m * g), s, False)
    c = v.positive("coefficient", coefficient, "N/m^n")

    def excess(x):  # stored minus delivered energy at compression x
        return c * x ** (n + 1.0) / (n + 1.0) - 0.5 * m * u * u - m * g * x

    hi = s
    while excess(hi) < 0.0:
        hi *= 2.0
    lo = 0.0
    for _ in range(200):  # bisection: excess is negative then increasing past its minimum
        mid = 0.5 * (lo + hi)
        if excess(mid) < 0.0:
            lo = mid
        else:
            hi = mid
    x = hi
    bottomed = x > s * (1.0 + 1e-9)  # a spring sized to the stroke just reaches its end
    peak = math.inf if bottomed else c * x**n / (m * g)
    return CushionResult(f"spring x^{n:g}", peak, min(x, s), bottomed)


def linear_spring(mass: float, speed: float, stroke: float, *, stiffness: float | None = None,
                  g: float = G) -> CushionResult:
    """A linear spring (``power_spring`` with ``n = 1``): sized to the stroke, ``2 + v^2 /
    (g S)``, or of a given ``stiffness`` [N/m].

    Parameters
    ----------
    mass, speed, stroke : float
        Payload mass [kg], touchdown speed [m/s] and stroke [m].
    stiffness : float or None, optional
        ``k`` [N/m]; None sizes it to the stroke.
    g : float, optional
        Gravity [m/s^2].

    Returns
    -------
    CushionResult
        As :func:`power_spring`.

    Examples
    --------
    >>> round(linear_spring(10.0, 5.0, 0.1).peak_force_over_weight, 4)
    27.4842
    """
    r = power_spring(mass, speed, stroke, exponent=1.0, coefficient=stiffness, g=g)
    return CushionResult("linear spring", r.peak_force_over_weight, r.stroke_used, r.bottomed)
