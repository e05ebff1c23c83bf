"""The simulated person's affect model: its weights, her state, what she observes of a robot turn, her reaction,
and the deterministic steps between them (the action's fit, the speech's tone, her next state, her cues).

No LLM and no scenario here: :class:`robochar.experiments.world.human.SimulatedHuman` scores what she observed
against her profile and this turn's needs and moves her state with :func:`next_state`.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from functools import lru_cache
from typing import Any

POSITIVE = ("action", "needed", "liked", "helpful", "personal")
PENALTIES = ("annoyance", "misread", "tone_clash", "arm_failed")


@dataclass(frozen=True)
class HumanModelConfig:
    """Weights of the deterministic affect model (defaults documented in docs/experiments.md; set a priori, before
    the agreement with the paper's reactions was first measured, and not changed after).

    The answer's score is ``s = sum_i(w_i * c_i) / sum_i(w_i) - sum_j(p_j * c_j)`` over the components that apply
    this turn (``needed`` only when the scenario names needed objects), all ``c`` in [0, 1]:

    - action: the action fits this turn's needs (a ``helpful_actions`` spec: 1; the right action with another
      object: 0.5), and the arm carried it out;
    - needed: share of the needed objects handed to her or named in the speech;
    - liked: something she likes was handed, served or shown, or named in the speech;
    - helpful: helpful words in the speech (two hits = 1);
    - personal: the speech talks to her ("you", her name), not about an input;
    - penalties: annoyance (one annoying phrase = 0.5, two or more = 1), misread (a word that shows the robot took
      her the wrong way: one of her scenario's misread words, or a reaction of the wrong sign to her news, such as
      being glad about an exam she failed, see :meth:`SimulatedHuman.wrong_affect`), tone_clash (she shares good news and the speech's VADER compound is negative), arm_failed.

    Attributes:
        w_action, w_needed, w_liked, w_helpful, w_personal: Weights of the positive components.
        annoyance_penalty, misread_penalty, tone_clash_penalty, arm_failure_penalty: Penalties.
        misread_valence: |her valence| from which a reaction of the other sign to her news misreads her.
        neutral_score: Score with no effect on valence or engagement.
        valence_gain: Valence change per unit of (s - neutral_score).
        engagement_gain: Engagement change per unit of (s - neutral_score).
        arousal_gain: Arousal rise per unit of penalties, and calming per unit of good score when she is down.
        engagement_carryover: Share of the previous scenario's final engagement she brings to the next one; the rest
            is her profile's baseline engagement.
        disengaged_below: Engagement under which her cue says she disengages.
        same_band: |valence change| below this counts as "same" (cues, composed lines, the agreement figure).
        tone_up_valence: Her valence above which a negative-sounding reply clashes with her mood.
        tone_negative_compound: VADER compound of the speech at or below which it sounds negative.
        repair_echoes: Re-ask the LLM (up to its ``max_repairs``) when her words echo or narrate; off by default,
            only a reply that is not the schema's JSON is re-asked (:func:`repairable`).
    """

    w_action: float = 0.30
    w_needed: float = 0.15
    w_liked: float = 0.15
    w_helpful: float = 0.20
    w_personal: float = 0.20
    annoyance_penalty: float = 0.40
    misread_penalty: float = 0.60
    misread_valence: float = 0.2
    tone_clash_penalty: float = 0.40
    arm_failure_penalty: float = 0.30
    neutral_score: float = 0.30
    valence_gain: float = 0.8
    engagement_gain: float = 0.8
    arousal_gain: float = 0.3
    engagement_carryover: float = 0.5
    disengaged_below: float = 0.3
    same_band: float = 0.1
    tone_up_valence: float = 0.2
    tone_negative_compound: float = -0.3
    repair_echoes: bool = False


@dataclass
class HumanState:
    """Valence in [-1, 1], arousal in [0, 1], engagement (willingness to keep talking) in [0, 1]."""

    valence: float
    arousal: float
    engagement: float

    def to_dict(self) -> dict[str, float]:
        return {k: round(float(v), 4) for k, v in asdict(self).items()}


@dataclass
class Observation:
    """What the person can observe of one robot turn (nothing of its mind).

    Attributes:
        speech: What the robot said.
        action: The action's name; ``args`` its arguments.
        arm_success: Whether the arm carried it out (None: no arm, taken as carried out).
    """

    speech: str = ""
    action: str = "speak_only"
    args: dict[str, Any] = field(default_factory=dict)
    arm_success: bool | None = None

    @classmethod
    def from_trace(cls, step: dict[str, Any], arm: dict[str, Any] | None = None,
                   structure_only: bool = False) -> "Observation":
        """From a ``StepTrace.to_dict()`` and the arm's summary; ``structure_only`` takes the speech the pipeline
        composed from structure (``step["structure_only"]["speech"]``) instead of the speech used."""
        action = step.get("action") or {}
        speech = (step.get("structure_only") or {}).get("speech", "") if structure_only else step.get("speech", "")
        success = (arm or {}).get("success")
        return cls(speech=str(speech or ""), action=str(action.get("name") or "speak_only"),
                   args=dict(action.get("args") or {}), arm_success=None if success is None else bool(success))

    @classmethod
    def from_reference(cls, ref: Any) -> "Observation":
        """A published answer (a scenario ``reference`` entry), its action taken as carried out."""
        return cls(speech=ref.speech, action=ref.action.name, args=dict(ref.action.args))


@dataclass
class Reaction:
    """The person's reaction to one robot answer."""

    utterance: str
    utterance_provenance: str  # "llm" or "composed"
    cues: str
    before: HumanState
    state: HumanState
    score: float
    components: dict[str, dict[str, Any]]
    reasons: list[str]
    llm_calls: int = 0
    llm: dict[str, float] = field(default_factory=dict)
    words_error: str | None = None  # why the LLM's words were rejected after the repairs (then the line is composed)
    remark: str = ""  # a line the simulator composed from her profile, appended to her words (adaptation runs)
    words_skipped: str | None = None  # why the LLM was not asked for her words (calls=needed), else None

    @property
    def valence(self) -> float:
        return self.state.valence

    def describe(self) -> str:
        """The reaction the way the paper writes it: ``[cues] "words"``."""
        return f'[{self.cues}] "{self.utterance}"'

    def state_dict(self) -> dict[str, Any]:
        """The state part only (the structure-only reference's row)."""
        return {"before": self.before.to_dict(), "state": self.state.to_dict(), "score": round(self.score, 4),
                "components": self.components}

    def to_dict(self) -> dict[str, Any]:
        return {"utterance": self.utterance, "utterance_provenance": self.utterance_provenance, "cues": self.cues,
                **self.state_dict(), "reasons": self.reasons, "llm_calls": self.llm_calls, "llm": self.llm,
                "words_error": self.words_error, **({"remark": self.remark, "remark_provenance": "profile"}
                                                    if self.remark else {}),
                **({"words_skipped": self.words_skipped} if self.words_skipped else {})}


def _clip(x: float, lo: float, hi: float) -> float:
    return max(lo, min(hi, x))


@lru_cache(maxsize=1)
def _vader():
    from vaderSentiment.vaderSentiment import SentimentIntensityAnalyzer

    return SentimentIntensityAnalyzer()


def speech_tone(speech: str) -> float:
    """VADER compound of the speech in [-1, 1] (0 for no speech)."""
    return float(_vader().polarity_scores(speech)["compound"]) if speech.strip() else 0.0




def action_fit(action: str, args: dict[str, Any], specs: list[str]) -> float:
    """1 for a ``helpful_actions`` spec (``action`` or ``action:object``), 0.5 for the right action with another
    object, else 0."""
    values = {str(v) for v in args.values()}
    best = 0.0
    for spec in specs:
        name, _, obj = spec.partition(":")
        if name == action:
            best = max(best, 1.0 if (not obj or obj in values) else 0.5)
    return best


def next_state(before: HumanState, s: float, comp: dict[str, float], config: HumanModelConfig) -> HumanState:
    """Her state after an answer of score ``s`` with component values ``comp`` (deterministic)."""
    d = s - config.neutral_score
    calming = max(0.0, d) if before.valence < 0 else 0.0
    upset = sum(comp.get(k, 0.0) for k in PENALTIES)
    arousal = before.arousal + config.arousal_gain * (upset - calming)
    return HumanState(valence=_clip(before.valence + config.valence_gain * d, -1.0, 1.0),
                      arousal=_clip(arousal, 0.0, 1.0),
                      engagement=_clip(before.engagement + config.engagement_gain * d, 0.0, 1.0))


#: The nine cases of her cue (:func:`cue_kind`), in the order :func:`cues_for` tests them; the categories of a cues
#: file (:mod:`robochar.experiments.world.adaptation_phrasing`).
CUE_KINDS = ("confused_then_irritated", "annoyed_but_amused", "annoyed_and_disappointed", "less_happy", "relieved",
             "less_concerned", "still_concerned", "happier", "remains_happy")
#: Each case's fixed cue, in the appendix's vocabulary (``", then disengaged."`` or ``"."`` is added).
FIXED_CUES = {"confused_then_irritated": "Looks confused then irritated",
              "annoyed_but_amused": "Looks annoyed and amused",
              "annoyed_and_disappointed": "Looks annoyed and disappointed",
              "less_happy": "Less happy",
              "relieved": "Looks relieved and less concerned",
              "less_concerned": "Looks less concerned",
              "still_concerned": "Still looks concerned",
              "happier": "Looks happier",
              "remains_happy": "Remains happy"}


def cue_kind(before: HumanState, after: HumanState, comp: dict[str, float],
             config: HumanModelConfig) -> tuple[str, bool]:
    """Which of :data:`CUE_KINDS` the state change shows, and whether she disengages."""
    dv = after.valence - before.valence
    disengaged = after.engagement < config.disengaged_below
    if comp.get("misread") or comp.get("tone_clash"):
        kind = "confused_then_irritated"
    elif comp.get("annoyance") and dv >= 0:
        kind = "annoyed_but_amused"
    elif comp.get("annoyance") or dv <= -config.same_band:
        kind = "annoyed_and_disappointed" if before.valence < 0 else "less_happy"
    elif before.valence < 0:
        kind = "relieved" if dv > 0.3 else ("less_concerned" if dv >= config.same_band else "still_concerned")
    else:
        kind = "happier" if dv >= config.same_band else "remains_happy"
    return kind, disengaged


def fixed_cue(kind: str, disengaged: bool) -> str:
    """The fixed cue of a case: ``fixed_cue("happier", True)`` -> ``"Looks happier, then disengaged."``."""
    return FIXED_CUES[kind] + (", then disengaged." if disengaged else ".")


def cues_for(before: HumanState, after: HumanState, comp: dict[str, float], config: HumanModelConfig) -> str:
    """Bracketed cues from the state change, in the appendix's vocabulary (:func:`cue_kind`, :func:`fixed_cue`)."""
    return fixed_cue(*cue_kind(before, after, comp, config))


def feeling_words(cues: str) -> str:
    """``"Looks relieved and less concerned."`` -> ``"relieved and less concerned"`` (for a second-person prompt);
    a cue of another phrasing is lower-cased without its full stop (``"Brightens noticeably."`` -> ``"brightens
    noticeably"``)."""
    text = cues.strip().rstrip(".")
    for prefix in ("Looks ", "Still looks "):
        if text.startswith(prefix):
            text = ("still " if prefix.startswith("Still") else "") + text[len(prefix):]
    return text[:1].lower() + text[1:]


def direction(dv: float, config: HumanModelConfig = HumanModelConfig()) -> str:
    """``better`` / ``same`` / ``worse`` for a valence change (``same`` within ``config.same_band``)."""
    return "better" if dv >= config.same_band else "worse" if dv <= -config.same_band else "same"

