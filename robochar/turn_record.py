"""What a turn records besides its stages' outputs: the rows of its LLM calls, its timing, the provenance of its
intended meaning, the structure-only texts, its episode in memory and the person's reaction to it.

:class:`robochar.character.Character` calls these once a turn; they hold no state. :func:`previous_valence` reads
back what an earlier turn stored: the person's valence at the latest retrieved episode with them.
"""

from __future__ import annotations

import time

from robochar.expression import TextGuardConfig, compose_thought, copy_note, cut_at_word, unusable_reason
from robochar.trace import CALL_FIELDS

__all__ = ["MEANING_GUARD", "call_rows", "previous_valence", "settle_meaning", "store_episode", "store_reaction",
           "structure_only_texts", "timing"]

#: An intended meaning may be a single word ("tired"); speech and thought need a few.
MEANING_GUARD = TextGuardConfig(min_words=1)


def call_rows(llm, start_index: int) -> list[dict]:
    """The trace's rows (:data:`robochar.trace.CALL_FIELDS`) of the LLM calls made since call ``start_index``."""
    return [{k: getattr(c, k) if k != "ok" else c.ok for k in CALL_FIELDS}
            for c in llm.calls_since(start_index)]


def timing(t0: float, calls: list[dict]) -> dict:
    """The turn's seconds since ``t0`` (a ``time.perf_counter()``): in all, in its LLM calls and in the pipeline."""
    total = time.perf_counter() - t0
    llm_s = sum(c["latency_s"] for c in calls)
    return {"total_s": round(total, 6), "llm_s": round(llm_s, 6), "pipeline_s": round(total - llm_s, 6)}


def settle_meaning(appraisal, so_meaning: str, prompt: str, readings: str, others: str, notes: list[str]) -> str:
    """The intended meaning's provenance; an unusable or fallen-back meaning is replaced by ``so_meaning``.

    Args:
        appraisal: The turn's :class:`robochar.appraisal.Appraisal` (its ``intended_meaning`` may be replaced).
        so_meaning: The structure-only meaning (perception's emotion and sarcasm flag, or the words at face value).
        prompt: The appraisal prompt's text; readings: the pipeline's readings in it; others: the texts the LLM
            may draw on (profile, memories, the event).
        notes: The turn's notes (a replaced or copied meaning adds one).
    """
    if appraisal.source == "fallback":
        appraisal.intended_meaning, meaning_prov = so_meaning, "fallback"
    else:
        meaning_prov = "llm"
        bad = unusable_reason(appraisal.intended_meaning, prompt, MEANING_GUARD)
        if bad:
            appraisal.intended_meaning, meaning_prov = so_meaning, "composed"
            notes.append(f"intended meaning composed from structure: the LLM's {bad}")
        elif copy_note("intended_meaning", appraisal.intended_meaning, readings, notes, others):
            meaning_prov = "copied"
    return meaning_prov


def structure_only_texts(speech: str, percept, appraisal, meaning: str, emotion, action_description: str,
                         top_trait: tuple[str, str] | None, config) -> dict[str, str]:
    """The structure-only robot's speech and thought (``StepTrace.structure_only``): the speech generator's
    ``speech`` and a composed thought, each cut at its bound of ``config`` (a ``CharacterConfig``)."""
    return {
        "speech": cut_at_word(speech, config.max_speech_chars),
        "thought": cut_at_word(compose_thought(
            percept.speaker, appraisal.human_emotion, appraisal.sarcasm, meaning,
            emotion.name if emotion else None, emotion.intensity if emotion else 0.0,
            action_description, top_trait), config.max_thought_chars)}


def store_episode(memory, known_objects, percept, appraisal, summary: str, emotion, choice, speech: str,
                  config) -> str:
    """Store the turn's episode in ``memory``; its id. ``summary`` is the appraisal as the action call showed it,
    ``known_objects`` the action space's objects (the action's arguments among them are the episode's objects)."""
    objects = [v for v in choice.args.values() if isinstance(v, str) and v in known_objects]
    return memory.add_episode(
        time=percept.time, speaker=percept.speaker, utterance=percept.utterance or "(said nothing)",
        cues=percept.cues if config.emotion else "", human_emotion=appraisal.human_emotion or "",
        human_valence=float(appraisal.human_valence), appraisal_summary=summary,
        robot_emotion=emotion.name if emotion else "", action=choice, speech=speech,
        importance=appraisal.importance(config.appraisal), people=[percept.speaker], objects=objects,
        location=percept.location)


def store_reaction(memory, episode_id: str, utterance: str, cues: str, perception=None) -> None:
    """Store the person's reaction in episode ``episode_id``: with a :class:`robochar.perception.Perception` (emotion
    on), their words and cues and the valence it reads from them; without one, their words only."""
    said = f'"{utterance.strip() or "(said nothing)"}"'
    if perception is not None:
        valence = float(perception.analyse(utterance, cues).valence)
        text = (f"[{cues.strip()}] " if cues.strip() else "") + said
    else:
        valence, text = None, said
    memory.add_reaction(episode_id, text, valence)


def previous_valence(hits, speaker: str) -> float | None:
    """The person's valence at the latest retrieved episode with them, as the robot perceived it (their reaction's
    if one was recorded)."""
    episodes = [h for h in hits if h.kind == "episodic" and h.metadata.get("speaker") == speaker]
    if not episodes:
        return None
    last = max(episodes, key=lambda h: float(h.metadata.get("time_hours", 0.0)))
    meta = last.metadata
    value = meta.get("reaction_valence") if meta.get("has_reaction") else meta.get("human_valence")
    return None if value is None else float(value)
