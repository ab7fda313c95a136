"""Every cushion on a ground: the payload on its cushion inside the decelerator's container,
the container on concrete (rigid), water or soil.

The one-body cushion models (:mod:`decel.cushions.bounds`, :mod:`~decel.cushions.pad`,
:mod:`~decel.cushions.airbag`) stand on a rigid ground. Here the cushion sits in the same
container as the book's decelerator (its mass ``M`` [kg] and its hull), and the container
meets the ground through the book's ground laws (:mod:`decel.model.laws`, the same compiled
kernels the engine runs, so a ground is written once):

- **rigid** (``ground=None``): the container stops at the touchdown; the one-body models;
- **water** (:class:`~decel.analysis.ground.WaterGround`): the hull's added mass
  ``(4/3) rho c(e)^3``, the slam ``m_a' e'^2`` while entering (half its work to the spray)
  and ``m_a' e'^2 / 2`` leaving, the drag on the wetted disk and the buoyancy;
- **soil** (:class:`~decel.analysis.ground.SoilGround`): the crater's elastic floor
  ``k_s (e - P)``, Poncelet's resistance ``A(P) (sigma + C rho e'^2 / 2)`` while it yields,
  a permanent crater ``P`` and the compaction limit.

Two bodies, downward positive from the touchdown (both at the touchdown speed ``v``, the
cushion unloaded): the payload's travel ``x`` [m] and the container's penetration ``e`` [m];
the cushion's compression ``d = x - e``::

    m x''               = m g - F(d, s)
    (M + m_a(e)) e''    = M g + F(d, s) - G(e, e', P)

with ``F`` the cushion's force on the payload, ``s`` its internal state (a crush or a gas
mass), and ``G`` the ground's force on the container. The laws of the cushions, as in their
one-body models:

- :class:`ConstantForce` and :class:`~decel.cushions.pad.Pad`: elastic (stiffness ``k``) up
  to the plateau force, crushing at it (a permanent crush ``c``), unloading elastically; the
  ideal bottoms out when the compression reaches its stroke, the pad when its crush reaches
  its usable share of the thickness;
- :class:`Spring`: ``F = k d`` for ``d > 0``, bottoming at its stroke;
- :class:`~decel.cushions.airbag.Airbag`: adiabatic gas in ``A (h - d)``, vented through the
  orifice law once its gauge pressure has reached ``vent_pressure`` (a blow-out patch; 0:
  open from the start); its fabric holds it at its height with the stiffness
  :data:`FABRIC_STIFFNESS` (a taut bag pulls), bottoming at 99 % of its height.

The run ends with the impact: once the payload has stopped, at the first time the cushion's
force stops growing (for a spring or a sealed bag, the end of the first compression; a
vented bag leaks at its fill pressure and would settle for as long as it has gas), where
every cushion's largest force is, as in the one-body models; or when the cushion bottoms
out. Every mode change (the crush's onset
and end, the vents' opening, the soil's yield, stop and compaction, the hull's full
wetting) is an event of the
integration, so the piecewise laws are integrated exactly. An energy budget (kinetic,
gravity, the cushion's and the ground's stored energy, and each loss: the crush or the
vented gas, the soil, the spray, the drag) closes to the integration's tolerance.

Examples
--------
>>> import decel
>>> from decel.analysis.ground import physical_ground
>>> box = decel.presets["concrete-2m"]
>>> rigid = drop(Spring(stiffness=4000.0, stroke=0.1), 0.5, 6.0, container=box)
>>> sand = drop(Spring(stiffness=4000.0, stroke=0.1), 0.5, 6.0, container=box,
...             ground=physical_ground("sand"))
>>> sand.result.peak_force_over_weight < rigid.result.peak_force_over_weight
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import minimize_scalar

from decel import _validate as v
from decel.analysis.ground import SoilGround, WaterGround, on_ground
from decel.constants import G
from decel.cushions.airbag import AIR, Airbag, orifice_flow
from decel.cushions.base import CushionResult
from decel.cushions.pad import Pad
from decel.model.laws import (
    added_mass,
    ground_energy,
    ground_force,
    soil_area,
    soil_crush_rate,
    wetted_radius,
    yield_phase,
)
from decel.model.layout import param_record
from decel.model.params import DropParams

__all__ = ["ConstantForce", "Spring", "GroundedDrop", "drop", "airbag", "FABRIC_STIFFNESS",
           "CRUSH_STIFFNESS", "BOTTOM_SHARE"]

FABRIC_STIFFNESS = 1.0e7  # a taut bag's fabric in extension [N/m]
CRUSH_STIFFNESS = 1.0e7  # the ideal constant force's elastic stiffness [N/m] (as the pad's)
BOTTOM_SHARE = 0.99  # a bag bottoms out at this share of its height [-] (as airbag())
RTOL = 1e-10  # the integration's relative tolerance [-]
T_MAX = 5.0  # the longest drop integrated [s]

# the state's entries (named, not magic): the payload, the container, the cushion's
# internal state, the crater, and the energy channels [J]
_X, _XD, _E, _ED, _S, _P, _D_CUSH, _D_SOIL, _D_SPRAY, _D_DRAG = range(10)
_N = 10


@dataclass(frozen=True, kw_only=True)
class ConstantForce:
    """The ideal cushion: a constant force over its stroke (elastic onset of stiffness
    ``stiffness``, as a pad's).

    Parameters
    ----------
    force : float
        The plateau force [N], > 0.
    stroke : float
        Its stroke [m], > 0: it bottoms out beyond.
    stiffness : float, optional
        Its elastic stiffness [N/m], > 0; default :data:`CRUSH_STIFFNESS`.
    """

    force: float
    stroke: float
    stiffness: float = CRUSH_STIFFNESS

    def __post_init__(self) -> None:
        v.positive("force", self.force, "N")
        v.positive("stroke", self.stroke, "m")
        v.positive("stiffness", self.stiffness, "N/m")


@dataclass(frozen=True, kw_only=True)
class Spring:
    """A linear spring that pushes only (the payload rests on it).

    Parameters
    ----------
    stiffness : float
        [N/m], > 0.
    stroke : float
        Its travel [m], > 0: it bottoms out beyond.
    """

    stiffness: float
    stroke: float

    def __post_init__(self) -> None:
        v.positive("stiffness", self.stiffness, "N/m")
        v.positive("stroke", self.stroke, "m")


@dataclass(frozen=True)
class GroundedDrop:
    """One cushion dropped in the container on a ground (:func:`drop`).

    Attributes
    ----------
    result : CushionResult
        Peak force over weight [-] (``inf`` if it bottoms out), the cushion's largest
        compression [m], whether it bottomed out.
    ground : str
        The ground's name (``"rigid"`` for none) [-].
    sink : float
        The container's largest penetration into the ground [m] (0 on the rigid one).
    crater : float
        The permanent crater's depth [m] (soil; else 0).
    duration : float
        The simulated time [s].
    energy : mapping of str to float
        The budget at the end [J]: ``"initial"`` (the kinetic energy at the touchdown, the
        container's included off the rigid ground), ``"kinetic"``, ``"gravity"`` (the
        potential change, negative), ``"cushion stored"``, ``"ground stored"``, the losses
        ``"cushion"`` (crush, or the vented gas's enthalpy), ``"soil"``, ``"spray"``,
        ``"drag"``, and ``"residual"`` (initial less the rest: the integration's error).
    """

    result: CushionResult
    ground: str
    sink: float
    crater: float
    duration: float
    energy: MappingProxyType


class _Law:
    """A cushion's force on the payload [N], its internal state's rate and its stored
    energy [J] (what :func:`drop` integrates)."""

    crushes = False
    vents = False

    def __init__(self, name: str, limit: float):
        self.name, self.limit = name, limit  # the compression at which it bottoms out [m]

    def initial(self) -> float:
        return 0.0

    def force(self, d, s, mode):
        raise NotImplementedError

    def rate(self, d, d_dot, s, mode):
        return 0.0

    def force_rate(self, d, d_dot, s, mode):
        """``dF/dt`` [N/s] at compression ``d`` [m] and its rate ``d_dot`` [m/s]."""
        raise NotImplementedError

    def stored(self, d, s):
        raise NotImplementedError


class _SpringLaw(_Law):
    def __init__(self, k, stroke):
        super().__init__("linear spring", stroke)
        self.k = k

    def force(self, d, s, mode):
        return self.k * d if d > 0.0 else 0.0

    def force_rate(self, d, d_dot, s, mode):
        return self.k * d_dot if d > 0.0 else 0.0

    def stored(self, d, s):
        return 0.5 * self.k * d * d if d > 0.0 else 0.0


class _CrushLaw(_Law):
    """Elastic-plastic: ``k (d - c)`` up to ``F0``, crushing at ``F0`` (the state ``c``)."""

    crushes = True

    def __init__(self, name, plateau, k, limit, crush_limit):
        super().__init__(name, limit)
        self.F0, self.k, self.crush_limit = plateau, k, crush_limit

    def force(self, d, s, mode):
        if mode.crushing:
            return self.F0
        r = d - s
        return self.k * r if r > 0.0 else 0.0

    def rate(self, d, d_dot, s, mode):
        return d_dot if mode.crushing else 0.0

    def force_rate(self, d, d_dot, s, mode):
        return 0.0 if mode.crushing or d <= s else self.k * d_dot

    def stored(self, d, s):
        r = d - s
        return 0.5 * self.k * r * r if r > 0.0 else 0.0


class _GasLaw(_Law):
    """Adiabatic gas (state: its mass [kg]) in ``A (h - d)``, vented by the orifice law."""

    def __init__(self, bag: Airbag, gas):
        super().__init__("vented airbag" if bag.vent_area > 0.0 else "sealed airbag",
                         BOTTOM_SHARE * bag.height)
        self.bag = bag
        self.vents = bag.vent_area > 0.0
        self.gamma, R, self.pa, T = (float(gas[k]) for k in ("gamma", "R", "p_atm", "T"))
        self.p0 = self.pa + bag.fill
        self.rho0 = self.p0 / (R * T)
        self.m0 = self.rho0 * bag.area * bag.height

    def initial(self):
        return self.m0

    def _state(self, d, s):
        V = self.bag.area * max(self.bag.height - d, 1e-9 * self.bag.height)
        rho = max(s, 0.0) / V  # a trial step may overshoot the gas left
        return self.p0 * (rho / self.rho0) ** self.gamma, rho, V

    def gauge(self, d, s):
        """The bag's gauge pressure [Pa]."""
        return self._state(d, s)[0] - self.pa

    def force(self, d, s, mode):
        p = self._state(d, s)[0]
        f = (p - self.pa) * self.bag.area
        return f + FABRIC_STIFFNESS * d if d < 0.0 else f  # a taut bag's fabric pulls

    def outflow(self, d, s):
        """``(mass flow [kg/s], its enthalpy flow [W])`` out of the vents."""
        p, rho, _ = self._state(d, s)
        out = orifice_flow(p, rho, area=self.bag.vent_area, discharge=self.bag.discharge,
                           gamma=self.gamma, p_atm=self.pa)
        return out, out * self.gamma / (self.gamma - 1.0) * p / rho

    def rate(self, d, d_dot, s, mode):
        return -self.outflow(d, s)[0] if self.vents and mode.vent_open else 0.0

    def force_rate(self, d, d_dot, s, mode):
        p, _, V = self._state(d, s)
        dp = self.gamma * p * (self.rate(d, d_dot, s, mode) / max(s, 1e-300)
                               + self.bag.area * d_dot / V)
        return dp * self.bag.area + (FABRIC_STIFFNESS * d_dot if d < 0.0 else 0.0)

    def stored(self, d, s):
        p, _, V = self._state(d, s)
        U = p * V / (self.gamma - 1.0)
        U0 = self.p0 * self.bag.area * self.bag.height / (self.gamma - 1.0)
        out = U - U0 - self.pa * self.bag.area * d  # less the atmosphere's work
        return out + 0.5 * FABRIC_STIFFNESS * d * d if d < 0.0 else out


def _law(cushion, gas) -> _Law:
    if isinstance(cushion, ConstantForce):
        return _CrushLaw("ideal constant force", cushion.force, cushion.stiffness,
                         cushion.stroke, math.inf)
    if isinstance(cushion, Spring):
        return _SpringLaw(cushion.stiffness, cushion.stroke)
    if isinstance(cushion, Pad):
        return _CrushLaw("crushable pad", cushion.stress * cushion.area, cushion.stiffness,
                         math.inf, cushion.densification * cushion.thickness)
    if isinstance(cushion, Airbag):
        return _GasLaw(cushion, gas)
    raise ValueError(f"cushion: a ConstantForce, Spring, Pad or Airbag; got {cushion!r}")


@dataclass
class _Mode:
    crushing: bool = False  # the cushion crushes at its plateau
    yielding: bool = False  # the soil yields
    locked: bool = False  # the soil is compacted
    wet: int = 1  # the water law's phase: 1 wetting, 2 fully wetted
    stopped: bool = False  # the payload has stopped (the last stage)
    vent_open: bool = True  # a vented bag's vents are open


class _Model:
    """The two bodies' right-hand side and events in one mode."""

    def __init__(self, law, m, M, par, kind, g):
        self.law, self.m, self.M, self.par, self.kind, self.g = law, m, M, par, kind, g
        # the record's scalars as floats (a record's attribute costs a microsecond)
        self.q = {name: float(getattr(par, name)) for name in (
            "water_density", "water_drag", "water_depth", "wet_full", "soil_drag",
            "soil_density", "soil_stiffness", "soil_strength", "soil_lock", "hull_radius")}

    def ground(self, y, mode):
        """``(force on the container [N], added mass [kg], its rate [kg/m], wetted radius
        [m])`` at ``y``."""
        e, ed, P = y[_E], y[_ED], y[_P]
        par, q = self.par, self.q
        if self.kind == "water":
            if e <= 0.0:
                return 0.0, 0.0, 0.0, 0.0
            m_a, dm_a = added_mass(par, e, mode.wet)
            c = wetted_radius(par, e, mode.wet)
            slam = (dm_a if ed > 0.0 else 0.5 * dm_a) * ed * ed
            drag = 0.5 * q["water_density"] * q["water_drag"] * math.pi * c * c * ed * abs(ed)
            return ground_force(par, e, mode.wet) + slam + drag, m_a, dm_a, c
        reach = max(e - P, 0.0)
        force = ground_force(par, reach, 1)
        if mode.yielding:  # Poncelet's inertial term
            force += 0.5 * q["soil_drag"] * q["soil_density"] * soil_area(par, P)[0] * ed * ed
        return force, 0.0, 0.0, 0.0

    def rhs(self, t, y, mode):
        law, m, g = self.law, self.m, self.g
        d, d_dot = y[_X] - y[_E], y[_XD] - y[_ED]
        F = law.force(d, y[_S], mode)
        out = np.zeros(_N)
        out[_X], out[_XD] = y[_XD], g - F / m
        out[_S] = law.rate(d, d_dot, y[_S], mode)
        if mode.crushing:
            out[_D_CUSH] = F * d_dot
        elif law.vents and mode.vent_open:
            out[_D_CUSH] = law.outflow(d, y[_S])[1]
        if self.kind == "rigid":
            return out
        force, m_a, dm_a, c = self.ground(y, mode)
        ed = y[_ED]
        out[_E] = ed
        out[_ED] = (self.M * g + F - force) / (self.M + m_a)
        par, q = self.par, self.q
        if self.kind == "water" and y[_E] > 0.0:
            if ed > 0.0:
                out[_D_SPRAY] = 0.5 * dm_a * ed ** 3
            out[_D_DRAG] = 0.5 * q["water_density"] * q["water_drag"] * math.pi * c * c \
                * abs(ed) ** 3
        elif self.kind == "soil" and mode.yielding:
            P = y[_P]
            rate = soil_crush_rate(par, P, ed, yield_phase(par, P))
            out[_P] = rate
            out[_D_SOIL] = q["soil_stiffness"] * max(y[_E] - P, 0.0) * rate \
                + 0.5 * q["soil_drag"] * q["soil_density"] * soil_area(par, P)[0] * ed ** 3
        return out

    def events(self, mode):
        """``[(function, direction, name)]`` of the mode's events."""
        law, q = self.law, self.q
        ev = []
        if math.isfinite(law.limit):
            ev.append((lambda t, y: y[_X] - y[_E] - law.limit, 1.0, "bottom"))
        if law.crushes:
            if mode.crushing:
                ev.append((lambda t, y: y[_XD] - y[_ED], -1.0, "crush-end"))
                if math.isfinite(law.crush_limit):
                    ev.append((lambda t, y: y[_S] - law.crush_limit, 1.0, "bottom"))
            else:
                ev.append((lambda t, y: law.k * (y[_X] - y[_E] - y[_S]) - law.F0, 1.0,
                           "crush"))
        if mode.stopped:  # the force's first maximum after the payload stopped
            ev.append((lambda t, y: law.force_rate(y[_X] - y[_E], y[_XD] - y[_ED], y[_S],
                                                   mode), -1.0, "done"))
        else:
            ev.append((lambda t, y: y[_XD], -1.0, "stop"))
        if law.vents and not mode.vent_open:
            ev.append((lambda t, y: law.gauge(y[_X] - y[_E], y[_S]) - law.bag.vent_pressure,
                       1.0, "vent"))
        if self.kind == "water":
            if mode.wet == 1:
                ev.append((lambda t, y: y[_E] - q["wet_full"], 1.0, "wet"))
            ev.append((lambda t, y: y[_E] - q["water_depth"], 1.0, "floor"))
        elif self.kind == "soil":
            if mode.yielding:
                ev.append((lambda t, y: y[_ED], -1.0, "soil-stop"))
                if math.isfinite(q["soil_lock"]):
                    ev.append((lambda t, y: y[_P] - q["soil_lock"], 1.0, "soil-lock"))
            elif not mode.locked:
                ev.append((lambda t, y: q["soil_stiffness"] * max(y[_E] - y[_P], 0.0)
                           - q["soil_strength"] * soil_area(self.par, y[_P])[0], 1.0,
                           "soil-yield"))
            ev.append((lambda t, y: y[_E] - 2.0 * q["hull_radius"], 1.0, "buried"))
        return ev


def _largest(law, mode, sol) -> float:
    """The cushion's largest force over one segment [N]: the best step point, refined on
    the dense output between its neighbours (a peak between steps is not missed)."""

    def force(t):
        y = sol.sol(t)
        return law.force(y[_X] - y[_E], y[_S], mode)

    forces = np.array([law.force(a - b, s, mode)
                       for a, b, s in zip(sol.y[_X], sol.y[_E], sol.y[_S])])
    i = int(np.argmax(forces))
    lo, hi = sol.t[max(i - 1, 0)], sol.t[min(i + 1, sol.t.size - 1)]
    if hi <= lo:
        return float(forces[i])
    best = minimize_scalar(lambda t: -force(t), bounds=(lo, hi), method="bounded",
                           options={"xatol": 1e-12 * max(hi, 1e-3)})
    return max(float(forces[i]), -float(best.fun))


def _kind(ground) -> str:
    if ground is None:
        return "rigid"
    if isinstance(ground, WaterGround):
        return "water"
    if isinstance(ground, SoilGround):
        return "soil"
    raise ValueError("ground: None (rigid), a WaterGround or a SoilGround (the grounds "
                     "with physics, decel.analysis.ground.physical_ground); the scaled and "
                     f"tabulated grounds act on the decelerator's shell only; got {ground!r}")


def drop(cushion, mass: float, speed: float, *, container: DropParams | None = None,
         ground=None, g: float = G, gas=AIR) -> GroundedDrop:
    """Drop a payload on ``cushion`` inside ``container`` onto ``ground``.

    Parameters
    ----------
    cushion : ConstantForce, Spring, Pad or Airbag
        The cushion between payload and container.
    mass : float
        The payload [kg], > 0.
    speed : float
        Touchdown speed [m/s], > 0.
    container : DropParams or None, optional
        The container: its mass ``M`` [kg] and its hull (``hull_shape``, ``hull_radius``,
        ...) meet the ground; None only on the rigid ground (it does not move there).
    ground : WaterGround, SoilGround or None, optional
        None (default): rigid, the container stops at the touchdown.
    g : float, optional
        Gravity [m/s^2].
    gas : mapping, optional
        The bag's gas (:data:`decel.cushions.airbag.AIR`).

    Returns
    -------
    GroundedDrop
        The cushion's result, the container's sink and crater, the energy budget.

    Raises
    ------
    ValueError
        For a bad argument (named, with its unit).
    RuntimeError
        If the integration fails, or the container reaches the pool's floor or is buried
        a diameter deep before the cushion's compression ends (when and why said).
    """
    m = v.positive("mass", mass, "kg")
    u = v.positive("speed", speed, "m/s")
    g = v.positive("g", g, "m/s^2")
    kind = _kind(ground)
    if container is None and kind == "rigid":
        container = DropParams()  # it does not move on the rigid ground
    if not isinstance(container, DropParams):
        raise ValueError(f"container: a DropParams (None only on the rigid ground); got "
                         f"{container!r}")
    law = _law(cushion, gas)
    par = param_record(container if ground is None else on_ground(container, ground))
    model = _Model(law, m, float(container.M), par, kind, g)
    mode = _Mode(yielding=kind == "soil",  # fresh soil yields at once (A(0) = 0)
                 vent_open=not law.vents or law.bag.vent_pressure <= law.bag.fill)
    y = np.zeros(_N)
    y[_XD] = u
    y[_ED] = 0.0 if kind == "rigid" else u
    y[_S] = law.initial()
    E0 = 0.5 * m * u * u + (0.0 if kind == "rigid" else 0.5 * container.M * u * u)
    t, peak, bottomed, largest = 0.0, law.force(0.0, y[_S], mode), False, 0.0
    sink = 0.0
    scale = max(u, 1.0) * 1e-12
    while True:
        ev = model.events(mode)
        fns = []
        for fn, direction, _ in ev:
            fn.terminal, fn.direction = True, direction
            fns.append(fn)
        sol = solve_ivp(lambda t_, y_: model.rhs(t_, y_, mode), (t, T_MAX), y,
                        method="DOP853", events=fns, rtol=RTOL, atol=scale,
                        dense_output=True)
        if sol.status == -1:
            raise RuntimeError(f"cushion drop: the integration failed at t = {sol.t[-1]:.6g} "
                               f"s ({sol.message})")
        d = sol.y[_X] - sol.y[_E]
        peak = max(peak, _largest(law, mode, sol))
        largest = max(largest, float(d.max()))
        sink = max(sink, float(sol.y[_E].max()))
        if sol.status == 0:
            raise RuntimeError(f"cushion drop: not ended after {T_MAX} s (the compression "
                               "never stopped)")
        hit = [i for i, te in enumerate(sol.t_events) if te.size]
        name = ev[hit[0]][2]
        t, y = float(sol.t_events[hit[0]][0]), sol.y_events[hit[0]][0].copy()
        if name == "bottom":
            bottomed = True
            break
        if name in ("floor", "buried"):
            raise RuntimeError(f"cushion drop: at t = {t:.6g} s the container "
                               + ("reached the pool's floor" if name == "floor" else
                                  "is buried a diameter deep")
                               + " before the cushion's compression ended")
        if name == "done" or (name == "stop" and not mode.crushing and law.force_rate(
                y[_X] - y[_E], y[_XD] - y[_ED], y[_S], mode) <= 0.0):
            break
        if name == "stop":  # still crushing: the compression ends with the crush
            mode.stopped = True
        elif name == "crush":
            mode.crushing = True
            y[_S] = y[_X] - y[_E] - law.F0 / law.k  # exactly on the plateau
        elif name == "crush-end":
            mode.crushing = False
            if mode.stopped:
                break
        elif name == "soil-yield":
            mode.yielding = True
        elif name == "soil-stop":
            mode.yielding = False
        elif name == "soil-lock":
            mode.yielding, mode.locked = False, True
        elif name == "wet":
            mode.wet = 2
        elif name == "vent":
            mode.vent_open = True
    d = y[_X] - y[_E]
    m_a = model.ground(y, mode)[1] if kind != "rigid" else 0.0
    energy = {
        "initial": E0,
        "kinetic": 0.5 * m * y[_XD] ** 2 + (0.5 * (container.M + m_a) * y[_ED] ** 2
                                             if kind != "rigid" else 0.0),
        "gravity": -m * g * y[_X] - container.M * g * y[_E],
        "cushion stored": law.stored(d, y[_S]),
        "ground stored": (0.0 if kind == "rigid" else
                          float(ground_energy(par, y[_E] if kind == "water" else
                                              max(y[_E] - y[_P], 0.0)))),
        "cushion": y[_D_CUSH], "soil": y[_D_SOIL], "spray": y[_D_SPRAY], "drag": y[_D_DRAG],
    }
    energy["residual"] = E0 - sum(x for k, x in energy.items() if k != "initial")
    peak_fw = math.inf if bottomed else peak / (m * g)
    result = CushionResult(law.name, peak_fw, largest, bottomed)
    return GroundedDrop(result=result, ground="rigid" if ground is None else ground.name,
                        sink=sink, crater=float(y[_P]), duration=t,
                        energy=MappingProxyType({k: float(x) for k, x in energy.items()}))


def airbag(mass: float, speed: float, bag: Airbag | None = None, *, g: float = G,
           gas=AIR) -> CushionResult:
    """The payload stopped by the airbag ``bag`` on a rigid ground (integrated by
    :func:`decel.cushions.grounded.drop`, the one integration of every cushion, with scipy's
    DOP853, every mode change an event).

    Parameters
    ----------
    mass : float
        Payload mass [kg], > 0.
    speed : float
        Touchdown speed [m/s], > 0.
    bag : Airbag or None, optional
        The bag; None (default): ``Airbag()``.
    g : float, optional
        Gravity [m/s^2].
    gas : mapping, optional
        ``gamma``, ``R`` [J/(kg K)], ``p_atm`` [Pa], ``T`` [K]; default :data:`AIR`.

    Returns
    -------
    CushionResult
        Peak force over weight (``inf`` if the bag bottoms out, compressed to 1 % of its
        height), the largest compression [m] (when the payload stops, or the vented bag's
        force peaks after it), and whether it bottomed out.

    Examples
    --------
    >>> sealed = airbag(100.0, 6.0, Airbag(area=0.5, height=0.5))
    >>> sealed.bottomed, round(sealed.stroke_used, 3) < 0.5
    (False, True)
    """
    bag = Airbag() if bag is None else bag
    if not isinstance(bag, Airbag):
        raise ValueError(f"bag: an Airbag; got {bag!r}")
    return drop(bag, mass, speed, g=g, gas=gas).result
