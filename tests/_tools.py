"""System tools of the slow tiers (TeX Live for the PDF, Chromium for the browser tests).

They are installed before the tests, by the project's own scripts that the README's test
command runs first (``.ci/tex-deps``, ``.ci/browser-deps``); no test installs anything. When
one is missing, a test that needs it fails if ``CI`` is set (CI runs ``.ci/run`` with
``CI=true``: a run that silently skipped the PDF or the browser would pass without them) and
is skipped otherwise, the message naming the install command either way.
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Sequence

import pytest


def on_ci() -> bool:
    """Whether the tests run under CI (the environment variable ``CI`` set and not false)."""
    return os.environ.get("CI", "").strip().lower() not in ("", "0", "false", "no")


def require_tools(tools: Sequence[str], installer: str) -> None:
    """Fail (under CI) or skip (elsewhere) unless every program of ``tools`` is on PATH.

    Parameters
    ----------
    tools : sequence of str
        Program names looked up with :func:`shutil.which`.
    installer : str
        The project's install script that provides them (e.g. ``".ci/tex-deps"``).
    """
    missing = [t for t in tools if shutil.which(t) is None]
    if not missing:
        return
    message = (f"{', '.join(missing)} missing: install with `bash {installer}` (the README's "
               f"test command runs it first)")
    if on_ci():
        pytest.fail(message)
    pytest.skip(message)
