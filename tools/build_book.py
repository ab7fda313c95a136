"""Build the HTML book and its student edition, the README's book command.

1. the notebooks of ``_toc.yml`` that the execution cache (``_build/.jupyter_cache``) does not
   hold yet are executed in parallel, one per core (jupyter-cache's ``local-parallel``
   executor, in each notebook's folder, with the timeout of ``_config.yml``), and cached;
   ``jupyter-book build . -W`` then takes every notebook from the cache (the HTML book in
   ``_build/html``). Jupyter Book alone would run them one after the other;
2. the student edition (``tools/student_edition.py``: the same sources without solutions,
   reusing that cache) in ``_build/student``;
3. a copy of the student edition's HTML into ``_build/html/student``, where the instructors'
   page links it (``../student/index.html`` from ``book/instructors.html``), so the published
   folder ``_build/html`` holds both editions.

Usage::

    python tools/build_book.py          # both editions
    python tools/build_book.py --toc    # only write _toc.yml from decel/chapters.toml

The pages come from the book's one registry, ``decel/chapters.toml`` (:mod:`decel.chapters`);
``_toc.yml`` is generated from it. Any warning or notebook error fails the build (exit code
not 0).
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))
sys.path.insert(0, str(ROOT))  # this checkout's decel, whatever else is installed

import student_edition  # noqa: E402  (tools/ is not a package)

from decel import chapters  # noqa: E402

HTML = ROOT / "_build" / "html"  # the HTML book
CACHE = ROOT / "_build" / ".jupyter_cache"  # Jupyter Book's execution cache (execute: cache)
STUDENT_IN_HTML = "student"  # folder of the student edition inside the HTML book


def place_student_edition(student_html: Path, html: Path = HTML) -> Path:
    """Copy the student edition's HTML folder into ``html / "student"``; its new path.

    Parameters
    ----------
    student_html : pathlib.Path
        The student edition's ``_build/html`` folder.
    html : pathlib.Path, optional
        The HTML book's folder (default ``_build/html``).

    Returns
    -------
    pathlib.Path
        ``html / "student"``, replaced by a fresh copy.
    """
    target = html / STUDENT_IN_HTML
    if target.exists():
        shutil.rmtree(target)
    shutil.copytree(student_html, target)
    return target


def toc_files() -> list[str]:
    """The pages of the book in order, the landing page first (paths without suffix,
    relative to the repository root), from the registry ``decel/chapters.toml``."""
    return chapters.toc_files()


def toc_notebooks(root: Path = ROOT) -> list[Path]:
    """The notebooks among the pages of the book (:func:`toc_files`)."""
    return [root / f"{f}.ipynb" for f in toc_files() if (root / f"{f}.ipynb").is_file()]


def write_toc(root: Path = ROOT) -> Path:
    """Write ``root / "_toc.yml"`` from the registry (:func:`decel.chapters.toc_yaml`)."""
    path = root / "_toc.yml"
    path.write_text(chapters.toc_yaml(), encoding="utf8")
    return path


def execute_in_parallel(notebooks: list[Path], cache: Path = CACHE,
                        timeout: int | None = None) -> int:
    """Execute the ``notebooks`` the cache lacks, in parallel, into the cache; exit code.

    Parameters
    ----------
    notebooks : list of pathlib.Path
        Notebooks to execute (those already cached with the same code are skipped).
    cache : pathlib.Path, optional
        The jupyter-cache folder Jupyter Book reads (default ``_build/.jupyter_cache``).
    timeout : int or None, optional
        Per-cell timeout [s]; None: ``execute.timeout`` of ``_config.yml``.

    Returns
    -------
    int
        0 when every notebook ran, 1 when one failed (its traceback is printed; the build
        would fail on it too).
    """
    from jupyter_cache import get_cache
    from jupyter_cache.executors import load_executor

    if timeout is None:
        cfg = yaml.safe_load((ROOT / "_config.yml").read_text(encoding="utf8"))
        timeout = int(cfg.get("execute", {}).get("timeout", 300))
    jc = get_cache(str(cache))
    for nb in notebooks:
        jc.add_nb_to_project(str(nb))
    result = load_executor("local-parallel", cache=jc).run_and_cache(
        filter_uris=[str(nb) for nb in notebooks], timeout=timeout, allow_errors=False)
    failed = result.errored + result.excepted
    for uri in failed:
        record = jc.get_project_record(uri)
        print(f"notebook failed: {uri}\n{record.traceback or ''}", file=sys.stderr)
    print(f"executed in parallel: {len(result.succeeded)} notebooks "
          f"({len(notebooks) - len(result.succeeded) - len(failed)} already cached)")
    return 1 if failed else 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="Build the HTML book and its student edition.")
    ap.add_argument("--toc", action="store_true",
                    help="only write _toc.yml from decel/chapters.toml")
    if ap.parse_args(argv).toc:
        print(f"wrote {write_toc()}")
        return 0
    code = execute_in_parallel(toc_notebooks())
    if code:
        return code
    code = subprocess.call([*student_edition.JUPYTER_BOOK, "build", str(ROOT), "-W"], cwd=ROOT,
                           stdin=subprocess.DEVNULL)
    if code:
        return code
    code = student_edition.build()
    if code:
        return code
    place_student_edition(student_edition.OUTPUT / "_build" / "html")
    print(f"HTML book: {HTML / 'index.html'}\n"
          f"student edition: {HTML / STUDENT_IN_HTML / 'index.html'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
