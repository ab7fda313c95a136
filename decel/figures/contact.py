"""Figures of the chapter "Contact energy and the phase transition" (book/contact.ipynb).

Every function takes the shell's force coefficients ``a`` [N/m^(1/2)], ``b`` [N/m^2], ``c`` [N]
and critical deflection ``e_c`` [m] of :mod:`decel.contact` (or the inputs they come from),
computes what it plots with :mod:`decel.contact` and :mod:`decel.exact`, and returns the
matplotlib figure. Deflections are plotted in mm, times in ms.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from matplotlib.figure import Figure

from decel import _validate as v
from decel import contact, exact
from decel.contact import elastic
from decel.figures import style as st
from decel.figures.style import figure, label

__all__ = [
    "plot_critical_ratio",
    "plot_branches",
    "plot_pingpong",
    "plot_period_amplitude",
    "plot_modulus_estimates",
    "plot_elastic_shell",
]

MM = 1e3  # metres -> millimetres [mm/m]
MS = 1e3  # seconds -> milliseconds [ms/s]
FORCE_SCALE = 100.0  # the caption's "force F scaled 1:100" [N per plotted unit]
_N_CURVE = 400  # points of a smooth curve in e [-]
_SUB, _SUPER = "C0", "C3"  # colours of phase I / below e_c and phase II / above e_c


def _coeffs(a: float, b: float, c: float, e_c: float) -> dict[str, float]:
    return {"a": v.positive("a", a, "N/m^(1/2)"), "b": v.positive("b", b, "N/m^2"),
            "c": v.positive("c", c, "N"), "e_c": v.positive("e_c", e_c, "m")}


def _crossover_ratio(nu: float) -> float:
    """``e_x / h`` [-]: the crossover of a unit-thickness shell (E and R drop out)."""
    a, b, _ = contact.force_coefficients(E=1.0, h=1.0, R=1.0, nu=nu)
    return contact.crossover_deflection(a=a, b=b)


def plot_critical_ratio(nu: Sequence[float], *, nu_mark: float | None = None) -> Figure:
    """``e_c / h`` and the crossover ``e_x / h`` against the Poisson ratio ``nu`` [-].

    Both ratios depend on ``nu`` alone (:func:`decel.contact.critical_ratio`,
    :func:`decel.contact.crossover_deflection` with any E, R: here E = 1 Pa, R = h = 1 m).

    Parameters
    ----------
    nu : sequence of float
        Poisson ratios to plot, at least two, each in (-1, 0.5) [-].
    nu_mark : float or None, optional
        A Poisson ratio to mark with its values (the paper's 0.35), in (-1, 0.5) [-]; None
        (default): no mark.

    Returns
    -------
    matplotlib.figure.Figure
        One axes: ``e_c / h`` and ``e_x / h`` [-] against ``nu`` [-].

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig = plot_critical_ratio([0.0, 0.2, 0.4], nu_mark=0.35)
    >>> type(fig).__name__
    'Figure'
    >>> plt.close(fig)
    """
    nus = np.asarray(nu, dtype=float)
    if nus.ndim != 1 or nus.size < 2:
        raise ValueError(f"nu [-] = {nu!r}: need a 1-d sequence of at least two values")
    crit = np.array([contact.critical_ratio(float(x)) for x in nus])
    cross = np.array([_crossover_ratio(float(x)) for x in nus])
    fig, ax = figure(height=3.6)
    ax.plot(nus, crit, color=_SUPER, label=r"$e_c/h$ (phase change, $U_I = U_{II}$)")
    ax.plot(nus, cross, color=_SUB, ls="--", label=r"$e_\times/h$ ($a\sqrt{e} = b e^2$)")
    if nu_mark is not None:
        nu_mark = v.in_range("nu_mark", nu_mark, -1.0, 0.5, "-")
        yc = contact.critical_ratio(nu_mark)
        ax.plot([nu_mark], [yc], "o", color=_SUPER)
        ax.annotate(f"{yc:.3f}", (nu_mark, yc), xytext=(6, 6), textcoords="offset points")
        ax.axvline(nu_mark, color="0.6", lw=0.6, ls=":")
    label(ax, r"Poisson ratio $\nu$", "deflection / thickness", yunit="-")
    ax.set_ylim(bottom=0.0)
    st.legend(ax, loc="center left")
    return fig


def plot_branches(*, a: float, b: float, c: float, e_c: float, e_max: float) -> Figure:
    """Both energy branches and both force branches against the deflection (two panels).

    Left: ``U_I``, ``U_II`` [J] over ``[0, e_max]`` (thin where the branch is not taken) and the
    energy ``U = min(U_I, U_II)`` (:func:`decel.contact.energy`). Right: the force magnitude
    (:func:`decel.contact.force`) with its drop at ``e_c``.

    Parameters
    ----------
    a : float
        thin-shell coefficient of the ``sqrt(e)`` law, > 0 [N/m^(1/2)].
    b : float
        Cubic-energy coefficient of phase I, > 0 [N/m^2].
    c : float
        Constant force of phase II, > 0 [N].
    e_c : float
        Critical deflection of the phase change, > 0 [m].
    e_max : float
        Largest deflection plotted, > e_c [m].

    Returns
    -------
    matplotlib.figure.Figure
        Two panels against the deflection [mm]: energies [J] (left), force [N] (right).

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig = plot_branches(a=41.55, b=123837.0, c=0.9432, e_c=0.01686, e_max=0.03)
    >>> len(fig.axes)
    2
    >>> plt.close(fig)
    """
    k = _coeffs(a, b, c, e_c)
    e_max = v.positive("e_max", e_max, "m")
    if e_max <= e_c:
        raise ValueError(f"e_max [m] = {e_max!r}: must exceed e_c = {e_c!r} m")
    e = np.linspace(0.0, e_max, _N_CURVE)
    u1 = 2.0 / 3.0 * a * e**1.5 + b / 3.0 * e**3   # phase-I branch beyond its range too
    u2 = 8.0 / 3.0 * a * e**1.5 + c * e
    f1 = a * np.sqrt(e) + b * e * e
    f2 = 4.0 * a * np.sqrt(e) + c
    fig, (ax1, ax2) = figure(1, 2, height=3.6)
    for ax, y1, y2, y in ((ax1, u1, u2, contact.energy(e, **k)),
                          (ax2, f1, f2, contact.force(e, **k))):
        ax.plot(e * MM, y1, color=_SUB, lw=0.8, ls=":", label="phase I branch")
        ax.plot(e * MM, y2, color=_SUPER, lw=0.8, ls=":", label="phase II branch")
        lo, hi = e <= e_c, e > e_c
        ax.plot(e[lo] * MM, y[lo], color=_SUB, lw=2.0)
        ax.plot(e[hi] * MM, y[hi], color=_SUPER, lw=2.0)
        ax.axvline(e_c * MM, color="0.5", lw=0.7, ls="--")
        ax.set_xlim(0.0, e_max * MM)
    ax1.set_ylim(0.0, 1.2 * float(contact.energy(e_max, **k)))
    ax2.set_ylim(0.0, 1.3 * float(a * np.sqrt(e_c) + b * e_c**2))
    st.legend(ax1, loc="upper left")
    ax1.text(e_c * MM, 0.02 * ax1.get_ylim()[1], r" $e_c$", color="0.3")
    f_hi = a * np.sqrt(e_c) + b * e_c**2
    f_lo = 4.0 * a * np.sqrt(e_c) + c
    ax2.annotate("", xy=(e_c * MM, f_lo), xytext=(e_c * MM, f_hi),
                 arrowprops={"arrowstyle": "->", "color": "k"})
    ax2.annotate(rf"drop $3a\sqrt{{e_c}} + 2c$ = {f_hi - f_lo:.3g} N",
                 (e_c * MM, 0.5 * (f_hi + f_lo)), xytext=(0.97, 0.12),
                 textcoords="axes fraction", ha="right", va="center",
                 arrowprops={"arrowstyle": "-", "color": "0.4", "lw": 0.7})
    label(ax1, "deflection $e$", "elastic energy $U$", xunit="mm", yunit="J")
    label(ax2, "deflection $e$", "contact force $F$", xunit="mm", yunit="N")
    return fig


def plot_pingpong(*, E: float, h: float, R: float, nu: float, m: float,
                  amplitudes: Sequence[float], t: Sequence[float], e_max: float,
                  mu: float = 1.0, force_measured: float | None = None) -> Figure:
    """Fig. "pingpongmodel" rebuilt: U(e), W(e) and F(e)/100; below (the paper's inset) the
    exact Z(t).

    Main axes: the elastic energy :func:`decel.contact.energy` [J], the friction work
    :func:`decel.contact.friction_work` [J] for the friction coefficient ``mu`` (the paper
    prints none; ``mu = 1`` shows W per unit mu) and the force magnitude divided by
    :data:`FORCE_SCALE` (the caption's 1:100). Below, the paper's inset as a panel:
    :func:`decel.exact.oscillation` of the
    container of mass ``m`` released from rest (V0 = 0) at each amplitude, solid below ``e_c``,
    dashed above, with the lines ``Z = +-e_c``.

    Parameters
    ----------
    E : float
        Young's modulus of the shell [Pa].
    h : float
        Wall thickness of the shell [m].
    R : float
        Radius of the shell [m].
    nu : float
        Poisson ratio of the shell [-].
    m : float
        Container mass, > 0 [kg].
    amplitudes : sequence of float
        Release deflections ``Z0`` of the inset, non-zero [m].
    t : sequence of float
        Times of the inset [s] (each curve costs ~10 ms per time).
    e_max : float
        Largest deflection of the main axes, > 0 [m].
    mu : float, optional
        Friction coefficient of W (default 1) [-].
    force_measured : float or None, optional
        A measured force to compare with, > 0 [N]: drawn as a dashed line at
        ``force_measured / FORCE_SCALE``, or noted in the corner when off the axes; None
        (default): nothing.

    Returns
    -------
    matplotlib.figure.Figure
        Two panels: against the deflection [mm] (U, W [J]; F / 100 [N]), and (the paper's
        inset) ``Z`` [mm] against ``t`` [ms].

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig = plot_pingpong(E=4.75e7, h=4.78e-3, R=0.12, nu=0.35, m=4.0, amplitudes=[0.01],
    ...                     t=[0.0, 0.1], e_max=0.03)
    >>> len(fig.axes)   # the main axes and the paper's inset, as a panel
    2
    >>> plt.close(fig)
    """
    a, b, c = contact.force_coefficients(E=E, h=h, R=R, nu=nu)
    e_c = contact.critical_deflection(h=h, nu=nu)
    k = {"a": a, "b": b, "c": c, "e_c": e_c}
    m = v.positive("m", m, "kg")
    e_max = v.positive("e_max", e_max, "m")
    times = np.asarray(t, dtype=float)
    amps = [v.finite("amplitudes", z, "m") for z in amplitudes]
    e = np.linspace(0.0, e_max, _N_CURVE)
    fig, (ax, ins) = figure(2, 1, height=7.6, gridspec_kw={"height_ratios": [3, 2]})
    ax.plot(e * MM, contact.energy(e, **k), color="k", lw=1.8, label="elastic energy $U$ [J]")
    ax.plot(e * MM, contact.friction_work(e, E=E, h=h, R=R, nu=nu, mu=mu), color="k", ls="--",
            label=rf"friction work $W$ [J], $\mu$ = {mu:g}")
    ax.plot(e * MM, contact.force(e, **k) / FORCE_SCALE, color="k", ls=":", lw=1.6,
            label=f"force $F$ / {FORCE_SCALE:g} [N]")
    ax.axvline(e_c * MM, color="0.5", lw=0.7)
    ax.text(e_c * MM, 0.0, r" $e_c$", color="0.3", va="bottom",
            fontsize=st.FONT_SIZES["annotation"])
    label(ax, r"deflection $e$", "U, W [J];  F/100 [N]", xunit="mm")
    ax.set_xlim(0.0, e_max * MM)
    ax.set_ylim(bottom=0.0)
    st.legend(ax, loc="lower right")
    if force_measured is not None:
        fm = v.positive("force_measured", force_measured, "N") / FORCE_SCALE
        if fm <= ax.get_ylim()[1]:
            ax.axhline(fm, color="k", ls="--", lw=0.8)
        else:
            st.title(ax, f"measured peak force / {FORCE_SCALE:g} = {fm:.3g}: off the axes",
                     loc="right")
    below, above = [], []
    for z0 in amps:
        z = exact.oscillation(z0, m=m, t=times, **k)
        sub = abs(z0) <= e_c
        (below if sub else above).append(f"{z0 * MM:g}")
        ins.plot(times * MS, z * MM, color=_SUB if sub else _SUPER, ls="-" if sub else "--",
                 lw=1.1)
    for sgn in (1.0, -1.0):
        ins.axhline(sgn * e_c * MM, color="k", lw=0.8)
    ins.annotate(r"$\pm e_c$", (1.0, e_c * MM), xycoords=("axes fraction", "data"),
                 xytext=(3, 0), textcoords="offset points", va="center",
                 fontsize=st.FONT_SIZES["annotation"])
    ins.grid(alpha=0.3)
    label(ins, "t", "$Z$", xunit="ms", yunit="mm")
    parts = [f"{', '.join(g)} mm ({kind})" for g, kind in ((below, "solid"), (above, "dashed"))
             if g]
    st.title(ins, r"$Z_0$ = " + "; ".join(parts))
    return fig


def plot_period_amplitude(amplitudes: Sequence[float], *, a: float, b: float, c: float,
                          e_c: float, m: float) -> Figure:
    """Period [ms] of the shell oscillator released from rest, against the amplitude [mm].

    The full oscillator (:func:`decel.exact.period`) and its two phase-I limits: the pure
    thin-shell term ``m Z'' = -a sqrt(Z)`` (period ~ Z0^(1/4)) and the pure cubic-energy term
    ``m Z'' = -b Z^2`` (period ~ Z0^(-1/2)), both without a phase change.

    Parameters
    ----------
    amplitudes : sequence of float
        Release deflections ``Z0``, at least two, > 0, increasing [m]; log-spaced reads best.
    a : float
        thin-shell coefficient of the ``sqrt(e)`` law, > 0 [N/m^(1/2)].
    b : float
        Cubic-energy coefficient of phase I, > 0 [N/m^2].
    c : float
        Constant force of phase II, > 0 [N].
    e_c : float
        Critical deflection of the phase change, > 0 [m].
    m : float
        Mass of the oscillator, > 0 [kg].

    Returns
    -------
    matplotlib.figure.Figure
        One axes: the period [ms] against the amplitude [mm] (log axis), three curves.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig = plot_period_amplitude([0.005, 0.02], a=41.55, b=123837.0, c=0.9432,
    ...                             e_c=0.01686, m=4.0)
    >>> type(fig).__name__
    'Figure'
    >>> plt.close(fig)
    """
    k = _coeffs(a, b, c, e_c)
    m = v.positive("m", m, "kg")
    z = np.asarray(amplitudes, dtype=float)
    if z.ndim != 1 or z.size < 2 or np.any(z <= 0.0):
        raise ValueError(f"amplitudes [m] = {amplitudes!r}: need >= 2 positive values")
    big = 10.0 * float(z.max())   # an e_c [m] beyond every amplitude: phase I only
    full = [exact.period(x, m=m, **k) for x in z]
    hertz = [exact.period(x, a=a, b=0.0, c=0.0, e_c=big, m=m) for x in z]
    cubic = [exact.period(x, a=0.0, b=b, c=0.0, e_c=big, m=m) for x in z]
    fig, ax = figure(height=3.8)
    ax.plot(z * MM, np.array(full) * MS, color="k", lw=2.0, label="printed force law")
    ax.plot(z * MM, np.array(hertz) * MS, color=_SUB, ls="--", lw=1.0,
            label=r"$a\sqrt{Z}$ alone")
    ax.plot(z * MM, np.array(cubic) * MS, color=_SUPER, ls="-.", lw=1.0,
            label=r"$bZ^2$ alone")
    ax.axvline(e_c * MM, color="0.5", lw=0.7, ls="--")
    ax.text(e_c * MM, 0.0, r" $e_c$", color="0.3", va="bottom")
    ax.set_xscale("log")
    ax.set_ylim(0.0, 1.15 * max(full) * MS)
    label(ax, r"amplitude $Z_0$", "period $T$", xunit="mm", yunit="ms")
    st.legend(ax, loc="upper left")
    return fig


def plot_modulus_estimates(estimates: Mapping[str, float], *, printed: float,
                           band: tuple[float, float] | None = None) -> Figure:
    """The Young's moduli [Pa] implied by several printed numbers, on a log axis.

    Parameters
    ----------
    estimates : mapping of str to float
        Label -> modulus, each > 0 [Pa]; one row each, at least one.
    printed : float
        The printed modulus, > 0 [Pa], drawn as a vertical line.
    band : tuple of (float, float) or None, optional
        A ``(low, high)`` range to shade (e.g. data-sheet values) [Pa]; None (default): none.

    Returns
    -------
    matplotlib.figure.Figure
        One axes: the moduli [Pa] on a log axis, one row per estimate.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig = plot_modulus_estimates({"x": 1e9}, printed=4.75e7, band=(2.8e9, 3.3e9))
    >>> type(fig).__name__
    'Figure'
    >>> plt.close(fig)
    """
    printed = v.positive("printed", printed, "Pa")
    names = list(estimates)
    vals = [v.positive(f"estimates[{n!r}]", estimates[n], "Pa") for n in names]
    if not names:
        raise ValueError("estimates = {}: need at least one modulus")
    fig, ax = figure(height=0.9 + 0.45 * len(names))
    y = np.arange(len(names))[::-1]
    ax.plot(vals, y, "o", color="k")
    for yi, val in zip(y, vals):
        ax.annotate(f"{val / 1e9:.3g} GPa", (val, yi), xytext=(7, -3), textcoords="offset points")
    ax.axvline(printed, color=_SUPER, lw=1.2, label=f"printed E = {printed / 1e6:.3g} MPa")
    if band is not None:
        lo = v.positive("band[0]", band[0], "Pa")
        hi = v.positive("band[1]", band[1], "Pa")
        ax.axvspan(lo, hi, color="0.85", lw=0, label="data-sheet acrylic")
    ax.set_yticks(y, names)
    ax.set_xscale("log")
    ax.set_xlim(0.5 * min([printed, *vals]), 4.0 * max([printed, *vals]))
    ax.set_ylim(-0.7, len(names) - 0.3)
    label(ax, "Young's modulus $E$", "", xunit="Pa")
    st.legend(ax, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return fig


def plot_elastic_shell(nu: float, *, e_max: float = 5.0) -> Figure:
    """The printed contact law against the elastic shell, on the thin-shell axes.

    Left: ``f = F R / (E h^3)`` against ``e / h``: the elastic shell's branch of least energy
    (:func:`decel.contact.elastic.universal_curve`: flattened up to its inversion ``e_c``,
    inverted beyond), the printed law (:func:`decel.contact.force` with the coefficients of
    a unit shell, E = h = R = 1) with its own ``e_c``, and Reissner's linear law
    (:func:`decel.contact.elastic.reissner_stiffness`). Right: the shell's force over the
    law's, on logarithmic axes.

    Parameters
    ----------
    nu : float
        Poisson ratio [-], in (-1, 0.5).
    e_max : float, optional
        Largest ``e / h`` plotted [-], in (0, 5]; default 5.

    Returns
    -------
    matplotlib.figure.Figure
        Two panels against ``e / h`` [-]: ``f`` [-] (left), the ratio [-] (right).

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig = plot_elastic_shell(0.35)
    >>> len(fig.axes)
    2
    >>> plt.close(fig)
    """
    nu = v.in_range("nu", nu, -1.0, 0.5, "-")
    e_max = v.in_range("e_max", e_max, 0.0, 5.0 + 1e-12, "-")
    e_c = elastic.universal_curve(nu)[2]
    a, b, c = contact.force_coefficients(E=1.0, h=1.0, R=1.0, nu=nu)
    e_c_law = contact.critical_ratio(nu)
    e = np.linspace(1e-3, e_max, _N_CURVE)
    law = contact.force(e, a=a, b=b, c=c, e_c=e_c_law)
    shell = elastic.universal_force(e, nu)
    k_R = elastic.reissner_stiffness(E=1.0, h=1.0, R=elastic.UNIVERSAL_R_OVER_H, nu=nu)
    k_R *= elastic.UNIVERSAL_R_OVER_H  # in units of E h^2 / R: 4 / sqrt(3 (1 - nu^2))
    fig, (ax1, ax2) = figure(1, 2, height=3.6)
    lo, hi = e <= e_c, e > e_c
    ax1.plot(e[lo], shell[lo], color="k", lw=2.0, label="shell, flattened")
    ax1.plot(e[hi], shell[hi], color="k", lw=2.0, ls="--", label="shell, inverted")
    reach = e <= 1.6
    ax1.plot(e[reach], k_R * e[reach], color="0.5", lw=1.0, ls=":",
             label="Reissner")
    ax1.plot(e, law, color=_SUB, lw=1.5, label="printed law")
    for ax in (ax1, ax2):
        ax.axvline(e_c, color="k", lw=0.6, ls="--")
        ax.axvline(e_c_law, color=_SUB, lw=0.6, ls="--")
    top = 1.45 * float(shell.max())
    ax1.set_xlim(0.0, e_max)
    ax1.set_ylim(0.0, top)
    ax1.text(e_c, 0.63 * top, f" shell $e_c$ = {e_c:.2f} h", fontsize=st.MIN_FONTSIZE)
    ax1.text(e_c_law, 0.08 * top, f" law $e_c$\n = {e_c_law:.2f} h", color=_SUB,
             fontsize=st.MIN_FONTSIZE)
    st.legend(ax1, loc="upper left")
    ratio = shell / law
    ax2.semilogx(e, ratio, color="k", lw=1.5)
    ax2.set_xlim(0.05, e_max)
    ax2.set_ylim(0.0, 1.15 * float(ratio[e >= 0.05].max()))
    label(ax1, "deflection $e/h$", "force $F R / (E h^3)$")
    label(ax2, "deflection $e/h$", "shell force / printed law")
    return fig
