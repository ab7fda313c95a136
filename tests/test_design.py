"""decel.design: problems, the robust optimum against a brute-force scan, the Pareto front
checked by simulate, infeasible problems, and Sobol' indices."""

from __future__ import annotations

import math

import numpy as np
import pytest

import decel
from decel.analysis.phases import largest_penetration
from decel.constants import G
from decel.contact import critical_deflection, force_coefficients
from decel.design import (
    NoFeasibleDesign,
    Problem,
    evaluate,
    optimize,
    scenario_drops,
    sensitivity,
)
from decel.paper.presets import PRINTED_SHELL

BASE = decel.presets["concrete-2m"].replace(payload_height=0.05)


def test_problem_validates_its_fields():
    with pytest.raises(ValueError, match="'q' unknown"):
        Problem(base=BASE, variables={"q": (1.0, 2.0)})
    with pytest.raises(ValueError, match=r"variables\['k'\] \[N/m\] = \(5.0, 1.0\): empty or "
                                         "inverted"):
        Problem(base=BASE, variables={"k": (5.0, 1.0)})
    with pytest.raises(ValueError, match="l1 / l0 must be >= 1"):
        Problem(base=BASE, variables={"pretension": (0.8, 1.2)})
    with pytest.raises(ValueError, match="'rattle' objective needs a g limit"):
        Problem(base=BASE, variables={"k": (1e3, 1e4)}, objective="rattle")
    with pytest.raises(ValueError, match="needs the shell's"):
        Problem(base=BASE, variables={"h": (3e-3, 6e-3)})
    with pytest.raises(ValueError, match="no payload"):
        Problem(base=BASE.replace(payload=False), variables={"k": (1e3, 1e4)})
    with pytest.raises(ValueError, match=r"heights \[m\] = -1"):
        Problem(base=BASE, variables={"k": (1e3, 1e4)}, heights=(-1.0,))


def test_variables_set_the_drop():
    shell = {k: PRINTED_SHELL[k] for k in ("E", "R", "nu")}
    prob = Problem(base=BASE, variables={"pretension": (1.0, 1.3), "h": (3e-3, 6e-3)},
                   shell=shell, heights=(1.0, 2.0))
    d = prob.design({"pretension": 1.2, "h": 5e-3})
    assert d.l1 == BASE.l1 and d.l0 == pytest.approx(BASE.l1 / 1.2)
    a, b, c = force_coefficients(E=shell["E"], h=5e-3, R=shell["R"], nu=shell["nu"])
    assert (d.a, d.b, d.c, d.h_wall) == (a, b, c, 5e-3)
    assert d.e_c == critical_deflection(h=5e-3, nu=shell["nu"])
    drops = scenario_drops(prob, d)
    assert [p.V0 for p in drops] == pytest.approx([math.sqrt(2 * G * h) for h in (1.0, 2.0)])


def test_the_elastic_shell_law_sets_a_tabulated_ground():
    """contact_law="elastic": the thickness sets the elastic shell's force curve (16x the
    printed law's), a tabulated ground, and the designed drop runs on it."""
    shell = {k: PRINTED_SHELL[k] for k in ("E", "R", "nu")}
    with pytest.raises(ValueError, match="make 'h'"):
        Problem(base=BASE, variables={"k": (1e3, 1e4)}, shell=shell, contact_law="elastic")
    with pytest.raises(ValueError, match="contact_law"):
        Problem(base=BASE, variables={"h": (3e-3, 6e-3)}, shell=shell, contact_law="fe")
    prob = Problem(base=BASE, variables={"h": (3e-3, 6e-3)}, shell=shell,
                   contact_law="elastic")
    d = prob.design({"h": 4.78e-3})
    printed = Problem(base=BASE, variables={"h": (3e-3, 6e-3)}, shell=shell).design(
        {"h": 4.78e-3})
    assert d.ground_law == "table" and d.h_wall == 4.78e-3 and len(d.ground_table) == 64
    e = 8e-3
    F_elastic = decel.model.contact_elastic(e, d, 1)
    a, b, _ = force_coefficients(E=shell["E"], h=4.78e-3, R=shell["R"], nu=shell["nu"])
    assert 170.0 < F_elastic < 215.0 and 10.0 < a * math.sqrt(e) + b * e * e < 13.0
    r = decel.simulate(scenario_drops(prob, d)[0], t_end=0.1)
    assert np.max(np.abs(r.energy["residual"])) <= 1e-6 * r.energy["total"][0]
    soft = scenario_drops(prob, printed.replace(K=0.0))[0]  # the printed law alone
    with pytest.raises(decel.SolverError, match="deflection reached L0"):
        decel.simulate(soft, t_end=0.1)  # bottoms out where the elastic shell holds


@pytest.fixture(scope="module")
def one_d():
    prob = Problem(base=BASE, variables={"k": (2000.0, 1e5)}, heights=(1.0, 2.0))
    return prob, optimize(prob, samples=128)


def test_optimum_beats_a_brute_force_scan_and_is_checked(one_d):
    prob, d = one_d
    ks = np.geomspace(2000.0, 1e5, 400)
    ev = evaluate(prob, ks[:, None])
    assert ev.feasible.any()
    best_scan = ev.peak_g[ev.feasible].min()
    assert d.peak_payload_g <= best_scan * 1.01
    # the optimum is feasible drop by drop, and its peak is what simulate says
    peaks = []
    for p in scenario_drops(prob, d.params):
        r = decel.simulate(p, t_end=prob.t_end)
        assert not any(e.kind == "wall" for e in r.events) and largest_penetration(r) <= 0.0
        peaks.append(r.peak_payload_acceleration / G)
    assert d.peak_payload_g == pytest.approx(max(peaks), rel=1e-12)
    # softer springs protect better until the payload reaches the floor: the wall is active
    assert "wall" in d.active_constraint
    assert d.rattle_used <= prob.base.clearance


def test_pareto_front_is_monotone_and_feasible(one_d):
    prob, d = one_d
    front = d.pareto
    assert len(front) >= 3
    rattle = [p.rattle_used for p in front]
    peak = [p.peak_payload_g for p in front]
    assert all(np.diff(rattle) >= 0.0) and all(np.diff(peak) <= 0.0)  # a trade-off
    for p in front[:: max(1, len(front) // 4)]:
        for q in scenario_drops(prob, prob.design(p.values)):
            r = decel.simulate(q, t_end=prob.t_end)
            assert largest_penetration(r) <= 0.0


def test_an_unreachable_g_limit_is_reported_with_the_best_value(one_d):
    prob, d = one_d
    hard = Problem(base=BASE, variables={"k": (2000.0, 1e5)}, heights=(1.0, 2.0), g_limit=10.0)
    with pytest.raises(ValueError, match=r"g_limit \[g\] = 10.0: no design in the bounds meets "
                                         r"it; the best reachable robust peak is [\d.]+ g") as info:
        optimize(hard, samples=64, refine=False)
    # the error carries the best reachable design, the value its message prints
    err = info.value
    assert isinstance(err, NoFeasibleDesign)
    assert err.best_peak_g > hard.g_limit
    assert f"{err.best_peak_g:.4g} g" in str(err)
    assert 2000.0 <= err.best_values["k"] <= 1e5
    again = evaluate(hard, [[err.best_values["k"]]])  # the same design, simulated again
    assert again.peak_g[0] == pytest.approx(err.best_peak_g, rel=1e-9)
    assert again.strikes[0] == 0
    with pytest.raises(ValueError, match="widen the bounds"):
        optimize(Problem(base=decel.presets["concrete-2m"], variables={"k": (100.0, 740.0)}),
                 samples=16)


def test_sensitivity_finds_the_input_that_matters():
    p = BASE.replace(k=30000.0)
    s = sensitivity(p, {"H": (1.0, 2.0), "Ba": (0.0, 0.01)}, n=64, seed=2)
    assert s.inputs == ("H", "Ba") and s.drops == 64 * 4
    assert s.total[0] > 0.8 and abs(s.total[1]) < 0.05  # air drag over 0.3 s: nothing
    assert np.all(s.total_ci[:, 0] <= s.total_ci[:, 1])
    assert s.mean_g > 0.0 and s.std_g > 0.0
    with pytest.raises(ValueError, match="power of 2"):
        sensitivity(p, {"H": (1.0, 2.0)}, n=100)
    with pytest.raises(ValueError, match="'zz' unknown"):
        sensitivity(p, {"zz": (1.0, 2.0)})
    with pytest.raises(ValueError, match="empty range"):
        sensitivity(p, {"H": (2.0, 1.0)})


def test_sensitivity_varies_the_ground_s_damping():
    """"ground_damping" is an uncertain input like the ground's stiffness: it adds to the
    contact's Stokes damping of every drop, so a softer ground can keep the damping a soft
    ground has."""
    from decel.design.sensitivity import _drop

    p = BASE.replace(k=20000.0)
    q = _drop(p, ("ground_scale", "ground_damping"), (0.5, 100.0))
    assert q.A == pytest.approx(p.A + 100.0) and q.K == pytest.approx(0.5 * p.K)
    s = sensitivity(p, {"H": (1.0, 3.0), "ground_damping": (0.0, 200.0)}, n=16)
    assert s.inputs == ("H", "ground_damping")
    assert np.all(np.isfinite(s.total))
    with pytest.raises(ValueError, match="unknown"):
        sensitivity(p, {"ground_stiffness": (0.1, 1.0)}, n=16)


# -- certificates on the dense envelope (issue 20, item 5) -------------------------------------
def _mud_problem(**kw):
    """Concrete and a soft, damped ground at 1 and 3 m: a design tuned on these corners can
    strike on the grounds between them (less damping, still soft)."""
    from decel.analysis.ground import Ground
    from decel.exercises import design as ch

    return Problem(base=ch.base(), variables=ch.BOUNDS, heights=(1.0, 3.0),
                   grounds=(None, Ground(name="mud", stiffness_scale=0.1, damping=300.0)),
                   **kw)


def test_envelope_spans_heights_and_grounds_between_the_corners():
    from decel.design import envelope

    prob = _mud_problem()
    env = envelope(prob, height_step=0.5, ground_steps=3)
    heights = sorted({h for h, _ in env})
    assert heights == [1.0, 1.5, 2.0, 2.5, 3.0]
    grounds = [g for h, g in env if h == 1.0]
    assert grounds[0] is None and grounds[-1] is prob.grounds[1] and len(grounds) == 5
    # geometric in stiffness scale, linear in damping, from the base (1, 0) to the mud
    mid = grounds[2]
    assert mid.stiffness_scale == pytest.approx(math.sqrt(0.1))
    assert mid.damping == pytest.approx(150.0)
    with pytest.raises(ValueError, match="height_step"):
        envelope(prob, height_step=0.0)


def test_the_optimum_is_certified_on_the_dense_envelope():
    from decel.design import certify, envelope

    prob = _mud_problem()
    d = optimize(prob, samples=256, seed=0)
    # the first optimum struck between the corners: the envelope's worst scenarios joined
    assert d.rounds == 2
    added = d.scenarios[prob.n_scenarios:]
    assert added and all(g is not None and g.name.startswith("base-mud") for _, g in added)
    c = d.certificate
    assert c.certified and c.strikes == 0 and c.failures == 0 and c.margin_mm > 0.0
    assert c.scenarios == len(envelope(prob)) == 21 * 5
    assert c.graze_time >= 2.0 * c.max_step
    # an independent look at the worst scenario with a step four times finer
    h, name = c.worst
    ground = next(g for hh, g in envelope(prob) if hh == h and (g.name if g else "base") == name)
    from decel.design.problem import dropped
    r = decel.simulate(dropped(d.params, h, ground), t_end=prob.t_end, max_step=5e-6)
    assert not any(e.kind == "wall" for e in r.events)
    assert -largest_penetration(r) * 1e3 == pytest.approx(c.margin_mm, abs=1e-3)
    # every Pareto point holds on the envelope too
    dense = evaluate(prob, np.array([[pt.values[n] for n in prob.names] for pt in d.pareto]),
                     scenarios=envelope(prob))
    assert dense.clear.all()
    # the first round's optimum: the corners accept it, the certificate does not
    from decel.design.optimize import _search

    first = _search(prob, 256, 0, True)[0]
    row = np.array([[first[n] for n in prob.names]])
    assert evaluate(prob, row).clear[0]
    c1 = certify(prob, first)
    assert not c1.certified and c1.failing_scenarios
    assert all(g is not None and g.name.startswith("base-mud") for _, g in c1.failing_scenarios)


def test_a_wall_margin_is_kept_on_the_envelope():
    from dataclasses import replace

    from decel.exercises import design as ch

    prob = replace(ch.problem(), wall_margin=2e-3)
    d = optimize(prob, samples=256, seed=0)
    assert d.certificate.certified and d.certificate.margin_mm >= 2.0
    free = optimize(ch.problem(), samples=256, seed=0)
    assert free.certificate.margin_mm < 2.0  # the margin costs peak g: it is a constraint
    assert d.peak_payload_g > free.peak_payload_g
    with pytest.raises(ValueError, match=r"wall_margin \[m\]"):
        replace(ch.problem(), wall_margin=1.0)


def test_variable_margins_bracket_the_strike_boundary():
    from decel.design import certify, envelope
    from decel.exercises import design as ch

    prob = ch.problem()
    d = optimize(prob, samples=256, seed=0)
    c = certify(prob, d.values, height_step=0.5, ground_steps=1, margins=True)
    env = envelope(prob, height_step=0.5, ground_steps=1)
    k = next(m for m in c.margins if m.name == "k")
    assert k.down is not None and k.down < d.values["k"]
    row = np.array([[d.values[n] for n in prob.names]])
    at = row.copy()
    at[0, prob.names.index("k")] = k.down
    assert not evaluate(prob, at, scenarios=env).clear[0]  # the boundary's striking side
    assert evaluate(prob, row, scenarios=env).clear[0]
    assert k.down_fraction == pytest.approx(1.0 - k.down / d.values["k"])


def test_a_box_whose_payload_starts_outside_is_not_a_design():
    prob = Problem(base=decel.presets["energy-balance"], variables={"k": (1.0, 5000.0)})
    with pytest.raises(NoFeasibleDesign) as err:
        optimize(prob, samples=64)
    msg = str(err.value)
    assert "g_limit" not in msg and "outside its rattle space" in msg
    assert err.value.best_values is None


def test_a_liner_thickness_is_a_design_variable():
    """With a crushable liner the payload may crush it but not through it: the optimum's
    liner holds the worst drop's crush (the closed form) and is certified."""
    from decel.contact.liner import strike
    from decel.exercises import design as ch

    base = ch.base().replace(wall_law="liner", payload_height=0.13, liner_stress=1e5,
                             k_wall=1e7)
    prob = Problem(base=base, variables={"liner_thickness": (0.004, 0.04)}, heights=(1.0, 2.0))
    d = optimize(prob, samples=32)
    assert d.certificate.certified and d.certificate.strikes == 0
    t = d.values["liner_thickness"]
    # the liner is thick enough for the 2 m drop's crush, which a free strike bounds
    v_max = math.sqrt(2.0 * G * 2.0) + 1.0  # the payload gains on the stopping container
    s = strike(base.m, v_max, stress=base.liner_stress, area=base.liner_area, thickness=1.0,
               densification=base.liner_densification, stiffness=base.k_wall)
    assert 0.0 < s.crush < base.liner_densification * 0.04
    thin = evaluate(prob, np.array([[0.004]]))
    assert not thin.feasible[0]  # a 4 mm liner is crushed through at 2 m
    assert t > 0.004
    with pytest.raises(ValueError, match="needs wall_law='liner'"):
        Problem(base=ch.base(), variables={"liner_thickness": (0.004, 0.04)})
