"""Figures and claim rendering of the introduction and the reproduction report.

The schematic of the decelerator (:func:`schematic`, :func:`zigzag`) is in
:mod:`decel.figures.intro_schematic`; the first drop in each variant, the status bars and
the claims grouped by chapter (:func:`first_drop`, :func:`status_bars`,
:func:`claims_by_chapter`) in :mod:`decel.figures.intro_report`. This face exports both.
"""

from __future__ import annotations

from decel.figures.intro_report import (
    CHAPTER_PAGES,
    ClaimsByChapter,
    claims_by_chapter,
    first_drop,
    status_bars,
)
from decel.figures.intro_schematic import (
    schematic,
    zigzag,
)

__all__ = [
    "schematic",
    "zigzag",
    "first_drop",
    "status_bars",
    "claims_by_chapter",
    "ClaimsByChapter",
    "CHAPTER_PAGES",
]
