"""Check the package's import graph: no cycles, no imports of another module's private names.

Every module's imports are read with :mod:`ast` (so nothing is imported): top-level ones, the ones inside
functions and the ones under ``if TYPE_CHECKING:``. A cycle counts whatever kind of import closes it, since a
function-level import that closes a circle only hides it from the interpreter, not from the reader.

Floors inside a package: a subpackage whose ``__init__.py`` sets ``MAY_IMPORT = ("a", "b")`` may import, of its
parent package, only the sibling packages or modules named there (and itself); an import of any other sibling, or
of the parent package's own ``__init__``, goes up a floor and is reported (``robochar.experiments``'s world,
judging, running and results are such floors).

Run as ``python -m robochar.tools.layers [PACKAGE_DIR]``; it prints every cycle (one per strongly connected
component, with one concrete path through it), every ``from m import _name`` of a module other than the
importer's own and every import up a floor, and exits 1 when it found any.
"""

from __future__ import annotations

import argparse
import ast
import dataclasses
import sys
from pathlib import Path



@dataclasses.dataclass(frozen=True)
class PrivateImport:
    """An import of another module's underscore-private name.

    Attributes:
        importer: Dotted name of the importing module.
        module: Dotted name of the module the name is taken from.
        name: The private name.
        line: Line number of the import in the importer.
    """

    importer: str
    module: str
    name: str
    line: int

    def __str__(self) -> str:
        return f"{self.importer}:{self.line} imports private {self.module}.{self.name}"


@dataclasses.dataclass(frozen=True)
class Cycle:
    """One circle of imports: a strongly connected component of the import graph.

    Attributes:
        path: A shortest cycle through the component's first module, first module repeated at the end.
        others: The component's modules not on ``path``.
    """

    path: tuple[str, ...]
    others: tuple[str, ...] = ()

    @property
    def modules(self) -> set[str]:
        """Every module of the component."""
        return set(self.path) | set(self.others)

    def __str__(self) -> str:
        text = "cycle: " + " -> ".join(self.path)
        return text + (f" (same circle: {', '.join(self.others)})" if self.others else "")


@dataclasses.dataclass(frozen=True)
class UpwardImport:
    """An import from a floored package (one with ``MAY_IMPORT``) of a sibling it may not import.

    Attributes:
        importer: Dotted name of the importing module.
        module: Dotted name of the module imported.
        floor: The importer's floored package.
        line: Line number of the import in the importer.
    """

    importer: str
    module: str
    floor: str
    line: int

    def __str__(self) -> str:
        return f"{self.importer}:{self.line} imports {self.module}, above its floor {self.floor}"


@dataclasses.dataclass
class Report:
    """What :func:`check` found.

    Attributes:
        cycles: One per strongly connected component of the import graph.
        private: Imports of other modules' private names.
        upward: Imports up a floor (:func:`upward_imports`).
    """

    cycles: list[Cycle]
    private: list[PrivateImport]
    upward: list[UpwardImport] = dataclasses.field(default_factory=list)

    @property
    def ok(self) -> bool:
        """Whether nothing was found."""
        return not self.cycles and not self.private and not self.upward


def module_name(path: Path, root: Path) -> str:
    """Dotted module name of ``path`` inside the package directory ``root``.

    Args:
        path: A ``.py`` file under ``root``.
        root: The package's top directory (its name is the first part of the dotted name).

    Returns:
        The dotted name; a package's ``__init__.py`` is named after the package.
    """
    parts = list(path.relative_to(root.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _resolve(importer: str, is_package: bool, node: ast.ImportFrom) -> str:
    """Absolute module named by a ``from ... import`` (relative imports resolved against the importer)."""
    if not node.level:
        return node.module or ""
    base = importer.split(".")
    if not is_package:
        base = base[:-1]
    base = base[: len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def _is_private(name: str) -> bool:
    """Whether ``name`` is underscore-private (one leading underscore; dunders are not private)."""
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def _owner(name: str, modules: set[str]) -> str | None:
    """The longest known module that ``name`` is or lies inside."""
    while name:
        if name in modules:
            return name
        name = name.rpartition(".")[0]
    return None


def read_imports(root: Path) -> tuple[dict[str, dict[str, int]], list[PrivateImport]]:
    """Build the import graph of the package at ``root``.

    Args:
        root: The package directory (holding ``__init__.py``).

    Returns:
        The graph (``graph[a][b]`` is the first line where module ``a`` imports from module ``b``) and the
        private-name imports.
    """
    files = {module_name(p, root): p for p in sorted(root.rglob("*.py"))}
    modules = set(files)
    graph: dict[str, dict[str, int]] = {name: {} for name in files}
    private: list[PrivateImport] = []
    for importer, path in files.items():
        is_package = path.name == "__init__.py"
        tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
        aliases: dict[str, str] = {}  # local name -> package module it is bound to
        for node in ast.walk(tree):
            targets: list[str] = []
            if isinstance(node, ast.Import):
                for alias in node.names:
                    targets.append(alias.name)
                    if alias.asname and alias.name in modules:
                        aliases[alias.asname] = alias.name
            elif isinstance(node, ast.ImportFrom):
                source = _resolve(importer, is_package, node)
                for alias in node.names:
                    full = f"{source}.{alias.name}"
                    if full in modules:  # `from pkg import submodule`
                        targets.append(full)
                        aliases[alias.asname or alias.name] = full
                        continue
                    targets.append(source)
                    owner = _owner(source, modules)
                    if _is_private(alias.name) and owner is not None and owner != importer:
                        private.append(PrivateImport(importer, owner, alias.name, node.lineno))
            for target in targets:
                owner = _owner(target, modules)
                if owner is not None and owner != importer:
                    graph[importer].setdefault(owner, node.lineno)
        for node in ast.walk(tree):  # `mod._name` through a module bound by an import above
            if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and _is_private(node.attr)
                    and aliases.get(node.value.id, importer) != importer):
                private.append(PrivateImport(importer, aliases[node.value.id], node.attr, node.lineno))
    return graph, private


def strongly_connected(graph: dict[str, dict[str, int]]) -> list[set[str]]:
    """Strongly connected components (Tarjan's algorithm, iterative).

    Args:
        graph: Adjacency mapping, every target also a key.

    Returns:
        The components, each a set of nodes.
    """
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    components: list[set[str]] = []
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, successors = work[-1]
            for succ in successors:
                if succ not in index:
                    index[succ] = low[succ] = len(index)
                    stack.append(succ)
                    on_stack.add(succ)
                    work.append((succ, iter(sorted(graph[succ]))))
                    break
                if succ in on_stack:
                    low[node] = min(low[node], index[succ])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[node])
                if low[node] == index[node]:
                    component = set()
                    while True:
                        member = stack.pop()
                        on_stack.discard(member)
                        component.add(member)
                        if member == node:
                            break
                    components.append(component)
    return components


def _path(graph: dict[str, dict[str, int]], component: set[str], start: str) -> list[str]:
    """A shortest cycle through ``start`` inside ``component`` (breadth-first)."""
    parent: dict[str, str] = {}
    frontier = [start]
    while frontier:
        following = []
        for node in frontier:
            for succ in sorted(graph[node]):
                if succ not in component:
                    continue
                if succ == start:
                    path = [node]
                    while path[-1] != start:
                        path.append(parent[path[-1]])
                    return path[::-1] + [start]
                if succ not in parent:
                    parent[succ] = node
                    following.append(succ)
        frontier = following
    raise AssertionError(f"{start} is on no cycle")  # cannot happen inside a component of two or more


def find_cycles(graph: dict[str, dict[str, int]]) -> list[Cycle]:
    """One cycle per strongly connected component of more than one module.

    Args:
        graph: An import graph from :func:`read_imports`.

    Returns:
        The cycles, sorted by path.
    """
    cycles = []
    for component in strongly_connected(graph):
        if len(component) < 2:
            continue
        path = _path(graph, component, min(component))
        cycles.append(Cycle(tuple(path), tuple(sorted(component - set(path)))))
    return sorted(cycles, key=lambda cycle: cycle.path)


def floors(root: Path) -> dict[str, tuple[str, ...]]:
    """The floored packages under ``root``: dotted name -> the sibling names its ``MAY_IMPORT`` allows.

    Args:
        root: The package directory.

    Returns:
        One entry per ``__init__.py`` that assigns a literal tuple to ``MAY_IMPORT``.
    """
    out = {}
    for init in sorted(root.rglob("__init__.py")):
        for node in ast.parse(init.read_text(encoding="utf-8"), str(init)).body:
            target = node.target if isinstance(node, ast.AnnAssign) else (
                node.targets[0] if isinstance(node, ast.Assign) and len(node.targets) == 1 else None)
            if isinstance(target, ast.Name) and target.id == "MAY_IMPORT" and node.value is not None:
                out[module_name(init, root)] = tuple(ast.literal_eval(node.value))
    return out


def upward_imports(graph: dict[str, dict[str, int]], floored: dict[str, tuple[str, ...]]) -> list[UpwardImport]:
    """Imports from a floored package of its parent's ``__init__`` or of a sibling not in its ``MAY_IMPORT``.

    Args:
        graph: An import graph from :func:`read_imports`.
        floored: :func:`floors`.

    Returns:
        The imports up a floor, by importer and line.
    """
    out = []
    for floor, may in floored.items():
        parent = floor.rpartition(".")[0]
        allowed = {floor} | {f"{parent}.{name}" for name in may}
        for importer, targets in graph.items():
            if importer != floor and not importer.startswith(floor + "."):
                continue
            for target, line in targets.items():
                if target == parent:
                    out.append(UpwardImport(importer, target, floor, line))
                    continue
                if not target.startswith(parent + "."):
                    continue
                sibling = ".".join(target.split(".")[: parent.count(".") + 2])
                if sibling not in allowed:
                    out.append(UpwardImport(importer, target, floor, line))
    return sorted(out, key=lambda u: (u.importer, u.line, u.module))


def check(root: Path) -> Report:
    """Check the package at ``root``.

    Args:
        root: The package directory.

    Returns:
        The cycles, private imports and imports up a floor found.
    """
    graph, private = read_imports(root)
    return Report(find_cycles(graph), sorted(private, key=lambda p: (p.importer, p.line, p.name)),
                  upward_imports(graph, floors(root)))


def main(argv: list[str] | None = None) -> int:
    """Print what :func:`check` finds; return 1 if anything.

    Args:
        argv: Command-line arguments (default ``sys.argv[1:]``).

    Returns:
        The exit status.
    """
    parser = argparse.ArgumentParser(prog="python -m robochar.tools.layers", description=__doc__.splitlines()[0])
    parser.add_argument("package", nargs="?", type=Path, default=Path(__file__).resolve().parents[1],
                        help="package directory (default: robochar)")
    args = parser.parse_args(argv)
    report = check(args.package.resolve())
    for cycle in report.cycles:
        print(cycle)
    for item in report.private:
        print(item)
    for item in report.upward:
        print(item)
    if report.ok:
        print(f"{args.package.name}: no import cycles, no private imports, no imports up a floor")
    return 0 if report.ok else 1


if __name__ == "__main__":
    sys.exit(main())
