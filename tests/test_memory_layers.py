"""The memory package is layered: records/lexical/retrieval at the bottom, the collection above them, the operations
on a collection above that, ``MemoryStore`` on top. Read from the source with ``ast`` (no import needed), so an import
inside a function or under ``TYPE_CHECKING`` counts like any other."""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = "robochar.memory"
MEMORY_DIR = Path(__file__).resolve().parents[1] / "robochar" / "memory"


def module_name(path: Path) -> str:
    return PACKAGE if path.name == "__init__.py" else f"{PACKAGE}.{path.stem}"


def imports(path: Path) -> list[tuple[str, list[str]]]:
    """(module, names) of every import statement in a file, anywhere in it; relative imports made absolute."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(alias.name, []) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                parent = PACKAGE.rsplit(".", node.level - 1)[0] if node.level > 1 else PACKAGE
                base = f"{parent}.{base}" if base else parent
            out.append((base, [alias.name for alias in node.names]))
    return out


def graph(directory: Path = MEMORY_DIR) -> dict[str, set[str]]:
    """Module -> the modules of the package it imports (``from robochar.memory import x`` counts as importing the
    submodule ``x`` when there is one, else the package itself)."""
    files = {module_name(p): p for p in sorted(directory.glob("*.py"))}
    edges: dict[str, set[str]] = {m: set() for m in files}
    for mod, path in files.items():
        for target, names in imports(path):
            if target not in files:
                continue
            subs = [f"{target}.{n}" for n in names if f"{target}.{n}" in files]
            if target == PACKAGE and subs:
                edges[mod].update(subs)
                if len(subs) < len(names):  # also names defined by the package's __init__
                    edges[mod].add(PACKAGE)
            else:
                edges[mod].add(target)
        edges[mod].discard(mod)
    return edges


def cycles(edges: dict[str, set[str]]) -> list[list[str]]:
    """Every cycle found by a depth-first search (each as the path that closes it)."""
    found, state = [], {}

    def visit(node: str, path: list[str]) -> None:
        state[node] = "open"
        for nxt in sorted(edges.get(node, ())):
            if state.get(nxt) == "open":
                found.append(path[path.index(nxt):] + [nxt])
            elif nxt not in state:
                visit(nxt, path + [nxt])
        state[node] = "done"

    for start in sorted(edges):
        if start not in state:
            visit(start, [start])
    return found


def private_imports(directory: Path = MEMORY_DIR) -> list[str]:
    """``from robochar.X import _name`` in a memory module (a private name of another module)."""
    bad = []
    for path in sorted(directory.glob("*.py")):
        for target, names in imports(path):
            if target.split(".")[0] != "robochar":
                continue
            bad += [f"{path.name}: from {target} import {n}" for n in names
                    if n.startswith("_") and not n.startswith("__")]
    return bad


def private_attribute_use(directory: Path = MEMORY_DIR) -> list[str]:
    """``obj._name`` where ``obj`` is not ``self`` or ``cls``: reaching into another object's privates."""
    bad = []
    for path in sorted(directory.glob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        for node in ast.walk(tree):
            if (isinstance(node, ast.Attribute) and node.attr.startswith("_") and not node.attr.startswith("__")
                    and not (isinstance(node.value, ast.Name) and node.value.id in ("self", "cls"))):
                bad.append(f"{path.name}:{node.lineno}: .{node.attr}")
    return bad


def test_the_memory_package_has_no_import_cycle():
    edges = graph()
    assert {"robochar.memory.store", "robochar.memory.collection", "robochar.memory.recall"} <= set(edges)
    assert edges["robochar.memory.store"] >= {"robochar.memory.collection", "robochar.memory.recall"}
    assert cycles(edges) == []


def test_only_the_package_imports_the_store_facade():
    importers = sorted(m for m, targets in graph().items() if "robochar.memory.store" in targets)
    assert importers == [PACKAGE]


def test_no_module_imports_a_private_name():
    assert private_imports() == []


def test_no_module_reaches_into_another_objects_private_attributes():
    assert private_attribute_use() == []


def test_the_checks_find_what_they_look_for(tmp_path):
    """The walker itself: a cycle through a function-level import and a private import are both found."""
    (tmp_path / "a.py").write_text("from robochar.memory.b import helper\n")
    (tmp_path / "b.py").write_text("def helper():\n    from robochar.memory.a import _secret\n    return x._y\n")
    edges = graph(tmp_path)
    assert edges == {"robochar.memory.a": {"robochar.memory.b"}, "robochar.memory.b": {"robochar.memory.a"}}
    assert cycles(edges) == [["robochar.memory.a", "robochar.memory.b", "robochar.memory.a"]]
    assert private_imports(tmp_path) == ["b.py: from robochar.memory.a import _secret"]
    assert private_attribute_use(tmp_path) == ["b.py:3: ._y"]
