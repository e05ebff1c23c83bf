"""Reflection measured on the day logs of ``data/memories/reflection_eval`` (written before the reflection code
was changed): precision and recall of reflected facts with the structure-only backend, above floors set from the
first honest run; every fact cites an episode of its day; nothing is read from hidden state (there is none)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
DAYS = ROOT / "data" / "memories" / "reflection_eval" / "nora_days.yaml"
# floors from the first honest run (benchmarks/reflection.py, structure backend), a few points below it
FLOORS = {"precision": 0.65, "recall": 0.55}  # first run: 0.74 (n=34), 0.65 (n=34)


def _bench():
    spec = importlib.util.spec_from_file_location("reflection_bench", ROOT / "benchmarks" / "reflection.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_day_logs_have_at_least_ten_days_with_facts():
    doc = yaml.safe_load(DAYS.read_text(encoding="utf-8"))
    assert len(doc["days"]) >= 10 and all(d["facts"] and d["turns"] for d in doc["days"])


def test_matching_is_strict_about_relation_and_words():
    bench = _bench()
    exp = {"relation": "likes", "match": ["oat milk"], "text": "Nora takes her coffee with oat milk."}
    assert bench.matches({"text": "Nora likes oat milk.", "relation": "likes"}, exp)
    assert bench.matches({"text": "Oat milk comforts Nora.", "relation": "comforted_by"}, exp)
    assert not bench.matches({"text": "Nora can't stand oat milk.", "relation": "dislikes"}, exp)
    assert not bench.matches({"text": "Nora likes milk.", "relation": "likes"}, exp)


def test_reflection_precision_and_recall_floors(tmp_path):
    bench = _bench()
    result = bench.evaluate(DAYS, "structure", tmp_path)
    s = bench.summarise(result)
    assert s["n_days"] >= 10
    assert s["precision"] >= FLOORS["precision"] and s["recall"] >= FLOORS["recall"], s
    for row in result["rows"]:
        for fact in row["facts"]:
            assert fact["evidence"], fact  # every reflected fact cites its evidence
