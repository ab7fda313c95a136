"""The pure part of the design explorer (no ipywidgets): one design of the chapter
"Designing a decelerator" judged at one drop height on both of its grounds, and the
feasible region of the (k, alpha) plane around it.

- :func:`compute_design`: the robust peak payload acceleration [g], the rattle space used
  and whether the payload strikes, for the sliders' values;
- :func:`design_region`: the robust peak over a grid of k and alpha at the sliders'
  pretension and height, infeasible points marked (cached per pretension and height);
- :class:`DesignFigure`: that region as a colour map with the current design marked.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from functools import lru_cache
from io import BytesIO

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import LogNorm
from matplotlib.figure import Figure

from decel.analysis.phases import largest_penetration
from decel.design import Problem, evaluate, scenario_drops
from decel.design.certify import MAX_STEP
from decel.exercises.design import BOUNDS, SOFT_GROUND, base
from decel.solvers.drop import SolverError, simulate
from decel.widgets.drop import Control

__all__ = ["DESIGN_CONTROLS", "compute_design", "design_region", "design_readout",
           "DesignFigure", "GRID"]

#: sliders of the design explorer (k on a log grid in the region map)
DESIGN_CONTROLS = (
    Control("k", "spring k", "N/m", 1000.0, 50000.0, 100.0, 15000.0),
    Control("pretension", "pretension l1/l0", "-", 1.0, 1.5, 0.01, 1.2),
    Control("alpha", "payload damping alpha", "N s/m", 1.0, 100.0, 1.0, 50.0),
    Control("H", "drop height H", "m", 0.5, 4.0, 0.1, 2.0),
)
GRID = (20, 12)  # points of the region map in k and alpha [-]
_MM = 1e3  # m -> mm
_PNG_LEVEL = 1  # zlib level of the PNG [-]


def _problem(height: float) -> Problem:
    return Problem(base=base(), variables=BOUNDS, heights=(float(height),),
                   grounds=(None, SOFT_GROUND))


def compute_design(values: Mapping[str, float]) -> dict[str, object]:
    """Judge the sliders' design at their drop height, on concrete and the soft ground.

    Parameters
    ----------
    values : mapping of str to float
        ``k`` [N/m], ``pretension`` [-], ``alpha`` [N s/m] and ``H`` [m].

    Returns
    -------
    dict of str to object
        ``peak_g`` [g] (robust over the two grounds), ``rattle`` (used) and ``clearance``
        [m], ``margin`` [m] (the payload's smallest distance to the wall over the two drops,
        re-simulated with steps of at most :data:`decel.design.certify.MAX_STEP`; negative
        when it strikes), ``strikes`` [-], ``feasible`` (bool) and ``values``.

    Examples
    --------
    >>> d = compute_design({"k": 15000.0, "pretension": 1.2, "alpha": 50.0, "H": 2.0})
    >>> sorted(d)[:3], d["feasible"], bool(d["margin"] > 0.0)
    (['clearance', 'feasible', 'margin'], True, True)
    """
    prob = _problem(values["H"])
    ev = evaluate(prob, np.array([[values["k"], values["pretension"], values["alpha"]]]))
    design = prob.design({n: values[n] for n in prob.names})
    margin = math.inf
    for p in scenario_drops(prob, design):
        try:
            r = simulate(p, t_end=prob.t_end, max_step=MAX_STEP)
        except SolverError:
            margin = -math.inf
            break
        margin = min(margin, -largest_penetration(r))
    return {"peak_g": float(ev.peak_g[0]), "rattle": float(ev.rattle[0]),
            "clearance": prob.base.clearance, "margin": margin,
            "strikes": int(ev.strikes[0]), "feasible": bool(ev.feasible[0]),
            "values": dict(values)}


@lru_cache(maxsize=16)
def design_region(pretension: float, height: float) -> dict[str, np.ndarray]:
    """The robust peak [g] over a :data:`GRID` of k (log) and alpha at one pretension and
    drop height, all drops in one batched call (cached).

    Parameters
    ----------
    pretension : float
        ``l1 / l0`` [-].
    height : float
        Drop height [m].

    Returns
    -------
    dict of str to numpy.ndarray
        ``k`` [N/m] and ``alpha`` [N s/m] axes, ``peak_g`` [g] of shape
        ``(len(alpha), len(k))`` and ``feasible`` (bool, same shape).
    """
    k_c, a_c = DESIGN_CONTROLS[0], DESIGN_CONTROLS[2]
    ks = np.geomspace(k_c.lo, k_c.hi, GRID[0])
    alphas = np.linspace(a_c.lo, a_c.hi, GRID[1])
    kk, aa = np.meshgrid(ks, alphas)
    rows = np.column_stack([kk.ravel(), np.full(kk.size, pretension), aa.ravel()])
    ev = evaluate(_problem(height), rows)
    return {"k": ks, "alpha": alphas, "peak_g": ev.peak_g.reshape(kk.shape),
            "feasible": ev.feasible.reshape(kk.shape)}


_UM = 1e6  # m -> um
_SHOW_UM = 1e-4  # a strike margin below this is shown in um [m]


def design_readout(data: Mapping[str, object]) -> str:
    """HTML readout of :func:`compute_design`.

    Parameters
    ----------
    data : mapping
        The output of :func:`compute_design`.

    Returns
    -------
    str
        One line of HTML: the robust peak [g], rattle space used of the available [mm], the
        payload's smallest distance to the wall [mm] (the strike margin), and whether the
        payload strikes.
    """
    verdict = ("<b>feasible</b>" if data["feasible"] else
               f"<b>infeasible</b> ({data['strikes']} wall strike(s))")
    margin = data.get("margin", math.nan)
    if margin >= _SHOW_UM:
        wall = f"closest to the wall <b>{margin * _MM:.2f} mm</b>"
    elif margin > 0.0:
        wall = f"closest to the wall <b>{margin * _UM:.2f} um</b> (on the strike boundary)"
    else:
        wall = "<b>touches the wall</b>"
    return (f"robust peak payload acceleration <b>{data['peak_g']:.1f} g</b>; rattle space "
            f"used {data['rattle'] * _MM:.1f} of {data['clearance'] * _MM:.1f} mm; {wall}; "
            f"{verdict}")


class DesignFigure:
    """The (k, alpha) region map with the current design; ``png()`` gives the drawing.

    Parameters
    ----------
    width, height : float, optional
        Size of the figure [in]; default 6 x 4.
    dpi : float, optional
        Resolution [dots per inch]; default 72.

    Examples
    --------
    >>> fig = DesignFigure()
    >>> fig.draw(design_region(1.2, 2.0), 15000.0, 50.0); fig.png()[:4] == b"\\x89PNG"
    True
    """

    def __init__(self, width: float = 6.0, height: float = 4.0, dpi: float = 72.0) -> None:
        self.figure = Figure(figsize=(width, height), dpi=dpi, layout="constrained")
        self.canvas = FigureCanvasAgg(self.figure)
        self.ax = self.figure.subplots()
        self._bar = None

    def draw(self, region: Mapping[str, np.ndarray], k: float, alpha: float) -> None:
        """Redraw the map of ``region`` and mark the design (k [N/m], alpha [N s/m]).

        Parameters
        ----------
        region : mapping
            The output of :func:`design_region`.
        k, alpha : float
            The current design [N/m, N s/m].
        """
        ax = self.ax
        ax.clear()
        peak = np.where(region["feasible"], region["peak_g"], np.nan)
        finite = np.isfinite(peak)
        norm = (LogNorm(vmin=np.nanmin(peak), vmax=np.nanmax(peak))
                if finite.any() else None)
        mesh = ax.pcolormesh(region["k"], region["alpha"], peak, shading="nearest",
                             cmap="viridis", norm=norm)
        ax.pcolormesh(region["k"], region["alpha"],
                      np.where(region["feasible"], np.nan, 1.0), shading="nearest",
                      cmap="Greys", vmin=0.0, vmax=2.0)
        ax.plot(k, alpha, "*", color="#cc4125", ms=14)
        ax.set_xscale("log")
        ax.set_xlabel("spring k [N/m]")
        ax.set_ylabel("payload damping alpha [N s/m]")
        ax.set_title("robust peak [g] (grey: the payload strikes)", fontsize=9)
        if self._bar is None and finite.any():
            self._bar = self.figure.colorbar(mesh, ax=ax)
        elif self._bar is not None and finite.any():
            self._bar.update_normal(mesh)

    def png(self) -> bytes:
        """The figure as PNG bytes.

        Returns
        -------
        bytes
            The PNG image.
        """
        buf = BytesIO()
        self.canvas.print_png(buf, pil_kwargs={"compress_level": _PNG_LEVEL})
        return buf.getvalue()
