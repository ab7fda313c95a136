"""Robust design of a decelerator: global batched search, local refinement, Pareto front,
each returned design checked drop by drop with :func:`decel.simulate`.

A design is **feasible** when, in every scenario of the problem, the drop succeeds (the
shell does not bottom out), the payload never strikes the container's wall (no ``wall``
event, and it never comes below its rattle space: a grazing contact can pass between two
steps' event checks), and the peak payload acceleration stays under the problem's g limit
(if any). Its **robust peak** is the largest peak payload acceleration over the scenarios [g]; the
**rattle space used** is the payload's largest travel below the container's centre over the
scenarios [m].
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np
from scipy.optimize import minimize
from scipy.stats import qmc

from decel.analysis.phases import largest_penetration
from decel.constants import G
from decel.design.problem import Problem, scenario_drops
from decel.model.params import DropParams
from decel.solvers.drop import SolverError, initial_state, simulate
from decel.solvers.sweeps import sweep_points

__all__ = ["optimize", "Design", "ParetoPoint", "evaluate", "Evaluation", "NoFeasibleDesign",
           "ACTIVE_TOL"]

ACTIVE_TOL = 0.02  # a constraint within this relative margin of its limit is active [-]
_REFINE_FEV = 120  # designs the local refinement may evaluate [-]
_PARETO_MAX = 25  # Pareto points checked by simulate (evenly spread along the front) [-]
_LOG_SPAN = 10.0  # a variable whose bounds span more than this factor is searched in log [-]


class NoFeasibleDesign(ValueError):
    """Raised by :func:`optimize` when no sampled design is feasible (a ``ValueError``).

    Parameters
    ----------
    message : str
        The message.
    best_peak_g : float or None, optional
        The best reachable robust peak [g] of the sampled designs that neither strike nor
        fail (only the g limit is missed), or None if every design strikes or fails.
    best_values : mapping of str to float or None, optional
        That design's variables [their units], or None.

    Attributes
    ----------
    best_peak_g : float or None
        As above [g].
    best_values : mapping of str to float or None
        As above [their units].
    """

    def __init__(self, message: str, best_peak_g: float | None = None,
                 best_values: Mapping[str, float] | None = None):
        super().__init__(message)
        self.best_peak_g = best_peak_g
        self.best_values = best_values


@dataclass(frozen=True)
class Evaluation:
    """Designs judged on every scenario (arrays over designs).

    Attributes
    ----------
    values : numpy.ndarray
        Shape ``(n, n_variables)``: the design variables [their units].
    peak_g : numpy.ndarray
        Robust peak payload acceleration [g].
    rattle : numpy.ndarray
        Rattle space used [m].
    strikes : numpy.ndarray
        Wall strikes summed over the scenarios [-].
    ok : numpy.ndarray
        Every scenario's drop succeeded (bool).
    feasible : numpy.ndarray
        ``ok``, no strike, and the peak under the g limit (bool).
    """

    values: np.ndarray
    peak_g: np.ndarray
    rattle: np.ndarray
    strikes: np.ndarray
    ok: np.ndarray
    feasible: np.ndarray


def evaluate(problem: Problem, values: np.ndarray) -> Evaluation:
    """Judge designs on every scenario of ``problem``, all drops in one batched call.

    Parameters
    ----------
    problem : Problem
        The design problem.
    values : array_like
        Shape ``(n, n_variables)``: designs, columns in the order of ``problem.names``
        [their units].

    Returns
    -------
    Evaluation
        Robust peak, rattle space used, strikes and feasibility of each design.
    """
    values = np.atleast_2d(np.asarray(values, dtype=float))
    n, ns = values.shape[0], problem.n_scenarios
    drops = []
    for row in values:
        drops += scenario_drops(problem, problem.design(dict(zip(problem.names, row))))
    # a design whose payload would start inside the wall (its equilibrium outside the rattle
    # space: simulate refuses such a drop) is not run, and not feasible
    starts = np.array([not d.payload or abs(initial_state(d)[2]) < d.clearance for d in drops])
    status = np.full(len(drops), "inadmissible start", dtype=object)
    peak, lowest, struck = (np.full(len(drops), np.nan) for _ in range(3))
    if starts.any():
        s = sweep_points([d for d, ok in zip(drops, starts) if ok], t_end=problem.t_end)
        status[starts] = np.asarray(s.status)
        peak[starts] = np.asarray(s.peak_payload_acceleration) / G
        lowest[starts] = np.asarray(s.lowest_z)
        struck[starts] = np.asarray(s.wall_strikes)
    shape = (n, ns)
    status = status.reshape(shape)
    ok = np.all(status == "success", axis=1)
    peak = peak.reshape(shape)
    rattle = (-lowest).reshape(shape)
    strikes = np.where(np.isnan(struck), 0.0, struck).reshape(shape).sum(axis=1)
    peak_g = np.where(ok, np.max(np.where(status == "success", peak, np.inf), axis=1), np.inf)
    rattle_max = np.where(ok, np.max(rattle, axis=1), np.inf)
    # no strike, and the payload never below the rattle space (a grazing crossing can fall
    # between two steps' guard checks and raise no event)
    clearance = np.array([d.clearance for d in drops]).reshape(shape).min(axis=1)
    feasible = ok & (strikes == 0) & (rattle_max < clearance)
    if problem.g_limit is not None:
        feasible &= peak_g <= problem.g_limit
    return Evaluation(values=values, peak_g=peak_g, rattle=rattle_max, strikes=strikes,
                      ok=ok, feasible=feasible)


@dataclass(frozen=True)
class ParetoPoint:
    """One design of the trade-off front (checked by :func:`decel.simulate`).

    Attributes
    ----------
    values : mapping of str to float
        Design variables [their units].
    peak_payload_g : float
        Robust peak payload acceleration [g].
    rattle_used : float
        Rattle space used [m].
    """

    values: Mapping[str, float]
    peak_payload_g: float
    rattle_used: float


@dataclass(frozen=True)
class Design:
    """The result of :func:`optimize`.

    Attributes
    ----------
    params : DropParams
        The optimal design (the base with the variables set; the base's ``V0``).
    values : mapping of str to float
        The optimal design variables [their units].
    peak_payload_g : float
        Its robust peak payload acceleration [g], from :func:`decel.simulate` on every
        scenario.
    rattle_used : float
        Its rattle space used [m] (the clearance is ``params.clearance``).
    active_constraint : str
        What limits the optimum, every constraint within :data:`ACTIVE_TOL` of its limit,
        tightest first, joined by ", ": ``"wall"`` (the payload just clears the wall),
        ``"g_limit"``, ``"<variable> at its lower bound"`` / ``"... upper bound"``; or
        ``"none"``.
    pareto : tuple of ParetoPoint
        Feasible designs no other feasible design beats in both peak g and rattle space,
        by increasing rattle space, each checked by :func:`decel.simulate`.
    evaluated : int
        Designs judged (global stage and refinement) [-].
    feasible : int
        Feasible designs among them [-].
    """

    params: DropParams
    values: Mapping[str, float]
    peak_payload_g: float
    rattle_used: float
    active_constraint: str
    pareto: tuple[ParetoPoint, ...]
    evaluated: int
    feasible: int


class _Box:
    """The variables' box mapped to the unit cube (log where the range is wide)."""

    def __init__(self, problem: Problem):
        lo = np.array([problem.bounds[n][0] for n in problem.names])
        hi = np.array([problem.bounds[n][1] for n in problem.names])
        self.log = hi / lo > _LOG_SPAN
        self.lo = np.where(self.log, np.log(lo), lo)
        self.hi = np.where(self.log, np.log(hi), hi)

    def values(self, unit: np.ndarray) -> np.ndarray:
        y = self.lo + np.clip(unit, 0.0, 1.0) * (self.hi - self.lo)
        return np.where(self.log, np.exp(np.where(self.log, y, 0.0)), y)

    def unit(self, values: np.ndarray) -> np.ndarray:
        y = np.where(self.log, np.log(np.where(self.log, values, 1.0)), values)
        return (y - self.lo) / (self.hi - self.lo)


def _check(problem: Problem, values: Mapping[str, float]
           ) -> tuple[float, float, float] | None:
    """(robust peak [g], rattle used [m], largest penetration [m], < 0 if clear) by
    :func:`decel.simulate` on every scenario, or None if a scenario fails, strikes the wall
    or exceeds the g limit."""
    peak, rattle, pen = 0.0, 0.0, -math.inf
    for p in scenario_drops(problem, problem.design(values)):
        try:
            r = simulate(p, t_end=problem.t_end)
        except SolverError:
            return None
        d = largest_penetration(r)
        if any(e.kind == "wall" for e in r.events) or d > 0.0:
            return None
        peak = max(peak, r.peak_payload_acceleration / G)
        rattle = max(rattle, float(-np.min(r.z)))
        pen = max(pen, d)
    if problem.g_limit is not None and peak > problem.g_limit:
        return None
    return peak, rattle, pen


def _pareto(ev: Evaluation) -> np.ndarray:
    """Indices of the feasible designs on the (rattle, peak) front, by increasing rattle."""
    idx = np.flatnonzero(ev.feasible)
    idx = idx[np.lexsort((ev.peak_g[idx], ev.rattle[idx]))]
    front, best = [], math.inf
    for i in idx:
        if ev.peak_g[i] < best:
            front.append(i)
            best = ev.peak_g[i]
    return np.array(front, dtype=int)


def _active(problem: Problem, values: Mapping[str, float], peak: float,
            penetration: float) -> str:
    # the wall's margin: how far the payload stays from its walls (the floor raised by the
    # deflection in contact), over the rattle space
    margins = {"wall": -penetration / problem.design(values).clearance}
    if problem.g_limit is not None:
        margins["g_limit"] = (problem.g_limit - peak) / problem.g_limit
    for name, (lo, hi) in problem.bounds.items():
        x = values[name]
        if hi / lo > _LOG_SPAN:  # a wide range is judged in log, as it is searched
            x, lo, hi = math.log(x), math.log(lo), math.log(hi)
        margins[f"{name} at its lower bound"] = (x - lo) / (hi - lo)
        margins[f"{name} at its upper bound"] = (hi - x) / (hi - lo)
    active = sorted((m, name) for name, m in margins.items() if m <= ACTIVE_TOL)
    return ", ".join(name for _, name in active) or "none"


def optimize(problem: Problem, *, samples: int = 2048, seed: int = 0,
             refine: bool = True) -> Design:
    """Find the design that minimises the problem's objective over all its scenarios.

    The global stage judges ``samples`` scrambled Sobol designs over the variables' box
    (in log where a range spans more than a factor 10), all scenarios of all of them in one
    batched :func:`decel.sweep_points` call; the best feasible one starts a Nelder-Mead
    refinement (infeasible designs cost infinity, so it stays feasible). The optimum and the
    Pareto front (robust peak g against rattle space used, feasible designs only) are then
    checked drop by drop with :func:`decel.simulate`; a design that fails the check is left
    out.

    Parameters
    ----------
    problem : Problem
        The design problem.
    samples : int, optional
        Designs of the global stage, >= 8 [-]; default 2048.
    seed : int, optional
        Seed of the Sobol sequence [-].
    refine : bool, optional
        Run the local refinement (default True).

    Returns
    -------
    Design
        The optimum, its active constraint and the Pareto front.

    Raises
    ------
    NoFeasibleDesign
        A ``ValueError``: no sampled design is feasible. The message (and the attributes
        ``best_peak_g`` [g], ``best_values``) gives the best reachable robust peak and its
        design, or says that every design strikes the wall or fails (the attributes None).

    Examples
    --------
    >>> import decel
    >>> from decel.design import Problem
    >>> base = decel.presets["concrete-2m"].replace(payload_height=0.05)
    >>> prob = Problem(base=base, variables={"k": (2000.0, 1e5)}, heights=(2.0,))
    >>> d = optimize(prob, samples=64)
    >>> "wall" in d.active_constraint, bool(d.peak_payload_g < 300.0)
    (True, True)
    """
    if not isinstance(problem, Problem):
        raise ValueError(f"problem = {type(problem).__name__} object: must be a Problem")
    samples = int(samples)
    if samples < 8:
        raise ValueError(f"samples = {samples}: need at least 8")
    box = _Box(problem)
    unit = qmc.Sobol(d=len(problem.names), scramble=True, seed=seed).random(samples)
    ev = evaluate(problem, box.values(unit))
    evaluated = samples
    key = ev.peak_g if problem.objective == "peak" else ev.rattle
    if not ev.feasible.any():
        judged = ev.ok & (ev.strikes == 0)
        if judged.any():
            i = int(np.argmin(np.where(judged, ev.peak_g, np.inf)))
            best = dict(zip(problem.names, ev.values[i].tolist()))
            raise NoFeasibleDesign(f"g_limit [g] = {problem.g_limit!r}: no design in the "
                                   f"bounds meets it; the best reachable robust peak is "
                                   f"{ev.peak_g[i]:.4g} g, at {best}",
                                   best_peak_g=float(ev.peak_g[i]), best_values=best)
        raise NoFeasibleDesign("variables: every sampled design lets the payload strike the "
                               "wall or makes a drop fail; widen the bounds (or the rattle "
                               "space)")
    i0 = int(np.argmin(np.where(ev.feasible, key, np.inf)))
    best_u, best_val = box.unit(ev.values[i0]), float(key[i0])
    extra = []
    if refine:
        def cost(u):
            e = evaluate(problem, box.values(u)[None, :])
            extra.append(e)
            if not e.feasible[0]:
                return math.inf
            return float(e.peak_g[0] if problem.objective == "peak" else e.rattle[0])

        res = minimize(cost, best_u, method="Nelder-Mead",
                       options={"maxfev": _REFINE_FEV, "xatol": 1e-4, "fatol": 1e-4,
                                "initial_simplex": _simplex(best_u)})
        evaluated += len(extra)
        if math.isfinite(res.fun) and res.fun < best_val:
            best_u = np.clip(res.x, 0.0, 1.0)
    best = dict(zip(problem.names, box.values(best_u).tolist()))
    checked = _check(problem, best)
    if checked is None:  # the refinement's last step disagrees with simulate: fall back
        best = dict(zip(problem.names, ev.values[i0].tolist()))
        checked = _check(problem, best)
        if checked is None:
            raise SolverError(f"the best design {best} fails when checked by simulate")
    peak, rattle, pen = checked
    all_ev = _concat([ev, *extra])
    front = _pareto(all_ev)
    if front.size > _PARETO_MAX:
        front = front[np.linspace(0, front.size - 1, _PARETO_MAX).round().astype(int)]
    pareto = []
    for i in front:
        vals = dict(zip(problem.names, all_ev.values[i].tolist()))
        c = _check(problem, vals)
        if c is not None:
            pareto.append(ParetoPoint(values=MappingProxyType(vals), peak_payload_g=c[0],
                                      rattle_used=c[1]))
    return Design(params=problem.design(best), values=MappingProxyType(best),
                  peak_payload_g=peak, rattle_used=rattle,
                  active_constraint=_active(problem, best, peak, pen),
                  pareto=tuple(pareto), evaluated=evaluated,
                  feasible=int(np.count_nonzero(all_ev.feasible)))


def _simplex(u: np.ndarray) -> np.ndarray:
    step = 0.05
    out = np.tile(u, (u.size + 1, 1))
    for i in range(u.size):
        out[i + 1, i] = u[i] + step if u[i] + step <= 1.0 else u[i] - step
    return out


def _concat(evs: list[Evaluation]) -> Evaluation:
    return Evaluation(*(np.concatenate([getattr(e, f) for e in evs]) for f in
                        ("values", "peak_g", "rattle", "strikes", "ok", "feasible")))
