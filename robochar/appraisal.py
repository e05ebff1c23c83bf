"""Appraisal of one percept: one structured LLM call, anchored by deterministic perception features.

The LLM answers a closed-choice schema built per turn (:func:`make_appraisal_schema`): levels instead of free
numbers, the human's emotion restricted to perception's top candidates, memory ids restricted to the ids actually
retrieved. Its levels are mapped to numbers and blended with priors computed from perception
(:class:`AppraisalConfig.prior_weight`): the robot's goal is the person's wellbeing, so goal congruence leans on the
perceived valence; sarcasm and the word/cue mismatch are perception's, never the LLM's. With ``emotion=False`` (the
emotionless ablation) there are no perception features and no emotion field; the prompt is the same template without
the perception, mood and emotion parts, and the LLM still reads the intended meaning (from the words alone).
If the LLM still fails after its repairs, :func:`fallback_appraisal` builds the appraisal from the priors alone and
the reason is kept in ``notes``; :func:`structure_appraisal` is the same reading when the LLM is not asked at all
(``CharacterConfig.calls = "needed"`` with the structure leading).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Literal

from langchain_core.messages import HumanMessage, SystemMessage
from pydantic import BaseModel, ConfigDict, Field, create_model

from robochar.perception import PerceptionFeatures
from robochar.prompts import render

Level = Literal["none", "low", "medium", "high"]
Congruence = Literal["very_negative", "negative", "neutral", "positive", "very_positive"]
Agency = Literal["self", "human", "other", "circumstance"]
Norm = Literal["violates", "neutral", "conforms"]
AGENCIES = ("self", "human", "other", "circumstance")


@dataclass(frozen=True)
class AppraisalConfig:
    """Mapping of the LLM's levels to numbers and the weight of perception priors.

    Attributes:
        levels: Level -> value in [0, 1].
        congruence: Congruence -> value in [-1, 1].
        norms: Norm -> value in [-1, 1].
        prior_weight: Share of the perception prior in the blended value (0: LLM only, 1: priors only).
        max_meaning_chars: Length bound of the literal / intended meaning strings (bounds the reply budget).
        importance_min, importance_max: Range of episode importance derived from the appraisal.
    """

    levels: dict = field(default_factory=lambda: {"none": 0.0, "low": 0.33, "medium": 0.67, "high": 1.0})
    congruence: dict = field(default_factory=lambda: {"very_negative": -1.0, "negative": -0.5, "neutral": 0.0,
                                                      "positive": 0.5, "very_positive": 1.0})
    norms: dict = field(default_factory=lambda: {"violates": -1.0, "neutral": 0.0, "conforms": 1.0})
    prior_weight: float = 0.6
    max_meaning_chars: int = 110
    importance_min: int = 1
    importance_max: int = 10


@dataclass
class Appraisal:
    """The appraisal of one turn; numbers in [0, 1] unless noted.

    Attributes:
        relevance_goals: Relevance to the robot's own goals (its tasks: cooking, serving).
        relevance_human: Relevance to the person's wellbeing (the robot's social goal).
        goal_congruence: [-1, 1], how good the event is for the robot's goals.
        certainty: How sure the robot is of what happened / what is meant.
        agency: Who caused it: self, human, other or circumstance.
        coping_potential: How well the robot can deal with it.
        controllability: How much the robot can change it.
        urgency: How soon it must act.
        norm_compatibility: [-1, 1], whether the event fits social norms.
        human_emotion: The person's perceived emotion (None in the emotionless ablation).
        human_valence: [-1, 1], from perception (0 in the emotionless ablation).
        incongruity: Word/cue incongruity from perception (sarcasm, teasing), drives amusement.
        sarcasm: Perception read the words as sarcastic.
        literal_meaning: What the words say.
        intended_meaning: What the person means.
        memory_ids: Retrieved memories the appraisal used (validated against the retrieved ids).
        source: "llm" or "fallback".
        llm_levels: The LLM's raw choices (levels), for the trace.
        priors: The perception priors blended in.
        notes: Repairs, fallbacks and other decisions.
    """

    relevance_goals: float
    relevance_human: float
    goal_congruence: float
    certainty: float
    agency: str
    coping_potential: float
    controllability: float
    urgency: float
    norm_compatibility: float
    human_emotion: str | None
    human_valence: float
    incongruity: float
    sarcasm: bool
    literal_meaning: str
    intended_meaning: str
    memory_ids: list[str] = field(default_factory=list)
    source: str = "llm"
    llm_levels: dict = field(default_factory=dict)
    priors: dict = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)

    def importance(self, config: AppraisalConfig = AppraisalConfig()) -> int:
        """Episode importance (1-10) from relevance, |valence| and urgency (no extra LLM call)."""
        strength = max(self.relevance_goals, self.relevance_human) * (0.5 + 0.5 * max(abs(self.human_valence),
                                                                                     abs(self.goal_congruence)))
        strength = min(1.0, strength + 0.2 * self.urgency)
        span = config.importance_max - config.importance_min
        return int(round(config.importance_min + span * strength))

    def summary(self, meaning: bool = True) -> str:
        """One or two sentences for the action prompt and the memory episode.

        Args:
            meaning: Start with the intended meaning (False: the rest only, e.g. when the emotionless robot's meaning
                was composed by the pipeline and must not reach its prompt).
        """
        who = f"{self.human_emotion} (valence {self.human_valence:+.2f})" if self.human_emotion else "not perceived"
        head = f"Meaning: {self.intended_meaning}" if meaning else ""
        sarcasm = "The words are sarcastic." if self.sarcasm else ""
        rest = (f"Their emotion: {who}. Goal congruence {self.goal_congruence:+.2f}, relevance to them "
                f"{self.relevance_human:.2f}, urgency {self.urgency:.2f}, caused by {self.agency}.")
        return " ".join(part for part in (head, sarcasm, rest) if part)

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> "Appraisal":
        return cls(**d)


def _literal(values) -> object:
    return Literal[tuple(values)]  # type: ignore[valid-type]


def make_appraisal_schema(emotion_candidates: list[str] | None, memory_ids: list[str], emotion: bool = True,
                          config: AppraisalConfig = AppraisalConfig()) -> type[BaseModel]:
    """The reply schema of one appraisal call.

    Args:
        emotion_candidates: Allowed values of ``human_emotion`` (perception's top candidates); ignored without emotion.
        memory_ids: Ids of the retrieved memories; ``memory_ids_used`` may only name these.
        emotion: False for the emotionless ablation: no ``human_emotion`` field (nothing else differs).
        config: Bounds of the meaning strings.

    Returns:
        A pydantic model class (closed choices, bounded strings and arrays).
    """
    text = (str, Field(min_length=1, max_length=config.max_meaning_chars))
    fields: dict = {"literal_meaning": text, "intended_meaning": text}
    if emotion:
        if not emotion_candidates:
            raise ValueError("make_appraisal_schema: emotion_candidates must name at least one emotion")
        fields["human_emotion"] = (_literal(emotion_candidates), ...)
    fields.update(relevance_to_goals=(Level, ...), relevance_to_human=(Level, ...), goal_congruence=(Congruence, ...),
                  certainty=(Level, ...), agency=(Agency, ...), coping_potential=(Level, ...),
                  controllability=(Level, ...), urgency=(Level, ...), norm_compatibility=(Norm, ...))
    if memory_ids:
        fields["memory_ids_used"] = (list[_literal(memory_ids)], Field(default_factory=list,
                                                                       max_length=len(memory_ids)))
    return create_model("AppraisalReply", __config__=ConfigDict(extra="forbid"), **fields)


def perception_priors(features: PerceptionFeatures | None) -> dict:
    """Deterministic anchors from perception (empty in the emotionless ablation)."""
    if features is None:
        return {}
    v, arousal = features.valence, features.arousal
    return {
        "goal_congruence": v,
        "relevance_human": min(1.0, 0.4 + 0.6 * max(abs(v), max(0.0, arousal))),
        "certainty": 1.0 - 0.5 * features.mismatch,
        "urgency": max(0.0, -v) * (0.5 + 0.5 * max(0.0, arousal)),
    }


def _blend(llm_value: float, prior: float | None, weight: float) -> float:
    return round(llm_value if prior is None else weight * prior + (1.0 - weight) * llm_value, 4)


def build_appraisal(reply: BaseModel, features: PerceptionFeatures | None, memory_ids: list[str],
                    config: AppraisalConfig = AppraisalConfig()) -> Appraisal:
    """Numeric :class:`Appraisal` from a validated reply, blended with the perception priors."""
    r = reply.model_dump()
    lv, pri, w = config.levels, perception_priors(features), config.prior_weight
    used = [i for i in r.get("memory_ids_used", []) if i in memory_ids]
    literal_meaning = r["literal_meaning"].strip()
    return Appraisal(
        relevance_goals=lv[r["relevance_to_goals"]],
        relevance_human=_blend(lv[r["relevance_to_human"]], pri.get("relevance_human"), w),
        goal_congruence=_blend(config.congruence[r["goal_congruence"]], pri.get("goal_congruence"), w),
        certainty=_blend(lv[r["certainty"]], pri.get("certainty"), w),
        agency=r["agency"],
        coping_potential=lv[r["coping_potential"]],
        controllability=lv[r["controllability"]],
        urgency=_blend(lv[r["urgency"]], pri.get("urgency"), w),
        norm_compatibility=config.norms[r["norm_compatibility"]],
        human_emotion=r.get("human_emotion") if features is not None else None,
        human_valence=features.valence if features is not None else 0.0,
        incongruity=min(1.0, max(features.sarcasm_score, features.mismatch)) if features is not None else 0.0,
        sarcasm=bool(features.sarcasm) if features is not None else False,
        literal_meaning=literal_meaning,
        intended_meaning=r.get("intended_meaning", literal_meaning).strip(),
        memory_ids=list(dict.fromkeys(used)),
        source="llm",
        llm_levels={k: v for k, v in r.items() if k not in ("literal_meaning", "intended_meaning")},
        priors={k: round(v, 4) for k, v in pri.items()},
    )


def fallback_appraisal(utterance: str, features: PerceptionFeatures | None, reason: str) -> Appraisal:
    """An appraisal from perception alone, used when the LLM's reply stays invalid."""
    pri = perception_priors(features)
    literal = utterance or "(nothing was said)"
    intended = literal
    if features is not None and features.sarcasm:
        intended = f"sarcasm: the opposite of '{literal}'"
    return Appraisal(
        relevance_goals=0.5, relevance_human=pri.get("relevance_human", 0.5),
        goal_congruence=pri.get("goal_congruence", 0.0), certainty=pri.get("certainty", 0.5), agency="circumstance",
        coping_potential=0.5, controllability=0.5, urgency=pri.get("urgency", 0.0), norm_compatibility=0.0,
        human_emotion=features.emotion if features is not None else None,
        human_valence=features.valence if features is not None else 0.0,
        incongruity=min(1.0, max(features.sarcasm_score, features.mismatch)) if features is not None else 0.0,
        sarcasm=bool(features.sarcasm) if features is not None else False,
        literal_meaning=literal, intended_meaning=intended, source="fallback", priors=pri,
        notes=[f"appraisal LLM reply invalid, perception-only fallback: {reason}"],
    )


#: The note of a turn whose appraisal the LLM was not asked for (``CharacterConfig.calls = "needed"``).
APPRAISAL_SKIPPED = ("appraisal LLM call skipped (calls=needed): the structure leads and reads the appraisal from "
                     "perception alone")


def structure_appraisal(utterance: str, features: PerceptionFeatures | None) -> Appraisal:
    """The appraisal the structure reads without asking the LLM (``calls="needed"``): :func:`fallback_appraisal`'s
    perception-only reading (``source`` ``"fallback"``: nothing of the LLM's), its note saying the call was skipped,
    not failed (:data:`APPRAISAL_SKIPPED`)."""
    appraisal = fallback_appraisal(utterance, features, "the structure reads it (calls=needed)")
    appraisal.notes = [APPRAISAL_SKIPPED]
    return appraisal


def appraisal_messages(*, profile_text: str, percept_text: str, perception_text: str, memories_text: str,
                       mood_text: str, candidates: list[str] | None, emotion: bool = True, note: str = "") -> list:
    """System + human messages of the appraisal call (templates ``appraisal_system`` and ``appraisal``; without
    emotion the perception, mood and emotion-field parts are left out, nothing else changes)."""
    system = render("appraisal_system", profile=profile_text)
    # The stable instructions come first and the turn's variable part last, so a cached prompt prefix is reused.
    parts = {"perception": "", "mood": "", "emotion_field": "", "candidates": ""}
    if emotion:
        parts = {"perception": render("appraisal_perception", perception=perception_text),
                 "mood": render("appraisal_mood", mood=mood_text),
                 "emotion_field": render("appraisal_emotion_field"),
                 "candidates": render("appraisal_candidates", candidates=", ".join(candidates or []))}
    human = render("appraisal", percept=percept_text, memories=memories_text, note=note, **parts)
    return [SystemMessage(content=system), HumanMessage(content=human)]
