"""Figures of the chapter "Is it worth it?" (book/cushions.ipynb): the cushions' peaks over the
touchdown speeds, beside the constant-force bound and the operating points."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from decel.figures import style as st
from decel.figures.style import figure, label

__all__ = ["plot_comparison", "OPERATING_POINTS", "CUSHION_COLOURS"]

_TOP = 1.0e3  # top of the figure's axis, where a cushion that bottoms out is marked [-]

#: operating points, touchdown speed ranges [m/s] (typical values quoted for each use)
OPERATING_POINTS = {
    "small parafoil payloads": (4.1, 4.6),
    "capsule on land": (7.5, 7.7),
    "cargo parachutes": (8.4, 8.6),
}
#: a colour per cushion
CUSHION_COLOURS = {
    "ideal constant force": "0.35",
    "linear spring": "#6aa84f",
    "crushable pad": "#b45f06",
    "sealed airbag": "#741b47",
    "vented airbag": "#a64d79",
    "nonlinear decelerator": "#0b5394",
}


def plot_comparison(c) -> Figure:
    """Peak force over weight [-] against touchdown speed [m/s] for each cushion of the
    comparison ``c`` (:func:`decel.cushions.compare`), a cross at the top where it bottoms
    out (it has no peak of its own there), with the bound ``G_min`` (dashed), the design
    speed and the operating points (shaded).

    Parameters
    ----------
    c : decel.cushions.Comparison
        The comparison.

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
    fig, ax = figure(1, 1, height=4.6)
    for lo, hi in OPERATING_POINTS.values():
        ax.axvspan(lo, hi, color="0.9", zorder=0)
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
    ax.set_ylim(top=_TOP)
    top = _TOP
    for name, (lo, hi) in OPERATING_POINTS.items():
        ax.text(0.5 * (lo + hi), top, name, rotation=90, va="top", ha="center", fontsize=8,
                color="0.35")
    label(ax, "touchdown speed v", "peak force over weight F / (m g)", xunit="m/s", yunit="-")
    ax.grid(alpha=0.3, which="both")
    st.legend(ax, ncols=2, loc="upper center", bbox_to_anchor=(0.5, -0.16))
    return fig
