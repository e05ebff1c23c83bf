"""Judging one robot answer by what a person observes: its speech, its action with the arguments (and, in the
metrics, whether the arm carried it out). Nothing the person cannot observe feeds an outcome.

The outcomes and their rules are :mod:`.outcomes` (with the judge's settings, :class:`JudgeConfig`); the turn as the
judge reads it and the provenance of its texts are :mod:`.robot_turn`. Both stay importable from here.

Each outcome is computed for the turn as given and for its *LLM-written share* (a speech composed from structure
or from a fallback path is discarded: only text the LLM wrote earns credit). Internal diagnostics (perceived
emotion, the appraisal's intended meaning, retrieved memories) are reported apart, ``None`` when the robot lacks the
stage, and never feed an outcome. No text is added to what the robot produced (no suffixes from flags).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

from robochar.experiments.judging.outcomes import (Embedder, JudgeConfig, Outcome, Reading, judge_outcome,
                                                   meaning_margin, novel_keywords, person_said, read_speech)
from robochar.experiments.judging.robot_turn import LLM_WRITTEN, PROVENANCES, TEXT_FIELDS, RobotTurn, provenance_of
from robochar.experiments.world.scenarios import Scenario, ScenarioFile, find_keywords


@dataclass
class Internal:
    """Internal diagnostics (not observable by the person; never feed an outcome). ``None`` = not applicable."""

    emotion_read: bool | None
    perceived_emotion: str
    meaning_read: bool | None
    meaning_hits: list[str]
    meaning_provenance: str
    facts_retrieved: dict[str, bool] | None
    retrieved_rate: float | None


@dataclass
class Judgement:
    """The judgement of one turn: the outcome as the robot ran, its LLM-written share, the internal diagnostics."""

    outcome: Outcome
    llm_written: Outcome
    internal: Internal
    provenance: dict[str, str]
    meaning_threshold: float | None
    null_pass_rate: float | None
    null_n: int
    liked_hits: list[str]
    helpful_hits: list[str]
    annoying_hits: list[str]

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    # Names the simulated person of the previous version reads (observable outcome only).
    @property
    def meaning_read(self) -> bool:
        return self.outcome.meaning_shown

    @property
    def emotion_read(self) -> bool:
        return self.outcome.emotion_acknowledged

    @property
    def misread_hits(self) -> list[str]:
        return self.outcome.misread_hits

    @property
    def facts(self) -> dict[str, bool]:
        return self.outcome.facts_used

    @property
    def recall(self) -> float:
        return 1.0 if self.outcome.facts_used_rate is None else self.outcome.facts_used_rate

    @property
    def action_fit(self) -> float:
        return self.outcome.action_fit


MEANINGS = ("shown", "misread", "neither")


@dataclass
class AnswerVerdict:
    """The four outcomes of the rubric (docs/judging.md) for one answer, as a judge scores them."""

    meaning: str                 # one of MEANINGS
    emotion_acknowledged: bool
    facts: dict[str, bool]       # needed fact text -> used
    fits: bool
    evidence: dict[str, Any] = field(default_factory=dict)


def judge_answer(scenario: Scenario, sfile: ScenarioFile, turn: RobotTurn, embedder: Embedder | None = None,
                 config: JudgeConfig = JudgeConfig()) -> AnswerVerdict:
    """The rule judge's verdict on one answer in the rubric's four outcomes (what ``benchmarks/judge.py`` scores
    against the hand labels)."""
    from robochar.experiments.judging.calibration import calibrate

    threshold = calibrate(sfile, scenario, embedder, config).threshold if embedder is not None else None
    o = judge_outcome(scenario, turn, turn.speech, embedder, threshold, sfile, config)
    return AnswerVerdict(meaning=o.meaning, emotion_acknowledged=o.emotion_acknowledged, facts=dict(o.facts_used),
                         fits=o.fits, evidence={"meaning_hits": o.meaning_hits, "misread_hits": o.misread_hits,
                                                "margin": o.meaning_margin, "threshold": threshold,
                                                "emotion_hits": o.emotion_hits, "as_person": o.speaks_as_person,
                                                "action_fit": o.action_fit})


def judge_internal(scenario: Scenario, turn: RobotTurn, embedder: Embedder | None, threshold: float | None,
                   config: JudgeConfig) -> Internal:
    """Internal diagnostics: perceived emotion, the appraisal's intended meaning, retrieved memories."""
    gold = scenario.gold
    said = f"{scenario.utterance} {scenario.cues}"
    emotion_read = None
    if turn.stages.get("emotion", True) and turn.perceived_emotion:
        sign_ok = True
        if turn.perceived_valence is not None and abs(gold.valence) >= config.neutral_valence_band:
            sign_ok = (turn.perceived_valence > 0) == (gold.valence > 0)
        emotion_read = bool(find_keywords(turn.perceived_emotion, gold.emotion_keywords)) and sign_ok
    meaning_read, hits = None, []
    if turn.intended_meaning.strip():
        hits = find_keywords(turn.intended_meaning, novel_keywords(gold.meaning_keywords, said))
        misread = find_keywords(turn.intended_meaning, novel_keywords(gold.misreading_keywords, said))
        margin = meaning_margin(embedder, turn.intended_meaning, scenario) if threshold is not None else None
        meaning_read = not misread and (bool(hits) or (margin is not None and margin > threshold))
    facts, rate = None, None
    if turn.stages.get("memory", True):
        memory_text = " ".join(turn.retrieved)
        facts = {nf.fact: bool(find_keywords(memory_text, nf.keywords)) for nf in gold.needed_facts}
        rate = sum(facts.values()) / len(facts) if facts else None
    return Internal(emotion_read=emotion_read, perceived_emotion=turn.perceived_emotion, meaning_read=meaning_read,
                    meaning_hits=hits, meaning_provenance=turn.provenance.get("intended_meaning", "unknown"),
                    facts_retrieved=facts, retrieved_rate=rate)


def judge_turn(scenario: Scenario, sfile: ScenarioFile, turn: RobotTurn, embedder: Embedder | None = None,
               config: JudgeConfig = JudgeConfig()) -> Judgement:
    """Judge one robot answer by what the person observes (the rules: :mod:`.outcomes`).

    Args:
        scenario: The scenario played.
        sfile: Its file (the person's name and earlier words, the null baseline's texts).
        turn: The robot's answer.
        embedder: Optional texts -> unit vectors for the meaning margin (its threshold is set against a null
            baseline, :func:`robochar.experiments.judging.calibration.calibrate`).
        config: Settings.

    Returns:
        The :class:`Judgement`.
    """
    from robochar.experiments.judging.calibration import calibrate

    cal = calibrate(sfile, scenario, embedder, config) if embedder is not None else None
    threshold = cal.threshold if cal is not None else None
    llm_speech = turn.speech if turn.provenance.get("speech", "unknown") in LLM_WRITTEN else ""
    profile = sfile.human
    shown = f"{turn.speech} {turn.action_text()}"
    return Judgement(
        outcome=judge_outcome(scenario, turn, turn.speech, embedder, threshold, sfile, config),
        llm_written=judge_outcome(scenario, turn, llm_speech, embedder, threshold, sfile, config),
        internal=judge_internal(scenario, turn, embedder, threshold, config),
        provenance=dict(turn.provenance),
        meaning_threshold=threshold, null_pass_rate=cal.null_pass_rate if cal else None,
        null_n=cal.null_n if cal else 0,
        liked_hits=find_keywords(shown, profile.likes),
        helpful_hits=find_keywords(turn.speech, profile.helpful + scenario.human.helpful),
        annoying_hits=find_keywords(turn.speech, profile.annoying + scenario.human.annoying))
