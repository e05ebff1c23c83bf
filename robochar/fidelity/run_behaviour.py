"""The behaviour part of a fidelity run, one profile per part: parallel over the cores, and resumable.

Every profile gets a fresh character (memory off), so the profiles are independent and a profile's turns do not
depend on which process ran it or in which order (llama.cpp's logits are the same at 1 and 2 threads,
``tests/test_llm_local_decoding.py``). Each profile is written to its own folder, and a profile is finished when its
``DONE`` marker exists::

    <run dir>/behaviour/<profile>/
        rows.jsonl        one line per situation: the observables (robochar.fidelity.behaviour.observe)
        trace.jsonl       every turn's StepTrace
        llm_calls.jsonl   the LLM call log of this profile's turns
        git_sha           the commit the part was made at
        DONE

A resumed run keeps the finished profiles, clears a profile that was interrupted and runs it again. The rows of all
profiles are then gathered in grid order into ``<run dir>/behaviour_rows.jsonl``. :func:`record_run` copies a finished
run folder for committing, with each part's trace and call log gzipped (``trace.jsonl.gz``, ``llm_calls.jsonl.gz``);
:func:`read_jsonl` reads either form.
"""

from __future__ import annotations

import gzip
import json
import os
import shutil
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import asdict
from multiprocessing import get_context
from pathlib import Path

from robochar.experiments.running.runfolder import DONE_MARKER, git_info
from robochar.experiments.running.grid import threads_per_run
from robochar.fidelity.config import FidelityConfig, make_llm

PARTS_DIR = "behaviour"


def part_dir(run_dir: str | Path, profile_name: str) -> Path:
    """Folder of one profile's part of the behaviour measurement."""
    return Path(run_dir) / PARTS_DIR / profile_name


def finished_profiles(run_dir: str | Path, profiles) -> list[str]:
    """Names of the profiles (in grid order) whose part is complete."""
    return [p.name for p in profiles if (part_dir(run_dir, p.name) / DONE_MARKER).exists()]


def run_profile(config_dict: dict, profile_index: int, run_dir: str, n_threads: int | None = None) -> str:
    """Run one profile through the configured situations into its part folder (cleared first).

    Args:
        config_dict: ``asdict`` of the run's :class:`robochar.fidelity.config.FidelityConfig`.
        profile_index: Index of the profile in ``profile_grid(n_profiles, seed)``.
        run_dir: The run folder.
        n_threads: llama.cpp threads of a local backend in this process (``None``: the LLM layer's default).

    Returns:
        The profile's name.
    """
    if n_threads is not None:
        os.environ["ROBOCHAR_LLM_THREADS"] = str(n_threads)
    from robochar.fidelity.behaviour import load_situations, run_behaviour
    from robochar.fidelity.profiles import profile_grid
    from robochar.llm import CallLog
    from robochar.perception import get_perception

    config = FidelityConfig(**config_dict)
    profile = profile_grid(config.n_profiles, config.seed)[profile_index]
    situations = load_situations()
    situations = situations[: config.n_situations] if config.n_situations else situations
    folder = part_dir(run_dir, profile.name)
    if folder.exists():
        shutil.rmtree(folder)
    folder.mkdir(parents=True)
    (folder / "git_sha").write_text(git_info().get("sha", "unknown"), encoding="utf-8")
    call_log = CallLog(folder / "llm_calls.jsonl")
    rows = run_behaviour([profile], situations, lambda: make_llm(config.backend, call_log), seed=config.seed,
                         perception=get_perception(), trace_path=folder / "trace.jsonl")
    with open(folder / "rows.jsonl", "w", encoding="utf-8") as fh:
        fh.writelines(json.dumps(r) + "\n" for r in rows)
    (folder / DONE_MARKER).write_text("", encoding="utf-8")
    return profile.name


def run_profiles(config, run_dir: str | Path, profiles, workers: int = 1, n_threads: int | None = None,
                 progress=None) -> list[dict]:
    """Run every unfinished profile (``workers`` at a time) and gather all rows in grid order.

    Args:
        config: The run's :class:`robochar.fidelity.config.FidelityConfig`.
        run_dir: The run folder.
        profiles: ``profile_grid(config.n_profiles, config.seed)``.
        workers: Profiles run at once, each in its own process when > 1.
        n_threads: llama.cpp threads per process (``None``: an equal share of the cores when ``workers`` > 1).
        progress: Optional ``(profile name, finished count, total) -> None``.

    Returns:
        One row per (profile, situation), profiles in grid order.
    """
    if not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers must be an integer >= 1, got {workers!r}")
    run_dir = Path(run_dir)
    done = set(finished_profiles(run_dir, profiles))
    todo = [i for i, p in enumerate(profiles) if p.name not in done]
    config_dict = asdict(config)
    count = len(done)
    if workers == 1 or len(todo) <= 1:
        for i in todo:
            name = run_profile(config_dict, i, str(run_dir), n_threads)
            count += 1
            if progress:
                progress(name, count, len(profiles))
    else:
        threads = n_threads or threads_per_run(workers)
        with ProcessPoolExecutor(max_workers=workers, mp_context=get_context("spawn")) as pool:
            futures = [pool.submit(run_profile, config_dict, i, str(run_dir), threads) for i in todo]
            for future in as_completed(futures):
                name = future.result()
                count += 1
                if progress:
                    progress(name, count, len(profiles))
    rows = []
    for p in profiles:
        with open(part_dir(run_dir, p.name) / "rows.jsonl", encoding="utf-8") as fh:
            rows += [json.loads(line) for line in fh if line.strip()]
    with open(run_dir / "behaviour_rows.jsonl", "w", encoding="utf-8") as fh:
        fh.writelines(json.dumps(r) + "\n" for r in rows)
    return rows


def turn_seconds(run_dir: str | Path, profiles) -> dict:
    """Total and per-turn LLM seconds of the behaviour turns, from the parts' call logs (resumes included)."""
    from robochar.fidelity.run_behaviour import part_dir, read_jsonl

    seconds, turns = 0.0, 0
    for p in profiles:
        folder = part_dir(run_dir, p.name)
        seconds += sum(float(call.get("latency_s") or 0.0) for call in read_jsonl(folder / "llm_calls.jsonl"))
        turns += len(read_jsonl(folder / "rows.jsonl"))
    return {"llm_seconds": round(seconds, 2), "turns": turns,
            "llm_seconds_per_turn": round(seconds / turns, 3) if turns else None}


def read_jsonl(path: str | Path) -> list[dict]:
    """The JSON lines of ``path``, or of ``path`` + ``.gz`` when only the gzipped copy exists."""
    path = Path(path)
    if not path.exists() and path.with_name(path.name + ".gz").exists():
        with gzip.open(path.with_name(path.name + ".gz"), "rt", encoding="utf-8") as fh:
            return [json.loads(line) for line in fh if line.strip()]
    with open(path, encoding="utf-8") as fh:
        return [json.loads(line) for line in fh if line.strip()]


def record_run(src: str | Path, dest: str | Path) -> Path:
    """Copy a finished fidelity run folder to ``dest`` (replaced) with the parts' traces and call logs gzipped.

    Raises:
        ValueError: ``src`` is not a finished run (no ``DONE``) or a profile part is unfinished.
    """
    src, dest = Path(src), Path(dest)
    if not (src / DONE_MARKER).exists():
        raise ValueError(f"record_run: {src} is not a finished run (no {DONE_MARKER})")
    parts = sorted((src / PARTS_DIR).iterdir()) if (src / PARTS_DIR).exists() else []
    unfinished = [p.name for p in parts if not (p / DONE_MARKER).exists()]
    if unfinished:
        raise ValueError(f"record_run: unfinished profiles in {src}: {unfinished}")
    if dest.exists():
        shutil.rmtree(dest)
    shutil.copytree(src, dest)
    for part in parts:
        for name in ("trace.jsonl", "llm_calls.jsonl"):
            plain = dest / PARTS_DIR / part.name / name
            with open(plain, "rb") as fh, gzip.GzipFile(plain.with_name(name + ".gz"), "wb", mtime=0) as gz:
                shutil.copyfileobj(fh, gz)
            plain.unlink()
    return dest


def summarise_run(run_dir: str | Path) -> dict:
    """The behaviour summary of a run folder recomputed from its parts' rows and its config (the profiles rebuilt
    from the config's seed), without an LLM: the recovery numbers of its ``behaviour.json``.

    Raises:
        ValueError: A profile of the grid has no finished part.
    """
    from robochar.fidelity.behaviour import recovery
    from robochar.fidelity.profiles import profile_grid

    run_dir = Path(run_dir)
    config = json.loads((run_dir / "config.json").read_text(encoding="utf-8"))["config"]
    profiles = profile_grid(config["n_profiles"], config["seed"])
    missing = [p.name for p in profiles if p.name not in set(finished_profiles(run_dir, profiles))]
    if missing:
        raise ValueError(f"{run_dir}: no finished behaviour part for profiles {missing}")
    rows = [r for p in profiles for r in read_jsonl(part_dir(run_dir, p.name) / "rows.jsonl")]
    return recovery(profiles, rows, seed=config["seed"], n_boot=config["n_boot"])


def speech_provenance(run_dir: str | Path, profiles) -> dict[str, int]:
    """How many behaviour turns' speech each source wrote (``"llm"``, ``"composed"`` from structure, ...), read from
    the parts' traces: the share of what a person heard that the LLM itself wrote."""
    counts: dict[str, int] = {}
    for p in profiles:
        for line in read_jsonl(part_dir(run_dir, p.name) / "trace.jsonl"):
            source = line["trace"]["provenance"]["speech"]
            counts[source] = counts.get(source, 0) + 1
    return dict(sorted(counts.items()))
