"""The adaptation runs kept in data/adaptation/runs/ (tools/keep_adaptation_runs.py): each run's metrics are what
its days give, its trace holds every turn of its days, and the results table of docs/adaptation.md is what these
runs give now (a re-run that changes them fails until the page is regenerated)."""

from __future__ import annotations

import gzip
import json

import pytest

from robochar import PROJECT_ROOT
from robochar.experiments.adaptation_figure import adaptation_runs, fill_docs, main
from robochar.experiments.adaptation_metrics import summarise

RUNS = PROJECT_ROOT / "data" / "adaptation" / "runs"
DOCS = PROJECT_ROOT / "docs" / "adaptation.md"


def kept_runs() -> list[dict]:
    return [r for sub in sorted(p for p in RUNS.iterdir() if p.is_dir()) for r in adaptation_runs(sub)]


@pytest.fixture(scope="module")
def runs():
    found = kept_runs()
    assert found, f"no kept adaptation runs under {RUNS}"
    return found


def test_each_kept_run_summary_is_what_its_days_give(runs):
    for r in runs:
        again = summarise(r["days"], r["summary"]["change_day"])
        assert again == r["summary"], r["config"]["run_id"]
        assert r["summary"]["days"] == r["config"]["days"]


def test_each_kept_trace_holds_every_turn_of_its_days(runs):
    for r in runs:
        with gzip.open(r["dir"] / "trace.jsonl.gz", "rt", encoding="utf-8") as f:
            rows = [json.loads(line) for line in f]
        assert len(rows) == sum(d["turns"] for d in r["days"])
        per_day = {}
        for x in rows:
            per_day.setdefault(x["time"]["day"], []).append(x["adaptation"]["helpful"])
        assert [sum(v) for _, v in sorted(per_day.items())] == [d["helpful"] for d in r["days"]]


def test_the_docs_results_table_is_what_the_kept_runs_give(runs):
    text = DOCS.read_text(encoding="utf-8")
    assert fill_docs(text, runs) == text, ("docs/adaptation.md is stale: python -m "
                                           "robochar.experiments.adaptation_figure --write-docs docs/adaptation.md")


def test_fill_docs_needs_its_block():
    with pytest.raises(ValueError, match="adaptation:begin results"):
        fill_docs("no block here", [])
    assert main(["--runs", str(RUNS)]) == 0
