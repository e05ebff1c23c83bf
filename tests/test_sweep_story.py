"""The sweep on a story of a user's own (data/scenarios/birthday.yaml) finishes with that story's figures: the figure
notebooks get the scenario from the sweep (one robot, scripted calls replayed through papermill, arm off)."""

from __future__ import annotations

import json

import pytest
from test_experiments import fake_run

from robochar import DATA_DIR
from robochar.experiments import SweepConfig, run_sweep
from robochar.experiments.sweep import FIGURE_NOTEBOOKS

BIRTHDAY = str(DATA_DIR / "scenarios" / "birthday.yaml")


@pytest.mark.notebook
@pytest.mark.slow
def test_sweep_on_a_users_story_ends_with_its_figures(tmp_path):
    recorded = tmp_path / "recorded"
    fake_run(recorded, robot="adam", scenario_file=BIRTHDAY, scenarios=[])
    out = tmp_path / "figures"
    cfg = SweepConfig(robots=["adam"], seeds=[0], backends=["replay"], recorded_backend="scripted", replay_log_dir=str(recorded),
                      scenario_file=BIRTHDAY, arm=False, runs_dir=str(tmp_path / "runs"), figures=True,
                      out_dir=str(out), progress=False)
    result = run_sweep(cfg)
    assert result["failed"] == {} and result["done"] == ["birthday-adam-none-replay-s0"]
    assert len(result["figures"]) == len(FIGURE_NOTEBOOKS)
    manifest = json.loads((out / "manifest.json").read_text())
    assert len(manifest) >= 5, sorted(manifest)  # every figure notebook recorded its figure(s)
    runs = {r["run_id"] for entry in manifest.values() for r in entry["runs"]}
    assert runs == {"birthday-adam-none-replay-s0"}, manifest  # made from this story's run only
    files = {f for entry in manifest.values() for f in entry["files"]}
    assert files and all((out / f).stat().st_size > 1000 for f in files)
    assert any("morning" in f or "party" in f for f in files), sorted(files)  # the story's own scenario panels
