"""Overgenerate and select: the speech of a turn, the candidate whose style fits the trait levels best.

:func:`speak` is the generator's facade: plan the acts (:mod:`robochar.expression.content`), realise candidates
(:mod:`robochar.expression.realize`), score each against the style (:mod:`robochar.expression.style`) and keep the
best. A candidate's score is

    style distance (its markers against the style's rates, name use included)
    + ``length_weight`` x (its optional acts - the style's verbosity x the optional acts available)^2 / available
    + ``repeat_weight`` x the sentences it shares with the robot's last ``history`` turns

(lower is better; ties go to the earlier candidate, so the seed decides among equals). What selected it is
recorded (``selected_by``: ``structure``, or ``llm`` when a model chose among the candidates' ids).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from robochar.expression.content import plan_acts
from robochar.expression.realize import Sentence, candidates, load_voice
from robochar.expression.style import Style, marker_weight, style_distance
from robochar.expression.understanding import Reading


@dataclass(frozen=True)
class SelectConfig:
    """Bounds of the overgeneration and weights of the selection.

    Attributes:
        candidates: Candidates realised per turn.
        length_weight: Weight of the verbosity term.
        repeat_weight: Weight of each sentence already said in the recent turns.
        history: How many of the robot's last turns count for repeats.
        base_sentences, extra_sentences: At most ``base + round(extra x verbosity)`` sentences a turn (required acts
            are always said).
        max_chars: Longest speech (the character's ``max_speech_chars``): a longer candidate is kept only when no
            candidate fits.
        jitter: Uniform noise on each candidate's score from the turn's seeded RNG, so that near-equal candidates
            are chosen in turn across seeds (the paper's non-determinism), as the action ranker's jitter does.
    """

    candidates: int = 32
    length_weight: float = 1.0
    repeat_weight: float = 1.5
    history: int = 6
    base_sentences: int = 2
    extra_sentences: int = 3
    max_chars: int | None = None
    jitter: float = 0.15

    def __post_init__(self) -> None:
        if int(self.candidates) < 1:
            raise ValueError(f"SelectConfig: 'candidates' must be >= 1, got {self.candidates!r}")
        for name in ("length_weight", "repeat_weight"):
            if float(getattr(self, name)) < 0:
                raise ValueError(f"SelectConfig: {name!r} must be >= 0, got {getattr(self, name)!r}")


@dataclass
class Spoken:
    """The generator's result.

    Attributes:
        text: The speech.
        acts: The acts said, in order.
        planned: Every act planned (required and optional).
        candidates: [(text, score)] of every candidate, in generation order.
        chosen: Index of the chosen candidate.
        selected_by: ``structure`` (the style selector) or ``llm``.
        markers: The chosen candidate's markers.
        templates: The wordings (before their slots were filled) of the chosen candidate's sentences.
    """

    text: str
    acts: list = field(default_factory=list)
    planned: list = field(default_factory=list)
    candidates: list = field(default_factory=list)
    chosen: int = 0
    selected_by: str = "structure"
    markers: list = field(default_factory=list)
    templates: list = field(default_factory=list)

    def to_dict(self) -> dict:
        return {"acts": self.acts, "planned": self.planned, "chosen": self.chosen, "selected_by": self.selected_by,
                "markers": self.markers, "templates": self.templates, "candidates": [[t, round(s, 4)] for t, s in self.candidates]}


def _markers(speech: list[Sentence]) -> dict[str, float]:
    out: dict[str, float] = {}
    for s in speech:
        for m in s.markers:
            out[m] = 1.0
    return out


def score(speech: list[Sentence], style: Style, optional_said: int, optional_total: int,
          recent: set[str], config: SelectConfig) -> float:
    """A candidate's score (lower is better; module docstring)."""
    marks = _markers(speech)
    d = style_distance(marks, style) + marker_weight(style.name_use) * (marks.get("name", 0.0) - style.name_use) ** 2
    if optional_total:
        d += config.length_weight * (optional_said - style.verbosity * optional_total) ** 2 / optional_total
    d += config.repeat_weight * sum(s.text in recent for s in speech)
    return d


def speak(reading: Reading, style: Style, rng, history: list[str] = (), config: SelectConfig | None = None,
          voice: dict | None = None) -> Spoken:
    """The speech of one turn.

    Args:
        reading: What the robot understood (:func:`robochar.expression.understanding.understand`).
        style: The robot's style (:func:`robochar.expression.style.style_for`).
        rng: ``numpy.random.Generator`` (the candidates' variation).
        history: The robot's recent speeches (oldest first); their sentences are not repeated if avoidable.
        config: Overgeneration and selection bounds.
        voice: The wordings (default ``data/voice.yaml``).
    """
    config = config or SelectConfig()
    voice = voice or load_voice()
    acts = plan_acts(reading, style.teases)
    most = config.base_sentences + int(round(config.extra_sentences * style.verbosity))
    cands = candidates(acts, reading, style, rng, config.candidates, voice, most)
    if not cands:
        return Spoken(text="", planned=[a.kind for a in acts])
    recent = {s.strip() for h in list(history)[-config.history:] for s in _split(h)}
    optional_kinds = [a.kind for a in acts if not a.required]
    scored = []
    for c in cands:
        said = sum(1 for s in c if s.act in optional_kinds)
        scored.append(score(c, style, said, len(optional_kinds), recent, config)
                      + config.jitter * float(rng.uniform()))
    texts = [" ".join(s.text for s in c) for c in cands]
    fits = [i for i, t in enumerate(texts) if config.max_chars is None or len(t) <= config.max_chars]
    pool = fits or [min(range(len(cands)), key=lambda i: len(texts[i]))]
    best = min(pool, key=lambda i: (scored[i], i))
    speech = cands[best]
    return Spoken(text=" ".join(s.text for s in speech), acts=[s.act for s in speech], planned=[a.kind for a in acts],
                  candidates=[(" ".join(s.text for s in c), sc) for c, sc in zip(cands, scored)], chosen=best,
                  markers=sorted(_markers(speech)), templates=[s.template for s in speech])


def _split(text: str) -> list[str]:
    import re

    return [s for s in re.split(r"(?<=[.!?])\s+", text or "") if s]
