"""List the public API of ``decel`` whose docstrings lack numpydoc sections.

``python tools/docstring_audit.py`` prints, per module, every name in ``__all__`` that is a
function, method or class defined there and whose docstring has no ``Parameters`` section
(when it takes arguments) or no ``Returns`` section (functions that return a value).
"""

from __future__ import annotations

import ast
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent / "decel"


def _all(tree: ast.Module) -> list[str]:
    for node in tree.body:
        if isinstance(node, ast.Assign) and any(getattr(t, "id", "") == "__all__"
                                                for t in node.targets):
            try:
                return [e.value for e in node.value.elts]
            except AttributeError:
                return []
    return []


def missing(path: Path) -> list[str]:
    """``name: what is missing`` for each public function or class of ``path``."""
    tree = ast.parse(path.read_text())
    public = set(_all(tree))
    out = []
    for node in tree.body:
        if not isinstance(node, (ast.FunctionDef, ast.ClassDef)) or node.name not in public:
            continue
        doc = ast.get_docstring(node) or ""
        if isinstance(node, ast.FunctionDef):
            args = [a.arg for a in node.args.args + node.args.kwonlyargs]
            need = []
            if args and "Parameters\n" not in doc:
                need.append("Parameters")
            returns = any(isinstance(n, ast.Return) and n.value is not None
                          for n in ast.walk(node))
            if returns and "Returns\n" not in doc and "Yields\n" not in doc:
                need.append("Returns")
            if need:
                out.append(f"{node.name}: {', '.join(need)}")
        elif "Parameters\n" not in doc and "Attributes\n" not in doc:
            out.append(f"{node.name} (class): Parameters or Attributes")
    return out


def main() -> int:
    total = 0
    for path in sorted(ROOT.rglob("*.py")):
        rows = missing(path)
        total += len(rows)
        for r in rows:
            print(f"{path.relative_to(ROOT.parent)}: {r}")
    print(f"{total} public names without numpydoc sections")
    return 0


if __name__ == "__main__":
    sys.exit(main())
