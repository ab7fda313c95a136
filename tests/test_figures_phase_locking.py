"""Figures and exercise checkers of the chapter "Phase locking".

The figure functions run, return figures laid out as the paper's (clockwise from top left)
and plot the data they are given (ridges, measures); the checkers accept their computed
answers and reject the tempting wrong ones."""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

import decel  # noqa: E402
from decel.analysis import locking as lk  # noqa: E402
from decel.exercises import check  # noqa: E402
from decel.exercises import phase_locking as ex  # noqa: E402
from decel.figures import phase_locking as fp  # noqa: E402
from decel.paper import contours  # noqa: E402
from decel.paper.presets import CONTOUR_PANELS, CONTOUR_T_END  # noqa: E402

K_SMALL = [600.0, 1800.0, 4200.0]  # a coarse k axis for the figure tests [N/m]




@pytest.fixture(scope="module")
def small_panels():
    sweeps = [decel.sweep(decel.presets[n], over={"k": K_SMALL}, t_end=CONTOUR_T_END,
                          t_eval=contours.panel_times(), workers=1) for n in CONTOUR_PANELS]
    return sweeps, [lk.sweep_locking(s) for s in sweeps]


def test_contour_figure_is_clockwise_and_draws_the_ridges(small_panels):
    sweeps, measures = small_panels
    titles = ["top left", "top right", "bottom right", "bottom left"]
    fig = fp.contour_figure(sweeps, titles=titles, measures=measures)
    assert isinstance(fig, Figure)
    by_title = {ax.get_title(): ax for ax in fig.axes}
    pos = {t: by_title[t].get_subplotspec().get_geometry()[2] for t in titles}
    assert pos == {"top left": 0, "top right": 1, "bottom right": 3, "bottom left": 2}
    for t, m in zip(titles, measures):
        lines = by_title[t].get_lines()
        np.testing.assert_allclose(lines[0].get_xdata(), m["ridge_container"] * 1e3)
        np.testing.assert_allclose(lines[1].get_xdata(), m["ridge_payload"] * 1e3)
        np.testing.assert_allclose(lines[1].get_ydata(), K_SMALL)


def test_contour_levels_are_fractions_of_each_series_peak():
    a = np.array([[-2.0, 4.0], [1.0, 0.5]])
    np.testing.assert_allclose(fp._levels(a), 4.0 * np.asarray(fp.LEVEL_FRACTIONS))
    with pytest.raises(ValueError, match="all zero"):
        fp._levels(np.zeros(3))


def test_contour_figure_refuses_wrong_input(small_panels):
    sweeps, measures = small_panels
    with pytest.raises(ValueError, match="need 4 panels"):
        fp.contour_figure(sweeps[:3], titles=list("abc"))
    with pytest.raises(ValueError, match="measures: need 4"):
        fp.contour_figure(sweeps, titles=list("abcd"), measures=measures[:2])
    bare = decel.sweep(decel.presets[CONTOUR_PANELS[0]], over={"k": K_SMALL}, t_end=0.01,
                       workers=1)
    with pytest.raises(ValueError, match=r"sweeps\[0\]: needs"):
        fp.contour_figure([bare] + sweeps[1:], titles=list("abcd"))


def test_definition_figure_marks_both_ridges():
    r = decel.simulate(decel.presets[CONTOUR_PANELS[0]], t_end=CONTOUR_T_END)
    m = lk.drop_locking(r)
    fig = fp.definition_figure(r, m)
    assert isinstance(fig, Figure) and len(fig.axes) == 2
    xs = {round(float(ln.get_xdata()[0]), 9) for ln in fig.axes[0].get_lines()
          if len(ln.get_xdata()) == 2}
    assert {round(m.ridge_container * 1e3, 9), round(m.ridge_payload * 1e3, 9)} <= xs


def test_measures_figure_plots_the_values_in_their_units():
    k = np.array([1.0, 2.0, 3.0])
    vals = {"ridge_offset": np.array([0.01, 0.02, 0.03]),
            "acceleration_correlation": np.array([-0.5, 0.0, 0.5]),
            "position_correlation": np.ones(3), "peak_ratio": np.array([1.0, 2.0, 3.0])}
    fig = fp.measures_figure(k, [("A", "consistent", vals), ("A", "paper", vals)])
    off, acc = fig.axes[0], fig.axes[1]
    np.testing.assert_allclose(off.get_lines()[0].get_ydata(), [10.0, 20.0, 30.0])  # ms
    assert off.get_lines()[1].get_linestyle() == "--"  # the paper variant dashed
    np.testing.assert_allclose(acc.get_lines()[0].get_ydata(), vals["acceleration_correlation"])
    with pytest.raises(ValueError, match="shape"):
        fp.measures_figure(k[:2], [("A", "paper", vals)])


# ---------------------------------------------------------------- exercise checkers


def test_checkers_reject_tempting_wrong_answers():
    assert not check("phase_locking-ex1", -math.cos(2 * math.pi * ex.EX1_SHIFT))  # sign
    p = decel.presets[ex.EX_PANEL]
    assert not check("phase_locking-ex2", -p.g)  # m z'' = -m g: the consistent inertia
    assert not check("phase_locking-ex2", p.m * p.g / (p.M + p.m))  # sign
    assert not check("phase_locking-ex3", 0.0)  # the paper's "coincide"
    naive = 0.5 * math.pi * math.sqrt(p.m / (4.0 * ex.EX3_K)) * 1e3  # 4 k, not -f'(z_eq)
    assert not check("phase_locking-ex4", naive)


def test_exercise_answers_follow_from_the_physics():
    # ex1: cos of the phase; ex2: -m g / (M + m); ex4 is longer than the measured offset
    assert ex.EXERCISES["phase_locking-ex1"].answer() == pytest.approx(
        math.cos(2 * math.pi * ex.EX1_SHIFT), abs=1e-6)
    p = decel.presets[ex.EX_PANEL]
    assert ex.EXERCISES["phase_locking-ex2"].answer() == pytest.approx(
        -p.m * p.g / (p.M + p.m), rel=1e-12)
    assert ex.EXERCISES["phase_locking-ex4"].answer() > ex.ex3_offset()
