"""The simulated person (Ella): a hidden profile, a deterministic affect model fed only by what she observes, and
words written by an LLM.

She observes what a person in the kitchen would: the robot's speech, its action with its arguments, the objects the
action hands, serves or shows her, and whether the arm carried it out (:class:`Observation`). Against her hidden
profile (likes, helpful and annoying words) and this turn's needs (the scenario's ``human:`` block: helpful actions,
needed objects, words that show she was misread) each observation moves a weighted score, and the score moves her
state (:class:`HumanModelConfig`). She never sees the robot's appraisal, perceived emotion, memories or thought,
and never a judgement. Her bracketed cues follow from the state change, as in the paper's appendix. Only her words
come from the LLM (:mod:`robochar.experiments.world.human_words`), told her situation, what she observed and how she feels
(cue words, no verdicts); if they stay unusable a line is composed from her state and marked as composed.

How often her valence moves the way the paper's Ella moved in the 20 appendix transcripts is measured by
:func:`reference_agreement` (reported, never tuned to: the weights were fixed before it was first computed).
"""

from __future__ import annotations

import math
import re
from dataclasses import asdict, dataclass, field
from functools import lru_cache
from typing import Any

from langchain_core.messages import HumanMessage, SystemMessage

from robochar.actions import ActionSpace, load_action_space
from robochar.experiments.world.human_words import (MAX_REACTION_CHARS, UTTERANCE_DESCRIPTION, ReactionWords,
                                              check_not_echo, compose_words, reaction_kind, reaction_schema,
                                              tidy_words)
from robochar.experiments.world import reading
from robochar.experiments.world.scenarios import Scenario, ScenarioFile, find_keywords
from robochar.llm import LLMOutputError
from robochar.prompts import render

__all__ = ["HumanModelConfig", "HumanState", "Observation", "Reaction", "ReactionWords", "SimulatedHuman",
           "check_not_echo", "cues_for", "feeling_words", "next_state", "reaction_schema", "reference_agreement",
           "tidy_words", "UTTERANCE_DESCRIPTION"]

STAGE = "human_reaction"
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
                                                    if self.remark else {})}


def _clip(x: float, lo: float, hi: float) -> float:
    return max(lo, min(hi, x))


@lru_cache(maxsize=1)
def _vader():
    from vaderSentiment.vaderSentiment import SentimentIntensityAnalyzer

    return SentimentIntensityAnalyzer()


def speech_tone(speech: str) -> float:
    """VADER compound of the speech in [-1, 1] (0 for no speech)."""
    return float(_vader().polarity_scores(speech)["compound"]) if speech.strip() else 0.0


def _words(value: Any) -> str:
    return str(value).replace("_", " ")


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


def cues_for(before: HumanState, after: HumanState, comp: dict[str, float], config: HumanModelConfig) -> str:
    """Bracketed cues from the state change, in the appendix's vocabulary."""
    dv = after.valence - before.valence
    disengaged = after.engagement < config.disengaged_below
    if comp.get("misread") or comp.get("tone_clash"):
        text = "Looks confused then irritated"
    elif comp.get("annoyance") and dv >= 0:
        text = "Looks annoyed and amused"
    elif comp.get("annoyance") or dv <= -config.same_band:
        text = "Looks annoyed and disappointed" if before.valence < 0 else "Less happy"
    elif before.valence < 0:
        text = "Looks relieved and less concerned" if dv > 0.3 else ("Looks less concerned" if dv >= config.same_band
                                                                      else "Still looks concerned")
    else:
        text = "Looks happier" if dv >= config.same_band else "Remains happy"
    return text + (", then disengaged." if disengaged else ".")


def feeling_words(cues: str) -> str:
    """``"Looks relieved and less concerned."`` -> ``"relieved and less concerned"`` (for a second-person prompt)."""
    text = cues.strip().rstrip(".")
    for prefix in ("Looks ", "Still looks "):
        if text.startswith(prefix):
            text = ("still " if prefix.startswith("Still") else "") + text[len(prefix):]
    return text[:1].lower() + text[1:]


def direction(dv: float, config: HumanModelConfig = HumanModelConfig()) -> str:
    """``better`` / ``same`` / ``worse`` for a valence change (``same`` within ``config.same_band``)."""
    return "better" if dv >= config.same_band else "worse" if dv <= -config.same_band else "same"


class SimulatedHuman:
    """The person of a scenario file, reacting to what she observes of each robot answer.

    Args:
        sfile: The scenario file (its ``human`` profile is hers).
        llm: A :class:`robochar.llm.StructuredLLM` that writes her words (stage ``"human_reaction"``); None: no
            LLM words, every line composed from her state (the structure-only reference person).
        config: The affect model's weights.
        action_space: For the actions' descriptions and required objects (default ``data/action_space.yaml``).
    """

    def __init__(self, sfile: ScenarioFile, llm: Any = None, config: HumanModelConfig = HumanModelConfig(),
                 action_space: ActionSpace | None = None) -> None:
        self.sfile, self.llm, self.config = sfile, llm, config
        self.space = action_space or load_action_space()
        self.profile = sfile.human
        self.engagement = self.profile.engagement

    def arrive(self, scenario: Scenario) -> HumanState:
        """Her state as the scenario starts: its valence/arousal (what the day did to her), engagement carried
        over from before."""
        c = self.config
        eng = c.engagement_carryover * self.engagement + (1 - c.engagement_carryover) * self.profile.engagement
        return HumanState(valence=scenario.gold.valence, arousal=scenario.gold.arousal, engagement=eng)

    def objects_of(self, obs: Observation) -> list[str]:
        """The objects the action hands, serves or shows her: its object-valued arguments and required objects."""
        spec = self.space.actions.get(obs.action)
        args = [v for v in obs.args.values() if isinstance(v, str) and v in self.space.objects]
        return list(dict.fromkeys(args + list(spec.requires if spec else ())))

    def components(self, scenario: Scenario, obs: Observation, before: HumanState) -> dict[str, dict[str, Any]]:
        """What she observed and what each observation is worth: ``{name: {"value", "observed"}}``."""
        needs, p, speech = scenario.human, self.profile, obs.speech
        carried_out = obs.arm_success is not False
        objects = self.objects_of(obs) if carried_out else []
        shown = " ".join(_words(o) for o in objects)
        comp: dict[str, dict[str, Any]] = {}
        fit = action_fit(obs.action, obs.args, needs.helpful_actions) if carried_out else 0.0
        comp["action"] = {"value": fit, "observed": [self.action_text(obs)]}
        if needs.needed_objects:
            got = [o for o in needs.needed_objects if o in objects or find_keywords(speech, [_words(o)])]
            comp["needed"] = {"value": len(got) / len(needs.needed_objects), "observed": got}
        liked = list(dict.fromkeys(find_keywords(f"{speech} {shown}", p.likes)))
        comp["liked"] = {"value": 1.0 if liked else 0.0, "observed": liked}
        helpful = find_keywords(speech, p.helpful + needs.helpful)
        comp["helpful"] = {"value": min(1.0, len(helpful) / 2.0), "observed": helpful}
        addressed = find_keywords(speech, ["you", "your", "you're", "you've", "you'll", "yourself", p.name])
        comp["personal"] = {"value": 1.0 if addressed else 0.0, "observed": addressed}
        annoying = find_keywords(speech, p.annoying + needs.annoying)
        comp["annoyance"] = {"value": min(1.0, 0.5 * len(annoying)), "observed": annoying}
        misread = find_keywords(speech, needs.misread) + self.wrong_affect(scenario, speech, before)
        misread = list(dict.fromkeys(misread))
        comp["misread"] = {"value": 1.0 if misread else 0.0, "observed": misread}
        tone = speech_tone(speech)
        clash = before.valence > self.config.tone_up_valence and tone <= self.config.tone_negative_compound
        comp["tone_clash"] = {"value": 1.0 if clash else 0.0, "observed": [f"speech tone {tone:+.2f}"] if clash else []}
        comp["arm_failed"] = {"value": 0.0 if carried_out else 1.0, "observed": [] if carried_out else [obs.action]}
        return comp

    def wrong_affect(self, scenario: Scenario, speech: str, before: HumanState) -> list[str]:
        """Words in which the robot reacts to her news with the wrong sign, as she hears them: glad about it or
        congratulating her when she feels bad (valence <= -``misread_valence``: a sarcastic "That went so well."),
        commiserating when she feels good. Her own words repeated back and negated phrases do not count."""
        lex = reading.load_lexicon()
        band = self.config.misread_valence
        phrases = (lex.good_news_reaction if before.valence <= -band else
                   lex.bad_news_reaction if before.valence >= band else ())
        text = reading.mask_echo(speech, f"{scenario.utterance} {scenario.cues}")
        return reading.counted(reading.find_hits(text, phrases, self.profile.name, lex))

    def score(self, comp: dict[str, dict[str, Any]]) -> tuple[float, dict[str, float]]:
        """The score ``s`` and each component's signed effect on it (see :class:`HumanModelConfig`)."""
        c = self.config
        weights = {k: getattr(c, f"w_{k}") for k in POSITIVE if k in comp}
        penalties = {"annoyance": c.annoyance_penalty, "misread": c.misread_penalty,
                     "tone_clash": c.tone_clash_penalty, "arm_failed": c.arm_failure_penalty}
        total = sum(weights.values())
        effects = {k: w * comp[k]["value"] / total for k, w in weights.items()}
        effects.update({k: -p * comp[k]["value"] for k, p in penalties.items()})
        return sum(effects.values()), effects

    def appraise(self, scenario: Scenario, obs: Observation) -> tuple[HumanState, HumanState, float, dict]:
        """The deterministic part of a reaction (no LLM, no side effects): (before, after, score, components with
        each one's ``effect``)."""
        before = self.arrive(scenario)
        comp = self.components(scenario, obs, before)
        s, effects = self.score(comp)
        for k, e in effects.items():
            comp[k] = {"value": round(comp[k]["value"], 4), "effect": round(e, 4), "observed": comp[k]["observed"]}
        after = next_state(before, s, {k: v["value"] for k, v in comp.items()}, self.config)
        return before, after, s, comp

    def action_text(self, obs: Observation) -> str:
        """The action as she sees it: its description with its arguments, and whether the arm managed it."""
        spec = self.space.actions.get(obs.action)
        text = spec.description.rstrip(".") if spec else _words(obs.action)
        if obs.args:
            text += " (" + ", ".join(_words(v) for v in obs.args.values()) + ")"
        return text + (". The arm fails to do it." if obs.arm_success is False else ".")

    def react(self, scenario: Scenario, obs: Observation) -> Reaction:
        """React to what she observed: state and cues computed, words written by the LLM (or composed).

        If the LLM's words still fail validation after the bounded repairs (none for words that echo: see
        :func:`repairable`), or there is no LLM, her line is composed from her state change
        (``utterance_provenance: "composed"``, ``words_error`` says why); the raw replies are in the call log. Her
        state does not depend on her words.
        """
        before, after, s, comp = self.appraise(scenario, obs)
        values = {k: v["value"] for k, v in comp.items()}
        cues = cues_for(before, after, values, self.config)
        kind = reaction_kind(after.valence - before.valence, bool(values["misread"] or values["tone_clash"]),
                             bool(values["annoyance"]), before.valence < 0, self.config.same_band)
        utterance, provenance, words_error, calls = "", "composed", None, []
        if self.llm is not None:
            p = self.profile
            system = render("human_system", name=p.name, persona=p.persona, max_chars=MAX_REACTION_CHARS)
            user = render("human_reaction", situation=re.sub(r"^Scenario [^:]*:\s*", "", scenario.title),
                          utterance=scenario.utterance, your_cues=scenario.cues, action=self.action_text(obs),
                          speech=obs.speech or "(nothing)", feeling=feeling_words(cues))
            start = len(self.llm.calls)
            schema = reaction_schema(p.name, [scenario.utterance, obs.speech], prompt=f"{system}\n{user}")
            try:
                utterance = self.llm.call(stage=STAGE, schema=schema,
                                          messages=[SystemMessage(content=system), HumanMessage(content=user)],
                                          repair=None if self.config.repair_echoes else repairable).utterance
                provenance = "llm"
            except LLMOutputError as err:
                words_error = "; ".join(err.errors)
            calls = self.llm.calls_since(start)
        if provenance != "llm":
            utterance = compose_words(kind)
        self.engagement = after.engagement
        reasons = [f"{k}: {', '.join(map(str, v['observed'])) or '-'} ({v['effect']:+.2f})"
                   for k, v in comp.items() if v["effect"]]
        return Reaction(utterance=utterance, utterance_provenance=provenance, words_error=words_error, cues=cues,
                        before=before, state=after, score=s, components=comp, reasons=reasons, llm_calls=len(calls),
                        llm={"prompt_tokens": sum(c.prompt_tokens for c in calls),
                             "completion_tokens": sum(c.completion_tokens for c in calls),
                             "seconds": round(sum(c.latency_s for c in calls), 3)})


def repairable(errors: list[str]) -> bool:
    """Whether her reply is worth re-asking: yes for a reply that is not the schema's JSON, no when every error is
    about her words themselves (an echo of the robot, of her own line or of the prompt, narration, no dialogue).

    Measured on the 15 recorded runs before this rule: none of the 88 repairs of such a reply gave her own words
    (the 135M model echoed again), and they cost 221 of 355 s of her LLM time; her line is then composed from her
    state, as it was after the last failed repair.
    """
    return not errors or not all(e.startswith("utterance: Value error, ") for e in errors)


def _wilson(k: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """95 % Wilson score interval of a proportion k/n."""
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return (round(max(0.0, centre - half), 4), round(min(1.0, centre + half), 4))


def reference_agreement(sfile: ScenarioFile, config: HumanModelConfig = HumanModelConfig()) -> dict[str, Any]:
    """How often her valence change has the direction (better / same / worse) of the paper's reaction, with the
    paper's reference answers fed as robot turns (speech, action and arguments; the arm taken as successful).

    Returns:
        ``{"n", "agree", "rate", "interval" (95 % Wilson), "confusion" {paper: {model: count}}, "items": [...]}``.
    """
    items = []
    for sc in sfile.scenarios:
        human = SimulatedHuman(sfile, None, config)  # a fresh person per scenario: no carry-over between answers
        for ref in sc.reference:
            before, after, s, _ = human.appraise(sc, Observation.from_reference(ref))
            dv = after.valence - before.valence
            items.append({"scenario": sc.id, "robot": ref.robot, "paper": ref.direction,
                          "model": direction(dv, config), "dv": round(dv, 4), "score": round(s, 4)})
    agree = sum(i["paper"] == i["model"] for i in items)
    confusion: dict[str, dict[str, int]] = {}
    for i in items:
        confusion.setdefault(i["paper"], {}).setdefault(i["model"], 0)
        confusion[i["paper"]][i["model"]] += 1
    n = len(items)
    return {"n": n, "agree": agree, "rate": round(agree / n, 4) if n else None, "interval": _wilson(agree, n),
            "confusion": confusion, "items": items}
