"""The package's import graph has no cycles and no imports of other modules' private names (robochar.tools.layers)."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

import robochar
from robochar.tools import layers

PACKAGE = Path(robochar.__file__).parent
MEMORY = "robochar.memory"


def _in_memory(cycle: layers.Cycle) -> bool:
    return all(m == MEMORY or m.startswith(MEMORY + ".") for m in cycle.modules)


@pytest.fixture(scope="module")
def report() -> layers.Report:
    return layers.check(PACKAGE)


def test_no_private_imports(report):
    assert [str(p) for p in report.private] == []


def test_no_import_cycles_outside_memory(report):
    assert [str(c) for c in report.cycles if not _in_memory(c)] == []


def test_no_import_cycles_in_memory(report):
    assert [str(c) for c in report.cycles if _in_memory(c)] == []


def _write(root: Path, files: dict[str, str]) -> Path:
    for name, text in files.items():
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(textwrap.dedent(text), encoding="utf-8")
    return root / "pkg"


def test_finds_function_level_type_checking_and_relative_cycles_and_private_names(tmp_path):
    pkg = _write(tmp_path, {
        "pkg/__init__.py": "from pkg.a import A\n",
        "pkg/a.py": """
            from typing import TYPE_CHECKING
            if TYPE_CHECKING:
                from pkg.b import B
            A = 1
            """,
        "pkg/b.py": """
            def f():
                from . import a
                return a._hidden
            B = 2
            """,
        "pkg/sub/__init__.py": "",
        "pkg/sub/c.py": "from ..d import _x\n",
        "pkg/d.py": "import pkg.sub.c as c\n_x = 1\n",
    })
    report = layers.check(pkg)
    assert [c.path for c in report.cycles] == [("pkg.a", "pkg.b", "pkg.a"), ("pkg.d", "pkg.sub.c", "pkg.d")]
    assert [str(p) for p in report.private] == [
        "pkg.b:4 imports private pkg.a._hidden", "pkg.sub.c:1 imports private pkg.d._x"]


def test_own_private_names_dunders_and_parent_package_are_allowed(tmp_path):
    pkg = _write(tmp_path, {
        "pkg/__init__.py": "__version__ = '1'\nfrom pkg.a import run\n",
        "pkg/a.py": "from pkg import __version__\nfrom pkg.b import helper\ndef run():\n    return _own()\ndef _own():\n    return 1\n",
        "pkg/b.py": "import os\nfrom os import _exit\ndef helper():\n    return os._exit\n",
    })
    report = layers.check(pkg)
    # pkg.a importing pkg's __init__, which imports pkg.a, is a real circle; nothing else is reported
    assert [c.path for c in report.cycles] == [("pkg", "pkg.a", "pkg")]
    assert report.private == []


def test_command_line_exit_status(tmp_path):
    clean = _write(tmp_path / "clean", {"pkg/__init__.py": "", "pkg/a.py": "from pkg.b import x\n", "pkg/b.py": "x = 1\n"})
    circle = _write(tmp_path / "circle", {"pkg/__init__.py": "", "pkg/a.py": "import pkg.b\n", "pkg/b.py": "import pkg.a\n"})
    run = lambda pkg: subprocess.run([sys.executable, "-m", "robochar.tools.layers", str(pkg)],  # noqa: E731
                                     capture_output=True, text=True, check=False)
    ok, bad = run(clean), run(circle)
    assert (ok.returncode, bad.returncode) == (0, 1), ok.stderr + bad.stderr
    assert "no import cycles" in ok.stdout
    assert bad.stdout.splitlines() == ["cycle: pkg.a -> pkg.b -> pkg.a"]


def test_the_architecture_doc_shows_the_floors_the_imports_give():
    from robochar.tools import architecture

    assert architecture.committed() == architecture.markdown(architecture.DOC.parents[1] / "robochar"), (
        "docs/ARCHITECTURE.md is out of date: python -m robochar.tools.architecture --write")
    floors = architecture.floors(architecture.unit_graph(architecture.DOC.parents[1] / "robochar"))
    assert floors["character"] > max(floors[s] for s in ("perception", "appraisal", "emotion", "memory", "actions",
                                                            "expression", "personality"))
    with pytest.raises(ValueError, match="import cycle between units"):
        architecture.floors({"a": {"b"}, "b": {"a"}})


def test_no_imports_up_a_floor(report):
    assert [str(u) for u in report.upward] == []


def test_experiments_has_its_four_floors_in_order():
    floored = layers.floors(PACKAGE)
    assert {k: v for k, v in floored.items() if k.startswith("robochar.experiments.")} == {
        "robochar.experiments.world": (), "robochar.experiments.judging": ("world",),
        "robochar.experiments.running": ("world", "judging"),
        "robochar.experiments.results": ("world", "judging", "running")}


def test_finds_imports_up_a_floor_and_of_the_parent_facade(tmp_path):
    pkg = _write(tmp_path, {
        "pkg/__init__.py": "from pkg.top import run\n",
        "pkg/top.py": "from pkg.high.h import H\nfrom pkg.low.l import L\nrun = 1\n",
        "pkg/low/__init__.py": "MAY_IMPORT = ()\n",
        "pkg/low/l.py": "L = 1\ndef f():\n    from pkg.high import h\n    return h\n",
        "pkg/high/__init__.py": "MAY_IMPORT: tuple[str, ...] = ('low',)\n",
        "pkg/high/h.py": "from pkg.low.l import L\nfrom pkg import run\nfrom pkg.top import run as r\nH = L\n",
    })
    report = layers.check(pkg)
    assert layers.floors(pkg) == {"pkg.high": ("low",), "pkg.low": ()}
    assert [str(u) for u in report.upward] == [
        "pkg.high.h:2 imports pkg, above its floor pkg.high",
        "pkg.high.h:3 imports pkg.top, above its floor pkg.high",
        "pkg.low.l:3 imports pkg.high.h, above its floor pkg.low"]
    assert not report.ok
