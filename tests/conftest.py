"""Session fixtures shared by the book tests: one build of the whole book per test run, from
the notebooks' committed outputs (execution off): nbval has executed and compared every
notebook earlier in the same run, so no notebook is executed twice."""

from __future__ import annotations

import subprocess
import time
from pathlib import Path

import pytest
from _book import book_command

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


