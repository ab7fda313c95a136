"""The contact-law seam of the parameter record: a ground law id with its block, a tabulated
force curve, and the impact speed of the current wall strike carried by the mode.

Checks: a two-point table is the linear law it tabulates (the same drop, event for event); a
dense table of the paper's shell force gives the paper's drop; the table's energy is the exact
integral of its force (the budget closes on random valid tables); bad tables are refused with
a message naming the field and its unit; every wall segment's ``Mode.strike`` is the speed of
the strike that opened it.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from _hyp import examples
from hypothesis import given, settings
from hypothesis import strategies as st

import decel
from decel.model.energy import shell_energy
from decel.model.equations import contact_elastic

K_LIN = 3.0e4  # linear contact stiffness [N/m]
BASE = decel.presets["energy-balance"]


def _linear_pair():
    shell = BASE.replace(a=0.0, b=0.0, K=K_LIN)
    table = BASE.replace(ground_law="table", ground_table=((0.0, 0.0), (0.05, K_LIN * 0.05)))
    return shell, table


def test_a_two_point_table_is_the_linear_law():
    shell, table = _linear_pair()
    for e in (0.0, 1e-4, 0.01, 0.07):  # 0.07 m: beyond the last point, its slope goes on
        assert contact_elastic(e, table, 1) == pytest.approx(contact_elastic(e, shell, 1),
                                                             rel=1e-14, abs=1e-12)
        assert shell_energy(table.L0 - e, table) == pytest.approx(
            0.5 * K_LIN * e * e, rel=1e-13, abs=1e-15)
    for variant in ("consistent", "paper"):
        a = decel.simulate(shell, t_end=0.3, variant=variant)
        b = decel.simulate(table, t_end=0.3, variant=variant)
        assert [e.kind for e in a.events] == [e.kind for e in b.events]
        np.testing.assert_allclose([e.t for e in a.events], [e.t for e in b.events],
                                   rtol=1e-9)
        assert b.peak_payload_acceleration == pytest.approx(a.peak_payload_acceleration,
                                                            rel=1e-9)


def test_a_dense_table_of_the_shell_law_gives_the_shell_drop():
    """64 points of the paper's force (denser near e = 0, where sqrt(e) bends): the drop's
    peaks agree within 0.1 % (2e-5 measured), and its budget closes as tightly as the smooth
    law's (7e-8 of the energy measured): each node of the table is an event, so no step
    straddles a kink of the force (when the nodes were crossed inside steps, 4e-6)."""
    e_max = 0.03
    e = e_max * np.linspace(0.0, 1.0, 64) ** 2
    F = [contact_elastic(x, BASE, 1) for x in e]
    table = BASE.replace(ground_law="table", ground_table=tuple(zip(e.tolist(), F)))
    a = decel.simulate(BASE, t_end=0.3)
    b = decel.simulate(table, t_end=0.3)
    assert b.peak_container_acceleration == pytest.approx(a.peak_container_acceleration,
                                                          rel=1e-3)
    assert b.peak_payload_acceleration == pytest.approx(a.peak_payload_acceleration, rel=1e-3)
    assert sum(ev.kind == "phase" for ev in b.events) >= 20  # the nodes, crossed and back
    scale = b.energy["total"][0]
    assert np.max(np.abs(b.energy["residual"])) <= 1e-6 * scale


@settings(max_examples=examples(12), deadline=None)
@given(st.lists(st.floats(0.2, 5.0), min_size=1, max_size=8),
       st.floats(2e3, 5e4), st.floats(1.0, 8.0))
def test_the_budget_closes_on_random_tables(slopes, stiffness, height):
    """A random increasing force curve (positive slopes): the table's energy is the exact
    integral of its force, so the budget closes; the container stays above the ground."""
    de = 0.004
    e = [0.0]
    F = [0.0]
    for s in slopes:
        e.append(e[-1] + de)
        F.append(F[-1] + s * stiffness * de)
    p = BASE.replace(ground_law="table", ground_table=tuple(zip(e, F)),
                     V0=decel.impact_speed(height), k=3000.0)
    try:
        r = decel.simulate(p, t_end=0.15)
    except decel.SolverError as exc:  # a soft curve may bottom out or crush: named reasons
        assert "deflection" in str(exc)
        return
    scale = 0.5 * (p.M + p.m) * p.V0**2
    assert np.max(np.abs(r.energy["residual"])) <= 1e-5 * scale
    assert r.ground_force.min() >= -1e-6 * (p.M + p.m) * p.g
    assert r.Z.min() > 0.0


@pytest.mark.parametrize("table, match", [
    (((0.0, 0.0),), "2 to 64"),
    (((0.001, 0.0), (0.01, 5.0)), "first point"),
    (((0.0, 0.0), (0.01, 5.0), (0.01, 6.0)), "increase strictly"),
    (((0.0, 0.0), (0.01, -5.0)), "F \\[N\\]"),
    (((0.0, 0.0), (0.01, math.nan)), "F \\[N\\]"),
    (((0.0, 0.0), (0.01, 0.0)), "ends flat"),
    ((("a", 1.0), (0.01, 5.0)), "pairs"),
])
def test_bad_tables_are_refused_by_name(table, match):
    with pytest.raises(ValueError, match=match):
        BASE.replace(ground_law="table", ground_table=table)


def test_unknown_laws_are_refused_by_name():
    with pytest.raises(ValueError, match="ground_law"):
        BASE.replace(ground_law="hertz")
    with pytest.raises(ValueError, match="wall_law"):
        BASE.replace(wall_law="rigid")


def test_each_wall_segment_carries_its_strike_speed():
    """The seam of restitution-based wall laws: the mode of a wall segment holds the speed of
    the strike that opened it (the event's speed), 0 outside wall contact."""
    r = decel.simulate(decel.presets["concrete-2m"], t_end=0.3)
    strikes = [e for e in r.events if e.kind == "wall"]
    assert strikes
    for seg in r.segments:
        if seg.mode.wall == 0:
            assert seg.mode.strike == 0.0
    for ev in strikes:
        after = [s for s in r.segments if s.t0 == ev.t and s.mode.wall != 0]
        assert after and all(s.mode.strike == ev.speed for s in after)
        assert ev.speed > 0.0


@pytest.mark.parametrize("restitution", [0.2, 0.35, 0.5, 0.65, 0.8, 0.9])
@pytest.mark.parametrize("speed", [0.5, 2.0, 8.0])
def test_a_free_strike_returns_the_requested_restitution(restitution, speed):
    """The "restitution" wall law as the engine evaluates it (decel.model.wall_force, the
    face of the compiled wall_at), integrated apart (scipy, the payload against the top
    wall of a held container): the rebound speed over the impact speed is the requested
    coefficient within 2 %, at every speed (the damping is set per strike)."""
    from scipy.integrate import solve_ivp

    from decel.model.equations import Mode, wall_force

    p = BASE.replace(wall_law="restitution", wall_restitution=restitution, k_wall=2.0e5)
    mode = Mode(False, 1, 1, 1, True, 1, speed)  # in flight, against the top wall
    c = p.clearance

    def rhs(t, s):
        force = wall_force([1.0, 0.0, c + s[0], s[1]], p, mode)[0]
        return [s[1], force / p.m]

    def out(t, s):
        return s[0]

    out.terminal, out.direction = True, -1.0
    sol = solve_ivp(rhs, (0.0, 1.0), [0.0, speed], events=out, rtol=1e-10, atol=1e-14,
                    max_step=1e-5)
    assert sol.t_events[0].size == 1
    e = -sol.y_events[0][0][1] / speed
    assert e == pytest.approx(restitution, rel=0.02)


def test_the_restitution_law_against_its_published_limit():
    """Near e = 1 the damping factor is Lankarani and Nikravesh's 3 (1 - e^2) / 4 (the first
    order of the energy loss, the same for a linear spring); at low e it is far larger."""
    from decel.contact.wall import damping_factor, lankarani_nikravesh

    assert damping_factor(0.99) == pytest.approx(lankarani_nikravesh(0.99), rel=0.02)
    assert damping_factor(0.2) > 5.0 * lankarani_nikravesh(0.2)
    assert damping_factor(1.0) == 0.0
    with pytest.raises(ValueError, match="wall_restitution"):
        BASE.replace(wall_law="restitution", wall_restitution=0.01)


def test_a_drop_on_the_restitution_wall_closes_its_budget():
    p = BASE.replace(wall_law="restitution", wall_restitution=0.3)
    r = decel.simulate(p, t_end=0.3)
    assert any(ev.kind == "wall" for ev in r.events)
    assert np.max(np.abs(r.energy["residual"])) <= 1e-6 * r.energy["total"][0]
    assert r.energy["wall_damping"][-1] > 0.0


def test_a_sweep_over_the_restitution_reproduces_single_drops():
    p = BASE.replace(wall_law="restitution")
    es = [0.2, 0.5, 0.8]
    s = decel.sweep(p, over={"wall_restitution": es}, t_end=0.3, workers=1)
    for i, e in enumerate(es):
        r = decel.simulate(p.replace(wall_restitution=e), t_end=0.3)
        assert s.peak_payload_acceleration[i] == pytest.approx(r.peak_payload_acceleration,
                                                               rel=1e-9)


def test_damping_factor_is_the_strikes_first_integral():
    """decel's damping factor against the oracle's own root of the first integral and a
    direct integration of the scaled strike."""
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent))
    from oracle import restitution_chi

    from decel.contact.wall import damping_factor, free_strike_restitution

    for e in (0.05, 0.1, 0.2, 0.35, 0.5, 0.7, 0.9, 0.99):
        chi = damping_factor(e)
        assert chi == pytest.approx(restitution_chi(e), rel=1e-9)
        assert free_strike_restitution(chi) == pytest.approx(e, abs=1e-8)
        assert chi * e < 1.0  # the force stays compressive on the rebound


def test_strike_peaks_follow_the_free_strike_estimate():
    """In a whole drop the payload's strike peak is v_in sqrt(k / m) f(e): sqrt(k) per
    stiffness, rising as the restitution falls; and the book's Hunt-Crossley wall is the
    restitution law at its own restitution for that strike's speed."""
    from decel.analysis.strikes import book_wall_point, strike_map
    from decel.contact.wall import free_strike_peak

    p = decel.presets["concrete-2m"]
    sm = strike_map(p, restitutions=[0.2, 0.5, 0.8], stiffnesses=[1e5, 1e6, 1e7])
    assert np.all(sm.strike_speed > 0.0)
    np.testing.assert_allclose(sm.peak_g, sm.estimate_g, rtol=0.03)
    assert np.all(np.diff(sm.peak_g, axis=1) < 0.0)  # lossier: harder
    ratio = sm.peak_g[2] / sm.peak_g[0]
    np.testing.assert_allclose(ratio, 10.0, rtol=0.03)  # sqrt(100)
    assert free_strike_peak(0.2) > free_strike_peak(0.5) > 1.0 > free_strike_peak(0.8)
    e_book, g_book = book_wall_point(p)
    same = strike_map(p, restitutions=[e_book], stiffnesses=[1e6])
    assert same.peak_g[0, 0] == pytest.approx(g_book, rel=2e-3)


# -- the laws as data (issue 20, item 3) --------------------------------------------------------
@pytest.mark.parametrize("entry", __import__("decel.model.laws", fromlist=["CONTACT_LAWS"])
                         .CONTACT_LAWS, ids=lambda x: f"{x.role}-{x.name}")
def test_every_registered_law_runs_a_drop_and_closes_its_budget(entry):
    """Each entry of the registry names real fields and budget terms, and a drop on it
    closes its energy budget, with its losses in the channel the entry names."""
    from decel.contact.elastic import elastic_ground_table
    from decel.model.energy import DISSIPATION_KEYS, ENERGY_PARTS
    from decel.model.params import DropParams

    fields = set(DropParams.__dataclass_fields__)
    assert set(entry.reads) <= fields and entry.stored in ENERGY_PARTS
    assert entry.dissipated == "" or entry.dissipated in DISSIPATION_KEYS
    p = decel.presets["energy-balance"]
    if entry.role == "ground":
        change = {"ground_law": entry.name}
        if entry.name == "table":
            change["ground_table"] = elastic_ground_table(E=3e9, h=4.78e-3, R=0.12, nu=0.35,
                                                          e_max=0.02)
    else:
        change = {"wall_law": entry.name}
    r = decel.simulate(p.replace(**change), t_end=0.1, rtol=1e-9)
    E = r.energy
    residual = E["total"] + E["dissipated"] - E["total"][0]
    assert np.max(np.abs(residual)) < 1e-6 * E["total"][0]
    if entry.dissipated:
        assert r.energy[entry.dissipated][-1] > 0.0  # the strike lost energy there
    with pytest.raises(ValueError, match=f"{entry.role}_law"):
        p.replace(**{f"{entry.role}_law": entry.name + "-typo"})


# -- the crushable liner (issue 20, items 1 and 3) -----------------------------------------
def _liner_drop(**kw):
    """A heavy container stopped dead by a stiff, critically damped ground, its payload on
    almost no springs: the payload strikes the floor's liner as a free mass would (the
    container, 2000 times heavier, takes no part)."""
    M, m = 1000.0, 0.5
    K = 1e10
    base = dict(M=M, m=m, k=1.0, a=0.0, b=0.0, c=0.0, K=K, A=2.0 * math.sqrt(K * (M + m)),
                Delta=0.0, delta=0.0, alpha=0.0, payload_start="unloaded",
                wall_law="liner", k_wall=1e7, liner_thickness=0.02, liner_stress=2e5,
                liner_area=0.0169, liner_densification=0.8)
    base.update(kw)
    return decel.presets["energy-balance"].replace(**base)


def test_a_strike_on_the_liner_crushes_it_as_the_closed_form_says():
    from decel.constants import G
    from decel.contact.liner import strike

    p = _liner_drop()
    r = decel.simulate(p, t_end=0.03, rtol=1e-10)
    kinds = [e.kind for e in r.events]
    assert kinds.count("liner-yield") == 1 and "liner-stop" in kinds
    hit = next(e for e in r.events if e.kind == "wall")
    F = p.liner_stress * p.liner_area
    s = strike(p.m, hit.speed, stress=p.liner_stress, area=p.liner_area,
               thickness=p.liner_thickness, densification=p.liner_densification,
               stiffness=p.k_wall, g=p.g)
    E = r.energy
    crush = E["wall_damping"][-1] / F  # all of the crush work is lost at the plateau
    assert crush == pytest.approx(s.crush, rel=0.01)
    assert r.peak_payload_acceleration == pytest.approx(F / p.m - G, rel=0.01)
    residual = E["total"] + E["dissipated"] - E["total"][0]
    assert np.max(np.abs(residual)) < 1e-7 * E["total"][0]
    # single use: a second drop on the same liner would meet it crushed (the state keeps it)
    assert crush > 0.0 and not s.densified


def test_a_thin_liner_densifies_and_then_acts_as_the_wall():
    from decel.contact.liner import strike

    p = _liner_drop(liner_thickness=0.004)
    r = decel.simulate(p, t_end=0.03, rtol=1e-10)
    kinds = [e.kind for e in r.events]
    assert "liner-full" in kinds and kinds.count("liner-yield") == 1
    F = p.liner_stress * p.liner_area
    E = r.energy
    dense = p.liner_densification * p.liner_thickness
    assert E["wall_damping"][-1] / F == pytest.approx(dense, rel=1e-6)
    hit = next(e for e in r.events if e.kind == "wall")
    s = strike(p.m, hit.speed, stress=p.liner_stress, area=p.liner_area,
               thickness=p.liner_thickness, densification=p.liner_densification,
               stiffness=p.k_wall, g=0.0)
    assert s.densified
    assert np.max(r.wall_force) == pytest.approx(s.peak_force, rel=0.02)
    residual = E["total"] + E["dissipated"] - E["total"][0]
    assert np.max(np.abs(residual)) < 1e-7 * E["total"][0]


def test_the_liner_is_validated():
    with pytest.raises(ValueError, match=r"liner_thickness \[m\] = 0.2: fills the rattle"):
        decel.presets["energy-balance"].replace(wall_law="liner", liner_thickness=0.2)
    with pytest.raises(ValueError, match=r"liner_stress \[Pa\]"):
        decel.presets["energy-balance"].replace(liner_stress=0.0)
    with pytest.raises(ValueError, match="liner_densification"):
        decel.presets["energy-balance"].replace(liner_densification=1.0)
