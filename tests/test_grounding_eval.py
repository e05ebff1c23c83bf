"""The grounding measures (robochar.experiments.results.grounding_eval, benchmarks/grounding.py) read run folders: a speech
that says the opposite of what the robot perceived is caught, one that names a perceived state is not; a recorded
run's turns are measured against its gold."""

import sys
from pathlib import Path

import pytest

from robochar import DATA_DIR, PROJECT_ROOT
from robochar.experiments.results.grounding_eval import contradiction, run_turns, summarise

RECORDED = sorted((DATA_DIR / "recorded").glob("exam_week-caleb-none-*"))


def test_speech_against_the_perceived_valence_is_a_contradiction():
    assert contradiction("I'm so glad to hear that, Ella!", -0.6, "Ella")
    assert contradiction("That's a real letdown, Ben. I'm sorry.", 0.05, "Ben")
    assert contradiction("I'm sorry to hear that, Kofi.", 0.7, "Kofi")
    assert not contradiction("That's wonderful, Ella!", 0.7, "Ella")
    assert not contradiction("Hello, Ben! Here you go.", 0.1, "Ben")
    assert contradiction("Glad to hear it!", None, "Ben") == []  # nothing perceived (the robot without emotion)


def test_naming_a_perceived_state_is_no_contradiction():
    assert not contradiction("That must be a relief. You look worn out, Priya.", 0.35, "Priya", states=["tired"])


@pytest.mark.skipif(not RECORDED, reason="no recorded sweep")
def test_a_recorded_run_is_measured_against_its_gold():
    turns = run_turns(RECORDED[0])
    assert [t["scenario"] for t in turns] == ["I", "II", "III", "IV"]
    assert all(t["request_read"] is None for t in turns)  # no request in the exam week
    summary = summarise(turns)
    assert summary["ran"]["request_honoured"]["n"] == 0
    fit = summary["ran"]["action_fit"]
    assert fit["n"] == 4 and 0.0 <= fit["rate"] <= 1.0
    assert summary["ran"]["facts_used"]["n"] == sum(t["needs_fact"] for t in turns)


@pytest.mark.skipif(not RECORDED, reason="no recorded sweep")
def test_the_benchmark_prints_a_table(capsys):
    sys.path.insert(0, str(PROJECT_ROOT / "benchmarks"))
    import grounding

    result = grounding.main(["--runs", str(RECORDED[0].parent)])
    out = capsys.readouterr().out
    assert "## exam_week" in out and "| all robots |" in out
    assert result["exam_week/all robots"]["turns"] == 4 * len(list((DATA_DIR / "recorded").glob("exam_week-*")))


GROUNDING_RUNS = DATA_DIR / "grounding_runs"


@pytest.mark.skipif(not (GROUNDING_RUNS / "summary.json").exists(), reason="no committed grounding runs")
def test_the_committed_grounding_numbers_come_from_the_committed_runs(tmp_path):
    """data/grounding_runs/summary.json (the numbers the docs and the closing note quote) is what the benchmark
    computes from the committed check-story runs."""
    import json

    sys.path.insert(0, str(PROJECT_ROOT / "benchmarks"))
    import grounding

    out = tmp_path / "summary.json"
    grounding.main(["--runs", str(GROUNDING_RUNS), "--out", str(out)])
    assert json.loads(out.read_text()) == json.loads((GROUNDING_RUNS / "summary.json").read_text())
    stories = {key.split("/")[0] for key in json.loads(out.read_text())}
    assert {"night_shift", "allotment"} <= stories
