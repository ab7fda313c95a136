"""The drop engine before and after a change, side by side in one run (measures; asserts nothing).

Each engine is a ``decel`` package folder (default: this checkout's, and the one of a git
revision exported into a temporary folder). The two are timed in alternating fresh processes
(``repeats`` rounds of before, after), each process warm (its numba cache compiled by a first
untimed round), and the medians and their ratios ``after / before`` are printed for:

- one drop: the energy-balance preset, 0.3 s, rtol 1e-8 (median of 200 calls in a process);
- three sweeps of 200 stiffnesses (concrete-2m, energy-balance, contour-eps6000-H1-damped;
  0.3 s each);
- the design grid: 100,000 energy-balance drops of 0.3 s (k x V0 x alpha, 50 x 50 x 40),
  with ``--grid``;

and, beside them, the steps per drop and the nanoseconds per step of the 200-drop sweep.
Last, the per-step floor: a minimal Dormand-Prince 5(4) step written here by hand (seven
stages, the error estimate and its norm, no events, no control), compiled with numba on the
same right-hand side (:func:`decel.model.equations.rhs_into`) and timed on one core against
the engine's nanoseconds per step on one core (a 200-drop sweep with ``workers=1``).

Usage::

    python tools/bench_engine.py --before ee0f3db [--repeats 5] [--grid]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

#: the code one timing process runs: prints one JSON line of seconds and counts
_PROBE = r"""
import json, sys, time
import numpy as np
import decel
P = decel.presets
out = {}
p = P["energy-balance"]
decel.simulate(p, t_end=0.3)
times = []
for _ in range(200):
    t0 = time.perf_counter(); r = decel.simulate(p, t_end=0.3)
    times.append(time.perf_counter() - t0)
out["one drop"] = float(np.median(times))
out["one drop steps"] = r.nsteps
ks = np.linspace(300.0, 5000.0, 200)
for name in ("concrete-2m", "energy-balance", "contour-eps6000-H1-damped"):
    decel.sweep(P[name], over={"k": ks[:4]}, t_end=0.3)
    t0 = time.perf_counter(); s = decel.sweep(P[name], over={"k": ks}, t_end=0.3)
    out[f"sweep {name}"] = time.perf_counter() - t0
    out[f"steps {name}"] = float(np.mean(s.nsteps))
if "--grid" in sys.argv:
    V0 = [decel.impact_speed(h) for h in np.linspace(0.5, 3.0, 50)]
    t0 = time.perf_counter()
    decel.sweep(p, over={"k": np.linspace(300.0, 5000.0, 50), "V0": V0,
                         "alpha": np.linspace(0.5, 50.0, 40)}, t_end=0.3)
    out["design grid"] = time.perf_counter() - t0
print(json.dumps(out))
"""


def export(revision: str, folder: Path) -> Path:
    """The ``decel`` package of git ``revision``, exported into ``folder``; the folder."""
    archive = folder / "decel.tar"
    subprocess.run(["git", "archive", "-o", str(archive), revision, "decel"], cwd=ROOT,
                   check=True)
    with tarfile.open(archive) as tar:
        tar.extractall(folder, filter="data")
    return folder


def probe(package_parent: Path, grid: bool) -> dict:
    """One timing process on the ``decel`` found in ``package_parent``."""
    env = {**os.environ, "PYTHONPATH": str(package_parent)}
    args = [sys.executable, "-c", _PROBE] + (["--grid"] if grid else [])
    proc = subprocess.run(args, env=env, cwd=package_parent, capture_output=True, text=True,
                          check=True)
    return json.loads(proc.stdout.strip().splitlines()[-1])


def floor(n_steps: int = 200_000) -> tuple[float, float]:
    """``(floor, engine, loop)``: nanoseconds per step of a hand-written compiled DP5(4)
    step of the drop's right-hand side, of the engine (this checkout's, a sweep's drop with
    everything after the run) and of its segment loop alone, all on one core."""
    import time

    import numba
    import numpy as np

    import decel
    from decel.model.equations import Mode, rhs_into
    from decel.model.layout import N_STATE, param_record
    from decel.solvers.stepper import DP_A, DP_B, DP_E

    a = np.zeros((7, 6))
    for i, row in enumerate(DP_A):
        a[i, :len(row)] = row
    b, e = np.array(DP_B + (0.0,)), np.array(DP_E)

    @numba.njit
    def steps(y, par, mode, h, n, a, b, e, atol, rtol):
        k = np.zeros((7, y.size))
        tmp = np.empty(y.size)
        rhs_into(y, par, mode, False, k[0])
        acc = 0.0
        for _ in range(n):
            for s in range(1, 7):
                for j in range(y.size):
                    x = 0.0
                    for q in range(s):
                        x += (a[s, q] if s < 6 else b[q]) * k[q, j]
                    tmp[j] = y[j] + h * x
                rhs_into(tmp, par, mode, False, k[s])
            err = 0.0
            for j in range(12):
                x = 0.0
                for q in range(7):
                    x += e[q] * k[q, j]
                sc = atol[j] + rtol * max(abs(y[j]), abs(tmp[j]))
                err += (h * x / sc) ** 2
            acc += math.sqrt(err / 12.0)
            y[:] = tmp
            k[0, :] = k[6]
        return acc

    p = decel.presets["energy-balance"]
    par, mode = param_record(p), Mode(True, 1, -1, 1)
    atol = 1e-8 * decel.solvers.settings.tolerance_scale(p)
    y0 = np.zeros(N_STATE)
    y0[0], y0[1] = p.L0 - 1e-3, -1.0
    steps(y0.copy(), par, mode, 1e-7, 10, a, b, e, atol, 1e-8)  # compile
    t0 = time.perf_counter()
    steps(y0.copy(), par, mode, 1e-7, n_steps, a, b, e, atol, 1e-8)
    t_floor = (time.perf_counter() - t0) / n_steps
    ks = np.linspace(300.0, 5000.0, 200)
    decel.sweep(p, over={"k": ks[:4]}, t_end=0.3, workers=1)
    t0 = time.perf_counter()
    sw = decel.sweep(p, over={"k": ks}, t_end=0.3, workers=1)
    t_engine = (time.perf_counter() - t0) / float(np.sum(sw.nsteps))
    # the segment loop alone (decel.solvers.kernel.run_drop), without the work after the
    # run (forces at the samples, peak refinement, budget, synchronism)
    from decel.model.layout import MODE_DTYPE, N_COUNT
    from decel.solvers import kernel
    from decel.solvers.drop import initial_state

    cap, y0 = 4096, np.array(initial_state(p))
    bufs = (np.empty(cap), np.empty((cap, N_STATE)), np.empty(cap, dtype=np.int64),
            np.empty((cap, 2)), np.zeros(cap, dtype=MODE_DTYPE), np.empty(cap),
            np.empty(cap, dtype=np.int64), np.empty(cap), np.zeros((4, 0)),
            np.zeros(N_COUNT, dtype=np.int64))
    args = (par, y0, False, 0.3, 1e-8, atol, math.inf, np.zeros(0), *bufs)
    kernel.run_drop(*args)
    t0 = time.perf_counter()
    for _ in range(200):
        kernel.run_drop(*args)
    t_loop = (time.perf_counter() - t0) / (200 * int(bufs[-1][4]))
    return t_floor * 1e9, t_engine * 1e9, t_loop * 1e9


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--before", required=True, help="git revision of the engine before")
    ap.add_argument("--repeats", type=int, default=5, help="alternating rounds [-]")
    ap.add_argument("--grid", action="store_true", help="also the 100,000-drop design grid")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        engines = {"before": export(args.before, Path(tmp)), "after": ROOT}
        for folder in engines.values():  # compile both numba caches, untimed
            probe(folder, grid=False)
        runs = {name: [] for name in engines}
        for _ in range(args.repeats):
            for name, folder in engines.items():
                runs[name].append(probe(folder, grid=args.grid))
    keys = list(runs["before"][0])
    print(f"before = {args.before}, after = this checkout; {args.repeats} alternating rounds, "
          "medians")
    print(f"{'what':38s} {'before':>12s} {'after':>12s} {'after/before':>13s}")
    for key in keys:
        b = statistics.median(r[key] for r in runs["before"])
        a = statistics.median(r[key] for r in runs["after"])
        unit = "" if "steps" in key else " s"
        print(f"{key:38s} {b:11.4g}{unit:1s} {a:11.4g}{unit:1s} {a / b:13.3f}")
    for name in ("concrete-2m", "energy-balance", "contour-eps6000-H1-damped"):
        for label in ("before", "after"):
            t = statistics.median(r[f"sweep {name}"] for r in runs[label])
            steps = statistics.median(r[f"steps {name}"] for r in runs[label])
            print(f"  {label:6s} {name}: {steps:.0f} steps per drop, "
                  f"{t / (200 * steps) * 1e9:.0f} ns per step (2 cores)")
    t_floor, t_engine, t_loop = floor()
    print(f"per-step floor (one core, energy-balance): a hand-written DP5(4) step of the same "
          f"right-hand side {t_floor:.0f} ns; the engine's segment loop {t_loop:.0f} ns "
          f"({t_loop / t_floor:.2f}x the floor), a whole drop of a sweep {t_engine:.0f} ns "
          f"per step ({t_engine / t_floor:.2f}x, with the forces at the samples, the peak "
          "refinement, the budget and the synchronism after the run)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
