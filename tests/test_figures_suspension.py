"""Figures and exercise checkers of the chapter "The payload suspension"."""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from decel import springs  # noqa: E402
from decel.constants import G  # noqa: E402
from decel.exercises.suspension import EX2_PARAMS, EX3_PARAMS, EXERCISES  # noqa: E402
from decel.figures import suspension as fs  # noqa: E402

K, M, L0 = 1200.0, 0.5, 0.09  # energy-balance springs [N/m], payload [kg], rest length [m]
L1_PRE = 0.1  # the chapter's pretensioned length [m]




def _line(ax, text):
    return next(ln for ln in ax.get_lines() if ln.get_label() == text)


def test_force_figure_draws_the_force_and_its_truncations():
    fig = fs.force_series_figure(k=K, l0=L0, l1_values=[L0, L1_PRE])
    assert isinstance(fig, Figure) and len(fig.axes) == 2
    no_pre, pre = fig.axes
    labels = [ln.get_label() for ln in no_pre.get_lines()]
    assert "series to $z^1$" not in labels  # identically zero without pretension
    assert "series to $z^1$" in [ln.get_label() for ln in pre.get_lines()]
    exact = _line(pre, "$f(z)$ exact")
    z = exact.get_xdata() / 1e3
    np.testing.assert_allclose(exact.get_ydata(), springs.force(z, k=K, l0=L0, l1=L1_PRE))
    # inside the radius of convergence the z^7 truncation is closer than the z^3 one
    inside = np.abs(z) < 0.5 * L1_PRE
    err3 = np.abs(_line(pre, "series to $z^3$").get_ydata() - exact.get_ydata())[inside]
    err7 = np.abs(_line(pre, "series to $z^7$").get_ydata() - exact.get_ydata())[inside]
    assert np.all(err7 <= err3 + 1e-12)


def test_equilibrium_figure_curves_solve_f_equals_mg():
    loads = np.geomspace(1e-3, 2.0, 25)
    fig = fs.equilibrium_load_figure(ratios=[1.0, 0.9], loads=loads,
                                     marks=[("example", 0.05, 1.0)])
    assert isinstance(fig, Figure)
    ax = fig.axes[0]
    for r, name in ((1.0, "$l_1 = l_0$"), (0.9, "$l_0/l_1$ = 0.9")):
        line = _line(ax, f"exact, {name}")
        p, y = line.get_xdata(), line.get_ydata()
        # dimensionless: k = l1 = 1, z = -y, load m g = p
        np.testing.assert_allclose(springs.force(-y, k=1.0, l0=r, l1=1.0), p, rtol=1e-9)
        # bounded by the large-load line p/4 + r (f > 4k(|z| - l0) below the centre)
        assert np.all(y < p / 4.0 + r)
    # the printed approximation for l1 = l0 is m g / (2k): ten times too small near p = 0.05
    printed = _line(ax, "printed (where real), $l_1 = l_0$")
    np.testing.assert_allclose(printed.get_ydata(), loads / 2.0)


def test_frequency_figure_matches_the_model_functions():
    amps = [0.001, 0.02, 0.04]
    fig = fs.frequency_amplitude_figure(k=K, m=M, l0=L0, l1_values=[L0, L1_PRE],
                                        amplitudes=amps)
    assert isinstance(fig, Figure) and len(fig.axes) == 2
    ax = fig.axes[1]
    exact = _line(ax, "exact (quadrature)").get_ydata()
    hb = _line(ax, "harmonic balance").get_ydata()
    # with pretension the frequency tends to sqrt(k1/m)/(2 pi) as A -> 0, and HB is exact there
    k1 = 4.0 * K * (1.0 - L0 / L1_PRE)
    assert math.isclose(exact[0], math.sqrt(k1 / M) / (2.0 * math.pi), rel_tol=1e-3)
    assert math.isclose(hb[0], exact[0], rel_tol=1e-4)
    assert np.all(np.diff(exact) > 0)  # hardening


@pytest.mark.parametrize("call, match", [
    (lambda: fs.force_series_figure(k=-1.0, l0=L0, l1_values=[L0]), r"k \[N/m\] = -1.0"),
    (lambda: fs.force_series_figure(k=K, l0=L0, l1_values=[]), r"l1_values \[m\]"),
    (lambda: fs.force_series_figure(k=K, l0=L0, l1_values=[0.08]), r"l1 \[m\] = 0.08 < l0"),
    (lambda: fs.equilibrium_load_figure(ratios=[1.0], loads=[0.1, -0.1]),
     r"loads \[-\] = -0.1"),
    (lambda: fs.equilibrium_load_figure(ratios=[1.5], loads=[0.1, 0.2]),
     r"ratios \[-\] = 1.5"),
    (lambda: fs.frequency_amplitude_figure(k=K, m=0.0, l0=L0, l1_values=[L0],
                                           amplitudes=[0.01, 0.02]), r"m \[kg\] = 0.0"),
    (lambda: fs.frequency_amplitude_figure(k=K, m=M, l0=L0, l1_values=[L0],
                                           amplitudes=[0.01]), r"amplitudes \[m\]"),
])
def test_figures_reject_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_exercise_answers_are_physical():
    z2 = EXERCISES["suspension-ex2"].answer()
    p = EX2_PARAMS
    assert math.isclose(-2.0 * p["k"] * z2**3 / p["l0"] ** 2, p["m"] * G, rel_tol=1e-12)
    z3 = EXERCISES["suspension-ex3"].answer()
    q = EX3_PARAMS
    assert z3 < 0.0
    assert math.isclose(springs.force(z3, k=q["k"], l0=q["l0"], l1=q["l1"]), q["m"] * G,
                        rel_tol=1e-10)


