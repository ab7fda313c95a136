"""The synchronism integral's period rule (turning points of the payload's velocity)."""

import numpy as np
import pytest
from _hyp import examples
from hypothesis import given, settings
from hypothesis import strategies as st

from decel.model.synchrony import synchronism


@given(f=st.floats(0.5, 5.0), amp=st.floats(0.1, 10.0))
@settings(max_examples=examples(30), deadline=None)
def test_sine_period_and_integral(f, amp):
    # zd = -amp sin(2 pi f t) starts at rest: turning points at 1/(2f) and 1/f
    t = np.linspace(0.0, 3.0 / f, 6001)
    zd = -amp * np.sin(2 * np.pi * f * t)
    S = np.cumsum(np.r_[0.0, np.diff(t)]) * 0.0 + np.sin(t)  # any smooth S
    T, val = synchronism(t, zd, S)
    assert T == pytest.approx(1.0 / f, abs=1e-9 / f + 1e-6)
    assert val == pytest.approx(np.sin(T), abs=1e-6)


def test_sticking_turn_counts_once_and_release_does_not():
    t = np.arange(11.0)
    zd = np.array([0, -1, -2, -1, 0, 0, 0, 1, 2, 1, 0], dtype=float)
    S = t * 10.0
    T, val = synchronism(t, zd, S)
    assert T == 10.0 and val == 100.0  # turning points at t = 4 (sticks) and t = 10


def test_interpolated_flip_and_incomplete_run():
    t = np.array([0.0, 1.0, 2.0, 3.0])
    zd = np.array([0.0, -1.0, 3.0, -1.0])  # flips between 1-2 (at 1.25) and 2-3 (at 2.75)
    S = np.array([0.0, 1.0, 2.0, 3.0])
    T, val = synchronism(t, zd, S)
    assert T == pytest.approx(2.75) and val == pytest.approx(2.75)
    assert synchronism(t[:3], zd[:3], S[:3]) == (None, None)


def test_a_twitch_below_a_micrometre_is_not_a_turning_point():
    # zd: a tiny positive twitch (travel 1e-9 m), then one full oscillation of 1 cm
    t = np.linspace(0.0, 1.5, 30001)
    zd = -0.01 * 2 * np.pi * np.sin(2 * np.pi * t)
    zd[1:5] = 1e-6  # twitch: +1e-6 m/s over 4 samples of 5e-5 s
    z = np.concatenate([[0.0], np.cumsum(0.5 * (zd[1:] + zd[:-1]) * np.diff(t))])
    T, _ = synchronism(t, zd, np.zeros_like(t), z)
    assert T == pytest.approx(1.0, abs=1e-4)
