"""robochar.tools.unused: nothing in the package is defined that nothing calls."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

from robochar import PROJECT_ROOT
from robochar.tools import unused


def test_nothing_in_the_package_is_unused():
    found, _ = unused.find(PROJECT_ROOT)
    assert [str(d) for d in found] == [], "remove them, or use them (python -m robochar.tools.unused)"


def test_finds_the_unused_knows_tests_only_and_leaves_framework_hooks(tmp_path):
    files = {
        "pkg/__init__.py": "",
        "pkg/a.py": """
            import importlib.abc
            from functools import lru_cache

            def used():
                return 1

            def dead():
                '''Named only in docs: used() is not enough.'''
                return used()

            def only_tested():
                return 2

            @lru_cache
            def cached():
                return 3

            class Loader(importlib.abc.Loader):
                def create_module(self, spec):
                    return None

                def helper(self):
                    return 4
            """,
        "tools/x.py": "from pkg.a import used\nprint(used(), 'pkg.a.Loader')\n",
        "tests/test_a.py": "from pkg.a import only_tested\n",
        "docs/a.md": "dead() and helper() are described here, which does not count\n",
    }
    for name, text in files.items():
        path = tmp_path / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(textwrap.dedent(text), encoding="utf-8")
    subprocess.run(["git", "init", "-q", str(tmp_path)], check=True)
    sys.path.insert(0, str(tmp_path))
    try:
        found, tests_only = unused.find(tmp_path, package="pkg")
    finally:
        sys.path.remove(str(tmp_path))
        for m in [m for m in sys.modules if m == "pkg" or m.startswith("pkg.")]:
            del sys.modules[m]
    assert [d.name for d in found] == ["dead", "Loader.helper"]
    assert [d.name for d in tests_only] == ["only_tested"]
    assert all(isinstance(d.line, int) and d.path == "pkg/a.py" for d in found + tests_only)


def test_command_line_exit_status():
    done = subprocess.run([sys.executable, "-m", "robochar.tools.unused", str(PROJECT_ROOT)], capture_output=True,
                          text=True, check=False, cwd=Path(PROJECT_ROOT))
    assert done.returncode == 0, done.stdout + done.stderr
    assert "nothing unused" in done.stdout
