"""Cushions sized to one design point, compared over a range of touchdown speeds.

Every cushion gets the same payload and the same stroke ``S`` [m] (by default the stroke the
decelerator itself uses at the design speed: its shell's crush plus its springs' travel, from
its admissible model), and is sized so that at the design speed ``v_d`` it just uses that
stroke: the constant force ``m g + m v_d^2 / (2 S)``; a linear spring; a crushable pad whose
plateau is that constant force and whose usable thickness is ``S``; a sealed airbag and a
vented one, ``S / 0.9`` high, whose footprint is found so that ``v_d`` compresses them by
``S``. Then each is dropped at every speed of the range, fixed hardware, as it would be in use.
The bound at each speed is ``G_min = 1 + v^2 / (2 g S)``. A vented bag is rate sensitive: a
faster touchdown leaves its gas less time to escape, so it can stop the payload sooner at a
higher speed than at a lower one.

Examples
--------
>>> import decel
>>> dev = decel.presets["concrete-2m"].replace(payload_height=0.05, k=15000.0)
>>> c = compare(dev.m, [4.0, 6.0], design_speed=6.0, device=dev)
>>> round(c.efficiency("ideal constant force"), 12)
1.0
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np
from scipy.optimize import brentq

from decel import _validate as v
from decel.analysis.ground import on_ground
from decel.constants import G
from decel.cushions.airbag import Airbag
from decel.cushions.base import CushionResult
from decel.cushions.bounds import linear_spring
from decel.cushions.decelerator import decelerator
from decel.cushions.grounded import ConstantForce, Spring, airbag, drop
from decel.cushions.pad import Pad, pad
from decel.model.params import DropParams

__all__ = ["Comparison", "compare", "GroundSensitivity", "ground_sensitivity", "PAD_STRESS",
           "BAG_FILL", "VENT_SHARE", "BAG_USE"]

PAD_STRESS = 1.0e5  # the pad's crush stress [Pa] (low-density foam or paper honeycomb)
PAD_STIFFNESS = 1.0e7  # its elastic stiffness [N/m]
PAD_USE = 0.75  # its usable share of the thickness [-]
BAG_FILL = 2.0e3  # the bags' gauge fill pressure [Pa]
BAG_USE = 0.9  # share of a bag's height the design speed compresses [-]
VENT_SHARE = 0.02  # the vented bag's vent area over its footprint [-]


@dataclass(frozen=True)
class Comparison:
    """The cushions over the speeds (:func:`compare`).

    Attributes
    ----------
    speeds : numpy.ndarray
        Touchdown speeds [m/s], increasing, the design speed among them.
    stroke : float
        The stroke every cushion has [m].
    design_speed : float
        The speed they are sized to [m/s].
    mass : float
        The payload [kg].
    bound : numpy.ndarray
        ``G_min`` at each speed, force over weight [-].
    results : mapping of str to tuple of CushionResult
        Cushion -> its result at each speed.
    sizing : mapping of str to str
        Cushion -> its sized parameters, in words.
    hardware : mapping of str to object
        Cushion -> what was sized: the ideal's
        :class:`~decel.cushions.grounded.ConstantForce`, the
        :class:`~decel.cushions.grounded.Spring`, the :class:`~decel.cushions.pad.Pad`, the
        two :class:`~decel.cushions.airbag.Airbag`, the decelerator's ``DropParams`` (what
        :func:`decel.cushions.footprint.footprints` weighs and
        :func:`ground_sensitivity` drops).
    """

    speeds: np.ndarray
    stroke: float
    design_speed: float
    mass: float
    bound: np.ndarray
    results: MappingProxyType
    sizing: MappingProxyType
    hardware: MappingProxyType

    def peaks(self, name: str) -> np.ndarray:
        """Peak force over weight of cushion ``name`` at each speed [-]."""
        return np.array([r.peak_force_over_weight for r in self.results[name]])

    def efficiency(self, name: str) -> float:
        """``(G_min - 1) / (G - 1)`` of cushion ``name`` at the design speed [-]."""
        i = int(np.flatnonzero(self.speeds == self.design_speed)[0])
        return float((self.bound[i] - 1.0) / (self.peaks(name)[i] - 1.0))


def _sized_bag(mass, speed, stroke, vent_share):
    h = stroke / BAG_USE

    def used(area):
        bag = Airbag(area=area, height=h, fill=BAG_FILL, vent_area=vent_share * area)
        return airbag(mass, speed, bag).stroke_used - stroke

    lo, hi = 1e-4, 10.0
    area = brentq(used, lo, hi, xtol=1e-9, rtol=1e-9)
    return Airbag(area=area, height=h, fill=BAG_FILL, vent_area=vent_share * area)


def compare(mass: float, speeds: Sequence[float], *, design_speed: float,
            device: DropParams, stroke: float | None = None, g: float = G) -> Comparison:
    """Size every cushion to ``design_speed`` and drop it at each of ``speeds``.

    Parameters
    ----------
    mass : float
        The payload [kg], > 0 (the decelerator's own payload mass is used for it).
    speeds : sequence of float
        Touchdown speeds [m/s], each > 0.
    design_speed : float
        The speed the cushions are sized to [m/s], > 0.
    device : DropParams
        The decelerator (with a payload).
    stroke : float or None, optional
        The stroke [m]; None (default): the decelerator's own at ``design_speed``.
    g : float, optional
        Gravity [m/s^2].

    Returns
    -------
    Comparison
        The peaks, strokes and bottoming of each cushion at each speed, and the bound.
    """
    m = v.positive("mass", mass, "kg")
    vd = v.positive("design_speed", design_speed, "m/s")
    us = np.array([v.positive("speeds", x, "m/s") for x in speeds])
    us = np.unique(np.append(us, vd))  # the design speed is one of them
    dev = decelerator(device, vd)
    S = dev.stroke_used if stroke is None else v.positive("stroke", stroke, "m")
    force = m * g + 0.5 * m * vd * vd / S
    k = (m * vd * vd + 2.0 * m * g * S) / S**2
    area = force / PAD_STRESS
    pad_spec = Pad(thickness=S / PAD_USE, stress=PAD_STRESS, area=area, densification=PAD_USE,
                   stiffness=PAD_STIFFNESS)
    sealed = _sized_bag(m, vd, S, 0.0)
    vented = _sized_bag(m, vd, S, VENT_SHARE)

    def ideal_at(u):
        need = 0.5 * m * u * u / (force - m * g)
        over = need > S * (1.0 + 1e-9)
        return CushionResult("ideal constant force", math.inf if over else force / (m * g),
                             min(need, S), over)

    results = {
        "ideal constant force": tuple(ideal_at(u) for u in us),
        "linear spring": tuple(linear_spring(m, u, S, stiffness=k, g=g) for u in us),
        "crushable pad": tuple(pad(m, u, pad_spec, g=g) for u in us),
        "sealed airbag": tuple(airbag(m, u, sealed, g=g) for u in us),
        "vented airbag": tuple(airbag(m, u, vented, g=g) for u in us),
        "nonlinear decelerator": tuple(decelerator(device, u) for u in us),
    }
    sizing = {
        "ideal constant force": f"F = {force:.4g} N",
        "linear spring": f"k = {k:.4g} N/m",
        "crushable pad": f"{1e3 * pad_spec.thickness:.3g} mm thick, {1e4 * area:.3g} cm^2 at "
                         f"{PAD_STRESS / 1e3:.0f} kPa",
        "sealed airbag": f"{1e4 * sealed.area:.3g} cm^2, {1e3 * sealed.height:.3g} mm high, "
                         f"{BAG_FILL / 1e3:g} kPa fill",
        "vented airbag": f"{1e4 * vented.area:.3g} cm^2, {1e3 * vented.height:.3g} mm high, "
                         f"vents {100 * VENT_SHARE:g} % of it",
        "nonlinear decelerator": (f"k = {device.k:.4g} N/m, l1/l0 = {device.l1 / device.l0:.3g},"
                                  f" alpha = {device.alpha:.3g} N s/m"),
    }
    bound = 1.0 + us * us / (2.0 * g * S)
    hardware = {"ideal constant force": ConstantForce(force=force, stroke=S),
                "linear spring": Spring(stiffness=k, stroke=S), "crushable pad": pad_spec,
                "sealed airbag": sealed, "vented airbag": vented,
                "nonlinear decelerator": device}
    return Comparison(speeds=us, stroke=S, design_speed=vd, mass=m, bound=bound,
                      results=MappingProxyType(results), sizing=MappingProxyType(sizing),
                      hardware=MappingProxyType(hardware))


@dataclass(frozen=True)
class GroundSensitivity:
    """The sized cushions of a :class:`Comparison` dropped on several grounds at one speed
    (:func:`ground_sensitivity`).

    Attributes
    ----------
    speed : float
        The touchdown speed [m/s].
    grounds : tuple of str
        The grounds' names, in order [-].
    results : mapping of str to tuple of CushionResult
        Cushion -> its result on each ground.
    sinks : mapping of str to tuple of float
        Cushion -> the container's largest penetration on each ground [m] (0 on the rigid
        ground), for the cushions dropped in the container (the decelerator's own motion
        is its drop's, :func:`decel.simulate`).
    """

    speed: float
    grounds: tuple
    results: MappingProxyType
    sinks: MappingProxyType

    def peaks(self, name: str) -> np.ndarray:
        """Peak force over weight of cushion ``name`` on each ground [-] (``inf``: it
        bottoms out)."""
        return np.array([r.peak_force_over_weight for r in self.results[name]])


def ground_sensitivity(c: Comparison, grounds, *, speed: float | None = None
                       ) -> GroundSensitivity:
    """Drop every sized cushion of ``c`` on each of ``grounds`` at ``speed``, each in the
    decelerator's container (its mass and hull; :func:`decel.cushions.grounded.drop`).

    Parameters
    ----------
    c : Comparison
        The sized cushions (:func:`compare`).
    grounds : mapping of str to (WaterGround, SoilGround or None)
        Name -> ground; None is the rigid ground for the other cushions and the
        decelerator's own fitted contact (concrete) for the decelerator.
    speed : float or None, optional
        Touchdown speed [m/s], > 0; None (default): the design speed.

    Returns
    -------
    GroundSensitivity
        Each cushion's result and its container's sink on each ground.

    Examples
    --------
    >>> import decel
    >>> from decel.analysis.ground import physical_ground
    >>> dev = decel.presets["concrete-2m"].replace(payload_height=0.05, k=15000.0)
    >>> c = compare(dev.m, [6.0], design_speed=6.0, device=dev)
    >>> s = ground_sensitivity(c, {"concrete": None, "sand": physical_ground("sand")})
    >>> s.grounds, len(s.peaks("crushable pad"))
    (('concrete', 'sand'), 2)
    """
    if not isinstance(c, Comparison):
        raise ValueError(f"c = {type(c).__name__} object: must be a decel.cushions.Comparison")
    u = c.design_speed if speed is None else v.positive("speed", speed, "m/s")
    names = tuple(grounds)
    if not names:
        raise ValueError("grounds: no ground given")
    device = c.hardware["nonlinear decelerator"]
    results, sinks = {}, {}
    for name, hw in c.hardware.items():
        if isinstance(hw, DropParams):
            results[name] = tuple(decelerator(hw if g is None else on_ground(hw, g), u)
                                  for g in grounds.values())
            continue
        runs = [drop(hw, c.mass, u, container=device, ground=g) for g in grounds.values()]
        results[name] = tuple(d.result for d in runs)
        sinks[name] = tuple(d.sink for d in runs)
    return GroundSensitivity(speed=u, grounds=names, results=MappingProxyType(results),
                             sinks=MappingProxyType(sinks))
