"""The student edition of the book: the same sources, every solution left out.

Two parts:

1. A Sphinx extension (listed in ``_config.yml`` under ``sphinx.local_extensions``). With
   the config value ``decel_student_edition`` true it removes every sphinx-exercise solution
   node from each page after sphinx-exercise has merged gated solutions
   (``{solution-start}`` ... ``{solution-end}``) into single nodes -- code cells, their
   outputs and text included. sphinx-exercise's own ``hide_solutions`` switch is left off on
   purpose: in sphinx-exercise 1.2.1 it drops a gated ``solution-start`` *before* that merge
   (``SolutionStartDirective.run`` returns nothing), which leaves the gated code cells and
   their outputs on the page; ``tests/test_book.py`` checks that no solution reaches the
   student edition.
2. A command that builds the edition from ``_config.yml`` with that switch into
   ``_build/student`` (warnings fail, notebooks executed through the same cache as the main
   build)::

       python tools/student_edition.py

The answers of numeric exercises are computed by ``decel.exercises`` when a student checks a
value, so no answer is written in the sources either.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUTPUT = ROOT / "_build" / "student"  # where the student edition is built
CACHE = ROOT / "_build" / ".jupyter_cache"  # the main build's execution cache


def _remove_solutions(app, doctree, docname=None) -> None:
    if not app.config.decel_student_edition:
        return
    from sphinx_exercise.nodes import solution_node

    for node in list(doctree.findall(solution_node)):
        node.parent.remove(node)


def setup(app):
    """Sphinx entry point: the ``decel_student_edition`` switch and the solution remover."""
    app.add_config_value("decel_student_edition", False, "env")
    # after sphinx-exercise's transforms (gated solutions merged), before writing
    app.connect("doctree-read", _remove_solutions)
    return {"parallel_read_safe": True, "parallel_write_safe": True}


def student_config(text: str, cache: Path = CACHE, *, student: bool = True,
                   execute: str | None = None) -> str:
    """``_config.yml`` text with the student-edition switch, its title and ``cache``.

    Parameters
    ----------
    text : str
        The text of ``_config.yml``.
    cache : pathlib.Path, optional
        The execution cache to use (default: the main build's).
    student : bool, optional
        True (default): the student edition (switch on, title marked); False: the main
        edition, with only the paths made absolute (for a config file written elsewhere).
    execute : str or None, optional
        ``execute.execute_notebooks`` to set (``"off"``: take every notebook's committed
        outputs, as the test suite does after nbval has executed and compared them); None
        keeps ``_config.yml``'s.

    Returns
    -------
    str
        The config file's text (YAML).
    """
    import yaml

    cfg = yaml.safe_load(text)
    if student:
        cfg["title"] = f"{cfg.get('title', '')} (student edition)"
        cfg.setdefault("sphinx", {}).setdefault("config", {})["decel_student_edition"] = True
    # paths in a config file are read relative to the file: make them absolute, since the
    # student config is written into the output folder
    cfg["sphinx"]["local_extensions"] = {
        name: str((ROOT / path).resolve())
        for name, path in cfg["sphinx"].get("local_extensions", {}).items()
    }
    if "bibtex_bibfiles" in cfg:
        cfg["bibtex_bibfiles"] = [str((ROOT / b).resolve()) for b in cfg["bibtex_bibfiles"]]
    cfg.setdefault("execute", {})["cache"] = str(cache)
    if execute is not None:
        cfg["execute"]["execute_notebooks"] = execute
    return yaml.safe_dump(cfg, sort_keys=False)


#: the Jupyter Book 1 command line of the running interpreter (works from a venv that is not
#: activated, where ``jupyter-book`` is not on PATH)
JUPYTER_BOOK = (sys.executable, "-c", "from jupyter_book.cli.main import main; main()")


def build(output: Path = OUTPUT, cache: Path = CACHE, execute: str | None = None) -> int:
    """Build the student edition into ``output`` (execution cache ``cache``; ``execute``:
    see :func:`student_config`); exit code."""
    output.mkdir(parents=True, exist_ok=True)
    cfg_path = output / "student_config.yml"
    cfg_path.write_text(student_config((ROOT / "_config.yml").read_text(), cache,
                                       execute=execute))
    cmd = [*JUPYTER_BOOK, "build", str(ROOT), "--config", str(cfg_path),
           "--path-output", str(output), "-W", "--builder", "html"]
    return subprocess.call(cmd, cwd=ROOT, stdin=subprocess.DEVNULL)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="Build the student edition (no solutions).")
    ap.add_argument("output", nargs="?", type=Path, default=OUTPUT,
                    help="output folder (default _build/student; HTML in OUTPUT/_build/html)")
    ap.add_argument("--cache", type=Path, default=CACHE,
                    help="jupyter-cache folder to reuse (default: the main build's)")
    ap.add_argument("--no-execute", action="store_true",
                    help="execute no notebook: take the committed outputs (the test suite's "
                         "build, after nbval has run them)")
    args = ap.parse_args(argv)
    return build(args.output.resolve(), args.cache.resolve(),
                 execute="off" if args.no_execute else None)


if __name__ == "__main__":
    sys.exit(main())
