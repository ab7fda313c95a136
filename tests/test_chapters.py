"""The one registry of the book's pages (``decel/chapters.toml``, :mod:`decel.chapters`).

Every file it names exists, every page of ``book/`` is in it, ``_toc.yml`` is generated from
it, each entry's modules are the ones its notebook uses, and the ledger and the exercise
checkers take their chapters from it. Issue 18, item 4.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from decel import chapters
from decel.exercises import chapter_modules as exercise_modules
from decel.paper.claims import all_claims
from decel.paper.claims import chapter_modules as claims_modules

ROOT = Path(__file__).resolve().parents[1]
PAGES = chapters.pages()
MODULE_FIELDS = ("claims", "figures", "exercises")


def _module_file(name: str) -> Path:
    path = ROOT.joinpath(*name.split("."))
    return path.with_suffix(".py") if path.with_suffix(".py").is_file() else path / "__init__.py"


def _code(page) -> str:
    cells = json.loads((ROOT / page.file).read_text(encoding="utf8"))["cells"]
    return "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "code")


def _heading(page) -> str:
    path = ROOT / page.file
    if page.is_notebook:
        cells = json.loads(path.read_text(encoding="utf8"))["cells"]
        text = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
    else:
        text = path.read_text(encoding="utf8")
    found = re.search(r"^# +(.+?)\s*$", text, flags=re.MULTILINE)
    return found.group(1) if found else ""


def test_toc_is_generated_from_the_registry():
    committed = (ROOT / "_toc.yml").read_text(encoding="utf8")
    assert committed == chapters.toc_yaml(), (
        "_toc.yml differs from decel/chapters.toml: run `python tools/build_book.py --toc`")


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.key)
def test_entry_files_exist_and_title_is_the_heading(page):
    assert (ROOT / page.file).is_file(), f"{page.key}: {page.file} is missing"
    for field in MODULE_FIELDS:
        names = getattr(page, field)
        for name in (names,) if isinstance(names, str) and names else names or ():
            assert name.startswith(f"decel.{'paper.' if field == 'claims' else ''}{field}."), (
                f"{page.key}: {field} = {name!r} is not a module of decel.{field}")
            assert _module_file(name).is_file(), f"{page.key}: {field} module {name} missing"
    assert _heading(page) == page.title, f"{page.key}: title {page.title!r} is not its heading"


def test_every_page_of_the_book_folder_is_listed():
    listed = {p.file for p in PAGES}
    found = {str(p.relative_to(ROOT)) for p in (ROOT / "book").iterdir()
             if p.suffix in (".ipynb", ".md")}
    assert not found - listed, f"pages in book/ missing from decel/chapters.toml: " \
                               f"{sorted(found - listed)}"


@pytest.mark.parametrize("page", [p for p in PAGES if p.is_notebook and p.figures],
                         ids=lambda p: p.key)
def test_notebook_imports_its_figures_module(page):
    package, name = page.figures.rsplit(".", 1)
    code = _code(page)
    assert re.search(rf"from {re.escape(package)} import [^\n]*\b{name}\b|"
                     rf"from {re.escape(page.figures)} import|import {re.escape(page.figures)}",
                     code), f"{page.file} does not import {page.figures}"


@pytest.mark.parametrize("page", [p for p in PAGES if p.is_notebook], ids=lambda p: p.key)
def test_notebook_checks_only_its_own_exercises(page):
    checked = set(re.findall(r"""\bcheck\(\s*["']([^"']+)["']""", _code(page)))
    if not page.exercises:
        assert not checked, f"{page.key} checks {sorted(checked)} but names no exercises module"
        return
    own = next(m for m in exercise_modules() if m.__name__ == page.exercises).EXERCISES
    assert checked, f"{page.key}: no exercise is checked in the notebook"
    assert checked <= set(own), f"{page.key} checks {sorted(checked - set(own))}, not in " \
                                f"{page.exercises}"


def test_the_ledger_takes_its_chapters_from_the_registry():
    claims = all_claims()
    keys = {c.chapter for c in claims}
    with_claims = {p.key for p in PAGES if p.claims}
    assert keys == with_claims, (keys ^ with_claims)
    assert [m.__name__ for m in claims_modules()] == list(
        dict.fromkeys(n for p in PAGES for n in p.claims))


def test_the_exercise_checkers_take_their_chapters_from_the_registry():
    assert [m.__name__ for m in exercise_modules()] == [p.exercises for p in PAGES
                                                         if p.exercises]


def test_keys_are_spelled_once():
    assert all(p.key == Path(p.file).stem for p in PAGES)
    assert chapters.get("shell_modes").doc == "book/shell_modes"
    with pytest.raises(ValueError, match="shell-modes"):
        chapters.get("shell-modes")


@pytest.mark.parametrize("bad, message", [
    ('key = "concrete"\nfile = "book/concrete.ipynb"\ntitle = "T"\npart = "P"\nkind = "x"',
     "kind"),
    ('key = "other"\nfile = "book/concrete.ipynb"\ntitle = "T"\npart = "P"\nkind = "chapter"',
     "stem"),
    ('key = "concrete"\nfile = "book/concrete.ipynb"\ntitle = "T"\npart = "P"\n'
     'kind = "chapter"\nfigure = "decel.figures.concrete"', "unknown fields"),
    ('key = "concrete"\nfile = "book/concrete.ipynb"\ntitle = "T"\npart = "Q"\n'
     'kind = "chapter"', "part"),
])
def test_registry_rejects_a_bad_entry(tmp_path, bad, message):
    path = tmp_path / "chapters.toml"
    path.write_text('[[part]]\ncaption = "P"\nnumbered = true\n\n[[page]]\nkey = "intro"\n'
                    'file = "book/intro.md"\ntitle = "I"\npart = ""\nkind = "root"\n\n'
                    f"[[page]]\n{bad}\n", encoding="utf8")
    with pytest.raises(ValueError, match=message):
        chapters._load(path)


def test_a_module_the_registry_names_must_be_imported():
    with pytest.raises(ValueError, match=r"exercises modules \[.*not imported"):
        chapters.modules("exercises", ())
    with pytest.raises(ValueError, match="field"):
        chapters.modules("figure", ())
    assert chapters.modules("claims", claims_modules()) == claims_modules()
