"""Typed memory records: the metadata schema, its validation, and how episodes are written as text.

chromadb metadata values are scalars (str, int, float, bool), so lists (people, objects, evidence ids) are stored as
comma-joined strings and split back by :func:`decode_metadata`. :func:`validate_metadata` checks a record against the
pydantic model :class:`MemoryMetadata` before every write: a bad value raises ``ValueError`` naming the field and the
allowed values or range, and nothing is written.

chromadb 1.5 also stores list values natively, but only non-empty ones of one type; most records have an empty
``objects``, ``evidence`` or ``sources``, stores written so far hold the joined strings, and nothing filters on these
fields, so the comma join stays.
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import asdict, dataclass, field
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

KINDS = ("episodic", "semantic")
SOURCES = ("turn", "seed", "reflection", "manual")
#: Relations a semantic memory can state (subject -relation-> object). ``fact`` is free text.
RELATIONS = ("likes", "dislikes", "comforted_by", "teacher", "friend", "family", "classmate", "colleague", "person",
             "concern", "event", "routine", "fact")
LIST_FIELDS = ("people", "objects", "evidence", "sources")
LIST_SEPARATOR = ","
NAME_MAX = 64  # characters of one list item (a person, an object, a memory id)


class MemoryWriteError(RuntimeError):
    """The store did not take a write (the ids or values read back differ from those written)."""


def _number(low: float, high: float | None = None) -> Any:
    """A finite number (int or float, not bool) in [low, high] (or >= low)."""
    allowed = f"a number in [{low}, {high}]" if high is not None else f"a number >= {low}"
    return Annotated[float, Field(ge=low, le=high, allow_inf_nan=False, description=allowed)]


def _text(max_len: int) -> Any:
    return Annotated[str, Field(max_length=max_len, description=f"a string of at most {max_len} characters")]


def _one_of(values: tuple) -> Any:
    return Annotated[Literal[values], Field(description=f"one of {list(values)}")]


_NAMES_ALLOWED = f"a list of strings (each non-empty, at most {NAME_MAX} characters, without '{LIST_SEPARATOR}')"
_Names = Annotated[list[Annotated[str, Field(max_length=NAME_MAX, pattern=r"^[^,]*[^,\s][^,]*$")]],
                   Field(description=_NAMES_ALLOWED)]


class MemoryMetadata(BaseModel):
    """The metadata of one stored memory; every stored record carries every field (chromadb has no None values).

    Strict: a number field takes an int or a float (not a bool, not a string), a string field a str, a list field a
    list or tuple of strings; unknown fields are rejected. The ``description`` of each field is what an error names
    as allowed.
    """

    model_config = ConfigDict(strict=True, extra="forbid")

    kind: _one_of(KINDS) = "episodic"
    source: _one_of(SOURCES) = "turn"
    day: Annotated[int, Field(ge=1, description="an integer >= 1")] = 1
    hour: _number(0.0, 23.999999) = 0.0
    time_hours: _number(0.0) = 0.0
    importance: _number(1.0, 10.0) = 5.0
    valence: _number(-1.0, 1.0) = 0.0
    emotion: _text(40) = ""
    speaker: _text(64) = ""
    subject: _text(64) = ""
    relation: _one_of(("",) + RELATIONS) = ""
    object: _text(80) = ""
    polarity: Annotated[int, Field(ge=-1, le=1, description="one of [-1, 0, 1]")] = 0
    people: _Names = []
    objects: _Names = []
    evidence: _Names = []
    sources: _Names = []  # episode ids a reflected fact was read from (the day's; evidence adds merges)
    strength: _number(1e-6) = 1.0
    last_access_hours: _number(0.0) = 0.0
    valid_from: _number(0.0) = 0.0
    superseded_by: _text(128) = ""
    superseded_at: _number(0.0) = 0.0
    archived: Annotated[bool, Field(description="a bool")] = False
    human_emotion: _text(40) = ""
    human_valence: _number(-1.0, 1.0) = 0.0
    robot_emotion: _text(40) = ""
    action: _text(200) = ""
    has_reaction: Annotated[bool, Field(description="a bool")] = False
    reaction_valence: _number(-1.0, 1.0) = 0.0
    fields_json: _text(20000) = ""

    @field_validator(*LIST_FIELDS, mode="before")
    @classmethod
    def _list_or_tuple(cls, v: Any) -> Any:
        if not isinstance(v, (list, tuple)):  # a str would otherwise fail item by item
            raise ValueError("not a list")
        return list(v)


FIELDS = tuple(MemoryMetadata.model_fields)


def validate_metadata(meta: dict[str, Any]) -> dict[str, Any]:
    """Fill defaults, check every field (:class:`MemoryMetadata`), and encode it for chromadb.

    Args:
        meta: Field -> value, lists as Python lists. Unknown fields are rejected.

    Returns:
        A new dict ready for chromadb (lists comma-joined, ``day`` and ``polarity`` int, other numbers float: the
        model's types).

    Raises:
        ValueError: Naming the first bad field and its allowed values or range.
    """
    unknown = set(meta) - set(FIELDS)
    if unknown:
        raise ValueError(f"unknown memory metadata field(s) {sorted(unknown)}; allowed fields: {list(FIELDS)}")
    try:
        model = MemoryMetadata.model_validate(meta)
    except ValidationError as err:
        first = err.errors()[0]  # fields are checked in schema order
        name, value = str(first["loc"][0]), first["input"]
        if len(first["loc"]) > 1:
            got = f"item {value!r}"
        elif first["type"] == "string_too_long":
            got = f"{len(value)} characters"
        else:
            got = repr(value) if len(repr(value)) <= 80 else repr(value)[:77] + "..."
        allowed = MemoryMetadata.model_fields[name].description
        raise ValueError(f"memory metadata field '{name}' must be {allowed}, got {got}") from None
    return {name: LIST_SEPARATOR.join(v.strip() for v in value) if name in LIST_FIELDS else value
            for name, value in model}


def decode_metadata(stored: dict[str, Any] | None) -> dict[str, Any]:
    """Stored chromadb metadata -> Python values (lists split back)."""
    out = dict(stored or {})
    for name in LIST_FIELDS:
        raw = out.get(name, "")
        out[name] = [v for v in raw.split(LIST_SEPARATOR) if v] if isinstance(raw, str) else list(raw or [])
    return out


def encode_for_update(meta: dict[str, Any]) -> dict[str, Any]:
    """Decoded metadata (lists as lists) -> validated chromadb metadata."""
    return validate_metadata({k: v for k, v in meta.items() if k in FIELDS})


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
