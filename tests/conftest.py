"""Session fixtures shared by the book tests: one build of the whole book per test run, from
the notebooks' committed outputs (execution off): nbval has executed and compared every
notebook earlier in the same run, so no notebook is executed twice."""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import pytest
from _book import EXECUTING, book_command

ROOT = Path(__file__).resolve().parents[1]
BUILD_TIMEOUT = 1800  # whole book build [s]


@pytest.fixture(scope="session")
def built_book(tmp_path_factory):
    """Build the whole book once, executing no notebook; return (completed process, html
    folder, seconds)."""
    out = tmp_path_factory.mktemp("book-build")
    cmd = book_command(out, "html")
    start = time.perf_counter()
    proc = subprocess.run(
        cmd,
        cwd=ROOT,
        capture_output=True,
        text=True,
        stdin=subprocess.DEVNULL,
        timeout=BUILD_TIMEOUT,
    )
    seconds = time.perf_counter() - start
    return proc, out / "_build" / "html", seconds


@pytest.fixture(scope="session")
def html_dir(built_book):
    proc, html, seconds = built_book
    if proc.returncode != 0:
        pytest.fail(
            f"jupyter-book build -W failed (exit {proc.returncode}, {seconds:.0f} s)\n"
            f"--- stdout (end) ---\n{proc.stdout[-6000:]}\n--- stderr (end) ---\n"
            f"{proc.stderr[-6000:]}"
        )
    return html


@pytest.fixture(scope="session")
def student_html(built_book, tmp_path_factory):
    """The student edition (``tools/student_edition.py``), built once, executing no
    notebook; its HTML folder (its config file is beside ``_build`` in the folder above)."""
    _, main_html, _ = built_book
    out = tmp_path_factory.mktemp("student-build")
    cache = main_html.parent / ".jupyter_cache"
    proc = subprocess.run(
        [sys.executable, str(ROOT / "tools" / "student_edition.py"), str(out), "--cache",
         str(cache), "--no-execute"], cwd=ROOT, capture_output=True, text=True,
        stdin=subprocess.DEVNULL, timeout=1800,
    )
    if proc.returncode != 0:
        pytest.fail(f"student edition build failed:\n{proc.stdout[-4000:]}\n{proc.stderr[-4000:]}")
    executed = EXECUTING.findall(proc.stdout + proc.stderr)
    assert not executed, f"the student edition's build executed notebooks: {executed}"
    return out / "_build" / "html"
