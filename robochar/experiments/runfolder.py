"""Run folders: ``runs/<run id>/`` with the resolved config, seed, git SHA, trace, call log, memory and metrics.

Layout (docs/experiments.md)::

    runs/<run id>/
        config.json        resolved configuration (every default filled in), git info, package versions
        seed               the seed, as text
        git_sha            ``git rev-parse HEAD`` of the checkout ("unknown" outside one)
        trace.jsonl        one line per turn: StepTrace, Ella's reaction and state, the judgement, the arm's result
        reflections.jsonl  one line per end-of-day reflection
        llm_calls.jsonl    the LLM call log (robot, human and reflection calls)
        memory/            the robot's chromadb store (absent when memory is ablated)
        metrics.json       per-scenario and summary metrics
        DONE               written last: the run finished (the sweep skips finished runs and redoes the others)
"""

from __future__ import annotations

import json
import platform
import shutil
import subprocess
from importlib import metadata
from pathlib import Path
from typing import Any

from robochar import PROJECT_ROOT

DONE_MARKER = "DONE"
CONFIG_FILE = "config.json"
TRACE_FILE = "trace.jsonl"
METRICS_FILE = "metrics.json"
CALLS_FILE = "llm_calls.jsonl"
REFLECTIONS_FILE = "reflections.jsonl"
#: Keys whose values are wall-clock measurements; :func:`canonical` drops them to compare runs.
WALL_CLOCK_KEYS = frozenset({"turn_seconds", "latency_s", "seconds", "llm_seconds", "elapsed_s", "wall_seconds",
                             "finished_at", "started_at", "timing"})
VERSIONED_PACKAGES = ("langchain-core", "llama_cpp_python", "chromadb", "mujoco", "pydantic", "numpy")


def git_info(root: Path = PROJECT_ROOT) -> dict[str, Any]:
    """The checkout's commit and whether the work tree differs from it.

    Returns:
        ``{"sha": <40 hex> | "unknown", "dirty": bool | None}`` (``None`` when not in a git checkout).
    """
    try:
        sha = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True, timeout=10)
        if sha.returncode != 0:
            inside = subprocess.run(["git", "rev-parse", "--is-inside-work-tree"], cwd=root, capture_output=True,
                                    text=True, timeout=10)
            if inside.returncode != 0:
                return {"sha": "unknown", "dirty": None}
            status = subprocess.run(["git", "status", "--porcelain"], cwd=root, capture_output=True, text=True,
                                    timeout=30)
            return {"sha": "unknown", "dirty": bool(status.stdout.strip())}  # a checkout with no commit yet
        status = subprocess.run(["git", "status", "--porcelain"], cwd=root, capture_output=True, text=True, timeout=30)
        return {"sha": sha.stdout.strip(), "dirty": bool(status.stdout.strip())}
    except (OSError, subprocess.SubprocessError):
        return {"sha": "unknown", "dirty": None}


def package_versions() -> dict[str, str]:
    """Versions of Python and of the packages whose behaviour a run depends on."""
    out = {"python": platform.python_version()}
    for name in VERSIONED_PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out


def is_finished(run_dir: Path) -> bool:
    """A run is finished when its metrics and its DONE marker exist (DONE is written last)."""
    return (run_dir / DONE_MARKER).is_file() and (run_dir / METRICS_FILE).is_file()


def clear_run_dir(run_dir: Path) -> None:
    """Empty a run folder before a (re)run; refuses a non-empty folder that is not a run folder."""
    if run_dir.exists():
        entries = list(run_dir.iterdir())
        known = {CONFIG_FILE, TRACE_FILE, METRICS_FILE, CALLS_FILE, REFLECTIONS_FILE, DONE_MARKER, "seed", "git_sha",
                 "memory", "seed_memories.yaml", "02_interaction.ipynb", "error.txt"}
        if entries and not any(e.name in known for e in entries):
            raise FileExistsError(f"{run_dir} exists and is not a run folder; choose another run_dir")
        shutil.rmtree(run_dir)
    run_dir.mkdir(parents=True)


def write_json(path: Path, data: Any) -> None:
    """Write JSON atomically (temp file, then rename)."""
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(json.dumps(data, indent=2, ensure_ascii=False, default=str) + "\n", encoding="utf-8")
    tmp.replace(path)


def append_jsonl(path: Path, row: dict[str, Any]) -> None:
    """Append one JSON line and flush (a crash keeps every finished turn)."""
    with path.open("a", encoding="utf-8") as fh:
        fh.write(json.dumps(row, ensure_ascii=False, default=str) + "\n")


def read_jsonl(path: Path) -> list[dict[str, Any]]:
    """All JSON lines of a file (missing file: empty list)."""
    if not path.is_file():
        return []
    return [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines() if line.strip()]


def canonical(data: Any) -> Any:
    """``data`` without wall-clock values (keys in :data:`WALL_CLOCK_KEYS` or ending in ``seconds``/``_s``), to
    compare two runs exactly."""
    if isinstance(data, dict):
        return {k: canonical(v) for k, v in data.items()
                if k not in WALL_CLOCK_KEYS and not k.endswith(("seconds", "_s"))}
    if isinstance(data, list):
        return [canonical(v) for v in data]
    return data


def load_run(run_dir: str | Path) -> dict[str, Any]:
    """A finished run's config, trace rows, reflections and metrics.

    Raises:
        FileNotFoundError: the folder is not a finished run (no DONE marker or metrics).
    """
    run_dir = Path(run_dir)
    if not is_finished(run_dir):
        raise FileNotFoundError(f"{run_dir} is not a finished run (needs {METRICS_FILE} and {DONE_MARKER})")
    return {"dir": run_dir, "config": json.loads((run_dir / CONFIG_FILE).read_text(encoding="utf-8")),
            "trace": read_jsonl(run_dir / TRACE_FILE), "reflections": read_jsonl(run_dir / REFLECTIONS_FILE),
            "metrics": json.loads((run_dir / METRICS_FILE).read_text(encoding="utf-8"))}


def find_runs(runs_dir: str | Path) -> list[dict[str, Any]]:
    """Every finished run under ``runs_dir`` (sorted by run id); unfinished folders are skipped."""
    runs_dir = Path(runs_dir)
    if not runs_dir.is_dir():
        return []
    return [load_run(d) for d in sorted(runs_dir.iterdir()) if d.is_dir() and is_finished(d)]
