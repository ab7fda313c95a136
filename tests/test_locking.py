"""Tests of decel.analysis.locking: the phase measures on synthetic signals with known answers, on a
computed drop against a direct computation from finely sampled output, and the paper
variant's degenerate case (the payload at z_eq never moves relative to the container)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from _hyp import examples
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.signal import find_peaks

import decel
from decel.analysis import locking as lk
from decel.paper import contours
from decel.paper.presets import CONTOUR_PANELS, CONTOUR_T_END

P = 0.02  # period of the synthetic sines [s]


def _sines(d: float, n: int = 4001, periods: int = 3):
    t = np.linspace(0.0, periods * P, n)
    return t, np.sin(2 * np.pi * t / P), np.sin(2 * np.pi * (t - d) / P)


# ---------------------------------------------------------------- synthetic signals
def test_in_phase_is_plus_one_whatever_the_scale_and_offset():
    t, a, _ = _sines(0.0)
    assert lk.correlation(t, a, 3.0 * a + 7.0) == pytest.approx(1.0, abs=1e-12)


def test_opposition_is_minus_one():
    t, a, _ = _sines(0.0)
    assert lk.correlation(t, a, -0.5 * a + 2.0) == pytest.approx(-1.0, abs=1e-12)


@settings(max_examples=examples(30), deadline=None)
@given(frac=st.floats(0.0, 1.0))
def test_known_shift_gives_its_cosine(frac):
    # over whole periods, <sin x sin(x - phi)> / <sin^2> = cos(phi); trapezoid error ~ h^2
    t, a, b = _sines(frac * P)
    assert lk.correlation(t, a, b) == pytest.approx(math.cos(2 * np.pi * frac), abs=1e-6)


def test_correlation_is_symmetric_and_ignores_the_sampling():
    rng = np.random.default_rng(1)
    t = np.sort(np.concatenate(([0.0, 2 * P], rng.uniform(0.0, 2 * P, 20000))))
    a, b = np.sin(2 * np.pi * t / P), np.cos(2 * np.pi * t / P) + np.sin(2 * np.pi * t / P)
    exact = math.cos(math.pi / 4)  # b = sqrt(2) sin(x + pi/4)
    assert lk.correlation(t, a, b) == pytest.approx(exact, abs=1e-6)
    assert lk.correlation(t, b, a) == pytest.approx(lk.correlation(t, a, b), abs=1e-15)


def test_window_selects_and_interpolates_its_ends():
    t, a, b = _sines(0.25 * P, periods=4)
    # b = -cos: over one whole period uncorrelated, whatever the window's start
    for t0 in (0.0, 0.3 * P, 1.37 * P):
        assert lk.correlation(t, a, b, t0=t0, t1=t0 + P) == pytest.approx(0.0, abs=1e-6)
    # the ends are interpolated: the value is continuous as t1 crosses a sample
    ts = t[1500]
    left = lk.correlation(t, a, b, t1=ts - 1e-12)
    right = lk.correlation(t, a, b, t1=ts + 1e-12)
    assert left == pytest.approx(right, abs=1e-9)


def test_repeated_times_carry_no_weight():
    t, a, b = _sines(0.1 * P)
    j = 1000
    t2 = np.insert(t, j, t[j])  # an "event": the same time twice, with a jump in b only
    a2, b2 = np.insert(a, j, a[j]), np.insert(b, j, b[j])
    assert lk.correlation(t2, a2, b2) == pytest.approx(lk.correlation(t, a, b), abs=1e-15)


def test_ridge_of_a_parabola_is_exact_on_an_uneven_grid():
    t = np.array([0.0, 0.1, 0.25, 0.3, 0.6, 0.65, 1.0])
    for top in (0.27, 0.4, 0.62):
        assert lk.ridge_time(t, 5.0 - (t - top) ** 2) == pytest.approx(top, abs=1e-12)


def test_ridge_of_a_pulse_converges_with_the_sampling():
    top, w = 0.0123, 0.004  # pulse centre and width [s]
    errs = []
    for n in (101, 201, 401):
        t = np.linspace(0.0, 0.05, n)
        errs.append(abs(lk.ridge_time(t, np.exp(-((t - top) / w) ** 2)) - top))
    assert errs[-1] < 1e-6 and errs[2] < errs[0] / 4  # better than first order


def test_ridge_respects_the_window_and_keeps_edge_and_event_samples():
    t = np.linspace(0.0, 1.0, 11)
    a = np.sin(np.pi * t)  # maximum at 0.5
    assert lk.ridge_time(t, a, t1=0.35) == pytest.approx(0.3)  # rising at the window end
    assert lk.ridge_time(t, a, t0=0.65) == pytest.approx(0.7)
    t2 = np.insert(t, 5, 0.5)
    a2 = np.insert(a, 5, 1.0)  # the maximum at a repeated time: no parabola
    assert lk.ridge_time(t2, a2) == 0.5


def test_first_contact_finds_the_first_stretch_below_L0():
    t = np.linspace(0.05, 1.0, 96)
    Z = 1.0 + 0.5 * np.sin(2 * np.pi * 2 * t)  # below 1 on (0.25, 0.5) and (0.75, 1.0)
    t0, t1 = lk.first_contact(t, Z, L0=1.0)
    # the crossings at 0.25 and 0.5 s, to the error of a chord of the sine (< 1e-5 s)
    assert t0 == pytest.approx(0.25, abs=1e-5) and t1 == pytest.approx(0.5, abs=1e-5)
    # a series starting in contact and never leaving it: the whole span
    assert lk.first_contact(t, 0.5 + 0 * t, L0=1.0) == (0.05, 1.0)


def test_first_oscillation_runs_from_the_first_trough_to_the_next_crest():
    t = np.linspace(0.0, 2.0, 4001)
    z = -1e-2 * np.sin(2 * np.pi * t)  # trough at 0.25, crest at 0.75
    twitch = 1e-9 * np.exp(-((t - 0.002) / 0.001) ** 2)  # a nanometre bump at impact
    assert lk.first_oscillation(t, z + twitch) == pytest.approx(0.75, abs=1e-9)
    stuck = np.where((t > 0.4) & (t < 0.5), z[800], z)  # a plateau (sticking) on the way up
    assert lk.first_oscillation(t, stuck) == pytest.approx(0.75, abs=1e-9)
    assert lk.first_oscillation(t[t < 0.6], z[t < 0.6]) is None  # ends before the crest
    noise = 1e-16 * np.random.default_rng(0).standard_normal(t.size)  # round-off only
    assert lk.first_oscillation(t, -0.05 + noise) is None


# ---------------------------------------------------------------- validation
@pytest.mark.parametrize("call, match", [
    (lambda: lk.correlation([0, 1, 2], [1, 1, 1], [0, 1, 0]), "a: constant"),
    (lambda: lk.correlation([0, 1, 2], [0, 1, 0], [0, 1]), "b: 2 samples for 3 times"),
    (lambda: lk.correlation([0, 1], [0, 1], [1, 0]), "at least 3 samples"),
    (lambda: lk.correlation([0, 2, 1], [0, 1, 0], [1, 0, 1]), "non-decreasing"),
    (lambda: lk.correlation([0, 1, 2], [0, np.nan, 0], [1, 0, 1]), "must be finite"),
    (lambda: lk.correlation([0, 1, 2, 3], [0, 1, 0, 1], [1, 0, 1, 0], t0=2.5), "fewer than 3"),
    (lambda: lk.ridge_time([0, 1, 2], [0, 1, 0], t0=1.0, t1=1.0), r"t1 \[s\] = 1.0: must be >"),
    (lambda: lk.ridge_time([0, 1, 2], [0, 1, 0], t1=math.inf), r"t1 \[s\] = inf"),
    (lambda: lk.first_contact([0, 1, 2], [2, 3, 4], L0=1.0), "never <= L0"),
    (lambda: lk.first_contact([0, 1, 2], [0, 3, 4], L0=-1.0), r"L0 \[m\] = -1.0: must be > 0"),
    (lambda: contours.panel_sweep("concrete-2m", variant="paper"), "name = 'concrete-2m': unknown"),
    (lambda: contours.panel_sweep(CONTOUR_PANELS[0], variant="x"), "variant = 'x': unknown"),
    (lambda: contours.panel_locking(CONTOUR_PANELS[0], variant="paper", payload_start="z0"),
     "payload_start = 'z0': unknown"),
])
def test_bad_input_is_named(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_drop_without_payload_and_sweep_without_series_are_refused():
    r = decel.simulate(decel.presets["pingpong-4kg-H1"], t_end=0.01)
    with pytest.raises(ValueError, match="no payload"):
        lk.drop_locking(r)
    s = decel.sweep(decel.presets[CONTOUR_PANELS[0]], over={"k": [1000.0]}, t_end=0.01,
                    workers=1)
    with pytest.raises(ValueError, match="without t_eval"):
        lk.sweep_locking(s)


# ---------------------------------------------------------------- computed drops
K_TEST = 2000.0  # spring stiffness of the drop checked directly [N/m]
FINE = 2e-5  # largest step of the finely sampled reference drop [s]


@pytest.fixture(scope="module")
def pair():
    p = decel.presets[CONTOUR_PANELS[0]].replace(k=K_TEST)
    s = decel.sweep(p, over={"k": [K_TEST]}, t_end=CONTOUR_T_END, t_eval=contours.panel_times(),
                    workers=1)
    fine = decel.simulate(p, t_end=CONTOUR_T_END, max_step=FINE)
    return {k: v[0] for k, v in lk.sweep_locking(s).items()}, fine


def test_sweep_measures_match_a_direct_computation_on_fine_output(pair):
    m, r = pair
    lift = next(e.t for e in r.events if e.kind == "lift")
    # the first oscillation, found independently: the first trough of z, then the next crest
    trough = find_peaks(-r.z, prominence=1e-4)[0][0]
    crest = trough + find_peaks(r.z[trough:], prominence=1e-4)[0][0]
    T = r.t[crest]
    assert m["complete"] and m["window_end"] == pytest.approx(T, abs=FINE)
    first = r.t <= lift
    t_c = r.t[first][np.argmax(r.Zddot[first])]
    inside = r.t <= T
    t_p = r.t[inside][np.argmax(r.payload_acceleration[inside])]
    assert m["ridge_container"] == pytest.approx(t_c, abs=2 * FINE)
    assert m["ridge_payload"] == pytest.approx(t_p, abs=2 * FINE)
    # correlations: plain Pearson on a uniform resampling of the fine output
    tu = np.linspace(0.0, T, 20001)
    keep = np.concatenate((np.diff(r.t) > 0.0, [True]))  # drop the first of repeated times

    def at(x):
        return np.interp(tu, r.t[keep], x[keep])

    acc = np.corrcoef(at(r.Zddot), at(r.payload_acceleration))[0, 1]
    pos = np.corrcoef(at(r.Z), at(r.Z + r.z))[0, 1]
    assert m["acceleration_correlation"] == pytest.approx(acc, abs=2e-3)
    assert m["position_correlation"] == pytest.approx(pos, abs=2e-3)
    # and the measure of the fine DropResult itself agrees with both
    d = lk.drop_locking(r)
    assert d.ridge_offset == pytest.approx(m["ridge_offset"], abs=2 * FINE)
    assert d.acceleration_correlation == pytest.approx(acc, abs=2e-4)
    # ... and exactly what it says it is: the Pearson coefficient with trapezoidal weights on
    # the samples up to the window's end (the end interpolated), written out here
    w_end = d.window_end
    j = np.searchsorted(r.t, w_end, side="right")
    tt = np.append(r.t[:j], w_end)

    def clip(x):
        return np.append(x[:j], np.interp(w_end, r.t[keep], x[keep]))

    wts = np.zeros_like(tt)
    dt = np.diff(tt)
    wts[:-1] += dt / 2.0
    wts[1:] += dt / 2.0
    a, b = clip(r.Zddot), clip(r.payload_acceleration)
    a, b = a - np.sum(wts * a) / wts.sum(), b - np.sum(wts * b) / wts.sum()
    trapz = np.sum(wts * a * b) / np.sqrt(np.sum(wts * a * a) * np.sum(wts * b * b))
    assert d.acceleration_correlation == pytest.approx(trapz, abs=1e-9)


def test_paper_variant_at_equilibrium_is_locked_trivially():
    # (M + m) z'' = -m g + f(z) with z(0) = z_eq, z'(0) = 0: z'' = 0 forever (to the
    # round-off of f(z_eq) - m g), so the payload's absolute acceleration IS the container's:
    # offset 0, correlation 1
    p = decel.presets[CONTOUR_PANELS[2]].replace(k=500.0)
    r = decel.simulate(p, t_end=CONTOUR_T_END, variant="paper")
    assert np.max(np.abs(r.zddot)) < 1e-12 * p.g and np.ptp(r.z) < 1e-12
    d = lk.drop_locking(r)
    assert not d.complete and d.ridge_offset == 0.0
    assert d.acceleration_correlation == pytest.approx(1.0, abs=1e-12)
    # the window is the first contact, ending at the lift-off event
    lift = next(e.t for e in r.events if e.kind == "lift")
    assert d.window_end == pytest.approx(lift, abs=1e-9)  # to the event's location


def test_stiffer_springs_bring_the_ridges_closer():
    # the payload answers the impact within about a quarter of its own period, which
    # shrinks as k grows: the offset must fall with k (consistent variant) as long as the
    # payload stays clear of the wall; a strike answers sooner than the springs do
    p = decel.presets[CONTOUR_PANELS[0]]
    ks = [300.0, 4800.0, 2e4, 5e4]
    s = decel.sweep(p, over={"k": ks}, t_end=CONTOUR_T_END, t_eval=contours.panel_times(),
                    workers=1)
    off = lk.sweep_locking(s)["ridge_offset"]
    assert s.wall_strikes[0] > 0 and np.all(s.wall_strikes[1:] == 0)
    assert np.all(off > 0.0) and np.all(np.diff(off[1:]) < 0.0)
    assert off[0] < off[1:].min()  # the soft suspension's strike comes first


# ---------------------------------------------------------------- the chapter's claims
def test_claims_are_well_formed_and_the_degenerate_one_is_exact():
    from decel.paper.claims import phase_locking as cs

    cl = cs.claims()
    assert len(cl) == 24 and len({c.id for c in cl}) == 24
    assert {c.chapter for c in cl} == {"phase_locking"}
    ridge = next(c for c in cl if c.id == "lock-ridge-6000-H1d-paper")
    # the paper variant at z_eq: the payload's acceleration IS the container's, so both
    # ridges are the same sample for every k: exactly 0 ms, an agreement by construction
    r = ridge.evaluate()
    assert r.computed == 0.0 and r.status == "degenerate" and "never moves" in r.vacuity
    # the same claim in the consistent variant is judged, not excused
    cons = next(c for c in cl if c.id == "lock-ridge-6000-H1d-cons").evaluate()
    assert cons.vacuity == "" and cons.status == "contradicted"
    anti = next(c for c in cl if c.id == "lock-anti-6000-H1d-paper").evaluate()
    assert anti.computed == pytest.approx(1.0, abs=1e-9) and anti.status == "contradicted"


def test_opposition_means_a_shift_nearer_pi_than_pi_over_two():
    from decel.paper.claims import phase_locking as cs

    anti = next(c for c in cs.claims() if c.id.startswith("lock-anti-"))
    # two sines shifted by d have the correlation cos(2 pi d / P) (exercise 1)
    for d, opposed in ((0.5, True), (0.40, True), (0.376, True), (0.374, False),
                       (0.26, False), (0.0, False)):
        assert anti.agrees(math.cos(2.0 * math.pi * d)) == opposed, d
