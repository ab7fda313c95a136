"""Session fixtures shared by the book tests: one build of the whole book per test run."""

from __future__ import annotations

import importlib.util
import subprocess
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
_SPEC = importlib.util.spec_from_file_location("student_edition",
                                               ROOT / "tools" / "student_edition.py")
_TOOL = importlib.util.module_from_spec(_SPEC)
_SPEC.loader.exec_module(_TOOL)
#: Jupyter Book 1 run by this interpreter (one definition, the tool's: works from a venv that
#: is not activated)
JUPYTER_BOOK = _TOOL.JUPYTER_BOOK
BUILD_TIMEOUT = 1800  # whole book build [s]; notebooks run with a 300 s cell timeout


@pytest.fixture(scope="session")
def built_book(tmp_path_factory):
    """Build the whole book once; return (completed process, html folder, seconds)."""
    out = tmp_path_factory.mktemp("book-build")
    cmd = [
        *JUPYTER_BOOK,
        "build",
        str(ROOT),
        "--path-output",
        str(out),
        "-W",
        "--builder",
        "html",
    ]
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


