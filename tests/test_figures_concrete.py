"""Tests of decel.figures.concrete, decel.exercises.concrete and decel.paper.claims.concrete.

Figures plot the runs' data (the stripe is Z +- wall, phases come from decel.analysis.phases); the
stage, swing, rest and opposition measures are checked on constructed or closed-form cases;
the claims carry the printed numbers and compute statuses; the exercise checkers accept their
computed answers and reject wrong ones; bad arguments raise ValueErrors naming them.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from matplotlib.figure import Figure

import decel
from decel.analysis import phases
from decel.exercises import check
from decel.exercises import concrete as ex
from decel.figures import concrete as figs
from decel.paper.claims import concrete as cc

P = decel.presets["concrete-2m"]




@pytest.fixture(scope="module")
def runs():
    return {v: decel.simulate(P, t_end=0.4, variant=v, max_step=1e-3)
            for v in ("consistent", "paper")}


def test_rattle_space_geometry():
    wall, clearance = figs.rattle_space(P)
    h = decel.paper.presets.PRINTED_SHELL["h"]
    assert P.h_wall == h
    assert wall == pytest.approx(P.L0 - h, rel=1e-12)
    assert clearance == P.clearance  # the model's own rattle space, one definition
    # the default box is what the horizontal springs leave inside the equator (to 1 mm)
    assert P.payload_height == pytest.approx(2.0 * (figs.R_PERP - h - P.l1), abs=1e-3)


def test_impact_figure(runs):
    fig = figs.plot_impact(runs)
    assert isinstance(fig, Figure)
    ax_z, ax_p, ax_a = fig.axes[:3]
    r = runs["paper"]
    paper_lines = [ln for ln in ax_a.lines if ln.get_label().startswith("paper")]
    # paper variant: payload acceleration curve equals the container's
    assert np.array_equal(paper_lines[0].get_ydata(), paper_lines[1].get_ydata())
    assert ax_z.lines[0].get_ydata()[0] == pytest.approx(P.L0 * 1e3)
    first = next(iter(runs.values()))  # the payload's height panel (the paper's inset)
    assert ax_p.lines[0].get_ydata()[0] == pytest.approx((P.L0 + first.z[0]) * 1e3)
    assert r.t[-1] > figs.IMPACT_SPAN


def test_timeline_stripe_and_phases(runs):
    wall, clearance = figs.rattle_space(P)
    r = runs["consistent"]
    fig = figs.plot_timeline(r, wall=wall, clearance=clearance)
    ax_z, ax_a = fig.axes
    stripe = ax_z.collections[0].get_paths()[0].vertices[:, 1]
    assert stripe.max() == pytest.approx((r.Z.max() + wall) * 1e3, rel=1e-9)
    texts = [t.get_text() for t in ax_a.texts]
    assert texts == [ph.label for ph in phases.impact_phases(r) if ph.t1 <= 0.4]
    # the 13 cm box strikes the floor in phase I, before the container's lowest point, and
    # its lowest point is then past: the next (the end of a phase II) comes, if at all, only
    # in a strike after lift-off
    assert texts[0] == "I"
    lift = next(e.t for e in r.events if e.kind == "lift")
    assert all(ph.t1 > lift for ph in phases.impact_phases(r)[1:2])
    small = decel.simulate(P.replace(payload_height=0.05), t_end=0.4, max_step=1e-3)
    fig = figs.plot_timeline(small, wall=small.params.L0 - small.params.h_wall,
                             clearance=small.params.clearance)
    # (IV, to the apex of the flight at 0.58 s, is past the 0.4 s of the figure)
    assert [t.get_text() for t in fig.axes[1].texts] == ["I", "II", "III"]


def test_cycle_phases_drop_out_of_cycle_phases():
    r = decel.simulate(P, t_end=3.0)
    kept = figs.cycle_phases(r)
    touches = [0.0] + [e.t for e in r.events if e.kind == "touch"]
    for ph in kept:
        assert ph.t0 < ph.t1
        if ph.cycle + 1 < len(touches):
            assert ph.t1 <= touches[ph.cycle + 1]
    # impact_phases keeps every phase inside its cycle (fixed): only the t_max cut remains
    assert kept == [ph for ph in phases.impact_phases(r) if ph.t1 <= r.t[-1]]


def test_dissipation_and_complete_figures(runs):
    r = runs["consistent"]
    st = cc.stages(r)
    fig = figs.plot_dissipation(r, stages=st)
    assert len(fig.axes) == 2
    fig = figs.plot_complete({"consistent": cc.complete_run("consistent")})
    line = fig.axes[0].lines[0]
    assert line.get_label() == f"consistent: {cc.bounces_until_rest('consistent')} lift-offs"


def test_stages_partition_and_group_sums():
    r = cc.complete_run("consistent")
    G = cc.dissipation_groups(r)
    total = G["impact deformation"] + G["regular friction"] + G["wall strikes"]
    assert total == pytest.approx(np.asarray(r.energy["dissipated"]), rel=1e-12, abs=1e-12)
    s = cc.stages(r)
    assert s.touch == 0.0
    assert s.lift == next(e.t for e in r.events if e.kind == "lift")
    # larger fractions end stage 2 later; fraction 1 ends where the friction stops growing
    ends = [cc.stages(r, fraction=f).end for f in (0.25, 0.5, 0.9, 1.0)]
    assert np.all(np.diff(ends) > 0.0)


def test_stage2_is_empty_without_friction():
    s = cc.stages(cc.complete_run("paper"))
    assert s.stage2 == 0.0 and s.stage1 > 0.0


def test_rest_time_and_counts():
    for v in ("consistent", "paper"):
        r = cc.complete_run(v)
        t_rest = cc.rest_time(r)
        assert t_rest is not None and not any(e.t > t_rest for e in r.events)
        assert cc.bounces_until_rest(v) == sum(e.kind == "lift" for e in r.events)
    assert cc.rest_time(decel.simulate(P, t_end=0.1)) is None


def test_swings_counts_travel_threshold():
    r = decel.simulate(P, t_end=3.0)
    all_turns = int(2 * phases.payload_oscillations(r))
    assert cc.swings(r, min_amplitude=0.0) == all_turns > 0
    counts = [cc.swings(r, min_amplitude=a) for a in (0.0, 1e-3, 1e-2, 3e-2, 0.1)]
    assert all(a >= b for a, b in zip(counts, counts[1:]))  # a larger threshold counts fewer
    assert counts[-1] == 0  # no half swing travels 0.1 m: the rattle space is 50 mm


def test_opposition_on_constructed_motion():
    r = decel.simulate(P, t_end=0.3, max_step=1e-3)
    assert cc.opposition(r, t0=0.0, t1=0.3) == pytest.approx(
        cc.opposition(r, t0=0.0, t1=0.3, n=8001), abs=1e-3)
    assert -1.0 <= cc.opposition(r, t0=0.0, t1=0.3) <= 1.0
    with pytest.raises(ValueError, match="constant"):
        cc.opposition(decel.simulate(P, t_end=0.3, variant="paper"), t0=0.0, t1=0.3)


def test_claims_print_the_papers_numbers_and_compute_statuses():
    cs = cc.claims()
    assert [c.printed for c in cs] == [15.0, 15.0, 60.0, 60.0, 2.0, 2.0, 2.5, 2.5]
    assert all(c.chapter == "concrete" for c in cs)
    results = [c.evaluate() for c in cs]
    assert all(r.computed is not None for r in results)
    by_id = {r.id: r for r in results}
    assert by_id["concrete-stage1"].computed == pytest.approx(
        1e3 * cc.stages(cc.complete_run("consistent")).stage1)


def test_checker_ex1_linear_estimate():
    K = ex.stiffness_for_peak(600.0)
    assert check("concrete-ex1", K)
    assert not check("concrete-ex1", P.K)
    assert not check("concrete-ex1", (P.M + P.m) * (600.0 * P.g / P.V0) ** 2)  # total mass
    # the fitted K's linear estimate is within a few per cent of the simulated peak
    est = P.V0 * math.sqrt(P.K / P.M)
    sim = decel.simulate(P, t_end=0.03).peak_container_acceleration
    assert est == pytest.approx(sim, rel=0.05)


def test_checker_ex2_keeps_payload_off_the_wall():
    k = ex.wall_safe_stiffness()
    assert ex.largest_penetration_at(k) == pytest.approx(0.0, abs=1e-6)  # just touches
    assert ex.largest_penetration_at(0.9 * k) > 0.0  # softer: it strikes
    assert ex.largest_penetration_at(1.1 * k) < 0.0  # stiffer: it stays clear
    # the 13 cm box strikes whatever the springs (the shell's deflection closes the gap)
    assert ex.largest_penetration_at(1e6, payload_height=P.payload_height) > 0.0
    assert check("concrete-ex2", k)
    assert not check("concrete-ex2", P.k)


def test_checker_ex3():
    share = ex.payload_share()
    assert 0.0 < share < 1.0
    assert check("concrete-ex3", share)
    assert not check("concrete-ex3", 100.0 * share)  # per cent, not a fraction


def test_validation_messages(runs):
    wall, _ = figs.rattle_space(P)
    with pytest.raises(ValueError, match=r"clearance \[m\] = 1.0: must lie in"):
        figs.plot_timeline(runs["consistent"], wall=wall, clearance=1.0)
    with pytest.raises(ValueError, match="params = dict object: must be a DropParams"):
        figs.rattle_space({})
    with pytest.raises(ValueError, match=r"fraction \[-\] = 0.0: must lie in"):
        cc.stages(runs["consistent"], fraction=0.0)
    with pytest.raises(ValueError, match=r"min_amplitude \[m\] = -1.0"):
        cc.swings(runs["consistent"], min_amplitude=-1.0)
    with pytest.raises(ValueError, match=r"t1 \[s\] = 0.0: must be > t0"):
        cc.opposition(runs["consistent"], t0=0.1, t1=0.0)
    with pytest.raises(ValueError, match=r"peak_g \[g\] = 0.0: must be > 0"):
        ex.stiffness_for_peak(0.0)
    with pytest.raises(ValueError, match="stages = tuple object: must be a Stages"):
        figs.plot_dissipation(runs["consistent"], stages=(0.0, 0.1, 0.2))
