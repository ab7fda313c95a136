"""The explorer widgets, driven programmatically (no browser: see tests/test_voila.py).

Each test moves a control the way a user would (setting its value) and checks the physics of
what the explorer then shows: the readout against the simulated drop, the drawn lines against
closed forms (energy conservation, sqrt(E) scaling of shell frequencies, the linear spring
stiffness), the variants' known difference, and that slider bounds make bad values impossible.
"""

from __future__ import annotations

import json
import subprocess
import sys
from io import BytesIO
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from decel.analysis.ground import GROUNDS, ground, on_ground
from decel.constants import G
from decel.widgets import drop_explorer, shell_modes_explorer, spring_force_explorer
from decel.widgets.drop import (
    DROP_CONTROLS,
    NO_GROUND,
    compute_drop,
    default_values,
    ground_choices,
    readout_html,
)
from decel.widgets.drop_figure import DropFigure, nice_limits

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def box():
    return drop_explorer()


def test_slider_changes_readout_and_lines(box):
    text = box.readout.value
    y = box.figure.lines["payload_acc"].get_ydata().copy()
    png = box.image.value
    box.controls["k"].value = 3000.0
    assert box.data.values["k"] == 3000.0
    assert box.readout.value != text
    assert not np.array_equal(box.figure.lines["payload_acc"].get_ydata(), y)
    assert box.image.value != png
    box.controls["k"].value = 1200.0
    assert box.readout.value == text  # same drop, same readout


def test_readout_matches_the_simulated_drop(box):
    d = box.data
    r = d.result
    assert f"{d.peak_payload_g:.1f} g" in box.readout.value
    # the refined peak is at least every sampled value and close to the largest one
    sampled = np.max(np.abs(r.payload_acceleration)) / G
    assert sampled <= d.peak_payload_g * (1 + 1e-9)
    assert d.peak_payload_g < sampled * 1.01
    # first impact: the container touches from t = 0 until Z returns to L0
    t_lift = d.impact_duration
    assert t_lift is not None and f"{t_lift * 1e3:.2f} ms" in box.readout.value
    inside = (r.t > 0.0) & (r.t < t_lift)
    assert np.all(r.Z[inside] < r.params.L0)
    assert r.Z[np.searchsorted(r.t, t_lift)] == pytest.approx(r.params.L0, abs=1e-9)


def test_wall_hit_follows_the_rattle_limit(box):
    c = box.controls
    c["payload_height"].value = c["payload_height"].max  # smallest rattle space
    assert box.data.hits_wall
    assert any(e.kind == "wall" for e in box.data.result.events)  # the model's stop
    assert "hits the wall: <b>yes</b>" in box.readout.value
    c["payload_height"].value = c["payload_height"].min
    c["H"].value = c["H"].min  # a gentle drop in the largest rattle space
    assert box.data.rattle_limit > box.data.max_abs_z and not box.data.hits_wall
    assert "hits the wall: no" in box.readout.value
    # the dotted limit lines sit at +- clearance [mm], the model's own definition
    lim = box.data.result.params.clearance * 1e3
    assert sorted(line.get_ydata()[0] for line in box.figure.limits) == pytest.approx([-lim, lim])
    for name in ("payload_height", "H"):
        c[name].value = next(x.default for x in _controls() if x.name == name)


def _controls():
    return DROP_CONTROLS


def test_variant_dropdown_changes_the_result(box):
    consistent = box.data
    box.controls["variant"].value = "paper"
    paper = box.data
    box.controls["variant"].value = "consistent"
    assert paper.values["variant"] == "paper" and paper.result.variant == "paper"
    assert paper.peak_payload_g != consistent.peak_payload_g
    # paper variant from z(0) = z_eq: the payload never feels the container (decel.model.equations),
    # so it moves with it: payload and container accelerations are the same
    assert np.array_equal(paper.result.z, np.full_like(paper.result.z, paper.result.z[0]))
    assert paper.peak_payload_g == pytest.approx(paper.peak_container_g, rel=1e-9)
    # consistent: the default suspension lets the payload strike the floor, and the strike
    # sets its peak, well above the container's
    assert consistent.hits_wall == any(e.kind == "wall" for e in consistent.result.events)
    assert consistent.hits_wall and consistent.peak_payload_g > consistent.peak_container_g


@pytest.mark.parametrize("variant", ["consistent", "paper"])
def test_drawn_energy_sum_is_constant(variant):
    values = default_values() | {"variant": variant, "payload_start": "unloaded"}
    fig = DropFigure()
    data = compute_drop(values)
    fig.render(data)
    total = fig.lines["sum"].get_ydata()
    e0 = data.result.energy["kinetic"][0]
    assert np.ptp(total) < 1e-4 * e0
    assert fig.lines["kinetic"].get_ydata()[0] == pytest.approx(e0)


def test_bad_values_are_clamped_by_the_slider_bounds(box):
    c = box.controls
    c["k"].value = -5.0
    assert c["k"].value == c["k"].min > 0.0
    c["k"].value = 1200.0
    c["l1"].value = c["l0"].value - 0.02  # would compress the springs: l1 < l0
    assert c["l1"].value == c["l0"].value
    c["l0"].value = c["l1"].value + 0.03
    assert c["l0"].value == c["l1"].value
    c["l1"].value = 0.12  # raise l1, then l0 may follow up to it
    c["l0"].value = 0.11
    assert (c["l0"].value, c["l1"].value) == (0.11, 0.12)
    assert box.data.result.params.l1 >= box.data.result.params.l0
    c["l0"].value, c["l1"].value = 0.09, 0.09
    for name, ctrl in c.items():
        if hasattr(ctrl, "min") and name not in ("l0", "l1"):
            ctrl.value = -1e9
            assert ctrl.value == ctrl.min and ctrl.min >= 0.0
            ctrl.value = next(x.default for x in _controls() if x.name == name)
    assert box.data.error is None


def test_a_drop_the_model_cannot_finish_is_reported():
    values = default_values() | {"H": 10.0, "M": 5.0, "m": 2.0, "a": 500.0}
    data = compute_drop(values)
    assert data.result is None and "deflection reached L0" in data.error
    assert readout_html(data).startswith("<b>No result:</b>")
    fig = DropFigure()
    fig.render(data)
    assert all(len(line.get_xdata()) == 0 for line in fig.lines.values())


def test_blitted_update_draws_the_same_pixels_as_a_fresh_figure():
    from PIL import Image

    a = compute_drop(default_values())
    b = compute_drop(default_values() | {"k": 1210.0})
    reused, fresh = DropFigure(), DropFigure()
    reused.render(a)
    reused.render(b)
    fresh.render(b)
    assert reused.full_redraws == 1  # the second render was blitted
    assert [ax.get_ylim() for ax in reused.axes] == [ax.get_ylim() for ax in fresh.axes]
    pix = [np.asarray(Image.open(BytesIO(f.png()))) for f in (reused, fresh)]
    assert np.array_equal(pix[0], pix[1])


@given(st.floats(-1e6, 1e6), st.floats(0.0, 1e6))
def test_nice_limits_contain_the_data(lo, span):
    a, b = nice_limits(lo, lo + span)
    slack = 1e-8 * (b - a)  # the rounding forgives 1e-9 of a step (floating-point noise)
    assert a <= lo + slack and b >= lo + span - slack
    if span > 1e-6 * max(1.0, abs(lo)):
        assert b - a <= 3.0 * span


def test_shell_frequencies_scale_with_sqrt_e():
    box = shell_modes_explorer()
    f1 = box.data["table"].copy()
    e1 = box.controls["E"].value
    box.controls["E"].value = 100.0 * e1
    assert np.allclose(box.data["table"], 10.0 * f1, equal_nan=True, rtol=1e-9)
    drawn = box.figure.lines["bending"].get_ydata()
    assert drawn[2] == pytest.approx(box.data["table"][0, 2])
    assert np.isnan(drawn[1])  # n = 1: rigid-body zero, not drawn on the log axis
    box.controls["theory"].value = "shear"
    assert box.data["table"].shape[0] == 3
    assert np.isfinite(box.figure.lines["thickness-shear"].get_ydata()[2])


def test_spring_explorer_linear_stiffness_and_bounds():
    box = spring_force_explorer()
    assert box.data["k1"] == pytest.approx(0.0, abs=1e-9)  # l1 = l0: no linear stiffness
    assert "-0 N/m" not in box.readout.value and "k1 = -f'(0) = <b>0 N/m" in box.readout.value
    box.controls["ratio"].value = 1.25
    k = box.controls["k"].value
    assert box.data["k1"] == pytest.approx(4.0 * k * (1.0 - 1.0 / 1.25))
    z = box.figure.lines["linear -k1 z"].get_xdata() * 1e-3
    f = box.figure.lines["linear -k1 z"].get_ydata()
    assert np.allclose(f, -box.data["k1"] * z)
    # near z = 0 the force follows its linear part
    zf, ff = box.data["z"], box.data["f"]
    small = np.abs(zf) < 0.02 * box.data["l1"]
    assert np.allclose(ff[small], -box.data["k1"] * zf[small], rtol=1e-2, atol=1e-12)
    box.controls["ratio"].value = 0.5  # compressed springs cannot be set
    assert box.controls["ratio"].value == 1.0


def test_importing_the_core_skips_the_book_layer():
    """``import decel`` (models, solvers, paper) loads neither widgets nor plotting."""
    code = ("import sys, decel; "
            "assert 'ipywidgets' not in sys.modules and 'matplotlib' not in sys.modules")
    subprocess.run([sys.executable, "-c", code], check=True, cwd=ROOT)


def test_importing_the_widgets_does_no_work():
    """Importing ``decel.widgets`` builds no widget and no figure and runs no drop."""
    code = ("import decel.widgets, matplotlib.pyplot as plt; "
            "from ipywidgets.widgets.widget import _instances; "
            "assert not _instances and not plt.get_fignums()")
    subprocess.run([sys.executable, "-c", code], check=True, cwd=ROOT)


def test_explorer_notebook_ships_no_widget_state_or_outputs():
    nb = json.loads((ROOT / "book" / "explorer.ipynb").read_text(encoding="utf8"))
    assert "widgets" not in nb["metadata"]
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    calls = [c for c in code if "explorer()" in "".join(c["source"])]
    assert len(calls) == 4
    for cell in calls:
        assert "".join(cell["source"]).startswith("# NBVAL_IGNORE_OUTPUT")
        assert cell["outputs"] == []


def test_ground_dropdown_applies_the_calibrated_ground():
    assert ground_choices() == (NO_GROUND, *GROUNDS)
    box = drop_explorer()
    as_set = box.data.result.params
    box.controls["ground"].value = "sand"
    assert box.data.result.params == on_ground(as_set, ground("sand"))
    assert box.data.peak_payload_g != pytest.approx(compute_drop(default_values()).peak_payload_g)
    box.controls["ground"].value = NO_GROUND
    assert box.data.result.params == as_set


# --- the design explorer ---------------------------------------------------------------
def test_design_explorer_judges_the_design_as_decel_design_does():
    from decel.design import evaluate
    from decel.exercises.design import problem
    from decel.widgets import design_explorer
    from decel.widgets.design import compute_design, design_readout, design_region

    values = {"k": 15000.0, "pretension": 1.2, "alpha": 50.0, "H": 2.0}
    data = compute_design(values)
    ev = evaluate(problem(heights=(2.0,)), np.array([[15000.0, 1.2, 50.0]]))
    assert data["peak_g"] == ev.peak_g[0] and data["feasible"] == ev.feasible[0]
    # the strike margin: the payload's smallest distance to the wall, from fine steps
    assert 0.0 < data["margin"] < data["clearance"]
    assert "closest to the wall" in design_readout(data)
    soft = compute_design(values | {"k": 1000.0, "alpha": 1.0})
    assert not soft["feasible"] and soft["strikes"] > 0  # soft and undamped: it strikes
    assert soft["margin"] < 0.0 and "touches the wall" in design_readout(soft)
    region = design_region(1.2, 2.0)
    assert region["peak_g"].shape == (region["alpha"].size, region["k"].size)
    assert region["feasible"].any() and not region["feasible"].all()
    box = design_explorer()
    box.controls["k"].value = 1000.0
    box.controls["alpha"].value = 1.0
    assert "infeasible" in box.readout.value and box.image.value[:4] == b"\x89PNG"
