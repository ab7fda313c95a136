"""The paper's numeric claims, each with the function that recomputes it.

Part I (the container and the payload) and the first claims of part II. Every ``compute``
uses the paper's printed inputs (:data:`decel.paper.presets.PRINTED_SHELL`, the presets) and
the package's tested functions; the ``change`` of a claim is one named alteration.
The statuses come from :meth:`decel.paper.ledger.Claim.evaluate`.
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np

from decel.constants import G
from decel.contact import (
    critical_deflection,
    crossover_deflection,
    force,
    force_coefficients,
    friction_work,
    impact_time,
)
from decel.contact.elastic import shell_force, shell_period, universal_curve
from decel.exact import period
from decel.model.params import DropParams
from decel.paper.claims.concrete import fitted as concrete_fitted
from decel.paper.claims.concrete import readings as concrete_readings
from decel.paper.ledger import Claim
from decel.paper.presets import PRINTED_SHELL as S
from decel.shell import dimensionless_table, mode_table
from decel.solvers.drop import simulate

__all__ = ["claims", "TABLE_EEE", "TABLE_EEE_MODES", "shell_table", "shell_table_changed",
           "mu_for_loss"]

#: Table "tab:eee" as printed [Hz]; rows: the three branches, columns: i = 1..5 ("-" -> 0)
TABLE_EEE = np.array([
    [0.0, 22.1, 26.3, 28.1, 29.2],
    [65.3, 89.4, 118.0, 150.0, 181.0],
    [2930.0, 2940.0, 2940.0, 2950.0, 2960.0],
])
TABLE_EEE_MODES = (1, 2, 3, 4, 5)  # mode index n of each column (i = n) [-]
_DIAMETER = 0.24  # polar diameter 2 R_par [m], the length the table seems to use
_TABLE_RTOL = 0.05  # agreement asked of a table cell under the named change [-]
_M_PINGPONG = 4.0  # container mass of the Fig. "pingpongmodel" example [kg]
_C_SOUND = 2745.0  # measured speed of sound in the wall [m/s]
_V_TAU = 2.0  # impact speed of the impact-time example [m/s]
_E_MAX = 0.02  # largest deflection seen on concrete, "does not exceed 20 mm" [m]
_E_FORCE = 0.008  # deflection of the 465 N / 33.2 ms statements [m]
_T_PEAK = 0.3  # span of the peak-acceleration drop (the peak comes at 9 ms) [s]
_MU_MAX = 1.0  # a generous bound on a dry friction coefficient, polymer on concrete [-]
_H1 = 1.0  # drop height of the 35 % statement [m]


def _contact():

    a, b, c = force_coefficients(E=S["E"], h=S["h"], R=S["R"], nu=S["nu"])
    return a, b, c, critical_deflection(h=S["h"], nu=S["nu"])


@cache
def shell_table() -> np.ndarray:
    """Table "tab:eee" recomputed from the printed inputs, shear theory [Hz] (branch x n).

    Returns
    -------
    numpy.ndarray
        Frequencies [Hz], shape (3, 5): rows the flexural, membrane and thickness-shear
        branches, columns the modes ``TABLE_EEE_MODES`` = 1..5 (cached).
    """
    return mode_table(TABLE_EEE_MODES, E=S["E"], rho=S["rho"], nu=S["nu"], R=S["R"], h=S["h"],
                      theory="shear")


@cache
def shell_table_changed() -> tuple[np.ndarray, float]:
    """Table "tab:eee" under the named change, and the fitted prefactor [Hz].
    The change: the thickness parameter uses the diameter, ``h^2 / (12 D^2)`` with
    ``D = 0.24`` m, and the prefactor ``c_p / (2 pi R)`` is replaced by ONE constant fitted by
    least squares (relative) to all non-zero printed cells: an openly fitted scale that no
    printed input explains.

    Returns
    -------
    table : numpy.ndarray
        Frequencies [Hz] under the change, shape (3, 5) as :func:`shell_table`.
    scale : float
        The fitted prefactor [Hz] that multiplies the dimensionless frequencies [-].
    """
    omega = dimensionless_table(TABLE_EEE_MODES, nu=S["nu"], thickness=S["h"] ** 2 / (
        12.0 * _DIAMETER**2), theory="shear")
    mask = TABLE_EEE > 0.0
    r = omega[mask] / TABLE_EEE[mask]
    scale = float(np.sum(r) / np.sum(r * r))
    return scale * omega, scale


def _table_claims() -> list[Claim]:
    out = []
    names = ("flexural", "membrane", "thickness-shear")
    for row, name in enumerate(names):
        for col, n in enumerate(TABLE_EEE_MODES):
            printed = float(TABLE_EEE[row, col])
            out.append(Claim(
                id=f"tab-eee-{name}-{n}",
                quantity=f"{name} branch frequency of mode i = {n} (0 = the printed '-')",
                printed=printed, unit="Hz", where='Table "tab:eee"',
                compute=lambda r=row, c=col: shell_table()[r, c],
                rtol=_TABLE_RTOL,
                change="thickness parameter with D = 0.24 m and one fitted prefactor",
                compute_changed=lambda r=row, c=col: shell_table_changed()[0][r, c],
                chapter="shell_modes", statement="tab-eee", cell=f"{name}, i = {n}",
                basis="fitted scale",
            ))
    return out


def _period_range(row: int, which: str, table) -> float:
    f = table()[row, 1:] if row == 0 else table()[row]
    periods = 1e3 / f  # [ms]
    return float(periods.min() if which == "min" else periods.max())


def _container_claims() -> list[Claim]:

    a, b, c, e_c = _contact()
    changed = lambda: shell_table_changed()[0]  # noqa: E731
    out = [
        *[Claim(id=f"{branch}-period-{which}",
                quantity=f"{'shortest' if which == 'min' else 'longest'} {branch} period "
                         f"(modes {modes})",
                printed=printed, unit="ms", where="text after Table tab:eee",
                compute=lambda r=row, w=which: _period_range(r, w, shell_table), rtol=0.05,
                change="the Table tab:eee change",
                compute_changed=lambda r=row, w=which: _period_range(r, w, changed),
                chapter="shell_modes", statement=f"{branch}-periods", cell=which,
                basis="fitted scale")
          for branch, row, modes, which, printed in (
              ("flexural", 0, "2-5", "min", 35.0), ("flexural", 0, "2-5", "max", 45.0),
              ("membrane", 1, "1-5", "min", 5.5), ("membrane", 1, "1-5", "max", 15.0))],
        Claim(id="e-c", quantity="critical deflection e_c of the phase change", printed=17.6,
              unit="mm", where='text of Fig. "pingpongmodel"',
              compute=lambda: 1e3 * e_c, rtol=0.005, change="h = 5.0 mm instead of 4.78 mm",
              compute_changed=lambda: 1e3 * critical_deflection(h=5.0e-3, nu=S["nu"]),
              chapter="contact", cell="printed law"),
        Claim(id="crossover", quantity="deflection where b e^2 overtakes a sqrt(e) in F_I",
              printed=5.0, unit="mm", where='text of Fig. "pingpongmodel" ("~ 0.005 m")',
              compute=lambda: 1e3 * crossover_deflection(a=a, b=b), rtol=0.1,
              chapter="contact"),
        Claim(id="e-c-not-reached", quantity="e_c exceeds the 20 mm largest deflection "
              "('proves that e_c is not reached')", printed=20.0, unit="mm", kind="at least",
              where='text of Fig. "pingpongmodel"', compute=lambda: 1e3 * e_c,
              chapter="contact"),
        Claim(id="force-8mm", quantity="contact force at e = 8 mm", printed=465.0, unit="N",
              where='text of Fig. "pingpongmodel"',
              compute=lambda: float(force(_E_FORCE, a=a, b=b, c=c, e_c=e_c)), rtol=0.05,
              chapter="contact", cell="printed law"),
        Claim(id="period-8mm", quantity="oscillation period of the 4 kg container at 8 mm",
              printed=33.2, unit="ms", where='text of Fig. "pingpongmodel"',
              compute=lambda: 1e3 * period(_E_FORCE, a=a, b=b, c=c, e_c=e_c, m=_M_PINGPONG),
              rtol=0.01, chapter="contact", cell="printed law"),
        Claim(id="force-8mm-shell", statement="force-8mm", cell="elastic shell",
              quantity="contact force at e = 8 mm of an elastic shell of the printed "
              "material and geometry (decel.contact.elastic, thin-shell curve)", printed=465.0,
              unit="N", where='text of Fig. "pingpongmodel"',
              compute=lambda: float(shell_force(_E_FORCE, E=S["E"], h=S["h"], R=S["R"],
                                                nu=S["nu"])), rtol=0.05, chapter="contact"),
        Claim(id="e-c-shell", statement="e-c", cell="elastic shell",
              quantity="inversion deflection e_c of an elastic shell of the printed wall "
              "(equal energies of its flattened and inverted branches, thin-shell limit)",
              printed=17.6, unit="mm", where='text of Fig. "pingpongmodel"',
              compute=lambda: 1e3 * universal_curve(S["nu"])[2] * S["h"], rtol=0.005,
              chapter="contact"),
        Claim(id="period-8mm-shell", statement="period-8mm", cell="elastic shell",
              quantity="oscillation period of the 4 kg container at 8 mm on an elastic shell "
              "of the printed material", printed=33.2, unit="ms",
              where='text of Fig. "pingpongmodel"',
              compute=lambda: 1e3 * shell_period(_E_FORCE, m=_M_PINGPONG, E=S["E"], h=S["h"],
                                                 R=S["R"], nu=S["nu"]), rtol=0.01,
              chapter="contact"),
        Claim(id="period-8mm-mode45", quantity="33.2 ms 'is exactly the 4th-5th mode': period "
              "of the 5th flexural mode of the printed table", printed=33.2, unit="ms",
              where='text of Fig. "pingpongmodel"',
              compute=lambda: 1e3 / TABLE_EEE[0, 4], rtol=0.01, chapter="contact"),
        Claim(id="impact-time", quantity="impact time tau at V0 = 2 m/s, c = 2745 m/s",
              printed=62.0, unit="ms", where='Eq. "impacttime"',
              compute=lambda: 1e3 * impact_time(V0=_V_TAU, c=_C_SOUND, R=S["R"], h=S["h"]),
              rtol=0.05, chapter="contact"),
        Claim(id="sound-speed", quantity="speed of sound sqrt(E/rho) of the printed material",
              printed=_C_SOUND, unit="m/s", where='text of Eq. "impacttime"',
              compute=lambda: math.sqrt(S["E"] / S["rho"]), rtol=0.05, chapter="contact"),
        Claim(id="energy-H1", quantity="initial mechanical energy M g H, H = 1 m",
              printed=39.24, unit="J", where='text of Fig. "pingpongmodel"',
              compute=lambda: _M_PINGPONG * G * 1.0, rtol=0.001, chapter="contact"),
        Claim(id="energy-H1.5", quantity="initial mechanical energy M g H, H = 1.5 m",
              printed=58.86, unit="J", where='text of Fig. "pingpongmodel"',
              compute=lambda: _M_PINGPONG * G * 1.5, rtol=0.001, chapter="contact"),
        Claim(id="loss-H1", quantity="largest share of the H = 1 m drop's energy that the "
              "printed friction work W(e) can take at the 20 mm deflection, with any friction "
              f"coefficient mu <= {_MU_MAX:g} (mu is not printed)", printed=35.0, unit="%",
              kind="at least", where='text of Fig. "pingpongmodel"',
              compute=lambda: _loss_bound(_MU_MAX), chapter="contact",
              criterion=f"the printed 35 % must be reachable: the bound at mu = {_MU_MAX:g} "
                        ">= 35 %"),
        Claim(id="loss-H1.5", quantity="energy lost to ground friction, H = 1.5 m, with mu "
              "from the 35 % claim and the same 20 mm deflection", printed=42.0, unit="%",
              where='text of Fig. "pingpongmodel"',
              compute=lambda: 35.0 * (_M_PINGPONG * G * 1.0) / (_M_PINGPONG * G * 1.5),
              rtol=0.05, chapter="contact"),
    ]
    return out


def _peak_g(variant: str, params: DropParams | None = None) -> float:
    """The container's peak [g] over stage I, impact to the first lift-off (the whole
    ``_T_PEAK`` if it never lifts off): the peak the paper speaks of, not a later strike."""
    p = concrete_fitted() if params is None else params
    r = simulate(p, t_end=_T_PEAK, variant=variant)
    lift = next((e.t for e in r.events if e.kind == "lift"), None)
    if lift is not None:
        r = simulate(p, t_end=lift, variant=variant)
    return r.peak_container_acceleration / G


def _loss_bound(mu: float) -> float:
    """Share [%] of M g H (4 kg, 1 m) that W(e) of Eq. "dissipatedenergy" takes at 20 mm."""
    W = friction_work(_E_MAX, E=S["E"], h=S["h"], R=S["R"], nu=S["nu"], mu=mu)
    return 100.0 * float(W) / (_M_PINGPONG * G * _H1)


def mu_for_loss(share: float) -> float:
    """The friction coefficient [-] for which W(20 mm) is ``share`` [%] of M g H at 1 m.

    Parameters
    ----------
    share : float
        Share of the drop's energy [%].

    Returns
    -------
    float
        The friction coefficient ``mu`` [-] (W is linear in ``mu``).

    Examples
    --------
    >>> round(mu_for_loss(35.0), 1)  # the printed 35 % needs mu ~ 34
    33.7
    """
    return share / _loss_bound(1.0)


def _impact_claims() -> list[Claim]:
    return [
        Claim(id="concrete-peak-container", quantity="peak container acceleration in stage I "
              "(impact to first lift-off), 2 m drop on concrete, fitted set, consistent "
              "variant", printed=600.0, unit="g",
              where='text of Fig. "theoryexp3concrete2" ("about 600 g")',
              compute=lambda: _peak_g("consistent"), rtol=0.1, chapter="concrete",
              statement="concrete-peak", variant="consistent",
              readings=concrete_readings(_peak_g, "consistent")),
        Claim(id="concrete-peak-container-paper", quantity="the same, paper variant",
              printed=600.0, unit="g", where='text of Fig. "theoryexp3concrete2"',
              compute=lambda: _peak_g("paper"), rtol=0.1, chapter="concrete",
              statement="concrete-peak", variant="paper",
              readings=concrete_readings(_peak_g, "paper")),
    ]


def claims() -> list[Claim]:
    """The claims of part I (and the first of part II), in the order of the paper.

    Returns
    -------
    list of Claim
        The cells of Table "tab:eee" [Hz], the container and contact claims (each in its
        own ``unit``: periods [ms], deflections [mm], a force [N], energies [J], ...) and the
        peak container acceleration of the 2 m drop on concrete [g] in both variants.
        Nothing is computed until a claim is evaluated.
    """
    return _table_claims() + _container_claims() + _impact_claims()
