"""The sweep on a cluster: a Dask LocalCluster (two worker processes on 127.0.0.1) runs a small sweep through
``dask_address`` (the CLI's ``--dask``), and its run folders equal those of the same sweep run locally."""

from __future__ import annotations

from pathlib import Path

import pytest
from test_sweep import recorded  # noqa: F401 - the two recorded one-scenario runs (fixture)

from robochar.experiments import SweepConfig, canonical, load_run, run_sweep
from robochar.experiments.running.runfolder import CALLS_FILE, SUMMARY_FILE, load_summary, read_jsonl

ROBOTS = ["adam", "caleb+no_memory"]


def _sweep(recorded: Path, runs: Path, **kw) -> SweepConfig:
    return SweepConfig(robots=ROBOTS, seeds=[0], backends=["replay"], recorded_backend="scripted",
                       replay_log_dir=str(recorded),
                       scenarios=["I"], arm=False, runs_dir=str(runs), figures=False, progress=False, **kw)


def _untimed(frame):
    return frame[[c for c in frame.columns if not c.endswith(("seconds", "_s"))]].sort_values(["run_id", "scenario_id"])


@pytest.mark.notebook
@pytest.mark.slow
def test_dask_sweep_equals_the_local_sweep(recorded, tmp_path):
    from distributed import Client, LocalCluster

    local = run_sweep(_sweep(recorded, tmp_path / "local"))
    assert local["failed"] == {} and len(local["done"]) == 2
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster:
        assert len(cluster.workers) == 2
        result = run_sweep(_sweep(recorded, tmp_path / "dask", dask_address=cluster.scheduler_address))
        with Client(cluster.scheduler_address) as client:  # the runs were tasks of this cluster's scheduler
            prefixes = client.run_on_scheduler(lambda dask_scheduler: sorted(dask_scheduler.task_prefixes))
    assert "execute_notebook" in prefixes, prefixes
    assert result["failed"] == {} and result["done"] == local["done"]
    for run_id in local["done"]:
        here, there = load_run(tmp_path / "local" / run_id), load_run(tmp_path / "dask" / run_id)
        assert canonical(there["trace"]) == canonical(here["trace"])
        assert canonical(there["metrics"]["scenarios"]) == canonical(here["metrics"]["scenarios"])
        timing = ("latency", "per_s", "wall", "time", "seconds")  # summary fields measured on the clock of the worker
        assert {k: v for k, v in canonical(there["metrics"]["summary"]).items() if not any(t in k for t in timing)} \
            == {k: v for k, v in canonical(here["metrics"]["summary"]).items() if not any(t in k for t in timing)}
        assert canonical(there["reflections"]) == canonical(here["reflections"])
        calls_here, calls_there = (read_jsonl(d / run_id / CALLS_FILE) for d in (tmp_path / "local", tmp_path / "dask"))
        assert [c["request_hash"] for c in calls_there] == [c["request_hash"] for c in calls_here]
        assert [c["raw"] for c in calls_there] == [c["raw"] for c in calls_here]
        assert {p.name for p in (tmp_path / "dask" / run_id).iterdir()} == \
            {p.name for p in (tmp_path / "local" / run_id).iterdir()}
    assert (tmp_path / "dask" / SUMMARY_FILE).is_file()
    dask_table, local_table = load_summary(tmp_path / "dask"), load_summary(tmp_path / "local")
    assert len(dask_table) == 2 and _untimed(dask_table).reset_index(drop=True).equals(
        _untimed(local_table).reset_index(drop=True))


@pytest.mark.slow
def test_adaptation_runs_on_a_dask_cluster_equal_those_played_here(tmp_path):
    """The adaptation month's --dask-address: two short structure runs as tasks of a LocalCluster on 127.0.0.1 give
    the days of the same runs played in this process."""
    from distributed import Client, LocalCluster

    from robochar.experiments.adaptation import ADAPTATION_FILE, main

    base = ["--days", "2", "--situations-per-day", "2", "--backend", "structure", "--no-arm", "--people", "mara",
            "--robots", "full", "no_memory", "--seeds", "0"]
    assert main(base + ["--runs-dir", str(tmp_path / "here")]) == 0
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster:
        assert main(base + ["--runs-dir", str(tmp_path / "dask"), "--dask-address", cluster.scheduler_address]) == 0
        with Client(cluster.scheduler_address) as client:
            prefixes = client.run_on_scheduler(lambda dask_scheduler: sorted(dask_scheduler.task_prefixes))
    assert "play" in prefixes, prefixes
    untimed = lambda rows: [{k: v for k, v in r.items() if k not in ("llm_seconds", "day_seconds")} for r in rows]
    for name in ("adaptation-mara-full-structure-s0-d2", "adaptation-mara-no_memory-structure-s0-d2"):
        here, there = (read_jsonl(tmp_path / d / name / ADAPTATION_FILE) for d in ("here", "dask"))
        assert canonical(untimed(there)) == canonical(untimed(here))
