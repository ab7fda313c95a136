"""Ground models (concrete, grass, sand, water): the reading and its mapping onto a drop.

The paper gives no parameters for any ground: every model here is the project's own
reading, stated below; it is calibrated in the open in :mod:`decel.paper.grounds.calibration`.

Reading (one :class:`Ground` per surface, acting on a base :class:`~decel.model.params.DropParams`)
    ``stiffness_scale`` s [-] multiplies the whole contact law, ``a, b, c, K -> s a, s b,
    s c, s K``: a compliant ground in series with the container, which is exact for each
    power-law term of the contact force when the ground's own law has the same power (two
    springs ``F = k1 x^p`` and ``F = k2 x^p`` in series give ``F = s k1 x^p`` with
    ``s = (1 + (k1 / k2)^(1/p))^(-p)``) and an approximation otherwise. ``damping`` [N s/m]
    is added to the contact's Stokes term ``A`` (losses in the ground: soil, roots, grains);
    ``drag`` [kg/m] is added to the Rayleigh term ``B`` of the contact force ``-B Z'|Z'|``.
    Concrete, grass and sand are read as (s, damping); water as (s, drag): a hydrodynamic
    force ``(1/2) rho_w C pi R^2 Z'^2`` while the container is immersed (``0 <= Z <= L0``;
    its implied coefficient ``C`` is :func:`drag_coefficient`), with the scaled shell law
    standing for the (weak) buoyancy and shell. Deeper than ``L0`` the model stops (a drop
    that "bottoms out" has no peak, see :func:`decel.paper.grounds.tables.peaks`).

Grounds with physics (issue 21): :class:`WaterGround` puts the drop on the ``"water"`` law of
:mod:`decel.model.laws` (a rigid hull entering water: added mass, slam, buoyancy, drag; no
parameter fitted), :class:`SoilGround` on the ``"soil"`` law (Poncelet penetration with a
crater and a compaction limit; its strength and floor stiffness fitted to the paper's table,
its density and inertial coefficient from the literature, :data:`SOILS`), and
:class:`TableGround` on the user's own force curve (``"table"``, e.g. from a function,
:meth:`TableGround.from_function`). :func:`physical_ground` gives the four grounds of the
paper read this way (:data:`PHYSICAL_CALIBRATED`, fitted by
:func:`decel.paper.grounds.physical.calibrate_physical`). On water and soil the hull is rigid
(the shell is far stiffer than either), so the base's contact law and its contact damping
``A``, ``B``, ``Delta`` are not used there.

The paper's tables, the calibration to them and its base drop
(:func:`decel.paper.grounds.default_base`) are in :mod:`decel.paper.grounds`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

from decel import _validate as v
from decel.model.laws import SLAM_THEORIES
from decel.model.params import TABLE_POINTS, DropParams

__all__ = ["Ground", "GroundReading", "GROUNDS", "CALIBRATED", "ground",
           "on_ground", "drag_coefficient", "series_scale", "WaterGround", "SoilGround",
           "TableGround", "SoilProperties", "SOILS", "PHYSICAL_CALIBRATED", "physical_ground",
           "AnyGround"]

RHO_WATER = 1000.0  # density of water [kg/m^3]


@dataclass(frozen=True)
class GroundReading:
    """How one surface is read: the parameter fitted beside the stiffness scale, and why.

    Attributes
    ----------
    loss : str
        The loss parameter of :class:`Ground` fitted beside the stiffness scale:
        ``"damping"`` (Stokes, added to ``A`` [N s/m]) or ``"drag"`` (Rayleigh, added to
        ``B`` [kg/m]).
    note : str
        The reading of the surface, in words.
    fitted : bool
        True (default) if the ground's parameters are fitted in the calibration; False for
        the base's own ground (the identity).
    """

    loss: str  # "damping" (Stokes, N s/m) or "drag" (Rayleigh, kg/m)
    note: str
    fitted: bool = True  # False: the base's own ground (the identity)


#: the known grounds, in the column order of the paper's tables
GROUNDS: Mapping[str, GroundReading] = MappingProxyType({
    "concrete": GroundReading("damping", "the base's own ground (the base is the 2 m drop on "
                              "concrete): s = 1, no added loss; the reference of the fit",
                              fitted=False),
    "grass": GroundReading("damping", "a soft top layer: softer contact, viscous losses of "
                           "turf and soil"),
    "sand": GroundReading("damping", "a granular bed: softer contact, viscous (grain) losses"),
    "water": GroundReading("drag", "hydrodynamic drag (1/2) rho C pi R^2 Z'^2 while immersed; "
                           "the scaled contact law stands for buoyancy and the shell"),
})

#: output of ``calibrate()`` (``python -m decel.paper.grounds`` prints it); tests/test_ground.py
#: re-runs the calibration and checks it still agrees. Calibrated on the admissible
#: consistent model (non-adhesive ground, payload wall stop), 2026-12-16; before it (adhesive
#: ground, no stop) the fit was grass 10 / 475.409, sand 0.019326 / 500, water 0.0720511 /
#: drag 79.8213. Water's drag now sits at its upper bound (500). Refitted 2026-12-24 for the
#: restitution wall law (e = 0.5; with the book's earlier Hunt-Crossley wall it was grass
#: 7.77269 / 303.183, sand 7.75855 / 271.888, water 0.568956 / drag 500).
CALIBRATED: Mapping[str, Mapping[str, float]] = MappingProxyType({
    "concrete": {"stiffness_scale": 1.0, "damping": 0.0, "drag": 0.0},
    "grass": {"stiffness_scale": 8.02431, "damping": 310.653, "drag": 0.0},
    "sand": {"stiffness_scale": 7.76476, "damping": 263.755, "drag": 0.0},
    "water": {"stiffness_scale": 0.527765, "damping": 0.0, "drag": 500.0},
})


def _known(name: str) -> str:
    if name not in GROUNDS:
        raise ValueError(f"ground {name!r}: unknown; known grounds: {', '.join(GROUNDS)}")
    return name


@dataclass(frozen=True, kw_only=True)
class Ground:
    """One ground: its name (one of :data:`GROUNDS`) and its three parameters.

    stiffness_scale : factor s on the contact law a, b, c, K [-] (> 0; 1 = the base).
    damping : Stokes damping added to ``A`` [N s/m]; drag : Rayleigh drag added to ``B`` [kg/m].

    Attributes
    ----------
    name : str
        The surface [-]: one of the paper's :data:`GROUNDS` (``"concrete"``, ``"grass"``,
        ``"sand"``, ``"water"``, calibrated by :func:`ground`) or any other name of the
        user's own ground (a fifth works like the four).
    stiffness_scale : float
        Factor s on the contact law ``a, b, c, K`` [-], > 0; default 1 (the base's law).
    damping : float
        Stokes damping added to the contact's ``A`` [N s/m], >= 0; default 0.
    drag : float
        Rayleigh drag added to the contact's ``B`` [kg/m], >= 0; default 0.

    Raises
    ------
    ValueError
        For an empty ``name`` or a parameter out of its range.

    Examples
    --------
    >>> Ground(name="sand", stiffness_scale=0.5).damping
    0.0
    >>> Ground(name="mud", stiffness_scale=0.2, damping=300.0).name   # the user's own ground
    'mud'
    >>> Ground(name="")
    Traceback (most recent call last):
    ...
    ValueError: name = '': a ground needs a name
    """

    name: str
    stiffness_scale: float = 1.0
    damping: float = 0.0
    drag: float = 0.0

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name.strip():
            raise ValueError(f"name = {self.name!r}: a ground needs a name")
        v.positive("stiffness_scale", self.stiffness_scale, "-")
        v.nonnegative("damping", self.damping, "N s/m")
        v.nonnegative("drag", self.drag, "kg/m")



@dataclass(frozen=True, kw_only=True)
class WaterGround:
    """Water, on the ``"water"`` ground law: the hull enters it rigid, with the added mass
    and slam of its wetted radius, buoyancy and drag (:mod:`decel.model.laws`). Nothing is
    fitted: the law's parameters are the water's and the hull's (``hull_shape``,
    ``hull_radius``, ``hull_deadrise`` of the drop).

    Attributes
    ----------
    name : str
        The surface's name [-]; default ``"water"``.
    density : float
        Water's density [kg/m^3], > 0; default 1000.
    slam_theory : str
        ``"wagner"`` (default) or ``"von-karman"`` [-].
    drag_coefficient : float
        Drag coefficient on the wetted disk [-], >= 0; default 0.5.
    depth : float
        Depth of the water [m], > 0; default 3.

    Examples
    --------
    >>> q = on_ground(DropParams(), WaterGround())
    >>> q.ground_law, q.A, q.water_drag
    ('water', 0.0, 0.5)
    """

    name: str = "water"
    density: float = 1000.0
    slam_theory: str = "wagner"
    drag_coefficient: float = 0.5
    depth: float = 3.0

    def __post_init__(self) -> None:
        _named(self.name)
        v.positive("density", self.density, "kg/m^3")
        v.choice("slam_theory", self.slam_theory, tuple(SLAM_THEORIES))
        v.nonnegative("drag_coefficient", self.drag_coefficient, "-")
        v.positive("depth", self.depth, "m")


@dataclass(frozen=True, kw_only=True)
class SoilProperties:
    """What the literature gives of a soil: its density and the inertial coefficient of its
    Poncelet resistance (the strength and the floor's stiffness are fitted).

    Attributes
    ----------
    density : float
        Bulk density [kg/m^3], > 0.
    drag : float
        Inertial coefficient ``C`` of ``A (sigma + C rho v^2 / 2)`` [-], >= 0.
    source : str
        Where the values come from [-].
    """

    density: float
    drag: float
    source: str


#: the soils of the paper's tables: density and Poncelet inertial coefficient, as published
SOILS: Mapping[str, SoilProperties] = MappingProxyType({
    "grass": SoilProperties(density=1300.0, drag=1.0, source=(
        "turf on loamy topsoil: bulk density 1.1-1.4 g/cm^3 (USDA NRCS Soil Quality "
        "Indicators, Bulk Density, 2008); C about 1 for a blunt nose (Allen, Mayfield and "
        "Morrison 1957)")),
    "sand": SoilProperties(density=1600.0, drag=1.0, source=(
        "dry sand: bulk density 1.5-1.7 g/cm^3; C = 0.5-2 for blunt noses in sand (Allen, "
        "Mayfield and Morrison 1957, J. Appl. Phys. 28, 370)")),
})


@dataclass(frozen=True, kw_only=True)
class SoilGround:
    """A soil, on the ``"soil"`` ground law: Poncelet resistance ``A(P) (sigma + C rho v^2
    / 2)`` on the crater's projected area, an elastic floor ``k_s``, a permanent crater and
    a compaction limit (:mod:`decel.model.laws`).

    Attributes
    ----------
    name : str
        The surface [-].
    strength : float
        Static resistance ``sigma`` [Pa], > 0.
    stiffness : float
        Elastic stiffness of the crater's floor ``k_s`` [N/m], > 0.
    density : float
        Bulk density ``rho`` [kg/m^3], > 0.
    drag : float
        Inertial coefficient ``C`` [-], >= 0.
    lock : float
        Compaction limit [m], > 0 or ``inf`` (default, none).

    Examples
    --------
    >>> g = SoilGround(name="sand", strength=1e5, stiffness=1e6, density=1600.0, drag=1.0)
    >>> on_ground(DropParams(), g).ground_law
    'soil'
    """

    name: str
    strength: float
    stiffness: float
    density: float
    drag: float
    lock: float = math.inf

    def __post_init__(self) -> None:
        _named(self.name)
        v.positive("strength", self.strength, "Pa")
        v.positive("stiffness", self.stiffness, "N/m")
        v.positive("density", self.density, "kg/m^3")
        v.nonnegative("drag", self.drag, "-")
        v.positive_or_inf("lock", self.lock, "m", "no compaction limit")


@dataclass(frozen=True, kw_only=True)
class TableGround:
    """The user's own ground: an elastic force curve (the ``"table"`` law, each node an
    event) and the losses added to the contact's ``A`` and ``B``.

    Attributes
    ----------
    name : str
        The surface [-].
    table : tuple of (float, float)
        Points ``(e [m], F [N])`` of the elastic force, ``e`` strictly increasing from 0,
        ``F >= 0`` (checked by :class:`~decel.model.params.DropParams`).
    damping : float
        Stokes damping added to ``A`` [N s/m], >= 0; default 0.
    drag : float
        Rayleigh drag added to ``B`` [kg/m], >= 0; default 0.

    Examples
    --------
    A mud whose force grows as the cube of the deflection, with some damping:

    >>> mud = TableGround.from_function("mud", lambda e: 4e7 * e**3, e_max=0.05,
    ...                                 points=16, damping=150.0)
    >>> q = on_ground(DropParams(), mud)
    >>> q.ground_law, len(q.ground_table), q.A
    ('table', 16, 230.2)
    """

    name: str
    table: tuple
    damping: float = 0.0
    drag: float = 0.0

    def __post_init__(self) -> None:
        _named(self.name)
        v.nonnegative("damping", self.damping, "N s/m")
        v.nonnegative("drag", self.drag, "kg/m")
        DropParams(ground_law="table", ground_table=self.table)  # the table's own checks

    @classmethod
    def from_function(cls, name: str, force, *, e_max: float, points: int = 32,
                      damping: float = 0.0, drag: float = 0.0) -> TableGround:
        """A ground from the user's function ``force(e)`` [N] of the deflection ``e`` [m],
        sampled at ``points`` deflections from 0 to ``e_max`` (linear in between and
        beyond, its last slope).

        Parameters
        ----------
        name : str
            The surface [-].
        force : callable
            ``force(e) -> F`` [N], finite and >= 0 on ``[0, e_max]``.
        e_max : float
            Largest sampled deflection [m], > 0.
        points : int, optional
            Number of points [-], 2 to ``TABLE_POINTS`` (64); default 32.
        damping, drag : float, optional
            Stokes damping [N s/m] and Rayleigh drag [kg/m] added to the contact's.

        Returns
        -------
        TableGround
            The ground.

        Raises
        ------
        ValueError
            For ``e_max`` not > 0, ``points`` out of range, or a force that is not finite
            and >= 0 (naming the deflection).
        """
        e_max = v.positive("e_max", e_max, "m")
        if not isinstance(points, int) or not 2 <= points <= TABLE_POINTS:
            raise ValueError(f"points = {points!r}: must be an integer from 2 to "
                             f"{TABLE_POINTS}")
        table = []
        for e in (e_max * i / (points - 1) for i in range(points)):
            F = float(force(e))
            if not math.isfinite(F) or F < 0.0:
                raise ValueError(f"force({e!r} m) = {F!r} N: must be finite and >= 0")
            table.append((e, F))
        return cls(name=name, table=tuple(table), damping=damping, drag=drag)


#: any ground :func:`on_ground` takes
AnyGround = Ground | WaterGround | SoilGround | TableGround


def _named(name) -> None:
    if not isinstance(name, str) or not name.strip():
        raise ValueError(f"name = {name!r}: a ground needs a name")


def on_ground(params: DropParams, ground: AnyGround) -> DropParams:
    """The drop ``params`` on ``ground``: for a :class:`Ground` (the scaled reading) ``a, b, c,
    K`` times s, ``A + damping``, ``B + drag``; for a :class:`WaterGround` or
    :class:`SoilGround` the ground law and its parameters, with the contact's ``A``, ``B``,
    ``Delta`` set to 0 (the rigid hull's losses are the law's own); for a
    :class:`TableGround` its force curve and its added losses.

    Parameters
    ----------
    params : DropParams
        The base drop (its contact law is the base's ground).
    ground : Ground, WaterGround, SoilGround or TableGround
        The ground to put it on.

    Returns
    -------
    DropParams
        A copy of ``params`` with ``a`` [N/m^(1/2)], ``b`` [N/m^2], ``c`` [N], ``K``
        [N/m] and the forces of a ``ground_table`` [N] times ``ground.stiffness_scale``,
        ``A + ground.damping`` [N s/m] and
        ``B + ground.drag`` [kg/m]; every other field unchanged.

    Raises
    ------
    ValueError
        If ``params`` is not a :class:`~decel.model.params.DropParams` or ``ground`` not a
        :class:`Ground`.

    Examples
    --------
    >>> p = DropParams(K=1000.0, A=2.0)
    >>> q = on_ground(p, Ground(name="grass", stiffness_scale=0.5, damping=3.0))
    >>> q.a, q.K, q.A, q.B
    (3000.0, 500.0, 5.0, 0.0)
    """
    if not isinstance(params, DropParams):
        raise ValueError(f"params = {params!r}: must be a decel.DropParams")
    rigid = dict(A=0.0, B=0.0, Delta=0.0, ground_table=())  # the hull's contact losses
    if isinstance(ground, WaterGround):
        return params.replace(ground_law="water", water_density=ground.density,
                              slam_theory=ground.slam_theory,
                              water_drag=ground.drag_coefficient, water_depth=ground.depth,
                              **rigid)
    if isinstance(ground, SoilGround):
        return params.replace(ground_law="soil", soil_strength=ground.strength,
                              soil_stiffness=ground.stiffness, soil_density=ground.density,
                              soil_drag=ground.drag, soil_lock=ground.lock, **rigid)
    if isinstance(ground, TableGround):
        return params.replace(ground_law="table", ground_table=ground.table,
                              A=params.A + ground.damping, B=params.B + ground.drag)
    if not isinstance(ground, Ground):
        raise ValueError(f"ground = {ground!r}: must be a decel.analysis.ground.Ground, "
                         "WaterGround, SoilGround or TableGround (see ground(), "
                         "physical_ground())")
    s = ground.stiffness_scale
    table = tuple((e, s * F) for e, F in params.ground_table)  # a tabulated ground's forces
    return params.replace(a=s * params.a, b=s * params.b, c=s * params.c, K=s * params.K,
                          A=params.A + ground.damping, B=params.B + ground.drag,
                          ground_table=table)


def ground(name: str) -> Ground:
    """The calibrated ground ``name`` (from :data:`CALIBRATED`, the committed fit).

    Parameters
    ----------
    name : str
        One of :data:`GROUNDS`.

    Returns
    -------
    Ground
        ``Ground(name=name, **CALIBRATED[name])``: stiffness scale [-], damping [N s/m] and
        drag [kg/m] of the committed calibration.

    Raises
    ------
    ValueError
        For an unknown ``name``, or one that has no entry in :data:`CALIBRATED`.

    Examples
    --------
    >>> ground("water").name
    'water'
    """
    _known(name)
    if name not in CALIBRATED:
        raise ValueError(f"ground {name!r}: not calibrated; run python -m decel.paper.grounds")
    return Ground(name=name, **CALIBRATED[name])


def series_scale(*, k_container: float, k_ground: float, p: float) -> float:
    """Scale s [-] of two power-law springs ``F = k x^p`` in series (container, then ground).

    ``x = (F / k1)^(1/p) + (F / k2)^(1/p)`` gives ``F = s k1 x^p`` with
    ``s = (1 + (k1 / k2)^(1/p))^(-p)``: the exact reading of :attr:`Ground.stiffness_scale`
    for one power-law term. Units of ``k``: N/m^p (both alike); ``p`` > 0 [-].

    Parameters
    ----------
    k_container : float
        Coefficient ``k1`` of the container's law [N/m^p], > 0.
    k_ground : float
        Coefficient ``k2`` of the ground's law [N/m^p] (same unit as ``k_container``), > 0.
    p : float
        Power of the deflection in both laws [-], > 0.

    Returns
    -------
    float
        The scale ``s = (1 + (k1 / k2)^(1/p))^(-p)`` [-], in (0, 1).

    Raises
    ------
    ValueError
        If an argument is not > 0.

    Examples
    --------
    >>> series_scale(k_container=1.0, k_ground=1.0, p=1.0)    # two equal linear springs
    0.5
    """
    k1 = v.positive("k_container", k_container, "N/m^p")
    k2 = v.positive("k_ground", k_ground, "N/m^p")
    p = v.positive("p", p, "-")
    return float((1.0 + (k1 / k2) ** (1.0 / p)) ** (-p))


def drag_coefficient(drag: float, *, R: float) -> float:
    """Coefficient ``C = 2 B / (rho_w pi R^2)`` [-] of a drag ``B`` [kg/m] on a sphere ``R`` [m].

    Parameters
    ----------
    drag : float
        The drag ``B`` of the force ``-B Z'|Z'|`` [kg/m], >= 0 (e.g. :attr:`Ground.drag`).
    R : float
        Radius of the sphere [m], > 0.

    Returns
    -------
    float
        The drag coefficient ``C`` [-], with ``rho_w`` = ``RHO_WATER`` = 1000 kg/m^3.

    Raises
    ------
    ValueError
        If ``drag`` is negative or ``R`` not > 0.

    Examples
    --------
    >>> round(drag_coefficient(0.5 * RHO_WATER * math.pi * 0.1**2, R=0.1), 12)
    1.0
    """
    drag = v.nonnegative("drag", drag, "kg/m")
    R = v.positive("R", R, "m")
    return 2.0 * drag / (RHO_WATER * math.pi * R * R)


#: the soils' strength [Pa] and floor stiffness [N/m] fitted by
#: :func:`decel.paper.grounds.physical.calibrate_physical` (``python -m
#: decel.paper.grounds --physical`` prints it); tests/test_ground.py re-runs the fit.
#: Fitted 2026-12-24 on the consistent model with the restitution wall (e = 0.5); the
#: sand's floor stiffness sits at the lower bound of the search (PhysicalCalibration.at_bound).
PHYSICAL_CALIBRATED: Mapping[str, Mapping[str, float]] = MappingProxyType({
    "grass": {"strength": 36016.4, "stiffness": 42025.8},
    "sand": {"strength": 21980.9, "stiffness": 30000.0},
})


def physical_ground(name: str) -> AnyGround:
    """The paper's ground ``name`` read with physics: concrete is the base's own contact
    law on a rigid plane (the identity :class:`Ground`), grass and sand
    :class:`SoilGround` (:data:`SOILS`, with :data:`PHYSICAL_CALIBRATED`), water a
    :class:`WaterGround` (nothing fitted).

    Parameters
    ----------
    name : str
        One of :data:`GROUNDS`.

    Returns
    -------
    Ground, SoilGround or WaterGround
        The ground.

    Raises
    ------
    ValueError
        For an unknown ``name``.

    Examples
    --------
    >>> type(physical_ground("water")).__name__, physical_ground("sand").density
    ('WaterGround', 1600.0)
    """
    _known(name)
    if name == "water":
        return WaterGround()
    if name in SOILS:
        s = SOILS[name]
        return SoilGround(name=name, density=s.density, drag=s.drag,
                          **PHYSICAL_CALIBRATED[name])
    return Ground(name=name)
