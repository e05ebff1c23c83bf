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
from typing import Any

from langchain_core.messages import HumanMessage, SystemMessage

from robochar.actions import ActionSpace, load_action_space
from robochar.experiments.world.human_state import (PENALTIES, POSITIVE, HumanModelConfig, HumanState, Observation,
                                                    Reaction, action_fit, cue_kind, cues_for, direction,
                                                    feeling_words, fixed_cue, next_state, speech_tone)
from robochar.experiments.world.human_words import (MAX_REACTION_CHARS, UTTERANCE_DESCRIPTION, ReactionWords,
                                              check_not_echo, compose_words, reaction_kind, reaction_schema,
                                              tidy_words)
from robochar.experiments.world import reading
from robochar.experiments.world.scenarios import Scenario, ScenarioFile, find_keywords
from robochar.llm import LLMOutputError
from robochar.prompts import render

# The affect model (its weights, state, observation, reaction and steps) lives in .human_state; its names stay
# importable from here.
__all__ = ["HumanModelConfig", "HumanState", "Observation", "PENALTIES", "POSITIVE", "Reaction", "ReactionWords",
           "SimulatedHuman", "action_fit", "check_not_echo", "cues_for", "direction", "feeling_words", "next_state",
           "reaction_schema", "reference_agreement", "speech_tone", "tidy_words", "UTTERANCE_DESCRIPTION"]

STAGE = "human_reaction"


def _words(value: Any) -> str:
    return str(value).replace("_", " ")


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

    def cue_text(self, kind: str, disengaged: bool) -> str:
        """Her visible cue for a case of :func:`cue_kind`: its fixed cue (what :func:`cues_for` gives); a subclass
        may phrase it otherwise (the month's person with a cues file). The LLM that writes her words is told the
        fixed cue's feeling (:func:`feeling_words`), whatever the phrasing shown."""
        return fixed_cue(kind, disengaged)

    def react(self, scenario: Scenario, obs: Observation, skip_words: str | None = None) -> Reaction:
        """React to what she observed: state and cues computed, words written by the LLM (or composed).

        If the LLM's words still fail validation after the bounded repairs (none for words that echo: see
        :func:`repairable`), or there is no LLM, her line is composed from her state change
        (``utterance_provenance: "composed"``, ``words_error`` says why); the raw replies are in the call log. Her
        state does not depend on her words. ``skip_words``: why the LLM is not asked for her words this turn (her
        line is then composed and ``words_skipped`` says why); None: asked when there is an LLM.
        """
        before, after, s, comp = self.appraise(scenario, obs)
        values = {k: v["value"] for k, v in comp.items()}
        cue, disengaged = cue_kind(before, after, values, self.config)
        fixed, cues = fixed_cue(cue, disengaged), self.cue_text(cue, disengaged)  # fixed: cues_for(...)
        kind = reaction_kind(after.valence - before.valence, bool(values["misread"] or values["tone_clash"]),
                             bool(values["annoyance"]), before.valence < 0, self.config.same_band)
        utterance, provenance, words_error, calls = "", "composed", None, []
        if self.llm is not None and skip_words is None:
            p = self.profile
            system = render("human_system", name=p.name, persona=p.persona, max_chars=MAX_REACTION_CHARS)
            user = render("human_reaction", situation=re.sub(r"^Scenario [^:]*:\s*", "", scenario.title),
                          utterance=scenario.utterance, your_cues=scenario.cues, action=self.action_text(obs),
                          speech=obs.speech or "(nothing)", feeling=feeling_words(fixed))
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
                        words_skipped=skip_words if self.llm is not None else None,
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
