"""What a cushion costs besides its peak: the mass and the volume of its hardware.

Estimates from the sized hardware of a :class:`~decel.cushions.compare.Comparison`, each
with its basis (the order of magnitude a designer would start from, not a product's data):

- **crushable pad**: its volume ``area x thickness``, at the density of a foam or honeycomb
  that crushes at the pad's plateau, :data:`PAD_DENSITY` (expanded polystyrene of
  20-30 kg/m^3 crushes at 0.1-0.3 MPa; Gibson and Ashby 1997, *Cellular Solids*, ch. 5);
- **airbag**: a cylinder of the bag's footprint and height; its fabric (the two ends and
  the side) at :data:`FABRIC_AREAL_DENSITY`, a coated nylon's, the gas's mass neglected;
- **linear spring**: the least steel that stores the stroke's energy ``k S^2 / 2`` in a
  helical spring, whose wire in torsion holds at most ``tau^2 / (4 G)`` per unit volume
  (:data:`SPRING_SHEAR_STRESS`, :data:`STEEL_SHEAR_MODULUS`; Shigley's *Mechanical
  Engineering Design*, ch. 10); its volume is not estimated (None: it depends on the
  coil's design);
- **nonlinear decelerator**: its shell, a sphere of the hull's radius ``R`` and wall ``h``
  (``h_wall``) in acrylic (:data:`ACRYLIC_DENSITY`), ``4 pi R^2 h rho``; its volume the
  sphere, which also holds the payload (the others' volume is beside the payload's box);
- **ideal constant force**: no hardware (a bound).

Examples
--------
>>> import decel
>>> from decel.cushions import compare
>>> dev = decel.presets["concrete-2m"].replace(payload_height=0.05, k=15000.0)
>>> fp = footprints(compare(dev.m, [6.0], design_speed=6.0, device=dev))
>>> fp["ideal constant force"].mass is None, fp["crushable pad"].mass > 0.0
(True, True)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from decel.cushions.airbag import Airbag
from decel.cushions.compare import Comparison
from decel.cushions.grounded import Spring
from decel.cushions.pad import Pad
from decel.model.params import DropParams

__all__ = ["Footprint", "footprints", "PAD_DENSITY", "FABRIC_AREAL_DENSITY",
           "SPRING_SHEAR_STRESS", "STEEL_SHEAR_MODULUS", "STEEL_DENSITY", "ACRYLIC_DENSITY"]

PAD_DENSITY = 25.0  # a foam or honeycomb crushing at about 0.1 MPa [kg/m^3]
FABRIC_AREAL_DENSITY = 0.2  # coated nylon of an airbag [kg/m^2]
SPRING_SHEAR_STRESS = 6.0e8  # allowable torsional stress of spring wire [Pa]
STEEL_SHEAR_MODULUS = 7.9e10  # [Pa]
STEEL_DENSITY = 7850.0  # [kg/m^3]
ACRYLIC_DENSITY = 1190.0  # the paper's shell [kg/m^3]


@dataclass(frozen=True)
class Footprint:
    """The estimated mass and volume of one cushion's hardware.

    Attributes
    ----------
    name : str
        The cushion [-].
    mass : float or None
        Its mass [kg]; None where there is no hardware (the ideal bound).
    volume : float or None
        The room it takes [m^3]; None where not estimated.
    reusable : str
        Whether it survives a drop, in words [-].
    basis : str
        How the numbers were estimated [-].
    """

    name: str
    mass: float | None
    volume: float | None
    reusable: str
    basis: str


def footprints(comparison: Comparison) -> dict[str, Footprint]:
    """The mass [kg] and volume [m^3] of every cushion of ``comparison``, as sized there.

    Parameters
    ----------
    comparison : Comparison
        Cushions sized to one design point (:func:`decel.cushions.compare`).

    Returns
    -------
    dict of str to Footprint
        Cushion -> its estimate, in the comparison's order.

    Raises
    ------
    ValueError
        If ``comparison`` is not a :class:`~decel.cushions.compare.Comparison`.
    """
    if not isinstance(comparison, Comparison):
        raise ValueError(f"comparison = {type(comparison).__name__} object: must be a "
                         "decel.cushions.Comparison")
    out = {}
    for name, hw in comparison.hardware.items():
        if isinstance(hw, Pad):
            vol = hw.area * hw.thickness
            out[name] = Footprint(name, PAD_DENSITY * vol, vol, "single use (crushed)",
                                  f"{PAD_DENSITY:g} kg/m^3 foam or honeycomb")
        elif isinstance(hw, Airbag):
            radius = math.sqrt(hw.area / math.pi)
            fabric = 2.0 * hw.area + 2.0 * math.pi * radius * hw.height
            out[name] = Footprint(name, FABRIC_AREAL_DENSITY * fabric, hw.area * hw.height,
                                  "refilled" + (" and re-vented" if hw.vent_area else ""),
                                  f"a cylinder of {FABRIC_AREAL_DENSITY:g} kg/m^2 fabric")
        elif isinstance(hw, DropParams):
            R, h = hw.hull_radius, hw.h_wall
            out[name] = Footprint(name, 4.0 * math.pi * R * R * h * ACRYLIC_DENSITY,
                                  4.0 / 3.0 * math.pi * R**3, "reusable",
                                  f"the shell, R = {R:g} m, h = {1e3 * h:.3g} mm of acrylic "
                                  "(springs not counted); the sphere holds the payload")
        elif isinstance(hw, Spring):
            energy = 0.5 * hw.stiffness * hw.stroke ** 2
            per_volume = SPRING_SHEAR_STRESS**2 / (4.0 * STEEL_SHEAR_MODULUS)
            out[name] = Footprint(name, STEEL_DENSITY * energy / per_volume, None, "reusable",
                                  f"steel wire at {SPRING_SHEAR_STRESS / 1e6:.0f} MPa torsion")
        else:
            out[name] = Footprint(name, None, None, "(an ideal)", "no hardware: the bound")
    return out
