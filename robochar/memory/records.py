"""Typed memory records: the metadata schema, its validation, and how episodes are written as text.

chromadb metadata values are scalars (str, int, float, bool), so lists (people, objects, evidence ids) are stored as
comma-joined strings and split back by :func:`decode_metadata`. :func:`validate_metadata` runs before every write: a bad
value raises ``ValueError`` naming the field and the allowed values or range, and nothing is written.
"""

from __future__ import annotations

import hashlib
import math
import re
from dataclasses import asdict, dataclass, field
from typing import Any

KINDS = ("episodic", "semantic")
SOURCES = ("turn", "seed", "reflection", "manual")
#: Relations a semantic memory can state (subject -relation-> object). ``fact`` is free text.
RELATIONS = ("likes", "dislikes", "comforted_by", "teacher", "friend", "family", "classmate", "colleague", "person",
             "concern", "event", "routine", "fact")
LIST_FIELDS = ("people", "objects", "evidence", "sources")
LIST_SEPARATOR = ","


class MemoryWriteError(RuntimeError):
    """The store did not take a write (the ids or values read back differ from those written)."""


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(float(v))


def _number(meta: dict, name: str, low: float, high: float | None = None) -> None:
    v = meta[name]
    if not _is_number(v) or v < low or (high is not None and v > high):
        rng = f"[{low}, {high}]" if high is not None else f">= {low}"
        raise ValueError(f"memory metadata field '{name}' must be a number in {rng}, got {v!r}")


def _text(meta: dict, name: str, max_len: int, allowed: tuple[str, ...] | None = None, empty_ok: bool = True) -> None:
    v = meta[name]
    if not isinstance(v, str):
        raise ValueError(f"memory metadata field '{name}' must be a string, got {type(v).__name__} {v!r}")
    if allowed is not None and v not in allowed:
        raise ValueError(f"memory metadata field '{name}' must be one of {list(allowed)}, got {v!r}")
    if not empty_ok and not v.strip():
        raise ValueError(f"memory metadata field '{name}' must be a non-empty string")
    if len(v) > max_len:
        raise ValueError(f"memory metadata field '{name}' must be at most {max_len} characters, got {len(v)}")


def _names(meta: dict, name: str) -> None:
    v = meta[name]
    if isinstance(v, str):
        raise ValueError(f"memory metadata field '{name}' must be a list of strings, got a single str {v!r}")
    if not isinstance(v, (list, tuple)):
        raise ValueError(f"memory metadata field '{name}' must be a list of strings, got {type(v).__name__}")
    for item in v:
        if not isinstance(item, str) or not item.strip() or LIST_SEPARATOR in item or len(item) > 64:
            raise ValueError(
                f"memory metadata field '{name}' items must be non-empty strings of <= 64 characters without "
                f"'{LIST_SEPARATOR}', got {item!r}"
            )


#: field -> (default, validator). Every stored record carries every field (chromadb has no None values).
_SCHEMA: dict[str, tuple[Any, Any]] = {
    "kind": ("episodic", lambda m, n: _text(m, n, 16, KINDS)),
    "source": ("turn", lambda m, n: _text(m, n, 16, SOURCES)),
    "day": (1, None),  # checked with hour below
    "hour": (0.0, lambda m, n: _number(m, n, 0.0, 23.999999)),
    "time_hours": (0.0, lambda m, n: _number(m, n, 0.0)),
    "importance": (5.0, lambda m, n: _number(m, n, 1.0, 10.0)),
    "valence": (0.0, lambda m, n: _number(m, n, -1.0, 1.0)),
    "emotion": ("", lambda m, n: _text(m, n, 40)),
    "speaker": ("", lambda m, n: _text(m, n, 64)),
    "subject": ("", lambda m, n: _text(m, n, 64)),
    "relation": ("", lambda m, n: _text(m, n, 16, ("",) + RELATIONS)),
    "object": ("", lambda m, n: _text(m, n, 80)),
    "polarity": (0, None),
    "people": ([], _names),
    "objects": ([], _names),
    "evidence": ([], _names),
    "sources": ([], _names),  # episode ids a reflected fact was read from (the day's; evidence adds merges)
    "strength": (1.0, lambda m, n: _number(m, n, 1e-6)),
    "last_access_hours": (0.0, lambda m, n: _number(m, n, 0.0)),
    "valid_from": (0.0, lambda m, n: _number(m, n, 0.0)),
    "superseded_by": ("", lambda m, n: _text(m, n, 128)),
    "superseded_at": (0.0, lambda m, n: _number(m, n, 0.0)),
    "archived": (False, None),
    "human_emotion": ("", lambda m, n: _text(m, n, 40)),
    "human_valence": (0.0, lambda m, n: _number(m, n, -1.0, 1.0)),
    "robot_emotion": ("", lambda m, n: _text(m, n, 40)),
    "action": ("", lambda m, n: _text(m, n, 200)),
    "has_reaction": (False, None),
    "reaction_valence": (0.0, lambda m, n: _number(m, n, -1.0, 1.0)),
    "fields_json": ("", lambda m, n: _text(m, n, 20000)),
}
FIELDS = tuple(_SCHEMA)


def validate_metadata(meta: dict[str, Any]) -> dict[str, Any]:
    """Fill defaults, check every field, and encode it for chromadb.

    Args:
        meta: Field -> value, lists as Python lists. Unknown fields are rejected.

    Returns:
        A new dict ready for chromadb (lists comma-joined).

    Raises:
        ValueError: Naming the first bad field and its allowed values or range.
    """
    unknown = set(meta) - set(_SCHEMA)
    if unknown:
        raise ValueError(f"unknown memory metadata field(s) {sorted(unknown)}; allowed fields: {list(FIELDS)}")
    full = {name: meta.get(name, default) for name, (default, _) in _SCHEMA.items()}
    for name, (_, check) in _SCHEMA.items():
        if check is not None:
            check(full, name)
    if not isinstance(full["day"], int) or isinstance(full["day"], bool) or full["day"] < 1:
        raise ValueError(f"memory metadata field 'day' must be an integer >= 1, got {full['day']!r}")
    if full["polarity"] not in (-1, 0, 1) or isinstance(full["polarity"], bool):
        raise ValueError(f"memory metadata field 'polarity' must be one of [-1, 0, 1], got {full['polarity']!r}")
    for name in ("archived", "has_reaction"):
        if not isinstance(full[name], bool):
            raise ValueError(f"memory metadata field '{name}' must be a bool, got {full[name]!r}")
    out: dict[str, Any] = {}
    for name, value in full.items():
        if name in LIST_FIELDS:
            out[name] = LIST_SEPARATOR.join(v.strip() for v in value)
        elif isinstance(value, bool) or isinstance(value, str):
            out[name] = value
        elif name in ("day", "polarity"):
            out[name] = int(value)
        else:
            out[name] = float(value)
    return out


def decode_metadata(stored: dict[str, Any] | None) -> dict[str, Any]:
    """Stored chromadb metadata -> Python values (lists split back)."""
    out = dict(stored or {})
    for name in LIST_FIELDS:
        raw = out.get(name, "")
        out[name] = [v for v in raw.split(LIST_SEPARATOR) if v] if isinstance(raw, str) else list(raw or [])
    return out


def encode_for_update(meta: dict[str, Any]) -> dict[str, Any]:
    """Decoded metadata (lists as lists) -> validated chromadb metadata."""
    return validate_metadata({k: v for k, v in meta.items() if k in _SCHEMA})


def short_hash(*parts: Any, n: int = 8) -> str:
    """Deterministic hex digest of the parts (ids are reproducible across replays of a run)."""
    h = hashlib.sha1("\x1f".join(str(p) for p in parts).encode("utf-8"))
    return h.hexdigest()[:n]


def valence_word(v: float) -> str:
    """A word for a valence in [-1, 1] (for readable episode text)."""
    if v <= -0.5:
        return "very negative"
    if v <= -0.15:
        return "negative"
    if v < 0.15:
        return "neutral"
    if v < 0.5:
        return "positive"
    return "very positive"


@dataclass
class Episode:
    """One interaction turn as the robot remembers it (the fields of ``MemoryStore.add_episode``)."""

    speaker: str
    utterance: str
    cues: str = ""
    human_emotion: str = ""
    human_valence: float = 0.0
    appraisal_summary: str = ""
    robot_emotion: str = ""
    action: str = ""
    speech: str = ""
    location: str = ""
    reaction: str = ""
    reaction_valence: float | None = None
    people: list[str] = field(default_factory=list)
    objects: list[str] = field(default_factory=list)

    def text(self, when: str) -> str:
        """The episode as one readable paragraph (what is embedded and what ``describe`` shows)."""
        where = f" in the {self.location}" if self.location else ""
        cues = f" [{self.cues.strip()}]" if self.cues.strip() else ""
        parts = [f"{when}{where}: {self.speaker}{cues} said: \"{self.utterance.strip()}\""]
        if self.human_emotion:
            parts.append(f"{self.speaker} seemed {self.human_emotion} ({valence_word(self.human_valence)}).")
        if self.appraisal_summary.strip():
            parts.append(f"I understood: {self.appraisal_summary.strip().rstrip('.')}.")
        if self.robot_emotion:
            parts.append(f"I felt {self.robot_emotion}.")
        if self.action.strip():
            parts.append(f"I did: {self.action.strip()}.")
        if self.speech.strip():
            parts.append(f"I said: \"{self.speech.strip()}\"")
        if self.reaction.strip():
            rv = "" if self.reaction_valence is None else f" ({valence_word(self.reaction_valence)})"
            said = self.reaction.strip()
            said = said if '"' in said else f'"{said}"'  # callers may pass '[cues] "words"' already quoted
            parts.append(f"{self.speaker} reacted: {said}{rv}")
        return " ".join(parts)

    def embedding_text(self) -> str:
        """What is embedded for relevance: the content of the turn only (cues, utterance, appraisal, action, speech,
        reaction). The date, the speaker's name and the emotion label are left out: every episode shares them, they
        pull all vectors together and cost recall (on the benchmark's 10k distractors, brute-force recall@5 was 0.85
        with a "Ella: ... Ella felt neutral." wrapper and 1.0 without). The stored document is :meth:`text`."""
        parts = [f"({self.cues.strip()})" if self.cues.strip() else "", self.utterance.strip()]
        parts += [self.appraisal_summary.strip(), words_of(self.action) if self.action else "", self.speech.strip(),
                  self.reaction.strip()]
        return " ".join(p for p in parts if p)

    def to_dict(self) -> dict:
        return asdict(self)


def words_of(name: str) -> str:
    """``jasmine_tea`` -> ``jasmine tea``; ``brew_drink(drink=jasmine_tea)`` -> ``brew drink jasmine tea``."""
    text = re.sub(r"[()=,]|\b\w+=", " ", name)
    return re.sub(r"\s+", " ", text.replace("_", " ")).strip()
