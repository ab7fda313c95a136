"""Figures of the chapter "The 2 m drop on concrete" (book/concrete.ipynb).

- :func:`plot_impact`: Fig. "theoryexp3concrete" rebuilt: container height from the impact,
  the payload's height above ground (the paper's inset, as a panel), accelerations of the
  container (solid) and the payload (dashed), one colour per model variant;
- :func:`plot_timeline`: Fig. "theoryexp3concrete2" rebuilt for one variant: container and
  payload heights with the rattle-space stripe of the container walls, the accelerations,
  and phases I-IV placed by :func:`decel.analysis.phases.impact_phases`;
- :func:`plot_dissipation`: cumulative dissipated work by channel and the dissipation power
  of the two groups (impact deformation, regular friction), with the stage boundaries;
- :func:`plot_complete`: the container height over the complete motion until rest, both
  variants, lift-offs marked.

Functions take :class:`decel.solvers.drop.DropResult` objects and return the figure; time axes in
ms,
heights in mm, accelerations in g, energies in J, powers in W.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from matplotlib.figure import Figure

from decel import _validate as v
from decel.analysis.phases import Phase, impact_phases
from decel.figures import style as st
from decel.figures.energy_balance import CHANNEL_LABELS
from decel.figures.style import VARIANT_COLOURS, figure, label
from decel.model.params import DropParams
from decel.paper.claims.concrete import (
    FRICTION_CHANNELS,
    IMPACT_CHANNELS,
    WALL_CHANNELS,
    Stages,
    dissipation_groups,
    rest_time,
)
from decel.solvers.drop import DropResult

__all__ = ["R_PERP", "rattle_space", "IMPACT_SPAN", "TIMELINE_SPAN", "PHASE_COLOURS",
           "CHANNEL_COLOURS", "cycle_phases",
           "plot_impact", "plot_timeline", "plot_dissipation", "plot_complete",
           "plot_strike_map"]

R_PERP = 0.16  # equatorial (horizontal) outer radius of the container, 2 R_perp = 0.32 m [m]
IMPACT_SPAN = 0.12  # time span of Fig. "theoryexp3concrete" (not printed) [s]
TIMELINE_SPAN = 0.4  # time span of Fig. "theoryexp3concrete2" (not printed) [s]
_MS = 1e3  # s -> ms
_REST_MARGIN = 1.05  # time axis of plot_complete: this times the last rest time [-]
_MM = 1e3  # m -> mm
#: shading of phases I-IV
PHASE_COLOURS = {"I": "#f4cccc", "II": "#fce5cd", "III": "#d9ead3", "IV": "#cfe2f3"}
#: colour of each dissipation channel
CHANNEL_COLOURS = {"stokes": "#6aa84f", "rayleigh": "#93c47d", "coulomb_ground": "#38761d",
                   "payload_viscous": "#3d85c6", "payload_coulomb": "#9fc5e8", "air": "#b4a7d6",
                   "release": "#b6d7a8", "wall_damping": "#e06666"}


def _check_result(name: str, result) -> DropResult:
    if not isinstance(result, DropResult):
        raise ValueError(f"{name} = {type(result).__name__} object: must be a DropResult")
    return result


def _check_results(results) -> Mapping[str, DropResult]:
    if not isinstance(results, Mapping) or not results:
        raise ValueError("results: must be a non-empty mapping variant -> DropResult")
    for key, r in results.items():
        _check_result(f"results[{key!r}]", r)
    return results


def cycle_phases(result: DropResult, *, t_max: float | None = None) -> list[Phase]:
    """Phases of :func:`decel.analysis.phases.impact_phases` that lie inside their own impact cycle
    (before the next touch-down, ``t0 < t1``) and end by ``t_max`` [s] (default: run end).

    Parameters
    ----------
    result : decel.solvers.drop.DropResult
        The run.
    t_max : float or None, optional
        Latest end of a phase that is kept [s]; None (default): the end of the run.

    Returns
    -------
    list of decel.analysis.phases.Phase
        The phases kept, in the order of :func:`decel.analysis.phases.impact_phases`, each with
        its ``label``, ``cycle`` and times ``t0``, ``t1`` [s].
    """
    _check_result("result", result)
    t_end = float(result.t[-1]) if t_max is None else t_max
    touches = [0.0] if result.params.gap == 0.0 else []
    touches += [e.t for e in result.events if e.kind == "touch"]
    out = []
    for ph in impact_phases(result):
        nxt = touches[ph.cycle + 1] if ph.cycle + 1 < len(touches) else np.inf
        if ph.t0 < ph.t1 <= min(nxt, t_end):
            out.append(ph)
    return out


def rattle_space(params: DropParams) -> tuple[float, float]:
    """The stripe of Fig. "theoryexp3concrete2": ``(wall, clearance)`` [m], from the model's
    own rattle space (:attr:`decel.DropParams.clearance`, one definition for the model, the
    phases, the explorer and the chapters).

    ``wall = L0 - h_wall`` is the inner polar radius; ``clearance = wall - payload_height / 2``
    is how far the payload's centre can move from the container's centre before the payload
    touches a wall. The payload's size is not printed: the default ``payload_height`` (0.13 m)
    is the book's reading of the suspension geometry, a "square shaped" box whose half size is
    what the horizontal springs of length ``l1`` leave inside the inner equatorial radius,
    ``R_perp - h_wall - l1`` (:data:`R_PERP`).

    Parameters
    ----------
    params : decel.model.params.DropParams
        The drop; its ``L0``, ``h_wall`` and ``payload_height`` [m] are read.

    Returns
    -------
    wall : float
        Inner polar radius ``L0 - h_wall`` [m].
    clearance : float
        Largest distance of the payload's centre from the container's centre before the
        payload touches a wall, ``params.clearance`` [m].

    Examples
    --------
    >>> import decel
    >>> wall, clearance = rattle_space(decel.presets["concrete-2m"])
    >>> round(wall, 5), round(clearance, 5)
    (0.11522, 0.05022)
    """
    if not isinstance(params, DropParams):
        raise ValueError(f"params = {type(params).__name__} object: must be a DropParams")
    return params.L0 - params.h_wall, params.clearance


def _window(result: DropResult, t_max: float) -> np.ndarray:
    return result.t <= t_max


def plot_impact(results: Mapping[str, DropResult], *, t_max: float = IMPACT_SPAN) -> Figure:
    """Fig. "theoryexp3concrete" rebuilt from one run per variant, over ``[0, t_max]`` [s].

    Top: the container's height ``Z`` [mm] from the impact (``Z(0) = L0``); middle (the
    paper's inset): the payload's height above ground ``Z + z`` [mm]. Bottom: the
    accelerations [g] of the
    container ``Z''`` (solid) and of the payload ``Z'' + z''`` (dashed), with the free-fall
    value ``-g`` that both have just before the impact (dotted).

    Parameters
    ----------
    results : mapping of str to decel.solvers.drop.DropResult
        Variant name -> its run (non-empty); the colours follow
        :data:`decel.figures.style.VARIANT_COLOURS`.
    t_max : float, optional
        End of the plotted window, > 0 [s]; default :data:`IMPACT_SPAN` (0.12 s).

    Returns
    -------
    matplotlib.figure.Figure
        Three panels sharing the time axis [ms]: container height, payload height [mm],
        accelerations [g].

    Examples
    --------
    >>> import decel
    >>> p = decel.presets["concrete-2m"]
    >>> rs = {v: decel.simulate(p, t_end=0.05, variant=v) for v in ("consistent", "paper")}
    >>> fig = plot_impact(rs, t_max=0.05)
    >>> len(fig.axes)
    3
    """
    _check_results(results)
    t_max = v.positive("t_max", t_max, "s")
    fig, (ax_z, ax_p, ax_a) = figure(3, 1, height=8.0, sharex=True,
                                     gridspec_kw={"height_ratios": [2, 2, 3]})
    for variant, r in results.items():
        c = VARIANT_COLOURS.get(variant, "0.3")
        w = _window(r, t_max)
        t = r.t[w] * _MS
        g = r.params.g
        ax_z.plot(t, r.Z[w] * _MM, color=c, label=f"{variant}: container $Z$")
        ax_p.plot(t, (r.Z[w] + r.z[w]) * _MM, color=c, ls="--",
                  label=f"{variant}: payload $Z + z$")
        ax_a.plot(t, r.Zddot[w] / g, color=c, label=f"{variant}: container $\\ddot Z$")
        ax_a.plot(t, r.payload_acceleration[w] / g, color=c, ls="--",
                  label=f"{variant}: payload $\\ddot Z + \\ddot z$")
    ax_a.axhline(-1.0, color="0.4", lw=0.8, ls=":", label="$-g$ (free fall)")
    ax_z.axhline(next(iter(results.values())).params.L0 * _MM, color="0.5", lw=0.8, ls=":")
    label(ax_z, "", "container height $Z$", yunit="mm")
    st.legend(ax_z, loc="lower right")
    st.title(ax_z, 'Fig. "theoryexp3concrete": 2 m drop on concrete, fitted set')
    label(ax_p, "", "payload height $Z + z$", yunit="mm")
    st.legend(ax_p, loc="lower right")
    label(ax_a, "t", "acceleration", xunit="ms", yunit="g")
    st.legend(ax_a, ncol=2)
    for ax in (ax_z, ax_p, ax_a):
        ax.grid(alpha=0.3)
    return fig


def plot_timeline(result: DropResult, *, wall: float, clearance: float,
                  t_max: float = TIMELINE_SPAN) -> Figure:
    """Fig. "theoryexp3concrete2" rebuilt for one run, over ``[0, t_max]`` [s].

    Top: container height ``Z`` (solid) and payload height ``Z + z`` (dashed) [mm]; the grey
    stripe spans the inner walls ``Z +- wall`` [m] (inner radius), the darker core
    ``Z +- clearance`` [m] the positions the payload's centre can take without touching a
    wall. Bottom: the accelerations [g], container solid, payload dashed, ``-g`` dotted.
    Phases I-IV (:func:`cycle_phases`) are shaded and labelled in both panels.

    Parameters
    ----------
    result : decel.solvers.drop.DropResult
        The run; its ``variant`` sets the colour of the container's lines.
    wall : float
        Half-width of the grey stripe, the inner radius of the container, > 0 [m] (e.g. from
        :func:`rattle_space`).
    clearance : float
        Half-width of the darker core, in (0, ``wall``) [m] (e.g. from :func:`rattle_space`).
    t_max : float, optional
        End of the plotted window, > 0 [s]; default :data:`TIMELINE_SPAN` (0.4 s).

    Returns
    -------
    matplotlib.figure.Figure
        Two panels sharing the time axis [ms]: heights [mm] (top), accelerations [g] (bottom).

    Examples
    --------
    >>> import decel
    >>> r = decel.simulate(decel.presets["concrete-2m"], t_end=0.1)
    >>> fig = plot_timeline(r, wall=0.115, clearance=0.05, t_max=0.1)
    >>> len(fig.axes)
    2
    """
    _check_result("result", result)
    wall = v.positive("wall", wall, "m")
    clearance = v.in_range("clearance", clearance, 0.0, wall, "m")
    t_max = v.positive("t_max", t_max, "s")
    w = _window(result, t_max)
    t = result.t[w] * _MS
    Z, z = result.Z[w], result.z[w]
    g = result.params.g
    c = VARIANT_COLOURS.get(result.variant, "0.3")
    fig, (ax_z, ax_a) = figure(2, 1, height=6.6, sharex=True)
    ax_z.fill_between(t, (Z - wall) * _MM, (Z + wall) * _MM, color="0.88", lw=0,
                      label=r"inner walls $Z \pm R_{in}$")
    ax_z.fill_between(t, (Z - clearance) * _MM, (Z + clearance) * _MM, color="0.75", lw=0,
                      label="payload centre clear of the walls")
    ax_z.plot(t, Z * _MM, color=c, label="container $Z$")
    ax_z.plot(t, (Z + z) * _MM, color="k", ls="--", lw=1.2, label="payload $Z + z$")
    ax_a.plot(t, result.Zddot[w] / g, color=c, label=r"container $\ddot Z$")
    ax_a.plot(t, result.payload_acceleration[w] / g, color="k", ls="--", lw=1.2,
              label=r"payload $\ddot Z + \ddot z$")
    ax_a.axhline(-1.0, color="0.4", lw=0.8, ls=":")
    ax_z.axhline(0.0, color="k", lw=1.0)
    ax_z.annotate("ground", (t[-1], 0.0), ha="right", va="top",
                  fontsize=st.FONT_SIZES["annotation"])
    for ph in cycle_phases(result, t_max=t_max):
        for ax in (ax_z, ax_a):
            ax.axvspan(ph.t0 * _MS, ph.t1 * _MS, color=PHASE_COLOURS[ph.label], lw=0,
                       zorder=0, alpha=0.7)
        ax_a.annotate(ph.label, (0.5 * (ph.t0 + ph.t1) * _MS, 1.0),
                      xycoords=("data", "axes fraction"), ha="center", va="bottom",
                      fontsize=st.FONT_SIZES["annotation"], fontweight="bold")
    label(ax_z, "", "height", yunit="mm")
    st.legend(ax_z, loc="upper left")
    st.title(ax_z, f'Fig. "theoryexp3concrete2" ({result.variant} variant)', pad=4)
    label(ax_a, "t", "acceleration", xunit="ms", yunit="g")
    st.legend(ax_a, loc="upper right")
    return fig


def _power(t: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Mid-times and rates of a cumulative curve between consecutive distinct samples."""
    dt = np.diff(t)
    keep = dt > 0.0
    return 0.5 * (t[1:] + t[:-1])[keep], (np.diff(x)[keep] / dt[keep])


def plot_dissipation(result: DropResult, *, stages: Stages, t_max: float | None = None
                     ) -> Figure:
    """Dissipation of one run by channel (top, stacked, cumulative [J]) and the power [W] of
    the impact-deformation and regular-friction groups (bottom), up to ``t_max`` [s] (default
    twice the end of stage 2), with the boundaries of ``stages`` (:class:`Stages`).

    Parameters
    ----------
    result : decel.solvers.drop.DropResult
        The run.
    stages : decel.paper.claims.concrete.Stages
        Boundaries of the two dissipation stages [s]; ``lift`` and ``end`` are drawn.
    t_max : float or None, optional
        End of the plotted window, > 0 [s]; None (default): ``2 * stages.end``, or
        ``3 * stages.lift`` if stage 2 is empty (``end <= lift``).

    Returns
    -------
    matplotlib.figure.Figure
        Two panels sharing the time axis [ms]: dissipated work [J] (top), power [W] (bottom).

    Examples
    --------
    >>> import decel
    >>> from decel.paper.claims import concrete as cc
    >>> r = decel.simulate(decel.presets["concrete-2m"], t_end=0.3)
    >>> fig = plot_dissipation(r, stages=cc.stages(r))
    >>> len(fig.axes)
    2
    """
    _check_result("result", result)
    if not isinstance(stages, Stages):
        raise ValueError(f"stages = {type(stages).__name__} object: must be a Stages")
    span = 2.0 * stages.end if stages.end > stages.lift else 3.0 * stages.lift
    t_max = span if t_max is None else v.positive("t_max", t_max, "s")
    w = _window(result, t_max)
    t = result.t[w]
    E = result.energy
    fig, (ax_d, ax_p) = figure(2, 1, height=6.2, sharex=True)
    keys = IMPACT_CHANNELS + FRICTION_CHANNELS + WALL_CHANNELS
    ax_d.stackplot(t * _MS, *[np.asarray(E[k])[w] for k in keys],
                   colors=[CHANNEL_COLOURS[k] for k in keys],
                   labels=[CHANNEL_LABELS[k] for k in keys])
    label(ax_d, "", "dissipated work", yunit="J")
    st.legend(ax_d, loc="upper left", ncol=2)
    groups = dissipation_groups(result)
    styles = {"impact deformation": {"color": CHANNEL_COLOURS["coulomb_ground"]},
              "regular friction": {"color": CHANNEL_COLOURS["payload_viscous"]},
              "wall strikes": {"color": CHANNEL_COLOURS["wall_damping"]}}
    for name, x in groups.items():
        tm, pw = _power(t, x[w])
        ax_p.plot(tm * _MS, pw, label=name, **styles[name])
    label(ax_p, "t", "dissipation power", xunit="ms", yunit="W")
    st.legend(ax_p)
    for ax in (ax_d, ax_p):
        for x in (stages.lift, stages.end):
            ax.axvline(x * _MS, color="k", lw=0.8, ls="--")
        ax.grid(alpha=0.3)
    for x, txt in ((stages.lift, "end of stage 1"), (stages.end, "end of stage 2")):
        ax_p.annotate(txt, (x * _MS, 0.95), xycoords=("data", "axes fraction"), rotation=90,
                      ha="right", va="top", fontsize=st.FONT_SIZES["annotation"])
    st.title(ax_d, f"dissipation by channel ({result.variant} variant)")
    return fig


def plot_complete(results: Mapping[str, DropResult]) -> Figure:
    """Container height ``Z`` [mm] against time [s] over the complete runs (one per variant),
    with a marker at each lift-off; the time axis ends shortly after the last rest time
    (:func:`decel.paper.claims.concrete.rest_time`), or at the end of the runs.

    Parameters
    ----------
    results : mapping of str to decel.solvers.drop.DropResult
        Variant name -> its run (non-empty), each best run until the container rests (e.g.
        :func:`decel.paper.claims.concrete.complete_run`).

    Returns
    -------
    matplotlib.figure.Figure
        One axes: the height [mm] against time [s], one line per run with its lift-offs.

    Examples
    --------
    >>> import decel
    >>> r = decel.simulate(decel.presets["concrete-2m"], t_end=1.0)
    >>> len(plot_complete({"consistent": r}).axes)
    1
    """
    _check_results(results)
    fig, ax = figure(1, 1, height=3.6)
    ends = []
    for variant, r in results.items():
        rest = rest_time(r)
        ends.append(float(r.t[-1]) if rest is None else _REST_MARGIN * rest)
        c = VARIANT_COLOURS.get(variant, "0.3")
        lifts = np.array([e.t for e in r.events if e.kind == "lift"])
        ax.plot(r.t, r.Z * _MM, color=c, label=f"{variant}: {lifts.size} lift-offs")
        ax.plot(lifts, np.interp(lifts, r.t, r.Z) * _MM, "^", color=c, ms=5)
    ax.set_xlim(0.0, max(ends))
    label(ax, "t", "container height Z", xunit="s", yunit="mm")
    st.legend(ax)
    ax.grid(alpha=0.3)
    return fig


_STRIKE_COLOURS = ("#0b5394", "#b45f06", "#38761d", "#741b47")  # one per contact stiffness


def plot_strike_map(sm, *, book: tuple[float, float] | None = None) -> Figure:
    """The payload's peak [g] against the wall's restitution [-], one line per contact
    stiffness, with the free-strike estimate ``v_in sqrt(k / m) f(e)`` dashed beside each
    (log y axis) and, if given, the book's earlier wall law as a star.

    Parameters
    ----------
    sm : decel.analysis.strikes.StrikeMap
        The strike map (:func:`decel.analysis.strikes.strike_map`), at most four
        stiffnesses.
    book : (float, float) or None, optional
        ``(restitution [-], peak [g])`` of the same drop on the book's earlier
        Hunt-Crossley wall (its restitution at the strike's speed), drawn as a star (None:
        not drawn).

    Returns
    -------
    matplotlib.figure.Figure
        One axes: peak payload acceleration [g] against restitution [-].

    Examples
    --------
    >>> import decel
    >>> from decel.analysis.strikes import strike_map
    >>> sm = strike_map(decel.presets["concrete-2m"], restitutions=[0.3, 0.6],
    ...                 stiffnesses=[1e6])
    >>> len(plot_strike_map(sm).axes[0].lines)
    2
    """
    if sm.stiffness.size > len(_STRIKE_COLOURS):
        raise ValueError(f"sm: {sm.stiffness.size} stiffnesses; at most "
                         f"{len(_STRIKE_COLOURS)} can be drawn")
    fig, ax = figure(1, 1, height=4.4)
    for i, k in enumerate(sm.stiffness):
        c = _STRIKE_COLOURS[i]
        ax.plot(sm.restitution, sm.peak_g[i], "o-", color=c, ms=4,
                label=f"k_wall = {k:.0e} N/m")
        ax.plot(sm.restitution, sm.estimate_g[i], "--", color="k", lw=0.9,
                label="free-strike estimate" if i == 0 else None)
    if book is not None:
        ax.plot([book[0]], [book[1]], "*", color="k", ms=11,
                label=f"book's earlier wall (Hunt-Crossley): {book[1]:.0f} g")
    ax.set_yscale("log")
    label(ax, "restitution of the wall e", "peak payload acceleration", xunit="-",
          yunit="g")
    st.legend(ax, ncols=2, loc="upper center", bbox_to_anchor=(0.5, -0.16))
    ax.grid(alpha=0.3, which="both")
    return fig
