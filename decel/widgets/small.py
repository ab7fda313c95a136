"""The pure parts of the two small explorers: shell mode frequencies and the spring force.

- :func:`compute_shell_modes`: frequencies [Hz] of the axisymmetric modes ``n = 0..N`` of the
  complete spherical shell (:func:`decel.shell.mode_table`) for given E, h, R (rho, nu too);
- :func:`compute_spring_force`: the force ``f(z)`` [N] of the four springs
  (:func:`decel.springs.force`) for a pretension ``l1 / l0 >= 1``, beside its linear term
  ``-k1 z`` and the force without pretension (``l1 = l0``).

:class:`LineFigure` draws either into one reused figure (lines updated in place).
"""

from __future__ import annotations

from collections.abc import Mapping
from io import BytesIO

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from decel import shell, springs
from decel.paper.presets import PRINTED_SHELL
from decel.widgets.drop import Control

__all__ = ["SHELL_CONTROLS", "SPRING_CONTROLS", "N_MODES", "compute_shell_modes",
           "shell_readout", "compute_spring_force", "spring_readout", "LineFigure"]

N_MODES = 10  # highest mode index shown [-]
_Z_SPAN = 1.5  # half-width of the force plot in units of l1 [-]
_Z_POINTS = 201  # samples of f(z) [-]
_MM = 1e3  # m -> mm
_PNG_LEVEL = 1  # zlib level of the PNG [-]

#: sliders of the shell explorer (E on a log slider: lo and hi are powers of ten)
SHELL_CONTROLS = (
    Control("E", "Young's modulus E", "Pa", 6.0, 12.0, 0.05, PRINTED_SHELL["E"]),
    Control("h", "wall thickness h", "m", 0.0005, 0.02, 0.0001, PRINTED_SHELL["h"]),
    Control("R", "radius R", "m", 0.02, 0.5, 0.005, PRINTED_SHELL["R"]),
    Control("rho", "density rho", "kg/m^3", 500.0, 8000.0, 10.0, PRINTED_SHELL["rho"]),
    Control("nu", "Poisson ratio nu", "-", 0.1, 0.49, 0.01, PRINTED_SHELL["nu"]),
)
#: sliders of the spring explorer (``ratio`` = l1 / l0 >= 1, so l1 < l0 cannot be set)
SPRING_CONTROLS = (
    Control("k", "spring k", "N/m", 100.0, 5000.0, 50.0, 1200.0),
    Control("l0", "rest length l0", "m", 0.03, 0.15, 0.005, 0.09),
    Control("ratio", "pretension l1/l0", "-", 1.0, 2.0, 0.01, 1.0),
)


def compute_shell_modes(values: Mapping[str, object]) -> dict[str, object]:
    """Mode frequencies [Hz]: ``{"n": 0..N_MODES, "table": branch x n, "theory": ...}``.
    ``values``: E [Pa], h [m], R [m], rho [kg/m^3], nu [-], theory ("classical"/"shear").

    Parameters
    ----------
    values : mapping of str to object
        ``"E"`` [Pa], ``"h"`` [m], ``"R"`` [m], ``"rho"`` [kg/m^3], ``"nu"`` [-] and
        ``"theory"`` (``"classical"`` or ``"shear"``).

    Returns
    -------
    dict of str to object
        ``"n"``: the mode indices ``0 .. N_MODES`` [-]; ``"table"``: the frequencies [Hz],
        branch x n (:func:`decel.shell.mode_table`); ``"theory"``: the theory used.

    Examples
    --------
    >>> d = compute_shell_modes({"E": 2e11, "h": 0.1, "R": 2.5, "rho": 7800.0, "nu": 0.3,
    ...                          "theory": "classical"})
    >>> round(float(d["table"][0, 2]), 2)
    237.25
    """
    n = np.arange(N_MODES + 1)
    kw = {key: float(values[key]) for key in ("E", "h", "R", "rho", "nu")}
    table = shell.mode_table(n.tolist(), theory=str(values["theory"]), **kw)
    return {"n": n, "table": table, "theory": str(values["theory"])}


def shell_readout(data: Mapping[str, object]) -> str:
    """HTML: the breathing mode (n = 0) and the lowest bending mode (n = 2) [Hz].

    Parameters
    ----------
    data : mapping of str to object
        The output of :func:`compute_shell_modes`.

    Returns
    -------
    str
        The two frequencies [Hz] and the theory, as HTML.
    """
    t = data["table"]
    return (f"breathing mode n = 0: <b>{t[0, 0]:.4g} Hz</b><br>"
            f"lowest bending mode n = 2: <b>{t[0, 2]:.4g} Hz</b> ({data['theory']} theory)")


def compute_spring_force(values: Mapping[str, object]) -> dict[str, object]:
    """``f(z)`` [N] over ``|z| <= 1.5 l1`` with its linear part and the unpretensioned force.
    ``values``: k [N/m], l0 [m], ratio = l1 / l0 [-] (>= 1). Returns z [m], f, linear,
    no_pretension [N], and k1 = -f'(0), k3 [N/m, N/m^3] (``f = -k1 z - k3 z^3 + ...``).

    Parameters
    ----------
    values : mapping of str to object
        ``"k"`` [N/m], ``"l0"`` [m] and ``"ratio"`` = l1 / l0 [-].

    Returns
    -------
    dict of str to object
        ``"z"`` [m] (201 points), ``"f"``, ``"linear"``, ``"no_pretension"`` [N] at ``z``,
        ``"k1"`` [N/m], ``"k3"`` [N/m^3] and ``"l1"`` [m].

    Examples
    --------
    >>> d = compute_spring_force({"k": 1000.0, "l0": 0.1, "ratio": 1.25})
    >>> round(float(d["k1"]), 6)   # 4 k (1 - l0/l1)
    800.0
    """
    k, l0 = float(values["k"]), float(values["l0"])
    l1 = l0 * float(values["ratio"])
    z = np.linspace(-_Z_SPAN * l1, _Z_SPAN * l1, _Z_POINTS)
    c = springs.force_series_coefficients(k=k, l0=l0, l1=l1, order=3)
    return {"z": z, "f": springs.force(z, k=k, l0=l0, l1=l1), "linear": c[1] * z,
            # + 0.0: no "-0 N/m" without pretension (-c[1] is -0.0 there)
            "no_pretension": springs.force(z, k=k, l0=l0, l1=l0), "k1": -c[1] + 0.0,
            "k3": -c[3] + 0.0,
            "l1": l1}


def spring_readout(data: Mapping[str, object]) -> str:
    """HTML: l1, the linear and cubic stiffness of the suspension at z = 0.

    Parameters
    ----------
    data : mapping of str to object
        The output of :func:`compute_spring_force`.

    Returns
    -------
    str
        ``l1`` [mm], ``k1`` [N/m] and ``k3`` [N/m^3], as HTML.
    """
    return (f"l1 = {data['l1'] * _MM:.1f} mm; linear stiffness k1 = -f'(0) = "
            f"<b>{data['k1']:.4g} N/m</b>; cubic k3 = <b>{data['k3']:.4g} N/m^3</b>")


class LineFigure:
    """One axes with named lines, updated in place; ``png()`` gives the drawing.

    Parameters
    ----------
    names : iterable of str
        Names of the lines (also their legend labels).
    xlabel, ylabel : str
        Axis labels, units in brackets (e.g. ``"f [Hz]"``).
    logy : bool, optional
        A logarithmic y axis (default False).
    styles : mapping of str to dict or None, optional
        Line name -> keyword arguments of :meth:`matplotlib.axes.Axes.plot`; None (default):
        matplotlib's defaults.
    width, height : float, optional
        Size of the figure, default 6 x 3.6 [in].
    dpi : float, optional
        Resolution, default 72 [dots per inch].

    Attributes
    ----------
    figure : matplotlib.figure.Figure
        The figure, with its own Agg canvas.
    canvas : matplotlib.backends.backend_agg.FigureCanvasAgg
        The canvas it is drawn on.
    ax : matplotlib.axes.Axes
        The one axes.
    lines : dict of str to matplotlib.lines.Line2D
        The lines by name.

    Examples
    --------
    >>> fig = LineFigure(["a"], xlabel="x", ylabel="y")
    >>> fig.set("a", [0, 1], [1, 2]); fig.png()[:4] == b"\\x89PNG"
    True
    """
    def __init__(self, names, *, xlabel: str, ylabel: str, logy: bool = False,
                 styles: Mapping[str, dict] | None = None, width: float = 6.0,
                 height: float = 3.6, dpi: float = 72.0) -> None:

        self.figure = Figure(figsize=(width, height), dpi=dpi, layout="constrained")
        self.canvas = FigureCanvasAgg(self.figure)
        self.ax = self.figure.subplots()
        styles = styles or {}
        self.lines = {n: self.ax.plot([], [], label=n, **styles.get(n, {}))[0] for n in names}
        if logy:
            self.ax.set_yscale("log")
        self.ax.set_xlabel(xlabel)
        self.ax.set_ylabel(ylabel)
        self.ax.grid(lw=0.3)
        self.ax.legend(fontsize=8, frameon=False)

    def set(self, name: str, x, y) -> None:
        """Replace the data of line ``name`` and rescale the axes.

        Parameters
        ----------
        name : str
            One of the ``names`` given to the constructor.
        x, y : array_like
            The new data, in the units of the axis labels.
        """
        self.lines[name].set_data(x, y)
        self.ax.relim()
        self.ax.autoscale_view()

    def png(self) -> bytes:
        """The figure as PNG bytes.

        Returns
        -------
        bytes
            The PNG image of the figure.
        """
        buf = BytesIO()
        self.canvas.print_png(buf, pil_kwargs={"compress_level": _PNG_LEVEL})
        return buf.getvalue()
