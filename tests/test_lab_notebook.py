"""notebooks/05_talk_to_a_robot.ipynb non-interactively: papermill plays the parameters' utterances (scripted LLM,
real chromadb, MuJoCo arm and meshcat), then nbval runs the same prepared notebook."""

from __future__ import annotations

import json
import subprocess
import sys

import nbformat
import pytest

from robochar import PROJECT_ROOT
from test_lab import CELEBRATE, HAPPY, SARCASM, replies_for

NOTEBOOK = PROJECT_ROOT / "notebooks" / "05_talk_to_a_robot.ipynb"


def test_notebook_is_generated_with_one_parameters_cell_and_no_outputs():
    nb = nbformat.read(NOTEBOOK, as_version=4)
    tagged = [c for c in nb.cells if "parameters" in c.metadata.get("tags", [])]
    assert len(tagged) == 1
    for knob in ("robot", "traits", "ablation", "backend", "utterances", "reflect_after", "forget_id", "runs_dir"):
        assert f"\n{knob} = " in "\n" + tagged[0].source
    assert nb.metadata.kernelspec["name"] == "robochar"
    assert all(not c.outputs for c in nb.cells if c.cell_type == "code")


@pytest.mark.notebook
@pytest.mark.slow
def test_notebook_plays_its_utterances_under_papermill_and_nbval(tmp_path):
    import papermill as pm

    replies = replies_for((SARCASM, "Rough one? I saved you some ice cream for emergencies."),
                          (HAPPY, "That is wonderful news, I am so proud of you!", CELEBRATE))
    params = {"robot": "bella", "backend": "scripted", "lead": "llm", "scripted_replies": replies, "run_id": "nb05",
              "runs_dir": str(tmp_path / "runs"), "reflect_after": False,
              "forget_id": "seed-student-id-last-semester",
              "utterances": [{"utterance": u, "cues": c} for u, c in (SARCASM, HAPPY)]}
    executed = tmp_path / "executed.ipynb"
    pm.execute_notebook(str(NOTEBOOK), str(executed), kernel_name="robochar", cwd=str(tmp_path), parameters=params)
    run = tmp_path / "runs" / "nb05"
    metrics = json.loads((run / "metrics.json").read_text())
    assert metrics["n_turns"] == 2 and metrics["robot"] == "Bella" and metrics["backend"] == "scripted"
    first, second = metrics["turns"]
    assert first["sarcasm"] is True and second["sarcasm"] is False
    assert first["action"] == "slide_plate" and first["arm_success"] is True
    assert first["provenance"] == {"speech": "llm", "thought": "llm", "intended_meaning": "llm"}
    # two seed episodes of last semester and the two turns, less the forgotten student-ID episode
    assert metrics["memories"]["episodic"] == 3
    assert (run / "mood.png").stat().st_size > 5_000
    assert "<html" in (run / "arm_last_motion.html").read_text()[:2000].lower()
    nb = nbformat.read(executed, as_version=4)
    text = "\n".join(o.get("text", "") for c in nb.cells if c.cell_type == "code" for o in c.outputs)
    assert "forgot: ['seed-student-id-last-semester']" in text and "That is wonderful news" in text
    assert "metrics: " in text and str(run) in text  # says where it wrote
    widgets = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs
               if "application/vnd.jupyter.widget-view+json" in o.get("data", {})]
    assert widgets  # the controls
    assert any("image/png" in o.get("data", {}) for o in nb.cells[-2].outputs)  # the mood plot, inline

    prepared = tmp_path / "prepared.ipynb"
    pm.execute_notebook(str(NOTEBOOK), str(prepared), kernel_name="robochar", prepare_only=True,
                        parameters={**params, "run_id": "nb05-nbval"})
    result = subprocess.run([sys.executable, "-m", "pytest", "--nbval-lax", "--nbval-kernel-name", "robochar",
                             "-p", "no:cacheprovider", "-q", str(prepared)], cwd=tmp_path, capture_output=True,
                            text=True, timeout=600)
    assert result.returncode == 0, result.stdout[-4000:]
    again = json.loads((tmp_path / "runs" / "nb05-nbval" / "metrics.json").read_text())
    assert [t["said"] for t in again["turns"]] == [t["said"] for t in metrics["turns"]]
