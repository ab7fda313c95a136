"""An airbag under the payload: sealed or vented, adiabatic gas, orifice outflow.

A bag of footprint ``A`` [m^2] and height ``h`` [m] holds air at the gauge fill pressure
``p_fill`` [Pa]; the payload compresses it by ``x``, its volume ``A (h - x)``. The gas left in
the bag expands and compresses isentropically, ``p = p_i (rho / rho_i)^gamma``; through vents
of area ``A_v`` [m^2] (discharge coefficient ``C_d``) it leaves at the orifice's rate,
subsonic ``rho_i``-based (``m' = C_d A_v p sqrt(2 gamma / ((gamma - 1) R T) ((p_a/p)^(2/gamma) -
(p_a/p)^((gamma+1)/gamma)))``) or choked when ``p_a / p`` is below the critical ratio
``(2 / (gamma + 1))^(gamma / (gamma - 1))`` (``m' = C_d A_v p sqrt(gamma / (R T)) (2 / (gamma +
1))^((gamma + 1) / (2 (gamma - 1)))``). The force on the payload is ``(p - p_a) A``. A
payload on a bag is dropped by :func:`decel.cushions.grounded.airbag` (on a rigid ground) and
:func:`decel.cushions.grounded.drop` (in a container on water or soil).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import MappingProxyType

from decel import _validate as v

__all__ = ["Airbag", "AIR", "orifice_flow"]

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
    vent_pressure : float
        Gauge pressure at which the vents open [Pa], >= 0 (a blow-out patch or a pressure
        relief valve); they stay open from then on; default 0 (open from the start).
    """

    area: float = 0.5
    height: float = 0.5
    fill: float = 3.0e3
    vent_area: float = 0.0
    discharge: float = 0.6
    vent_pressure: float = 0.0

    def __post_init__(self) -> None:
        v.positive("area", self.area, "m^2")
        v.positive("height", self.height, "m")
        v.nonnegative("fill", self.fill, "Pa")
        v.nonnegative("vent_area", self.vent_area, "m^2")
        v.in_range("discharge", self.discharge, 1e-6, 1.0, "-")
        v.nonnegative("vent_pressure", self.vent_pressure, "Pa")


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
