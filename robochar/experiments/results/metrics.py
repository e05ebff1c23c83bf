"""The table of all runs the figures read (one row per run x scenario), each run's metrics in the current format.

A run's own metrics are :mod:`robochar.experiments.judging.scores` (whose names this module re-exports); recordings
whose rows carry a judgement of the previous judge are judged again from their trace (:func:`run_metrics`).
"""

from __future__ import annotations

from typing import Any

from robochar.experiments.judging.intervals import OUTCOME_METRICS, VARIANTS
from robochar.experiments.judging.judge import TEXT_FIELDS
from robochar.experiments.judging.scores import (ACTION_PROVENANCES, JUDGE_VERSION, Embedder, Internal, JudgeConfig,
                                                 Judgement, Outcome, RobotTurn, action_provenance, compute_run_metrics,
                                                 judge_turn, llm_chose_action, rescore)
from robochar.experiments.running.runfolder import group_runs, scenario_file_of

__all__ = ["ACTION_PROVENANCES", "Embedder", "Internal", "JUDGE_VERSION", "JudgeConfig", "Judgement", "Outcome",
           "RobotTurn", "action_provenance", "compute_run_metrics", "default_embedder", "judge_turn",
           "llm_chose_action", "metrics_frame", "rescore", "run_metrics", "scenario_file_of", "scenario_table"]


def default_embedder() -> Embedder:
    """The project's offline sentence embedder (all-MiniLM-L6-v2, :mod:`robochar.embeddings`) as texts -> vectors."""
    from robochar.embeddings import get_embedder

    return get_embedder().embed


def run_metrics(run: dict[str, Any], embedder: Embedder | None = None) -> dict[str, Any]:
    """A loaded run's metrics in the current format: its ``metrics.json`` if current, else recomputed from its trace
    (with ``embedder`` for the margin when the run was judged with embeddings)."""
    m = run.get("metrics") or {}
    if m.get("judge_version") == JUDGE_VERSION:
        return m
    keep = ("run_id", "robot", "ablation", "backend", "model", "seed", "scenario_file")
    use = embedder if run["config"].get("judge_embeddings", True) else None
    return compute_run_metrics(run["trace"], run.get("reflections"), {k: m.get(k) for k in keep if k in m},
                               sfile=scenario_file_of(run), embedder=use)


def scenario_table(metrics: dict[str, Any]) -> Any:
    """One run's per-scenario metrics as a DataFrame (what ``02_interaction`` shows): the outcome as it ran, the
    LLM-written and structure-only scores, the internal diagnostics, the speech's provenance, Ella's state, cost."""
    import pandas as pd

    rows = {}
    for sid, s in metrics["scenarios"].items():
        ran = s.get("ran") or {}
        rows[sid] = {"action": s.get("action"), "arm_success": s.get("arm_success"),
                     **{m: ran.get(m) for m in ("meaning_shown", "misread", "emotion_acknowledged", "facts_used",
                                                "action_fit", "score")},
                     "llm_written.score": (s.get("llm_written") or {}).get("score"),
                     "structure_only.score": (s.get("structure_only") or {}).get("score"),
                     **{f"internal.{k}": (s.get("internal") or {}).get(k)
                        for k in ("emotion_read", "meaning_read", "facts_retrieved")},
                     "speech provenance": (s.get("provenance") or {}).get("speech"),
                     "valence": (s.get("human") or {}).get("valence"),
                     "engagement": (s.get("human") or {}).get("engagement"),
                     "llm_calls": s.get("llm_calls"), "llm_seconds": s.get("llm_seconds")}
    return pd.DataFrame(rows).T


def metrics_frame(runs: list[dict[str, Any]], embedder: Embedder | None = None) -> Any:
    """One row per (run, scenario): ``label``, identity columns, ``<variant>.<metric>`` outcome columns,
    ``internal.<metric>``, the person's state and the action."""
    import pandas as pd

    rows = []
    for label, members in group_runs(runs).items():
        for r in members:
            cfg, m = r["config"], run_metrics(r, embedder)
            for sid, s in m["scenarios"].items():
                row = {"label": label, "run_id": cfg["run_id"], "robot": cfg["robot"],
                       "ablation": cfg.get("ablation", "none"), "backend": cfg["backend"],
                       "model": cfg.get("model"), "seed": cfg["seed"], "scenario": sid, "action": s["action"],
                       "action_key": s["action"] + "".join(f":{v}" for _, v in sorted((s["action_args"] or {}).items())),
                       "arm_success": s["arm_success"], "action_provenance": s.get("action_provenance", "unknown"),
                       **{f"provenance.{k}": v for k, v in s["provenance"].items() if k in TEXT_FIELDS}}
                for variant in VARIANTS:
                    for metric in OUTCOME_METRICS:
                        row[f"{variant}.{metric}"] = (s[variant] or {}).get(metric)
                for metric in ("emotion_read", "meaning_read", "facts_retrieved"):
                    row[f"internal.{metric}"] = (s["internal"] or {}).get(metric)
                for key in ("valence_before", "valence", "arousal", "engagement"):
                    row[key] = (s["human"] or {}).get(key)
                    row[f"structure_only.{key}"] = (s["human_structure_only"] or {}).get(key)
                rows.append(row)
    return pd.DataFrame(rows)
