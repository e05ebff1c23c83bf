"""Emotion and mood, deterministic (no LLM): OCC / GAMYGDALA emotion families from the appraisal, PAD mood.

* **Emotion.** Each family's raw intensity is a product of appraisal values (GAMYGDALA: desirability x likelihood for
  joy/distress/hope/fear; confirmations of an earlier prospect for relief/satisfaction/disappointment; agency and norm
  for pride/remorse/gratitude/anger; the human's fortune for happy-for/concern; incongruity for amusement). Personality
  scales each (neuroticism amplifies negative families, extraversion positive ones, agreeableness the empathic ones,
  openness + extraversion - agreeableness amusement); gains live in :class:`EmotionConfig`. The strongest family is
  the emotion; the others and the terms that produced them are kept as the turn's "why".
* **Mood** is a point in PAD space (pleasure, arousal, dominance, each in [-1, 1]) with a personality baseline
  (Mehrabian 1996, traits centred to [-1, 1]):
  P = .21E + .59A + .19S, A = .15O + .30A - .57S, D = .25O + .17C + .60E - .32A, S = emotional stability = -N.
  Between turns it decays exponentially toward the baseline (half-life on the simulated clock); each emotion pulls it
  toward the emotion's PAD point (ALMA, Gebhard 2005) in proportion to the intensity.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np

#: PAD point of each family (Gebhard 2005, ALMA, Table 1, OCC-to-PAD mapping; "concern" is ALMA's pity,
#: "amusement" is not in ALMA: placed between joy and gratification).
EMOTION_PAD: dict[str, tuple[float, float, float]] = {
    "joy": (0.40, 0.20, 0.10),
    "distress": (-0.40, -0.20, -0.50),
    "hope": (0.20, 0.20, -0.10),
    "fear": (-0.64, 0.60, -0.43),
    "relief": (0.20, -0.30, 0.40),
    "satisfaction": (0.30, -0.20, 0.40),
    "disappointment": (-0.30, 0.10, -0.40),
    "pride": (0.40, 0.30, 0.30),
    "remorse": (-0.30, 0.10, -0.60),
    "gratitude": (0.40, 0.20, -0.30),
    "anger": (-0.51, 0.59, 0.25),
    "happy_for": (0.40, 0.20, 0.20),
    "concern": (-0.40, -0.20, -0.50),
    "amusement": (0.45, 0.35, 0.30),
    "neutral": (0.0, 0.0, 0.0),
}
NEGATIVE = frozenset({"distress", "fear", "disappointment", "remorse", "anger", "concern"})
EMPATHIC = frozenset({"concern", "happy_for"})


def centred(unit: float) -> float:
    """Map a trait in [0, 1] to [-1, 1]."""
    return 2.0 * float(unit) - 1.0


@dataclass(frozen=True)
class PAD:
    """A mood point; each axis in [-1, 1]."""

    pleasure: float = 0.0
    arousal: float = 0.0
    dominance: float = 0.0

    def as_array(self) -> np.ndarray:
        return np.array([self.pleasure, self.arousal, self.dominance], dtype=float)

    @classmethod
    def from_array(cls, v) -> "PAD":
        v = np.clip(np.asarray(v, dtype=float), -1.0, 1.0)
        return cls(round(float(v[0]), 6), round(float(v[1]), 6), round(float(v[2]), 6))

    def label(self) -> str:
        """Mehrabian's octant name ("exuberant", "anxious", ...) with "slightly" for weak moods."""
        names = {(1, 1, 1): "exuberant", (1, 1, -1): "dependent", (1, -1, 1): "relaxed", (1, -1, -1): "docile",
                 (-1, -1, -1): "bored", (-1, -1, 1): "disdainful", (-1, 1, -1): "anxious", (-1, 1, 1): "hostile"}
        v = self.as_array()
        if np.abs(v).max() < 0.1:
            return "neutral"
        name = names[tuple(1 if x >= 0 else -1 for x in v)]
        return ("slightly " if np.linalg.norm(v) < 0.4 else "") + name

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> "PAD":
        return cls(**d)


def mood_baseline(traits: dict[str, float]) -> PAD:
    """Mehrabian (1996) PAD temperament from Big Five traits in [0, 1] (keys openness ... neuroticism).

    Traits are centred to [-1, 1]; stability S = -N (centred 1 - neuroticism). Results are clipped to [-1, 1].
    """
    o, c, e, a, n = (centred(traits[k]) for k in
                     ("openness", "conscientiousness", "extraversion", "agreeableness", "neuroticism"))
    s = -n
    return PAD.from_array([0.21 * e + 0.59 * a + 0.19 * s,
                           0.15 * o + 0.30 * a - 0.57 * s,
                           0.25 * o + 0.17 * c + 0.60 * e - 0.32 * a])


@dataclass(frozen=True)
class EmotionConfig:
    """Gains of the emotion and mood model (unitless unless stated).

    Attributes:
        neuroticism_gain: Negative families scale by 1 + gain * N_c (N_c = centred neuroticism).
        extraversion_gain: Positive families scale by 1 + gain * E_c.
        agreeableness_gain: Empathic families (concern, happy-for) scale by 1 + gain * A_c.
        humor_gain: Amusement scales by 1 + gain * (O_c + E_c - A_c) / 3 (playful, outgoing, not soothing).
        humor_base: Amusement at a sarcastic/incongruent remark before scaling.
        low_stakes_amusement: Amusement from a relevant, low-urgency situation (a familiar human pattern).
        prospect_threshold: |previous human valence| above which an earlier prospect counts for relief/disappointment.
        min_intensity: Below this the emotion is "neutral".
        mood_half_life_hours: Half-life of the mood's decay toward the baseline, in simulated hours.
        mood_push: How far one emotion of intensity 1 moves the mood toward its PAD point (0..1).
    """

    neuroticism_gain: float = 0.6
    extraversion_gain: float = 0.3
    agreeableness_gain: float = 0.5
    humor_gain: float = 0.8
    humor_base: float = 0.45
    low_stakes_amusement: float = 0.35
    prospect_threshold: float = 0.2
    min_intensity: float = 0.05
    mood_half_life_hours: float = 6.0
    mood_push: float = 0.4


@dataclass
class EmotionState:
    """The robot's emotion of one turn, and why.

    Attributes:
        name: Family with the highest intensity ("neutral" if none reaches ``min_intensity``).
        intensity: Its intensity in [0, 1].
        candidates: Family -> intensity after personality scaling, strongest first.
        why: Family -> {"raw": raw intensity, "scale": personality factor, "terms": appraisal values used}.
        pad: PAD point of the emotion (what it pushes the mood toward).
    """

    name: str
    intensity: float
    candidates: dict[str, float] = field(default_factory=dict)
    why: dict[str, dict] = field(default_factory=dict)
    pad: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def secondary(self, threshold: float = 0.15) -> list[str]:
        """Other families at least ``threshold`` strong (the paper's "a mix of concern and mild amusement")."""
        return [k for k, v in self.candidates.items() if k != self.name and v >= threshold]

    def describe(self) -> str:
        """E.g. "concern (0.62), with amusement (0.41): concern = human valence -0.60 x relevance 0.80 ..."."""
        mix = ", ".join(f"{k} ({self.candidates[k]:.2f})" for k in self.secondary())
        head = f"{self.name} ({self.intensity:.2f})" + (f", with {mix}" if mix else "")
        w = self.why.get(self.name)
        if not w:
            return head
        terms = ", ".join(f"{k} {v:+.2f}" for k, v in w["terms"].items())
        return f"{head}; because {terms} (raw {w['raw']:.2f} x personality {w['scale']:.2f})"

    def to_dict(self) -> dict:
        d = asdict(self)
        d["pad"] = list(self.pad)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> "EmotionState":
        d = dict(d)
        d["pad"] = tuple(d.get("pad", (0.0, 0.0, 0.0)))
        return cls(**d)


def appraise_emotion(appraisal, traits: dict[str, float], previous_human_valence: float | None = None,
                     config: EmotionConfig = EmotionConfig()) -> EmotionState:
    """Discrete emotion from appraisal values, scaled by personality.

    Args:
        appraisal: A :class:`robochar.appraisal.Appraisal` (numeric fields).
        traits: Big Five in [0, 1].
        previous_human_valence: The person's valence at the last remembered turn (memory on), for
            relief / satisfaction / disappointment; ``None`` without memory.
        config: Gains.

    Returns:
        The emotion with all candidate families and the terms that produced them.
    """
    a = appraisal
    relevance = max(a.relevance_goals, a.relevance_human)
    desirability = a.goal_congruence * relevance  # [-1, 1]
    hv = a.human_valence
    raw: dict[str, tuple[float, dict]] = {}

    def add(name: str, value: float, **terms: float) -> None:
        if value > 0:
            raw[name] = (min(1.0, value), {k: round(float(v), 3) for k, v in terms.items()})

    add("joy", desirability * a.certainty, desirability=desirability, certainty=a.certainty)
    add("distress", -desirability * a.certainty, desirability=desirability, certainty=a.certainty)
    add("hope", desirability * (1 - a.certainty), desirability=desirability, uncertainty=1 - a.certainty)
    add("fear", -desirability * (1 - a.certainty) * (1 - a.coping_potential), desirability=desirability,
        uncertainty=1 - a.certainty, coping_potential=a.coping_potential)
    add("concern", -hv * a.relevance_human, human_valence=hv, relevance_human=a.relevance_human)
    add("happy_for", hv * a.relevance_human, human_valence=hv, relevance_human=a.relevance_human)
    if a.agency == "self":
        add("pride", desirability * max(0.0, a.norm_compatibility), desirability=desirability,
            norm_compatibility=a.norm_compatibility)
        add("remorse", -desirability * a.certainty, desirability=desirability, certainty=a.certainty)
    if a.agency == "human":
        add("gratitude", desirability * max(0.0, a.norm_compatibility), desirability=desirability,
            norm_compatibility=a.norm_compatibility)
        add("anger", -a.norm_compatibility * a.relevance_goals * (1 - a.controllability),
            norm_compatibility=a.norm_compatibility, relevance_goals=a.relevance_goals,
            controllability=a.controllability)
    if previous_human_valence is not None and abs(previous_human_valence) >= config.prospect_threshold:
        if previous_human_valence < 0 < hv:  # a feared outcome did not happen
            add("relief", min(-previous_human_valence, hv), previous_human_valence=previous_human_valence,
                human_valence=hv)
        if previous_human_valence > 0 > hv:  # a hoped-for outcome did not happen
            add("disappointment", min(previous_human_valence, -hv), previous_human_valence=previous_human_valence,
                human_valence=hv)
        if previous_human_valence > 0 and hv > 0:
            add("satisfaction", min(previous_human_valence, hv) * a.certainty,
                previous_human_valence=previous_human_valence, human_valence=hv)
    amusement = config.humor_base * a.incongruity + config.low_stakes_amusement * a.relevance_human * (1 - a.urgency)
    add("amusement", amusement, incongruity=a.incongruity, relevance_human=a.relevance_human, urgency=a.urgency)

    o, e, ag, n = (centred(traits[k]) for k in ("openness", "extraversion", "agreeableness", "neuroticism"))
    out: dict[str, float] = {}
    why: dict[str, dict] = {}
    for name, (value, terms) in raw.items():
        scale = 1.0 + (config.neuroticism_gain * n if name in NEGATIVE else config.extraversion_gain * e)
        if name in EMPATHIC:
            scale *= 1.0 + config.agreeableness_gain * ag
        if name == "amusement":
            scale = 1.0 + config.humor_gain * (o + e - ag) / 3.0
        scale = max(0.0, scale)
        out[name] = round(float(np.clip(value * scale, 0.0, 1.0)), 4)
        why[name] = {"raw": round(value, 4), "scale": round(scale, 4), "terms": terms}
    ranked = dict(sorted(out.items(), key=lambda kv: (-kv[1], kv[0])))
    if not ranked or next(iter(ranked.values())) < config.min_intensity:
        return EmotionState("neutral", 0.0, ranked, why, EMOTION_PAD["neutral"])
    name, intensity = next(iter(ranked.items()))
    return EmotionState(name, intensity, ranked, why, EMOTION_PAD[name])


def decay_mood(mood: PAD, baseline: PAD, hours: float, half_life_hours: float) -> PAD:
    """Exponential decay of ``mood`` toward ``baseline`` over ``hours`` of simulated time."""
    if hours < 0:
        raise ValueError(f"decay_mood: hours must be >= 0 (the simulated clock runs forward), got {hours}")
    if half_life_hours <= 0:
        raise ValueError(f"decay_mood: half_life_hours must be > 0, got {half_life_hours}")
    keep = 0.5 ** (hours / half_life_hours)
    return PAD.from_array(baseline.as_array() + (mood.as_array() - baseline.as_array()) * keep)


def push_mood(mood: PAD, emotion: EmotionState, push: float) -> PAD:
    """Move ``mood`` toward the emotion's PAD point by ``push * intensity`` of the way."""
    step = float(np.clip(push * emotion.intensity, 0.0, 1.0))
    target = np.asarray(emotion.pad, dtype=float)
    return PAD.from_array(mood.as_array() + step * (target - mood.as_array()))
