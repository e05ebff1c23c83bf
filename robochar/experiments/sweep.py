"""The sweep end to end: the grid of runs (:mod:`robochar.experiments.running.grid`), its summary, then the figures.

``python -m robochar.experiments`` calls :func:`run_sweep`. This module sits above the four packages of
:mod:`robochar.experiments`: it runs the grid (running), summarises its runs (results) and executes the figure
notebooks. The grid's names are re-exported here, so ``robochar.experiments.sweep.SweepConfig`` and the rest work
as before.
"""

from __future__ import annotations

import time
import traceback
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from robochar.experiments.results.metrics import default_embedder, metrics_frame
from robochar.experiments.results.stats import summarise, summary_markdown
from robochar.experiments.running import runfolder as rf
from robochar.experiments.running.grid import outcomes as grid_outcomes
from robochar.experiments.running.grid import (DEFAULT_EXECUTION_TIMEOUT_S, DEFAULT_SEEDS, EXECUTED_DIR,
                                               FIGURE_NOTEBOOKS, INTERACTION_NOTEBOOK, KERNEL, MAX_AUTO_WORKERS,
                                               PAPER_ROBOTS, RECORDED_FILES, THREADS_FILE, SweepConfig, auto_workers,
                                               execute_notebook, grid, notebook_parameters, plan, record_runs,
                                               resolve_parallelism, run_figure_notebooks, threads_per_run,
                                               write_threads)
from robochar.experiments.running.run import resolve_path

__all__ = ["DEFAULT_EXECUTION_TIMEOUT_S", "DEFAULT_SEEDS", "EXECUTED_DIR", "FIGURE_NOTEBOOKS",
           "INTERACTION_NOTEBOOK", "KERNEL", "MAX_AUTO_WORKERS", "PAPER_ROBOTS", "RECORDED_FILES", "SUMMARY_FILE",
           "THREADS_FILE", "SweepConfig", "auto_workers", "execute_notebook", "grid", "notebook_parameters", "plan",
           "record_runs", "resolve_parallelism", "run_figure_notebooks", "run_sweep", "sweep_summary",
           "threads_per_run", "write_threads"]

SUMMARY_FILE = "summary.md"


def sweep_summary(cfg: SweepConfig) -> Path | None:
    """``<runs_dir>/summary.md``: every metric of the grid's finished runs, per robot and backend, as mean with a
    95 % bootstrap interval over seeds x scenarios (outcomes per variant, then internal diagnostics)."""
    dirs = [Path(rc.run_dir) for rc in grid(cfg) if rf.is_finished(Path(rc.run_dir))]
    if not dirs:
        return None
    runs = [rf.load_run(d) for d in dirs]
    frame = metrics_frame(runs, default_embedder())
    path = resolve_path(cfg.runs_dir) / SUMMARY_FILE
    path.write_text(summary_markdown(summarise(frame), f"Sweep summary ({len(runs)} runs)"), encoding="utf-8")
    return path


def run_sweep(cfg: SweepConfig) -> dict[str, Any]:
    """Run the grid (skipping finished runs), write the sweep summary, then run the figure notebooks.

    Returns:
        ``{"done": [run ids], "skipped": [...], "failed": {run id: error}, "summary": <runs_dir>/summary.csv,
        "summary_md": <runs_dir>/summary.md or None, "figures": [...], "seconds": float}``. A failed run's folder
        gets ``error.txt`` and no ``DONE``.
    """
    t0 = time.perf_counter()
    todo, skip = plan(cfg)
    figure_workers = cfg.workers or auto_workers(len(FIGURE_NOTEBOOKS))
    cfg = resolve_parallelism(cfg, todo)
    runs_dir = resolve_path(cfg.runs_dir)
    executed = runs_dir / EXECUTED_DIR
    done, failed = [], {}
    outcomes: Iterable = grid_outcomes(cfg, todo, executed)
    if cfg.progress and todo:
        from tqdm.auto import tqdm

        outcomes = tqdm(outcomes, total=len(todo), desc=f"runs ({len(skip)} skipped)", unit="run")
    for rc, exc in outcomes:
        run_id = Path(rc.run_dir).name
        if exc is None and rf.is_finished(Path(rc.run_dir)):
            done.append(run_id)
        else:
            failed[run_id] = ("".join(traceback.format_exception_only(type(exc), exc)).strip() if exc else
                              "notebook finished without a finished run folder")
            rf.mark_broken(Path(rc.run_dir), failed[run_id])
    summary = rf.write_summary(runs_dir)
    summary_md = sweep_summary(cfg)
    figures = run_figure_notebooks(cfg, figure_workers) if cfg.figures else []
    return {"done": sorted(done), "skipped": sorted(Path(r.run_dir).name for r in skip), "failed": failed,
            "summary": str(summary), "summary_md": None if summary_md is None else str(summary_md),
            "figures": figures, "seconds": round(time.perf_counter() - t0, 1)}
