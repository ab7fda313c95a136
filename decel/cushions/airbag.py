"""An airbag under the payload: sealed or vented, adiabatic gas, orifice outflow.

A bag of footprint ``A`` [m^2] and height ``h`` [m] holds air at the gauge fill pressure
``p_fill`` [Pa]; the payload compresses it by ``x``, its volume ``A (h - x)``. The gas left in
the bag expands and compresses isentropically, ``p = p_i (rho / rho_i)^gamma``; through vents
of area ``A_v`` [m^2] (discharge coefficient ``C_d``) it leaves at the orifice's rate,
subsonic ``rho_i``-based (``m' = C_d A_v p sqrt(2 gamma / ((gamma - 1) R T) ((p_a/p)^(2/gamma) -
(p_a/p)^((gamma+1)/gamma)))``) or choked when ``p_a / p`` is below the critical ratio
``(2 / (gamma + 1))^(gamma / (gamma - 1))`` (``m' = C_d A_v p sqrt(gamma / (R T)) (2 / (gamma +
1))^((gamma + 1) / (2 (gamma - 1)))``). The force on the payload is ``(p - p_a) A``. The
integration stops when the payload stops (its largest compression) or the bag bottoms out.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np
from scipy.integrate import solve_ivp

from decel import _validate as v
from decel.constants import G
from decel.cushions.base import CushionResult

__all__ = ["Airbag", "airbag", "AIR", "orifice_flow"]

#: air: ratio of specific heats [-], gas constant [J/(kg K)], atmosphere [Pa], temperature [K]
AIR = MappingProxyType({"gamma": 1.4, "R": 287.05, "p_atm": 101_325.0, "T": 288.15})


@dataclass(frozen=True, kw_only=True)
class Airbag:
    """An airbag.

    Parameters
    ----------
    area : float
        Footprint [m^2], > 0; default 0.5.
    height : float
        Height when inflated [m], > 0; default 0.5.
    fill : float
        Gauge fill pressure [Pa], >= 0; default 3 kPa.
    vent_area : float
        Vent area [m^2], >= 0; default 0 (sealed).
    discharge : float
        Discharge coefficient of the vents [-], in (0, 1]; default 0.6.
    """

    area: float = 0.5
    height: float = 0.5
    fill: float = 3.0e3
    vent_area: float = 0.0
    discharge: float = 0.6

    def __post_init__(self) -> None:
        v.positive("area", self.area, "m^2")
        v.positive("height", self.height, "m")
        v.nonnegative("fill", self.fill, "Pa")
        v.nonnegative("vent_area", self.vent_area, "m^2")
        v.in_range("discharge", self.discharge, 1e-6, 1.0, "-")


def orifice_flow(p: float, rho: float, *, area: float, discharge: float,
                 gamma: float = AIR["gamma"], p_atm: float = AIR["p_atm"]) -> float:
    """Mass flow [kg/s] out of a vent from gas at ``p`` [Pa] and density ``rho`` [kg/m^3]
    into the atmosphere (module docstring; 0 if ``p <= p_atm``).

    Parameters
    ----------
    p, rho : float
        The bag's pressure [Pa] and density [kg/m^3].
    area, discharge : float
        Vent area [m^2] and discharge coefficient [-].
    gamma, p_atm : float, optional
        Ratio of specific heats [-] and ambient pressure [Pa].

    Returns
    -------
    float
        The outflow [kg/s], continuous at the critical pressure ratio.

    Examples
    --------
    >>> crit = (2 / 2.4) ** (1.4 / 0.4)           # choked below this p_atm / p
    >>> a = orifice_flow(101325 / crit * 1.0001, 1.5, area=1e-3, discharge=0.6)
    >>> b = orifice_flow(101325 / crit * 0.9999, 1.5, area=1e-3, discharge=0.6)
    >>> abs(a / b - 1) < 1e-3
    True
    """
    if p <= p_atm or area == 0.0:
        return 0.0
    r = p_atm / p
    crit = (2.0 / (gamma + 1.0)) ** (gamma / (gamma - 1.0))
    if r <= crit:  # choked: the throat is sonic
        return discharge * area * math.sqrt(gamma * p * rho) * (2.0 / (gamma + 1.0)) ** (
            (gamma + 1.0) / (2.0 * (gamma - 1.0)))
    return discharge * area * math.sqrt(2.0 * gamma / (gamma - 1.0) * p * rho
                                        * (r ** (2.0 / gamma) - r ** ((gamma + 1.0) / gamma)))


def airbag(mass: float, speed: float, bag: Airbag = Airbag(), *, g: float = G,
           gas=AIR) -> CushionResult:
    """The payload stopped by the airbag ``bag`` (integrated by scipy's DOP853).

    Parameters
    ----------
    mass : float
        Payload mass [kg], > 0.
    speed : float
        Touchdown speed [m/s], > 0.
    bag : Airbag, optional
        The bag.
    g : float, optional
        Gravity [m/s^2].
    gas : mapping, optional
        ``gamma``, ``R`` [J/(kg K)], ``p_atm`` [Pa], ``T`` [K]; default :data:`AIR`.

    Returns
    -------
    CushionResult
        Peak force over weight (``inf`` if the bag bottoms out, compressed to 1 % of its
        height), the largest compression [m], and whether it bottomed out.

    Examples
    --------
    >>> sealed = airbag(100.0, 6.0, Airbag(area=0.5, height=0.5))
    >>> sealed.bottomed, round(sealed.stroke_used, 3) < 0.5
    (False, True)
    """
    m = v.positive("mass", mass, "kg")
    u = v.positive("speed", speed, "m/s")
    gamma, R, pa, T = (float(gas[k]) for k in ("gamma", "R", "p_atm", "T"))
    p0 = pa + bag.fill
    V0 = bag.area * bag.height
    rho0 = p0 / (R * T)
    x_end = 0.99 * bag.height

    def pressure(x, mg):
        V = bag.area * (bag.height - x)
        return p0 * ((mg / V) / rho0) ** gamma, mg / V

    def rhs(t, y):
        x, xd, mg = y
        p, rho = pressure(x, mg)
        force = (p - pa) * bag.area
        out = orifice_flow(p, rho, area=bag.vent_area, discharge=bag.discharge, gamma=gamma,
                           p_atm=pa)
        return [xd, g - force / m, -out]

    def stopped(t, y):
        return y[1]

    def bottom(t, y):
        return x_end - y[0]

    stopped.terminal, stopped.direction = True, -1.0
    bottom.terminal, bottom.direction = True, -1.0
    t_max = 50.0 * bag.height / u + 10.0
    sol = solve_ivp(rhs, (0.0, t_max), [0.0, u, rho0 * V0], method="DOP853",
                    events=(stopped, bottom), rtol=1e-10, atol=1e-12, dense_output=True,
                    max_step=bag.height / u / 50.0)
    x = sol.y[0]
    forces = np.array([(pressure(xi, mi)[0] - pa) * bag.area
                       for xi, mi in zip(sol.y[0], sol.y[2])])
    bottomed = sol.t_events[1].size > 0
    name = "vented airbag" if bag.vent_area > 0.0 else "sealed airbag"
    peak = math.inf if bottomed else float(forces.max()) / (m * g)
    return CushionResult(name, peak, float(x.max()), bottomed)
