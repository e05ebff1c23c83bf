"""notebooks/01_personality_generation.ipynb: papermill on the embedded model, then nbval replaying that run."""

from __future__ import annotations

import json
import subprocess
import sys

import pandas as pd
import pytest

from robochar import PROJECT_ROOT
from robochar.personality import TRAITS, load_personality, random_traits

NOTEBOOK = PROJECT_ROOT / "notebooks" / "01_personality_generation.ipynb"
KERNEL = "robochar"


def _params(tmp_path, backend: str, run_id: str, figures: str) -> dict:
    return {"backend": backend, "quick": True, "seed": 0, "out_dir": str(tmp_path / "runs"), "run_id": run_id,
            "figures_dir": str(tmp_path / figures)}


def test_notebook_has_one_parameters_cell_and_the_project_kernel():
    import nbformat

    nb = nbformat.read(NOTEBOOK, as_version=4)
    tagged = [c for c in nb.cells if "parameters" in c.metadata.get("tags", [])]
    assert len(tagged) == 1
    for knob in ("backend", "seed", "modes", "description_text", "out_dir", "quick", "figures_dir"):
        assert f"\n{knob} = " in "\n" + tagged[0].source
    assert nb.metadata.kernelspec == {"name": KERNEL, "display_name": "robochar (.venv)", "language": "python"}
    code = [c for c in nb.cells if c.cell_type == "code"]
    assert "metrics.json" in code[-1].source
    checked = [c for c in code if c.source.startswith("# NBVAL_CHECK_OUTPUT")]
    assert all(c.outputs for c in checked) and all(not c.outputs for c in code if c not in checked)


@pytest.mark.notebook
@pytest.mark.embedded
def test_notebook_runs_on_the_embedded_model_and_replays_under_nbval(tmp_path):
    import papermill as pm

    pm.execute_notebook(str(NOTEBOOK), str(tmp_path / "executed.ipynb"), kernel_name=KERNEL, progress_bar=False,
                        parameters=_params(tmp_path, "local", "embedded", "figures"), cwd=str(NOTEBOOK.parent))
    run = tmp_path / "runs" / "embedded"
    metrics = json.loads((run / "metrics.json").read_text())
    assert metrics["backend"] == "local" and metrics["profiles_valid"] is True
    assert metrics["modes"] == ["traits", "description", "random"]
    assert metrics["traits"]["traits"] == load_personality("Adam").traits.as_labels()
    assert metrics["extra_specification"]["traits"] == ["Calm", "Structured", "Efficient"]
    assert metrics["traits"]["random"] == random_traits(0).as_labels()
    assert metrics["traits"]["description"]["openness"] == "High"  # "curious ... explore"
    assert metrics["llm_calls"] >= 4 and metrics["completion_tokens"] > 0
    assert metrics["failed_calls"] == metrics["repairs"]  # every bad reply was repaired, none left unrepaired
    config = json.loads((run / "config.json").read_text())
    assert config["seed"] == 0 and config["llm"]["backend"] == "local" and "git_sha" in config
    assert len((run / "llm_calls.jsonl").read_text().splitlines()) == metrics["llm_calls"]
    assert sorted(p.name for p in (run / "profiles").glob("*.yaml")) == [
        "description_dora.yaml", "random_rex.yaml", "traits_adam.yaml"]

    table = pd.read_csv(tmp_path / "figures" / "table1_from_profiles.csv", index_col="Robot")
    for name in ("Adam", "Bella", "Caleb"):
        profile = load_personality(name)
        assert table.loc[name, "Extra Specification"] == ", ".join(profile.extra_specification)
        assert [table.loc[name, t.capitalize()] for t in TRAITS] == list(profile.traits.as_labels().values())
    png = (tmp_path / "figures" / "table1_from_profiles.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10_000

    # nbval (output check of the Table I cell) on the notebook prepared to replay the recorded run exactly
    replay_nb = tmp_path / "replay.ipynb"
    pm.execute_notebook(str(NOTEBOOK), str(replay_nb), kernel_name=KERNEL, prepare_only=True,
                        parameters=_params(tmp_path, f"replay:{run / 'llm_calls.jsonl'}", "replay", "figures2"))
    result = subprocess.run(
        [sys.executable, "-m", "pytest", "--nbval-lax", "--nbval-kernel-name", KERNEL, "-p", "no:cacheprovider",
         "-q", str(replay_nb)], cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stdout[-4000:] + result.stderr[-2000:]
    replayed = json.loads((tmp_path / "runs" / "replay" / "metrics.json").read_text())
    assert replayed["backend"] == "replay"
    for key in ("traits", "extra_specification", "llm_calls", "repairs", "prompt_tokens", "completion_tokens"):
        assert replayed[key] == metrics[key], key
    for path in (run / "profiles").glob("*.yaml"):
        assert (tmp_path / "runs" / "replay" / "profiles" / path.name).read_text() == path.read_text()
