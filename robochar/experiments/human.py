"""The simulated human (Ella): a hidden profile, a deterministic affect model, and LLM-written reaction words.

Ella's *state* (valence, arousal, engagement) is computed, not generated: the robot's answer is judged against the
scenario's gold labels and her hidden profile (:func:`robochar.experiments.metrics.judge_turn`: did it read what she
meant, recall what she needed, do something she finds helpful, use words she likes or finds annoying?), and a
weighted score moves her state (:class:`HumanModelConfig`). Her bracketed cues follow from the state change, as in
the paper's appendix ("[Looks relieved.]", "[Looks confused then irritated.]"). Only her words are written by the
LLM (any backend, through :class:`robochar.llm.StructuredLLM`), constrained by a short schema and told how she feels
and why. A small model therefore cannot make the numbers the figures plot wrong; it can only word them badly.
"""

from __future__ import annotations

import re
from dataclasses import asdict, dataclass, field
from typing import Any

from langchain_core.messages import HumanMessage, SystemMessage
from pydantic import BaseModel, ConfigDict, Field, field_validator

from robochar.experiments.metrics import Embedder, JudgeConfig, Judgement, RobotTurn, judge_turn
from robochar.experiments.scenarios import Scenario, ScenarioFile, normalise_text
from robochar.llm import LLMOutputError
from robochar.prompts import render

STAGE = "human_reaction"
MAX_REACTION_CHARS = 160


class ReactionWords(BaseModel):
    """What the simulated person says back (the only LLM-written part of a reaction)."""

    model_config = ConfigDict(extra="forbid")
    utterance: str = Field(min_length=1, max_length=MAX_REACTION_CHARS,
                           description="What the person says next, one or two short sentences, in her own voice.")


@dataclass(frozen=True)
class HumanModelConfig:
    """Weights of the deterministic affect model (defaults documented in docs/experiments.md).

    The answer's score is ``s = sum(w_i * c_i) - annoyance_penalty * annoyance - misread_penalty * misread`` with
    components ``c`` in [0, 1]: understood (half meaning read, half emotion read), recall (fraction of needed facts),
    action fit, liked (a favourite item shown or named), helpful words (two hits = 1). ``s`` lies in [-1, 1] and
    ``neutral_score`` is the score that leaves her state unchanged.

    Attributes:
        w_understood, w_recall, w_action, w_liked, w_helpful: Weights of the components (sum to 1).
        annoyance_penalty: Subtracted per unit annoyance (one annoying phrase = 0.5, two or more = 1).
        misread_penalty: Subtracted when the answer shows a misreading (e.g. "curved" as a rejection).
        neutral_score: Score with no effect on valence or engagement.
        valence_gain: Valence change per unit of (s - neutral_score).
        engagement_gain: Engagement change per unit of (s - neutral_score).
        arousal_gain: Arousal rise per unit annoyance/misread, and calming per unit of good score when she is down.
        engagement_carryover: Share of the previous scenario's final engagement she brings to the next one; the rest
            is her profile's baseline engagement.
        disengaged_below: Engagement under which her cue says she disengages.
    """

    w_understood: float = 0.35
    w_recall: float = 0.20
    w_action: float = 0.20
    w_liked: float = 0.10
    w_helpful: float = 0.15
    annoyance_penalty: float = 0.40
    misread_penalty: float = 0.60
    neutral_score: float = 0.35
    valence_gain: float = 0.8
    engagement_gain: float = 0.8
    arousal_gain: float = 0.3
    engagement_carryover: float = 0.5
    disengaged_below: float = 0.3


@dataclass
class HumanState:
    """Valence in [-1, 1], arousal in [0, 1], engagement (willingness to keep talking) in [0, 1]."""

    valence: float
    arousal: float
    engagement: float

    def to_dict(self) -> dict[str, float]:
        return {k: round(float(v), 4) for k, v in asdict(self).items()}


@dataclass
class Reaction:
    """The person's reaction to one robot answer."""

    utterance: str
    cues: str
    before: HumanState
    state: HumanState
    score: float
    components: dict[str, float]
    reasons: list[str]
    judgement: Judgement
    llm_calls: int = 0
    llm: dict[str, float] = field(default_factory=dict)
    words_error: str | None = None  # why the LLM's words were rejected after the repairs (then utterance is "")

    @property
    def valence(self) -> float:
        return self.state.valence

    def describe(self) -> str:
        """The reaction the way the paper writes it: ``[cues] "words"``."""
        return f'[{self.cues}] "{self.utterance}"'

    def to_dict(self) -> dict[str, Any]:
        return {"utterance": self.utterance, "cues": self.cues, "before": self.before.to_dict(),
                "state": self.state.to_dict(), "score": round(self.score, 4), "components": self.components,
                "reasons": self.reasons, "llm_calls": self.llm_calls, "llm": self.llm, "words_error": self.words_error}


_SENTENCE_END = re.compile(r"(?<=[.!?\u2026])\s+")


def tidy_words(text: str, speaker: str, max_sentences: int = 3, max_chars: int = MAX_REACTION_CHARS) -> str:
    """Her words as she would say them: quotes, a leading ``Name [cues]:`` or self-address and bracketed stage
    directions dropped, repeated sentences (a small model's loops) removed, a sentence cut off by the length limit
    dropped when a complete one precedes it.

    Raises:
        ValueError: fewer than two words are left (the reply is not a line of dialogue); as a validator of the reply
            schema this makes :class:`robochar.llm.StructuredLLM` ask for a repair.
    """
    t = normalise_text(text)
    prefix = re.compile(r"^\s*(?:" + re.escape(speaker) + r"\b)?\s*(?:\[[^\]]*\]?|\([^)]*\)?)?\s*[:,]?\s*[\"']?\s*",
                        re.IGNORECASE)
    t = prefix.sub("", t, count=1)
    t = re.sub(r"\[[^\]]*\]", " ", t)
    t = " ".join(t.strip().strip('"').split())
    out, seen = [], set()
    for sentence in _SENTENCE_END.split(t):
        key = re.sub(r"\W+", " ", sentence.lower()).strip()
        if key and key not in seen:
            seen.add(key)
            out.append(sentence.strip())
    cut_off = len(text) >= max_chars - 2
    if cut_off and len(out) > 1 and not re.search(r"[.!?\u2026]$", out[-1]):
        out.pop()
    words = " ".join(out[:max_sentences]).strip()
    if len(re.findall(r"\w+", words)) < 2:
        raise ValueError(f"not a line of {speaker}'s dialogue: {text!r}")
    return words


def _word_set(text: str) -> set[str]:
    return set(re.findall(r"\w+", text.lower()))


def check_not_echo(words: str, echoes: list[str], max_overlap: float = 0.7) -> str:
    """Reject a line that copies a given text (her own last words, the robot's speech) or narrates (ends in ``:``).

    ``max_overlap`` is the largest share of the line's distinct words that may come from one such text.

    Raises:
        ValueError: an echo or narration (a validator error, so the LLM is asked for a repair).
    """
    if words.rstrip().endswith(":"):
        raise ValueError(f"narration, not a line of dialogue: {words!r}")
    mine = _word_set(words)
    for text in echoes:
        other = _word_set(text)
        if mine and other and len(mine & other) / len(mine) > max_overlap:
            raise ValueError(f"repeats {text!r} instead of reacting to it: {words!r}")
    return words


def reaction_schema(speaker: str, echoes: list[str] | None = None) -> type[ReactionWords]:
    """:class:`ReactionWords` whose validator tidies the words of ``speaker`` and rejects copies of ``echoes``
    (same JSON schema for every speaker)."""
    echoes = [e for e in (echoes or []) if e.strip()]

    class _Words(ReactionWords):
        __doc__ = ReactionWords.__doc__
        model_config = ConfigDict(extra="forbid", title="ReactionWords")

        @field_validator("utterance")
        @classmethod
        def _tidy(cls, v: str) -> str:
            return check_not_echo(tidy_words(v, speaker), echoes)

    return _Words


def _clip(x: float, lo: float, hi: float) -> float:
    return max(lo, min(hi, x))


def score_answer(j: Judgement, config: HumanModelConfig = HumanModelConfig()) -> tuple[float, dict[str, float]]:
    """The weighted score ``s`` of an answer and its components (see :class:`HumanModelConfig`)."""
    comp = {"understood": 0.5 * j.meaning_read + 0.5 * j.emotion_read, "recall": j.recall,
            "action": j.action_fit, "liked": 1.0 if j.liked_hits else 0.0,
            "helpful": min(1.0, len(j.helpful_hits) / 2.0),
            "annoyance": min(1.0, 0.5 * len(j.annoying_hits)), "misread": 1.0 if j.misread_hits else 0.0}
    c = config
    s = (c.w_understood * comp["understood"] + c.w_recall * comp["recall"] + c.w_action * comp["action"]
         + c.w_liked * comp["liked"] + c.w_helpful * comp["helpful"]
         - c.annoyance_penalty * comp["annoyance"] - c.misread_penalty * comp["misread"])
    return s, comp


def next_state(before: HumanState, s: float, comp: dict[str, float], config: HumanModelConfig) -> HumanState:
    """Her state after an answer of score ``s`` (deterministic)."""
    d = s - config.neutral_score
    calming = max(0.0, d) if before.valence < 0 else 0.0
    arousal = before.arousal + config.arousal_gain * (comp["annoyance"] + comp["misread"] - calming)
    return HumanState(valence=_clip(before.valence + config.valence_gain * d, -1.0, 1.0),
                      arousal=_clip(arousal, 0.0, 1.0),
                      engagement=_clip(before.engagement + config.engagement_gain * d, 0.0, 1.0))


def cues_for(before: HumanState, after: HumanState, comp: dict[str, float], config: HumanModelConfig) -> str:
    """Bracketed cues from the state change, in the appendix's vocabulary."""
    dv = after.valence - before.valence
    disengaged = after.engagement < config.disengaged_below
    if comp["misread"]:
        text = "Looks confused then irritated"
    elif comp["annoyance"] and dv >= 0:
        text = "Looks annoyed and amused"
    elif comp["annoyance"] or dv < -0.05:
        text = "Looks annoyed and disappointed" if before.valence < 0 else "Less happy"
    elif before.valence < 0:
        text = "Looks relieved and less concerned" if dv > 0.3 else ("Looks less concerned" if dv > 0.05
                                                                      else "Still looks concerned")
    else:
        text = "Looks happier" if dv > 0.05 else "Remains happy"
    return text + (", then disengaged." if disengaged else ".")


def feeling_words(cues: str) -> str:
    """``"Looks relieved and less concerned."`` -> ``"relieved and less concerned"`` (for a second-person prompt)."""
    text = cues.strip().rstrip(".")
    for prefix in ("Looks ", "Still looks "):
        if text.startswith(prefix):
            text = ("still " if prefix.startswith("Still") else "") + text[len(prefix):]
    return text[:1].lower() + text[1:]


def reasons_for(j: Judgement, comp: dict[str, float]) -> list[str]:
    """Why she feels as she does, as short sentences for the reaction prompt."""
    out = ["The robot got what you really meant." if j.meaning_read else "The robot missed what you really meant."]
    if j.misread_hits:
        out.append("It misunderstood you completely.")
    if any(j.facts.values()):
        out.append("It remembered what matters to you.")
    if comp["action"] >= 1.0:
        out.append("What it did was just what you needed.")
    if j.liked_hits:
        out.append("It offered something you love (" + ", ".join(j.liked_hits) + ").")
    if j.annoying_hits:
        out.append("It sounded robotic or pushy to you.")
    return out


class SimulatedHuman:
    """The person of a scenario file, reacting to each robot answer.

    Args:
        sfile: The scenario file (its ``human`` profile is hers).
        llm: A :class:`robochar.llm.StructuredLLM` that writes her words (stage ``"human_reaction"``).
        config: The affect model's weights.
        judge_config: Thresholds of the judgement.
        embedder: Optional texts -> unit vectors for the meaning margin.
    """

    def __init__(self, sfile: ScenarioFile, llm: Any, config: HumanModelConfig = HumanModelConfig(),
                 judge_config: JudgeConfig = JudgeConfig(), embedder: Embedder | None = None) -> None:
        self.sfile, self.llm, self.config, self.judge_config, self.embedder = sfile, llm, config, judge_config, embedder
        self.profile = sfile.human
        self.engagement = self.profile.engagement

    def arrive(self, scenario: Scenario) -> HumanState:
        """Her state as the scenario starts: its gold valence/arousal, engagement carried over from before."""
        c = self.config
        eng = c.engagement_carryover * self.engagement + (1 - c.engagement_carryover) * self.profile.engagement
        return HumanState(valence=scenario.gold.valence, arousal=scenario.gold.arousal, engagement=eng)

    def appraise(self, scenario: Scenario, turn: RobotTurn) -> tuple[HumanState, HumanState, float, dict, Judgement]:
        """The deterministic part of a reaction: judgement, score and state change (no LLM, no side effects)."""
        j = judge_turn(scenario, self.sfile, turn, self.embedder, self.judge_config)
        s, comp = score_answer(j, self.config)
        before = self.arrive(scenario)
        return before, next_state(before, s, comp, self.config), s, comp, j

    def react(self, scenario: Scenario, turn: RobotTurn) -> Reaction:
        """React to the robot's answer: state and cues computed, words written by the LLM.

        If the LLM's words still fail validation after the bounded repairs, she says nothing (``utterance`` is
        empty) and ``words_error`` holds why; the raw replies are in the call log. Her state is unaffected.
        """
        before, after, s, comp, j = self.appraise(scenario, turn)
        cues = cues_for(before, after, comp, self.config)
        reasons = reasons_for(j, comp)
        p = self.profile
        system = render("human_system", name=p.name, persona=p.persona, max_chars=MAX_REACTION_CHARS)
        user = render("human_reaction", name=p.name, situation=scenario.title, utterance=scenario.utterance,
                      your_cues=scenario.cues, action=turn.action_text() or "does nothing",
                      speech=turn.speech or "(nothing)", cues=cues, reasons=" ".join(reasons),
                      feeling=feeling_words(cues),
                      valence=f"{after.valence:+.1f}", engagement=f"{after.engagement:.1f}")
        start = len(self.llm.calls)
        words_error = None
        try:
            utterance = self.llm.call(stage=STAGE, schema=reaction_schema(p.name, [scenario.utterance, turn.speech]),
                                      messages=[SystemMessage(content=system), HumanMessage(content=user)]).utterance
        except LLMOutputError as err:  # her state and cues stand; she says nothing rather than the model's garbage
            utterance, words_error = "", "; ".join(err.errors)
        calls = self.llm.calls_since(start)
        self.engagement = after.engagement
        return Reaction(utterance=utterance, words_error=words_error, cues=cues, before=before, state=after, score=s,
                        components={k: round(v, 4) for k, v in comp.items()}, reasons=reasons, judgement=j,
                        llm_calls=len(calls),
                        llm={"prompt_tokens": sum(c.prompt_tokens for c in calls),
                             "completion_tokens": sum(c.completion_tokens for c in calls),
                             "seconds": round(sum(c.latency_s for c in calls), 3)})
