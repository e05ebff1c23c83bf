"""notebooks/06_personality_fidelity.ipynb: one parameters cell; a small structure-only run under papermill makes the
behaviour table and figure from its run folder."""

from __future__ import annotations

import json

import pytest

from robochar import PROJECT_ROOT

NOTEBOOK = PROJECT_ROOT / "notebooks" / "06_personality_fidelity.ipynb"


def test_notebook_has_one_parameters_cell():
    import nbformat

    nb = nbformat.read(NOTEBOOK, as_version=4)
    tagged = [c for c in nb.cells if "parameters" in c.metadata.get("tags", [])]
    assert len(tagged) == 1
    for knob in ("backend", "n_profiles", "items_per_trait", "n_situations", "seed", "out_dir"):
        assert f"\n{knob} = " in "\n" + tagged[0].source
    assert all(not c.outputs for c in nb.cells if c.cell_type == "code")


@pytest.mark.notebook
def test_structure_only_run_makes_the_behaviour_table_and_figure(tmp_path):
    import papermill as pm

    pm.execute_notebook(str(NOTEBOOK), str(tmp_path / "executed.ipynb"), kernel_name="robochar", progress_bar=False,
                        parameters={"backend": "first-option", "n_profiles": 8, "n_situations": 2, "n_boot": 100,
                                    "out_dir": str(tmp_path / "runs"), "run_id": "nb"},
                        cwd=str(NOTEBOOK.parent))
    run = tmp_path / "runs" / "nb"
    beh = json.loads((run / "behaviour.json").read_text())
    assert beh["n_profiles"] == 8 and beh["n_turns"] == 16
    assert (run / "behaviour_by_trait.png").stat().st_size > 10_000
    assert (run / "DONE").is_file() and not (run / "inventory.json").exists()
