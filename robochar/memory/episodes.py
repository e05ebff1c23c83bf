"""Episodes as records: one turn (:func:`add_episode`), the bulk import of many (:func:`add_episodes`), and the
human's reaction to a turn (:func:`add_reaction`).

:func:`add_episode` and :func:`add_episodes` share :func:`prepare_episode`, so one turn gives the same id, document and
metadata whichever way it is stored. Each function works on a :class:`~robochar.memory.collection.MemoryCollection`;
``MemoryStore`` delegates to them.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from typing import Any

from robochar.util.clock import SimTime
from robochar.memory.collection import MemoryCollection
from robochar.memory.records import Episode, decode_metadata, short_hash, validate_metadata


def action_text(action: Any) -> str:
    """An action as text: a string as is, an object with ``name``/``args`` (e.g. ActionChoice) as name(k=v, ...)."""
    if action is None:
        return ""
    if isinstance(action, str):
        return action
    name = getattr(action, "name", None)
    if name is None:
        raise ValueError(f"add_episode: 'action' must be a str or have .name/.args, got {type(action).__name__}")
    args = getattr(action, "args", {}) or {}
    return f"{name}(" + ", ".join(f"{k}={v}" for k, v in dict(args).items()) + ")"


def prepare_episode(col: MemoryCollection, time: SimTime, speaker: str, utterance: str, cues: str = "",
                    human_emotion: str = "", human_valence: float = 0.0, appraisal_summary: str = "",
                    robot_emotion: str = "", action: Any = "", speech: str = "", importance: float = 5.0,
                    people: Sequence[str] = (), objects: Sequence[str] = (), location: str = ""
                    ) -> tuple[Episode, dict, str]:
    """Validate one turn: (episode, metadata, id before de-duplication); raises ValueError naming the field."""
    if not isinstance(time, SimTime):
        raise ValueError(f"add_episode: 'time' must be a robochar.util.clock.SimTime, got {type(time).__name__}")
    for name, value in (("speaker", speaker), ("utterance", utterance)):
        if not isinstance(value, str) or not value.strip():
            raise ValueError(f"add_episode: '{name}' must be a non-empty string, got {value!r}")
    for name, value in (("people", people), ("objects", objects)):
        if isinstance(value, str) or not isinstance(value, (list, tuple)):
            raise ValueError(f"add_episode: '{name}' must be a list of strings, got {type(value).__name__} {value!r}")
    people = [speaker.strip()] + [p for p in people if p != speaker.strip()]
    ep = Episode(speaker=speaker.strip(), utterance=utterance, cues=cues or "", human_emotion=human_emotion or "",
                 human_valence=human_valence, appraisal_summary=appraisal_summary or "",
                 robot_emotion=robot_emotion or "", action=action_text(action), speech=speech or "",
                 location=location or "", people=list(people), objects=list(objects))
    meta = episode_meta(col, ep, time, importance)
    validate_metadata(meta)  # raises before an id is allocated
    base = (f"ep-d{time.day}-{int(time.hour):02d}{int(round(time.hour % 1 * 60)) % 60:02d}-"
            f"{short_hash(col.robot, time.hours, speaker, utterance, ep.speech)}")
    return ep, meta, base


def episode_meta(col: MemoryCollection, ep: Episode, time: SimTime, importance: float) -> dict:
    """The metadata of an episode record (validated by the caller)."""
    return {
        "kind": "episodic", "source": "turn", "day": time.day, "hour": float(time.hour), "time_hours": time.hours,
        "importance": importance, "valence": ep.human_valence, "emotion": ep.human_emotion,
        "speaker": ep.speaker, "subject": ep.speaker, "people": ep.people, "objects": ep.objects,
        "strength": col.config.initial_strength(importance) if isinstance(importance, (int, float)) else 1.0,
        "last_access_hours": time.hours, "valid_from": time.hours, "human_emotion": ep.human_emotion,
        "human_valence": ep.human_valence, "robot_emotion": ep.robot_emotion, "action": ep.action[:200],
        "fields_json": json.dumps(ep.to_dict()),
    }


def add_episode(col: MemoryCollection, time: SimTime, speaker: str, utterance: str, **fields: Any) -> str:
    """Store one interaction turn as an episodic memory (see :meth:`robochar.memory.MemoryStore.add_episode`).

    Returns:
        The episode id (deterministic from time and content).

    Raises:
        ValueError: A field out of range (names the field); nothing is written.
        MemoryWriteError: The store did not take the write.
    """
    ep, meta, base = prepare_episode(col, time=time, speaker=speaker, utterance=utterance, **fields)
    eid = col.unique_id("episodic", base)
    col.write("episodic", [eid], [ep.text(str(time))], [meta], col.embed([col.embed_text(ep)]))
    return eid


def add_episodes(col: MemoryCollection, turns: Sequence[dict]) -> list[str]:
    """Bulk import of a history: many turns at once, the same records as :func:`add_episode` one by one.

    Every turn is validated before anything is written; the texts are embedded in batches and written in chunks,
    each confirmed. Ids, documents and metadata are exactly those ``add_episode`` would give the same turns in
    the same order (``tests/test_memory_bulk.py`` compares them).

    Args:
        col: The robot's collections.
        turns: Dicts with the keyword arguments of :meth:`MemoryStore.add_episode` (``time`` a SimTime, ``speaker``,
            ``utterance`` required; ``cues``, ``speech``, ``importance``, ``people``, ... optional).

    Returns:
        The episode ids, in the order of ``turns``.

    Raises:
        ValueError: A bad turn (names its index and the field); nothing is written.
    """
    prepared = []
    for n, turn in enumerate(turns):
        if not isinstance(turn, dict):
            raise ValueError(f"add_episodes: turns[{n}] must be a dict of add_episode arguments")
        try:
            prepared.append(prepare_episode(col, **turn))
        except (TypeError, ValueError) as err:  # an unknown or missing argument, or a bad value
            raise ValueError(f"add_episodes: turns[{n}]: {err}") from None
    taken = col.taken(("episodic", "archived"), sorted({p[2] for p in prepared}))
    ids = []
    for _, _, base in prepared:
        candidate, k = base, 1
        while candidate in taken or (candidate != base and col.exists(candidate)):
            k += 1
            candidate = f"{base}-{k}"
        taken.add(candidate)
        ids.append(candidate)
    texts = [ep.text(str(turn["time"])) for (ep, _, _), turn in zip(prepared, turns)]
    vectors = col.embed([col.embed_text(ep) for ep, _, _ in prepared])
    col.add_many("episodic", ids, texts, [meta for _, meta, _ in prepared], vectors)
    return ids


def add_reaction(col: MemoryCollection, episode_id: str, reaction_text: str, valence: float | None = None) -> None:
    """Record the human's reaction to a turn in that turn's episode (text re-embedded, metadata updated).

    Args:
        col: The robot's collections.
        episode_id: The turn's episode (live or archived).
        reaction_text: What the robot perceived (her words, and her cues if it saw them).
        valence: The robot's perception of it in [-1, 1], or ``None`` when it has none.

    Raises:
        KeyError: No episode with that id.
        ValueError: ``valence`` outside [-1, 1] or empty text; the episode is unchanged.
    """
    if not isinstance(reaction_text, str) or not reaction_text.strip():
        raise ValueError(f"add_reaction: 'reaction_text' must be a non-empty string, got {reaction_text!r}")
    for kind in ("episodic", "archived"):
        got = col.collection(kind).get(ids=[episode_id], include=["metadatas"])
        if got["ids"]:
            break
    else:
        raise KeyError(f"add_reaction: no episode with id {episode_id!r}")
    meta = decode_metadata(got["metadatas"][0])
    if meta.get("kind") != "episodic":
        raise KeyError(f"add_reaction: {episode_id!r} is a {meta.get('kind')} memory, not an episode")
    ep = Episode(**json.loads(meta["fields_json"]))
    ep.reaction, ep.reaction_valence = reaction_text.strip(), None if valence is None else float(valence)
    meta.update(has_reaction=True, fields_json=json.dumps(ep.to_dict()))
    if valence is not None:
        meta["reaction_valence"] = float(valence)
    when = str(SimTime(day=int(meta["day"]), hour=float(meta["hour"])))
    col.write(kind, [episode_id], [ep.text(when)], [meta], col.embed([col.embed_text(ep)]), update=True)
