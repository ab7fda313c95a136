"""The figures and exercise checkers of the chapter "Ground types"."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib.figure import Figure

import decel
from decel.exercises import ground_types as ex
from decel.figures import ground_types as fg
from decel.paper import grounds as gr


def test_calibration_figure_plots_the_residuals():
    printed = np.array([[1.0, 2.0], [3.0, 4.0]])
    computed = printed * np.array([[1.1, 0.9], [1.0, 2.0]])
    fig = fg.calibration_figure(V0=[2.0, 10.0], names=["sand", "water"], printed=printed,
                                computed=computed)
    assert isinstance(fig, Figure)
    res = [ln.get_ydata() for ln in fig.axes[1].get_lines() if ln.get_label() in
           ("sand", "water")]
    np.testing.assert_allclose(np.column_stack(res), np.log(computed / printed))
    with pytest.raises(ValueError, match="table shape"):
        fg.calibration_figure(V0=[2.0], names=["sand"], printed=printed, computed=computed)


def test_energy_profiles_figure_shows_each_ground():
    rs = {n: decel.simulate(gr.on_ground(gr.default_base(), gr.ground(n)).replace(V0=2.0),
                            t_end=0.02) for n in ("concrete", "water")}
    fig = fg.energy_profiles_figure(rs, t_max=0.02)
    assert isinstance(fig, Figure) and len(fig.axes) == 2
    top = {ln.get_label(): ln for ln in fig.axes[0].get_lines()}
    np.testing.assert_allclose(top["water"].get_ydata(), rs["water"].energy["dissipated"])
    with pytest.raises(ValueError, match="at least one ground"):
        fg.energy_profiles_figure({})


def test_synchronism_figure_runs():
    fig = fg.synchronism_figure(V0=[2.0, 10.0], names=["grass"], printed=[[1.0], [2.0]],
                                computed=[[-0.1], [0.3]])
    assert isinstance(fig, Figure) and len(fig.axes) == 2




def test_exercise2_answer_is_the_closed_form():
    p = ex.ex2_params()
    exact = np.sqrt(decel.constants.G**2 + p.K * p.V0**2 / p.M) / decel.constants.G
    assert ex.EXERCISES["ground_types-ex2"].answer() == pytest.approx(exact, rel=1e-6)
