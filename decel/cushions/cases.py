"""Operating points of aerial delivery and landing, each with its own mass, speed, room and
limit where a source gives them, and what was checked of each source.

A cushion's peak, as force over weight, depends on the touchdown speed and the stroke only
(:mod:`decel.cushions.bounds`): the payload's mass sets the size of its hardware (a pad's
area ``G m g / sigma``), not its peak. So a case with its own mass is compared through the
stroke each kind of cushion needs to meet the case's limit (:func:`stroke_needed`) and the
bound its own room allows.

Every case says where its numbers come from and how far they were checked here
(``checked``): read in the source, read in a report about the source, or quoted from the
issue that asked for the comparison (issue 23) and not found here. No number is invented: a
case without a mass, a room or a limit in its source has None there.

Examples
--------
>>> round(stroke_needed(7.62, 11.0), 3)          # the constant force: v^2 / (2 g (G - 1))
0.296
>>> stroke_needed(7.62, 2.0, exponent=1.0)       # a linear spring can never reach 2
inf
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import MappingProxyType

from decel import _validate as v
from decel.constants import G

__all__ = ["OperatingCase", "OPERATING_CASES", "stroke_needed", "INCH", "FOOT"]

INCH = 0.0254  # [m]
FOOT = 0.3048  # [m]
POUND = 0.45359237  # [kg]


@dataclass(frozen=True, kw_only=True)
class OperatingCase:
    """One operating point.

    Attributes
    ----------
    name : str
        What lands [-].
    speeds : tuple of float
        The touchdown speeds, lowest and highest [m/s] (equal for a single value).
    mass : float or None
        The payload's mass [kg], None if the source gives none.
    g_limit : float or None
        The peak it may see [-], as the source states it (its convention in
        ``convention``), None if it states none.
    stroke : float or None
        The room the source gives the cushion [m], None if it gives none.
    convention : str
        How ``g_limit`` reads: ``"force over weight"``, ``"kinematic"`` or ``"not stated"``
        [-].
    source : str
        Where the numbers come from [-].
    checked : str
        What of the source was read here [-].
    """

    name: str
    speeds: tuple
    mass: float | None
    g_limit: float | None
    stroke: float | None
    convention: str
    source: str
    checked: str

    def __post_init__(self) -> None:
        lo, hi = (v.positive("speeds", x, "m/s") for x in self.speeds)
        if hi < lo:
            raise ValueError(f"speeds [m/s] = {self.speeds!r}: lowest first")
        for name, unit in (("mass", "kg"), ("g_limit", "-"), ("stroke", "m")):
            if getattr(self, name) is not None:
                v.positive(name, getattr(self, name), unit)

    @property
    def speed(self) -> float:
        """The highest touchdown speed, the one to design for [m/s]."""
        return float(self.speeds[1])


#: the operating points of the comparison, in increasing speed
OPERATING_CASES = MappingProxyType({
    "the paper's container": OperatingCase(
        name="the paper's container", speeds=(3.0, 8.0), mass=None, g_limit=None, stroke=None,
        convention="not stated",
        source=("Lyons et al. 2014, sec. 2: terminal velocities of 3-8 m/s under a parachute "
                "for the container sizes of aerial data acquisition"),
        checked="read in the paper's text (its payload is the book's presets')"),
    "small parafoil payloads": OperatingCase(
        name="small parafoil payloads", speeds=(4.1, 4.6), mass=None, g_limit=50.0,
        stroke=None, convention="not stated",
        source="crushable foam under small parafoil payloads, 4.1-4.6 m/s and a 50 g limit",
        checked="quoted from issue 23; no source found and read here"),
    "capsule on land": OperatingCase(
        name="capsule on land", speeds=(25.0 * FOOT, 25.0 * FOOT), mass=7200.0,
        g_limit=None, stroke=None, convention="not stated",
        source=("NASA Langley's simulations (E. Fasanella) of a 7,200 kg capsule landing on "
                "packed sand on six airbags at a 7.62 m/s (25 ft/s) sink speed, as reported "
                "by Flight International, 'NASA develops airbags for emergency on-shore CEV "
                "landings' (2008); 7.62 m/s is also the nominal Orion land landing of the "
                "MIT personal-airbag drop tests"),
        checked=("the speed and the mass read in the Flight International report and the "
                 "test summary; the NASA reports themselves not read")),
    "airbag platform": OperatingCase(
        name="airbag platform", speeds=(28.0 * FOOT, 28.0 * FOOT), mass=None, g_limit=8.0,
        stroke=None, convention="not stated",
        source=("T. F. Patterson, 'Design, fabrication and testing of an airdrop platform "
                "utilizing airbags as shock absorbers', US Army Natick R&D Center, "
                "NATICK/TR-87/042 (1985): 28 ft/s and an 8 g limit"),
        checked=("the report's title, number and date read in its cover page; the 28 ft/s "
                 "and the 8 g quoted from issue 23, not read in the report")),
    "heavy-drop vehicle": OperatingCase(
        name="heavy-drop vehicle", speeds=(28.5 * FOOT, 28.5 * FOOT),
        mass=14_000.0 * POUND, g_limit=None, stroke=5 * 3.0 * INCH,
        convention="not stated",
        source=("an M1151A1 HMMWV of 14,000 lb rigged for heavy drop: four 3-inch layers of "
                "paper honeycomb crushed in a normal landing, five (and the 9-inch stroke of "
                "its suspension) in a worst-case 28.5 ft/s impact (Car and Driver, on the US "
                "Army's heavy-drop rigging, 2017); the stroke here is the five layers"),
        checked=("read in a blog post quoting the magazine; the rigging manual not read; "
                 "the layers' usable crush not given, so the stroke is their thickness")),
})


def stroke_needed(speed: float, g_limit: float, *, exponent: float = 0.0, g: float = G
                  ) -> float:
    """The stroke [m] a cushion needs to stop a payload touching down at ``speed`` with a
    peak of ``g_limit`` (force over weight): the constant force (``exponent`` 0)
    ``v^2 / (2 g (G - 1))``, a spring ``F = c x^n`` sized to it
    ``v^2 / (2 g (G / (n + 1) - 1))`` (the inverse of :func:`decel.cushions.power_spring`).

    Parameters
    ----------
    speed : float
        Touchdown speed [m/s], > 0.
    g_limit : float
        The allowed peak, force over weight [-], > 0.
    exponent : float, optional
        0 (default) for the constant force, ``n`` > 0 for a spring ``c x^n``.
    g : float, optional
        Gravity [m/s^2].

    Returns
    -------
    float
        The stroke [m]; ``inf`` when no stroke suffices (a limit at or below ``n + 1``: the
        payload's own weight on a spring sized to stop it doubles at the end).
    """
    u = v.positive("speed", speed, "m/s")
    limit = v.positive("g_limit", g_limit, "-")
    n = v.nonnegative("exponent", exponent, "-")
    g = v.positive("g", g, "m/s^2")
    excess = limit / (n + 1.0) - 1.0
    return math.inf if excess <= 0.0 else u * u / (2.0 * g * excess)
