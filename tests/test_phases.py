"""Phases I-IV, bounces, oscillation counts and wall contact from computed motion."""

import numpy as np
import pytest
from _hyp import examples
from hypothesis import given, settings
from hypothesis import strategies as st

import decel
from decel.analysis.phases import bounces, crossings, impact_phases, payload_oscillations, wall_hit


@given(f=st.floats(0.5, 20.0), phase=st.floats(0.0, 6.0))
@settings(max_examples=examples(40), deadline=None)
def test_crossings_of_a_sine_are_its_zeros(f, phase):
    t = np.linspace(0.0, 1.0, 20001)
    x = np.sin(2 * np.pi * f * t + phase)
    up = crossings(t, x, +1)
    down = crossings(t, x, -1)
    # exact zeros of the sine: 2 pi f t + phase = k pi
    for times, parity in ((up, 0), (down, 1)):
        k = (2 * np.pi * f * times + phase) / np.pi
        assert np.allclose(k, np.round(k), atol=1e-6)
        assert np.all(np.round(k).astype(int) % 2 == parity)
    assert abs(up.size - f) <= 1 and abs(down.size - f) <= 1


def test_zero_samples_carry_no_sign():
    t = np.arange(6.0)
    x = np.array([1.0, 0.0, 0.0, -1.0, 0.0, 2.0])
    assert crossings(t, x, -1).tolist() == [1.5]  # between the last + (t=0) and first - (t=3)
    assert crossings(t, x, +1).tolist() == pytest.approx([3.0 + 2.0 / 3.0])  # (3,-1)..(5,2)


@pytest.fixture(scope="module")
def concrete():
    """The fitted concrete drop with a 5 cm payload: its strike on the wall comes after
    phase III (with the 13 cm box it comes in phase I, see the next test)."""
    return decel.simulate(decel.presets["concrete-2m"].replace(payload_height=0.05), t_end=0.6)


def test_a_strike_in_phase_one_ends_the_papers_sequence():
    r = decel.simulate(decel.presets["concrete-2m"], t_end=0.6)
    strike = next(e for e in r.events if e.kind == "wall")
    z_turn = next(e for e in r.events if e.kind == "Z-turn")
    assert strike.t < z_turn.t  # the box hits the floor while the container still goes down
    # the payload's lowest point came in the strike, before the end of phase I: the next one
    # (the end of a phase II, if any) is reached only after lift-off, in a later strike
    ph = impact_phases(r)
    assert ph[0].label == "I"
    z_turns = [e.t for e in r.events if e.kind == "z-turn"]
    assert any(strike.t < t < ph[0].t1 for t in z_turns)
    if len(ph) > 1:
        lift = next(e.t for e in r.events if e.kind == "lift")
        assert ph[1].label == "II" and ph[1].t1 > lift
        assert any(lift < e.t < ph[1].t1 for e in r.events if e.kind == "wall")


def test_phases_follow_the_papers_order_and_the_motion(concrete):
    r = concrete
    ph = impact_phases(r)
    assert [p.label for p in ph[:4]] == ["I", "II", "III", "IV"]
    # contiguous and increasing
    for a, b in zip(ph, ph[1:]):
        assert a.t1 == b.t0 or b.label == "I"
        assert a.t0 < a.t1
    p1, p2, p3, p4 = ph[:4]

    def at(arr, time):
        return np.interp(time, r.t, arr)

    # I ends at the container's lowest point: Zdot ~ 0 there and Z is minimal around it
    assert abs(at(r.Zdot, p1.t1)) < 1e-6 * r.params.V0
    win = (r.t >= p1.t0) & (r.t <= p2.t1)
    assert at(r.Z, p1.t1) <= r.Z[win].min() + 1e-9
    # II ends at the payload's lowest relative point, III at its highest
    assert at(r.z, p2.t1) <= r.z[(r.t >= p1.t1) & (r.t <= p3.t1)].min() + 1e-9
    # (a highest point of the swing that follows: the payload rises again later, in flight)
    assert at(r.z, p3.t1) >= r.z[(r.t >= p2.t1) & (r.t <= p3.t1)].max() - 1e-9
    assert abs(at(r.zdot, p3.t1)) < 1e-6 * r.params.V0
    # IV ends at the container's apex (it lifted off before)
    assert at(r.Zdot, p4.t1) == pytest.approx(0.0, abs=1e-6 * r.params.V0)
    assert any(e.kind == "lift" and e.t < p4.t1 for e in r.events)


def test_counts(concrete):
    assert bounces(concrete) == sum(1 for e in concrete.events if e.kind == "lift") >= 1
    n = payload_oscillations(concrete)
    assert n == pytest.approx((crossings(concrete.t, concrete.zdot, 1).size
                               + crossings(concrete.t, concrete.zdot, -1).size) / 2)
    assert n >= 1.5


def test_wall_hit(concrete):
    zmax = np.max(np.abs(concrete.z))
    assert wall_hit(concrete, clearance=1.01 * zmax) is None
    t_hit = wall_hit(concrete, clearance=0.5 * zmax)
    assert t_hit is not None
    assert abs(np.interp(t_hit, concrete.t, np.abs(concrete.z)) - 0.5 * zmax) < 1e-3 * zmax
    with pytest.raises(ValueError, match=r"clearance \[m\] = -1.0: must be > 0"):
        wall_hit(concrete, clearance=-1.0)


def test_phases_stay_inside_their_cycle():
    r = decel.simulate(decel.presets["concrete-2m"], t_end=2.0)
    touches = [0.0] + [e.t for e in r.events if e.kind == "touch"]
    ph = impact_phases(r)
    assert max(p.cycle for p in ph) >= 1
    for p in ph:
        assert p.t0 < p.t1
        start = touches[p.cycle]
        end = touches[p.cycle + 1] if p.cycle + 1 < len(touches) else np.inf
        assert start <= p.t0 and p.t1 <= end, p


def test_payload_oscillations_ignore_rounding_at_a_stop():
    """A z-turn leaves z' ~ +-1e-15 m/s at its sample; that is a stop, not a reversal."""
    from types import SimpleNamespace

    t = np.arange(8.0)
    up_stop_up = SimpleNamespace(t=t, zdot=np.array([1.0, 0.5, -2e-15, 0.0, 0.0, 0.3, 0.6, 0.2]))
    assert payload_oscillations(up_stop_up) == 0.0
    reverse = SimpleNamespace(t=t, zdot=np.array([1.0, 0.5, 3e-15, 0.0, -0.2, -0.4, 0.1, 0.3]))
    assert payload_oscillations(reverse) == 1.0


def test_phases_do_not_depend_on_the_sampling():
    # a stick leaves z' ~ 1e-15 m/s at its event sample: a stop, not a reversal, however
    # finely the run is sampled
    p = decel.presets["concrete-2m"]
    runs = [decel.simulate(p, t_end=0.4, max_step=s) for s in (np.inf, 2e-4, 5e-5)]
    labels = [[(ph.label, round(ph.t1, 6)) for ph in impact_phases(r)] for r in runs]
    assert labels[0] == labels[1] == labels[2]


@given(a=st.floats(-5.0, 5.0), b=st.floats(-5.0, 5.0))
@settings(max_examples=examples(60), deadline=None)
def test_ground_pull_of_a_line_is_its_negative_triangle(a, b):
    from decel.analysis.phases import ground_pull

    pull = ground_pull(np.array([0.0, 2.0]), np.array([a, b]))
    # closed form for the line from (0, a) to (2, b): its negative part
    if a < 0 and b < 0:
        dur, imp = 2.0, a + b
    elif a >= 0 and b >= 0:
        dur, imp = 0.0, 0.0
    else:
        neg, pos = (a, b) if a < 0 else (b, a)
        dur = 2.0 * -neg / (pos - neg)
        imp = 0.5 * neg * dur
    assert pull.duration == pytest.approx(dur, abs=1e-12)
    assert pull.impulse == pytest.approx(imp, abs=1e-12)
    assert pull.largest == pytest.approx(max(0.0, -min(a, b)), abs=1e-15)


def test_only_the_printed_ground_pulls():
    from decel.analysis.phases import ground_pull

    p = decel.presets["contour-eps6000-H1-damped"]
    paper = decel.simulate(p, t_end=0.3, variant="paper", max_step=1e-4)
    cons = decel.simulate(p, t_end=0.3, max_step=1e-4)
    pulled = ground_pull(paper.t, paper.ground_force)
    assert pulled.duration > 1e-3 and pulled.impulse < 0.0 and pulled.largest > 10.0
    held = ground_pull(cons.t, cons.ground_force)
    # at most rounding at the release (the force is zero there to ~1e-9 of its peak)
    assert held.largest <= 1e-9 * np.max(cons.ground_force) and held.duration < 1e-9
    assert any(e.kind == "lift" for e in cons.events)  # it leaves the ground instead
