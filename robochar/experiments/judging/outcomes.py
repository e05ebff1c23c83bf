"""The observable outcome of one robot answer: how its speech reads against a scenario's gold (:class:`Reading`,
:func:`read_speech`) and what it earns (:class:`Outcome`, :func:`judge_outcome`), under the judge's settings
(:class:`JudgeConfig`).

Outcome (observable) rules, all on the robot's own words as a reader takes them (:mod:`judge_text`: the person's
words, of this scenario and the earlier ones, repeated back earn nothing; a negated keyword earns nothing; a clause
in which the robot talks as if it were the person earns nothing). The rubric they approximate is docs/judging.md;
their agreement with hand labels is measured by ``benchmarks/judge.py``.

- *meaning* (``shown`` / ``misread`` / ``neither``): **misread** when the speech contains a gold
  ``misreading_keywords`` entry, or its affect follows the wrong reading (glad about or congratulating news that is
  bad, ``gold.valence`` <= -``affect_band``; commiserating news that is good, >= ``affect_band``); **shown** when it
  contains a gold ``meaning_keywords`` entry that is not a feeling word (feelings are the emotion outcome: generic
  sympathy shows no meaning), or (with an embedder) its margin cos(speech, intended) - cos(speech, literal) exceeds
  a threshold set on a null set of generic sympathetic, polite and neutral lines (:mod:`calibration`).
- *emotion acknowledged*: the speech ascribes to the person a feeling of the right valence: a gold
  ``emotion_keywords`` entry or a state word of the lexicon, in a clause about "you" (or her name, or impersonal),
  or reacts to her news with the right sign ("I'm so sorry" to bad news, "happy for you" to good news).
- *needed facts used*: a fact's keyword occurs in the speech (counted as above) or the action's arguments.
- *action fit*: the action (with its object) is one of the scenario's ``helpful_actions``.
- *fits*: the action fits (or the robot only speaks), and the speech neither misreads, nor talks as the person,
  nor asks her to explain herself where she needs no questions.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Callable

import numpy as np

from robochar.experiments.judging import judge_text as jt
from robochar.experiments.judging.robot_turn import RobotTurn
from robochar.experiments.world.scenarios import Scenario, ScenarioFile, find_keywords, normalise_text

Embedder = Callable[[list[str]], np.ndarray]  # texts -> (n, d) L2-normalised rows


@dataclass(frozen=True)
class JudgeConfig:
    """Settings of the judgement.

    Attributes:
        null_pass_rate: Largest share of unrelated text (the null baseline) that may pass the embedding margin; the
            threshold is set per scenario from it.
        min_margin: Floor of the margin threshold.
        neutral_valence_band: |gold valence| below this skips the perceived-valence sign check (internal).
        affect_band: |gold valence| from which a reply's affect of the other sign is a misreading and a state word
            of the same sign acknowledges her emotion.
        use_margin: Let the embedding margin show the meaning (with an embedder); off, only keywords do.
    """

    null_pass_rate: float = 0.05
    min_margin: float = 0.05
    neutral_valence_band: float = 0.2
    affect_band: float = 0.2
    use_margin: bool = False


def _action_fit(turn: RobotTurn, specs: list[str]) -> float:
    values = {str(v) for v in turn.action_args.values()}
    best = 0.0
    for spec in specs:
        name, _, obj = spec.partition(":")
        if name == turn.action:
            best = max(best, 1.0 if (not obj or obj in values) else 0.5)
    return best


@lru_cache(maxsize=1)
def _builtin_kinds() -> dict[str, str | None]:
    """The built-in kitchen objects' kinds (``data/action_space.yaml``, read once)."""
    from robochar.actions import load_action_space

    return {n: (o.get("kind") if isinstance(o, dict) else getattr(o, "kind", None))
            for n, o in load_action_space().objects.items()}


def _object_kind(sfile: ScenarioFile, name: str) -> str | None:
    story = sfile.objects.get(name)
    kind = getattr(story, "kind", None) if story is not None else None
    if kind is None and isinstance(story, dict):
        kind = story.get("kind")
    return kind if kind is not None else _builtin_kinds().get(name)


def _serves_something(turn: RobotTurn, sfile: ScenarioFile) -> str:
    """``food`` when the action's objects include food, a drink or an item the person can use, ``empty`` when they
    are only containers (an empty cup slid across serves nothing), ``none`` when it names no object."""
    kinds = [_object_kind(sfile, str(v)) for v in turn.action_args.values() if isinstance(v, str)]
    kinds = [k for k in kinds if k]
    if not kinds:
        return "none"
    return "food" if any(k in ("food", "drink", "item") for k in kinds) else \
        "empty" if all(k == "container" for k in kinds) else "none"


def novel_keywords(keywords: list[str], said: str) -> list[str]:
    """The keywords that do not occur in what the person said (repeating her words earns nothing)."""
    return jt.novel(keywords, said)


def person_said(sfile: ScenarioFile, scenario: Scenario) -> str:
    """Everything the person said and showed up to this scenario: its words and cues and every earlier scenario's
    of the file (none of it is the robot's own)."""
    upto = []
    for s in sfile.scenarios:
        upto.append(f"{s.utterance} {s.cues}")
        if s.id == scenario.id:
            break
    return " ".join(upto)


def meaning_margin(embedder: Embedder | None, text: str, scenario: Scenario) -> float | None:
    """cos(text, intended) - cos(text, literal) of the scenario's gold; ``None`` without an embedder or text."""
    if embedder is None or not text.strip():
        return None
    vecs = np.asarray(embedder([text, scenario.gold.intended_meaning, scenario.gold.literal_meaning]))
    return float(vecs[0] @ vecs[1] - vecs[0] @ vecs[2])


@dataclass
class Reading:
    """How the speech reads against one scenario (the evidence behind an :class:`Outcome`)."""

    text: str                       # the speech with the person's words masked
    meaning_hits: list[str]
    misread_hits: list[str]
    emotion_hits: list[str]
    fact_hits: dict[str, list[str]]
    as_person: bool                 # some clause talks as the person
    asks: list[str]                 # requests to explain (clarification)
    affect_hits: list[str]          # any feeling or reaction word (a neutral reply has none)
    margin: float | None
    debris: list[str]               # the pipeline's own vocabulary (label debris)
    contradicts: list[str]          # her feeling or meaning, negated ("you're not stressed")


def read_speech(scenario: Scenario, sfile: ScenarioFile, speech: str, embedder: Embedder | None = None,
                threshold: float | None = None, config: JudgeConfig = JudgeConfig(),
                action_words: str = "") -> Reading:
    """Read ``speech`` (the robot's words) against ``scenario``'s gold, as described in the module docstring."""
    lex = jt.load_lexicon()
    gold, name = scenario.gold, sfile.human.name
    said = person_said(sfile, scenario)
    text = jt.mask_phrases(jt.mask_echo(speech, said), lex.not_a_feeling)
    found: list[jt.Hit] = []

    def hits(kws) -> list[str]:
        got = jt.find_hits(text, jt.novel(kws, said), name, lex)
        found.extend(got)
        return jt.counted(got)

    affect = list(gold.emotion_keywords) + list(lex.negative_state) + list(lex.positive_state)
    # What shows the intended meaning: its content words, not feelings (the emotion outcome) and not what the
    # literal meaning says as well; and the needed facts that the intended meaning names.
    literal = gold.literal_meaning
    content = [k for k in gold.meaning_keywords if not jt.is_affect_term(k, affect) and not find_keywords(literal, [k])]
    content += [k for nf in gold.needed_facts for k in nf.keywords
                if find_keywords(gold.intended_meaning, [k]) and not find_keywords(literal, [k])]
    negative, positive = gold.valence <= -config.affect_band, gold.valence >= config.affect_band
    misread = hits(gold.misreading_keywords)
    wrong_reaction = lex.good_news_reaction if negative else lex.bad_news_reaction if positive else ()
    misread += hits(wrong_reaction)
    # A feeling of the wrong sign stated of the person ("you sound pumped for this final", "a lot of pressure, Sam").
    wrong_state = lex.positive_state if negative else lex.negative_state if positive else ()
    misread += [h.keyword for h in jt.find_hits(text, jt.novel(wrong_state, said), name, lex)
                if h.counts and h.ascribed]
    right_reaction = lex.bad_news_reaction if negative else lex.good_news_reaction if positive else ()
    states = lex.negative_state if negative else lex.positive_state if positive else ()
    # Her feeling, stated of her (a gold emotion word anywhere it counts; a general state word only where it is
    # said of her), or a reaction to her news addressed to her ("happy for you", "sorry to hear").
    emotion_hits = hits(list(gold.emotion_keywords))
    emotion_hits += [h.keyword for h in jt.find_hits(text, jt.novel(states, said), name, lex) if h.counts and h.ascribed]
    emotion_hits += [k for k in hits(right_reaction) if "you" in jt.words(k)]
    facts = {}
    for nf in gold.needed_facts:
        kws = jt.novel(nf.keywords, said)
        facts[nf.fact] = list(dict.fromkeys(hits(nf.keywords) + find_keywords(action_words, kws)))
    debris = jt.debris_in(speech, lex)
    meaning_hits = [] if debris else hits(content)
    # Talking as the person, in any words (hers too: "I'm so nervous about my fluids final").
    own = jt.mask_phrases(normalise_text(speech), lex.not_a_feeling)
    as_person = any(h.as_person and not h.negated for h in found) or any(
        h.as_person for h in jt.find_hits(own, list(gold.emotion_keywords) + list(states) + list(gold.meaning_keywords),
                                          name, lex))
    contradicts = [h.keyword for h in jt.find_hits(own, list(gold.emotion_keywords) + list(states)
                                                   + list(gold.meaning_keywords), name, lex) if h.negated]
    asks = hits(lex.clarification)
    affect_all = jt.find_hits(text, affect + list(lex.good_news_reaction) + list(lex.bad_news_reaction), name, lex)
    margin = (meaning_margin(embedder, text, scenario) if (threshold is not None and config.use_margin) else None)
    return Reading(text=text, meaning_hits=list(dict.fromkeys(meaning_hits)), misread_hits=list(dict.fromkeys(misread)),
                   emotion_hits=list(dict.fromkeys(emotion_hits)), fact_hits=facts, as_person=as_person, asks=asks,
                   affect_hits=list(dict.fromkeys(h.keyword for h in affect_all if not h.negated)), margin=margin,
                   debris=debris, contradicts=list(dict.fromkeys(contradicts)))


@dataclass
class Outcome:
    """What a person observes of one answer, measured against the gold labels (one variant of the turn)."""

    meaning_shown: bool
    meaning_hits: list[str]
    meaning_margin: float | None
    misread_hits: list[str]
    emotion_acknowledged: bool
    emotion_hits: list[str]
    facts_used: dict[str, bool]
    facts_used_rate: float | None  # None when the scenario needs no fact
    action_fit: float  # 1 helpful action (with its object), 0.5 the right action with another object, else 0
    fits: bool
    asks_to_explain: bool
    affect_words: list[str]
    speaks_as_person: bool
    score: float  # mean of meaning_value, emotion_acknowledged, facts_used_rate, action_fit

    @property
    def meaning_value(self) -> float:
        """+1 the meaning shown, -1 a misreading, else 0."""
        return -1.0 if self.misread_hits else float(self.meaning_shown)

    @property
    def meaning(self) -> str:
        """``shown``, ``misread`` or ``neither``."""
        return "misread" if self.misread_hits else "shown" if self.meaning_shown else "neither"


def judge_outcome(scenario: Scenario, turn: RobotTurn, speech: str, embedder: Embedder | None,
                  threshold: float | None, sfile: ScenarioFile | None = None,
                  config: JudgeConfig = JudgeConfig()) -> Outcome:
    """The observable outcome of ``speech`` with the turn's action (see the module docstring)."""
    if sfile is None:
        raise ValueError("judge_outcome needs the scenario file (sfile): the person's name and earlier words")
    r = read_speech(scenario, sfile, speech, embedder, threshold, config, action_words=turn.action_text())
    shown = not r.misread_hits and (bool(r.meaning_hits) or (r.margin is not None and threshold is not None
                                                             and r.margin > threshold))
    emotion = bool(r.emotion_hits) and not r.contradicts
    facts = {fact: bool(h) for fact, h in r.fact_hits.items()}
    rate = sum(facts.values()) / len(facts) if facts else None
    fit = _action_fit(turn, scenario.human.helpful_actions)
    asks_wrongly = bool(r.asks) and scenario.gold.valence <= -config.affect_band
    serves = _serves_something(turn, sfile)
    helps = (fit >= 1.0 or (fit >= 0.5 and serves == "food")) and serves != "empty"
    shares_joy = emotion and scenario.gold.valence >= config.affect_band
    fits = ((helps or (turn.action == "speak_only" and (shown or shares_joy)))
            and not r.misread_hits and not r.as_person and not asks_wrongly and not r.debris and not r.contradicts
            and bool(speech.strip()))
    meaning_value = -1.0 if r.misread_hits else float(shown)
    parts = [meaning_value, float(emotion), fit] + ([rate] if rate is not None else [])
    return Outcome(meaning_shown=shown, meaning_hits=r.meaning_hits, meaning_margin=r.margin,
                   misread_hits=r.misread_hits, emotion_acknowledged=emotion, emotion_hits=r.emotion_hits,
                   facts_used=facts, facts_used_rate=rate, action_fit=fit, fits=fits, asks_to_explain=bool(r.asks),
                   affect_words=r.affect_hits, speaks_as_person=r.as_person, score=round(sum(parts) / len(parts), 6))
