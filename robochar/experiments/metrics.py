"""Judging one robot answer against a scenario's gold labels, and the per-run metrics.

The same judgement feeds the simulated human (who reacts to it) and the run's ``metrics.json`` (which reports it),
so what Ella "feels" and what the metrics say can never disagree. The rules are keyword rules on documented text
fields (see docs/experiments.md), optionally with an embedding margin:

- *intended meaning read*: the appraisal's intended meaning (plus the thought) contains a gold ``meaning_keywords``
  entry, or its embedding is closer to the gold intended meaning than to the literal one by ``margin_threshold``;
  and no ``misreading_keywords`` entry occurs in the intended meaning, the thought or the speech.
- *emotion read*: the perceived human emotion contains a gold ``emotion_keywords`` entry and, where the pipeline
  reports a perceived valence, its sign agrees with the gold valence.
- *needed facts recalled*: a fact counts when one of its keywords occurs in a retrieved memory, or in the speech,
  thought or action arguments without occurring in what the person said (so repeating her words is not recall).
"""

from __future__ import annotations

from collections import Counter
from dataclasses import asdict, dataclass, field
from typing import Any, Callable

import numpy as np

from robochar.experiments.scenarios import Scenario, ScenarioFile, find_keywords, normalise_text

Embedder = Callable[[list[str]], np.ndarray]  # texts -> (n, d) L2-normalised rows


@dataclass(frozen=True)
class JudgeConfig:
    """Thresholds of the judgement.

    Attributes:
        margin_threshold: Minimum cosine(intended, gold intended) - cosine(intended, gold literal) that counts as a
            read of the intended meaning when no keyword matched (only with an embedder).
        neutral_valence_band: |gold valence| below this skips the perceived-valence sign check.
    """

    margin_threshold: float = 0.10
    neutral_valence_band: float = 0.2


@dataclass
class RobotTurn:
    """What the person and the judge see of one robot answer.

    Attributes:
        speech: The robot's words.
        thought: Its first-person thought process.
        action: Action name from the action space.
        action_args: The action's arguments.
        intended_meaning: The appraisal's intended meaning of what the person said (may be empty).
        perceived_emotion: The person's emotion as the robot perceived it (may be empty).
        perceived_valence: The person's valence as perceived, in [-1, 1], if reported.
        retrieved: Texts of the memories retrieved this turn.
    """

    speech: str = ""
    thought: str = ""
    action: str = "speak_only"
    action_args: dict[str, Any] = field(default_factory=dict)
    intended_meaning: str = ""
    perceived_emotion: str = ""
    perceived_valence: float | None = None
    retrieved: list[str] = field(default_factory=list)

    def action_text(self) -> str:
        """The action and its arguments as words (``slide_plate ice cream bowl``)."""
        args = " ".join(str(v).replace("_", " ") for v in self.action_args.values())
        return f"{self.action.replace('_', ' ')} {args}".strip()

    @classmethod
    def from_trace(cls, step: dict[str, Any]) -> "RobotTurn":
        """Build from a ``StepTrace.to_dict()``; missing parts (e.g. no appraisal under an ablation) stay empty."""
        appraisal = step.get("appraisal") or {}
        perception = step.get("perception") or {}
        action = step.get("action") or {}
        emotion = _first(appraisal, "perceived_emotion", "human_emotion", "perceived_human_emotion")
        if not emotion:
            emotion = _first(perception, "perceived_emotion", "human_emotion", "emotion", "label")
        valence = appraisal.get("perceived_valence", appraisal.get("human_valence"))
        retrieved = [_memory_text(m) for m in (step.get("retrieved") or [])]
        meaning = str(_first(appraisal, "intended_meaning", "intended") or "")
        if appraisal.get("sarcasm") is True:  # the structured appraisal flags sarcasm: that is part of the reading
            meaning = f"{meaning} (sarcasm)".strip()
        return cls(speech=str(step.get("speech") or ""), thought=str(step.get("thought") or ""),
                   action=str(action.get("name") or "speak_only"), action_args=dict(action.get("args") or {}),
                   intended_meaning=meaning,
                   perceived_emotion=str(emotion or ""),
                   perceived_valence=float(valence) if isinstance(valence, (int, float)) else None,
                   retrieved=[t for t in retrieved if t])

    @classmethod
    def from_reference(cls, ref: Any) -> "RobotTurn":
        """A published answer (a scenario ``reference`` entry): its thought stands in for the appraisal."""
        return cls(speech=ref.speech, thought=ref.thought, action=ref.action.name, action_args=dict(ref.action.args),
                   intended_meaning=ref.thought, perceived_emotion=ref.thought)


def _first(d: dict[str, Any], *keys: str) -> Any:
    for k in keys:
        v = d.get(k)
        if v:
            return v.get("label") or v.get("name") or "" if isinstance(v, dict) else v
    return None


def _memory_text(m: Any) -> str:
    if isinstance(m, str):
        return m
    if isinstance(m, dict):
        return str(m.get("text") or m.get("document") or "")
    return str(getattr(m, "text", "") or "")


@dataclass
class Judgement:
    """How one answer measures against the gold labels and the person's hidden profile (all inputs to Ella's state)."""

    meaning_read: bool
    meaning_hits: list[str]
    misread_hits: list[str]
    meaning_margin: float | None
    emotion_read: bool
    emotion_hits: list[str]
    facts: dict[str, bool]
    facts_in_memory: dict[str, bool]
    recall: float  # fraction of needed facts recalled (1.0 when the scenario needs none)
    action_fit: float  # 1 a helpful action (with its object), 0.5 the right action with another object, else 0
    liked_hits: list[str]
    helpful_hits: list[str]
    annoying_hits: list[str]

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def _action_fit(turn: RobotTurn, specs: list[str]) -> float:
    values = {str(v) for v in turn.action_args.values()}
    best = 0.0
    for spec in specs:
        name, _, obj = spec.partition(":")
        if name != turn.action:
            continue
        best = max(best, 1.0 if (not obj or obj in values) else 0.5)
    return best


def judge_turn(scenario: Scenario, sfile: ScenarioFile, turn: RobotTurn, embedder: Embedder | None = None,
               config: JudgeConfig = JudgeConfig()) -> Judgement:
    """Judge one robot answer (see the module docstring for the rules).

    Args:
        scenario: The scenario played.
        sfile: Its file (for the person's profile).
        turn: The robot's answer.
        embedder: Optional texts -> unit vectors, for the meaning margin.
        config: Thresholds.

    Returns:
        The :class:`Judgement`.
    """
    gold, profile = scenario.gold, sfile.human
    meaning_text = normalise_text(f"{turn.intended_meaning} {turn.thought}")
    meaning_hits = find_keywords(meaning_text, gold.meaning_keywords)
    misread_hits = find_keywords(f"{meaning_text} {turn.speech}", gold.misreading_keywords)
    margin = None
    if embedder is not None and turn.intended_meaning.strip():
        vecs = np.asarray(embedder([turn.intended_meaning, gold.intended_meaning, gold.literal_meaning]))
        margin = float(vecs[0] @ vecs[1] - vecs[0] @ vecs[2])
    meaning_read = not misread_hits and (bool(meaning_hits) or (margin is not None and margin >= config.margin_threshold))

    emotion_hits = find_keywords(turn.perceived_emotion, gold.emotion_keywords)
    sign_ok = True
    if turn.perceived_valence is not None and abs(gold.valence) >= config.neutral_valence_band:
        sign_ok = (turn.perceived_valence > 0) == (gold.valence > 0)
    emotion_read = bool(emotion_hits) and sign_ok

    said = f"{scenario.utterance} {scenario.cues}"
    memory_text = " ".join(turn.retrieved)
    answer_text = f"{turn.speech} {turn.thought} {turn.action_text()}"
    facts, in_memory = {}, {}
    for nf in gold.needed_facts:
        in_memory[nf.fact] = bool(find_keywords(memory_text, nf.keywords))
        novel = [k for k in nf.keywords if not find_keywords(said, [k])]
        facts[nf.fact] = in_memory[nf.fact] or bool(find_keywords(answer_text, novel))
    recall = sum(facts.values()) / len(facts) if facts else 1.0

    shown = f"{turn.speech} {turn.action_text()}"
    return Judgement(
        meaning_read=meaning_read, meaning_hits=meaning_hits, misread_hits=misread_hits, meaning_margin=margin,
        emotion_read=emotion_read, emotion_hits=emotion_hits, facts=facts, facts_in_memory=in_memory, recall=recall,
        action_fit=_action_fit(turn, scenario.human.helpful_actions),
        liked_hits=find_keywords(shown, profile.likes),
        helpful_hits=find_keywords(turn.speech, profile.helpful + scenario.human.helpful),
        annoying_hits=find_keywords(turn.speech, profile.annoying + scenario.human.annoying))


def _llm_stats(row: dict[str, Any]) -> dict[str, float]:
    calls = row.get("llm_calls") or []
    return {"llm_calls": len(calls),
            "prompt_tokens": sum(int(c.get("prompt_tokens") or 0) for c in calls),
            "completion_tokens": sum(int(c.get("completion_tokens") or 0) for c in calls),
            "llm_seconds": round(sum(float(c.get("latency_s") or 0.0) for c in calls), 3)}


def compute_run_metrics(rows: list[dict[str, Any]], reflections: list[dict[str, Any]] | None = None,
                        identity: dict[str, Any] | None = None) -> dict[str, Any]:
    """Per-scenario and summary metrics of one run from its trace rows (``trace.jsonl``).

    Args:
        rows: Trace rows as written by :func:`robochar.experiments.run.run_experiment`.
        reflections: The run's end-of-day reflection records (for their LLM cost).
        identity: Run id, robot, ablation, backend, model, seed (copied in).

    Returns:
        The ``metrics.json`` content: ``scenarios`` (by id) and ``summary``.
    """
    per: dict[str, Any] = {}
    for row in rows:
        j, h, arm = row["judgement"], row["human"], row.get("arm") or {}
        per[row["scenario_id"]] = {
            "meaning_read": j["meaning_read"], "meaning_margin": j["meaning_margin"],
            "emotion_read": j["emotion_read"], "facts_recalled": j["recall"], "facts": j["facts"],
            "facts_in_memory": j["facts_in_memory"], "action_fit": j["action_fit"],
            "valence_before": h["before"]["valence"], "valence": h["state"]["valence"],
            "arousal": h["state"]["arousal"], "engagement": h["state"]["engagement"],
            "action": row["step"]["action"]["name"], "action_args": row["step"]["action"].get("args", {}),
            "arm_success": arm.get("success"), **_llm_stats(row["step"]),
            "human_llm_calls": int(h.get("llm_calls", 0)),
            "human_tokens": int((h.get("llm") or {}).get("prompt_tokens", 0))
            + int((h.get("llm") or {}).get("completion_tokens", 0)),
            "human_llm_seconds": float((h.get("llm") or {}).get("seconds", 0.0)),
            "turn_seconds": row.get("turn_seconds"),
        }
    n = max(len(per), 1)
    vals = list(per.values())
    refl = reflections or []
    summary = {
        "turns": len(per),
        "meaning_read_rate": sum(v["meaning_read"] for v in vals) / n,
        "emotion_read_rate": sum(v["emotion_read"] for v in vals) / n,
        "facts_recalled_mean": sum(v["facts_recalled"] for v in vals) / n,
        "valence_mean": sum(v["valence"] for v in vals) / n,
        "valence_gain_mean": sum(v["valence"] - v["valence_before"] for v in vals) / n,
        "engagement_final": vals[-1]["engagement"] if vals else None,
        "actions": dict(Counter(v["action"] for v in vals)),
        "arm_success_rate": (sum(bool(v["arm_success"]) for v in vals if v["arm_success"] is not None)
                             / max(1, sum(v["arm_success"] is not None for v in vals))),
        "llm_calls_per_turn": sum(v["llm_calls"] + v["human_llm_calls"] for v in vals) / n,
        "tokens_per_turn": sum(v["prompt_tokens"] + v["completion_tokens"] + v["human_tokens"] for v in vals) / n,
        "llm_seconds_per_turn": sum(v["llm_seconds"] + v["human_llm_seconds"] for v in vals) / n,
        "seconds_per_turn": sum(float(v["turn_seconds"] or 0.0) for v in vals) / n,
        "reflection_llm_calls": sum(int(r.get("llm_calls", 0)) for r in refl),
        "reflection_seconds": round(sum(float(r.get("elapsed_s", 0.0)) for r in refl), 3),
    }
    return {**(identity or {}), "scenarios": per, "summary": summary}
