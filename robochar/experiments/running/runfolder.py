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
        error.txt          a run that failed: the error (no DONE; the sweep redoes it)

    runs/summary.csv       one row per finished run x scenario: config columns, then every metric (the sweep writes
                           it; :func:`load_summary` reads it, or builds it from the run folders when absent)

Comparing two runs' records (:func:`canonical`, :func:`run_differences`) is :mod:`.run_compare`; its names stay
importable from here.
"""

from __future__ import annotations

import csv
import json
import os
import platform
import shutil
import subprocess
from collections import OrderedDict
from importlib import metadata
from pathlib import Path
from typing import TYPE_CHECKING, Any

from robochar import DATA_DIR, PROJECT_ROOT
from robochar.experiments.running.run_compare import (CANONICAL_DECIMALS, CROSS_MACHINE_TOLERANCE,
                                                      ROUNDED_FLIP_MIN_DECIMALS, WALL_CLOCK_KEYS, canonical,
                                                      run_differences)

if TYPE_CHECKING:
    from robochar.experiments.world.scenarios import ScenarioFile

#: The ablations a run may combine, in canonical order (:func:`robochar.experiments.running.run.parse_ablation`).
ABLATIONS = ("no_memory", "no_emotion", "no_personality")
ABLATION_LABELS = {"none": "", "no_memory": "no memory", "no_emotion": "no emotion", "no_personality": "no personality"}
DONE_MARKER = "DONE"
CONFIG_FILE = "config.json"
TRACE_FILE = "trace.jsonl"
METRICS_FILE = "metrics.json"
CALLS_FILE = "llm_calls.jsonl"
REFLECTIONS_FILE = "reflections.jsonl"
ERROR_FILE = "error.txt"
SUMMARY_FILE = "summary.csv"
#: Config columns of ``summary.csv``, first, in this order (then ``scenario_id`` and the metric columns).
SUMMARY_CONFIG_COLUMNS = ("run_id", "robot", "ablation", "backend", "model", "seed", "scenario_file", "arm",
                          "git_sha")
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


def start_run_dir(run_dir: Path, seed: int) -> dict:
    """Begin a run folder: emptied (:func:`clear_run_dir`), its ``seed`` and ``git_sha`` written; returns
    :func:`git_info`."""
    clear_run_dir(run_dir)
    git = git_info()
    (run_dir / "seed").write_text(f"{seed}\n", encoding="utf-8")
    (run_dir / "git_sha").write_text(f"{git['sha']}\n", encoding="utf-8")
    return git


def mark_broken(run_dir: Path, error: str) -> Path:
    """Record why a run failed (``error.txt``) and make sure it reads as unfinished (no ``DONE``).

    Nothing else in the folder is removed: the trace and call log up to the failure stay for inspection; the sweep
    clears and redoes the folder on its next pass.

    Returns:
        The error file.
    """
    run_dir.mkdir(parents=True, exist_ok=True)
    (run_dir / DONE_MARKER).unlink(missing_ok=True)
    path = run_dir / ERROR_FILE
    path.write_text(error.rstrip() + "\n", encoding="utf-8")
    return path


def portable_path(path: str | os.PathLike | None, root: Path | None = None) -> str | None:
    """A path as it should be written into a committed or shared file: never a machine's absolute path.

    A path inside the data folder becomes ``data/<rest>``, one inside ``root`` (default: the checkout or package
    root) becomes relative to it; any other absolute path keeps only its last two parts (``<parent>/<name>``), which
    names it without the machine's folders. Relative paths are returned as given.

    Args:
        path: The path (``None`` passes through).
        root: The folder relative paths are taken from (default :data:`robochar.PROJECT_ROOT`).

    Returns:
        A POSIX-style relative path, or ``None``.
    """
    if path is None:
        return None
    from robochar import DATA_DIR

    p = Path(path)
    if not p.is_absolute():
        return p.as_posix()
    p = p.resolve()
    for base, prefix in ((Path(DATA_DIR).resolve(), Path("data")), ((root or PROJECT_ROOT).resolve(), Path())):
        try:
            return (prefix / p.relative_to(base)).as_posix()
        except ValueError:
            continue
    return Path(*p.parts[-2:]).as_posix()


def portable_config(config: dict[str, Any], keys: tuple[str, ...] = ("scenario_file", "run_dir", "runs_dir",
                                                                      "replay_log", "model")) -> dict[str, Any]:
    """``config`` with the path values under ``keys`` made portable (:func:`portable_path`); other keys untouched.

    ``model`` is only rewritten when it is an existing file (a GGUF path), not a model name.
    """
    out = dict(config)
    for key in keys:
        value = out.get(key)
        if not isinstance(value, (str, os.PathLike)) or not value:
            continue
        if key == "model" and not Path(value).is_file():
            continue
        out[key] = portable_path(value)
    return out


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


def run_label(run: dict[str, Any], with_backend: bool = False) -> str:
    """``Caleb``, ``Caleb (no memory)``, ... (+ backend/model when several are compared)."""
    cfg = run["config"]
    name = cfg.get("profile", {}).get("name") or cfg["robot"].capitalize()
    abl = [ABLATION_LABELS.get(a, a) for a in cfg.get("ablations", [])]
    label = name + (f" ({', '.join(abl)})" if abl else "")
    if with_backend:
        label += f" [{cfg['backend']}{':' + cfg['model'] if cfg.get('model') else ''}]"
    return label


def group_runs(runs: list[dict[str, Any]]) -> OrderedDict[str, list[dict[str, Any]]]:
    """Runs grouped by label (seeds of one robot together), in the paper's order: plain robots, then ablations."""
    with_backend = len({(r["config"]["backend"], r["config"].get("model")) for r in runs}) > 1
    rank = {a: i for i, a in enumerate(ABLATIONS)}
    order = sorted(runs, key=lambda r: (len(r["config"].get("ablations", [])), r["config"]["robot"],
                                        [rank.get(a, len(rank)) for a in r["config"].get("ablations", [])],
                                        r["config"]["seed"]))
    groups: OrderedDict[str, list[dict[str, Any]]] = OrderedDict()
    for r in order:
        groups.setdefault(run_label(r, with_backend), []).append(r)
    return groups


def scenario_file_of(run: dict[str, Any]) -> ScenarioFile:
    """The scenario file of a loaded run: this checkout's ``data/scenarios/<name>.yaml`` when the run used a file
    of that name (so recordings are judged by the current gold), else the recorded path."""
    from robochar.experiments.world.scenarios import load_scenario_file

    path = Path(run["config"]["scenario_file"])
    local = DATA_DIR / "scenarios" / path.name
    return load_scenario_file(local if local.is_file() else path)


def summary_rows(runs_dir: str | Path) -> list[dict[str, Any]]:
    """One dict per finished run x scenario: the config columns, ``scenario_id``, then every scenario metric.

    Metric values that are dicts (e.g. a confidence interval) are flattened to ``<metric>.<key>`` columns; lists are
    written as JSON text.
    """
    rows = []
    for run in find_runs(runs_dir):
        cfg, metrics = run["config"], run["metrics"]
        base = {"run_id": cfg.get("run_id", run["dir"].name), "robot": cfg.get("robot"),
                "ablation": cfg.get("ablation"), "backend": cfg.get("backend"), "model": cfg.get("model"),
                "seed": cfg.get("seed"), "scenario_file": Path(str(cfg.get("scenario_file") or "")).stem or None,
                "arm": cfg.get("arm"), "git_sha": (cfg.get("git") or {}).get("sha")}
        for scenario_id, values in (metrics.get("scenarios") or {}).items():
            row = {**base, "scenario_id": scenario_id}
            row.update(_flatten(values or {}))
            rows.append(row)
    return rows


def _flatten(values: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in values.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            out.update(_flatten(value, prefix=name + "."))
        elif isinstance(value, (list, tuple)):
            out[name] = json.dumps(value, ensure_ascii=False, default=str)
        else:
            out[name] = value
    return out


def write_summary(runs_dir: str | Path) -> Path:
    """Write ``<runs_dir>/summary.csv`` from the finished runs (see :func:`summary_rows`); returns its path.

    Columns: :data:`SUMMARY_CONFIG_COLUMNS`, ``scenario_id``, then the metric columns in first-seen order. An empty
    sweep writes the header only.
    """
    runs_dir = Path(runs_dir)
    runs_dir.mkdir(parents=True, exist_ok=True)
    rows = summary_rows(runs_dir)
    columns = list(SUMMARY_CONFIG_COLUMNS) + ["scenario_id"]
    for row in rows:
        columns.extend(k for k in row if k not in columns)
    path = runs_dir / SUMMARY_FILE
    tmp = path.with_suffix(".csv.tmp")
    with tmp.open("w", newline="", encoding="utf-8") as fh:
        writer = csv.DictWriter(fh, fieldnames=columns, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    tmp.replace(path)
    return path


def load_summary(runs_dir: str | Path) -> Any:
    """The results table of a sweep as a ``pandas.DataFrame`` (one row per run x scenario).

    Reads ``<runs_dir>/summary.csv``; when it is missing or older than a finished run's ``DONE`` marker, it is
    (re)written from the run folders first, so the table always matches the folders.
    """
    import pandas as pd

    runs_dir = Path(runs_dir)
    path = runs_dir / SUMMARY_FILE
    newest = max((d.joinpath(DONE_MARKER).stat().st_mtime for d in runs_dir.iterdir()
                  if d.is_dir() and is_finished(d)), default=0.0) if runs_dir.is_dir() else 0.0
    if not path.is_file() or path.stat().st_mtime < newest:
        write_summary(runs_dir)
    return pd.read_csv(path, dtype={"run_id": str, "scenario_id": str, "model": str, "git_sha": str})
