"""The sweep's grid of runs, each one a papermill execution of ``notebooks/02_interaction.ipynb``, and the figure
notebooks run on them. :func:`robochar.experiments.sweep.run_sweep` runs the grid, writes its summary, then runs
the figure notebooks.

Resumable: a grid point whose run folder is finished (``metrics.json`` + ``DONE``) is skipped; any other folder is
cleared and redone. Parallel: ``workers > 1`` uses a ``concurrent.futures.ProcessPoolExecutor``; ``dask_address``
uses a Dask distributed scheduler through its ``concurrent.futures`` executor (``Client.get_executor()``). With one
worker and no scheduler the notebooks execute one after the other from this process. Parallel local runs share the
cores: each gets ``cores // workers`` llama.cpp threads (at least one). On 2 cores two one-thread runs do more than
one two-thread run, because a decode step of the 135M model is too small to keep two threads busy (measured:
prompt 150-165 and decode 42-44 tokens/s together, against 121-132 and 25-29 for one process with two threads),
and the replies are the same at any thread count. When fewer runs are left than run at once, the sweep writes the
new share to ``<runs_dir>/_notebooks/llm_threads`` and the runs still going use it from their next LLM call
(:func:`robochar.llm.local_pool.live_threads`; each call logs its ``n_threads``). The executed notebooks are kept in
``<runs_dir>/_notebooks/``.
"""

from __future__ import annotations

import dataclasses
import itertools
import os
import shutil
from collections.abc import Iterator
from concurrent.futures import Executor, ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from robochar import PROJECT_ROOT
from robochar.experiments.running import runfolder as rf
from robochar.experiments.running.run import (DEFAULT_SCENARIO_FILE, RunConfig, ablation_name, check_lead_field, parse_ablation,
                                      resolve_path)

#: The paper's five robots: three personalities and Caleb's two ablations.
PAPER_ROBOTS = (("adam", "none"), ("bella", "none"), ("caleb", "none"), ("caleb", "no_memory"),
                ("caleb", "no_emotion"))
INTERACTION_NOTEBOOK = "notebooks/02_interaction.ipynb"
#: The figure notebooks; 09 draws Fig. 1 from the code (robochar.pipeline), the others read the runs.
FIGURE_NOTEBOOKS = ("notebooks/08_fig_components.ipynb", "notebooks/09_fig_overview.ipynb",
                    "notebooks/10_fig_table1.ipynb",
                    "notebooks/11_fig_scenarios.ipynb", "notebooks/12_fig_affect.ipynb",
                    "notebooks/13_fig_ablation.ipynb", "notebooks/14_fig_actions.ipynb",
                    "notebooks/15_fig_claims.ipynb")
#: Seeds of a sweep unless given (``make paper``): every metric is a mean with a 95 % interval over seeds x scenarios.
DEFAULT_SEEDS = (0, 1, 2)
KERNEL = "robochar"
EXECUTED_DIR = "_notebooks"
#: Default papermill per-cell limit, seconds: a one-run notebook cell plays every scenario of a run, ~10 min on the
#: embedded model on 2 shared cores; four times that is a stuck run.
DEFAULT_EXECUTION_TIMEOUT_S = 2400.0


@dataclass
class SweepConfig:
    """The grid and how to run it.

    Attributes:
        robots: Robot names or profile files; an entry may carry its ablation (``"caleb+no_memory"``). ``None``: the
            paper's five robots (unless ``ablations`` is given, then adam, bella, caleb).
        ablations: Ablations crossed with every robot (``None``: each robot's own, default ``none``).
        seeds: Seeds crossed with the grid (default :data:`DEFAULT_SEEDS`, three).
        backends: LLM backends crossed with the grid.
        model, base_url: Passed to every run.
        scenario_file: The scenario file of every run.
        scenarios: Scenario ids to play (``[]``: all).
        arm: Execute actions on the MuJoCo arm.
        runs_dir: Parent of the run folders.
        replay_log_dir: For ``replay``: folder of recorded runs (``<dir>/<run id>/llm_calls.jsonl``); default
            ``data/recorded``.
        recorded_backend: The backend a replay reproduces.
        workers: Parallel runs on this machine (ProcessPoolExecutor) when > 1; ``0``: :func:`auto_workers`. The
            figure notebooks afterwards run as many at once (``0``: one per core).
        dask_address: A Dask distributed scheduler address; overrides ``workers``.
        kernel: Jupyter kernel for papermill.
        figures: Execute the figure notebooks after the runs.
        out_dir: Where the figure notebooks save figures.
        force: Redo finished runs too.
        progress: Show a tqdm progress bar.
        execution_timeout_s: papermill's per-cell execution limit, seconds, for every notebook of the sweep (a hung
            LLM call or kernel fails that run instead of blocking the sweep); ``None``: no limit.
        n_threads: llama.cpp threads of every local run (``None``: the LLM layer's default of 2 when the runs go
            one at a time, :func:`threads_per_run` when they run in parallel on this machine).
        lead: Who leads every run's turns (:attr:`RunConfig.lead`): ``llm``, ``structure`` or ``auto`` (per backend,
            ``ROBOCHAR_LEAD`` if set; a replay takes its recorded run's). Not ``auto``: the run ids end in
            ``-lead_<lead>``.
    """

    robots: list[str] | None = None
    ablations: list[str] | None = None
    seeds: list[int] = field(default_factory=lambda: list(DEFAULT_SEEDS))
    backends: list[str] = field(default_factory=lambda: ["local"])
    model: str | None = None
    base_url: str | None = None
    scenario_file: str = DEFAULT_SCENARIO_FILE
    scenarios: list[str] = field(default_factory=list)
    arm: bool = True
    runs_dir: str = "runs"
    replay_log_dir: str | None = None
    recorded_backend: str = "local"
    workers: int = 1
    dask_address: str | None = None
    kernel: str = KERNEL
    figures: bool = True
    out_dir: str = "figures"
    force: bool = False
    progress: bool = True
    execution_timeout_s: float | None = DEFAULT_EXECUTION_TIMEOUT_S
    n_threads: int | None = None
    lead: str = "auto"

    def __post_init__(self) -> None:
        check_lead_field("SweepConfig", self.lead)
        if not isinstance(self.workers, int) or self.workers < 0:
            raise ValueError(f"workers must be an integer >= 0 (0: one per core), got {self.workers!r}")
        if self.n_threads is not None and (not isinstance(self.n_threads, int) or self.n_threads < 1):
            raise ValueError(f"n_threads must be None or an integer >= 1, got {self.n_threads!r}")


#: At most this many parallel runs by default (each kernel holds a model, a vector store and a MuJoCo scene:
#: 0.7-1.0 GB resident, measured during a sweep).
MAX_AUTO_WORKERS = 4


def auto_workers(n_runs: int, cores: int | None = None) -> int:
    """Parallel runs for ``workers=0``: one per core, at most :data:`MAX_AUTO_WORKERS` and at most ``n_runs``."""
    cores = cores or os.cpu_count() or 1
    return max(1, min(cores, MAX_AUTO_WORKERS, n_runs))


def threads_per_run(workers: int, cores: int | None = None) -> int:
    """llama.cpp threads of each local run when ``workers`` run at once: an equal share of the cores, at least 1."""
    cores = cores or os.cpu_count() or 1
    return max(1, cores // max(1, workers))


def grid(cfg: SweepConfig) -> list[RunConfig]:
    """The runs of a sweep, in a stable order (robot x ablation x seed x backend)."""
    pairs: list[tuple[str, str]] = []
    if cfg.robots is None and cfg.ablations is None:
        pairs = list(PAPER_ROBOTS)
    else:
        for entry in cfg.robots or ["adam", "bella", "caleb"]:
            robot, _, own = entry.partition("+")
            for abl in (cfg.ablations if cfg.ablations is not None else [own or "none"]):
                pairs.append((robot, ablation_name(parse_ablation("+".join(p for p in (own, abl) if p and p != "none")))))
    runs_dir = str(resolve_path(cfg.runs_dir))
    out = []
    for (robot, abl), seed, backend in itertools.product(pairs, cfg.seeds, cfg.backends):
        rc = RunConfig(robot=robot, ablation=abl, backend=backend, model=cfg.model, base_url=cfg.base_url,
                       seed=int(seed), scenario_file=cfg.scenario_file, scenarios=list(cfg.scenarios), arm=cfg.arm,
                       runs_dir=runs_dir, recorded_backend=cfg.recorded_backend, n_threads=cfg.n_threads,
                       lead=cfg.lead)
        if backend == "replay" and cfg.replay_log_dir:
            rc.replay_log = str(resolve_path(cfg.replay_log_dir) / rc.run_id(cfg.recorded_backend) / rf.CALLS_FILE)
        rc.run_dir = str(Path(runs_dir) / rc.run_id())
        out.append(rc)
    return out


def notebook_parameters(rc: RunConfig) -> dict[str, Any]:
    """The papermill parameters of ``02_interaction`` for one run (the names of its parameters cell)."""
    return {"robot": rc.robot, "ablation": rc.ablation, "backend": rc.backend, "model": rc.model or "",
            "base_url": rc.base_url or "", "seed": rc.seed, "scenario_file": str(resolve_path(rc.scenario_file)),
            "scenarios": list(rc.scenarios), "arm": rc.arm, "run_dir": rc.run_dir or "",
            "replay_log": rc.replay_log or "", "recorded_backend": rc.recorded_backend, "n_threads": rc.n_threads or 0,
            "lead": rc.lead}


def execute_notebook(notebook: str, output: str, parameters: dict[str, Any], kernel: str = KERNEL,
                     execution_timeout_s: float | None = None) -> str:
    """Run one notebook with papermill from the project root (a top-level function, so executors can ship it).

    Args:
        execution_timeout_s: papermill's ``execution_timeout`` (seconds per cell; ``None``: no limit).
    """
    import papermill
    from traitlets.config import Config

    from robochar.util.kernel import QUIET_SHUTDOWN

    # Every kernel ipykernel starts over plain TCP logs "Kernel is running over TCP without encryption" (ipykernel
    # >= 7.3, kernelapp.init_sockets), once per notebook of the sweep. "auto": jupyter_client provisions CurveZMQ
    # keys when the kernelspec declares support (``ipykernel install`` writes it), which is what the warning asks
    # for; a kernel that does not declare it starts unencrypted as before.
    # The kernel manager leaves out the SIGINT jupyter_client sends before every shutdown, which ipykernel reports as
    # "KeyboardInterrupt caught in kernel" when it lands mid-message (robochar.util.kernel).
    kernel_config = Config({"KernelManager": {"transport_encryption": "auto"},
                            "NotebookClient": {"kernel_manager_class": QUIET_SHUTDOWN}})
    Path(output).parent.mkdir(parents=True, exist_ok=True)
    timeout = None if execution_timeout_s is None else max(1, int(round(execution_timeout_s)))
    # cwd: the checkout root; in an installed wheel PROJECT_ROOT is the package folder, whose modules (trace.py, ...)
    # would shadow others on the kernel's path, so the caller's folder is used (every parameter path is absolute)
    cwd = PROJECT_ROOT if (PROJECT_ROOT / "pyproject.toml").is_file() else Path.cwd()
    papermill.execute_notebook(str(resolve_path(notebook)), output, parameters=parameters, kernel_name=kernel,
                               cwd=str(cwd), progress_bar=False, log_output=False, execution_timeout=timeout,
                               config=kernel_config)
    return output


#: In ``<runs_dir>/_notebooks/``: the llama.cpp threads each local run uses from its next call on
#: (:data:`robochar.llm.local_pool.ENV_THREADS_FILE`).
THREADS_FILE = "llm_threads"


def write_threads(path: Path, threads: int) -> None:
    """Write the live thread count atomically (a run reading it never sees a half-written file)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(f"{int(threads)}\n", encoding="utf-8")
    tmp.replace(path)


def _set_environment(values: dict[str, str]) -> None:
    """Worker initializer: environment for the notebook kernels this worker starts (papermill passes its own)."""
    os.environ.update(values)


def _executor(cfg: SweepConfig, threads_file: Path | None = None) -> tuple[Executor, Any]:
    if cfg.dask_address:
        from distributed import Client

        client = Client(cfg.dask_address)
        return client.get_executor(), client
    if threads_file is None:
        return ProcessPoolExecutor(max_workers=cfg.workers), None
    from robochar.llm.local_pool import ENV_THREADS_FILE

    return ProcessPoolExecutor(max_workers=cfg.workers, initializer=_set_environment,
                               initargs=({ENV_THREADS_FILE: str(threads_file)},)), None


def outcomes(cfg: SweepConfig, todo: list[RunConfig], executed: Path) -> Iterator[tuple[RunConfig, BaseException | None]]:
    """Run the notebooks, yielding (run, exception or None) as each finishes: one after the other in this process
    with one worker, else through the executor."""
    jobs = [(rc, str(executed / f"{Path(rc.run_dir).name}.ipynb")) for rc in todo]
    if cfg.workers <= 1 and not cfg.dask_address:
        for rc, out in jobs:
            try:
                execute_notebook(INTERACTION_NOTEBOOK, out, notebook_parameters(rc), cfg.kernel,
                                 cfg.execution_timeout_s)
                yield rc, None
            except Exception as exc:  # noqa: BLE001 - reported per run, the sweep goes on
                yield rc, exc
        return
    threads_file = None
    if not cfg.dask_address and cfg.n_threads is None and any(rc.backend == "local" for rc in todo):
        threads_file = executed / THREADS_FILE
        write_threads(threads_file, threads_per_run(cfg.workers))
    executor, client = _executor(cfg, threads_file)
    try:
        futures = {executor.submit(execute_notebook, INTERACTION_NOTEBOOK, out, notebook_parameters(rc), cfg.kernel,
                                   cfg.execution_timeout_s): rc
                   for rc, out in jobs}
        left = len(futures)
        for fut in as_completed(futures):
            left -= 1
            if threads_file is not None and 0 < left < cfg.workers:  # a core was given back: the last runs take it
                write_threads(threads_file, threads_per_run(left))
            yield futures[fut], fut.exception()
    finally:
        executor.shutdown(wait=True)
        if client is not None:
            client.close()


def plan(cfg: SweepConfig) -> tuple[list[RunConfig], list[RunConfig]]:
    """Split the grid into runs to do and finished runs to skip."""
    todo, skip = [], []
    for rc in grid(cfg):
        (skip if rf.is_finished(Path(rc.run_dir)) and not cfg.force else todo).append(rc)
    return todo, skip


#: What a recorded run keeps (``data/recorded/<run id>/``): enough to replay it and to check the replay.
#: ``arm_frames.npz`` (robochar.sim.frames.FRAMES_FILE) is the arm's keyframes, which Fig. 5 is drawn from.
RECORDED_FILES = (rf.DONE_MARKER, rf.CALLS_FILE, rf.TRACE_FILE, rf.CONFIG_FILE, rf.METRICS_FILE, rf.REFLECTIONS_FILE,
                  "seed", "git_sha", "arm_frames.npz")


def record_runs(runs: list[RunConfig], dest: str | Path, require_clean: bool = False) -> list[Path]:
    """Copy finished runs' call logs (and their trace, config, metrics, arm keyframes) to ``dest/<run id>/`` for later replay.

    Args:
        runs: The runs to record.
        dest: The recording folder (e.g. ``data/recorded``).
        require_clean: Record only runs made from a clean commit (their ``config.json`` says ``git.dirty`` false);
            checked for every run before anything is copied.

    Raises:
        FileNotFoundError: a run is not finished (nothing is copied for it).
        ValueError: ``require_clean`` and a run was made from a dirty work tree (names it; nothing is copied).
    """
    if require_clean:
        dirty = [Path(rc.run_dir).name for rc in runs if rf.is_finished(Path(rc.run_dir))
                 and ((rf.load_run(Path(rc.run_dir))["config"].get("git") or {}).get("dirty") is not False)]
        if dirty:
            raise ValueError(f"--record-to records only runs made from a clean commit; made from a dirty work tree: "
                             f"{', '.join(dirty)} (commit, then run them again with --force)")
    out = []
    for rc in runs:
        src = Path(rc.run_dir)
        if not rf.is_finished(src):
            raise FileNotFoundError(f"{src} is not a finished run; nothing recorded for it")
        target = resolve_path(dest) / src.name
        target.mkdir(parents=True, exist_ok=True)
        for name in RECORDED_FILES:
            if (src / name).is_file():
                shutil.copy2(src / name, target / name)
        out.append(target)
    return out


def resolve_parallelism(cfg: SweepConfig, todo: list[RunConfig]) -> SweepConfig:
    """``cfg`` with ``workers=0`` resolved (:func:`auto_workers`); with several workers on this machine each local
    run of ``todo`` gets :func:`threads_per_run` llama.cpp threads unless ``cfg.n_threads`` says otherwise."""
    workers = cfg.workers or (1 if cfg.dask_address else auto_workers(len(todo)))
    if workers > 1 and not cfg.dask_address and cfg.n_threads is None:
        for rc in todo:
            if rc.backend == "local":
                rc.n_threads = threads_per_run(workers)
    return dataclasses.replace(cfg, workers=workers)


def run_figure_notebooks(cfg: SweepConfig, workers: int = 1) -> list[str]:
    """Execute :data:`FIGURE_NOTEBOOKS` on ``cfg.runs_dir``'s runs of ``cfg``'s story, saving to ``cfg.out_dir``
    (``cfg.kernel``, ``cfg.execution_timeout_s`` per cell).

    Args:
        workers: Notebooks at once (a ``ProcessPoolExecutor`` when > 1; they share ``out_dir/manifest.json``, which
            :func:`robochar.experiments.results.figures.record_figure` writes under a lock). Measured on 2 idle cores: the
            six take 110 s one after the other, most of it matplotlib and the judge's embedder, one core each.

    Returns:
        The executed notebooks' paths, in the order of :data:`FIGURE_NOTEBOOKS`.

    Raises:
        Exception: The first failed notebook's error (papermill's ``PapermillExecutionError``), after the others
            finished.
    """
    from robochar.experiments.world.scenarios import load_scenario_file

    story = load_scenario_file(resolve_path(cfg.scenario_file)).name  # the figures show this story's runs
    runs_dir = resolve_path(cfg.runs_dir)
    params = {"runs_dir": str(runs_dir), "out_dir": str(resolve_path(cfg.out_dir)), "scenario_name": story}
    jobs = [(nb, str(runs_dir / EXECUTED_DIR / Path(nb).name)) for nb in FIGURE_NOTEBOOKS]
    if workers <= 1:
        for nb, out in jobs:
            execute_notebook(nb, out, params, cfg.kernel, cfg.execution_timeout_s)
        return [out for _, out in jobs]
    with ProcessPoolExecutor(max_workers=min(workers, len(jobs))) as pool:
        futures = [pool.submit(execute_notebook, nb, out, params, cfg.kernel, cfg.execution_timeout_s)
                   for nb, out in jobs]
        errors = [f.exception() for f in futures]
    for exc in errors:
        if exc is not None:
            raise exc
    return [out for _, out in jobs]
