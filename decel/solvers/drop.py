"""Event-driven simulation of one drop: :func:`simulate` and its :class:`DropResult`.

The model (:mod:`decel.model.equations`) is smooth between events; this driver integrates one smooth
segment at a time (:func:`decel.solvers.stepper.integrate_segment`), stops exactly at the event,
switches the discrete :class:`~decel.model.equations.Mode` and restarts, by the event table of
:mod:`decel.model.events`. So no step straddles a kink of the right-hand side and the Coulomb terms
never chatter.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from types import MappingProxyType

import numpy as np

from decel import _validate as v
from decel.model.energy import budget, release_losses
from decel.model.equations import N_STATE, VARIANTS, Mode, forces, rhs, wall_penetration
from decel.model.events import Switcher
from decel.model.params import DropParams
from decel.model.synchrony import synchronism
from decel.solvers import kernel
from decel.solvers.peaks import refine_peak
from decel.solvers.settings import (
    RTOL_DEFAULT,
    RTOL_RANGE,
    SETTINGS,
    EventKind,
    Status,
    guard_family,
    guard_scale,
    param_array,
    tolerance_scale,
)
from decel.solvers.stepper import SolverError, integrate_segment
from decel.springs import equilibrium

__all__ = ["simulate", "DropResult", "Segment", "Event", "SolverError", "initial_state",
           "check_start", "ENGINES"]

ENGINES = ("compiled", "reference")  # the two paths of simulate [-]
_SAMPLE_CAPACITY = 4096  # first size of the compiled path's sample buffers (grown as needed)


@dataclass(frozen=True)
class Segment:
    """A smooth stretch of the motion: times [s] and the mode that held.

    Attributes
    ----------
    t0 : float
        Start time [s].
    t1 : float
        End time [s], ``>= t0`` (equal for a zero-length segment).
    mode : Mode
        The :class:`~decel.model.equations.Mode` that held.
    """

    t0: float
    t1: float
    mode: Mode


@dataclass(frozen=True)
class Event:
    """A mode switch at time ``t`` [s]; ``kind`` is a row of the model's event table.

    Attributes
    ----------
    t : float
        Time of the event [s].
    kind : str
        The event, one of :data:`decel.model.events.EVENT_KINDS` (the rows of
        :data:`decel.model.events.EVENT_TABLE`) [-].
    speed : float or None
        For a ``"wall"`` strike, the payload's speed towards the wall at impact [m/s]; None
        for the other events.
    """

    t: float
    kind: str
    speed: float | None = None


@dataclass(frozen=True)
class DropResult:
    """Immutable result of :func:`simulate` (SI units).

    Arrays share one time axis ``t`` [s] (non-decreasing; a time repeats at each event, with
    the accelerations before and after it); all arrays are read-only.

    Attributes
    ----------
    t : numpy.ndarray
        Sample times [s].
    Z : numpy.ndarray
        Container height (of its centre of mass above ground) [m].
    z : numpy.ndarray
        Payload position relative to the container [m].
    Zdot : numpy.ndarray
        Container velocity [m/s].
    zdot : numpy.ndarray
        Payload velocity relative to the container [m/s].
    Zddot : numpy.ndarray
        Container acceleration [m/s^2].
    zddot : numpy.ndarray
        Relative payload acceleration [m/s^2].
    payload_acceleration : numpy.ndarray
        ``Zddot + zddot`` [m/s^2], absolute.
    contact_force : numpy.ndarray
        Elastic force of the ground [N].
    ground_force : numpy.ndarray
        Total normal force of the ground on the container [N] (0 in flight and while the
        container is off the ground inside its contact range); never negative in the
        consistent variant, as printed (possibly negative) in the paper variant.
    wall_force : numpy.ndarray
        Force of the container's wall on the payload [N], upward positive (0 unless the
        payload strikes the wall; consistent variant only).
    phase : numpy.ndarray
        0 airborne (or off the ground), 1 or 2 shell phase while the ground pushes [-] (int).
    energy : mapping of str to numpy.ndarray
        Named arrays [J] (see :mod:`decel.model.energy`, :func:`decel.model.energy.budget`).
    segments : tuple of Segment
        The smooth segments, in order.
    events : tuple of Event
        The mode switches, in order.
    peak_container_acceleration : float
        The largest ``|Zddot|`` [m/s^2], refined between the steps around the largest sample
        (:func:`decel.solvers.peaks.refine_peak`), so it does not depend on where the steps
        fell.
    peak_payload_acceleration : float
        The largest ``|Zddot + zddot|`` [m/s^2], refined in the same way.
    synchronism : float or None
        The paper's ``int_0^T Z' z' dt`` over one payload oscillation [m^2/s]
        (:mod:`decel.model.synchrony`); None if the payload had not completed an oscillation
        by ``t_end``.
    synchronism_time : float or None
        Its ``T`` [s]; None as for ``synchronism``.
    params : DropParams
        The drop simulated.
    variant : str
        ``"consistent"`` or ``"paper"`` [-].
    status : str
        ``"success"`` (a failed integration raises instead) [-].
    nfev : int
        Right-hand-side evaluations [-].
    nsteps : int
        Accepted steps [-].
    """

    t: np.ndarray
    Z: np.ndarray
    z: np.ndarray
    Zdot: np.ndarray
    zdot: np.ndarray
    Zddot: np.ndarray
    zddot: np.ndarray
    payload_acceleration: np.ndarray
    contact_force: np.ndarray
    ground_force: np.ndarray
    wall_force: np.ndarray
    phase: np.ndarray
    energy: MappingProxyType
    segments: tuple[Segment, ...]
    events: tuple[Event, ...]
    peak_container_acceleration: float
    peak_payload_acceleration: float
    synchronism: float | None
    synchronism_time: float | None
    params: DropParams
    variant: str
    status: str
    nfev: int
    nsteps: int


def initial_state(p: DropParams) -> list[float]:
    """State vector at t = 0: ``Z = L0 + gap``, ``Zd = -V0``, ``z = z_eq`` or 0, ``zd = 0``.

    Parameters
    ----------
    p : DropParams
        The drop; ``z = z_eq`` with a payload and ``payload_start="equilibrium"``, else 0.

    Returns
    -------
    list of float
        :data:`~decel.model.equations.N_STATE` entries [m, m/s, m, m/s, J (seven entries),
        m^2/s]; the energy and synchronism integrals start at 0.
    """
    z0 = 0.0
    if p.payload and p.payload_start == "equilibrium":
        z0 = _equilibrium(p.k, p.m, p.l0, p.l1, p.g)
    return [p.L0 + p.gap, -p.V0, z0, 0.0] + [0.0] * (N_STATE - 4)


def check_start(p: DropParams, variant: str, z0: float) -> None:
    """Refuse a drop that would start inadmissible in the ``"consistent"`` variant.

    The payload starts at ``z0`` (its static equilibrium, :func:`initial_state`); when that
    lies outside the rattle space (``|z0| >= p.clearance``) the drop would start with the
    payload inside the container's wall, where the wall law cannot push it back. The
    ``"paper"`` variant has no wall, so any start is its own.

    Parameters
    ----------
    p : DropParams
        The drop.
    variant : str
        ``"consistent"`` or ``"paper"``.
    z0 : float
        The payload's starting position [m].

    Raises
    ------
    ValueError
        Naming the suspension's inputs, ``z0`` and the clearance.
    """
    if variant == "consistent" and p.payload and abs(z0) >= p.clearance:
        raise ValueError(
            f"k [N/m] = {p.k:g}, m [kg] = {p.m:g}, l0 [m] = {p.l0:g}, l1 [m] = {p.l1:g}: the "
            f"payload's static equilibrium z = {z0:.6g} m lies outside the rattle space "
            f"(|z| < clearance = {p.clearance:.6g} m, L0 - h_wall - payload_height / 2): the "
            "drop would start with the payload inside the container's wall; stiffen the "
            "springs or lighten the payload")


@lru_cache(maxsize=4096)
def _equilibrium(k: float, m: float, l0: float, l1: float, g: float) -> float:
    """:func:`decel.springs.equilibrium` [m], memoized: a design grid repeats its springs."""
    return equilibrium(k=k, m=m, l0=l0, l1=l1, g=g)


def simulate(
    params: DropParams,
    *,
    t_end: float,
    variant: str = "consistent",
    rtol: float = RTOL_DEFAULT,
    atol_scale: float | None = None,
    max_step: float = math.inf,
    engine: str = "compiled",
) -> DropResult:
    """Simulate one drop from t = 0 (impact, or ``gap`` above it) to ``t_end``.

    Parameters
    ----------
    params : DropParams
        The drop (:class:`decel.model.params.DropParams`).
    t_end : float
        Simulated time [s], > 0.
    variant : str
        ``"consistent"`` (default) or ``"paper"`` (:mod:`decel.model.equations`).
    rtol : float
        Relative tolerance [-], in (0, 0.1).
    atol_scale : float, optional
        Dimensionless scale of the absolute tolerance: component ``i`` gets
        ``atol_scale * tolerance_scale(params)[i]`` (``L0``, ``V0``, ``l1``, ``V0``, the impact
        energy, ...; :func:`decel.solvers.settings.tolerance_scale`); default ``rtol``.
    max_step : float
        Largest step [s].
    engine : str
        ``"compiled"`` (default: the numba kernel :mod:`decel.solvers.kernel`) or
        ``"reference"`` (the readable Python path of this module); both take the same steps
        and agree to 1e-9 (tests/test_kernel.py).

    Returns
    -------
    DropResult
        Samples, events, segments, energy budget and refined peaks.

    Raises
    ------
    ValueError
        Bad arguments, or a drop that would start inadmissible (:func:`check_start`: the
        payload's equilibrium outside the rattle space, in the consistent variant).
    SolverError
        The integration failed (the message gives the time and the reason).

    Examples
    --------
    >>> r = simulate(DropParams(), t_end=0.05)
    >>> r.status, bool(abs(r.energy["residual"]).max() < 1e-5 * r.energy["total"][0])
    ('success', True)
    """
    if not isinstance(params, DropParams):
        raise ValueError(f"params = {params!r}: must be a decel.DropParams")
    t_end = v.positive("t_end", t_end, "s")
    v.choice("variant", variant, VARIANTS)
    v.choice("engine", engine, ENGINES)
    rtol = v.in_range("rtol", rtol, *RTOL_RANGE, "-")
    atol_rel = rtol if atol_scale is None else v.positive("atol_scale", atol_scale, "-")
    max_step = v.positive("max_step", max_step, "s") if max_step != math.inf else math.inf
    check_start(params, variant, initial_state(params)[2])
    if engine == "compiled":
        return _simulate_compiled(params, t_end, variant, rtol, atol_rel, max_step)
    return _simulate_reference(params, t_end, variant, rtol, atol_rel, max_step)


def _simulate_reference(p: DropParams, t_end, variant, rtol, atol_rel, max_step) -> DropResult:
    """The readable path: segments by :func:`decel.solvers.stepper.integrate_segment`."""
    y = initial_state(p)
    atol_v = [atol_rel * s for s in tolerance_scale(p).tolist()]
    sw = Switcher(p, variant)
    contact = p.gap == 0.0
    mode = Mode(contact, 1, -1, 1)
    mode = mode._replace(sz=sw.payload_turn(y, mode))

    # A contact segment starting at e = 0 has a sqrt(t) kink in its acceleration: the error
    # estimate of a normal first step misses it by orders of magnitude, so such a segment
    # starts with a step of rtol * 0.1 s (steps then grow up to 10x each; measured in
    # tests/test_drop.py: the energy drift falls from ~450 rtol to ~25 rtol).
    h_touch = rtol * SETTINGS.touch_time
    weight = (p.M + (p.m if p.payload else 0.0)) * p.g  # the scale of force guards [N]
    band = SETTINGS.guard_band * rtol  # guards on their boundary, per unit of scale [-]
    t, h = 0.0, (h_touch if contact else None)
    prev = None  # the event that started the current segment (an EventKind)
    ts: list[float] = []
    ys: list[list[float]] = []
    seg_of: list[int] = []
    segments: list[Segment] = []
    events: list[Event] = []
    nfev = nsteps = zero_run = 0
    while True:
        if len(segments) >= SETTINGS.max_segments:
            raise SolverError(f"t = {t:.9g} s: {Status.too_many_segments.message}")
        named = sw.guards(mode)
        codes = [EventKind.from_label(kind) for kind, _ in named]
        seg = integrate_segment(
            lambda tt, yy, mode=mode: rhs(tt, yy, p, mode, variant), t, y, t_end, rtol=rtol,
            atol=atol_v, guards=[g for _, g in named], h0=h, max_step=max_step,
            n_err=SETTINGS.error_components,
            fire_below=[band * guard_scale(code, p.L0, p.V0, weight) for code in codes],
            boundary=[prev is not None and guard_family(code) == guard_family(prev)
                      for code in codes],
        )
        nfev += seg.nfev
        nsteps += seg.nsteps
        ts.extend(seg.ts)
        ys.extend(seg.ys)
        seg_of.extend([len(segments)] * len(seg.ts))
        t_new = seg.ts[-1] if seg.ts else t  # no samples: violated at its start
        segments.append(Segment(t, t_new, mode))
        zero_run = zero_run + 1 if t_new == t else 0
        if zero_run > SETTINGS.max_zero_segments:
            raise SolverError(f"t = {t:.9g} s: {Status.zeno.message}")
        if seg.fired is None:
            break
        kind = named[seg.fired][0]
        y = list(seg.ys[-1]) if seg.ys else y
        new = sw.switch(kind, y, mode)
        if kind == "release" and new is not None and not new.contact:
            kind = "lift"  # a release at zero deflection is the lift it coincides with
        mode = new
        if mode is None and kind == "crush":
            raise SolverError(f"t = {t_new:.9g} s: {Status.crushed.message} "
                              f"(clearance = {p.clearance:g} m)")
        if mode is None:
            raise SolverError(f"t = {t_new:.9g} s: {Status.bottomed_out.message} "
                              f"(L0 = {p.L0:g} m)")
        events.append(Event(t_new, kind, _strike_speed(p, y, mode) if kind == "wall" else None))
        prev = EventKind.from_label(kind)
        t, h = t_new, seg.h
        if kind == "touch":
            h = min(h, h_touch)
    return _assemble(p, variant, ts, ys, seg_of, segments, events, nfev, nsteps)


def _assemble(p, variant, ts, ys, seg_of, segments, events, nfev, nsteps) -> DropResult:
    Y = np.array(ys, dtype=float).T
    released = np.array([segments[k].mode.contact and not segments[k].mode.grip
                         for k in seg_of], dtype=bool)
    if released.any():
        Y[13] = release_losses(Y[0], released, np.asarray(seg_of), p)
    n = Y.shape[1]
    Zdd, zdd, fc, ph, gf, wf = (np.empty(n) for _ in range(6))
    for i in range(n):
        mode = segments[seg_of[i]].mode
        fr = forces(ys[i], p, mode, variant)
        Zdd[i], zdd[i], fc[i], gf[i], wf[i] = fr.Zdd, fr.zdd, fr.elastic, fr.ground, fr.wall
        ph[i] = mode.phase if mode.contact and (mode.grip or variant == "paper") else 0
    peak_Z = refine_peak(p, variant, ts, seg_of, ys, segments, Zdd, payload=False)
    peak_z = refine_peak(p, variant, ts, seg_of, ys, segments, Zdd + zdd, payload=True)
    sync_T, sync = synchronism(ts, Y[3], Y[11], Y[2])
    return _result(p, variant, np.array(ts), Y, Zdd, zdd, fc, gf, wf, ph, tuple(segments),
                   tuple(events), peak_Z, peak_z, sync_T, sync, nfev, nsteps)


def _result(p, variant, t, Y, Zdd, zdd, fc, gf, wf, ph, segments, events, peak_Z, peak_z,
            sync_T, sync, nfev, nsteps) -> DropResult:
    """The immutable :class:`DropResult` of either path."""
    energy = budget(Y, p, variant)
    phase = np.asarray(ph).astype(int)
    acc = Zdd + zdd
    for arr in (*energy.values(), Y, Zdd, zdd, fc, gf, wf, phase, t, acc):
        arr.setflags(write=False)
    return DropResult(
        t=t, Z=Y[0], z=Y[2], Zdot=Y[1], zdot=Y[3], Zddot=Zdd, zddot=zdd,
        payload_acceleration=acc, contact_force=fc, ground_force=gf, wall_force=wf, phase=phase,
        energy=MappingProxyType(energy), segments=segments, events=events,
        peak_container_acceleration=float(peak_Z), peak_payload_acceleration=float(peak_z),
        synchronism=sync, synchronism_time=sync_T, params=p,
        variant=variant, status="success", nfev=int(nfev), nsteps=int(nsteps),
    )


def _simulate_compiled(p: DropParams, t_end, variant, rtol, atol_rel, max_step) -> DropResult:
    """The compiled path: :func:`decel.solvers.kernel.run_drop`, buffers grown as needed."""
    par = param_array(p)
    y0 = np.array(initial_state(p))
    atol = atol_rel * tolerance_scale(p)
    paper = variant == "paper"
    cap = _SAMPLE_CAPACITY
    no_eval = np.zeros(0)
    while True:
        ts, ys = np.empty(cap), np.empty((cap, N_STATE))
        seg_of, seg_t = np.empty(cap, dtype=np.int64), np.empty((cap, 2))
        seg_mode, ev_t = np.empty((cap, 6), dtype=np.int64), np.empty(cap)
        ev_kind, counts = np.empty(cap, dtype=np.int64), np.zeros(5, dtype=np.int64)
        ev_speed = np.empty(cap)
        status, t_fail = kernel.run_drop(par, y0, paper, t_end, rtol, atol, max_step, no_eval,
                                         ts, ys, seg_of, seg_t, seg_mode, ev_t, ev_kind,
                                         ev_speed, np.zeros((4, 0)), counts)
        if status != Status.buffer_full:
            break
        cap *= 4
    if status != Status.success:
        where = (f" (L0 = {p.L0:g} m)" if status == Status.bottomed_out else
                 f" (clearance = {p.clearance:g} m)" if status == Status.crushed else "")
        raise SolverError(f"t = {t_fail:.9g} s: {Status(status).message}{where}")
    n, n_g, n_e, nfev, nsteps = (int(c) for c in counts)
    ts, ys, seg_of = ts[:n], ys[:n], seg_of[:n]
    kernel.fill_release(par, ys, seg_of, seg_mode, n)
    Zdd, zdd, fc, ph, gf, wf = kernel.sample_forces(par, paper, ys, seg_of, seg_mode, n)
    acc = Zdd + zdd
    peak_Z, peak_z = kernel.refine_peaks(par, paper, ts, ys, seg_of, seg_mode, n, Zdd, acc)
    T, S = kernel.synchronism_of(ts, ys, n)
    segments = tuple(Segment(float(seg_t[i, 0]), float(seg_t[i, 1]),
                             Mode(bool(seg_mode[i, 0]), int(seg_mode[i, 1]), int(seg_mode[i, 2]),
                                  int(seg_mode[i, 3]), bool(seg_mode[i, 4]), int(seg_mode[i, 5])))
                     for i in range(n_g))
    events = tuple(Event(float(ev_t[i]), EventKind(int(ev_kind[i])).label,
                         None if math.isnan(ev_speed[i]) else float(ev_speed[i]))
                   for i in range(n_e))
    return _result(p, variant, ts, ys.T.copy(), Zdd, zdd, fc, gf, wf, ph, segments, events, peak_Z,
                   peak_z, None if math.isnan(T) else float(T),
                   None if math.isnan(S) else float(S), nfev, nsteps)


def _strike_speed(p: DropParams, y, mode: Mode) -> float:
    """Speed [m/s] at which the payload meets the wall of ``mode.wall`` (after the switch)."""
    _, db_dot, _, dt_dot = wall_penetration(y, p, mode.contact)
    return float(db_dot if mode.wall < 0 else dt_dot)
