"""Designs judged on every scenario of a problem, all drops in one batched call.

A design is **clear** when, in every scenario, the drop succeeds (the shell does not bottom
out, the payload starts inside its rattle space), the payload never strikes the container's
wall (no ``wall`` event) and never comes below its rattle space (a grazing contact can pass
between two steps' event checks); **feasible** when it is clear and its peak payload
acceleration stays under the problem's g limit (if any).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from decel.constants import G
from decel.design.problem import Problem, dropped
from decel.solvers.drop import initial_state
from decel.solvers.sweeps import sweep_points

__all__ = ["Evaluation", "evaluate", "concat"]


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
        Wall strikes summed over the scenarios [-]; with a liner (``problem.lined``), the
        times it was crushed to its densification.
    ok : numpy.ndarray
        Every scenario's drop succeeded (bool).
    clear : numpy.ndarray
        ``ok``, no strike, and the payload never below its rattle space (bool).
    feasible : numpy.ndarray
        ``clear`` and the peak under the g limit (bool).
    """

    values: np.ndarray
    peak_g: np.ndarray
    rattle: np.ndarray
    strikes: np.ndarray
    ok: np.ndarray
    clear: np.ndarray
    feasible: np.ndarray


def evaluate(problem: Problem, values: np.ndarray, *, scenarios=None) -> Evaluation:
    """Judge designs on every scenario of ``problem``, all drops in one batched call.

    Parameters
    ----------
    problem : Problem
        The design problem.
    values : array_like
        Shape ``(n, n_variables)``: designs, columns in the order of ``problem.names``
        [their units].
    scenarios : sequence of (float, Ground or None), optional
        (drop height [m], ground) pairs to judge on instead of ``problem.scenarios()``
        (e.g. a dense :func:`decel.design.envelope`).

    Returns
    -------
    Evaluation
        Robust peak, rattle space used, strikes and feasibility of each design.
    """
    values = np.atleast_2d(np.asarray(values, dtype=float))
    scen = problem.scenarios() if scenarios is None else tuple(scenarios)
    n, ns = values.shape[0], len(scen)
    drops = []
    for row in values:
        design = problem.guarded(problem.design(dict(zip(problem.names, row))))
        drops += [dropped(design, height, ground) for height, ground in scen]
    # a design whose payload would start inside the wall (its equilibrium outside the rattle
    # space: simulate refuses such a drop) is not run, and not feasible
    starts = np.array([not d.payload or abs(initial_state(d)[2]) < d.clearance for d in drops])
    status = np.full(len(drops), "inadmissible start", dtype=object)
    peak, lowest, struck, dense = (np.full(len(drops), np.nan) for _ in range(4))
    if starts.any():
        s = sweep_points([d for d, ok in zip(drops, starts) if ok], t_end=problem.t_end)
        status[starts] = np.asarray(s.status)
        peak[starts] = np.asarray(s.peak_payload_acceleration) / G
        lowest[starts] = np.asarray(s.lowest_z)
        struck[starts] = np.asarray(s.wall_strikes)
        dense[starts] = np.asarray(s.densified)
    shape = (n, ns)
    status = status.reshape(shape)
    ok = np.all(status == "success", axis=1)
    peak = peak.reshape(shape)
    rattle = (-lowest).reshape(shape)
    strikes = np.where(np.isnan(struck), 0.0, struck).reshape(shape).sum(axis=1)
    if problem.lined:  # a liner is there to be struck: what fails is crushing it through
        strikes = np.where(np.isnan(dense), 0.0, dense).reshape(shape).sum(axis=1)
    peak_g = np.where(ok, np.max(np.where(status == "success", peak, np.inf), axis=1), np.inf)
    rattle_max = np.where(ok, np.max(rattle, axis=1), np.inf)
    # no strike, and the payload never below the rattle space (a grazing crossing can fall
    # between two steps' guard checks and raise no event)
    clearance = np.array([d.clearance for d in drops]).reshape(shape).min(axis=1)
    clear = ok & (strikes == 0) & (rattle_max < clearance)
    feasible = clear.copy()
    if problem.g_limit is not None:
        feasible &= peak_g <= problem.g_limit
    return Evaluation(values=values, peak_g=peak_g, rattle=rattle_max, strikes=strikes,
                      ok=ok, clear=clear, feasible=feasible)



def concat(evs: list[Evaluation]) -> Evaluation:
    """The evaluations ``evs`` joined along their designs.

    Parameters
    ----------
    evs : list of Evaluation
        Evaluations of the same problem, non-empty.

    Returns
    -------
    Evaluation
        One evaluation, the designs of ``evs`` in order.
    """
    return Evaluation(*(np.concatenate([getattr(e, f) for e in evs]) for f in
                        ("values", "peak_g", "rattle", "strikes", "ok", "clear",
                         "feasible")))
