"""The figure notebooks, executed by papermill on recorded run folders: every figure as PNG + PDF, and a README
that names the runs that made each."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from test_experiments import fake_run

from robochar.experiments import figures as F
from robochar.experiments.runfolder import find_runs
from robochar.experiments.sweep import FIGURE_NOTEBOOKS, execute_notebook

ROBOTS = (("adam", "none"), ("bella", "none"), ("caleb", "no_memory"))
SCENARIOS = ["III", "IV"]


@pytest.fixture(scope="module")
def runs_dir(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("runs")
    for robot, ablation in ROBOTS:
        fake_run(root, robot=robot, ablation=ablation, scenarios=SCENARIOS)
    (root / "unfinished").mkdir()  # a broken run folder: figures skip it
    (root / "unfinished" / "trace.jsonl").write_text("{}\n")
    return root


def test_figure_data_comes_from_the_run_folders(runs_dir):
    runs = find_runs(runs_dir)
    assert len(runs) == 3
    assert list(F.group_runs(runs)) == ["Adam", "Bella", "Caleb (no memory)"]
    df = F.metrics_frame(runs)
    assert len(df) == 3 * 2
    for r in runs:
        for sid, m in r["metrics"]["scenarios"].items():
            row = df[(df.run_id == r["config"]["run_id"]) & (df.scenario == sid)].iloc[0]
            assert row.valence == m["valence"] and row.action == m["action"]
    t1 = F.table_one(runs)
    assert list(t1["Robot"]) == ["Adam", "Bella"]  # ablated robots are not rows of Table I
    assert t1.set_index("Robot").loc["Bella", "Agreeableness"] == "High"  # Table I
    assert t1.set_index("Robot").loc["Adam", "Extra Specification"] == "Calm, Structured, Efficient"


@pytest.mark.notebook
def test_figure_notebooks_write_every_figure(runs_dir, tmp_path):
    out = tmp_path / "figures"
    for nb in FIGURE_NOTEBOOKS:
        execute_notebook(nb, str(tmp_path / Path(nb).name), {"runs_dir": str(runs_dir), "out_dir": str(out)})
    expected = ["table1_from_runs", "fig5_scenario_III", "fig6_scenario_IV", "fig_affect", "fig_ablation",
                "fig_actions"]
    for name in expected:
        for ext in ("png", "pdf"):
            f = out / f"{name}.{ext}"
            assert f.is_file() and f.stat().st_size > 5000, f
    manifest = json.loads((out / "manifest.json").read_text())
    assert sorted(manifest) == sorted(expected)
    run_ids = sorted(r["config"]["run_id"] for r in find_runs(runs_dir))
    assert sorted(r["run_id"] for r in manifest["fig5_scenario_III"]["runs"]) == run_ids
    readme = (out / "README.md").read_text()
    assert all(f"## {name}" in readme for name in expected) and all(f"`{rid}`" in readme for rid in run_ids)
    assert "schema-fake" in readme  # says plainly which model made them
