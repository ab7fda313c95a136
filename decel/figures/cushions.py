"""Figures of the chapter "Is it worth it?" (book/cushions.ipynb): the cushions' peaks over the
touchdown speeds, beside the constant-force bound and the operating points."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from decel.cushions.cases import OPERATING_CASES
from decel.figures import style as st
from decel.figures.style import figure, label

__all__ = ["plot_comparison", "plot_grounds", "CUSHION_COLOURS"]

_TOP = 1.0e3  # top of the figure's axis, where a cushion that bottoms out is marked [-]
_BAND = 0.06  # half width of a single-speed case's band [m/s]
#: a colour per cushion
CUSHION_COLOURS = {
    "ideal constant force": "0.35",
    "linear spring": "#6aa84f",
    "crushable pad": "#b45f06",
    "sealed airbag": "#741b47",
    "vented airbag": "#a64d79",
    "nonlinear decelerator": "#0b5394",
}


def plot_comparison(c, cases=OPERATING_CASES) -> Figure:
    """Peak force over weight [-] against touchdown speed [m/s] for each cushion of the
    comparison ``c`` (:func:`decel.cushions.compare`), a cross at the top where it bottoms
    out (it has no peak of its own there), with the bound ``G_min`` (dashed), the design
    speed and the operating points of ``cases`` (:data:`decel.cushions.cases.OPERATING_CASES`)
    as bars along the bottom, each with its name.

    Parameters
    ----------
    c : decel.cushions.Comparison
        The comparison.
    cases : mapping of str to OperatingCase, optional
        The operating points drawn.

    Returns
    -------
    matplotlib.figure.Figure
        One axes (log y).

    Examples
    --------
    >>> import decel
    >>> from decel.cushions import compare
    >>> dev = decel.presets["concrete-2m"].replace(payload_height=0.05, k=15000.0)
    >>> fig = plot_comparison(compare(dev.m, [4.0, 6.0], design_speed=6.0, device=dev))
    >>> len(fig.axes[0].lines) >= 7
    True
    """
    fig, ax = figure(1, 1, height=5.0)
    for name, results in c.results.items():
        col = CUSHION_COLOURS.get(name, "0.2")
        peaks = c.peaks(name)
        bottomed = np.array([r.bottomed for r in results])
        ok = ~bottomed
        ideal = name == "ideal constant force"  # drawn over the pad, which sits on it
        ax.plot(c.speeds[ok], peaks[ok], ":" if ideal else "o-", color=col,
                lw=2.6 if ideal else 1.6, ms=4, label=name, zorder=5 if ideal else 3)
        if bottomed.any():  # no peak of its own: marked at the top, as bottomed
            ax.plot(c.speeds[bottomed], np.full(bottomed.sum(), _TOP), "x", color=col, ms=6,
                    clip_on=False)
    ax.plot(c.speeds, c.bound, "k--", lw=1.2, label="bound G_min = 1 + v^2 / (2 g S)")
    ax.axvline(c.design_speed, color="k", lw=0.8, ls=":")
    ax.set_yscale("log")
    ax.set_ylim(1.0, _TOP)
    strip = ax.get_xaxis_transform()  # x in data, y in axes fraction
    for j, case in enumerate(sorted(cases.values(), key=lambda k: (k.speeds[1] - k.speeds[0],
                                                                   -k.speeds[0]))):
        lo, hi = case.speeds
        if hi - lo < 2 * _BAND:
            lo, hi = lo - _BAND, hi + _BAND
        y = 0.03 + 0.055 * j
        ax.plot([lo, hi], [y, y], color="0.45", lw=4, solid_capstyle="butt",
                transform=strip, clip_on=False)
        if hi - lo > 2.0:  # a wide range: its name above its bar
            ax.text(0.5 * (lo + hi), y + 0.028, case.name, transform=strip, va="center",
                    ha="center", fontsize=8, color="0.3")
            continue
        right = hi < 0.5 * sum(ax.get_xlim())  # the name on the side with room
        ax.text(hi + 0.08 if right else lo - 0.08, y, case.name, transform=strip,
                va="center", ha="left" if right else "right", fontsize=8, color="0.3")
    label(ax, "touchdown speed v", "peak force over weight F / (m g)", xunit="m/s", yunit="-")
    ax.grid(alpha=0.3, which="both")
    st.legend(ax, ncols=2, loc="upper center", bbox_to_anchor=(0.5, -0.16))
    return fig


def plot_grounds(s) -> Figure:
    """Peak force over weight [-] of each cushion on each ground of the ground sensitivity
    ``s`` (:func:`decel.cushions.ground_sensitivity`): one group of bars per cushion, one
    bar per ground, a cross at the top where it bottoms out.

    Parameters
    ----------
    s : decel.cushions.GroundSensitivity
        The cushions on the grounds.

    Returns
    -------
    matplotlib.figure.Figure
        One axes (log y).

    Examples
    --------
    >>> import decel
    >>> from decel.analysis.ground import physical_ground
    >>> from decel.cushions import compare, ground_sensitivity
    >>> dev = decel.presets["concrete-2m"].replace(payload_height=0.05, k=15000.0)
    >>> c = compare(dev.m, [6.0], design_speed=6.0, device=dev)
    >>> g = ground_sensitivity(c, {"concrete": None, "sand": physical_ground("sand")})
    >>> len(plot_grounds(g).axes)
    1
    """
    fig, ax = figure(1, 1, height=4.2)
    names = list(s.results)
    n = len(s.grounds)
    width = 0.8 / n
    shades = np.linspace(0.15, 0.8, n)
    for j, ground in enumerate(s.grounds):
        x = np.arange(len(names)) + (j - 0.5 * (n - 1)) * width
        peaks = np.array([s.peaks(name)[j] for name in names])
        ok = np.isfinite(peaks)
        ax.bar(x[ok], peaks[ok], width * 0.95, color=str(shades[j]), label=ground,
               edgecolor="k", lw=0.4)
        if (~ok).any():
            ax.plot(x[~ok], np.full((~ok).sum(), 0.8 * _TOP), "x", color="k", ms=7)
    ax.set_yscale("log")
    ax.set_ylim(1.0, _TOP)
    ax.set_xticks(np.arange(len(names)))
    ax.set_xticklabels([name.replace(" ", "\n", 1) for name in names], fontsize=8)
    label(ax, "", "peak force over weight F / (m g)", yunit="-")
    ax.grid(alpha=0.3, which="both", axis="y")
    st.legend(ax, ncols=n, loc="upper center", bbox_to_anchor=(0.5, -0.2))
    ax.text(0.01, 0.97, f"v = {s.speed:.2f} m/s; x: bottoms out", transform=ax.transAxes,
            ha="left", va="top", fontsize=8)
    return fig
