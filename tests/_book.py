"""The book's pages for the tests, read by the build tool's own reader
(``tools/build_book.py``: ``toc_files``, from the registry ``decel/chapters.toml``), so tests
and build agree on the pages."""

from __future__ import annotations

import importlib.util
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
_SPEC = importlib.util.spec_from_file_location("build_book", ROOT / "tools" / "build_book.py")
BUILD_BOOK = importlib.util.module_from_spec(_SPEC)
_SPEC.loader.exec_module(BUILD_BOOK)

#: the pages of the book in order (root first), paths without suffix
TOC_FILES: list[str] = BUILD_BOOK.toc_files()
#: Jupyter Book 1 run by this interpreter (works from a venv that is not activated)
JUPYTER_BOOK = BUILD_BOOK.student_edition.JUPYTER_BOOK
#: the test builds' config file, written into their output folder
TEST_CONFIG = "test_config.yml"
#: the lines with which Jupyter Book (myst-nb) says it executes a notebook
EXECUTING = re.compile(r"[^\n]*Executing notebook[^\n]*")


def book_command(out: Path, builder: str = "html") -> list[str]:
    """The test suite's build of the book into ``out`` with ``builder``: ``_config.yml`` with
    notebook execution off (``out / TEST_CONFIG``), so the build takes every notebook's
    committed outputs, which nbval has executed and compared earlier in the same run (the
    nbval items run before the builds: ``conftest.py``). One notebook execution per run."""
    cfg = out / TEST_CONFIG
    if not cfg.exists():
        out.mkdir(parents=True, exist_ok=True)
        cfg.write_text(BUILD_BOOK.student_edition.student_config(
            (ROOT / "_config.yml").read_text(encoding="utf8"), out / "_build" / ".jupyter_cache",
            student=False, execute="off"), encoding="utf8")
    cmd = [*JUPYTER_BOOK, "build", str(ROOT), "--config", str(cfg), "--path-output", str(out),
           "--builder", builder]
    return cmd + ["-W"] if builder == "html" else cmd


def output_text(out: dict) -> str:
    """The text of one notebook output: a stream's text and every ``text/*`` representation
    (plain, HTML, Markdown, LaTeX), joined."""
    return "".join(out.get("text", "")) + "".join(
        "".join(v) for k, v in out.get("data", {}).items() if k.startswith("text/"))
