"""robochar.pipeline.PIPELINE_STAGES (the stages Fig. 1 is drawn from) agrees with the code.

Every declared module and entry point exists; every output is recorded where a flow can be (a StepTrace field, a key
of a run's trace row, a kind of stored memory), and every StepTrace field that is not bookkeeping is some stage's
output, so a stage or field added to ``Character.step`` without its declaration fails here; every input is written
by a stage or comes from outside; and the overview figure draws one box per stage.
"""

from __future__ import annotations

import dataclasses
import importlib

import pytest
from test_experiments import fake_run

from robochar.memory.records import KINDS
from robochar.pipeline import (BOOKKEEPING_FIELDS, EXTERNAL_INPUTS, GROUPS, PIPELINE_STAGES, edges, producers,
                               stage)
from robochar.trace import StepTrace

STEP_FIELDS = {f.name for f in dataclasses.fields(StepTrace)}


@pytest.fixture(scope="module")
def run_row_keys(tmp_path_factory) -> set[str]:
    from robochar.experiments import load_run

    run = load_run(fake_run(tmp_path_factory.mktemp("runs"), scenarios=["I"]))
    return set(run["trace"][0])


@pytest.mark.parametrize("s", PIPELINE_STAGES, ids=lambda s: s.key)
def test_every_declared_module_and_entry_exists(s):
    target = importlib.import_module(s.module)
    for part in s.entry.split("."):
        target = getattr(target, part)
    assert callable(target), f"{s.module}.{s.entry}"
    assert s.group in GROUPS and s.when in ("turn", "day") and s.outputs


def test_the_step_trace_covers_the_declared_outputs_and_nothing_is_undeclared(run_row_keys):
    outputs = {flow for s in PIPELINE_STAGES for flow in s.outputs}
    recorded = STEP_FIELDS | run_row_keys | set(KINDS)
    assert outputs <= recorded, f"declared outputs recorded nowhere: {sorted(outputs - recorded)}"
    undeclared = STEP_FIELDS - outputs - set(BOOKKEEPING_FIELDS)
    assert not undeclared, f"StepTrace fields no stage declares: {sorted(undeclared)} (robochar/pipeline.py)"
    assert set(BOOKKEEPING_FIELDS) <= STEP_FIELDS
    # the stages of Character.step write StepTrace fields; the run loop's (arm, Ella) write its trace rows
    assert {"arm", "human"} <= run_row_keys and {"arm", "human"} <= outputs


def test_every_input_is_written_by_a_stage_or_comes_from_outside():
    made = producers()  # raises when two stages write one flow
    for s in PIPELINE_STAGES:
        missing = [flow for flow in s.inputs if flow not in made and flow not in EXTERNAL_INPUTS]
        assert not missing, (s.key, missing)
    assert stage("reflection").when == "day" and stage("appraisal").llm and stage("choice").llm
    feedback = {(a, b) for a, b, _, back in edges() if back}
    assert {("episode", "retrieval"), ("reflection", "retrieval"), ("emotion", "mood")} <= feedback
    with pytest.raises(KeyError, match="stages: percept"):
        stage("nonexistent")


def test_the_overview_draws_every_declared_stage():
    import matplotlib.pyplot as plt

    from robochar.experiments.results.fig_overview import layers, layout, overview_figure

    centres, bands = layout()
    assert set(centres) == {s.key for s in PIPELINE_STAGES} and set(bands) == set(GROUPS)
    col = layers()
    assert all(col[a] < col[b] for a, b, _, back in edges() if not back)  # every forward flow goes left to right
    fig = overview_figure()
    texts = " ".join(t.get_text() for t in fig.axes[0].texts)
    assert all(s.title.split()[0] in texts for s in PIPELINE_STAGES)
    plt.close(fig)
