"""notebooks/04_arm_actions.ipynb runs under papermill with the quick flag and records its metrics."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

NOTEBOOK = Path(__file__).resolve().parent.parent / "notebooks" / "04_arm_actions.ipynb"


def test_notebook_outputs_are_cleared_in_git():
    import nbformat

    nb = nbformat.read(NOTEBOOK, as_version=4)
    assert nb.metadata["kernelspec"]["name"] == "robochar"
    assert any("parameters" in c.metadata.get("tags", []) for c in nb.cells)
    assert all(not c.get("outputs") for c in nb.cells if c.cell_type == "code")


@pytest.mark.notebook
def test_arm_notebook_quick_run_records_metrics(tmp_path):
    papermill = pytest.importorskip("papermill")
    run, figs = tmp_path / "run", tmp_path / "figs"
    papermill.execute_notebook(str(NOTEBOOK), str(tmp_path / "out.ipynb"), kernel_name="robochar",
                               parameters={"quick": True, "out_dir": str(run), "figures_dir": str(figs),
                                           "speed": 1.5},
                               cwd=str(NOTEBOOK.parent.parent))
    metrics = json.loads((run / "metrics.json").read_text())
    assert metrics["n_actions"] == 3 and metrics["success_rate"] == 1.0
    assert metrics["max_waypoint_error_m"] < 0.015
    assert metrics["skill_metrics"]["02_tap_counter"]["taps"] == 2
    config = json.loads((run / "config.json").read_text())
    assert config["motion"]["speed"] == 1.5 and config["seed"] == 0
    for key in ("fig5_paper_actions", "fig5a_making_tea", "fig5b_holding_a_flower", "fig5c_sway_and_twirl"):
        assert Path(metrics["fig5"][key]).stat().st_size > 10_000
    assert Path(metrics["fig5"]["fig5_paper_actions_pdf"]).exists()
    html = Path(metrics["html"]["00_wave"])
    assert html.stat().st_size > 100_000 and "<html" in html.read_text()[:2000].lower()


@pytest.mark.notebook
def test_arm_notebook_runs_a_storys_own_objects(tmp_path):
    papermill = pytest.importorskip("papermill")
    run = tmp_path / "run"
    papermill.execute_notebook(str(NOTEBOOK), str(tmp_path / "out.ipynb"), kernel_name="robochar",
                               parameters={"quick": True, "out_dir": str(run), "figures_dir": str(tmp_path / "figs"),
                                           "scenario_file": "data/scenarios/birthday.yaml", "meshcat_view": False,
                                           "speed": 1.5},
                               cwd=str(NOTEBOOK.parent.parent))
    metrics = json.loads((run / "metrics.json").read_text())
    config = json.loads((run / "config.json").read_text())
    assert [c[0] for c in config["cases"]] == ["hand_over", "hand_over"]
    assert {c[1]["object"] for c in config["cases"]} <= {"birthday_cake", "gift_box", "cocoa", "lemonade", "mug",
                                                          "orange"}
    assert metrics["n_actions"] == 2 and metrics["success_rate"] == 1.0 and metrics["fig5"] == {}
    assert "birthday_cake" in (run / "scene.xml").read_text()
    assert len(list((run / "frames").glob("*.png"))) == 2
