"""The package declares what it imports (issue 22: ``pip install .`` must give a package that
runs): every third-party module imported by a module of ``decel`` is a dependency of
``pyproject.toml`` (``decel.bench``'s extra ones in its ``bench`` extra), and each declared
dependency is imported somewhere, so the list cannot rot either way."""

from __future__ import annotations

import ast
import re
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: import name -> distribution name, where they differ
DISTRIBUTION = {"PIL": "pillow", "yaml": "pyyaml"}


def _third_party_imports(path: Path) -> set[str]:
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf8"))):
        if isinstance(node, ast.Import):
            found |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
            found.add(node.module.split(".")[0])
    return {DISTRIBUTION.get(m, m).lower() for m in found
            if m != "decel" and m not in sys.stdlib_module_names and m != "__future__"}


def _names(requirements: list[str]) -> set[str]:
    return {re.split(r"[<>=!~\[; ]", r, maxsplit=1)[0].lower() for r in requirements}


def test_pyproject_declares_every_runtime_import():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf8"))["project"]
    core = _names(project["dependencies"])
    bench = _names(project["optional-dependencies"]["bench"])
    modules = [p for p in (ROOT / "decel").rglob("*.py")]
    used = set().union(*(_third_party_imports(p) for p in modules if p.name != "bench.py"))
    used_bench = _third_party_imports(ROOT / "decel" / "bench.py")
    assert used <= core, f"imported by decel but not declared: {sorted(used - core)}"
    assert used_bench <= core | bench, f"decel.bench needs {sorted(used_bench - core - bench)}"
    assert core <= used, f"declared but never imported: {sorted(core - used)}"
    assert bench <= used_bench - core, sorted(bench - used_bench)


def test_licences_citation_and_changelog_name_one_version():
    """Issue 22, item 6: a licence for the code (MIT, as pyproject declares) and for the text
    (CC BY 4.0), a CITATION.cff, a how-to-cite page and a changelog, all with the package's
    version."""
    root = ROOT
    meta = tomllib.loads((root / "pyproject.toml").read_text())["project"]
    version = meta["version"]
    assert meta["license"]["text"] == "MIT"
    assert "MIT License" in (root / "LICENSE").read_text()
    assert "CC BY 4.0" in (root / "LICENSE-text.md").read_text()
    cff = (root / "CITATION.cff").read_text()
    assert re.search(rf'^version: "{re.escape(version)}"$', cff, re.M)
    assert "license: MIT" in cff
    cite = (root / "book" / "cite.md").read_text()
    assert f"version {version}" in cite and f"`decel` {version}" in cite
    assert f"## {version}" in (root / "CHANGELOG.md").read_text()
