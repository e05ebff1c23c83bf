"""Old import paths of moved modules keep working for one release, with a DeprecationWarning naming the new path."""

from __future__ import annotations

import importlib
import subprocess
import sys

import pytest

from robochar.util.moved import MOVED


@pytest.mark.parametrize("old, new", sorted(MOVED.items()))
def test_an_old_path_imports_the_new_module_and_warns_with_both_names(old, new):
    sys.modules.pop(old, None)
    with pytest.warns(DeprecationWarning, match=rf"{old} moved to {new}"):
        module = importlib.import_module(old)
    assert module is importlib.import_module(new)


def test_a_users_script_of_last_release_runs_and_is_told_where_the_module_went(tmp_path):
    script = tmp_path / "old_script.py"
    script.write_text("from robochar.clock import SimTime\nprint(SimTime(2, 15.0))\n")
    proc = subprocess.run([sys.executable, "-W", "always::DeprecationWarning", str(script)], capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "old_script.py:1: DeprecationWarning: robochar.clock moved to robochar.util.clock" in proc.stderr
    assert proc.stdout.strip()


def test_a_name_that_never_existed_still_fails():
    with pytest.raises(ModuleNotFoundError):
        importlib.import_module("robochar.no_such_module")
