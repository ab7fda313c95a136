"""The introduction's first drop and the claim figures of the reproduction report.

- :func:`first_drop`: ``Z(t)`` and ``z(t)`` of one drop in each model variant;
- :func:`status_bars`: the number of claims per status, as a bar chart;
- :func:`claims_by_chapter`: every claim of the ledger grouped by the chapter that discusses
  it, with the page of that chapter (presentation only; the statuses come from
  :mod:`decel.paper.ledger`).

Re-exported by :mod:`decel.figures.introduction`.
"""

from __future__ import annotations

import html
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from decel import _validate as v
from decel import chapters
from decel.figures import style as st
from decel.figures.style import STATUS_COLOURS, VARIANT_COLOURS, figure, label, shade_contact
from decel.paper.claims import LEDGER as claims
from decel.paper.report import STATUS_MARK, format_with_unit

__all__ = ["first_drop", "status_bars", "claims_by_chapter", "ClaimsByChapter", "CHAPTER_PAGES"]



class _ChapterPages(Mapping):
    """chapter key of a claim -> (chapter title, page of the book), read from the book's
    registry (:mod:`decel.chapters`) when looked up: the chapters whose entry names a
    claims module."""

    def _table(self) -> dict[str, tuple[str, str | None]]:
        return {p.key: (p.title, p.doc) for p in chapters.pages() if p.claims}

    def __getitem__(self, key: str) -> tuple[str, str | None]:
        return self._table()[key]

    def __iter__(self):
        return iter(self._table())

    def __len__(self) -> int:
        return len(self._table())


#: chapter key of a claim -> (chapter title, page of the book), from ``decel/chapters.toml``
CHAPTER_PAGES: Mapping[str, tuple[str, str | None]] = _ChapterPages()
_MS = 1e3  # s -> ms
_MM = 1e3  # m -> mm


def first_drop(results: Mapping[str, object]):
    """``Z(t)`` (top) and ``z(t)`` (bottom) of the drops in ``results`` (variant -> result).
    ``results`` maps a variant name to its :class:`decel.DropResult`; time in ms, heights in
    mm. The contact spans of the first result are shaded, ``L0`` is a dashed line.

    Parameters
    ----------
    results : mapping of str to decel.solvers.drop.DropResult
        Variant name (``"consistent"`` or ``"paper"``) -> its run; at least one.

    Returns
    -------
    matplotlib.figure.Figure
        Two panels sharing the time axis [ms]: ``Z`` [mm] (top) and ``z`` [mm] (bottom).
    """
    if not results:
        raise ValueError("results = {}: need at least one variant -> DropResult")
    fig, (ax1, ax2) = figure(2, 1, height=5.0, sharex=True)
    first = next(iter(results.values()))
    for name, r in results.items():
        v.choice("variant", name, VARIANT_COLOURS)
        ax1.plot(r.t * _MS, r.Z * _MM, color=VARIANT_COLOURS[name], label=f'"{name}"')
        ax2.plot(r.t * _MS, r.z * _MM, color=VARIANT_COLOURS[name], label=f'"{name}"')
    for ax in (ax1, ax2):
        shade_contact(ax, first, scale=_MS)
    ax1.axhline(first.params.L0 * _MM, ls="--", color="0.4", lw=0.8)
    ax1.text(0.99, first.params.L0 * _MM, "$L_0$", transform=ax1.get_yaxis_transform(),
             ha="right", va="bottom")
    label(ax1, "", "container height $Z$", yunit="mm")
    label(ax2, "t", "payload position $z$", xunit="ms", yunit="mm")
    st.legend(ax1, loc="upper left", title="variant")
    return fig


def status_bars(counts: Mapping[str, int]):
    """Horizontal bars of the number of claims per status, in the book's status colours.

    Parameters
    ----------
    counts : mapping of str to int
        Claim status -> number of claims, >= 0 [-]; statuses not among the four of
        :data:`decel.paper.report.STATUS_MARK` are ignored, at least one must be known.

    Returns
    -------
    matplotlib.figure.Figure
        One axes, a bar per known status (in the order of ``STATUS_MARK``, top down) labelled
        with its count.
    """
    names = [s for s in STATUS_MARK if s in counts]
    if not names:
        raise ValueError(f"counts = {dict(counts)!r}: no known status")
    n = [int(counts[s]) for s in names]
    if min(n) < 0:
        raise ValueError(f"counts = {dict(counts)!r}: must be >= 0")
    fig, ax = figure(height=2.4)
    ax.barh(names[::-1], n[::-1], color=[STATUS_COLOURS[s] for s in names[::-1]])
    for y, val in enumerate(n[::-1]):
        ax.text(val + 0.2, y, str(val), va="center")
    ax.set_xlim(0, max(n) * 1.15 + 1)
    label(ax, "number of claims", "")
    return fig


def _agreement(claim) -> str:
    if claim.kind == "at least":
        return "\u2265 printed"
    if claim.kind == "at most":
        return "\u2264 printed"
    return f"\u00b1{100 * claim.rtol:g} %"


@dataclass(frozen=True)
class ClaimsByChapter:
    """Claims grouped by chapter key, in ledger order (HTML and plain-text forms).

    Attributes
    ----------
    groups : tuple of (str, tuple of decel.paper.ledger.ClaimResult)
        ``(chapter key, rows)`` pairs, chapters in the order of their first claim, the rows
        (evaluated claims) of each in ledger order.
    """
    groups: tuple[tuple[str, tuple], ...]  # (chapter key, rows)

    def counts(self) -> dict[str, dict[str, int]]:
        """chapter key -> status -> number of claims.

        Returns
        -------
        dict of str to dict of str to int
            Chapter key -> status (each of :data:`decel.paper.report.STATUS_MARK`) -> number of
            claims [-].
        """
        return {key: {s: sum(r.status == s for r in rows) for s in STATUS_MARK}
                for key, rows in self.groups}

    def __repr__(self) -> str:
        lines = []
        for key, rows in self.groups:
            title, page = CHAPTER_PAGES.get(key, (key, None))
            lines.append(f"{key}: {title} [{page or 'no page yet'}], {len(rows)} claims")
        return "\n".join(lines)

    def _repr_html_(self) -> str:

        head = ("<tr><th>claim, quantity, where printed</th><th>printed</th>"
                "<th>recomputed</th><th>under the change</th>"
                "<th>status (agreement asked)</th></tr>")
        parts = []
        for key, rows in self.groups:
            title, page = CHAPTER_PAGES.get(key, (f"chapter key '{key}'", None))
            where = (f'<a href="{html.escape(page.split("/")[-1])}.html">{html.escape(title)}'
                     f"</a> (<code>{html.escape(page)}</code>)" if page else html.escape(title))
            parts.append(f'<tr><th colspan="5" style="text-align:left">Discussed in: {where}'
                         "</th></tr>")
            for r in rows:
                note = r.change if r.status == "reproduced with a named change" else r.missing
                status = (f'<b style="color:{STATUS_COLOURS[r.status]}">'
                          f"{html.escape(r.status)}</b> ({_agreement(claims[r.id])})")
                if note:
                    status += f"<br><small>{html.escape(note)}</small>"
                parts.append(
                    f"<tr><td><code>{html.escape(r.id)}</code><br><small>"
                    f"{html.escape(r.quantity)}; {html.escape(r.where)}</small></td>"
                    f"<td>{format_with_unit(r.printed, r.unit)}</td>"
                    f"<td>{format_with_unit(r.computed, r.unit)}</td>"
                    f"<td>{format_with_unit(r.changed, r.unit)}</td>"
                    f"<td>{status}</td></tr>")
        return (f'<div style="overflow-x:auto"><table style="font-size:90%">{head}'
                f"{''.join(parts)}</table></div>")


def claims_by_chapter(results: Sequence | None = None) -> ClaimsByChapter:
    """Group evaluated claims (default: ``decel.claims.evaluate()``) by chapter key.
    Chapters appear in the order of their first claim; keys missing from
    :data:`CHAPTER_PAGES` are kept under their key.

    Parameters
    ----------
    results : sequence of decel.paper.ledger.ClaimResult or None, optional
        Evaluated claims; None (default): every claim of the ledger, evaluated now.

    Returns
    -------
    ClaimsByChapter
        The claims grouped by chapter key.

    Examples
    --------
    >>> g = claims_by_chapter()
    >>> [key for key, _ in g.groups][:2]
    ['shell_modes', 'contact']
    """
    if results is None:

        results = claims.evaluate()
    order: dict[str, list] = {}
    for r in results:
        order.setdefault(r.chapter, []).append(r)
    return ClaimsByChapter(tuple((key, tuple(rows)) for key, rows in order.items()))
