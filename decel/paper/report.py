"""Rendering of the claims ledger for the book: one table per chapter, or all of them.

:func:`claims_table` returns a :class:`ClaimsTable`; in a notebook it renders as HTML, and
its plain-text form (what nbval compares) lists the same rows with rounded numbers.
"""

from __future__ import annotations

import html
from collections.abc import Sequence
from dataclasses import dataclass

from decel.paper.claims import LEDGER as claims
from decel.paper.ledger import ClaimResult

__all__ = ["ClaimsTable", "claims_table", "format_value", "STATUS_MARK"]

STATUS_MARK = {
    "reproduced": "reproduced",
    "reproduced with a named change": "reproduced with a named change",
    "contradicted": "contradicted",
    "cannot check": "cannot check",
}
_COLOURS = {
    "reproduced": "#1a7f37",
    "reproduced with a named change": "#9a6700",
    "contradicted": "#cf222e",
    "cannot check": "#57606a",
}


def format_value(x: float | None, digits: int = 4) -> str:
    """A number to ``digits`` significant digits, or an em dash for None.

    Parameters
    ----------
    x : float or None
        The value (in whatever unit it carries; the unit is not printed).
    digits : int, optional
        Significant digits [-], default 4 (``"g"`` format).

    Returns
    -------
    str
        ``f"{x:.{digits}g}"``, or an em dash (U+2014) for None.
    """
    if x is None:
        return "\u2014"
    return f"{x:.{digits}g}"


@dataclass(frozen=True)
class ClaimsTable:
    """Evaluated claims ready for display (``_repr_html_`` and a plain-text ``__repr__``).

    Attributes
    ----------
    rows : tuple of ClaimResult
        The evaluated claims, in display order (values in each claim's ``unit``).
    """
    rows: tuple[ClaimResult, ...]

    def counts(self) -> dict[str, int]:
        """Number of claims per status.

        Returns
        -------
        dict of str to int
            Count [-] of rows for every status of :data:`STATUS_MARK` (zero included).
        """
        out = {s: 0 for s in STATUS_MARK}
        for r in self.rows:
            out[r.status] += 1
        return out

    def __repr__(self) -> str:
        lines = [f"{'claim':28s} {'printed':>10s} {'computed':>10s} {'changed':>10s}  status"]
        for r in self.rows:
            lines.append(
                f"{r.id:28s} {format_value(r.printed):>10s} {format_value(r.computed):>10s} "
                f"{format_value(r.changed):>10s}  {r.status} [{r.unit}]"
            )
        return "\n".join(lines)

    def _repr_html_(self) -> str:
        head = ("<tr><th>claim</th><th>quantity</th><th>where printed</th><th>printed</th>"
                "<th>computed</th><th>under the change</th><th>status</th></tr>")
        body = []
        for r in self.rows:
            colour = _COLOURS[r.status]
            note = r.change if r.status == "reproduced with a named change" else r.missing
            status = f'<b style="color:{colour}">{html.escape(r.status)}</b>'
            if note:
                status += f"<br><small>{html.escape(note)}</small>"
            body.append(
                f"<tr><td><code>{html.escape(r.id)}</code></td><td>{html.escape(r.quantity)}</td>"
                f"<td>{html.escape(r.where)}</td>"
                f"<td>{format_value(r.printed)} {html.escape(r.unit)}</td>"
                f"<td>{format_value(r.computed)}</td><td>{format_value(r.changed)}</td>"
                f"<td>{status}</td></tr>"
            )
        return f"<table>{head}{''.join(body)}</table>"


def claims_table(chapter: str | None = None, results: Sequence[ClaimResult] | None = None
                 ) -> ClaimsTable:
    """Evaluate the ledger (or take ``results``) and keep one ``chapter``'s claims.

    Parameters
    ----------
    chapter : str or None, optional
        Keep only the claims of this book chapter; None (default) for all.
    results : sequence of ClaimResult or None, optional
        Already evaluated claims; None (default) evaluates the ledger ``decel.claims``
        (only the claims of ``chapter``, if given).

    Returns
    -------
    ClaimsTable
        The rows kept, in their given order.

    Examples
    --------
    >>> t = claims_table("contact")
    >>> t.counts()["reproduced"] >= 1
    True
    """
    if results is None:

        results = claims.evaluate(chapter)
    elif chapter is not None:
        results = [r for r in results if r.chapter == chapter]
    return ClaimsTable(tuple(results))
