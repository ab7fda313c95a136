"""The events of the coupled model: the guards of a mode and the switch at each event.

The model (:mod:`decel.model.equations`) is smooth between events. :class:`Switcher` gives,
for the current :class:`~decel.model.equations.Mode`, the guard functions (positive while the
segment is valid, crossing zero from above ends it) and the new mode when one fires (stick or
slide at a turn, from the holding force [N] against ``Delta`` or ``delta`` [N]), as listed
in :data:`EVENT_TABLE`.

The solvers (:func:`decel.simulate`, :func:`decel.sweep`) stop exactly at each event and
restart in the new mode, so no step straddles a kink of the right-hand side.
"""

from __future__ import annotations

import math
from typing import NamedTuple

from decel.model.equations import Mode, forces, wall_penetration
from decel.model.params import DropParams

__all__ = ["Switcher", "sign", "EventRow", "EVENT_TABLE", "EVENT_KINDS", "LIFT_DEFLECTION"]



class EventRow(NamedTuple):
    """One row of the event table: the event's name, its guard and the switch it makes.

    Attributes
    ----------
    kind : str
        The event's name, e.g. ``"touch"`` or ``"Z-turn"`` [-].
    guard : str
        The guard, positive while the segment is valid, and the modes that have it [-];
        its value is a length [m], a velocity [m/s] or a force margin [N].
    switch : str
        What happens when the guard reaches zero [-].
    """

    kind: str
    guard: str
    switch: str


#: the event table: every event of the model, its guard (positive while the segment is
#: valid) and the switch when the guard reaches zero
EVENT_TABLE: tuple[EventRow, ...] = (
    EventRow("touch", "Z - L0 (airborne)", "contact on, phase I"),
    EventRow("lift", "L0 - Z (contact)", "contact off"),
    EventRow("bottom", "Z (contact)", "error: the deflection reached L0"),
    EventRow("phase", "e_c - e (phase I) / e - e_c (phase II)", "phase II / phase I"),
    EventRow("Z-turn", "sZ Zd (container sliding)",
             "stick if the holding force <= Delta, else slide back"),
    EventRow("Z-release", "Delta - |phi_Z| (container stuck)", "slide along the net force"),
    EventRow("z-turn", "sz zd (payload sliding)", "as Z-turn, with delta"),
    EventRow("z-release", "delta - |phi_z| (payload stuck)", "as Z-release"),
    EventRow("release", "N (contact, ground pushing; consistent)",
             "the container leaves the ground inside its contact range (no ground force)"),
    EventRow("regrip", "-N for the geometric deflection (contact, off the ground)",
             "the ground pushes again"),
    EventRow("wall", "-d_bottom, -d_top (payload clear of the walls; consistent)",
             "the payload strikes the wall (penalty contact on)"),
    EventRow("wall-off", "d (payload against a wall)", "the payload leaves the wall"),
    EventRow("crush", "2 clearance - e (contact, with a payload; consistent)",
             "error: the deflection closed the rattle space (the floor reached the payload "
             "held at the top wall)"),
)
#: a ``release`` found within this fraction of L0 of zero deflection is the plain ``lift`` it
#: coincides with (both guards vanish at e = 0 when the ground's damping vanishes) [-]
LIFT_DEFLECTION = 1e-12
#: a ``regrip`` whose container moves slower than this fraction of ``V0`` happens at rest:
#: it is a turn as well (stick or slide by the holding force, ``Switcher.container_turn``),
#: since the direction of the friction at the regrip is not given by a velocity of ~1e-16
#: m/s [-]
REGRIP_AT_REST = 1e-6
#: the event kinds, in the order of :data:`EVENT_TABLE`
EVENT_KINDS = tuple(row.kind for row in EVENT_TABLE)


def sign(x: float) -> int:
    """+1 for ``x > 0``, else -1 (zero counts as negative: the sign of a sliding direction).

    Parameters
    ----------
    x : float
        A velocity [m/s] or force [N]; any unit.

    Returns
    -------
    int
        +1 or -1 [-].
    """
    return 1 if x > 0.0 else -1


def direction(v: float, current: int) -> int:
    """The sliding direction of velocity ``v``: its sign, or ``current`` when ``v`` is
    exactly 0 (a turn has just set it to zero: the direction the turn chose holds).

    Parameters
    ----------
    v : float
        A velocity [m/s].
    current : int
        The mode's direction, +1 or -1 [-].

    Returns
    -------
    int
        +1 or -1 [-].
    """
    if v > 0.0:
        return 1
    if v < 0.0:
        return -1
    return current


class Switcher:
    """Guards of a mode and the decisions at its events (kept out of the pure model).

    Parameters
    ----------
    p : DropParams
        The drop.
    variant : str
        ``"paper"`` or ``"consistent"`` (:mod:`decel.model.equations`) [-].

    Attributes
    ----------
    p : DropParams
        The drop.
    variant : str
        The model variant [-].
    """

    def __init__(self, p: DropParams, variant: str):
        self.p, self.variant = p, variant

    def container_turn(self, y, mode: Mode) -> int:
        """New ``sZ`` when the container's velocity reaches zero (``y[1] == 0``).

        In contact with ``Delta > 0``: 0 (stick) if the force that holds it is at most
        ``Delta``, else the direction the net force drives it. Otherwise the sign of its
        acceleration (``-mode.sZ`` if that is exactly zero).

        Parameters
        ----------
        y : sequence of float
            The state at the turn [m, m/s, m, m/s, ...].
        mode : Mode
            The mode before the turn.

        Returns
        -------
        int
            +1, -1 or 0 (stuck) [-].
        """
        p = self.p
        if mode.contact and mode.grip and p.Delta > 0.0:
            held = forces(y, p, mode._replace(sZ=0), self.variant).phi_Z
            return 0 if abs(held) <= p.Delta else -sign(held)
        acc = forces(y, p, mode._replace(sZ=1), self.variant).Zdd
        return sign(acc) if acc != 0.0 else -mode.sZ

    def payload_turn(self, y, mode: Mode) -> int:
        """New ``sz`` when the payload's relative velocity reaches zero (``y[3] == 0``).

        With ``delta > 0``: 0 (stick) if the force that holds it is at most ``delta``, else
        the direction the net force drives it. Otherwise the sign of its relative
        acceleration (``-mode.sz`` if that is exactly zero); always 1 without a payload.

        Parameters
        ----------
        y : sequence of float
            The state at the turn [m, m/s, m, m/s, ...].
        mode : Mode
            The mode before the turn.

        Returns
        -------
        int
            +1, -1 or 0 (stuck) [-].
        """
        p = self.p
        if not p.payload:
            return 1
        if p.delta > 0.0:
            held = forces(y, p, mode._replace(sz=0), self.variant).phi_z
            return 0 if abs(held) <= p.delta else -sign(held)
        acc = forces(y, p, mode._replace(sz=1), self.variant).zdd
        return sign(acc) if acc != 0.0 else -mode.sz

    def guards(self, mode: Mode):
        """The guards of ``mode``, as listed in :data:`EVENT_TABLE`.

        Parameters
        ----------
        mode : Mode
            The current mode.

        Returns
        -------
        list of (str, callable)
            ``(kind, g)`` pairs; ``g(y)`` of a state ``y`` is positive while the segment is
            valid, in [m] (``touch``, ``lift``, ``bottom``, ``phase``), [m/s] (``Z-turn``,
            ``z-turn``) or [N] (``Z-release``, ``z-release``).
        """
        p, var = self.p, self.variant
        out = []
        if mode.contact:
            out.append(("lift", lambda y: p.L0 - y[0]))
            out.append(("bottom", lambda y: y[0]))
            if not math.isinf(p.e_c):
                s = 1.0 if mode.phase == 1 else -1.0
                out.append(("phase", lambda y: s * (p.e_c - (p.L0 - y[0]))))
            if var == "consistent" and p.payload:
                out.append(("crush", lambda y: 2.0 * p.clearance - (p.L0 - y[0])))
            if var == "consistent" and mode.grip:
                out.append(("release", lambda y: forces(y, p, mode, var).ground))
            elif var == "consistent":
                out.append(("regrip", lambda y: -self.normal_if_gripping(y, mode)))
        else:
            out.append(("touch", lambda y: y[0] - p.L0))
        if mode.sZ == 0:
            out.append(("Z-release", lambda y: p.Delta - abs(forces(y, p, mode, var).phi_Z)))
        elif (mode.contact and mode.grip and (p.Delta > 0.0 or p.B > 0.0)) or p.Ba > 0.0:
            sZ = mode.sZ
            out.append(("Z-turn", lambda y: sZ * y[1]))
        if p.payload and p.delta > 0.0:
            if mode.sz == 0:
                out.append(("z-release", lambda y: p.delta - abs(forces(y, p, mode, var).phi_z)))
            else:
                sz = mode.sz
                out.append(("z-turn", lambda y: sz * y[3]))
        if var == "consistent" and p.payload:
            if mode.wall == 0:
                out.append(("wall", lambda y: -max(wall_penetration(y, p, mode.contact)[0::2])))
            else:
                k = 0 if mode.wall < 0 else 2
                out.append(("wall-off", lambda y: wall_penetration(y, p, mode.contact)[k]))
        return out

    def normal_if_gripping(self, y, mode: Mode) -> float:
        """Normal force [N] the ground would exert at ``y`` if it pushed (the guard of
        ``regrip``), with the sign terms taken from the current velocity (its direction,
        :func:`direction`).

        Parameters
        ----------
        y : sequence of float
            The state [m, m/s, m, m/s, ...].
        mode : Mode
            The current (off-the-ground) mode.

        Returns
        -------
        float
            ``C_el - A Zd - B Zd|Zd| - Delta sign(Zd)`` at the geometric deflection [N].
        """
        sZ = direction(y[1], mode.sZ)
        return forces(y, self.p, mode._replace(grip=True, sZ=sZ), self.variant).ground

    def switch(self, kind: str, y, mode: Mode) -> Mode | None:
        """The mode after event ``kind`` at state ``y`` (changed in place where a velocity is
        set to zero at a turn); ``None`` for a terminal event (``"bottom"``, ``"crush"``).

        Parameters
        ----------
        kind : str
            The event that fired, one of :data:`EVENT_KINDS` [-].
        y : list of float
            The state at the event [m, m/s, m, m/s, ...]; ``y[1]`` (``Z-turn``) or
            ``y[3]`` (``z-turn``) is set to 0.0 in place.
        mode : Mode
            The mode before the event.

        Returns
        -------
        Mode or None
            The mode after the event; None after ``"bottom"`` or ``"crush"``.
        """
        if kind == "touch":
            return Mode(True, 1, sign(y[1]), mode.sz, True, mode.wall)
        if kind == "lift":
            return Mode(False, 1, sign(y[1]), mode.sz, True, mode.wall)
        if kind == "release":
            if self.p.L0 - y[0] <= LIFT_DEFLECTION * self.p.L0:  # at e = 0: a plain lift
                return Mode(False, 1, sign(y[1]), mode.sz, True, mode.wall)
            released = mode._replace(grip=False)
            if mode.sZ == 0:  # stuck on the ground, released: the ground's force fell
                return released._replace(sZ=1)  # through zero, the rest lift it: upwards
            return released._replace(sZ=direction(y[1], mode.sZ))
        if kind == "regrip":
            gripping = mode._replace(grip=True)
            if abs(y[1]) <= REGRIP_AT_REST * self.p.V0:  # at rest: a turn as well
                y[1] = 0.0
                return gripping._replace(sZ=self.container_turn(y, gripping))
            return gripping._replace(sZ=direction(y[1], mode.sZ))
        if kind == "wall":
            db, _, dt, _ = wall_penetration(y, self.p, mode.contact)
            return mode._replace(wall=-1 if abs(db) <= abs(dt) else 1)
        if kind == "wall-off":
            return mode._replace(wall=0)
        if kind in ("bottom", "crush"):
            return None  # terminal: the contact model no longer applies (the driver says why)
        if kind == "phase":
            return mode._replace(phase=3 - mode.phase)
        if kind == "Z-turn":
            y[1] = 0.0
            return mode._replace(sZ=self.container_turn(y, mode))
        if kind == "Z-release":
            return mode._replace(sZ=-sign(forces(y, self.p, mode, self.variant).phi_Z))
        if kind == "z-turn":
            y[3] = 0.0
            return mode._replace(sz=self.payload_turn(y, mode))
        if kind == "z-release":
            return mode._replace(sz=-sign(forces(y, self.p, mode, self.variant).phi_z))
        raise AssertionError(kind)  # pragma: no cover
