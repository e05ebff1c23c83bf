"""The character pipeline, one turn at a time: ``Character.step(percept) -> StepTrace``.

perceive (no LLM) -> retrieve memories -> appraise (LLM call 1) -> emotion and mood (no LLM) -> rank the actions the
scene allows -> choose action, speech and thought (LLM call 2) -> validate -> motion parameters -> store the episode.
Ablations (combinable), each differing from the full robot only by the stage it turns off: ``memory=False`` never
touches the store; ``emotion=False`` never builds perception (no cues in what the robot perceives, no perceived
emotion or valence, no emotion, no mood) but uses the same prompts, the same action ranking (minus its affect terms)
and the same composed fallback texts; ``personality=False`` uses the neutral profile.

Every text field of the trace carries its provenance (``StepTrace.provenance``: ``llm``, ``copied``, ``composed``,
``fallback`` or ``none``), and so does the action (``provenance["action"]``: ``llm``, ``first_offer``, ``repaired`` or
``fallback``); every turn also records what the pipeline composes from structure alone (``StepTrace.structure_only``:
the "structure only" reference robot, same action, every LLM text discarded). A text is ``copied`` when it passed the
guard but copies the pipeline's readings from its prompt (:mod:`robochar.prompts.readings`). The emotionless robot's prompts
hold only what it perceives and its own LLM appraisal: a meaning the pipeline composed for it is kept in the trace
but never shown to it (nor stored in its memory).

Example:
    >>> ch = Character(load_personality("Caleb"), llm, memory=store, seed=0)        # doctest: +SKIP
    >>> trace = ch.step(percept); trace.action.name, trace.speech                   # doctest: +SKIP
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field, replace

import numpy as np

from robochar.prompts.action import ActionPromptParts, action_messages, check_action_prompt, salvage_action_reply
from robochar.actions import (
    FALLBACK_ACTION,
    ActionChoice,
    ActionSpace,
    ActionValidationError,
    MotionConfig,
    RankConfig,
    intent_desires,
    load_action_space,
    motion_params,
    rank_actions,
)
from robochar.appraisal import (
    AppraisalConfig,
    appraisal_messages,
    build_appraisal,
    fallback_appraisal,
    make_appraisal_schema,
)
from robochar.emotion import PAD, EmotionConfig, appraise_emotion, decay_mood, mood_baseline, push_mood
from robochar.actions.grounding import Grounder, Grounding, GroundingConfig, ground
from robochar.actions.offers import advice_text, annotate_offer, combine, follow
from robochar.llm import LLMOutputError
from robochar.percept import Percept, screen_percept
from robochar.perception import Perception, PerceptionConfig, get_perception, injection_suspected
from robochar.expression import (TextGuardConfig, compose_meaning, compose_thought, copy_note, cut_at_word,
                                 settle_texts, unusable_reason)
from robochar.expression.select import SelectConfig
from robochar.expression.style import StyleConfig
from robochar.expression.voice import Voice, reading_for
from robochar.perception.situation import act_of
from robochar.prompts import parts as prompt_parts
from robochar.prompts import render
from robochar.prompts.readings import BLANK, blank_parts, blank_turn_prompt, readings_text
from robochar.trace import CALL_FIELDS, RetrievedMemory, StepTrace
from robochar.prompts.turn import TurnPrompt, offered_actions, oldest_first


#: Relations of the facts memory is asked for about a person the words name (who they are to the speaker).
FACT_RELATIONS = ("teacher", "friend", "family", "classmate", "colleague", "person", "fact", "event", "concern",
                  "likes", "dislikes", "comforted_by", "routine")
#: Values of ``CharacterConfig.lead``.
LEADS = ("llm", "structure", "auto")
#: Backends a capable model is served from: ``auto`` lets the LLM lead there.
LLM_LED_BACKENDS = ("openai", "ollama")


def check_lead(lead: str) -> str:
    """``lead`` if it is one of :data:`LEADS`.

    Raises:
        ValueError: naming the field and the allowed values.
    """
    if lead not in LEADS:
        raise ValueError(f"CharacterConfig: field 'lead' must be one of {', '.join(LEADS)}; got {lead!r}")
    return lead


def resolve_lead(lead: str, backend: str, environ=None) -> str:
    """The lead that runs: ``lead`` unless ``auto``; then ``ROBOCHAR_LEAD`` (``llm`` or ``structure``) if set, else
    ``llm`` for :data:`LLM_LED_BACKENDS` and ``structure`` otherwise.

    Raises:
        ValueError: ``lead`` or ``ROBOCHAR_LEAD`` is not an allowed value (names it and the values).
    """
    import os

    check_lead(lead)
    if lead != "auto":
        return lead
    env = (os.environ if environ is None else environ).get("ROBOCHAR_LEAD", "").strip()
    if env:
        if env not in ("llm", "structure", "auto"):
            raise ValueError(f"ROBOCHAR_LEAD must be one of llm, structure, auto; got {env!r}")
        if env != "auto":
            return env
    return "llm" if backend in LLM_LED_BACKENDS else "structure"


def part_of_day(hour: float) -> str:
    """A name for the simulated hour of the day: night, morning, afternoon or evening."""
    for end, name in ((5.0, "night"), (12.0, "morning"), (17.0, "afternoon"), (22.0, "evening")):
        if hour < end:
            return name
    return "night"


@dataclass(frozen=True)
class CharacterConfig:
    """Switches and settings of the pipeline.

    Attributes:
        memory: Retrieve and store memories (False: the store is never touched).
        emotion: Perceive cues and feel (False: no perception features, no cues in prompts, no emotion, no mood).
        personality: Use the given profile (False: the neutral profile).
        retrieve_k: Memories retrieved per turn.
        max_memory_chars: Characters of memory text per memory in prompts.
        max_thought_chars, max_speech_chars: Bounds of the action reply's strings.
        max_llm_calls: The per-turn budget in the normal path (repairs are counted and noted if they exceed it).
        action_prompt: Layout of the turn's two calls (:data:`robochar.prompts.action.ACTION_PROMPTS`): ``"shared"``
            (one system prompt and one context for both calls, each call's own request last: a prefix-caching
            backend evaluates the system prompt once and the context once per turn; :mod:`robochar.prompts.turn`),
            ``"separate"`` (each call its own system prompt, the event and memories repeated; the layout before
            ``"shared"``) or ``"continuation"`` (the separate appraisal, then its conversation continued).
        grounding: Ground the offered actions in the person's request and this turn's memories
            (:mod:`robochar.actions.grounding`): a request ("Could you make me a cocoa?") or a memory's proposal
            (hand_over(object=student_id)) is offered first with its arguments, a disliked object is vetoed, and the
            trace records it (``StepTrace.grounding``). False: the ranker's intents alone, as before grounding.
        grounding_config: Markers, thresholds and weights of grounding.
        known_preferences: Grounding also reads what memory knows of the speaker's likes and dislikes whether or not
            the turn retrieved it (``MemoryStore.known_about``): a dislike vetoes on every turn, a liked drink is
            the one a vague request gets. False: only the retrieved memories (before this switch).
        lead: Who leads the turn (:data:`LEADS`): ``llm`` (every action the scene allows is offered, grounding's
            proposals and vetoes are advice in the prompt, the LLM's action and speech stand unless they break a
            hard rule or the guard finds a hard fault), ``structure`` (grounding's offers, the speech generator
            writes the speech and the LLM is not asked for any) or ``auto`` (the environment variable
            ``ROBOCHAR_LEAD`` if set, else ``llm`` for server backends, ``openai`` and ``ollama``, and
            ``structure`` for the embedded, scripted and replay backends). The trace records which ran.
        style: Weights of the speech style as a function of the trait levels (:mod:`robochar.expression.style`).
        speech: Overgeneration and selection bounds of the speech generator (:mod:`robochar.expression.select`).
        text_guard: The guard of LLM-written text (:class:`robochar.expression.TextGuardConfig`; its ``lead`` is set
            from the lead that ran: on ``llm`` only hard faults reject the model's speech and thought).
    """

    memory: bool = True
    emotion: bool = True
    personality: bool = True
    retrieve_k: int = 5
    max_memory_chars: int = 220
    max_thought_chars: int = 240
    max_speech_chars: int = 240
    max_llm_calls: int = 2
    action_prompt: str = "shared"
    perception: PerceptionConfig = field(default_factory=PerceptionConfig)
    appraisal: AppraisalConfig = field(default_factory=AppraisalConfig)
    affect: EmotionConfig = field(default_factory=EmotionConfig)
    motion: MotionConfig = field(default_factory=MotionConfig)
    ranking: RankConfig = field(default_factory=RankConfig)
    grounding: bool = True
    grounding_config: GroundingConfig = field(default_factory=GroundingConfig)
    known_preferences: bool = True
    lead: str = "auto"
    style: StyleConfig = field(default_factory=StyleConfig)
    speech: SelectConfig = field(default_factory=SelectConfig)
    text_guard: TextGuardConfig = field(default_factory=TextGuardConfig)

    def __post_init__(self) -> None:
        check_action_prompt(self.action_prompt)
        check_lead(self.lead)

    def switches(self) -> dict:
        return {"memory": self.memory, "emotion": self.emotion, "personality": self.personality}


class Character:
    """A robot character.

    Args:
        profile: A :class:`robochar.personality.CharacterProfile`.
        llm: A :class:`robochar.llm.StructuredLLM`.
        memory: A :class:`robochar.memory.MemoryStore`, or None (then memory is off whatever the config says).
        config: Switches and settings.
        action_space: The action space (default ``data/action_space.yaml``).
        seed: Seed of the character's RNG (action-ranking jitter).
        perception: A shared :class:`Perception` (default: built on first use when emotion is on).
    """

    def __init__(self, profile, llm, memory=None, config: CharacterConfig | None = None,
                 action_space: ActionSpace | None = None, seed: int = 0, perception: Perception | None = None) -> None:
        from robochar.personality import neutral_profile

        self.config = config or CharacterConfig()
        self.given_profile = profile
        self.profile = profile if self.config.personality else neutral_profile(profile.name)
        self.llm = llm
        self.memory = memory if self.config.memory else None
        self.action_space = action_space or load_action_space()
        self.seed = int(seed)
        self.rng = np.random.default_rng(self.seed)
        self.traits: dict[str, float] = self.profile.traits.as_unit()
        self.baseline = mood_baseline(self.traits)
        self.mood: PAD | None = self.baseline if self.config.emotion else None
        self._perception = perception
        self._last_hours: float | None = None
        self._speakers: set[str] = set()
        self._last_meaning: dict[str, str] = {}  # speaker -> what the last turn with them was about
        self.steps = 0
        self._grounder = Grounder(self.action_space, self.config.grounding_config) if self.config.grounding else None
        self.lead = resolve_lead(self.config.lead, getattr(llm, "backend", ""))
        self.voice = Voice(self.traits, self.config.style,
                           replace(self.config.speech, max_chars=self.config.speech.max_chars or
                                   self.config.max_speech_chars))

    @property
    def perception(self) -> Perception:
        if self._perception is None:
            self._perception = get_perception(self.config.perception)
        return self._perception

    # ------------------------------------------------------------------------------------------------ helpers
    def _retrieval_query(self, percept: Percept, features) -> str:
        """The memory query: the percept plus the situation the robot is in.

        A bare utterance ("OK, I guess it's time to go...") says little; the part of the day, the person's perceived
        emotion and what the last turn with them was about (the exam) are what bring up the memory that matters
        (last semester's forgotten student ID).
        """
        if features is None:
            parts = [f'{percept.speaker}: "{percept.utterance}"']
        else:
            parts = [percept.describe(), f"{percept.speaker} seems {features.emotion}."]
        parts.append(f"{part_of_day(percept.time.hour).capitalize()} in the {percept.location}.")
        if percept.speaker in self._last_meaning:
            parts.append(f"Last time: {self._last_meaning[percept.speaker]}")
        return " ".join(parts)

    def _rank(self, scene: list[str], appraisal, emotion, percept: Percept | None = None,
              hits=(), features=None) -> tuple[list[list], Grounding | None]:
        """The offered actions, best first, and what grounding read (None with grounding off).

        With grounding the ranker scores every available action (the same jitter draws), then the request's or a
        retrieved memory's proposal goes first (:func:`robochar.actions.grounding.combine`).
        """
        cfg = self.config
        desires = intent_desires(appraisal, emotion, self.traits, cfg.ranking)
        act = None
        if percept is not None:
            act = features.act if features is not None else act_of(percept.utterance)
            if act in ("greeting", "farewell"):  # a hello or a goodbye calls for a greeting gesture first
                desires["greet"] = max(desires.get("greet", 0.0), cfg.ranking.greeting_desire)
        if self._grounder is None or percept is None:
            return rank_actions(self.action_space, scene, desires, self.rng, cfg.ranking), None
        every = rank_actions(self.action_space, scene, desires, self.rng,
                             replace(cfg.ranking, candidates=len(self.action_space.actions)))
        # states shown by a term of the words or cues (not only by the prototype back-off, "~...") shape the offer
        evidence = (features.situation or {}).get("evidence") or {} if features is not None else {}
        states = [st for st in (features.states if features is not None else [])
                  if any(not e.startswith("~") for e in evidence.get(st, []))]
        needs = list((features.situation or {}).get("needs") or []) if features is not None else []
        known = (self.memory.known_about(percept.speaker)
                 if self.memory is not None and cfg.known_preferences and percept.speaker else [])
        g = ground(self._grounder, percept.utterance, hits, scene, percept.time.hour, {n: s for n, s in every},
                   states=states, needs=needs, act=act, speaker=percept.speaker, known=known, desires=desires)
        if self.lead != "llm":
            # gestures of one moment only (GroundingConfig.situational: the playful door block as someone leaves,
            # moving things about when asked): not offered in another
            only = {a: set(acts) for a, acts in cfg.grounding_config.situational}
            asked = g.request.get("action") if g.request else None
            every = [s for s in every if s[0] not in only or act in only[s[0]] or s[0] == asked]
        if act == "farewell" and g.request is None and self.lead != "llm":
            # the person is leaving: nothing is served; what memory says they need to take is handed over, or the
            # robot only speaks or sees them off (GroundingConfig.leaving_intents). An LLM that leads is offered
            # everything, with grounding's reading as advice.
            keep = set(cfg.grounding_config.leaving_intents)
            if g.first is not None and not g.first.get("agreed"):
                g.notes.append(f"leaving: {g.first['action']} not offered (nothing is served to someone leaving)")
                g.first = None
            every = [s for s in every if s[0] == FALLBACK_ACTION or (g.first or {}).get("action") == s[0]
                     or set(self.action_space.actions[s[0]].intents) & keep]
        if self.lead == "llm":  # every action the scene allows; grounding's first offer on top, as advice
            gcfg = replace(cfg.grounding_config, request_offer="first", agreed_offer="first")
            return combine(every, g, len(every), FALLBACK_ACTION, gcfg), g
        return combine(every, g, cfg.ranking.candidates, FALLBACK_ACTION, cfg.grounding_config), g

    def _call_stats(self, start_index: int) -> list[dict]:
        return [{k: getattr(c, k) if k != "ok" else c.ok for k in CALL_FIELDS}
                for c in self.llm.calls_since(start_index)]

    # ------------------------------------------------------------------------------------------------ the turn
    def step(self, percept: Percept) -> StepTrace:
        """Run one turn (at most ``config.max_llm_calls`` LLM calls in the normal path).

        Raises:
            TypeError, ValueError: A malformed percept (names the field).
        """
        t0 = time.perf_counter()
        cfg = self.config
        percept, flags, notes = screen_percept(percept, self.action_space, cfg.perception.max_utterance_chars,
                                               self._speakers, self._last_hours)
        call_index = len(self.llm.calls)
        now = percept.time

        features = None
        if cfg.emotion:
            features = self.perception.perceive(percept)
            flags += [f for f in features.flags if f not in flags and f != "no_cues"]
        elif injection_suspected(percept.utterance):  # the emotionless robot still screens its input
            flags.append("injection_suspected")

        mood_before = None
        if cfg.emotion:
            hours = 0.0 if self._last_hours is None else max(0.0, now.hours - self._last_hours)
            mood_before = decay_mood(self.mood, self.baseline, hours, cfg.affect.mood_half_life_hours)

        retrieved, raw_hits = [], []
        if self.memory is not None:
            query = self._retrieval_query(percept, features if cfg.emotion else None)
            raw_hits = self.memory.retrieve(query, now=now, k=cfg.retrieve_k)
            retrieved = [RetrievedMemory.from_retrieved(r) for r in raw_hits]
        memory_ids = [r.id for r in retrieved]
        memories_text = prompt_parts.memories_text(retrieved, cfg.max_memory_chars)

        # ---- appraisal (LLM call 1)
        percept_text = self._percept_line(percept)
        profile_text = prompt_parts.profile_text(self.profile)
        note = self._note("appraisal", flags, percept.speaker)
        candidates = [n for n, _ in features.top(cfg.perception.top_k)] if features else None
        mood_text = prompt_parts.mood_text(mood_before)
        perception_text = features.summary() if features else ""
        schema = make_appraisal_schema(candidates, memory_ids, emotion=cfg.emotion, config=cfg.appraisal)
        turn_prompt = None
        if cfg.action_prompt == "shared":
            turn_prompt = TurnPrompt(
                name=self.profile.name, profile_text=profile_text,
                memories=prompt_parts.memories_text(oldest_first(raw_hits), cfg.max_memory_chars),
                percept=percept_text, note=note, perception=perception_text, mood=mood_text, emotion=cfg.emotion,
                speech=self.lead == "llm")
            messages = turn_prompt.appraisal_messages(candidates)
            blanked = blank_turn_prompt(turn_prompt).appraisal_messages(candidates)
        else:
            shared = dict(perception_text=perception_text, mood_text=mood_text, candidates=candidates,
                          emotion=cfg.emotion, note=note)
            messages = appraisal_messages(profile_text=profile_text, percept_text=percept_text,
                                          memories_text=memories_text, **shared)
            blanked = appraisal_messages(profile_text=BLANK, percept_text=BLANK, memories_text=BLANK, **shared)
        try:
            reply = self.llm.call(stage="appraisal", schema=schema, messages=messages)
            appraisal = build_appraisal(reply, features, memory_ids, cfg.appraisal)
            raw = self.llm.calls[-1].raw
        except LLMOutputError as err:
            appraisal = fallback_appraisal(percept.utterance, features, "; ".join(err.errors))
            raw = None
            notes += appraisal.notes
        exchange, blanked_exchange = (messages, raw), (blanked, raw)
        # The structure-only meaning: perception's emotion and sarcasm flag (or the words at face value), no LLM text.
        so_meaning = compose_meaning(percept.speaker, percept.utterance, appraisal.human_emotion, appraisal.sarcasm)
        if appraisal.source == "fallback":
            appraisal.intended_meaning, meaning_prov = so_meaning, "fallback"
        else:
            meaning_prov = "llm"
            bad = unusable_reason(appraisal.intended_meaning, _prompt_text(messages), MEANING_GUARD)
            if bad:
                appraisal.intended_meaning, meaning_prov = so_meaning, "composed"
                notes.append(f"intended meaning composed from structure: the LLM's {bad}")
            elif copy_note("intended_meaning", appraisal.intended_meaning, readings_text(blanked), notes,
                           "\n".join((profile_text, memories_text, percept_text))):
                meaning_prov = "copied"
        summaries = self._appraisal_summaries(appraisal, meaning_prov)

        # ---- emotion and mood (no LLM)
        emotion = mood_after = None
        if cfg.emotion:
            prev = self._previous_valence(raw_hits, percept.speaker)
            emotion = appraise_emotion(appraisal, self.traits, prev, cfg.affect)
            mood_after = push_mood(mood_before, emotion, cfg.affect.mood_push)

        # ---- action, speech, thought (LLM call 2)
        ranked, grounding = self._rank(percept.scene_objects, appraisal, emotion, percept, raw_hits, features)
        self._last_features, self._last_hits = features, raw_hits
        choice, thought, speech, provenance, structure_only = self._act(
            percept, appraisal, emotion, mood_after, memories_text, ranked, profile_text, flags, notes, so_meaning,
            exchange, turn_prompt, summaries, blanked_exchange, grounding)
        spoken = self._last_spoken
        provenance["intended_meaning"] = meaning_prov
        structure_only["intended_meaning"] = so_meaning
        motion = motion_params(self.traits, mood_after, emotion, cfg.motion)

        episode_id = None
        if self.memory is not None:
            episode_id = self._store(percept, appraisal, summaries[0], emotion, choice, speech)

        calls = self._call_stats(call_index)
        if sum(1 for c in calls if c["attempt"] == 0) > cfg.max_llm_calls:
            notes.append(f"LLM budget exceeded: {len(calls)} calls")
        if emotion is not None:
            self.mood = mood_after
        self._last_hours = max(now.hours, self._last_hours or 0.0)
        self._speakers.add(percept.speaker)
        self._last_meaning[percept.speaker] = appraisal.intended_meaning or appraisal.literal_meaning
        total = time.perf_counter() - t0
        llm_s = sum(c["latency_s"] for c in calls)
        trace = StepTrace(
            step=self.steps, robot=self.profile.name, switches={**cfg.switches(), "memory": self.memory is not None},
            seed=self.seed, percept=percept,
            flags=flags, perception=features, retrieved=retrieved, appraisal=appraisal, emotion=emotion,
            mood_before=mood_before, mood_after=mood_after, action_candidates=ranked, action=choice, motion=motion,
            thought=thought, speech=speech, provenance=provenance, structure_only=structure_only,
            episode_id=episode_id, llm_calls=calls,
            timing={"total_s": round(total, 6), "llm_s": round(llm_s, 6), "pipeline_s": round(total - llm_s, 6)},
            notes=notes, grounding=None if grounding is None else grounding.to_dict(), lead=self.lead,
            speech_plan=spoken,
        )
        self.steps += 1
        return trace

    def _note(self, stage: str, flags: list[str], speaker: str) -> str:
        parts = []
        if "injection_suspected" in flags:
            parts.append(render(f"{stage}_note_injection", speaker=speaker).strip())
        if "empty_utterance" in flags:
            parts.append(render(f"{stage}_note_empty", speaker=speaker).strip())
        return "\n".join(parts)

    @staticmethod
    def _previous_valence(hits, speaker: str) -> float | None:
        """The person's valence at the latest retrieved episode with them, as the robot perceived it (their reaction's
        if one was recorded)."""
        episodes = [h for h in hits if h.kind == "episodic" and h.metadata.get("speaker") == speaker]
        if not episodes:
            return None
        last = max(episodes, key=lambda h: float(h.metadata.get("time_hours", 0.0)))
        meta = last.metadata
        value = meta.get("reaction_valence") if meta.get("has_reaction") else meta.get("human_valence")
        return None if value is None else float(value)

    def _percept_text(self, percept: Percept) -> str:
        """The percept as the robot perceives it: with its cues, or (emotion off) the words only."""
        return percept.describe() if self.config.emotion else f'{percept.speaker}: "{percept.utterance}"'

    def _percept_line(self, percept: Percept) -> str:
        """The percept as perceived, with place and time (the event in the appraisal prompt and the shared one)."""
        return f"{self._percept_text(percept)} ({percept.location}, {percept.time})"

    def _appraisal_summaries(self, appraisal, meaning_prov: str) -> tuple[str, str]:
        """The appraisal summary (shown, reading): as the action call shows it and the episode stores it, and as a
        reading of the pipeline's for the copy check.

        The robot with emotion is shown the whole summary. The emotionless robot sees only what it perceives and its
        own LLM appraisal: a meaning the pipeline composed (``composed``, ``fallback``) is left out, and a fallen-back
        appraisal (nothing of the LLM's) is not shown at all. As a reading for the copy check the LLM's own meaning
        (``llm``) is left out: repeating its own words is not copying the pipeline.
        """
        own = meaning_prov in ("llm", "copied")
        if self.config.emotion or own:
            shown = appraisal.summary()
        else:
            shown = "" if appraisal.source == "fallback" else appraisal.summary(meaning=False)
        reading = appraisal.summary(meaning=False) if shown and meaning_prov == "llm" else shown
        return shown, reading

    def _act(self, percept, appraisal, emotion, mood, memories_text, ranked, profile_text, flags, notes, so_meaning,
             exchange=((), None), turn_prompt: TurnPrompt | None = None, summaries: tuple[str, str] | None = None,
             blanked_exchange=((), None), grounding: Grounding | None = None):
        """LLM call 2 and its validation: (choice, thought, speech, provenance, structure-only texts).

        ``exchange`` is the appraisal call's (messages, raw reply), which the continuation layout continues, and
        ``blanked_exchange`` the same with the appraisal prompt's blanked parts (:mod:`robochar.prompts.readings`);
        ``turn_prompt`` the shared layout's system prompt and context; ``summaries`` the appraisal as shown and as a
        reading (:meth:`_appraisal_summaries`; default: the whole summary); ``grounding`` what grounding read (its
        first offer is shown with its arguments and why, and its arguments are used when the LLM names that action
        with others)."""
        cfg, space = self.config, self.action_space
        names = [n for n, _ in ranked]
        scene = percept.scene_objects
        shown, reading = summaries or (appraisal.summary(), appraisal.summary())
        affect = render("action_affect", emotion=emotion.describe() if emotion else "",
                        mood=prompt_parts.mood_text(mood)) if cfg.emotion else ""
        parts = ActionPromptParts(
            name=self.profile.name, profile_text=profile_text, percept_text=self._percept_text(percept),
            note=self._note("action", flags, percept.speaker), appraisal=shown, affect=affect,
            feel=render("action_feel").rstrip("\n") if cfg.emotion else "", memories=memories_text,
            actions=space.describe(names, scene), speaker=percept.speaker, speech=self.lead == "llm")
        offered = offered_actions(space, names, scene)
        if grounding is not None:
            advice = advice_text(grounding, space) if self.lead == "llm" else ""
            parts = replace(parts, actions=annotate_offer(parts.actions, grounding, space) + advice)
            offered = annotate_offer(offered, grounding, space) + advice
        if turn_prompt is not None:
            note = parts.note if parts.note != self._note("appraisal", flags, percept.speaker) else ""
            messages = turn_prompt.action_messages(parts.appraisal, affect, offered, note)
            blanked = blank_turn_prompt(turn_prompt).action_messages(reading, affect, BLANK, note)
        else:
            messages = action_messages(cfg.action_prompt, parts, *exchange)
            blanked = action_messages(cfg.action_prompt, blank_parts(parts, reading), *blanked_exchange)
        # What the LLM may draw on besides the readings: its profile, memories, the event, the actions, its own meaning.
        others = [profile_text, memories_text, self._percept_line(percept), parts.actions, offered]
        others += [appraisal.intended_meaning] if reading != shown else []  # shown, but the LLM's own words
        asked = self.lead == "llm"
        schema = space.reply_schema(names, scene, cfg.max_thought_chars, cfg.max_speech_chars, speech=asked)
        failed = False
        try:
            reply = self.llm.call(stage="action", schema=schema, messages=messages)
            action = reply.action.model_dump()
            name, args = action.pop("name"), action
            thought, speech = reply.thought.strip(), (reply.speech.strip() if asked else "")
        except LLMOutputError as err:
            failed = True
            name, args, thought, speech = salvage_action_reply(err.raw_text)
            notes.append(f"action LLM reply invalid after repairs ({'; '.join(err.errors)}); salvaging raw text")
        # Where the action came from (trace.ACTION_PROVENANCES). The reply schema holds a valid reply to the offered
        # actions and their allowed values, so a repair only ever follows a salvaged reply.
        try:
            choice = space.validate(name, args, scene)
            action_prov = "fallback" if failed else "first_offer" if choice.name == names[0] else "llm"
        except ActionValidationError as err:
            choice = space.repair(name, args, scene)
            if choice is not None:
                action_prov = "repaired"
                notes.append(f"action repaired: {'; '.join(choice.notes)}")
            else:
                action_prov = "fallback"
                reason = f"invalid action {name!r} with {args!r}: {err}"
                choice = ActionChoice(FALLBACK_ACTION, {}, fallback_reason=reason)
                notes.append(f"fell back to {FALLBACK_ACTION}: {reason}")
        if grounding is not None:
            before = len(grounding.notes)
            choice = follow(choice, grounding, space, scene, keep_args=self.lead == "llm")
            notes.extend(f"grounding: {n}" for n in grounding.notes[before:])
        # The structure-only texts of this turn (a per-turn RNG, so composing them never shifts the ranking jitter).
        rng = np.random.default_rng([self.seed, self.steps])
        spoken = self._speak(percept, appraisal, emotion, choice, grounding, rng)
        structure_only = {
            "speech": cut_at_word(spoken.text, cfg.max_speech_chars),
            "thought": cut_at_word(compose_thought(
                percept.speaker, appraisal.human_emotion, appraisal.sarcasm, so_meaning,
                emotion.name if emotion else None, emotion.intensity if emotion else 0.0,
                space.actions[choice.name].description, self._defining_trait()), cfg.max_thought_chars)}
        written = {"speech": speech, "thought": thought} if asked else {"thought": thought}
        texts, provenance = settle_texts(written, structure_only, _prompt_text(messages),
                                         {"speech": cfg.max_speech_chars, "thought": cfg.max_thought_chars}, notes,
                                         failed, readings=readings_text(blanked), others="\n".join(others),
                                         utterance=percept.utterance, guard=replace(cfg.text_guard, lead=self.lead),
                                         cues=percept.cues if cfg.emotion else "", speaker=percept.speaker)
        if not asked:  # lead structure: the generator's speech, the LLM was not asked for any
            texts["speech"], provenance["speech"] = structure_only["speech"], "composed"
        self.voice.history = (self.voice.history + [texts["speech"]])[-self.voice.config.history:]
        self._last_spoken = {**spoken.to_dict(), "understood": self._last_reading.to_dict(),
                             "style": self.voice.style.to_dict(), "used": provenance["speech"] == "composed"}
        provenance["action"] = action_prov
        return choice, texts["thought"], texts["speech"], provenance, structure_only

    def _speak(self, percept, appraisal, emotion, choice, grounding, rng):
        """The speech generator's answer for this turn (:mod:`robochar.expression.voice`): what the robot
        understood (perception's act and states, the appraisal's emotion, valence and sarcasm, the chosen action,
        grounding, this turn's memories and what memory holds about the people the words name)."""
        features = self._last_features
        feel = self.config.emotion
        memory = self.memory
        facts = None
        if memory is not None:
            def facts(name):
                return memory.known_about(name, FACT_RELATIONS)
        reading = reading_for(
            percept.speaker, percept.utterance,
            act=features.act if features is not None else act_of(percept.utterance),
            # the structure leads with perception's own reading of the emotion; an LLM that leads, with its appraisal
            emotion=(appraisal.human_emotion if self.lead == "llm" or features is None else features.emotion)
            if feel else None, valence=appraisal.human_valence if feel else None,
            sarcasm=bool(appraisal.sarcasm) if feel else False,
            states=(grounding.states if grounding is not None else []) if feel else [],
            action=choice.name, args=choice.args, intents=self.action_space.actions[choice.name].intents,
            grounding=None if grounding is None else grounding.to_dict(), hits=self._last_hits, facts_about=facts,
            robot_emotion=emotion.name if emotion else None, hour=percept.time.hour,
            descriptions={o: m.get("description", "") for o, m in self.action_space.objects.items()
                          if o in percept.scene_objects})
        self._last_reading = reading
        return self.voice.say(reading, rng, remember=False)

    def _defining_trait(self) -> tuple[str, str] | None:
        """The trait furthest from Medium, as (trait, level label); None for an all-Medium (neutral) profile."""
        labels = self.profile.traits.as_labels()
        trait, unit = max(self.traits.items(), key=lambda kv: abs(kv[1] - 0.5))
        return None if abs(unit - 0.5) < 1e-9 else (trait, labels[trait])

    def _store(self, percept, appraisal, summary: str, emotion, choice, speech) -> str:
        """Store the turn's episode; ``summary`` is the appraisal as the action call showed it."""
        objects = [v for v in choice.args.values() if isinstance(v, str) and v in self.action_space.objects]
        return self.memory.add_episode(
            time=percept.time, speaker=percept.speaker, utterance=percept.utterance or "(said nothing)",
            cues=percept.cues if self.config.emotion else "", human_emotion=appraisal.human_emotion or "",
            human_valence=float(appraisal.human_valence), appraisal_summary=summary,
            robot_emotion=emotion.name if emotion else "", action=choice, speech=speech,
            importance=appraisal.importance(self.config.appraisal), people=[percept.speaker], objects=objects,
            location=percept.location)

    # ------------------------------------------------------------------------------------------------ after
    def observe_reaction(self, trace: StepTrace, utterance: str, cues: str = "") -> None:
        """Store the person's reaction to ``trace``'s turn in its episode (memory on only), as the robot perceives
        it: with emotion, their words and cues and the valence its own perception reads from them; without emotion,
        their words only (no cues, no valence). Nothing the robot cannot perceive (a simulated person's hidden
        state, a judge's verdict) is accepted.

        Args:
            trace: The turn reacted to.
            utterance: What the person said in reaction.
            cues: Their visible cues (tone, face, gestures), as text.
        """
        if self.memory is None or trace.episode_id is None:
            return
        said = f'"{utterance.strip() or "(said nothing)"}"'
        if self.config.emotion:
            valence = float(self.perception.analyse(utterance, cues).valence)
            text = (f"[{cues.strip()}] " if cues.strip() else "") + said
        else:
            valence, text = None, said
        self.memory.add_reaction(trace.episode_id, text, valence)

    def end_of_day(self, day: int, now) -> list[str]:
        """Daily reflection into semantic memory (memory on only; not part of the per-turn budget)."""
        if self.memory is None:
            return []
        return self.memory.reflect(day, self.llm, now)

    def state_dict(self) -> dict:
        """The character's mutable state (mood, clock, RNG) for inspection or checkpoints."""
        return {"mood": None if self.mood is None else self.mood.to_dict(), "last_hours": self._last_hours,
                "steps": self.steps, "rng": self.rng.bit_generator.state, "config": asdict(self.config)}




#: An intended meaning may be a single word ("tired"); speech and thought need a few.
MEANING_GUARD = TextGuardConfig(min_words=1)


def _prompt_text(messages) -> str:
    return "\n".join(str(m.content) for m in messages)
