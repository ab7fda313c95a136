"""Figures and exercise checkers of the chapter "Shell modes of the container"."""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from decel import shell  # noqa: E402
from decel.exercises import check, known  # noqa: E402
from decel.exercises import shell_modes as ex  # noqa: E402
from decel.figures import shell_modes as fm  # noqa: E402
from decel.paper.claims.part1 import TABLE_EEE, TABLE_EEE_MODES  # noqa: E402
from decel.paper.presets import PRINTED_SHELL as S  # noqa: E402

NS = [1, 2, 3, 4, 5, 6]
TAU_D = shell.thickness_parameter(h=S["h"], R=2 * S["R"])
PREFACTOR = 32.0  # a prefactor for the changed panel [Hz]




def _branches():
    return fm.branches_vs_mode(NS, **S, thickness_changed=TAU_D, prefactor_changed=PREFACTOR,
                               printed=TABLE_EEE, printed_modes=TABLE_EEE_MODES)


def _curves(ax):
    """Lines of an axis that have more than one point (the model curves, not markers)."""
    return [ln for ln in ax.get_lines() if len(ln.get_xdata()) > 1 and ln.get_linestyle() != "None"]


def test_branches_vs_mode_draws_the_computed_frequencies():
    fig = _branches()
    assert isinstance(fig, Figure) and len(fig.axes) == 2
    left, right = fig.axes
    # 3 shear + 2 classical branches per panel; the first curve is the shear flexural branch
    assert len(_curves(left)) == 5 and len(_curves(right)) == 5
    shear = shell.mode_table(NS, **S, theory="shear")
    y = np.asarray(_curves(left)[0].get_ydata(), dtype=float)
    assert math.isnan(y[0])  # the rigid-body zero of n = 1 is not drawn on the log axis
    np.testing.assert_allclose(y[1:], shear[0, 1:], rtol=1e-12)
    changed = PREFACTOR * shell.dimensionless_table(NS, nu=S["nu"], thickness=TAU_D,
                                                    theory="shear")
    np.testing.assert_allclose(np.asarray(_curves(right)[2].get_ydata(), dtype=float),
                               changed[2], rtol=1e-12)


def test_branches_vs_mode_rejects_bad_input():
    with pytest.raises(ValueError, match=r"prefactor_changed \[Hz\] = -1\.0: must be > 0"):
        fm.branches_vs_mode(NS, **S, thickness_changed=TAU_D, prefactor_changed=-1.0,
                            printed=TABLE_EEE, printed_modes=TABLE_EEE_MODES)
    with pytest.raises(ValueError, match=r"printed \[Hz\] has shape \(2, 5\)"):
        fm.branches_vs_mode(NS, **S, thickness_changed=TAU_D, prefactor_changed=PREFACTOR,
                            printed=TABLE_EEE[:2], printed_modes=TABLE_EEE_MODES)
    with pytest.raises(ValueError, match=r"ns \[-\] = \[0, 1\]: mode indices must be >= 1"):
        fm.branches_vs_mode([0, 1], **S, thickness_changed=TAU_D, prefactor_changed=PREFACTOR,
                            printed=TABLE_EEE, printed_modes=TABLE_EEE_MODES)


def test_omega_vs_thickness_reaches_the_membrane_limit():
    taus = np.geomspace(1e-9, 1e-2, 40)
    fig = fm.omega_vs_thickness([2, 5], nu=0.35, taus=taus, marks={"paper": 1.3e-4})
    assert isinstance(fig, Figure) and len(fig.axes) == 2
    for ax, n in zip(fig.axes, (2, 5), strict=True):
        membrane = shell.dimensionless_roots(n, nu=0.35, thickness=0.0)
        flexural = np.asarray(_curves(ax)[0].get_ydata(), dtype=float)  # shear, lowest branch
        assert flexural[0] == pytest.approx(membrane[0], rel=1e-6)  # thin-shell limit
        assert ax.get_xscale() == "log"


def test_omega_vs_thickness_rejects_bad_taus():
    with pytest.raises(ValueError, match=r"taus \[-\]: must be a 1-D array"):
        fm.omega_vs_thickness([2], nu=0.3, taus=np.array([1e-3, -1e-3]))
    with pytest.raises(ValueError, match=r"nu \[-\] = 0\.6"):
        fm.omega_vs_thickness([2], nu=0.6)


# ---------------------------------------------------------------- exercise checkers
def test_exercises_are_registered():
    assert {"shell_modes-ex1", "shell_modes-ex2", "shell_modes-ex4"} <= set(known())


def test_ex1_accepts_the_closed_form_and_rejects_the_lower_root():
    L = ex.EX1_MODE * (ex.EX1_MODE + 1)
    b = 1 + 3 * ex.EX1_NU + L
    c = (1 - ex.EX1_NU**2) * (L - 2)
    upper = math.sqrt((b + math.sqrt(b * b - 4 * c)) / 2)
    lower = math.sqrt((b - math.sqrt(b * b - 4 * c)) / 2)
    assert check("shell_modes-ex1", upper)
    assert not check("shell_modes-ex1", lower)


def test_ex2_accepts_the_computed_frequency_and_rejects_the_printed_modulus():
    geometry = dict(rho=S["rho"], nu=S["nu"], R=S["R"], h=S["h"], theory="classical")
    right = shell.mode_frequencies(2, E=ex.DATASHEET_E, **geometry)[0]
    wrong = shell.mode_frequencies(2, E=S["E"], **geometry)[0]
    assert check("shell_modes-ex2", right)
    verdict = check("shell_modes-ex2", wrong)
    assert not verdict and "Hint" in repr(verdict)


def test_ex4_is_the_modulus_that_gives_the_fitted_prefactor():
    from decel.paper.claims.part1 import shell_table_changed

    scale = shell_table_changed()[1]
    # invert f_pre = sqrt(E / (rho (1 - nu^2))) / (2 pi R) directly
    E = S["rho"] * (1 - S["nu"] ** 2) * (2 * math.pi * S["R"] * scale) ** 2
    assert shell.frequency_prefactor(E=E, rho=S["rho"], nu=S["nu"], R=S["R"]) == pytest.approx(
        scale, rel=1e-12)
    assert check("shell_modes-ex4", E)
    assert not check("shell_modes-ex4", S["E"])
