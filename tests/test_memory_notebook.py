"""notebooks/03_memory_inspection.ipynb under papermill (kernel ``robochar``) with small parameters and a scripted LLM;
the recorded metrics are checked."""

from __future__ import annotations

import json

import pytest

from robochar import PROJECT_ROOT

NOTEBOOK = PROJECT_ROOT / "notebooks" / "03_memory_inspection.ipynb"


@pytest.mark.notebook
def test_memory_inspection_notebook_runs_and_records_metrics(tmp_path):
    papermill = pytest.importorskip("papermill")
    replies = [json.dumps({"drop": [], "insight": "", "insight_evidence": []}),
               json.dumps({"Mike": "teacher"}),
               json.dumps({"pairs": []})]
    papermill.execute_notebook(
        str(NOTEBOOK), str(tmp_path / "out.ipynb"), kernel_name="robochar", cwd=str(tmp_path),
        parameters={"out_dir": str(tmp_path / "run"), "figure_path": str(tmp_path / "scores.png"),
                    "llm_backend": "scripted", "scripted_replies": replies, "k": 5},
    )
    metrics = json.loads((tmp_path / "run" / "metrics.json").read_text())
    # Scenario II query (Day 2 morning, nervous): last semester's forgotten student ID is among the top memories
    assert "seed-student-id-last-semester" in metrics["top_ids"]
    assert metrics["top_scores"] == sorted(metrics["top_scores"], reverse=True) and len(metrics["top_ids"]) == 5
    assert metrics["forgotten_ids"] == ["seed-student-id-last-semester"]
    assert metrics["n_after_forget"] == metrics["n_before_forget"] - 1
    assert all(metrics["describe_mentions"].values()), metrics["describe_mentions"]
    assert (tmp_path / "scores.png").stat().st_size > 10_000
    assert (tmp_path / "run" / "retrieval_scores.csv").exists()
