"""Answer checkers of the chapter "Calibrating on drop data" (book/calibration.ipynb).

Every answer is computed by decel when a student checks a value; the exercise's data are
named constants here and are quoted in the exercise text.

Examples
--------
>>> 0.0 < EXERCISES["calibration-ex1"].answer() < 0.01
True
"""

from __future__ import annotations

from functools import cache

from decel.constants import G
from decel.exercises.base import Exercise
from decel.fit import calibrate, holdout, synthetic_trace
from decel.model.params import impact_speed
from decel.paper.presets import PRESETS

__all__ = ["EXERCISES", "EX1_SEED", "EX1_START_K", "CUTOFF", "NOISE", "T_END", "EX3_HEIGHTS",
           "EX3_SEEDS", "EX3_T_END"]

EX1_SEED = 3  # exercise 1: the noise seed of the trace [-]
EX1_START_K = 45000.0  # exercise 1: the start of K [N/m]
CUTOFF = 2000.0  # the chapter's sensor low-pass [Hz]
NOISE = 0.5 * G  # the chapter's sensor noise [m/s^2]
T_END = 0.3  # the chapter's trace after the impact [s]
EX3_HEIGHTS = (2.0, 3.0)  # exercise 3: the fitted and the predicted drop heights [m]
EX3_SEEDS = (30, 32)  # exercise 3: their noise seeds (the chapter's campaign) [-]
EX3_T_END = 0.1  # exercise 3: recorded time after the impact [s]


@cache
def _ex1_answer() -> float:
    """Relative standard error [-] of K fitted alone on the container channel."""
    true = PRESETS["concrete-2m"].replace(payload_height=0.05)
    tr = synthetic_trace(true, t_end=T_END, noise=NOISE, cutoff=CUTOFF, seed=EX1_SEED,
                         channels=("container",))
    cal = calibrate(tr, true.replace(K=EX1_START_K), fit=("K",), cutoff=CUTOFF)
    return cal.relative_stderr()["K"]


@cache
def _ex3_answer() -> float:
    """The 3 m drop's recorded payload peak [g] predicted from a fit of K and A at 2 m."""
    true = PRESETS["concrete-2m"].replace(payload_height=0.05)
    drops = [true.replace(V0=impact_speed(H)) for H in EX3_HEIGHTS]
    traces = [synthetic_trace(p, t_end=EX3_T_END, noise=NOISE, cutoff=CUTOFF, seed=s)
              for p, s in zip(drops, EX3_SEEDS)]
    starts = [p.replace(K=EX1_START_K, A=7.0) for p in drops]
    h = holdout(traces, starts, train=[0], fit=("K", "A"), cutoff=CUTOFF, level=0.9,
                starts=8)
    return float(h.recorded_g[0])


EXERCISES = {
    "calibration-ex1": Exercise(
        answer=_ex1_answer, unit="-", rtol=0.05,
        hint="decel.fit.calibrate(trace, true.replace(K=45000.0), fit=('K',), cutoff=2000.0) "
             "on the container channel of the seed-3 trace; relative_stderr()['K']"),
    "calibration-ex3": Exercise(
        answer=_ex3_answer, unit="g", rtol=0.01,
        hint="decel.fit.holdout on the 2 m (seed 30) and 3 m (seed 32) traces of 0.1 s, "
             "train=[0], fit=('K', 'A'), cutoff=2000.0, starts=8; its recorded_g[0]"),
}
