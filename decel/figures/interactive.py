"""Precomputed interactive figures of the page "Interactive figures" (book/interactive.ipynb).

For the static, offline HTML book (no kernel): matplotlib animations embedded with
``Animation.to_jshtml()`` (frames as base64 PNG, a slider and play buttons in inline
JavaScript). :func:`offline_jshtml` removes the one thing of matplotlib's player that loads
from the network (a Font Awesome stylesheet on a CDN, for the button icons) and puts plain
Unicode symbols in the buttons instead.

- :func:`payload_sweep_animation`: the payload (and container) acceleration against time, one
  frame per spring stiffness k, from one :func:`decel.sweep` with ``t_eval``;
- :func:`spring_force_animation`: the spring force ``f(z)`` over the pretension ``l1 / l0``.

The paper's own figures were not distributed; neither rebuilds one.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

import numpy as np
from matplotlib.animation import FuncAnimation
from matplotlib.figure import Figure

from decel import _validate as v
from decel import springs
from decel.constants import G
from decel.figures.style import VARIANT_COLOURS
from decel.model.params import DropParams
from decel.solvers.sweeps import SweepResult, sweep

__all__ = ["offline_jshtml", "payload_sweep_animation", "spring_force_animation"]

_DPI = 60  # frame resolution [dots per inch]: small pages
_SIZE = (6.4, 3.4)  # frame size [in]
_INTERVAL = 600  # time between frames when playing [ms]
_N_T = 301  # samples of each time series [-]
_Z_SPAN = 1.5  # half-width of the force plot in units of the largest l1 [-]
_CDN_LINK = re.compile(r"<link[^>]*font-awesome[^>]*>", re.DOTALL)
#: Font Awesome classes of matplotlib's player buttons -> symbols every basic font has
_ICONS = {
    "fa fa-minus": "&#8722;", "fa fa-fast-backward": "|&#9664;&#9664;",
    "fa fa-step-backward": "|&#9664;", "fa fa-play fa-flip-horizontal": "&#9664;",
    "fa fa-pause": "||", "fa fa-play": "&#9654;", "fa fa-step-forward": "&#9654;|",
    "fa fa-fast-forward": "&#9654;&#9654;|", "fa fa-plus": "+",
}


def offline_jshtml(anim) -> str:
    """``anim.to_jshtml()`` without the CDN stylesheet; button icons as Unicode text.
    Raises ValueError if anything else in the player still names a remote address.

    Parameters
    ----------
    anim : matplotlib.animation.Animation
        The animation to embed.

    Returns
    -------
    str
        The HTML of the player (frames, slider and buttons), with no remote address.
    """
    html = _CDN_LINK.sub("", anim.to_jshtml())
    for cls, symbol in _ICONS.items():
        html = html.replace(f'<i class="{cls}"></i>', symbol)
    remote = re.findall(r"(?:https?:)?//[\w.-]+\.[a-z]{2,}[^\s\"'`]*", html)
    if remote or "<i class=" in html:
        raise ValueError(f"animation player still loads or needs {remote or 'icon fonts'}")
    return html


def _figure():

    fig = Figure(figsize=_SIZE, dpi=_DPI, layout="constrained")
    return fig, fig.subplots()


def payload_sweep_animation(
    params: DropParams, *, k_values: Sequence[float], t_end: float,
    variant: str = "consistent",
):
    """Animation (one frame per k [N/m]) of the payload and container accelerations [g]
    against time [ms], from one :func:`decel.sweep` over ``k``; returns (animation, sweep).

    Parameters
    ----------
    params : decel.model.params.DropParams
        The drop whose spring stiffness ``k`` is swept.
    k_values : sequence of float
        Spring stiffnesses, at least two, one frame each [N/m].
    t_end : float
        Simulated time and end of the time axis, > 0 [s].
    variant : str, optional
        Model variant, ``"consistent"`` (default) or ``"paper"``.

    Returns
    -------
    anim : matplotlib.animation.FuncAnimation
        One frame per ``k``: the accelerations [g] against t [ms], the peaks [g] in the title.
    sweep : decel.solvers.sweeps.SweepResult
        The sweep over ``k``, with series at 301 times from 0 to ``t_end`` [s].

    Examples
    --------
    >>> import decel
    >>> anim, s = payload_sweep_animation(decel.presets["energy-balance"],
    ...                                   k_values=[800.0, 1600.0], t_end=0.05)
    >>> s.series["payload_acceleration"].shape, offline_jshtml(anim).count("data:image/png")
    ((2, 301), 2)
    """
    ks = np.asarray(k_values, dtype=float)
    if ks.ndim != 1 or ks.size < 2:
        raise ValueError(f"k_values [N/m] = {k_values!r}: need at least two values")
    t_end = v.positive("t_end", t_end, "s")
    t = np.linspace(0.0, t_end, _N_T)
    s: SweepResult = sweep(params, over={"k": ks}, t_end=t_end, variant=variant, t_eval=t,
                           workers=1)
    acc = s.series["payload_acceleration"] / G
    box = s.series["Zddot"] / G
    fig, ax = _figure()
    (c_line,) = ax.plot(t * 1e3, box[0], color="0.6", lw=1.0, label="container Z''")
    (p_line,) = ax.plot(t * 1e3, acc[0], color=VARIANT_COLOURS[variant], lw=1.6,
                        label="payload Z'' + z''")
    lo, hi = min(acc.min(), box.min()), max(acc.max(), box.max())
    ax.set_ylim(lo - 0.05 * (hi - lo), hi + 0.05 * (hi - lo))
    ax.set_xlabel("t [ms]")
    ax.set_ylabel("acceleration [g]")
    ax.legend(loc="upper right", fontsize=8, frameon=False)
    ax.grid(lw=0.3)
    title = ax.set_title("", fontsize=9)

    def frame(i):
        p_line.set_ydata(acc[i])
        c_line.set_ydata(box[i])
        pay, cont = s.peak_payload_acceleration[i] / G, s.peak_container_acceleration[i] / G
        title.set_text(f"k = {ks[i]:.0f} N/m: peak payload {pay:.1f} g, container {cont:.1f} g "
                       f"({variant})")
        return p_line, c_line, title

    return FuncAnimation(fig, frame, frames=ks.size, interval=_INTERVAL, blit=False), s


def spring_force_animation(*, k: float, l0: float, ratios: Sequence[float]):
    """Animation (one frame per pretension ``l1 / l0`` >= 1) of the spring force [N] against
    ``z`` [mm], with the force without pretension for reference.

    Parameters
    ----------
    k : float
        Stiffness of each of the four springs [N/m].
    l0 : float
        Rest length of each spring [m].
    ratios : sequence of float
        Pretensions ``l1 / l0``, at least two, each >= 1, one frame each [-].

    Returns
    -------
    matplotlib.animation.FuncAnimation
        One frame per ratio over ``|z| <= 1.5 l0 max(ratios)``; the title gives the linear
        stiffness ``k1 = -f'(0)`` [N/m].

    Examples
    --------
    >>> anim = spring_force_animation(k=1200.0, l0=0.09, ratios=[1.0, 1.2])
    >>> "<script" in offline_jshtml(anim)
    True
    """
    r = np.asarray(ratios, dtype=float)
    if r.ndim != 1 or r.size < 2 or np.any(~np.isfinite(r)) or r.min() < 1.0:
        raise ValueError(f"ratios [-] = {ratios!r}: need at least two values l1/l0 >= 1")
    z = np.linspace(-_Z_SPAN * l0 * r.max(), _Z_SPAN * l0 * r.max(), 201)
    forces = np.array([springs.force(z, k=k, l0=l0, l1=l0 * x) for x in r])
    fig, ax = _figure()
    ax.plot(z * 1e3, springs.force(z, k=k, l0=l0, l1=l0), color="0.6", ls=":",
            label="no pretension (l1 = l0)")
    (line,) = ax.plot(z * 1e3, forces[0], color=VARIANT_COLOURS["consistent"], lw=1.6,
                      label="f(z)")
    ax.set_ylim(1.05 * forces.min(), 1.05 * forces.max())
    ax.set_xlabel("z [mm]")
    ax.set_ylabel("f [N]")
    ax.legend(loc="upper right", fontsize=8, frameon=False)
    ax.grid(lw=0.3)
    title = ax.set_title("", fontsize=9)

    def frame(i):
        line.set_ydata(forces[i])
        k1 = -springs.force_derivative(0.0, k=k, l0=l0, l1=l0 * r[i])
        title.set_text(f"l1/l0 = {r[i]:.2f}: linear stiffness k1 = {k1:.0f} N/m")
        return line, title

    return FuncAnimation(fig, frame, frames=r.size, interval=_INTERVAL, blit=False)
