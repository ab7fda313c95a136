"""Figures and exercise checkers of the chapter "Exact solutions of the impact oscillators"."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from decel import exact  # noqa: E402
from decel.exercises import check  # noqa: E402
from decel.exercises import exact_solutions as ex  # noqa: E402
from decel.figures import exact_solutions as figs  # noqa: E402

M = ex.MASS  # container mass [kg]




@pytest.fixture(scope="module")
def k():
    return ex.shell()


def test_time_comparison_returns_two_panels_and_draws_the_printed_curve():
    z = np.array([1e-3, 2e-3, 3e-3])
    fig = figs.time_comparison(z, z / 0.3, z / 0.3, Z_printed=z, t_printed=1.01 * z / 0.3,
                               t_exact_printed=z / 0.3, law=np.full(3, 0.01), e_c=2.5e-3)
    assert isinstance(fig, Figure) and len(fig.axes) == 2
    # the printed relative error drawn is the one passed in, not an interpolation
    printed = [ln for ln in fig.axes[1].lines if ln.get_label() == "|printed / exact - 1|"][0]
    assert np.allclose(printed.get_ydata(), 0.01)


def test_time_comparison_rejects_mismatched_inputs():
    with pytest.raises(ValueError, match=r"t_exact, t_ref \[s\]"):
        figs.time_comparison([1e-3, 2e-3], [1.0], [1.0, 2.0])
    with pytest.raises(ValueError, match=r"Z \[m\] = \[\]"):
        figs.time_comparison([], [], [])
    with pytest.raises(ValueError, match=r"t_exact_printed \[s\] = None"):
        figs.time_comparison([1e-3], [1.0], [1.0], Z_printed=[1e-3], t_printed=[1.0])


def test_exact_samples_match_direct_evaluation_through_symmetry(k):
    A = 1.5 * k["e_c"]
    T = exact.period(A, m=M, **k)
    t, z = figs.exact_samples(A, m=M, t_end=1.3 * T, per_quarter=5, **k)
    assert np.allclose(np.diff(t), T / 20, rtol=1e-12)
    picks = [1, 7, 12, 18, len(t) - 1]  # one sample in each quarter and beyond one period
    direct = exact.oscillation(A, m=M, t=t[picks], **k)
    assert np.allclose(z[picks], direct, rtol=0, atol=1e-12 * A)
    with pytest.raises(ValueError, match=r"per_quarter \[-\] = 1"):
        figs.exact_samples(A, m=M, t_end=T, per_quarter=1, **k)


def test_oscillation_figures_run(k):
    fig = figs.oscillations([0.5 * k["e_c"], 1.5 * k["e_c"]], m=M, t_end=0.3, per_quarter=3, **k)
    styles = [ln.get_linestyle() for ln in fig.axes[0].lines[:2]]
    assert styles == ["-", "--"]   # solid below e_c, dashed above
    fig = figs.smoothness(1.5 * k["e_c"], m=M, per_quarter=6, **k)
    assert isinstance(fig, Figure) and len(fig.axes) == 3


def test_period_figure_runs_and_validates():
    fig = figs.period_vs_amplitude([0.01, 0.02, 0.04], [0.3, 0.28, 0.33], e_c=0.0169,
                                   slopes={"1/4": (0.25, 0.02)}, A_ref=[0.02], T_ref=[0.28])
    assert len(fig.axes[0].lines) == 4   # curve, reference markers, one slope, e_c line
    slope = fig.axes[0].lines[2]
    assert np.interp(20.0, slope.get_xdata(), slope.get_ydata()) == pytest.approx(280.0)
    with pytest.raises(ValueError, match=r"T \[s\]: need 2 values"):
        figs.period_vs_amplitude([0.01, 0.02], [0.3], e_c=0.0169)


def test_ex2_checker_accepts_the_computed_time_and_rejects_a_wrong_one(k):
    zmax = exact.phase1_max_deflection(a=k["a"], b=k["b"], m=M, V0=ex.SPEED)
    assert zmax < k["e_c"]   # the exercise's claim: phase I only
    pot = lambda z: 2 * k["a"] / 3 * z**1.5 + k["b"] / 3 * z**3  # noqa: E731
    t_quad = exact.time_quad(zmax, potential=pot, m=M, Z0=0.0, V0=ex.SPEED, Z_turn=zmax)
    assert check("exact_solutions-ex2", t_quad)
    assert not check("exact_solutions-ex2", 1.01 * t_quad)
    assert not check("exact_solutions-ex2", zmax / ex.SPEED)   # the linear estimate


def test_ex4_checker_accepts_the_log_derivative_and_rejects_the_asymptote(k):
    A = ex.AMPLITUDE_FACTOR * k["e_c"]
    T1, T2 = (exact.period(A * f, m=M, **k) for f in (0.99, 1.01))
    p = np.log(T2 / T1) / np.log(1.01 / 0.99)
    assert check("exact_solutions-ex4", p)
    assert not check("exact_solutions-ex4", 0.25)
