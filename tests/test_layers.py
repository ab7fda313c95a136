"""The package's architecture: layers, one direction of imports, faces that export public names.

Every module of ``decel`` is read as source (nothing is imported) and each of its imports of
another ``decel`` module is checked against the layer order of ``decel/__init__.py``: a module
may import from its own layer or a lower one, never from a higher one. The tests also fail on a
package face that re-exports a private name, on an import hidden inside a function, and on a
registry of module names resolved by ``importlib``.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent / "decel"

#: layer of each top-level part of the package, lowest first (see decel/__init__.py)
LAYERS = {
    "decel._validate": 0, "decel._jit": 0, "decel.constants": 0, "decel.chapters": 0,
    "decel.shell": 1, "decel.contact": 1, "decel.springs": 1, "decel.exact": 1,
    "decel.symbolic": 1,
    "decel.model": 2,
    "decel.solvers": 3,
    "decel.analysis": 4, "decel.fit": 4, "decel.design": 4, "decel.cushions": 4,
    "decel.paper": 5,
    "decel.figures": 6, "decel.exercises": 6, "decel.widgets": 6,
    "decel.bench": 7,
    "decel": 8,
}


def _module_name(path: Path) -> str:
    parts = path.relative_to(ROOT.parent).with_suffix("").parts
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


MODULES = {_module_name(p): p for p in sorted(ROOT.rglob("*.py"))}


def layer(module: str) -> int:
    """Layer of ``module``: that of its longest prefix in :data:`LAYERS`."""
    parts = module.split(".")
    for n in range(len(parts), 0, -1):
        key = ".".join(parts[:n])
        if key in LAYERS:
            return LAYERS[key]
    raise KeyError(f"{module}: in no layer; add its part to LAYERS")


def imports_of(module: str) -> list[tuple[int, str]]:
    """``(line, imported decel module)`` for every import in ``module``'s source."""
    tree = ast.parse(MODULES[module].read_text())
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names if a.name.split(".")[0] == "decel"]
        elif isinstance(node, ast.ImportFrom) and node.module:
            if node.level:
                raise AssertionError(f"{module}:{node.lineno}: relative import; write it in full")
            if node.module.split(".")[0] != "decel":
                continue
            for a in node.names:
                sub = f"{node.module}.{a.name}"
                out.append((node.lineno, sub if sub in MODULES else node.module))
    return out


def test_every_module_has_a_layer():
    for m in MODULES:
        layer(m)


def test_layer_rule_catches_an_upward_import():
    """The check itself: the physics importing the model would be an upward import."""
    assert layer("decel.model.equations") > layer("decel.springs.static")
    assert layer("decel.paper.claims.concrete") > layer("decel.analysis.phases")
    assert layer("decel.figures.style") > layer("decel.paper.ledger")


@pytest.mark.parametrize("module", sorted(MODULES))
def test_imports_run_down_the_layers(module):
    bad = [f"line {ln}: {module} (layer {layer(module)}) imports {target} "
           f"(layer {layer(target)})"
           for ln, target in imports_of(module) if layer(target) > layer(module)]
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("module", sorted(MODULES))
def test_no_import_hidden_in_a_function(module):
    tree = ast.parse(MODULES[module].read_text())
    hidden = []
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            hidden += [sub.lineno for sub in ast.walk(node)
                       if isinstance(sub, (ast.Import, ast.ImportFrom))]
    assert not hidden, f"{module}: imports inside functions at lines {sorted(set(hidden))}"


@pytest.mark.parametrize("module", sorted(MODULES))
def test_no_importlib_registry(module):
    assert "importlib" not in MODULES[module].read_text(), f"{module}: use plain imports"


FACES = sorted(m for m, p in MODULES.items() if p.name == "__init__.py")


@pytest.mark.parametrize("module", FACES)
def test_faces_export_public_names_only(module):
    tree = ast.parse(MODULES[module].read_text())
    private = []
    for node in tree.body:
        if isinstance(node, ast.ImportFrom):
            private += [a.name for a in node.names if a.name.startswith("_")
                        and a.name != "_validate"]
        if isinstance(node, ast.Assign) and any(getattr(t, "id", "") == "__all__"
                                                for t in node.targets):
            private += [e.value for e in node.value.elts if e.value.startswith("_")]
    assert not private, f"{module} re-exports private names {private}"


def test_no_module_re_exports_private_names():
    """No ``# noqa: F401`` import of a private name anywhere (re-exports 'as before')."""
    offenders = []
    for m, p in MODULES.items():
        for ln, line in enumerate(p.read_text().splitlines(), 1):
            if "noqa: F401" in line:
                offenders.append(f"{m}:{ln}: {line.strip()}")
    assert not offenders, "\n".join(offenders)
