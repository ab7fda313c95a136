"""A crushable pad (paper honeycomb or foam) under the payload: the liner's law.

The pad crushes at its plateau stress over the payload's face, up to a usable share of its
thickness, and densifies beyond; it loads and unloads elastically with its stiffness
(:mod:`decel.contact.liner`, the same law as the decelerator's ``"liner"`` wall). It is single
use: the crush stays.

Sources of the defaults: paper honeycomb of airdrop rigging crushes at about 0.1-0.3 MPa
(the heavy-drop manuals size 3-inch layers by the load's weight per area), over about 70-80
% of its thickness; foams at 0.05-0.5 MPa by density (Gibson and Ashby 1997, *Cellular
Solids*, ch. 5).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from decel import _validate as v
from decel.constants import G
from decel.contact.liner import strike
from decel.cushions.base import CushionResult

__all__ = ["Pad", "pad"]


@dataclass(frozen=True, kw_only=True)
class Pad:
    """A crushable pad.

    Parameters
    ----------
    thickness : float
        [m], > 0; default 0.0762 (a 3-inch layer).
    stress : float
        Plateau crush stress [Pa], > 0; default 0.2 MPa.
    area : float
        Loaded area under the payload [m^2], > 0; default 0.1.
    densification : float
        Usable share of the thickness [-], in (0, 1); default 0.75.
    stiffness : float
        Elastic stiffness of the pad in loading and unloading [N/m], > 0; default 1e7.
    """

    thickness: float = 0.0762
    stress: float = 2.0e5
    area: float = 0.1
    densification: float = 0.75
    stiffness: float = 1.0e7

    def __post_init__(self) -> None:
        for name, unit in (("thickness", "m"), ("stress", "Pa"), ("area", "m^2"),
                           ("stiffness", "N/m")):
            v.positive(name, getattr(self, name), unit)
        v.in_range("densification", self.densification, 1e-6, 1.0 - 1e-6, "-")


def pad(mass: float, speed: float, p: Pad = Pad(), *, g: float = G) -> CushionResult:
    """The payload stopped by the pad ``p`` (closed form of :func:`decel.contact.liner.strike`).

    Parameters
    ----------
    mass : float
        Payload mass [kg], > 0.
    speed : float
        Touchdown speed [m/s], > 0.
    p : Pad, optional
        The pad.
    g : float, optional
        Gravity [m/s^2].

    Returns
    -------
    CushionResult
        Peak force over weight (``inf`` if the pad is crushed through to its
        densification: it bottoms out), the stroke used (crush plus the elastic part) [m],
        and whether it densified.

    Examples
    --------
    >>> r = pad(100.0, 6.0, Pad(stress=1e5, area=0.1, thickness=0.3))
    >>> round(r.peak_force_over_weight, 2), r.bottomed       # sigma A / (m g)
    (10.19, False)
    """
    s = strike(mass, speed, stress=p.stress, area=p.area, thickness=p.thickness,
               densification=p.densification, stiffness=p.stiffness, g=g)
    used = s.crush + s.peak_force / p.stiffness
    peak = math.inf if s.densified else s.peak_force / (mass * g)  # crushed through
    return CushionResult("crushable pad", peak, used, s.densified)
