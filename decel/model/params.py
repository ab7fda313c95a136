"""Parameters of one drop: a frozen, keyword-only dataclass with every default in one place.

Variants of a parameter set are made with :func:`dataclasses.replace`; every field is checked
in ``__post_init__`` so a bad value fails where it is made, naming the field and its unit.

The defaults are the energy-balance example of the paper (Fig. "diffgeomfluid12"): a 1 kg
container of contact height 0.15 m holding a 0.5 kg payload on four 1200 N/m springs
(``l0 = l1 = 0.09`` m), thin-shell coefficient ``a`` ("epsilon") 6000 N/m^(1/2), dropped at the
impact speed of a 2 m free fall.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace

from decel import _validate as v
from decel.constants import G
from decel.model.laws import GROUND_LAWS, HULL_SHAPES, SLAM_THEORIES, SUSPENSIONS, WALL_LAWS

__all__ = ["DropParams", "impact_speed", "UNITS", "GROUND_LAWS", "WALL_LAWS", "TABLE_POINTS"]

#: unit of every field of :class:`DropParams`
UNITS = {
    "M": "kg",
    "m": "kg",
    "k": "N/m",
    "l0": "m",
    "l1": "m",
    "L0": "m",
    "a": "N/m^(1/2)",
    "b": "N/m^2",
    "c": "N",
    "e_c": "m",
    "K": "N/m",
    "A": "N s/m",
    "B": "kg/m",
    "Delta": "N",
    "Ba": "kg/m",
    "alpha": "N s/m",
    "delta": "N",
    "V0": "m/s",
    "gap": "m",
    "g": "m/s^2",
    "h_wall": "m",
    "payload_height": "m",
    "k_wall": "N/m",
    "c_wall": "N s/m^2",
    "wall_restitution": "-",
    "liner_thickness": "m",
    "liner_stress": "Pa",
    "liner_area": "m^2",
    "liner_densification": "-",
    "hull_radius": "m",
    "hull_deadrise": "rad",
    "water_density": "kg/m^3",
    "water_drag": "-",
    "water_depth": "m",
    "soil_strength": "Pa",
    "soil_density": "kg/m^3",
    "soil_drag": "-",
    "soil_stiffness": "N/m",
    "soil_lock": "m",
}

_PAYLOAD_STARTS = ("equilibrium", "unloaded")
TABLE_POINTS = 64  # most points of a tabulated ground force curve [-]
_H_DEFAULT = 2.0  # drop height behind the default impact speed [m]


def impact_speed(H: float, g: float = G) -> float:
    """Impact speed [m/s] of a drag-free fall from height ``H`` [m]: ``sqrt(2 g H)``.

    Parameters
    ----------
    H : float
        Fall height [m], >= 0.
    g : float, optional
        Gravitational acceleration [m/s^2], > 0.

    Returns
    -------
    float
        Speed at the end of the fall [m/s], >= 0.

    Raises
    ------
    ValueError
        If ``H`` is negative or ``g`` is not positive (or either is not finite).

    Examples
    --------
    >>> round(impact_speed(2.0), 4)
    6.2642
    """
    H = v.nonnegative("H", H, "m")
    g = v.positive("g", g, "m/s^2")
    return math.sqrt(2.0 * g * H)


@dataclass(frozen=True, kw_only=True)
class DropParams:
    """One drop of the container with its suspended payload (SI units).

    Every field is a keyword-only argument of the constructor and a read-only attribute,
    checked in ``__post_init__`` (ValueError naming the field and its unit). The fields
    fall into three groups, listed below in this order: container and contact (``M`` to
    ``Ba``), payload suspension (``m`` to ``payload``) and initial state (``V0`` to ``g``).
    At least one of the contact stiffnesses ``a``, ``b``, ``K`` must be > 0.

    Attributes
    ----------
    M : float
        Container mass [kg] (without the payload), > 0.
    L0 : float
        Height of the container's centre of mass above its lowest point [m], > 0; contact
        acts while ``0 <= Z <= L0``, with deflection ``e = L0 - Z``.
    a : float
        Coefficient of the thin shell's ``sqrt(e)`` force law (the figures' "epsilon")
        [N/m^(1/2)], >= 0. The paper calls it "Hertz"; Hertz contact goes as ``e^(3/2)``.
    b : float
        Cubic-energy coefficient of phase I [N/m^2], >= 0.
    c : float
        Constant force of phase II [N], >= 0.
    e_c : float
        Critical deflection of the phase I -> II change [m], > 0; ``inf`` for none.
    K : float
        Linear contact stiffness [N/m], >= 0; not in the printed equations, used only to
        read the fitted "K" of the concrete drop (zero by default).
    A : float
        Stokes damping during contact [N s/m], >= 0.
    B : float
        Rayleigh (quadratic) damping during contact [kg/m], >= 0.
    Delta : float
        Coulomb friction force during contact [N], >= 0.
    Ba : float
        Quadratic air drag ``rho C_D pi R^2 / 2`` [kg/m], >= 0, always on.
    m : float
        Payload mass [kg], > 0.
    k : float
        Stiffness of each of the four springs [N/m], > 0.
    l0 : float
        Rest length of each spring [m], > 0.
    l1 : float
        Length of each spring with the payload centred [m], > 0 (``l1 >= l0`` with a
        payload).
    alpha : float
        Viscous damping of the payload motion [N s/m], >= 0.
    delta : float
        Coulomb friction of the payload motion [N], >= 0.
    payload : bool
        ``False`` for an empty container (payload and springs ignored) [-].
    V0 : float
        Downward speed at t = 0 [m/s] (> 0); default the impact speed of a 2 m fall.
    gap : float
        Height of the container's lowest point above ground at t = 0 [m], >= 0; 0 starts at
        impact.
    payload_start : str
        ``"equilibrium"`` (paper: z(0) = z_eq) or ``"unloaded"`` (z(0) = 0, the state after
        a free fall) [-].
    g : float
        Gravitational acceleration [m/s^2], > 0.
    h_wall : float
        Wall thickness of the container at its lowest point [m], in (0, L0): the inner
        bottom is ``h_wall`` above the lowest point, the inner polar radius ``L0 - h_wall``;
        default the printed 4.78 mm.
    payload_height : float
        Vertical size of the payload [m], > 0. Not printed: the default 0.13 m is the
        book's reading of the "square shaped solid box" that the horizontal springs
        (``l1`` = 0.09 m) leave inside the paper's container (0.16 m equatorial radius).
        The rattle space is ``clearance = L0 - h_wall - payload_height / 2`` [m] (must be
        > 0 with a payload): how far the payload's centre can move from the container's
        centre before it strikes the wall (:attr:`clearance`).
    k_wall : float
        Stiffness of the payload-wall contact [N/m], > 0 (consistent variant only): a
        penalty law ``F = k_wall d + c d d'`` in the penetration ``d`` [m]. Default 1e6
        N/m, the order of Reissner's point-load stiffness ``4 E h^2 / (R sqrt(3 (1 -
        nu^2)))`` of the printed shell (R = 0.12 m, h = 4.78 mm) in data-sheet acrylic
        (1.4e6 N/m at E = 3 GPa; :func:`decel.contact.elastic.reissner_stiffness`); the
        printed E = 47.5 MPa gives 2.2e4 N/m, a box striking a stiff liner or a thick wall
        up to about 1e9 N/m.
    c_wall : float
        Hunt-Crossley damping of the payload-wall contact for ``wall_law="hunt-crossley"``
        [N s/m^2], >= 0: the damping force ``c_wall d d'`` vanishes at zero penetration
        (Hunt and Crossley 1975). Default 1e5, the book's earlier value (not printed by the
        paper); unread by the restitution law.
    ground_law : str
        The ground's elastic contact law [-]: ``"shell"`` (default, the paper's energies
        with ``a``, ``K``, ``b``, ``c`` and ``e_c``) or ``"table"`` (the force curve
        ``ground_table``; ``a``, ``b``, ``c``, ``K`` and ``e_c`` are then not read; each
        node of the table is an event, the ``"phase"`` row of the event table, so that no
        step straddles a kink of the force).
    ground_table : tuple of (float, float)
        For ``ground_law="table"``: points ``(e, F)`` of the elastic force ``F`` [N] at
        deflection ``e`` [m], ``e`` strictly increasing from 0, ``F >= 0``, 2 to
        ``TABLE_POINTS`` (64) points; linear between points and beyond the last (its last
        slope); its energy is the exact integral. Empty for the shell law.
    wall_law : str
        The payload-wall contact law [-]: ``"restitution"`` (default):
        ``k_wall d (1 + chi d' / v_in)`` with ``v_in`` the strike's impact speed and
        ``chi`` set by :func:`decel.contact.wall.damping_factor` so that every strike
        returns ``wall_restitution``, whatever its speed (``c_wall`` unread): a wall from a
        measurable coefficient of restitution; or ``"hunt-crossley"``:
        ``k_wall d + c_wall d d'``, the law of the book's earlier editions
        (:data:`decel.contact.wall.BOOK_WALL`; the paper gives none), whose restitution
        falls with the impact speed (0.94 at 1 m/s, 0.71 at 6.2 m/s for the defaults).
    wall_restitution : float
        Coefficient of restitution of a payload-wall strike for ``wall_law="restitution"``
        [-], in [0.05, 1]; default 0.5, the middle of 0.2-0.6 for a rigid box striking a
        polymer wall (Goldsmith 1960, *Impact*, tabulates measured restitutions of
        material pairs); foam liners rebound about 0.45-0.77.
    liner_thickness : float
        For ``wall_law="liner"``: thickness of the crushable liner on the inner wall, top
        and bottom [m], > 0 and below the rattle space (it lies inside it: the payload
        meets it ``liner_thickness`` before the wall); default 10 mm.
    liner_stress : float
        The liner's plateau crush stress [Pa], > 0; default 0.2 MPa (expanded polystyrene
        of about 20-30 kg/m^3 crushes at 0.1-0.3 MPa, paper honeycomb at 0.1-0.9 MPa).
    liner_area : float
        The payload's face on the liner [m^2], > 0; default 0.0169 (the 13 cm box).
    liner_densification : float
        The share of the thickness that crushes at the plateau before the liner densifies
        [-], in (0, 1); default 0.8. Beyond it the crushed liner is solid: elastic with
        ``k_wall``. The liner unloads elastically with ``k_wall``, so a strike on its plateau
        rebounds with restitution ``sigma A / (v sqrt(k_wall m))`` (``v`` the impact speed).
    suspension : str
        The payload's suspension [-] (:data:`decel.model.laws.SUSPENSIONS`): ``"cross"``
        (default, the paper's four springs of stiffness ``k`` each, rest length ``l0``,
        mounted length ``l1``) or ``"linear"`` (one linear spring of stiffness ``k`` [N/m],
        ``f = -k z``; ``l0`` and ``l1`` unread). A linear spring's travel stop is the
        container's wall: the rattle space ``clearance``.
    hull_shape : str
        Shape of the hull's lowest part for the rigid-hull ground laws ``"water"`` and
        ``"soil"`` [-]: ``"sphere"`` (default, radius ``hull_radius``) or ``"cone"``
        (deadrise ``hull_deadrise``, base radius ``hull_radius``).
    hull_radius : float
        Radius of the hull [m], > 0; default 0.12 m, the paper's shell radius R.
    hull_deadrise : float
        A cone's deadrise, the angle between its side and the ground [rad], in (0, pi/2);
        default 20 degrees.
    water_density : float
        For ``ground_law="water"``: density of the water [kg/m^3], > 0; default 1000.
    slam_theory : str
        The wetted radius of the water law [-]: ``"wagner"`` (default; the water piles up:
        ``c^2 = 3 R e`` for a sphere, ``c = (4/pi) e cot(beta)`` for a cone, the axisymmetric
        Wagner condition; Wagner 1932, Chuang 1966)
        or ``"von-karman"`` (the still-water intersection, ``c^2 = 2 R e``, ``c = e
        cot(beta)``; von Karman 1929). The hull is rigid in water (the shell is far stiffer
        than the water's reaction); ``a``, ``b``, ``c``, ``K``, ``e_c`` are not read.
    water_drag : float
        Drag coefficient on the wetted disk, ``(1/2) rho C_d pi c^2 e'^2`` [-], >= 0;
        default 0.5, a sphere's subcritical drag (0.47; Hoerner 1965, *Fluid-Dynamic
        Drag*, ch. 3): it slows the hull once it is wetted and under water, where the
        slam's momentum term no longer acts (during the slam itself it adds little, the
        wetted disk being small).
    water_depth : float
        Depth of the water [m], > 0: the hull's lowest point reaching the floor of the
        pool ends the run (status ``bottomed_out``); default 3 m. The hull may dive below
        the surface (``Z < 0``): the water law holds at any immersion.
    soil_strength : float
        For ``ground_law="soil"``: the static term ``sigma`` of the Poncelet resistance
        ``A (sigma + C rho e'^2 / 2)`` [Pa], > 0; default 0.2 MPa (dry sand at shallow
        depth, 0.1-1 MPa; turf and loam 0.05-0.3 MPa).
    soil_density : float
        The soil's density ``rho`` [kg/m^3], > 0; default 1600 (dry sand).
    soil_drag : float
        The inertial coefficient ``C`` of the Poncelet resistance [-], >= 0; default 1
        (0.5-2 for blunt noses in sand; Allen, Mayfield and Morrison 1957).
    soil_stiffness : float
        Elastic stiffness ``k_s`` of the crater's floor [N/m], > 0: the soil loads and
        unloads elastically below its resistance. Default 2e6, the order of Boussinesq's
        flat-punch stiffness ``2 E* a`` for a 5 cm contact radius on soil of E* = 20 MPa.
    soil_lock : float
        The compaction limit [m], > 0 or ``inf`` (default, none): once the crater is this
        deep the soil beneath is compacted and yields no more (elastic only, ``k_s``). The
        hull may sink below the surface (``Z < 0``); buried a diameter deep
        (``2 hull_radius``) the run ends (status ``bottomed_out``).

    Examples
    --------
    >>> p = DropParams()
    >>> q = replace(p, k=2000.0)
    >>> q.k, p.k
    (2000.0, 1200.0)
    >>> DropParams(M=-1.0)
    Traceback (most recent call last):
    ...
    ValueError: M [kg] = -1.0: must be > 0
    """

    M: float = 1.0
    m: float = 0.5
    k: float = 1200.0
    l0: float = 0.09
    l1: float = 0.09
    L0: float = 0.15
    a: float = 6000.0
    b: float = 0.0
    c: float = 0.0
    e_c: float = math.inf
    K: float = 0.0
    A: float = 80.2
    B: float = 0.0
    Delta: float = 1.13
    Ba: float = 0.0
    alpha: float = 0.5
    delta: float = 8.0
    V0: float = math.sqrt(2.0 * G * _H_DEFAULT)  # impact speed of a 2 m fall [m/s]
    gap: float = 0.0
    payload_start: str = "equilibrium"
    payload: bool = True
    g: float = G
    h_wall: float = 4.78e-3
    payload_height: float = 0.13
    k_wall: float = 1.0e6
    c_wall: float = 1.0e5
    ground_law: str = "shell"
    ground_table: tuple = ()
    wall_law: str = "restitution"
    wall_restitution: float = 0.5
    suspension: str = "cross"
    liner_thickness: float = 0.01
    liner_stress: float = 2.0e5
    liner_area: float = 0.0169
    liner_densification: float = 0.8
    hull_shape: str = "sphere"
    hull_radius: float = 0.12
    hull_deadrise: float = math.radians(20.0)
    water_density: float = 1000.0
    slam_theory: str = "wagner"
    water_drag: float = 0.5
    water_depth: float = 3.0
    soil_strength: float = 2.0e5
    soil_density: float = 1600.0
    soil_drag: float = 1.0
    soil_stiffness: float = 2.0e6
    soil_lock: float = math.inf

    @property
    def clearance(self) -> float:
        """Rattle space [m]: ``L0 - h_wall - payload_height / 2``, the largest ``|z|`` before
        the payload strikes the wall of the undeformed container."""
        return self.L0 - self.h_wall - 0.5 * self.payload_height

    def __post_init__(self) -> None:
        for name in ("M", "m", "k", "l0", "l1", "L0", "V0", "g", "h_wall", "payload_height",
                     "k_wall"):
            v.positive(name, getattr(self, name), UNITS[name])
        for name in ("a", "b", "c", "K", "A", "B", "Delta", "Ba", "alpha", "delta", "gap",
                     "c_wall"):
            v.nonnegative(name, getattr(self, name), UNITS[name])
        v.positive_or_inf("e_c", self.e_c, "m", "no phase II")
        v.choice("ground_law", self.ground_law, GROUND_LAWS)
        v.choice("wall_law", self.wall_law, WALL_LAWS)
        v.choice("suspension", self.suspension, tuple(SUSPENSIONS))
        v.choice("hull_shape", self.hull_shape, HULL_SHAPES)
        v.choice("slam_theory", self.slam_theory, tuple(SLAM_THEORIES))
        for name in ("hull_radius", "water_density", "water_depth", "soil_strength", "soil_density",
                     "soil_stiffness"):
            v.positive(name, getattr(self, name), UNITS[name])
        for name in ("water_drag", "soil_drag"):
            v.nonnegative(name, getattr(self, name), UNITS[name])
        v.in_range("hull_deadrise", self.hull_deadrise, 0.0, 0.5 * math.pi, "rad")
        v.positive_or_inf("soil_lock", self.soil_lock, "m", "no compaction limit")
        for name in ("liner_thickness", "liner_stress", "liner_area"):
            v.positive(name, getattr(self, name), UNITS[name])
        v.in_range("liner_densification", self.liner_densification, 1e-6, 1.0 - 1e-6, "-")
        v.in_range("wall_restitution", self.wall_restitution, 0.05 - 1e-12, 1.0 + 1e-12, "-")
        self._check_table()
        if self.ground_law == "shell" and self.a == 0.0 and self.b == 0.0 and self.K == 0.0:
            raise ValueError("a, b, K: at least one contact stiffness must be > 0")
        if self.payload and self.l1 < self.l0:
            raise ValueError(
                f"l1 [m] = {self.l1!r} < l0 [m] = {self.l0!r}: compressed springs leave the "
                "centred payload without a stable equilibrium; need l1 >= l0"
            )
        if self.h_wall >= self.L0:
            raise ValueError(f"h_wall [m] = {self.h_wall!r}: must be < L0 [m] = {self.L0!r}")
        if self.payload and self.clearance <= 0.0:
            raise ValueError(
                f"payload_height [m] = {self.payload_height!r}: leaves no rattle space "
                f"(clearance L0 - h_wall - payload_height/2 = {self.clearance:.6g} m <= 0)")
        if self.payload and self.wall_law == "liner" and self.liner_thickness >= self.clearance:
            raise ValueError(
                f"liner_thickness [m] = {self.liner_thickness!r}: fills the rattle space "
                f"(clearance {self.clearance:.6g} m); the liner lies inside it, so the payload "
                "would start in the liner")
        v.choice("payload_start", self.payload_start, _PAYLOAD_STARTS)
        if not isinstance(self.payload, bool):
            raise ValueError(f"payload = {self.payload!r}: must be True or False")

    def _check_table(self) -> None:
        table = self.ground_table
        if self.ground_law != "table":
            if table != ():
                raise ValueError(f"ground_table = {table!r}: only read with "
                                 f"ground_law='table' (ground_law = {self.ground_law!r})")
            return
        try:
            pts = [(float(e), float(F)) for e, F in table]
        except (TypeError, ValueError):
            raise ValueError("ground_table: must be pairs (e [m], F [N])") from None
        if not 2 <= len(pts) <= TABLE_POINTS:
            raise ValueError(f"ground_table: {len(pts)} points; need 2 to {TABLE_POINTS}")
        if pts[0][0] != 0.0:
            raise ValueError(f"ground_table e [m] = {pts[0][0]!r}: the first point must be "
                             "at e = 0")
        for (e0, _), (e1, _) in zip(pts, pts[1:]):
            if not math.isfinite(e1) or e1 <= e0:
                raise ValueError(f"ground_table e [m] = {e1!r}: must be finite and "
                                 f"increase strictly (after {e0!r})")
        for e, F in pts:
            if not math.isfinite(F) or F < 0.0:
                raise ValueError(f"ground_table F [N] = {F!r} at e [m] = {e!r}: must be "
                                 "finite and >= 0")
        if pts[-1][1] == 0.0 and pts[-2][1] == 0.0:
            raise ValueError("ground_table F [N]: the curve ends flat at 0; the ground "
                             "would not stop the container")
        object.__setattr__(self, "ground_table", tuple(pts))

    def replace(self, **changes) -> DropParams:
        """``dataclasses.replace`` with a clear error for an unknown field name.

        Parameters
        ----------
        **changes
            New values of fields, by name, each in the unit of that field (:data:`UNITS`).

        Returns
        -------
        DropParams
            A new, checked parameter set; ``self`` is unchanged.

        Raises
        ------
        ValueError
            For an unknown field name, or a new value that fails the checks.
        """
        known = {f.name for f in fields(self)}
        unknown = sorted(set(changes) - known)
        if unknown:
            raise ValueError(f"unknown DropParams field(s) {unknown}; known: {sorted(known)}")
        return replace(self, **changes)
