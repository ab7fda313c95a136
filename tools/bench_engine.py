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

Usage::

    python tools/bench_engine.py --before ee0f3db [--repeats 5] [--grid]
"""

from __future__ import annotations

import argparse
import json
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
    return 0


if __name__ == "__main__":
    sys.exit(main())
