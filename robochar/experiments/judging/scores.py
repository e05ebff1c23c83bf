"""Per-run metrics (``metrics.json``) from a run's trace rows: what a run writes when it ends. The table of all runs
the figures read is :mod:`robochar.experiments.results.metrics`.

Three variants of every outcome metric (:mod:`robochar.experiments.judging.judge`): ``ran`` (the robot as it ran),
``llm_written`` (only text the LLM wrote earns credit) and ``structure_only`` (the reference robot of the same
pipeline with every LLM text discarded: same action, texts composed from structure; ``None`` for recordings made
before it was traced). Internal diagnostics sit apart under ``internal``. Every summary number is a mean with a 95 %
bootstrap interval over the run's scenarios (:mod:`robochar.experiments.results.stats`).

Recordings whose rows carry a judgement of the previous judge are judged again from their trace when the scenario
file is given (:func:`robochar.experiments.results.metrics.run_metrics` does this for the figures); nothing of the old judgement is used.
"""

from __future__ import annotations

from collections import Counter
from typing import Any

from robochar.experiments.judging.judge import (LLM_WRITTEN, PROVENANCES, TEXT_FIELDS, Embedder, Internal, JudgeConfig,
                                        Judgement, Outcome, RobotTurn, judge_turn)
from robochar.experiments.world.scenarios import ScenarioFile
from robochar.experiments.judging.intervals import OUTCOME_METRICS, VARIANTS, StatsConfig, bootstrap_ci

__all__ = ["ACTION_PROVENANCES", "Embedder", "Internal", "JUDGE_VERSION", "JudgeConfig", "Judgement", "Outcome",
           "RobotTurn", "action_provenance", "compute_run_metrics", "judge_turn", "llm_chose_action", "rescore"]

#: Version of the judgement/metrics format (metrics.json ``judge_version``); older files are recomputed.
JUDGE_VERSION = 3


def _llm_stats(step: dict[str, Any]) -> dict[str, float]:
    calls = step.get("llm_calls") or []
    return {"llm_calls": len(calls),
            "prompt_tokens": sum(int(c.get("prompt_tokens") or 0) for c in calls),
            "completion_tokens": sum(int(c.get("completion_tokens") or 0) for c in calls),
            "llm_seconds": round(sum(float(c.get("latency_s") or 0.0) for c in calls), 3)}


def _is_current(j: Any) -> bool:
    return isinstance(j, dict) and "outcome" in j and "llm_written" in j


def _judgements(row: dict[str, Any], sfile: ScenarioFile | None, embedder: Embedder | None,
                config: JudgeConfig, rejudge: bool = False) -> tuple[dict | None, dict | None]:
    """The row's judgement and structure-only judgement (judged again from the trace, given ``sfile``, when they
    are of an older judge or ``rejudge``)."""
    j, jso = row.get("judgement"), row.get("judgement_structure_only")
    step = row.get("step") or {}
    if sfile is not None and (rejudge or not _is_current(j)):
        sc = sfile.get(row["scenario_id"])
        j = judge_turn(sc, sfile, RobotTurn.from_trace(step), embedder, config).to_dict()
        if isinstance(step.get("structure_only"), dict):
            jso = judge_turn(sc, sfile, RobotTurn.from_trace(step, structure_only=True), embedder, config).to_dict()
    return (j if _is_current(j) else None), (jso if _is_current(jso) else None)


def _variant(o: dict[str, Any] | None, arm_success: bool | None) -> dict[str, Any] | None:
    if o is None:
        return None
    done = None if arm_success is None else (o["action_fit"] if arm_success else 0.0)
    return {"meaning_shown": o["meaning_shown"], "misread": bool(o["misread_hits"]),
            "meaning_value": -1.0 if o["misread_hits"] else float(o["meaning_shown"]),
            "emotion_acknowledged": o["emotion_acknowledged"], "facts_used": o["facts_used_rate"],
            "action_fit": o["action_fit"], "action_done": done, "fits": o["fits"], "score": o["score"],
            "asks_to_explain": o["asks_to_explain"], "affect_free": not o["affect_words"],
            "speaks_as_person": o["speaks_as_person"], "affect_words": o["affect_words"],
            "meaning_margin": o["meaning_margin"], "meaning_hits": o["meaning_hits"],
            "misread_hits": o["misread_hits"], "emotion_hits": o["emotion_hits"], "facts": o["facts_used"]}


#: Where the chosen action came from (``StepTrace.provenance["action"]``): the LLM's choice of an offered action other
#: than the ranker's first, the first offer (the ranker's choice, as the LLM returned it), an invalid choice repaired,
#: a fallback; ``unknown`` for recordings made before it was traced.
ACTION_PROVENANCES = ("llm", "first_offer", "repaired", "fallback", "unknown")


def action_provenance(step: dict[str, Any]) -> str:
    """The action's provenance of a trace step (``unknown`` when the recording predates it)."""
    value = (step.get("provenance") or {}).get("action")
    return value if value in ACTION_PROVENANCES else "unknown"


def llm_chose_action(step: dict[str, Any]) -> bool:
    """Whether the action was the LLM's choice: its provenance is ``llm`` (``unknown`` recordings too), or it is
    the first offer chosen freely among several (at least two offered actions besides ``speak_only``)."""
    prov = action_provenance(step)
    if prov in ("llm", "unknown"):
        return True
    offered = [c[0] for c in step.get("action_candidates") or [] if c and c[0] != "speak_only"]
    return prov == "first_offer" and len(offered) >= 2


def rescore(variant: dict[str, Any]) -> float:
    """The judge's score of an outcome variant (the mean of the meaning value, the emotion acknowledged, the action's
    fit and, where the scenario needs facts, the facts used: :func:`robochar.experiments.judging.judge.outcome`)."""
    parts = [variant["meaning_value"], float(variant["emotion_acknowledged"]), variant["action_fit"]]
    parts += [variant["facts_used"]] if variant.get("facts_used") is not None else []
    return round(sum(parts) / len(parts), 6)


def _state(h: dict[str, Any] | None) -> dict[str, Any] | None:
    if not h or "state" not in h:
        return None
    return {"valence_before": (h.get("before") or {}).get("valence"), "valence": h["state"].get("valence"),
            "arousal": h["state"].get("arousal"), "engagement": h["state"].get("engagement"), "score": h.get("score")}


def _scenario_metrics(row: dict[str, Any], sfile: ScenarioFile | None, embedder: Embedder | None,
                      config: JudgeConfig, rejudge: bool = False) -> dict[str, Any]:
    step, h, arm = row.get("step") or {}, row.get("human") or {}, row.get("arm")
    j, jso = _judgements(row, sfile, embedder, config, rejudge)
    arm_success = None if arm is None else bool(arm.get("success"))
    internal = (j or {}).get("internal")
    llm_written = _variant((j or {}).get("llm_written"), arm_success)
    if llm_written is not None and not llm_chose_action(step):
        # Only what the LLM produced earns credit: an action that was the only offer, a repair or a fallback is not
        # the LLM's choice. The score is the mean of the outcomes again, with the action's part at 0.
        llm_written.update(action_fit=0.0, action_done=None if arm_success is None else 0.0, fits=False)
        llm_written["score"] = rescore(llm_written)
    speech_prov = ((j or {}).get("provenance") or {}).get("speech", "unknown")
    if llm_written is not None and speech_prov not in LLM_WRITTEN:
        # A discarded speech says nothing: it neither answers neutrally nor asks (not applicable, not a credit).
        llm_written.update(affect_free=None, asks_to_explain=None)
    out = {
        "action": (step.get("action") or {}).get("name"), "action_args": (step.get("action") or {}).get("args", {}),
        "action_provenance": action_provenance(step),
        "arm_success": arm_success,
        "provenance": (j or {}).get("provenance") or RobotTurn.from_trace(step).provenance,
        "ran": _variant((j or {}).get("outcome"), arm_success),
        "llm_written": llm_written,
        "structure_only": _variant((jso or {}).get("outcome"), arm_success),
        "internal": None if internal is None else {
            "emotion_read": internal["emotion_read"], "perceived_emotion": internal["perceived_emotion"],
            "meaning_read": internal["meaning_read"], "meaning_provenance": internal["meaning_provenance"],
            "facts_retrieved": internal["retrieved_rate"], "facts_in_memory": internal["facts_retrieved"]},
        "calibration": None if j is None else {"threshold": j["meaning_threshold"],
                                               "null_pass_rate": j["null_pass_rate"], "null_n": j["null_n"]},
        "human": _state(h), "human_structure_only": _state(row.get("human_structure_only")),
        "utterance_provenance": h.get("utterance_provenance", "unknown"),
        **_llm_stats(step),
        "human_llm_calls": int(h.get("llm_calls", 0) or 0),
        "human_tokens": int((h.get("llm") or {}).get("prompt_tokens", 0))
        + int((h.get("llm") or {}).get("completion_tokens", 0)),
        "human_llm_seconds": float((h.get("llm") or {}).get("seconds", 0.0)),
        "turn_seconds": row.get("turn_seconds"),
    }
    return out


def compute_run_metrics(rows: list[dict[str, Any]], reflections: list[dict[str, Any]] | None = None,
                        identity: dict[str, Any] | None = None, sfile: ScenarioFile | None = None,
                        embedder: Embedder | None = None, config: JudgeConfig = JudgeConfig(),
                        stats: StatsConfig = StatsConfig(), rejudge: bool = False) -> dict[str, Any]:
    """Per-scenario and summary metrics of one run from its trace rows (``trace.jsonl``).

    Args:
        rows: Trace rows (keys of EVAL_CONTRACT: ``step``, ``human``, ``arm``, ``judgement``,
            ``judgement_structure_only``, ``human_structure_only``; missing ones are reported as not available).
        reflections: The run's end-of-day reflection records (for their LLM cost).
        identity: Run id, robot, ablation, backend, model, seed (copied in).
        sfile: The scenario file; given, rows judged by an older judge are judged again from their trace.
        embedder: The embedder for that re-judgement's meaning margin.
        config: Judge settings for the re-judgement.
        stats: Bootstrap settings.
        rejudge: Judge every row again from its trace (needs ``sfile``), not only older ones.

    Returns:
        The ``metrics.json`` content: ``judge_version``, ``scenarios`` (by id) and ``summary``.
    """
    per = {row["scenario_id"]: _scenario_metrics(row, sfile, embedder, config, rejudge) for row in rows}
    vals = list(per.values())
    n = max(len(vals), 1)
    refl = reflections or []
    summary: dict[str, Any] = {"turns": len(vals)}
    for variant in VARIANTS:
        summary[variant] = (None if any(v[variant] is None for v in vals) or not vals else
                            {m: bootstrap_ci([v[variant][m] for v in vals], stats) for m in OUTCOME_METRICS})
    summary["internal"] = {m: bootstrap_ci([(v["internal"] or {}).get(m) for v in vals], stats)
                           for m in ("emotion_read", "meaning_read", "facts_retrieved")}
    counts = {f: dict(Counter(v["provenance"].get(f, "unknown") for v in vals)) for f in TEXT_FIELDS}
    summary["provenance"] = {"counts": counts,
                             "llm_written_share": {f: sum(c for p, c in counts[f].items() if p in LLM_WRITTEN) / n
                                                   for f in TEXT_FIELDS},
                             "unknown_share": {f: counts[f].get("unknown", 0) / n for f in TEXT_FIELDS},
                             "values": list(PROVENANCES)}
    summary["calibration"] = {sid: v["calibration"] for sid, v in per.items()}
    states = [v["human"] for v in vals if v["human"]]
    summary["human"] = {
        "valence": bootstrap_ci([s["valence"] for s in states], stats),
        "valence_gain": bootstrap_ci([s["valence"] - s["valence_before"] for s in states
                                      if s["valence_before"] is not None], stats),
        "engagement_final": states[-1]["engagement"] if states else None}
    so_states = [v["human_structure_only"] for v in vals if v["human_structure_only"]]
    summary["human_structure_only"] = None if not so_states else {
        "valence": bootstrap_ci([s["valence"] for s in so_states], stats),
        "engagement_final": so_states[-1]["engagement"]}
    action_counts = Counter(v["action_provenance"] for v in vals)
    summary["action_provenance"] = {"counts": dict(action_counts), "llm_chosen_share": action_counts.get("llm", 0) / n,
                                    "values": list(ACTION_PROVENANCES)}
    summary.update({
        "actions": dict(Counter(v["action"] for v in vals)),
        "arm_success_rate": (sum(bool(v["arm_success"]) for v in vals if v["arm_success"] is not None)
                             / max(1, sum(v["arm_success"] is not None for v in vals))),
        "llm_calls_per_turn": sum(v["llm_calls"] + v["human_llm_calls"] for v in vals) / n,
        "tokens_per_turn": sum(v["prompt_tokens"] + v["completion_tokens"] + v["human_tokens"] for v in vals) / n,
        "llm_seconds_per_turn": sum(v["llm_seconds"] + v["human_llm_seconds"] for v in vals) / n,
        "seconds_per_turn": sum(float(v["turn_seconds"] or 0.0) for v in vals) / n,
        "reflection_llm_calls": sum(int(r.get("llm_calls", 0)) for r in refl),
        "reflection_seconds": round(sum(float(r.get("elapsed_s", 0.0)) for r in refl), 3),
    })
    return {**(identity or {}), "judge_version": JUDGE_VERSION, "scenarios": per, "summary": summary}
