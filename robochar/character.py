"""The character pipeline, one turn at a time: ``Character.step(percept) -> StepTrace``.

perceive (no LLM) -> retrieve memories -> appraise (LLM call 1) -> emotion and mood (no LLM) -> rank the actions the
scene allows -> choose action, speech and thought (LLM call 2) -> validate -> motion parameters -> store the episode.
With the structure leading and ``CharacterConfig.calls = "needed"`` call 1 is perception's reading and call 2 is
skipped when one action is offered (the turn's notes say so).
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

The facade calls down: :mod:`robochar.prompts` writes the prompts' text, :mod:`robochar.turn_action` ranks the offers,
validates the action reply and says what the robot understood, :mod:`robochar.turn_record` keeps what the turn
records; the switches are :class:`robochar.character_config.CharacterConfig` and the lead :mod:`robochar.lead`'s.

Example:
    >>> ch = Character(load_personality("Caleb"), llm, memory=store, seed=0)        # doctest: +SKIP
    >>> trace = ch.step(percept); trace.action.name, trace.speech                   # doctest: +SKIP
"""

from __future__ import annotations

import time
from dataclasses import asdict, replace

import numpy as np

from robochar.actions import ActionSpace, load_action_space, motion_params
from robochar.actions.grounding import Grounder, Grounding
from robochar.actions.offers import advice_text, annotate_offer
from robochar.appraisal import (appraisal_messages, build_appraisal, fallback_appraisal, make_appraisal_schema,
                                structure_appraisal)
from robochar.character_config import CharacterConfig
from robochar.emotion import PAD, appraise_emotion, decay_mood, mood_baseline, push_mood
from robochar.expression import compose_meaning, named_guard, settle_texts
from robochar.expression.voice import Voice
from robochar.lead import CALLS, LEADS, LLM_LED_BACKENDS, asks_only_needed, check_calls, check_lead, resolve_lead
from robochar.llm import LLMOutputError
from robochar.percept import Percept, screen_percept
from robochar.perception import Perception, get_perception, injection_suspected
from robochar.prompts import parts as prompt_parts
from robochar.prompts import render
from robochar.prompts.action import ActionPromptParts, action_messages
from robochar.prompts.readings import BLANK, blank_parts, blank_turn_prompt, prompt_text, readings_text
from robochar.prompts.turn import TurnPrompt, offered_actions, oldest_first
from robochar.trace import RetrievedMemory, StepTrace
from robochar.turn_action import FACT_RELATIONS, choose_action, rank_offers, turn_reading
from robochar.turn_record import (MEANING_GUARD, call_rows, previous_valence, settle_meaning, store_episode,
                                  store_reaction, structure_only_texts, timing)

# The lead and the calls (robochar.lead), the config (robochar.character_config), FACT_RELATIONS
# (robochar.turn_action) and MEANING_GUARD (robochar.turn_record) are defined below the facade and imported from here
# as before.
__all__ = ["CALLS", "FACT_RELATIONS", "LEADS", "LLM_LED_BACKENDS", "MEANING_GUARD", "Character", "CharacterConfig",
           "check_calls", "check_lead", "part_of_day", "resolve_lead"]


def part_of_day(hour: float) -> str:
    """A name for the simulated hour of the day: night, morning, afternoon or evening."""
    for end, name in ((5.0, "night"), (12.0, "morning"), (17.0, "afternoon"), (22.0, "evening")):
        if hour < end:
            return name
    return "night"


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
        # the guard of LLM text, built once: the lead that runs, the character's own name called in a reply
        self._guard = named_guard(replace(self.config.text_guard, lead=self.lead), self.profile.name)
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
        percept_text = prompt_parts.percept_line(percept, cfg.emotion)
        profile_text = prompt_parts.profile_text(self.profile)
        note = prompt_parts.input_note("appraisal", flags, percept.speaker)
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
        if asks_only_needed(cfg.calls, self.lead):  # calls=needed: the structure reads it, the LLM is not asked
            appraisal, raw = structure_appraisal(percept.utterance, features), None  # no reply, as on failure
            notes += appraisal.notes
        else:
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
        meaning_prov = settle_meaning(appraisal, so_meaning, prompt_text(messages), readings_text(blanked),
                                      "\n".join((profile_text, memories_text, percept_text)), notes)
        summaries = prompt_parts.appraisal_summaries(appraisal, meaning_prov, cfg.emotion)

        # ---- emotion and mood (no LLM)
        emotion = mood_after = None
        if cfg.emotion:
            prev = previous_valence(raw_hits, percept.speaker)
            emotion = appraise_emotion(appraisal, self.traits, prev, cfg.affect)
            mood_after = push_mood(mood_before, emotion, cfg.affect.mood_push)

        # ---- action, speech, thought (LLM call 2)
        ranked, grounding = rank_offers(self.action_space, cfg, self.lead, self.traits, self.rng, self._grounder,
                                        self.memory, percept.scene_objects, appraisal, emotion, percept, raw_hits,
                                        features)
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
            episode_id = store_episode(self.memory, self.action_space.objects, percept, appraisal, summaries[0],
                                       emotion, choice, speech, cfg)

        calls = call_rows(self.llm, call_index)
        if sum(1 for c in calls if c["attempt"] == 0) > cfg.max_llm_calls:
            notes.append(f"LLM budget exceeded: {len(calls)} calls")
        if emotion is not None:
            self.mood = mood_after
        self._last_hours = max(now.hours, self._last_hours or 0.0)
        self._speakers.add(percept.speaker)
        self._last_meaning[percept.speaker] = appraisal.intended_meaning or appraisal.literal_meaning
        took = timing(t0, calls)
        trace = StepTrace(
            step=self.steps, robot=self.profile.name, switches={**cfg.switches(), "memory": self.memory is not None},
            seed=self.seed, percept=percept,
            flags=flags, perception=features, retrieved=retrieved, appraisal=appraisal, emotion=emotion,
            mood_before=mood_before, mood_after=mood_after, action_candidates=ranked, action=choice, motion=motion,
            thought=thought, speech=speech, provenance=provenance, structure_only=structure_only,
            episode_id=episode_id, llm_calls=calls, timing=took,
            notes=notes, grounding=None if grounding is None else grounding.to_dict(), lead=self.lead,
            speech_plan=spoken,
        )
        self.steps += 1
        return trace

    def _act(self, percept, appraisal, emotion, mood, memories_text, ranked, profile_text, flags, notes, so_meaning,
             exchange=((), None), turn_prompt: TurnPrompt | None = None, summaries: tuple[str, str] | None = None,
             blanked_exchange=((), None), grounding: Grounding | None = None):
        """LLM call 2 and its validation: (choice, thought, speech, provenance, structure-only texts).

        ``exchange`` is the appraisal call's (messages, raw reply), which the continuation layout continues, and
        ``blanked_exchange`` the same with the appraisal prompt's blanked parts (:mod:`robochar.prompts.readings`);
        ``turn_prompt`` the shared layout's system prompt and context; ``summaries`` the appraisal as shown and as a
        reading (:func:`robochar.prompts.parts.appraisal_summaries`; default: the whole summary); ``grounding`` what
        grounding read (its first offer is shown with its arguments and why, and its arguments are used when the LLM
        names that action with others)."""
        cfg, space = self.config, self.action_space
        names = [n for n, _ in ranked]
        scene = percept.scene_objects
        shown, reading = summaries or (appraisal.summary(), appraisal.summary())
        affect = prompt_parts.affect_text(emotion, mood) if cfg.emotion else ""
        parts = ActionPromptParts(
            name=self.profile.name, profile_text=profile_text,
            percept_text=prompt_parts.percept_text(percept, cfg.emotion),
            note=prompt_parts.input_note("action", flags, percept.speaker), appraisal=shown, affect=affect,
            feel=render("action_feel").rstrip("\n") if cfg.emotion else "", memories=memories_text,
            actions=space.describe(names, scene), speaker=percept.speaker, speech=self.lead == "llm")
        offered = offered_actions(space, names, scene)
        if grounding is not None:
            advice = advice_text(grounding, space) if self.lead == "llm" else ""
            parts = replace(parts, actions=annotate_offer(parts.actions, grounding, space) + advice)
            offered = annotate_offer(offered, grounding, space) + advice
        if turn_prompt is not None:
            note = parts.note if parts.note != prompt_parts.input_note("appraisal", flags, percept.speaker) else ""
            messages = turn_prompt.action_messages(parts.appraisal, affect, offered, note)
            blanked = blank_turn_prompt(turn_prompt).action_messages(reading, affect, BLANK, note)
        else:
            messages = action_messages(cfg.action_prompt, parts, *exchange)
            blanked = action_messages(cfg.action_prompt, blank_parts(parts, reading), *blanked_exchange)
        # What the LLM may draw on besides the readings: its profile, memories, the event, the actions, its own meaning.
        others = [profile_text, memories_text, prompt_parts.percept_line(percept, cfg.emotion), parts.actions,
                  offered]
        others += [appraisal.intended_meaning] if reading != shown else []  # shown, but the LLM's own words
        asked = self.lead == "llm"
        schema = space.reply_schema(names, scene, cfg.max_thought_chars, cfg.max_speech_chars, speech=asked)
        skip = asks_only_needed(cfg.calls, self.lead) and len(names) == 1  # the only offer: no action call
        choice, action_prov, thought, speech, failed = choose_action(
            self.llm, space, names, scene, schema, messages, asked, self.lead, notes, grounding, ask_llm=not skip)
        # The structure-only texts of this turn (a per-turn RNG, so composing them never shifts the ranking jitter).
        rng = np.random.default_rng([self.seed, self.steps])
        self._last_reading = turn_reading(percept, appraisal, emotion, choice, grounding, self._last_features,
                                          self._last_hits, space, self.memory, self.lead, cfg.emotion)
        spoken = self.voice.say(self._last_reading, rng, remember=False)
        structure_only = structure_only_texts(spoken.text, percept, appraisal, so_meaning, emotion,
                                              space.actions[choice.name].description, self._defining_trait(), cfg)
        written = {} if skip else {"speech": speech, "thought": thought} if asked else {"thought": thought}
        texts, provenance = settle_texts(written, structure_only, prompt_text(messages),
                                         {"speech": cfg.max_speech_chars, "thought": cfg.max_thought_chars}, notes,
                                         failed, readings=readings_text(blanked), others="\n".join(others),
                                         utterance=percept.utterance, guard=self._guard,
                                         cues=percept.cues if cfg.emotion else "", speaker=percept.speaker)
        if not asked:  # lead structure: the generator's speech, the LLM was not asked for any
            texts["speech"], provenance["speech"] = structure_only["speech"], "composed"
        if skip:  # the action call was skipped: the structure's composed thought
            texts["thought"], provenance["thought"] = structure_only["thought"], "composed"
        self.voice.history = (self.voice.history + [texts["speech"]])[-self.voice.config.history:]
        self._last_spoken = {**spoken.to_dict(), "understood": self._last_reading.to_dict(),
                             "style": self.voice.style.to_dict(), "used": provenance["speech"] == "composed"}
        provenance["action"] = action_prov
        return choice, texts["thought"], texts["speech"], provenance, structure_only

    def _defining_trait(self) -> tuple[str, str] | None:
        """The trait furthest from Medium, as (trait, level label); None for an all-Medium (neutral) profile."""
        labels = self.profile.traits.as_labels()
        trait, unit = max(self.traits.items(), key=lambda kv: abs(kv[1] - 0.5))
        return None if abs(unit - 0.5) < 1e-9 else (trait, labels[trait])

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
        store_reaction(self.memory, trace.episode_id, utterance, cues, self.perception if self.config.emotion else None)

    def end_of_day(self, day: int, now) -> list[str]:
        """Daily reflection into semantic memory (memory on only; not part of the per-turn budget)."""
        if self.memory is None:
            return []
        return self.memory.reflect(day, self.llm, now)

    def state_dict(self) -> dict:
        """The character's mutable state (mood, clock, RNG) for inspection or checkpoints."""
        return {"mood": None if self.mood is None else self.mood.to_dict(), "last_hours": self._last_hours,
                "steps": self.steps, "rng": self.rng.bit_generator.state, "config": asdict(self.config)}
