"""Processes, threads and read-only installs (issue 19, item 4).

Each case runs in a fresh Python process, so the order that breaks things is under control:
a local sweep first (it starts numba's threading layer, GNU OpenMP by default), then a
fork-based process pool; two threads sweeping at once under the ``omp`` and the
``workqueue`` layers; ``import decel`` and a drop from a package folder that cannot be
written, with no writable cache folder either. Every case compares its sweep with a local
one, so a run that silently computed something else fails too.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from _tools import on_ci

ROOT = Path(__file__).resolve().parents[1]
TIMEOUT = 600  # one case, compile of a missing cache entry included [s]

_SWEEP = """
import decel
p = decel.presets["energy-balance"]
KS = [600.0 + 25.0 * i for i in range(24)]
def run(**kw):
    return decel.sweep(p, over={"k": KS}, t_end=0.08, **kw).peak_payload_acceleration
"""


def _run(code: str, env: dict | None = None, cwd: Path = ROOT) -> str:
    proc = subprocess.run([sys.executable, "-c", _SWEEP + textwrap.dedent(code)], cwd=cwd,
                          capture_output=True, text=True, timeout=TIMEOUT,
                          env={**os.environ, **(env or {})}, stdin=subprocess.DEVNULL)
    assert proc.returncode == 0, f"exit {proc.returncode}\n{proc.stdout}\n{proc.stderr[-3000:]}"
    return proc.stdout


def test_a_fork_process_pool_works_after_a_local_sweep():
    out = _run("""
        import multiprocessing, numba
        from concurrent.futures import ProcessPoolExecutor
        local = run()
        print("layer", numba.threading_layer())
        with ProcessPoolExecutor(2, mp_context=multiprocessing.get_context("fork")) as ex:
            pooled = run(executor=ex)
        print("equal", bool((pooled == local).all()))
    """)
    assert "layer omp" in out and "equal True" in out, out


@pytest.mark.parametrize("layer", ["omp", "workqueue"])
def test_two_threads_sweep_at_once(layer):
    out = _run("""
        import threading, numba
        local = run()
        print("layer", numba.threading_layer())
        got = {}
        def work(i):
            got[i] = run()
        threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
        [t.start() for t in threads]
        [t.join() for t in threads]
        print("equal", all(bool((got[i] == local).all()) for i in range(2)), len(got))
        from concurrent.futures import ThreadPoolExecutor
        with ThreadPoolExecutor(2) as ex:
            print("pool", bool((run(executor=ex) == local).all()))
    """, env={"NUMBA_THREADING_LAYER": layer})
    assert f"layer {layer}" in out and "equal True 2" in out and "pool True" in out, out


def _mount_read_only(src: Path, dst: Path) -> bool:
    ok = subprocess.run(["mount", "--bind", str(src), str(dst)], capture_output=True).returncode
    if ok != 0:
        return False
    if subprocess.run(["mount", "-o", "remount,bind,ro", str(dst)],
                      capture_output=True).returncode != 0:
        subprocess.run(["umount", str(dst)], capture_output=True)
        return False
    return True


@pytest.mark.slow
def test_import_and_a_drop_from_a_read_only_install(tmp_path):
    """The package in a read-only folder, HOME read-only too and no NUMBA_CACHE_DIR: numba
    has nowhere to write its cache; decel imports, warns once and compiles in memory."""
    src, dst = tmp_path / "src", tmp_path / "ro"
    src.mkdir()
    dst.mkdir()
    shutil.copytree(ROOT / "decel", src / "decel",
                    ignore=shutil.ignore_patterns("__pycache__"))
    if shutil.which("mount") is None or not _mount_read_only(src, dst):
        message = "cannot bind-mount a read-only folder here (needs root)"
        if on_ci():
            pytest.fail(message)
        pytest.skip(message)
    try:
        env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
        proc = subprocess.run(
            [sys.executable, "-c", "import decel; r = decel.simulate("
             "decel.presets['energy-balance'], t_end=0.02); print(decel.__file__, r.status)"],
            cwd=tmp_path, capture_output=True, text=True, timeout=TIMEOUT,
            env={**env, "HOME": str(dst), "PYTHONPATH": str(dst)}, stdin=subprocess.DEVNULL)
    finally:
        subprocess.run(["umount", str(dst)], capture_output=True)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert f"{dst}/decel/__init__.py success" in proc.stdout
    assert proc.stderr.count("no writable cache folder") == 1, proc.stderr[-2000:]
