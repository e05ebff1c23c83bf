"""List the functions, classes and methods of the package that nothing calls.

A definition counts as used when its name occurs in code outside its own definition: as a name, an attribute, an
imported name, or a part of a dotted string (``"robochar.util.kernel.QuietShutdownKernelManager"``), in the
package, the tools, the benchmarks, the notebooks' code cells, the Makefile, CI and the data and config files.
Docstrings and comments do not count. Not listed, because the framework calls them: methods that override a method
of a base class (LangChain's ``_get_ls_params``, pydantic's ``model_post_init``, importlib's ``create_module``),
IPython's display hooks, and definitions under a decorator that registers them (validators, properties, caches).

Two lists: **unused** (nothing calls it, not even a test: remove it) and **tests only** (only tests call it; keep it
when it is documented API, say so in its docstring or in docs/).

Run as ``python -m robochar.tools.unused [ROOT]``; exits 1 when something is unused.
"""

from __future__ import annotations

import argparse
import ast
import collections
import importlib
import json
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

#: Decorators whose functions a framework calls by registration.
REGISTERING = re.compile(r"validator|property|setter|cache|default|observe|override|hookimpl|register|fixture")
#: Method names that a protocol calls (IPython's rich display, importlib's loaders).
PROTOCOL_METHODS = frozenset({"_ipython_display_", "_repr_html_", "_repr_mimebundle_", "_repr_markdown_",
                              "exec_module", "create_module"})
SKIP = re.compile(r"^(build/|data/recorded/|data/adaptation/runs/)|/runs/")
DOTTED = re.compile(r"[\w.:]+")


@dataclass(frozen=True)
class Definition:
    """A top-level function or class, or a method, of a package module.

    Attributes:
        path: The file, relative to the root.
        line: Its line.
        name: ``function``, ``Class`` or ``Class.method``.
    """

    path: str
    line: int
    name: str

    def __str__(self) -> str:
        return f"{self.path}:{self.line} {self.name}"


def tracked_files(root: Path) -> list[str]:
    """The files git tracks under ``root`` and the untracked ones it does not ignore."""
    out = subprocess.run(["git", "-C", str(root), "ls-files", "-co", "--exclude-standard"], capture_output=True,
                         text=True, check=True).stdout.split()
    return [f for f in out if not SKIP.search(f) and (root / f).is_file()]


def code_text(path: Path) -> str:
    """A file's Python code: a notebook's code cells without shell and magic lines, else the file."""
    if path.suffix != ".ipynb":
        return path.read_text(encoding="utf-8")
    cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
    lines = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "code").splitlines()
    return "\n".join(line for line in lines if not line.lstrip().startswith(("%", "!")))


def names_used(tree: ast.AST) -> collections.Counter:
    """Every name the code uses: names, attributes, imported names and the parts of dotted strings."""
    used: collections.Counter = collections.Counter()
    for node in ast.walk(tree):
        if isinstance(node, ast.Name):
            used[node.id] += 1
        elif isinstance(node, ast.Attribute):
            used[node.attr] += 1
        elif isinstance(node, ast.alias):
            used[node.name.split(".")[-1]] += 1
            used[(node.asname or node.name).split(".")[-1]] += 1
        elif isinstance(node, ast.Constant) and isinstance(node.value, str) and len(node.value) < 200 \
                and DOTTED.fullmatch(node.value):
            used.update(re.split(r"[.:]", node.value))
    return used


def _module_of(path: str) -> str:
    return path[:-3].replace("/", ".").removesuffix(".__init__")


def overrides(definition: Definition) -> bool:
    """Whether a method overrides one of a base class (the framework calls it)."""
    cls_name, _, method = definition.name.partition(".")
    if not method:
        return False
    try:
        cls = getattr(importlib.import_module(_module_of(definition.path)), cls_name)
    except Exception:  # noqa: BLE001 - a module that does not import is reported, not hidden
        return False
    return any(method in vars(base) for base in cls.__mro__[1:])


def definitions(path: str, tree: ast.Module) -> list[Definition]:
    """The module's top-level functions and classes and its classes' methods (dunders and registered ones left out)."""
    out = []

    def registered(node) -> bool:
        return any(REGISTERING.search(ast.unparse(d)) for d in getattr(node, "decorator_list", []))

    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)) and not registered(node):
            out.append(Definition(path, node.lineno, node.name))
        if isinstance(node, ast.ClassDef):
            for item in node.body:
                if (isinstance(item, (ast.FunctionDef, ast.AsyncFunctionDef)) and not item.name.startswith("__")
                        and item.name not in PROTOCOL_METHODS and not registered(item)):
                    out.append(Definition(path, item.lineno, f"{node.name}.{item.name}"))
    return out


def find(root: Path, package: str = "robochar") -> tuple[list[Definition], list[Definition]]:
    """The package's unused definitions and those only tests use.

    Args:
        root: The checkout (holding ``package/``, ``tests/``, ``notebooks/``, ...).
        package: The package's folder name.

    Returns:
        ``(unused, tests_only)``, each sorted by file and line.
    """
    used: collections.Counter = collections.Counter()
    in_tests: collections.Counter = collections.Counter()
    defs: list[Definition] = []
    for f in tracked_files(root):
        path = root / f
        if path.suffix == ".py" and f.startswith("notebooks/") and path.with_suffix(".ipynb").is_file():
            continue  # a notebook's paired script: the notebook is read
        if path.suffix in (".py", ".ipynb"):
            try:
                tree = ast.parse(code_text(path))
            except SyntaxError:
                continue
            (in_tests if f.startswith("tests/") else used).update(names_used(tree))
            if f.startswith(package + "/") and path.suffix == ".py":
                defs.extend(definitions(f, tree))
        elif path.suffix in (".yaml", ".yml", ".toml", ".cfg") or f in ("Makefile", ".ci/run"):
            used.update(re.findall(r"[A-Za-z_]\w*", path.read_text(encoding="utf-8", errors="replace")))
    unused, tests_only = [], []
    for d in defs:
        short = d.name.split(".")[-1]
        if short == "main" or used[short] or overrides(d):
            continue
        (tests_only if in_tests[short] else unused).append(d)
    return unused, tests_only


def main(argv: list[str] | None = None) -> int:
    """Print both lists; return 1 if something is unused."""
    parser = argparse.ArgumentParser(prog="python -m robochar.tools.unused", description=__doc__.splitlines()[0])
    parser.add_argument("root", nargs="?", type=Path, default=Path(__file__).resolve().parents[2])
    args = parser.parse_args(argv)
    sys.path.insert(0, str(args.root))
    unused, tests_only = find(args.root.resolve())
    for d in unused:
        print(f"unused: {d}")
    for d in tests_only:
        print(f"tests only: {d}")
    if not unused:
        print(f"nothing unused ({len(tests_only)} used by tests only)")
    return 1 if unused else 0


if __name__ == "__main__":
    sys.exit(main())
