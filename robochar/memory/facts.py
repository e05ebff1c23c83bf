"""Semantic memories written as they are (:func:`add_fact`): seeds, imports, and the facts reflection decides to add.

No merge or contradiction check happens here; :mod:`robochar.memory.reflection` decides whether a fact is merged into
a stored one, supersedes one, or is added with this function.
"""

from __future__ import annotations

from collections.abc import Sequence

from robochar.util.clock import SimTime
from robochar.memory.collection import MemoryCollection
from robochar.memory.records import short_hash, validate_metadata


def add_fact(col: MemoryCollection, text: str, now: SimTime, *, subject: str = "", relation: str = "fact",
             obj: str = "", polarity: int = 0, evidence: Sequence[str] = (), importance: float = 5.0,
             people: Sequence[str] = (), objects: Sequence[str] = (), strength: float | None = None,
             source: str = "reflection", fact_id: str | None = None, valence: float = 0.0, emotion: str = "",
             sources: Sequence[str] = ()) -> str:
    """Store a semantic memory as is.

    Args:
        col: The robot's collections.
        text: The memory as a sentence.
        now: Simulated time of writing (``valid_from`` and last access).
        subject, relation, obj, polarity: The structured fact (subject -relation-> object, +1 / -1 / 0).
        evidence: Ids of the episodes (and merged facts) it rests on.
        importance: 1-10.
        people, objects: Who and what it mentions.
        strength: Initial MemoryBank strength in days (default ``config.semantic_initial_strength_days``).
        source: ``reflection``, ``seed``, ``manual`` or ``turn``.
        fact_id: The id to use; default ``sem-<hash>`` made unique.
        valence, emotion: Affect of the memory.
        sources: Episode ids a reflected fact was read from.

    Returns:
        The new id (``fact_id`` if given, else ``sem-<hash>``).

    Raises:
        ValueError: Empty text or a bad field (names it); nothing is written.
    """
    if not isinstance(text, str) or not text.strip():
        raise ValueError(f"add_fact: 'text' must be a non-empty string, got {text!r}")
    meta = {"kind": "semantic", "source": source, "day": now.day, "hour": float(now.hour),
            "time_hours": now.hours, "importance": importance, "valence": valence, "emotion": emotion,
            "subject": subject, "relation": relation, "object": obj, "polarity": polarity,
            "people": list(people), "objects": list(objects), "evidence": list(evidence),
            "sources": list(sources),
            "strength": col.config.semantic_initial_strength_days if strength is None else strength,
            "last_access_hours": now.hours, "valid_from": now.hours}
    validate_metadata(meta)
    sid = fact_id or col.unique_id("semantic", f"sem-{short_hash(col.robot, subject, relation, obj, text)}")
    col.write("semantic", [sid], [text.strip()], [meta])
    return sid


def facts_about(col: MemoryCollection, subject: str, relations: Sequence[str]) -> list[dict]:
    """Live semantic memories about ``subject`` (case-insensitive) with one of ``relations``: not superseded, not
    archived (the archive is another collection), oldest first as stored."""
    low = subject.strip().lower()
    return [r for r in col.records("semantic")
            if str(r["metadata"].get("subject", "")).strip().lower() == low
            and r["metadata"].get("relation") in relations and not r["metadata"].get("superseded_by")]
