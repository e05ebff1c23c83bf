"""The sweep: the grid, papermill runs that replay recorded call logs exactly, resume (skip finished, redo broken)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from test_experiments import fake_run

from robochar.experiments import PAPER_ROBOTS, SweepConfig, canonical, grid, load_run, run_sweep
from robochar.experiments.__main__ import main as cli_main
from robochar.experiments.sweep import plan, record_runs


def test_default_grid_is_the_papers_five_robots_times_three_seeds(tmp_path):
    runs = grid(SweepConfig(runs_dir=str(tmp_path)))
    assert list(dict.fromkeys((r.robot, r.ablation) for r in runs)) == list(PAPER_ROBOTS)
    assert len(runs) == 5 * 3 and sorted({r.seed for r in runs}) == [0, 1, 2]
    assert "exam_week-caleb-no_memory-local-s2" in [Path(r.run_dir).name for r in runs]
    assert cli_main.__module__ == "robochar.experiments.__main__"
    from robochar.experiments.__main__ import build_parser

    assert build_parser().parse_args([]).seeds == [0, 1, 2]
    assert build_parser().parse_args(["--seeds", "4", "5", "6", "7"]).seeds == [4, 5, 6, 7]


def test_any_grid_by_option(tmp_path):
    runs = grid(SweepConfig(robots=["adam", "bella"], ablations=["none", "no_memory+no_emotion"], seeds=[0, 1],
                            backends=["local", "replay"], runs_dir=str(tmp_path)))
    assert len(runs) == 2 * 2 * 2 * 2 and len({r.run_dir for r in runs}) == 16
    assert {r.ablation for r in runs} == {"none", "no_memory+no_emotion"}
    own = grid(SweepConfig(robots=["caleb+no_memory"], ablations=["no_emotion"], runs_dir=str(tmp_path)))
    assert own[0].ablation == "no_memory+no_emotion"
    with pytest.raises(ValueError, match="allowed: none or any"):
        grid(SweepConfig(robots=["adam"], ablations=["no_soul"], runs_dir=str(tmp_path)))


@pytest.fixture(scope="module")
def recorded(tmp_path_factory) -> Path:
    """Two recorded runs laid out like data/recorded/<run id>/llm_calls.jsonl."""
    root = tmp_path_factory.mktemp("recorded")
    for robot, ablation in (("adam", "none"), ("caleb", "no_memory")):
        fake_run(root, robot=robot, ablation=ablation, scenarios=["I"])
    return root


@pytest.mark.notebook
def test_sweep_replays_and_resumes(recorded, tmp_path, capsys):
    cfg = SweepConfig(robots=["adam", "caleb+no_memory"], backends=["replay"], recorded_backend="scripted", seeds=[0],
                      replay_log_dir=str(recorded), scenarios=["I"], arm=False, runs_dir=str(tmp_path / "runs"),
                      figures=False, progress=False, workers=2)
    first = run_sweep(cfg)
    assert first["failed"] == {} and len(first["done"]) == 2 and first["skipped"] == []
    summary = Path(first["summary_md"]).read_text()  # the sweep summary: every metric with its interval and n
    assert "## Outcome (observable)" in summary and "(n=" in summary and "INTERNAL" in summary
    for run_id in first["done"]:
        replayed = load_run(tmp_path / "runs" / run_id)
        original = load_run(recorded / run_id.replace("-replay-", "-scripted-"))
        assert canonical(replayed["trace"]) == canonical(original["trace"])  # papermill + replay: exact
    assert (tmp_path / "runs" / "_notebooks" / f"{first['done'][0]}.ipynb").is_file()
    kept = record_runs(grid(cfg), tmp_path / "recorded")
    assert sorted(p.name for p in kept) == first["done"]
    assert {p.name for p in kept[0].iterdir()} >= {"llm_calls.jsonl", "trace.jsonl", "config.json", "metrics.json"}
    assert not (kept[0] / "memory").exists()

    done_marks = {r: (tmp_path / "runs" / r / "DONE").stat().st_mtime_ns for r in first["done"]}
    second = run_sweep(SweepConfig(**{**cfg.__dict__, "workers": 1}))
    assert second["done"] == [] and sorted(second["skipped"]) == sorted(first["done"])
    assert {r: (tmp_path / "runs" / r / "DONE").stat().st_mtime_ns for r in first["done"]} == done_marks

    broken = tmp_path / "runs" / first["done"][0]
    (broken / "DONE").unlink()  # a run that died before finishing
    (broken / "metrics.json").write_text("{}")
    todo, skip = plan(SweepConfig(**{**cfg.__dict__, "workers": 1}))
    assert [Path(r.run_dir).name for r in todo] == [broken.name]
    third = run_sweep(SweepConfig(**{**cfg.__dict__, "workers": 1}))
    assert third["done"] == [broken.name] and third["skipped"] == [first["done"][1]]
    assert load_run(broken)["metrics"]["scenarios"]["I"]["human"]["valence"] is not None

    assert cli_main(["--robots", "adam", "--backends", "replay", "--runs-dir", str(tmp_path / "runs"),
                     "--scenarios", "I", "--seeds", "0", "--dry-run"]) == 0
    assert "skip " in capsys.readouterr().out


@pytest.mark.notebook
def test_a_failing_run_is_reported_not_hidden(tmp_path):
    cfg = SweepConfig(robots=["bella"], backends=["replay"], replay_log_dir=str(tmp_path / "nothing"), seeds=[0],
                      scenarios=["I"], arm=False, runs_dir=str(tmp_path / "runs"), figures=False, progress=False)
    result = run_sweep(cfg)
    (run_id, error), = result["failed"].items()
    assert run_id == "exam_week-bella-none-replay-s0-I" and "replay log" in error


def test_parallel_local_runs_share_the_cores_and_bad_settings_name_the_field(tmp_path):
    from robochar.experiments.sweep import auto_workers, resolve_parallelism, threads_per_run
    from robochar.llm import LLMSettings

    assert auto_workers(15, cores=2) == 2 and auto_workers(1, cores=2) == 1 and auto_workers(15, cores=64) == 4
    assert threads_per_run(2, cores=2) == 1 and threads_per_run(2, cores=8) == 4 and threads_per_run(3, cores=2) == 1
    cfg = SweepConfig(robots=["adam"], seeds=[0, 1], backends=["local", "replay"], runs_dir=str(tmp_path), workers=2)
    todo, _ = plan(cfg)
    resolved = resolve_parallelism(cfg, todo)
    assert resolved.workers == 2
    assert {(r.backend, r.n_threads) for r in todo} == {("local", threads_per_run(2)), ("replay", None)}
    from robochar.experiments.sweep import notebook_parameters

    local = next(r for r in todo if r.backend == "local")
    assert notebook_parameters(local)["n_threads"] == threads_per_run(2)  # what notebook 02 passes to RunConfig
    import nbformat

    from robochar import PROJECT_ROOT

    nb = nbformat.read(PROJECT_ROOT / "notebooks" / "02_interaction.ipynb", as_version=4)
    (cell,) = [c for c in nb.cells if "parameters" in c.metadata.get("tags", [])]
    knobs = {line.split("=")[0].strip() for line in cell.source.splitlines() if "=" in line and line[:1].isalpha()}
    assert set(notebook_parameters(local)) <= knobs  # papermill would warn "unknown parameter", and ignore it
    assert "n_threads=n_threads or None" in "".join(c.source for c in nb.cells)  # and it reaches RunConfig
    one = SweepConfig(robots=["adam"], seeds=[0], runs_dir=str(tmp_path), workers=1)
    todo, _ = plan(one)
    assert resolve_parallelism(one, todo).workers == 1 and todo[0].n_threads is None  # the LLM layer's default
    auto = SweepConfig(robots=["adam"], seeds=[0, 1, 2], runs_dir=str(tmp_path), workers=0)
    assert resolve_parallelism(auto, plan(auto)[0]).workers == auto_workers(3)
    pinned = SweepConfig(robots=["adam"], seeds=[0, 1], runs_dir=str(tmp_path), workers=2, n_threads=2)
    assert {r.n_threads for r in plan(pinned)[0]} == {2}
    with pytest.raises(ValueError, match="workers must be an integer >= 0"):
        SweepConfig(workers=-1)
    with pytest.raises(ValueError, match=r"LLMSettings\.n_threads must be >= 1 \(got 0\)"):
        LLMSettings(n_threads=0)
    from robochar.experiments.__main__ import build_parser

    assert build_parser().parse_args([]).workers == 0 and build_parser().parse_args([]).threads is None


def test_the_last_runs_take_the_cores_back(tmp_path, monkeypatch):
    """The sweep's workers pass the live-threads file to their kernels; a run reads it at every LLM call."""
    import os

    from robochar.experiments.running.grid import THREADS_FILE, _executor, write_threads
    from robochar.llm.local_pool import ENV_THREADS_FILE, live_threads

    threads_file = tmp_path / "_notebooks" / THREADS_FILE
    write_threads(threads_file, 1)
    executor, client = _executor(SweepConfig(workers=2, runs_dir=str(tmp_path)), threads_file)
    with executor:
        seen = executor.submit(os.getenv, ENV_THREADS_FILE).result(timeout=60)
    assert client is None and seen == str(threads_file)  # what papermill's kernels inherit
    assert ENV_THREADS_FILE not in os.environ  # the sweep's own process is left as it was
    monkeypatch.setenv(ENV_THREADS_FILE, seen)
    assert live_threads(1) == 1
    write_threads(threads_file, 2)  # one run left on 2 cores
    assert live_threads(1) == 2 and threads_file.read_text() == "2\n"
    assert not list(threads_file.parent.glob("*.tmp"))  # written by rename
    threads_file.unlink()
    assert live_threads(1) == 1  # no file: the count the model was loaded with


def test_figures_command_refuses_a_negative_worker_count(tmp_path, capsys):
    from robochar.cli import main

    assert main(["figures", "--runs-dir", str(tmp_path), "--workers", "-1"]) == 2
    assert "--workers must be an integer >= 0" in capsys.readouterr().err


def test_record_to_refuses_a_dirty_tree(monkeypatch, capsys, tmp_path):
    import robochar.experiments.__main__ as cli

    monkeypatch.setattr(cli, "git_info", lambda: {"sha": "f" * 40, "dirty": True})
    monkeypatch.setattr(cli, "run_sweep", lambda cfg: pytest.fail("the sweep must not start"))
    assert cli.main(["--record-to", str(tmp_path / "rec"), "--no-figures", "--runs-dir", str(tmp_path)]) == 2
    assert "--record-to needs a clean commit" in capsys.readouterr().err
    assert not (tmp_path / "rec").exists()


def test_record_runs_refuses_runs_made_from_a_dirty_tree(recorded, tmp_path):
    import shutil

    shutil.copytree(recorded, tmp_path / "runs")  # the module's fixture stays as it is
    cfg = SweepConfig(robots=["adam"], backends=["scripted"], seeds=[0], scenarios=["I"],
                      runs_dir=str(tmp_path / "runs"), figures=False, progress=False)
    runs = [rc for rc in grid(cfg) if Path(rc.run_dir).is_dir()]
    assert runs, "the fixture's run folder"
    config = Path(runs[0].run_dir) / "config.json"
    data = json.loads(config.read_text())
    data["git"] = {"sha": "f" * 40, "dirty": True}
    config.write_text(json.dumps(data))
    with pytest.raises(ValueError, match="dirty work tree: exam_week-adam-none-scripted-s0"):
        record_runs(runs, tmp_path / "rec", require_clean=True)
    assert not (tmp_path / "rec").exists()  # nothing copied
    data["git"]["dirty"] = False
    config.write_text(json.dumps(data))
    assert [p.name for p in record_runs(runs, tmp_path / "rec", require_clean=True)] == [Path(runs[0].run_dir).name]
