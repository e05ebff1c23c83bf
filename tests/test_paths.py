"""No committed file holds a machine's absolute path; run folders write portable paths into config.json."""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

from robochar import DATA_DIR, PROJECT_ROOT
from robochar.experiments.running.runfolder import portable_config, portable_path

#: An absolute path of a machine: a home, root's home, a scratch or workspace folder, a user's folder on macOS or
#: Windows. Matched only where it starts a path (after a quote, a space, "=", "(" or a line start).
ABSOLUTE = re.compile(r"""(?:^|[\s"'=(:,\[])(/(?:work|root|home|tmp|Users|mnt|scratch|private/var)/[\w.\-]+"""
                      r"""|[A-Za-z]:\\\\?Users\\)""", re.M)
#: Files allowed to name such a path, and why (keep this short).
ALLOWED = {
    ".gitignore": "ignores a local /tmp/ folder; names no machine",
    "tests/test_paths.py": "this test's own pattern and examples",
    "tests/test_memory.py": "a path that is never created (the store must reject the robot name first)",
}


def tracked_files() -> list[Path]:
    try:
        out = subprocess.run(["git", "ls-files", "-z"], cwd=PROJECT_ROOT, capture_output=True, text=True, timeout=60,
                             check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout: nothing committed to check")
    return [Path(p) for p in out.split("\0") if p]


def test_no_committed_file_holds_an_absolute_machine_path():
    offenders = []
    for rel in tracked_files():
        if rel.as_posix() in ALLOWED:
            continue
        path = PROJECT_ROOT / rel
        if not path.is_file() or path.stat().st_size > 5_000_000:
            continue
        try:
            text = path.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue  # binary (figures, meshes)
        for match in ABSOLUTE.finditer(text):
            line = text.count("\n", 0, match.start()) + 1
            offenders.append(f"{rel}:{line}: {match.group(1)}")
    assert not offenders, "absolute machine paths in committed files:\n" + "\n".join(offenders[:40])


def test_the_pattern_finds_what_it_must():
    hits = [m.group(1) for m in ABSOLUTE.finditer('"run_dir": "/work/main/runs/x"\ncd /home/ella/robochar\n'
                                                   "x = '/tmp/abc'\nurl http://127.0.0.1/v1 and /usr/bin/python")]
    assert hits == ["/work/main", "/home/ella", "/tmp/abc"]


def test_portable_paths(tmp_path):
    assert portable_path(DATA_DIR / "scenarios" / "exam_week.yaml") == "data/scenarios/exam_week.yaml"
    assert portable_path(PROJECT_ROOT / "runs" / "exam_week-adam-none-local-s0") == "runs/exam_week-adam-none-local-s0"
    assert portable_path(tmp_path / "runs" / "r1") == "runs/r1"  # outside: the last two parts only
    assert portable_path("runs/r1") == "runs/r1" and portable_path(None) is None
    gguf = tmp_path / "m.gguf"
    gguf.write_text("x")
    cfg = portable_config({"scenario_file": str(DATA_DIR / "scenarios" / "exam_week.yaml"), "model": "gpt-4o-mini",
                           "run_dir": str(tmp_path / "runs" / "r1"), "seed": 3, "replay_log": None})
    assert cfg == {"scenario_file": "data/scenarios/exam_week.yaml", "model": "gpt-4o-mini", "run_dir": "runs/r1",
                   "seed": 3, "replay_log": None}
    assert portable_config({"model": str(gguf)})["model"] == f"{tmp_path.name}/m.gguf"
    for value in cfg.values():
        assert not ABSOLUTE.search(f'"{value}"')
