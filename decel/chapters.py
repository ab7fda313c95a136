"""The one registry of the book's pages: ``decel/chapters.toml``, read here.

Each page of the book (the landing page, every chapter, the report, the teaching and back
matter pages) and each notebook that is not a page (the live explorer) is one ``[[page]]``
entry: its key (spelled once, as the file's stem), file, title, part and kind, and the modules
of ``decel`` that hold its claims, figures and exercise checkers. The book's table of contents
(``_toc.yml``) is generated from it (:func:`toc_yaml`); the build (``tools/build_book.py``),
the ledger (:mod:`decel.paper.claims`), the exercise checkers (:mod:`decel.exercises`), the
report's chapter titles and the course tests read it. The registry names modules as strings
and imports nothing: every module of the package may read it.

The file is read when first asked for (:func:`pages`), not at import.

Examples
--------
>>> from decel import chapters
>>> chapters.get("energy_balance").title
'Energy balance'
>>> [p.key for p in chapters.pages(kind="report")]
['report']
"""

from __future__ import annotations

import functools
import tomllib
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType

__all__ = ["Page", "Part", "KINDS", "pages", "parts", "get", "modules", "toc_files",
           "toc_yaml", "REGISTRY"]

#: the registry file, shipped inside the package
REGISTRY = Path(__file__).with_name("chapters.toml")
#: the kinds of page -> what they are
KINDS = {
    "root": "the landing page",
    "chapter": "a taught notebook (objectives, summary, exercises)",
    "report": "the ledger's summary (no objectives, no exercises)",
    "page": "a Markdown page",
    "live": "a notebook for a live kernel only, not in the static book",
}
_FIELDS = ("key", "file", "title", "part", "kind", "claims", "figures", "exercises",
           "deep_dive")
_REQUIRED = ("key", "file", "title", "part", "kind")


@dataclass(frozen=True, kw_only=True)
class Page:
    """One entry of the registry.

    Attributes
    ----------
    key : str
        The page's key, its file's stem (``"energy_balance"``); claims name their chapter
        by it.
    file : str
        Path of its source from the repository root, with its suffix
        (``"book/energy_balance.ipynb"``).
    title : str
        Its ``# `` heading.
    part : str
        Caption of its part of the table of contents (``""`` for the landing page and the
        live notebooks).
    kind : str
        One of :data:`KINDS`.
    claims : tuple of str
        Dotted names of the modules whose ``claims()`` hold this chapter's claims of the
        ledger (empty if none).
    figures, exercises : str
        Dotted names of the modules holding its figures and exercise checkers (``""`` if
        none).
    deep_dive : bool
        Whether it keeps graduate material in optional "Deep dive" sections.
    """

    key: str
    file: str
    title: str
    part: str
    kind: str
    claims: tuple[str, ...] = ()
    figures: str = ""
    exercises: str = ""
    deep_dive: bool = False

    @property
    def doc(self) -> str:
        """The file without its suffix (``"book/energy_balance"``), as ``_toc.yml`` names it."""
        return self.file.rsplit(".", 1)[0]

    @property
    def is_notebook(self) -> bool:
        """Whether the page is a Jupyter notebook."""
        return self.file.endswith(".ipynb")


@dataclass(frozen=True, kw_only=True)
class Part:
    """A part of the table of contents.

    Attributes
    ----------
    caption : str
        The part's caption (``"Part II: impact dynamics"``).
    numbered : bool
        Whether its chapters are numbered.
    """

    caption: str
    numbered: bool


@functools.cache
def _load(path: Path = REGISTRY) -> tuple[tuple[Part, ...], tuple[Page, ...]]:
    data = tomllib.loads(path.read_text(encoding="utf8"))
    found_parts = tuple(Part(caption=p["caption"], numbered=bool(p["numbered"]))
                        for p in data.get("part", []))
    captions = {p.caption for p in found_parts}
    found: list[Page] = []
    for i, entry in enumerate(data.get("page", [])):
        unknown = sorted(set(entry) - set(_FIELDS))
        missing = [f for f in _REQUIRED if f not in entry]
        if unknown or missing:
            raise ValueError(f"{path.name}: page {i} ({entry.get('key', '?')}): unknown "
                             f"fields {unknown}, missing fields {missing}")
        page = Page(**{**entry, "claims": tuple(entry.get("claims", ()))})
        if page.kind not in KINDS:
            raise ValueError(f"{path.name}: page {page.key!r}: kind = {page.kind!r}: must be "
                             f"one of {sorted(KINDS)}")
        if page.key != Path(page.file).stem:
            raise ValueError(f"{path.name}: page {page.key!r}: the key must be the stem of "
                             f"its file {page.file!r}")
        in_toc = page.kind not in ("root", "live")
        if in_toc and page.part not in captions:
            raise ValueError(f"{path.name}: page {page.key!r}: part = {page.part!r}: not a "
                             f"[[part]] caption")
        found.append(page)
    keys = [p.key for p in found]
    twice = sorted({k for k in keys if keys.count(k) > 1})
    if twice:
        raise ValueError(f"{path.name}: keys listed twice: {twice}")
    if [p.kind for p in found].count("root") != 1:
        raise ValueError(f"{path.name}: exactly one page of kind 'root' is needed")
    return found_parts, tuple(found)


def parts() -> tuple[Part, ...]:
    """The parts of the table of contents, in order.

    Returns
    -------
    tuple of Part
        Each part's caption and numbering.
    """
    return _load()[0]


def pages(kind: str | None = None) -> tuple[Page, ...]:
    """The registry's pages in the book's order (the live notebooks last).

    Parameters
    ----------
    kind : str or None, optional
        Keep only the pages of this kind (one of :data:`KINDS`); None (default) for all.

    Returns
    -------
    tuple of Page
        The entries, in the order of ``decel/chapters.toml``.
    """
    if kind is not None and kind not in KINDS:
        raise ValueError(f"kind = {kind!r}: must be one of {sorted(KINDS)} or None")
    return tuple(p for p in _load()[1] if kind is None or p.kind == kind)


def get(key: str) -> Page:
    """The page of ``key``.

    Parameters
    ----------
    key : str
        A page key (a file's stem, e.g. ``"concrete"``).

    Returns
    -------
    Page
        Its entry.
    """
    for p in _load()[1]:
        if p.key == key:
            return p
    raise ValueError(f"chapter key = {key!r}: not in decel/chapters.toml "
                     f"(keys: {', '.join(p.key for p in _load()[1])})")


def modules(field: str, available: Iterable[ModuleType]) -> tuple[ModuleType, ...]:
    """The modules the registry names in ``field``, in the book's order (each once), taken
    from the ``available`` ones (a package face passes the modules it imports).

    Parameters
    ----------
    field : str
        ``"claims"``, ``"figures"`` or ``"exercises"``.
    available : iterable of module
        The modules that may be named.

    Returns
    -------
    tuple of module
        The named modules, in the order of their first mention.
    """
    if field not in ("claims", "figures", "exercises"):
        raise ValueError(f"field = {field!r}: must be 'claims', 'figures' or 'exercises'")
    by_name = {m.__name__: m for m in available}
    names = []
    for page in pages():
        value = getattr(page, field)
        names += list(value) if isinstance(value, tuple) else [value] if value else []
    names = list(dict.fromkeys(names))
    unknown = [n for n in names if n not in by_name]
    if unknown:
        raise ValueError(f"decel/chapters.toml names {field} modules {unknown} that are not "
                         f"imported beside {sorted(by_name)}")
    return tuple(by_name[n] for n in names)


def toc_files() -> list[str]:
    """The documents of the table of contents in order (the landing page first), without
    suffix: what ``_toc.yml`` lists.

    Returns
    -------
    list of str
        ``Page.doc`` of every page but the live notebooks.
    """
    return [p.doc for p in pages() if p.kind != "live"]


def toc_yaml() -> str:
    """The text of ``_toc.yml`` generated from the registry (sphinx-external-toc's
    ``jb-book`` format).

    Returns
    -------
    str
        The whole file, comments included.
    """
    root = pages(kind="root")[0]
    lines = ["# Table of contents of the decel book (Jupyter Book 1, sphinx-external-toc "
             "format).",
             "# Generated from decel/chapters.toml by `python tools/build_book.py --toc`: "
             "edit that file.",
             "format: jb-book", f"root: {root.doc}", "parts:"]
    for part in parts():
        members = [p for p in pages() if p.part == part.caption and p.kind not in
                   ("root", "live")]
        caption = f'"{part.caption}"' if ":" in part.caption else part.caption
        lines.append(f"  - caption: {caption}")
        if part.numbered:
            lines.append("    numbered: true")
        lines.append("    chapters:")
        lines += [f"      - file: {p.doc}" for p in members]
    return "\n".join(lines) + "\n"
