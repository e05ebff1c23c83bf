"""What the robot perceives in one interaction turn."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

from robochar.clock import SimTime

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
