"""Tests of decel.figures.energy_balance, decel.paper.claims.energy_balance and
decel.exercises.energy_balance.

Physics checked: the channel powers integrate to the budget's quadrature states and take
their closed forms at impact; the paper variant's coupling power is -m g Z' while the payload
rests at z_eq; the residual falls with the tolerance; the plotted closure line is E0; the
stage analysis agrees with the events (stage 1 ends at lift-off for an undamped payload,
nothing is dissipated in flight without air drag, the kinetic energy of the paper variant
is zero at the container's turning point); the checkers accept their computed answers
and reject the tempting wrong ones; bad arguments raise ValueErrors naming them.
"""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib.figure import Figure

from decel import presets, simulate
from decel.exercises import check
from decel.exercises import energy_balance as ex
from decel.figures import energy_balance as figs
from decel.model.energy import DISSIPATION_KEYS
from decel.paper.claims import energy_balance as cs
from decel.paper.ledger import STATUSES

EB = presets["energy-balance"]




@pytest.fixture(scope="module")
def fine():
    """Both variants of the energy-balance drop, finely sampled, over the first 50 ms (10 us:
    the trapezoid of the wall strike's damping power converges as dt^2, 2.6e-4 J here)."""
    return {var: simulate(EB, t_end=0.05, variant=var, max_step=1e-5)
            for var in ("consistent", "paper")}


def _cumtrapz(t, y):
    return np.concatenate([[0.0], np.cumsum(0.5 * np.diff(t) * (y[1:] + y[:-1]))])


@pytest.mark.parametrize("variant", ["consistent", "paper"])
def test_rates_integrate_to_the_quadrature_states(fine, variant):
    r = fine[variant]
    w = figs.dissipation_rates(r)
    e0 = r.energy["total"][0]
    for key in DISSIPATION_KEYS:
        assert np.max(np.abs(_cumtrapz(r.t, w[key]) - r.energy[key])) < 2e-5 * e0, key
    assert np.max(np.abs(_cumtrapz(r.t, w["coupling"]) - r.energy["coupling_work"])) < 2e-5 * e0
    assert np.allclose(w["dissipated"], sum(w[k] for k in DISSIPATION_KEYS))


def test_rates_at_impact_closed_form(fine):
    w = figs.dissipation_rates(fine["consistent"])
    p = EB
    assert w["stokes"][0] == pytest.approx(p.A * p.V0**2, rel=1e-12)
    assert w["coulomb_ground"][0] == pytest.approx(p.Delta * p.V0, rel=1e-12)
    assert w["payload_viscous"][0] == 0.0 and w["payload_coulomb"][0] == 0.0
    assert np.all(w["coupling"] == 0.0)  # no coupling work in the consistent variant


def test_paper_coupling_power_is_payload_weight_times_velocity(fine):
    r = fine["paper"]
    assert np.ptp(r.z) == 0.0  # the payload rests at z_eq (the printed equations' finding)
    w = figs.dissipation_rates(r)
    assert w["coupling"] == pytest.approx(-EB.m * EB.g * r.Zdot, rel=1e-9, abs=1e-9)
    assert np.all(w["payload_viscous"] == 0.0)


def test_rates_zero_out_of_contact_and_without_payload():
    r = simulate(presets["empty-concrete"], t_end=0.03)
    w = figs.dissipation_rates(r)
    assert np.all(w["payload_viscous"] == 0.0) and np.all(w["payload_coulomb"] == 0.0)
    air = r.phase == 0
    clear = air & (r.Z >= r.params.L0)
    assert np.all(w["dissipated"][clear] == 0.0)  # Ba = 0: no channel acts in flight
    # off the ground with the shell still deflected (after a release), only the shell's
    # relaxation dissipates, and it does here: the ground stops pushing before Z = L0
    relax = air & (r.Z < r.params.L0)
    assert np.any(relax) and np.all(w["release"][relax] > 0.0)
    assert np.array_equal(w["dissipated"][relax], w["release"][relax])
    assert np.any(w["stokes"][~air] > 0.0)


def test_residual_converges_with_rtol():
    runs = figs.residual_runs(EB, rtols=[1e-6, 1e-8, 1e-10], t_end=0.1)
    for var in ("consistent", "paper"):
        res = [np.max(np.abs(runs[(var, rt)].energy["residual"]))
               for rt in (1e-6, 1e-8, 1e-10)]
        assert res[0] > res[1] > res[2], var
    assert isinstance(figs.plot_residuals(runs), Figure)


def test_balance_detail_closure_line_is_E0(fine):
    fig = figs.plot_balance_detail({"consistent": fine["consistent"], "paper": fine["paper"]},
                                   t_max=0.04)
    assert isinstance(fig, Figure)
    for j, var in enumerate(("consistent", "paper")):
        ax = fig.axes[j]  # top row, column j (axes are created row by row)
        lines = {ln.get_label(): ln for ln in ax.lines}
        closure = np.asarray(lines["total + $D - W$"].get_ydata())
        e0 = fine[var].energy["total"][0]
        assert np.max(np.abs(closure - e0)) < 1e-5 * e0


def test_energy_evolution_figure(fine):
    fig = figs.plot_energy_evolution(fine["consistent"], t_detail=0.03, t_long=0.05)
    assert isinstance(fig, Figure)
    total = [ln for ln in fig.axes[2].lines if ln.get_label() == "sum (mechanical)"][0]
    r = fine["consistent"]
    n = len(total.get_ydata())
    assert np.allclose(total.get_ydata(), r.energy["total"][:n])


def test_stage_analysis_against_events():
    r = cs.run("energy-balance", "paper")
    t_imp, t_lift, _ = cs.first_bounce(r)
    # the paper's payload never moves: only ground channels, so stage 1 ends at lift-off
    assert t_imp == 0.0
    assert cs.stage1_end(r) == pytest.approx(t_lift, abs=1e-12)
    assert cs.stage2_duration(r) == 0.0 and cs.stage2_payload_share(r) == 0.0
    assert cs.ground_share(r) == pytest.approx(1.0)
    # its kinetic energy M Z'^2 / 2 is zero at the container's first turning point
    z_turn = [e.t for e in r.events if e.kind == "Z-turn"][0]
    assert cs.kinetic_min_time(r) == pytest.approx(z_turn, abs=1e-12)
    assert 0.0 < cs.peak_time(r, whole=True) < t_lift


def test_stage_analysis_consistent_orders():
    r = cs.run("energy-balance", "consistent")
    t1 = cs.stage1_end(r)
    assert 0.0 < t1 <= cs.first_bounce(r)[1] + 1e-12
    d50, d63, d90 = (cs.stage2_duration(r, f) for f in (0.5, cs.EFOLD_FRACTION, 0.9))
    assert 0.0 < d50 < d63 < d90
    assert 0.0 < cs.ground_share(r) < 1.0 and 0.0 < cs.stage2_payload_share(r) < 1.0
    empty = cs.run("empty-concrete", "consistent")
    assert cs.first_bounce(empty)[0] > 0.0  # it starts 5 mm above the ground
    assert cs.stage2_duration(empty) == 0.0  # nothing dissipates after its lift-off


def test_claims_evaluate_with_computed_statuses():
    claims = cs.claims()
    ids = [c.id for c in claims]
    assert len(ids) == len(set(ids))
    results = [c.evaluate() for c in claims]
    assert all(res.status in STATUSES and res.chapter == cs.CHAPTER for res in results)
    by_id = {res.id: res for res in results}
    assert by_id["eb-stage1-end-paper"].computed == pytest.approx(
        1e3 * cs.first_bounce(cs.run("energy-balance", "paper"))[1])


def test_checker_ex1_accepts_computed_rejects_wrong():
    right = ex.EXERCISES["energy_balance-ex1"].answer()
    assert right == pytest.approx(EB.A * EB.V0**2 + EB.Delta * EB.V0, rel=1e-12)
    assert check("energy_balance-ex1", right)
    assert not check("energy_balance-ex1", EB.A * EB.V0**2)  # Coulomb term forgotten
    assert not check("energy_balance-ex1", EB.A * EB.V0)  # a force, not a power
    assert not check("energy_balance-ex1", 0.5 * EB.A * EB.V0**2)


def test_checker_ex2_accepts_computed_rejects_wrong():
    r = simulate(EB, t_end=ex.EX_T_END)
    t_lift = ex.first_lift(r)
    right = ex.EXERCISES["energy_balance-ex2"].answer()
    assert check("energy_balance-ex2", right)
    assert not check("energy_balance-ex2", float(np.interp(t_lift, r.t, r.energy["dissipated"])))
    assert not check("energy_balance-ex2", r.energy["stokes"][-1] + 1.0)
    assert 0.0 < right < r.energy["total"][0]


def test_checker_ex3_accepts_computed_rejects_wrong():
    p = ex.undamped_params()
    r = simulate(p, t_end=ex.EX_T_END, variant="paper")
    e_max = p.L0 - r.Z.min()
    right = ex.EXERCISES["energy_balance-ex3"].answer()
    assert right == pytest.approx(p.m * p.g * e_max, rel=1e-4)  # W = m g (L0 - Z)
    assert check("energy_balance-ex3", right)
    assert not check("energy_balance-ex3", p.M * p.g * e_max)
    assert not check("energy_balance-ex3", p.m * p.g * p.L0)
    # the consistent variant conserves its own energy without damping: its drift stays
    # four orders below the paper variant's change
    rc = simulate(p, t_end=ex.EX_T_END)
    assert np.max(np.abs(rc.energy["total"] - rc.energy["total"][0])) < 1e-4 * right


def test_validation_messages(fine):
    with pytest.raises(ValueError, match=r"result = dict object: must be a DropResult"):
        figs.dissipation_rates({})
    with pytest.raises(ValueError, match=r"t_long \[s\] = 0.01: must be >= t_detail"):
        figs.plot_energy_evolution(fine["paper"], t_detail=0.02, t_long=0.01)
    with pytest.raises(ValueError, match=r"t_detail \[s\] = -1.0: must be > 0"):
        figs.plot_energy_evolution(fine["paper"], t_detail=-1.0, t_long=0.01)
    with pytest.raises(ValueError, match=r"rtols: need at least one"):
        figs.residual_runs(EB, rtols=[], t_end=0.01)
    with pytest.raises(ValueError, match=r"results: need at least one drop"):
        figs.plot_balance_detail({}, t_max=0.01)
    with pytest.raises(ValueError, match=r"t_max \[s\] = 0.0: must be > 0"):
        figs.plot_balance_detail({"x": fine["paper"]}, t_max=0.0)
    with pytest.raises(ValueError, match=r"the container has not lifted off"):
        ex.first_lift(simulate(EB, t_end=0.005))


@pytest.mark.parametrize("wall", [dict(wall_law="hunt-crossley"), dict(wall_law="liner")])
def test_the_wall_power_integrates_to_its_channel_on_every_wall_law(wall):
    """The wall's power, from each segment's mode and the law's own damping (or a crushing
    liner's plateau force), integrates to the budget's wall channel."""
    r = simulate(EB.replace(**wall), t_end=0.05, max_step=2e-6, rtol=1e-10)
    w = figs.dissipation_rates(r)
    total = r.energy["wall_damping"][-1]
    assert total > 0.0
    assert _cumtrapz(r.t, w["wall_damping"])[-1] == pytest.approx(total, rel=2e-3)
