"""Episodes as records: validation and metadata of one turn, and the bulk import of many (``add_episodes``).

``MemoryStore.add_episode`` and ``MemoryStore.add_episodes`` share :func:`prepare_episode`, so one turn gives the same
id, document and metadata whichever way it is stored.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from robochar.clock import SimTime
from robochar.memory.records import Episode, short_hash, validate_metadata

if TYPE_CHECKING:
    from robochar.memory.store import MemoryStore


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


def prepare_episode(store: "MemoryStore", time: SimTime, speaker: str, utterance: str, cues: str = "",
                    human_emotion: str = "", human_valence: float = 0.0, appraisal_summary: str = "",
                    robot_emotion: str = "", action: Any = "", speech: str = "", importance: float = 5.0,
                    people: Sequence[str] = (), objects: Sequence[str] = (), location: str = ""
                    ) -> tuple[Episode, dict, str]:
    """Validate one turn: (episode, metadata, id before de-duplication); raises ValueError naming the field."""
    if not isinstance(time, SimTime):
        raise ValueError(f"add_episode: 'time' must be a robochar.clock.SimTime, got {type(time).__name__}")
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
    meta = episode_meta(store, ep, time, importance)
    validate_metadata(meta)  # raises before an id is allocated
    base = (f"ep-d{time.day}-{int(time.hour):02d}{int(round(time.hour % 1 * 60)) % 60:02d}-"
            f"{short_hash(store.robot, time.hours, speaker, utterance, ep.speech)}")
    return ep, meta, base


def episode_meta(store: "MemoryStore", ep: Episode, time: SimTime, importance: float) -> dict:
    """The metadata of an episode record (validated by the caller)."""
    return {
        "kind": "episodic", "source": "turn", "day": time.day, "hour": float(time.hour), "time_hours": time.hours,
        "importance": importance, "valence": ep.human_valence, "emotion": ep.human_emotion,
        "speaker": ep.speaker, "subject": ep.speaker, "people": ep.people, "objects": ep.objects,
        "strength": store.config.initial_strength(importance) if isinstance(importance, (int, float)) else 1.0,
        "last_access_hours": time.hours, "valid_from": time.hours, "human_emotion": ep.human_emotion,
        "human_valence": ep.human_valence, "robot_emotion": ep.robot_emotion, "action": ep.action[:200],
        "fields_json": json.dumps(ep.to_dict()),
    }


def add_episodes(store: "MemoryStore", turns: Sequence[dict]) -> list[str]:
    """Bulk import of a history: many turns at once, the same records as :meth:`MemoryStore.add_episode` one by one.

    Every turn is validated before anything is written; the texts are embedded in batches and written in chunks,
    each confirmed. Ids, documents and metadata are exactly those ``add_episode`` would give the same turns in
    the same order (``tests/test_memory_bulk.py`` compares them).

    Args:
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
            prepared.append(prepare_episode(store, **turn))
        except (TypeError, ValueError) as err:  # an unknown or missing argument, or a bad value
            raise ValueError(f"add_episodes: turns[{n}]: {err}") from None
    taken = set()
    bases = sorted({p[2] for p in prepared})
    for kind in ("episodic", "archived"):
        taken |= set(store._cols[kind].get(ids=bases, include=[])["ids"]) if bases else set()
    ids = []
    for _, _, base in prepared:
        candidate, k = base, 1
        while candidate in taken or (candidate != base and store._exists(candidate)):
            k += 1
            candidate = f"{base}-{k}"
        taken.add(candidate)
        ids.append(candidate)
    texts = [ep.text(str(turn["time"])) for (ep, _, _), turn in zip(prepared, turns)]
    vectors = store._embedder.embed([store._embed_text(ep) for ep, _, _ in prepared])
    store.add_many("episodic", ids, texts, [meta for _, meta, _ in prepared], vectors)
    return ids
