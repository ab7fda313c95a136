"""The public API documents its contract: numpydoc ``Parameters`` / ``Returns`` sections.

``tools/docstring_audit.py`` lists every public function and class (a name in a module's
``__all__``) whose docstring lacks a ``Parameters`` section (when it takes arguments), a
``Returns`` section (when it returns a value) or, for a class, ``Parameters``/``Attributes``.
"""

from __future__ import annotations

import importlib.util
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
_SPEC = importlib.util.spec_from_file_location("docstring_audit",
                                               ROOT / "tools" / "docstring_audit.py")
audit = importlib.util.module_from_spec(_SPEC)
_SPEC.loader.exec_module(audit)


def test_every_public_name_has_numpydoc_sections():
    missing = [f"{p.relative_to(ROOT)}: {row}" for p in sorted(audit.ROOT.rglob("*.py"))
               for row in audit.missing(p)]
    assert not missing, "\n".join(missing)


def test_the_audit_finds_a_missing_section(tmp_path):
    """The check itself: a public function without sections is reported."""
    src = tmp_path / "mod.py"
    src.write_text(textwrap.dedent('''
        __all__ = ["f", "g"]

        def f(x):
            """Double x."""
            return 2 * x

        def g(x):
            """Double x.

            Parameters
            ----------
            x : float
                A number [-].

            Returns
            -------
            float
                Twice x [-].
            """
            return 2 * x
    '''))
    assert audit.missing(src) == ["f: Parameters, Returns"]
