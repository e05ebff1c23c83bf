"""A replay regenerates ``metrics.json`` equal to the recorded one: the recorded run folders' metrics are what the
current judge computes from their traces. (Fails after a judge/metrics change until ``data/recorded`` is recorded
again with the current evaluation; that is the integrator's step, never a hand edit.)"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from robochar import DATA_DIR
from robochar.experiments.results.metrics import compute_run_metrics, default_embedder, scenario_file_of
from robochar.experiments.running.runfolder import load_run, run_differences

RECORDED = sorted(p.parent for p in (DATA_DIR / "recorded").glob("*/metrics.json"))


def _comparable(m: dict) -> dict:
    """Without wall-clock numbers (seconds, per-turn seconds)."""
    drop = ("seconds", "seconds_per_turn", "llm_seconds_per_turn", "wall_seconds")
    if isinstance(m, dict):
        return {k: _comparable(v) for k, v in m.items() if not any(k.endswith(d) for d in drop)}
    if isinstance(m, list):
        return [_comparable(v) for v in m]
    return m


@pytest.mark.skipif(not RECORDED, reason="no recorded sweep in data/recorded")
@pytest.mark.parametrize("run_dir", RECORDED, ids=[p.name for p in RECORDED])
def test_recorded_metrics_are_regenerated_from_the_trace(run_dir: Path):
    run = load_run(run_dir)
    recorded = json.loads((run_dir / "metrics.json").read_text(encoding="utf-8"))
    keep = ("run_id", "robot", "ablation", "backend", "model", "seed", "scenario_file")
    embedder = default_embedder() if run["config"].get("judge_embeddings", True) else None
    again = compute_run_metrics(run["trace"], run["reflections"], {k: recorded.get(k) for k in keep},
                                embedder=embedder)
    assert recorded.get("judge_version") == again["judge_version"], "recorded with an older judge: re-record"
    # the recording may come from another CPU, whose embedder differs in the 7th digit: floats within tolerance
    differences = run_differences(_comparable(again), _comparable(recorded))
    assert not differences, differences
    # and judged again from the trace with this checkout's gold, the same numbers
    rejudged = compute_run_metrics(run["trace"], run["reflections"], {k: recorded.get(k) for k in keep},
                                   sfile=scenario_file_of(run), embedder=embedder, rejudge=True)
    differences = run_differences(_comparable(rejudged["scenarios"]), _comparable(recorded["scenarios"]))
    assert not differences, differences
