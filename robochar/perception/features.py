"""What perception reads off one percept (:class:`PerceptionFeatures`) and the flags it can carry."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

#: Flags a :class:`PerceptionFeatures` can carry.
FLAGS = ("empty_utterance", "truncated_utterance", "no_cues", "injection_suspected")


@dataclass
class PerceptionFeatures:
    """What perception read off one percept. Valences and arousals are in [-1, 1]; probabilities sum to 1.

    Attributes:
        utterance: The utterance as analysed (truncated if it was too long).
        words_valence: VADER compound of the words plus communicative gestures in the cues.
        cue_valence: Valence of the felt state read from the cues (None without cues).
        cue_arousal: Arousal read from the cues (None without cues).
        valence: Combined valence of the person (sarcasm inverts the words' share).
        arousal: Combined arousal.
        emotion: Most probable category.
        emotion_probs: Category -> probability, most probable first.
        mismatch: |words_valence - cue_valence| / 2, in [0, 1] (0 without cues).
        sarcasm_score: Positive words times (negative felt state + tone markers).
        sarcasm: Whether the percept reads as sarcastic.
        cue_terms: Lexicon terms found in the cues (for the trace's "why").
        flags: Any of :data:`FLAGS`.
        words: The words head's reading of the utterance, ``{"sentiment": {negative, neutral, positive -> p},
            "emotion": {MELD emotion -> p}}`` (empty without an utterance or with the head off).
        act: The dialogue act of the words (:data:`robochar.perception.situation.ACTS`).
        states: Bodily and felt states read from the words and cues (tired, hungry, thirsty, cold, unwell, relieved).
        situation: The whole situation reading (:class:`~robochar.perception.situation.SituationReading` as a dict:
            the evidence of each state and the words of what helps).
    """

    utterance: str
    words_valence: float
    cue_valence: float | None
    cue_arousal: float | None
    valence: float
    arousal: float
    emotion: str
    emotion_probs: dict[str, float]
    mismatch: float
    sarcasm_score: float
    sarcasm: bool
    cue_terms: list[str] = field(default_factory=list)
    flags: list[str] = field(default_factory=list)
    words: dict = field(default_factory=dict)
    act: str = "statement"
    states: list[str] = field(default_factory=list)
    situation: dict = field(default_factory=dict)

    def top(self, k: int = 3) -> list[tuple[str, float]]:
        """The ``k`` most probable emotions as (category, probability)."""
        return list(self.emotion_probs.items())[:k]

    def valence_class(self, band: float = 0.15) -> str:
        """"neg", "neu" or "pos"."""
        return "pos" if self.valence > band else "neg" if self.valence < -band else "neu"

    def summary(self) -> str:
        """One paragraph for the appraisal prompt."""
        parts = [f"words read {self.words_valence:+.2f}"]
        if self.cue_valence is not None:
            terms = f" ({', '.join(self.cue_terms)})" if self.cue_terms else ""
            parts.append(f"cues read {self.cue_valence:+.2f}{terms}")
            parts.append(f"word/cue mismatch {self.mismatch:.2f}")
        if self.sarcasm:
            parts.append("SARCASM likely: the words mean the opposite of what they say")
        if self.act != "statement":
            parts.append(f"the words are a {self.act}")
        if self.states:
            parts.append(f"looks {', '.join(self.states)}")
        top = ", ".join(f"{name} {p:.2f}" for name, p in self.top(3))
        parts.append(f"overall valence {self.valence:+.2f}, arousal {self.arousal:+.2f}; likely emotion: {top}")
        return "; ".join(parts) + "."

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> "PerceptionFeatures":
        return cls(**d)
