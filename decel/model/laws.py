"""The drop's contact laws, one family defined in one place.

Every law the engine runs is an entry of :data:`CONTACT_LAWS` (its name, whether it acts
between container and ground or between payload and wall, the fields of
:class:`~decel.model.params.DropParams` it reads, the energy term that holds its elastic
energy and the budget channel of its losses, its source) and a branch of the compiled kernels
below, the only code that knows the laws apart:

- :func:`ground_force` and :func:`ground_energy`: the ground's elastic force [N] and its
  potential [J] at a deflection, for the ``"shell"`` law (the paper's energies) and the
  ``"table"`` law (a tabulated force curve, each node an event of the engine);
- :func:`wall_damping` and :func:`wall_stored`: the damping coefficient ``c`` [N s/m^2] of a
  payload-wall strike, ``F = k_wall d + c d d'``, for the ``"hunt-crossley"`` law (the book's
  earlier constant ``c_wall``) and the ``"restitution"`` law (``c = chi k_wall / v_in`` with
  the strike's impact speed, :mod:`decel.contact.wall`), and the stored energy
  ``k_wall d^2 / 2`` [J].

The payload's suspension is chosen the same way (:data:`SUSPENSIONS`): the paper's cross of
four springs (``"cross"``: ``f(z) = -4 k z (1 - l0 / s)``, ``s = sqrt(z^2 + l1^2)``) or one
linear spring (``"linear"``: ``f(z) = -k z``, ``l0`` and ``l1`` unread), with
:func:`spring_force` and :func:`spring_energy` compiled and :func:`suspension_force`,
:func:`suspension_slope` and :func:`suspension_equilibrium` over arrays; a linear spring's
travel stop is the container's wall (the rattle space).

Adding a law is one entry of :data:`CONTACT_LAWS` (or :data:`SUSPENSIONS`) and its branch in
these kernels (it must
compile under numba); the model (:mod:`decel.model.equations`, :mod:`decel.model.energy`),
the parameter layout and the engine read the laws only through them. A user's own ground
force curve needs no new law: it goes in as a ``"table"``.

Examples
--------
>>> [law.name for law in CONTACT_LAWS if law.role == "wall"]
['hunt-crossley', 'restitution', 'liner']
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from decel._jit import jit
from decel.springs import equilibrium, force, force_derivative

__all__ = ["ContactLaw", "CONTACT_LAWS", "GROUND_LAWS", "WALL_LAWS", "law", "GROUND_SHELL",
           "GROUND_TABLE", "WALL_HUNT_CROSSLEY", "WALL_RESTITUTION", "WALL_LINER",
           "liner_reach", "table_interval",
           "table_force", "ground_force", "ground_energy", "wall_damping", "wall_stored",
           "SUSPENSIONS", "SUSPENSION_CROSS", "SUSPENSION_LINEAR", "spring_force",
           "spring_energy", "suspension_force", "suspension_slope", "suspension_equilibrium"]


@dataclass(frozen=True)
class ContactLaw:
    """One contact law of the drop.

    Attributes
    ----------
    name : str
        Its name, the value of ``DropParams.ground_law`` or ``DropParams.wall_law`` [-].
    role : str
        ``"ground"`` (container on the ground) or ``"wall"`` (payload on the container's
        wall) [-].
    reads : tuple of str
        The fields of :class:`~decel.model.params.DropParams` it reads [-].
    stored : str
        The term of the energy budget that holds its elastic energy
        (:data:`decel.model.energy.ENERGY_PARTS`) [-].
    dissipated : str
        The budget channel of its own losses (:data:`decel.model.energy.DISSIPATION_KEYS`),
        or "" if it has none (the ground's losses are its own damping channels) [-].
    summary : str
        The law in one line [-].
    source : str
        Where it comes from [-].
    """

    name: str
    role: str
    reads: tuple[str, ...]
    stored: str
    dissipated: str
    summary: str
    source: str


#: every contact law of the drop, ground laws first, each id its index within its role
CONTACT_LAWS: tuple[ContactLaw, ...] = (
    ContactLaw("shell", "ground", ("a", "K", "b", "c", "e_c"), "shell", "",
               "a sqrt(e) + K e + b e^2 (phase I), 4 a sqrt(e) + K e + c (phase II)",
               "Lyons et al. (2014) after Pauchard and Rica (1998); decel.contact.printed"),
    ContactLaw("table", "ground", ("ground_table",), "shell", "",
               "piecewise-linear force through (e, F) points, each node an event",
               "any force curve, e.g. decel.contact.elastic.elastic_ground_table"),
    ContactLaw("hunt-crossley", "wall", ("k_wall", "c_wall"), "wall", "wall_damping",
               "k_wall d + c_wall d d' (restitution falls with the impact speed)",
               "Hunt and Crossley (1975); the book's earlier wall (decel.contact.wall)"),
    ContactLaw("restitution", "wall", ("k_wall", "wall_restitution"), "wall", "wall_damping",
               "k_wall d (1 + chi d' / v_in), chi from the restitution e at every speed",
               "Hunt and Crossley's form with chi from the strike's first integral "
               "(decel.contact.wall.damping_factor)"),
    ContactLaw("liner", "wall", ("k_wall", "liner_thickness", "liner_stress", "liner_area",
                                 "liner_densification"), "wall", "wall_damping",
               "a crushable liner: elastic (k_wall) up to the plateau sigma A, crushed at it "
               "(permanently, single use) up to its densification, elastic beyond",
               "rigid-plateau crush of foams and honeycombs (Gibson and Ashby 1997, "
               "Cellular Solids, ch. 5) with elastic unloading"),
)
#: the ground laws' names, in id order
GROUND_LAWS = tuple(x.name for x in CONTACT_LAWS if x.role == "ground")
#: the wall laws' names, in id order
WALL_LAWS = tuple(x.name for x in CONTACT_LAWS if x.role == "wall")

#: the payload's suspensions: name -> (fields read, the force in words)
SUSPENSIONS = {
    "cross": (("k", "l0", "l1"), "the paper's four springs: f = -4 k z (1 - l0 / s), "
              "s = sqrt(z^2 + l1^2)"),
    "linear": (("k",), "one linear spring: f = -k z (k its stiffness)"),
}
SUSPENSION_CROSS = tuple(SUSPENSIONS).index("cross")  # [-]
SUSPENSION_LINEAR = tuple(SUSPENSIONS).index("linear")  # [-]

GROUND_SHELL = GROUND_LAWS.index("shell")  # the paper's shell energies [-]
GROUND_TABLE = GROUND_LAWS.index("table")  # a tabulated force curve [-]
WALL_HUNT_CROSSLEY = WALL_LAWS.index("hunt-crossley")  # k_wall d + c_wall d d' [-]
WALL_RESTITUTION = WALL_LAWS.index("restitution")  # k_wall d (1 + chi d' / v_in) [-]
WALL_LINER = WALL_LAWS.index("liner")  # a crushable liner with elastic unloading [-]


def law(name: str, role: str) -> ContactLaw:
    """The entry of :data:`CONTACT_LAWS` called ``name`` in ``role``.

    Parameters
    ----------
    name : str
        The law's name.
    role : str
        ``"ground"`` or ``"wall"``.

    Returns
    -------
    ContactLaw
        The entry.

    Raises
    ------
    ValueError
        If there is no such law, naming the known ones.

    Examples
    --------
    >>> law("restitution", "wall").dissipated
    'wall_damping'
    """
    for x in CONTACT_LAWS:
        if x.name == name and x.role == role:
            return x
    known = ", ".join(x.name for x in CONTACT_LAWS if x.role == role)
    raise ValueError(f"{role}_law = {name!r}: unknown; known: {known}")


# ----------------------------------------------------------------------------- compiled
@jit()
def table_interval(par, e):
    """The interval of the ground's table that holds deflection ``e`` [m]: ``i`` for
    ``table_e[i-1] <= e < table_e[i]`` (1 to ``table_n - 1``), ``table_n`` beyond the last
    point. The engine keeps it as the mode's ``phase`` (each node is an event, so that no step
    straddles a kink of the force).

    Parameters
    ----------
    par : numpy.record
        The drop's parameter record (:func:`decel.model.layout.param_record`) [SI].
    e : float
        Deflection [m], >= 0.

    Returns
    -------
    int
        The interval [-].
    """
    i = 1
    while i < par.table_n and e >= par.table_e[i]:
        i += 1
    return i


@jit()
def table_force(par, e, interval):
    """Elastic force [N] of the ground's tabulated curve at deflection ``e`` [m] on its
    ``interval`` (:func:`table_interval`): the straight line through the interval's two
    points (beyond the last point, through the last two).

    Parameters
    ----------
    par : numpy.record
        The drop's parameter record (:func:`decel.model.layout.param_record`) [SI].
    e : float
        Deflection [m], >= 0.
    interval : int
        The table's interval, 1 to ``table_n`` [-].

    Returns
    -------
    float
        Elastic force of the ground [N].
    """
    i = min(max(interval, 1), par.table_n - 1) - 1  # the segment's left point
    slope = (par.table_F[i + 1] - par.table_F[i]) / (par.table_e[i + 1] - par.table_e[i])
    return par.table_F[i] + slope * (e - par.table_e[i])


@jit()
def ground_force(par, e, phase):
    """Elastic force [N] of the ground law ``par.ground_law`` at deflection ``e`` [m] in
    ``phase`` (the shell phase, 1 or 2, of ``"shell"``; the table's interval of ``"table"``).

    Parameters
    ----------
    par : numpy.record
        The drop's parameter record (:func:`decel.model.layout.param_record`) [SI].
    e : float
        Deflection ``L0 - Z`` [m], >= 0.
    phase : int
        Shell phase or table interval [-].

    Returns
    -------
    float
        Upward elastic force of the ground on the container [N].
    """
    if par.ground_law == GROUND_TABLE:
        return table_force(par, e, phase)
    r = math.sqrt(e)
    if phase == 1:
        return par.a * r + par.K * e + par.b * e * e
    return 4.0 * par.a * r + par.K * e + par.c


@jit()
def ground_energy(par, e):
    """Elastic energy [J] of the ground law ``par.ground_law`` at deflection ``e`` [m], the
    potential of :func:`ground_force` (for ``"shell"``, phase I up to ``e_c`` and phase II
    beyond, continuous at ``e_c``; for ``"table"``, the exact integral of the
    piecewise-linear force).

    Parameters
    ----------
    par : numpy.record
        The drop's parameter record (:func:`decel.model.layout.param_record`) [SI].
    e : float
        Deflection ``L0 - Z`` [m], >= 0.

    Returns
    -------
    float
        The elastic energy ``U(e)`` [J].
    """
    if par.ground_law == GROUND_TABLE:
        i = min(table_interval(par, e), par.table_n - 1) - 1  # the segment of table_force
        de = e - par.table_e[i]
        slope = (par.table_F[i + 1] - par.table_F[i]) / (par.table_e[i + 1] - par.table_e[i])
        return par.table_U[i] + par.table_F[i] * de + 0.5 * slope * de * de
    a, K, b, c, e_c = par.a, par.K, par.b, par.c, par.e_c
    u1 = 2.0 / 3.0 * a * e**1.5 + 0.5 * K * e * e + b / 3.0 * e**3
    if math.isfinite(e_c) and e > e_c:
        u1c = 2.0 / 3.0 * a * e_c**1.5 + 0.5 * K * e_c * e_c + b / 3.0 * e_c**3
        u2c = 8.0 / 3.0 * a * e_c**1.5 + 0.5 * K * e_c * e_c + c * e_c
        return 8.0 / 3.0 * a * e**1.5 + 0.5 * K * e * e + c * e + u1c - u2c
    return u1


@jit()
def wall_damping(par, strike):
    """Damping coefficient ``c`` [N s/m^2] of the wall law ``par.wall_law`` in the strike
    whose impact speed is ``strike`` [m/s]: the wall force is ``k_wall d + c d d'``.

    Parameters
    ----------
    par : numpy.record
        The drop's parameter record (:func:`decel.model.layout.param_record`) [SI].
    strike : float
        The strike's impact speed [m/s] (``Mode.strike``; 0 out of a strike).

    Returns
    -------
    float
        ``c_wall`` for ``"hunt-crossley"``; ``wall_chi k_wall / strike`` for
        ``"restitution"`` (0 without a strike) [N s/m^2].
    """
    if par.wall_law == WALL_RESTITUTION:  # set by the strike's impact speed
        return par.wall_chi * par.k_wall / strike if strike > 0.0 else 0.0
    return par.c_wall


@jit()
def liner_reach(par, d, crush):
    """How far the payload presses into the wall's surface [m] (> 0 in contact): ``d`` for
    the laws without a liner; for ``"liner"``, into the crushed liner's surface,
    ``d + liner_thickness - crush``.

    Parameters
    ----------
    par : numpy.record
        The drop's parameter record (:func:`decel.model.layout.param_record`) [SI].
    d : float
        Penetration into the container's wall (negative while clear) [m].
    crush : float
        The liner's permanent crush on that side (``State.P_bottom`` / ``P_top``) [m].

    Returns
    -------
    float
        The penetration the wall law acts on [m].
    """
    if par.wall_law == WALL_LINER:
        return d + par.liner_thickness - crush
    return d


@jit()
def wall_stored(par, d):
    """Elastic energy [J] of the wall law at penetration ``d`` [m] (>= 0): ``k_wall d^2 / 2``
    for both wall laws.

    Parameters
    ----------
    par : numpy.record
        The drop's parameter record (:func:`decel.model.layout.param_record`) [SI].
    d : float
        Penetration of the payload into the wall [m], >= 0.

    Returns
    -------
    float
        The stored energy [J].
    """
    return 0.5 * par.k_wall * d * d


@jit()
def spring_force(par, z):
    """The suspension's force on the payload [N] at relative position ``z`` [m]
    (``par.suspension``: the cross of four springs or one linear spring).

    Parameters
    ----------
    par : numpy.record
        The drop's parameter record (:func:`decel.model.layout.param_record`) [SI].
    z : float
        Payload position relative to the container's centre [m].

    Returns
    -------
    float
        ``f(z)`` [N], upward positive.
    """
    if par.suspension == SUSPENSION_LINEAR:
        return -par.k * z
    s = math.sqrt(z * z + par.l1 * par.l1)
    return -4.0 * par.k * z * (s - par.l0) / s


@jit()
def spring_energy(par, z):
    """The suspension's potential [J] at ``z`` [m], zero at ``z = 0``.

    Parameters
    ----------
    par : numpy.record
        The drop's parameter record (:func:`decel.model.layout.param_record`) [SI].
    z : float
        Payload position relative to the container's centre [m].

    Returns
    -------
    float
        ``V(z)`` with ``-dV/dz = f(z)`` [J].
    """
    if par.suspension == SUSPENSION_LINEAR:
        return 0.5 * par.k * z * z
    s = math.sqrt(z * z + par.l1 * par.l1)
    return 2.0 * par.k * ((s - par.l0) ** 2 - (par.l1 - par.l0) ** 2)


# ----------------------------------------------------------------------------- Python face
def suspension_force(p, z):
    """The suspension's force [N] of the drop ``p`` at ``z`` [m] (arrays welcome).

    Parameters
    ----------
    p : DropParams
        The drop (its ``suspension``, ``k`` and, for the cross, ``l0``, ``l1``).
    z : float or array_like
        Payload position relative to the container's centre [m].

    Returns
    -------
    float or numpy.ndarray
        ``f(z)`` [N].

    Examples
    --------
    >>> from decel.model.params import DropParams
    >>> float(suspension_force(DropParams(suspension="linear", k=7800.0), -0.01))
    78.0
    """
    if p.suspension == "linear":
        return -p.k * np.asarray(z, dtype=float)
    return force(z, k=p.k, l0=p.l0, l1=p.l1)


def suspension_slope(p, z):
    """``df/dz`` [N/m] of the drop's suspension at ``z`` [m].

    Parameters
    ----------
    p : DropParams
        The drop.
    z : float or array_like
        Payload position relative to the container's centre [m].

    Returns
    -------
    float or numpy.ndarray
        The force's derivative [N/m] (``-k`` for the linear spring).
    """
    if p.suspension == "linear":
        return np.full_like(np.asarray(z, dtype=float), -p.k)
    return force_derivative(z, k=p.k, l0=p.l0, l1=p.l1)


def suspension_equilibrium(p) -> float:
    """The payload's static equilibrium ``z_eq`` [m] on the drop's suspension:
    ``f(z_eq) = m g``, ``-m g / k`` for the linear spring.

    Parameters
    ----------
    p : DropParams
        The drop.

    Returns
    -------
    float
        ``z_eq`` [m], below the centre (negative).
    """
    if p.suspension == "linear":
        return -p.m * p.g / p.k
    return equilibrium(k=p.k, m=p.m, l0=p.l0, l1=p.l1, g=p.g)
