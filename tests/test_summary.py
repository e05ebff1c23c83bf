"""runs/summary.csv: one row per finished run x scenario, config columns then every metric; load_summary reads it."""

from __future__ import annotations

import csv
import json
import os
import time

import pytest
from test_experiments import fake_run

from robochar.experiments.running.runfolder import (SUMMARY_CONFIG_COLUMNS, SUMMARY_FILE, load_summary, mark_broken,
                                            write_summary)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("runs")
    fake_run(root, robot="adam", scenarios=["I", "II"])
    fake_run(root, robot="caleb", ablation="no_memory", scenarios=["III"])
    broken = fake_run(root, robot="bella", scenarios=["I"])
    mark_broken(broken, "LLMBackendError: the server went away")
    return root


def test_summary_has_a_row_per_run_and_scenario_with_every_metric(runs):
    path = write_summary(runs)
    assert path == runs / SUMMARY_FILE
    with path.open(newline="") as fh:
        rows = list(csv.DictReader(fh))
    header = list(rows[0])
    assert header[: len(SUMMARY_CONFIG_COLUMNS) + 1] == [*SUMMARY_CONFIG_COLUMNS, "scenario_id"]
    assert [(r["robot"], r["ablation"], r["scenario_id"]) for r in rows] == [
        ("adam", "none", "I"), ("adam", "none", "II"), ("caleb", "no_memory", "III")]  # the broken run is left out
    for row in rows:
        metrics = json.loads((runs / row["run_id"] / "metrics.json").read_text())["scenarios"][row["scenario_id"]]
        for name, value in _leaves(metrics):
            assert name in row, name
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                assert float(row[name]) == pytest.approx(value)


def _leaves(values: dict, prefix: str = ""):
    """(``a.b.c`` column name, value) of every non-dict leaf of nested metrics."""
    for key, value in values.items():
        if isinstance(value, dict):
            yield from _leaves(value, f"{prefix}{key}.")
        else:
            yield f"{prefix}{key}", value


def test_load_summary_is_a_dataframe_and_follows_new_runs(runs):
    frame = load_summary(runs)
    assert len(frame) == 3 and set(frame["robot"]) == {"adam", "caleb"}
    assert frame["seed"].dtype.kind == "i" and frame["scenario_id"].tolist() == ["I", "II", "III"]
    past = time.time() - 3600
    os.utime(runs / SUMMARY_FILE, (past, past))  # a run finished after the table was written
    fake_run(runs, robot="bella", ablation="no_emotion", scenarios=["IV"])
    assert len(load_summary(runs)) == 4


def test_broken_run_has_its_error_and_no_done(runs):
    broken = runs / "exam_week-bella-none-scripted-s0-I"
    assert not (broken / "DONE").exists() and "server went away" in (broken / "error.txt").read_text()
