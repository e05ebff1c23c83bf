"""What the robot perceives in one interaction turn."""

from __future__ import annotations

from collections.abc import Collection
from dataclasses import asdict, dataclass, field
from typing import Any

from robochar.util.clock import SimTime

MAX_UTTERANCE_CHARS = 1000  # longer utterances are truncated by the pipeline, with a flag in the trace


@dataclass
class Percept:
    """One observation of a person, as text.

    Args:
        speaker: Who acts and speaks (e.g. "Ella").
        utterance: What they said, verbatim (may be empty: a person can act without words).
        cues: Non-verbal cues and tone as text, e.g. "Looks concerned and speaks in a dry and flat voice.".
        location: Where it happens (e.g. "kitchen").
        time: Simulated time of the turn.
        scene_objects: Names of the objects the robot can act on now (names from the action space's object list).
    """

    speaker: str
    utterance: str
    cues: str = ""
    location: str = "kitchen"
    time: SimTime = field(default_factory=lambda: SimTime(1, 12.0))
    scene_objects: list[str] = field(default_factory=list)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["time"] = self.time.to_dict()
        return d

    @classmethod
    def from_dict(cls, d: dict) -> "Percept":
        d = dict(d)
        d["time"] = SimTime.from_dict(d["time"])
        return cls(**d)

    def describe(self) -> str:
        """The percept the way the paper writes it: ``[cues] "utterance"``."""
        cue = f"[{self.cues}] " if self.cues else ""
        return f'{self.speaker}: {cue}"{self.utterance}"'


def screen_percept(percept: Percept, action_space: Any, max_chars: int, known_speakers: Collection[str],
                   last_hours: float | None) -> tuple[Percept, list[str], list[str]]:
    """Validate and clean a percept before a turn uses it.

    Args:
        percept: What the robot perceives.
        action_space: The :class:`robochar.actions.ActionSpace` whose objects the scene may name.
        max_chars: Longest utterance (and cue text) kept; longer ones are cut, with a flag.
        known_speakers: Speakers of earlier turns (a new one is flagged).
        last_hours: Simulated hours of the last turn, or None for the first.

    Returns:
        (the clean percept, flags, notes): unknown scene objects are dropped, texts stripped and bounded.

    Raises:
        TypeError, ValueError: A malformed percept (names the field).
    """
    if not isinstance(percept, Percept):
        raise TypeError(f"step() takes a robochar.percept.Percept, got {type(percept).__name__}")
    if not isinstance(percept.speaker, str) or not percept.speaker.strip():
        raise ValueError(f"Percept.speaker must be a non-empty string, got {percept.speaker!r}")
    for name in ("utterance", "cues", "location"):
        if not isinstance(getattr(percept, name), str):
            raise TypeError(f"Percept.{name} must be a str, got {type(getattr(percept, name)).__name__}")
    flags, notes = [], []
    utterance, cues = percept.utterance.strip(), percept.cues.strip()
    if len(utterance) > max_chars:
        flags.append("truncated_utterance")
        notes.append(f"utterance truncated from {len(utterance)} to {max_chars} characters")
        utterance = utterance[:max_chars]
    cues = cues[:max_chars]
    if not utterance:
        flags.append("empty_utterance")
    known, unknown = action_space.known_objects(list(percept.scene_objects))
    if unknown:
        flags.append("unknown_objects")
        notes.append(f"ignored unknown scene objects {unknown}; known objects: {sorted(action_space.objects)}")
    if percept.speaker not in known_speakers:
        flags.append("new_speaker")
    clean = Percept(percept.speaker.strip(), utterance, cues, percept.location, percept.time, known)
    if last_hours is not None and clean.time.hours < last_hours:
        notes.append(f"time went backwards ({clean.time} is before the last turn); mood not decayed")
    return clean, flags, notes
