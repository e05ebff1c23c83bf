"""notebooks/02_interaction.ipynb executed by papermill on one scenario with the real embedded model and the arm."""

from __future__ import annotations

import json

import papermill
import pytest

from robochar import PROJECT_ROOT
from robochar.experiments import load_run
from robochar.experiments.running.runfolder import read_jsonl

NOTEBOOK = PROJECT_ROOT / "notebooks" / "02_interaction.ipynb"


@pytest.mark.embedded
@pytest.mark.notebook
@pytest.mark.slow
def test_interaction_notebook_on_one_scenario_with_the_embedded_model(tmp_path):
    run_dir = tmp_path / "run"
    out = tmp_path / "02_interaction.out.ipynb"
    papermill.execute_notebook(str(NOTEBOOK), str(out), kernel_name="robochar", cwd=str(PROJECT_ROOT),
                               parameters={"robot": "bella", "backend": "local", "scenarios": ["II"], "arm": True,
                                           "seed": 0, "run_dir": str(run_dir)}, progress_bar=False)
    run = load_run(run_dir)
    assert run["config"]["llm"]["backend"] == "local" and "SmolLM2" in run["config"]["llm"]["model"]
    (row,) = run["trace"]
    assert row["scenario_id"] == "II" and row["step"]["speech"] and row["human"]["utterance"]
    assert row["arm"]["action"] == row["step"]["action"]["name"]
    calls = read_jsonl(run_dir / "llm_calls.jsonl")
    assert {"appraisal", "action", "human_reaction"} <= {c["stage"] for c in calls}
    assert all(c["completion_tokens"] > 0 for c in calls if c["ok"])
    m = run["metrics"]["scenarios"]["II"]
    assert m["llm_calls"] >= 2 and m["human_llm_calls"] >= 1 and m["llm_seconds"] > 0
    assert m["human"]["valence"] == row["human"]["state"]["valence"]
    # The notebook's last cell printed the recorded summary.
    printed = "".join("".join(o.get("text", "")) for c in json.loads(out.read_text())["cells"]
                      for o in c.get("outputs", []))
    assert '"llm_written_share"' in printed
