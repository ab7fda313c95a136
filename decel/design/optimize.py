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
from dataclasses import dataclass, replace
from types import MappingProxyType

import numpy as np
from scipy.optimize import minimize
from scipy.stats import qmc

from decel.analysis.phases import largest_penetration
from decel.constants import G
from decel.design.certify import Certificate, certify, envelope, variable_margins
from decel.design.evaluation import Evaluation, concat, evaluate
from decel.design.problem import Problem, scenario_drops
from decel.model.params import DropParams
from decel.solvers.drop import SolverError, simulate

__all__ = ["optimize", "Design", "ParetoPoint", "evaluate", "Evaluation", "NoFeasibleDesign",
           "ACTIVE_TOL"]

ACTIVE_TOL = 0.02  # a constraint within this relative margin of its limit is active [-]
_REFINE_FEV = 120  # designs the local refinement may evaluate [-]
_PARETO_MAX = 25  # Pareto points checked by simulate (evenly spread along the front) [-]
_LOG_SPAN = 10.0  # a variable whose bounds span more than this factor is searched in log [-]
_ROUNDS = 4  # searches, each with the worst scenarios of the last certificate added [-]
_ADD_PER_ROUND = 3  # failing envelope scenarios added to the problem per round [-]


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
        by increasing rattle space, each judged on the dense envelope of the scenarios.
    evaluated : int
        Designs judged (global stages and refinements of every round) [-].
    feasible : int
        Feasible designs among those of the last round [-].
    certificate : Certificate
        The optimum re-simulated with bounded steps on the dense envelope of the problem's
        scenarios (:func:`decel.design.certify`): its margin to the wall [mm], worst
        scenario and peak, and each variable's margin to the strike boundary
        (``certificate.margins``); ``certificate.certified`` is True.
    rounds : int
        Searches run [-]: 1 if the first optimum held on the envelope, more if the
        envelope's worst scenarios had to be added (at most 4).
    scenarios : tuple of (float, Ground or None)
        The scenarios of the last search: the problem's, then the added ones.
    """

    params: DropParams
    values: Mapping[str, float]
    peak_payload_g: float
    rattle_used: float
    active_constraint: str
    pareto: tuple[ParetoPoint, ...]
    evaluated: int
    feasible: int
    certificate: Certificate
    rounds: int
    scenarios: tuple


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
        if any(e.kind == problem.strike_kind for e in r.events) or d > 0.0:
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
    margins = {"wall": -penetration / problem.guarded(problem.design(values)).clearance}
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
    refinement (infeasible designs cost infinity, so it stays feasible). The optimum is
    checked drop by drop with :func:`decel.simulate` and then **certified**
    (:func:`decel.design.certify`): re-simulated with bounded steps on the dense envelope of
    the scenarios (heights every 0.1 m, grounds between the listed ones). If it strikes,
    grazes or misses the limits anywhere there, the worst (up to three) scenarios of the
    envelope join the problem and the search runs again, up to four rounds. The Pareto front
    (robust peak g against rattle space used, feasible designs only) is judged on the dense
    envelope too; a point that fails there is left out.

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
        A ``ValueError``: no sampled design is feasible (designs whose payload would start
        outside its rattle space count as failures), or none holds on the dense envelope
        within four rounds. The message (and the attributes ``best_peak_g`` [g],
        ``best_values``) gives the best reachable robust peak and its design when only the
        g limit is missed, or says that every design strikes the wall or fails (the
        attributes None).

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
    evaluated, rounds = 0, 0
    current = problem
    for _ in range(_ROUNDS):
        rounds += 1
        best, peak, rattle, pen, all_ev, n = _search(current, samples, seed, refine)
        evaluated += n
        cert = certify(problem, best)
        if cert.certified:
            break
        # the worst scenarios of the envelope join the problem, and the search runs again
        current = replace(current, extra_scenarios=current.extra_scenarios
                          + cert.failing_scenarios[:_ADD_PER_ROUND])
    else:
        raise NoFeasibleDesign(
            f"no design found that holds on the dense envelope of the scenarios after "
            f"{_ROUNDS} rounds (the last fails at {len(cert.failing_scenarios)} scenarios, "
            f"e.g. H = {cert.failing_scenarios[0][0]:g} m on "
            f"{cert.failing_scenarios[0][1].name if cert.failing_scenarios[0][1] else 'the base'}"
            "); widen the bounds or give the payload more rattle space")
    # the certified optimum's distance, variable by variable, to the strike boundary
    cert = replace(cert, margins=variable_margins(problem, best, envelope(problem)))
    pareto = _certified_front(problem, all_ev)
    return Design(params=problem.design(best), values=MappingProxyType(best),
                  peak_payload_g=peak, rattle_used=rattle,
                  active_constraint=_active(problem, best, peak, pen),
                  pareto=pareto, evaluated=evaluated,
                  feasible=int(np.count_nonzero(all_ev.feasible)), certificate=cert,
                  rounds=rounds, scenarios=current.scenarios())


def _search(problem: Problem, samples: int, seed: int, refine: bool):
    """The global Sobol stage and the local refinement on ``problem``'s own scenarios:
    (best values, its robust peak [g], rattle used [m], largest penetration [m], every
    evaluation, designs judged)."""
    box = _Box(problem)
    unit = qmc.Sobol(d=len(problem.names), scramble=True, seed=seed).random(samples)
    ev = evaluate(problem, box.values(unit))
    evaluated = samples
    key = ev.peak_g if problem.objective == "peak" else ev.rattle
    if not ev.feasible.any():
        _infeasible(problem, ev)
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
    return best, peak, rattle, pen, concat([ev, *extra]), evaluated


def _certified_front(problem: Problem, all_ev: Evaluation) -> tuple[ParetoPoint, ...]:
    """The Pareto front of ``all_ev``, each point judged on the dense envelope (batched
    drops of the compiled engine); points that strike, graze or miss the g limit there are
    left out."""
    front = _pareto(all_ev)
    if front.size > _PARETO_MAX:
        front = front[np.linspace(0, front.size - 1, _PARETO_MAX).round().astype(int)]
    if front.size == 0:
        return ()
    dense = evaluate(problem, all_ev.values[front], scenarios=envelope(problem))
    return tuple(ParetoPoint(values=MappingProxyType(dict(zip(problem.names, dense.values[k]
                                                               .tolist()))),
                             peak_payload_g=float(dense.peak_g[k]),
                             rattle_used=float(dense.rattle[k]))
                 for k in range(front.size) if dense.feasible[k])


def _infeasible(problem: Problem, ev: Evaluation) -> None:
    """Raise NoFeasibleDesign saying why no sampled design is feasible."""
    if problem.g_limit is not None and ev.clear.any():
        i = int(np.argmin(np.where(ev.clear, ev.peak_g, np.inf)))
        best = dict(zip(problem.names, ev.values[i].tolist()))
        raise NoFeasibleDesign(f"g_limit [g] = {problem.g_limit!r}: no design in the "
                               f"bounds meets it; the best reachable robust peak is "
                               f"{ev.peak_g[i]:.4g} g, at {best}",
                               best_peak_g=float(ev.peak_g[i]), best_values=best)
    n, started = ev.ok.size, int(np.count_nonzero(ev.ok))
    raise NoFeasibleDesign(
        f"variables: none of the {n} sampled designs is feasible ({n - started} fail or "
        f"would start with the payload outside its rattle space, the other {started} let "
        "the payload strike or graze the wall"
        + (f" or come within wall_margin = {problem.wall_margin:g} m of it"
           if problem.wall_margin else "")
        + "); widen the bounds, or give the payload more rattle space")


def _simplex(u: np.ndarray) -> np.ndarray:
    step = 0.05
    out = np.tile(u, (u.size + 1, 1))
    for i in range(u.size):
        out[i + 1, i] = u[i] + step if u[i] + step <= 1.0 else u[i] - step
    return out
