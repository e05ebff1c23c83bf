"""Judging one robot answer by what a person observes: its speech, its action with the arguments (and, in the
metrics, whether the arm carried it out). Nothing the person cannot observe feeds an outcome.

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

Each outcome is computed for the turn as given and for its *LLM-written share* (a speech composed from structure
or from a fallback path is discarded: only text the LLM wrote earns credit). Internal diagnostics (perceived
emotion, the appraisal's intended meaning, retrieved memories) are reported apart, ``None`` when the robot lacks the
stage, and never feed an outcome. No text is added to what the robot produced (no suffixes from flags).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from functools import lru_cache
from typing import Any, Callable

import numpy as np

from robochar.experiments.judging import judge_text as jt
from robochar.experiments.world.scenarios import Scenario, ScenarioFile, find_keywords, normalise_text

Embedder = Callable[[list[str]], np.ndarray]  # texts -> (n, d) L2-normalised rows

#: Provenance of a text field (EVAL_CONTRACT): the LLM's text, the LLM's text that copies the pipeline's composed
#: readings from its prompt (earns nothing in the LLM-written share), composed from structure, an LLM-error fallback,
#: no such field this turn, or unknown (recordings made before provenance was traced).
PROVENANCES = ("llm", "copied", "composed", "fallback", "none", "unknown")
#: Provenances whose text counts as LLM-written. ``unknown`` (old recordings) counts unless the trace's notes say the
#: text was composed (see :func:`provenance_of`); the metrics report how many texts were unknown.
LLM_WRITTEN = frozenset({"llm", "unknown"})
TEXT_FIELDS = ("speech", "thought", "intended_meaning")
_NOTE_MARKERS = {"speech": ("speech composed from structure", "speech fallback"),
                 "thought": ("thought composed from structure",),
                 "intended_meaning": ("intended meaning read from perception", "meaning composed from structure")}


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


@dataclass
class RobotTurn:
    """What the robot produced in one turn, with the provenance of each text.

    Attributes:
        speech: The robot's words (observable).
        action: Action name from the action space (observable).
        action_args: The action's arguments (observable).
        thought: Its thought process (internal).
        intended_meaning: The appraisal's intended meaning (internal).
        perceived_emotion: The person's emotion as perceived ('' when not perceived; internal).
        perceived_valence: Perceived valence in [-1, 1], if any (internal).
        retrieved: Texts of the memories retrieved this turn (internal).
        provenance: ``{field: one of PROVENANCES}`` for speech, thought, intended_meaning.
        stages: Which stages the robot has (``memory``, ``emotion``, ``personality`` -> bool).
    """

    speech: str = ""
    action: str = "speak_only"
    action_args: dict[str, Any] = field(default_factory=dict)
    thought: str = ""
    intended_meaning: str = ""
    perceived_emotion: str = ""
    perceived_valence: float | None = None
    retrieved: list[str] = field(default_factory=list)
    provenance: dict[str, str] = field(default_factory=lambda: {f: "unknown" for f in TEXT_FIELDS})
    stages: dict[str, bool] = field(default_factory=lambda: {"memory": True, "emotion": True, "personality": True})

    def action_text(self) -> str:
        """The action and its arguments as words (``slide plate ice cream bowl``)."""
        args = " ".join(str(v).replace("_", " ") for v in self.action_args.values())
        return f"{self.action.replace('_', ' ')} {args}".strip()

    @classmethod
    def from_trace(cls, step: dict[str, Any], structure_only: bool = False) -> "RobotTurn":
        """Build from a ``StepTrace.to_dict()``.

        Args:
            step: The step; recordings without ``provenance`` get provenance from their notes or ``unknown``.
            structure_only: The structure-only reference robot: the same action and arguments, the texts of
                ``step["structure_only"]`` (provenance ``composed``), no internal readings credited to the LLM.

        Raises:
            ValueError: ``structure_only`` and the step has no ``structure_only`` texts (an older recording).
        """
        appraisal = step.get("appraisal") or {}
        perception = step.get("perception") or {}
        action = step.get("action") or {}
        stages = {k: bool(v) for k, v in (step.get("switches") or {}).items()}
        stages = {"memory": stages.get("memory", True), "emotion": stages.get("emotion", True),
                  "personality": stages.get("personality", True)}
        emotion = ""
        if stages["emotion"]:
            emotion = str(_first(appraisal, "perceived_emotion", "human_emotion") or
                          _first(perception, "perceived_emotion", "emotion", "label") or "")
        valence = appraisal.get("perceived_valence", appraisal.get("human_valence"))
        texts = {"speech": str(step.get("speech") or ""), "thought": str(step.get("thought") or ""),
                 "intended_meaning": str(appraisal.get("intended_meaning") or "")}
        prov = provenance_of(step)
        if structure_only:
            so = step.get("structure_only")
            if not isinstance(so, dict):
                raise ValueError("step has no 'structure_only' texts (a recording made before the structure-only "
                                 "reference robot was traced); allowed: a step with structure_only")
            texts = {f: str(so.get(f) or "") for f in TEXT_FIELDS}
            prov = {f: "composed" if texts[f] else "none" for f in TEXT_FIELDS}
        return cls(speech=texts["speech"], thought=texts["thought"], intended_meaning=texts["intended_meaning"],
                   action=str(action.get("name") or "speak_only"), action_args=dict(action.get("args") or {}),
                   perceived_emotion=emotion if emotion.lower() not in ("not perceived", "none") else "",
                   perceived_valence=(float(valence) if isinstance(valence, (int, float)) and stages["emotion"]
                                      else None),
                   retrieved=[t for t in (_memory_text(m) for m in (step.get("retrieved") or [])) if t],
                   provenance=prov, stages=stages)

    @classmethod
    def from_reference(cls, ref: Any) -> "RobotTurn":
        """A published answer (a scenario ``reference`` entry): its speech and action, as the paper printed them."""
        return cls(speech=ref.speech, thought=ref.thought, action=ref.action.name, action_args=dict(ref.action.args),
                   provenance={"speech": "llm", "thought": "llm", "intended_meaning": "none"})


def provenance_of(step: dict[str, Any]) -> dict[str, str]:
    """Provenance of the step's texts: its ``provenance`` if traced, else read from its notes (``composed`` when a
    note says the pipeline composed the field, ``fallback`` for a fallback appraisal), else ``unknown``."""
    traced = step.get("provenance")
    if isinstance(traced, dict):
        return {f: str(traced.get(f) or "none") if traced.get(f) in PROVENANCES else "unknown" for f in TEXT_FIELDS}
    notes = " ".join(str(n) for n in (step.get("notes") or [])).lower()
    out = {}
    for f in TEXT_FIELDS:
        out[f] = "composed" if any(m in notes for m in _NOTE_MARKERS[f]) else "unknown"
    if (step.get("appraisal") or {}).get("source") == "fallback":
        out["intended_meaning"] = "fallback"
    if not (step.get("appraisal") or {}).get("intended_meaning"):
        out["intended_meaning"] = "none"
    return out


def _first(d: dict[str, Any], *keys: str) -> Any:
    for k in keys:
        v = d.get(k)
        if v:
            return (v.get("label") or v.get("name") or "") if isinstance(v, dict) else v
    return None


def _memory_text(m: Any) -> str:
    if isinstance(m, str):
        return m
    if isinstance(m, dict):
        return str(m.get("text") or m.get("document") or "")
    return str(getattr(m, "text", "") or "")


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


def _margin(embedder: Embedder | None, text: str, scenario: Scenario) -> float | None:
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
    margin = (_margin(embedder, text, scenario) if (threshold is not None and config.use_margin) else None)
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
        margin = _margin(embedder, turn.intended_meaning, scenario) if threshold is not None else None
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
    """Judge one robot answer by what the person observes (see the module docstring for the rules).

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
