"""The import contract: each layer imports only the layers after it, and nothing cycles.

    cli → studies → simulation → scenario → network → model
                                        paper → model;  maintenance (pure, alone)

Every import counts, function-level ones included (a deferred import hides a cycle, it
doesn't remove it).  SUMO's Python modules have one importer each: sumolib the network
layer, libsumo and traci the simulation layer.  ``errors``, ``_moved`` and ``stops`` sit
below all.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1] / "sumo_mobility"
NAME = "sumo_mobility"

#: the layers from the top; a layer may import itself and any layer after it in its list
MAY_IMPORT = {
    "cli": {"cli", "studies", "simulation", "scenario", "network", "model", "paper",
            "maintenance"},
    "studies": {"studies", "simulation", "scenario", "network", "model", "maintenance"},
    "simulation": {"simulation", "scenario", "network", "model"},
    "scenario": {"scenario", "network", "model"},
    "network": {"network"},
    "model": {"model"},
    "paper": {"paper", "model"},
    "maintenance": {"maintenance"},
}
BASE = {"errors", "_moved", "stops"}  # below every layer: may be imported from anywhere
#: third-party modules with one owning layer
OWNERS = {"sumolib": "network", "libsumo": "simulation", "traci": "simulation"}
#: the package root (``sumo_mobility/__init__.py``) is the public API: it may import any layer
ROOT = "__init__"


def _modules() -> dict[str, Path]:
    out = {}
    for path in sorted(PKG.rglob("*.py")):
        parts = path.relative_to(PKG).with_suffix("").parts
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join((NAME,) + parts)] = path
    return out


def _type_only(tree: ast.AST) -> set[int]:
    """The ids of import nodes under ``if TYPE_CHECKING:``: they never run."""
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and getattr(node.test, "id", None) == "TYPE_CHECKING":
            out |= {id(n) for stmt in node.body for n in ast.walk(stmt)}
    return out


def _imports(module: str, path: Path, runtime_only: bool = False) -> list[tuple[str, int]]:
    """Every module ``module`` imports (absolute names), with its line; ``runtime_only``
    leaves out the imports under ``if TYPE_CHECKING:``."""
    is_pkg = path.name == "__init__.py"
    package = module if is_pkg else module.rpartition(".")[0]
    found = []
    tree = ast.parse(path.read_text(), str(path))
    skip = _type_only(tree) if runtime_only else set()
    for node in ast.walk(tree):
        if id(node) in skip:
            continue
        if isinstance(node, ast.Import):
            found += [(a.name, node.lineno) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[:len(base) - node.level + 1]
                head = ".".join(base + ([node.module] if node.module else []))
            else:
                head = node.module
            if node.module:  # `from .. import x` names x, not the package it is in
                found.append((head, node.lineno))
            # `from . import x` imports the module x when x is one
            found += [(f"{head}.{a.name}", node.lineno) for a in node.names]
    return found


def _layer(module: str) -> str | None:
    parts = module.split(".")
    if parts[0] != NAME:
        return None
    return parts[1] if len(parts) > 1 else ROOT


def _graph() -> dict[str, set[str]]:
    """Module → the modules it imports when it runs (type-only imports left out: a result
    type named in a report's annotations is not a dependency at run time)."""
    mods = _modules()
    return {m: {name for name, _ in _imports(m, p, runtime_only=True)
                if name in mods and name != m}
            for m, p in mods.items()}


def test_every_module_is_in_a_layer():
    layers = {_layer(m) for m in _modules()}
    assert layers <= set(MAY_IMPORT) | BASE | {ROOT}, layers - set(MAY_IMPORT) - BASE


def test_no_layer_imports_upward():
    mods = _modules()
    bad = []
    for m, p in mods.items():
        own = _layer(m)
        if own in BASE or own == ROOT:
            continue
        for name, line in _imports(m, p):
            other = _layer(name)
            if other is None or other in BASE:
                continue
            if other == ROOT:
                bad.append(f"{p.relative_to(PKG.parent)}:{line}: {own} imports the package "
                           f"root ({name}); import the layer's module instead")
            elif other not in MAY_IMPORT[own]:
                bad.append(f"{p.relative_to(PKG.parent)}:{line}: {own} imports {other} "
                           f"({name})")
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("third_party,owner", sorted(OWNERS.items()))
def test_sumo_modules_have_one_importer(third_party, owner):
    bad = [f"{p.relative_to(PKG.parent)}:{line}"
           for m, p in _modules().items() for name, line in _imports(m, p)
           if name.split(".")[0] == third_party and _layer(m) != owner]
    assert not bad, f"{third_party} imported outside the {owner} layer: {bad}"


def test_no_import_cycles():
    """No module reaches itself through the imports of others (deferred ones count)."""
    graph = _graph()
    # a package's __init__ re-exporting its own modules is not a cycle of concepts
    for m in graph:
        graph[m] = {d for d in graph[m] if not (m.startswith(d + ".") and d in graph)}
    state: dict[str, int] = {}
    stack: list[str] = []
    cycles = []

    def visit(m: str) -> None:
        state[m] = 1
        stack.append(m)
        for d in sorted(graph[m]):
            if state.get(d) == 1:
                cycles.append(stack[stack.index(d):] + [d])
            elif d not in state:
                visit(d)
        stack.pop()
        state[m] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m)
    assert not cycles, "\n".join(" → ".join(c) for c in cycles)


def test_the_contract_can_fail(tmp_path):
    """The checker finds an upward import, a function-level one included."""
    src = "def f():\n    from ..studies import batch\n"
    path = tmp_path / "mod.py"
    path.write_text(src)
    names = [n for n, _ in _imports(f"{NAME}.model.mod", path)]
    assert f"{NAME}.studies.batch" in names
    assert _layer(f"{NAME}.studies.batch") not in MAY_IMPORT["model"]
