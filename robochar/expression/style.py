"""The robot's way of speaking as a function of its five trait levels (PERSONAGE's parameter families).

Mairesse and Walker's PERSONAGE (ACL 2007; User Modeling and User-Adapted Interaction 20, 2010) generates the same
content in the style of a Big Five personality by setting a few dozen generation parameters from the trait levels,
each parameter taken from a psycholinguistic finding about how people with that trait talk. This module does the
same for robochar's sentence generator: :func:`style_for` maps the five levels (unit scale, Low 0 ... High 1, as
:meth:`robochar.personality.BigFive.as_unit` gives them) to :class:`Style`, a target rate in [0, 1] for each
*marker* a sentence can carry. A preset's name plays no part: Adam, Bella and Caleb are only their Table I levels,
and a random personality gets the style of its levels.

Markers and their sources (E extraversion, A agreeableness, C conscientiousness, N neuroticism, O openness):

========== ====================================================== =================================================
marker     what a sentence with it does                           set from (direction) and source
========== ====================================================== =================================================
excl       ends in an exclamation; energetic                      E+ (Mairesse & Walker 2010, "exclamation"; Scherer
                                                                  1979: extraverts louder, more animated speech)
enth       enthusiasm and positive-emotion words (wow, great)     E+, A+ (Pennebaker & King 1999: positive-emotion
                                                                  words rise with E and A)
warm       empathy, affection, praise, "we" and "you" focus       A+ (Mairesse & Walker: agreeableness -> softeners,
                                                                  "in-group" markers; Pennebaker & King 1999)
blunt      direct imperative or flat statement, no softening      A- (Brown & Levinson 1987 politeness; Mairesse &
                                                                  Walker: disagreeable -> direct requests)
tease      a joke about the situation or the robot itself         A-, E+, O+ (Martin et al. 2003 humour styles:
                                                                  aggressive humour with low A and low C,
                                                                  affiliative humour with high E and O)
hedge      tentative wording (I think, maybe, sort of), fillers   N+, E- (Mairesse & Walker: introverts and
           and self-corrections                                   neurotics hedge; Scherer 1979: anxiety brings
                                                                  speech disturbances and filled pauses)
worry      the robot's own concern or nervousness said aloud      N+ (Pennebaker & King 1999: negative-emotion
                                                                  words and first-person singular rise with N)
calm       steady reassurance, no alarm                           N- (emotional stability: the paper's Section
                                                                  IV-A, low neuroticism "remains calm")
plan       order, steps, times, reminders, precise details        C+ (Mairesse & Walker: conscientiousness ->
                                                                  fewer fillers, precise content; the paper: high
                                                                  C "prioritizes setting reminders")
loose      casual vagueness (whatever, we'll see)                 C- (Yarkoni 2010: low C more swear and casual
                                                                  words; the paper: low C "carefree")
novel      imaginative wording, a new idea or image               O+ (Yarkoni 2010; the paper: high O "suggests new
                                                                  activities")
routine    the familiar, the usual, as before                     O- (the paper: low O "prefers familiar routines")
formal     complete, formal phrasing                              C+, E- (Heylighen & Dewaele 2002: formality with
                                                                  introversion; Mairesse & Walker)
========== ====================================================== =================================================

Two further parameters are not markers: ``verbosity`` (how many of the optional speech acts are said: E+ and A+,
Furnham 1990, Mairesse & Walker "verbosity") and ``name_use`` (addressing the person by name: E+ and A+, the
"in-group marker" of Mairesse & Walker; never more than once a turn).

Every rate is a clipped linear function of the centred levels (``2 * level - 1``); the weights are the module's
:class:`StyleConfig` defaults, written from the direction of each finding above (never fitted to any story or
reader's labels).
"""

from __future__ import annotations

from dataclasses import dataclass, field

TRAITS = ("openness", "conscientiousness", "extraversion", "agreeableness", "neuroticism")
MARKERS = ("excl", "enth", "warm", "blunt", "tease", "hedge", "worry", "calm", "plan", "loose", "novel", "routine",
           "formal")

#: marker -> {trait: weight}: rate = 0.5 + 0.5 * sum(weight * centred level), clipped to [0, 1].
DEFAULT_WEIGHTS: dict[str, dict[str, float]] = {
    "excl": {"extraversion": 1.0},
    "enth": {"extraversion": 0.6, "agreeableness": 0.4},
    "warm": {"agreeableness": 1.0},
    "blunt": {"agreeableness": -1.0},
    "tease": {"agreeableness": -0.6, "extraversion": 0.6, "openness": 0.3, "conscientiousness": -0.2},
    "hedge": {"neuroticism": 0.7, "extraversion": -0.4},
    "worry": {"neuroticism": 1.0},
    "calm": {"neuroticism": -1.0},
    "plan": {"conscientiousness": 1.0},
    "loose": {"conscientiousness": -1.0},
    "novel": {"openness": 1.0},
    "routine": {"openness": -1.0},
    "formal": {"conscientiousness": 0.5, "extraversion": -0.5},
}


@dataclass(frozen=True)
class StyleConfig:
    """Weights of the style functions.

    Attributes:
        weights: marker -> {trait: weight} (see :data:`DEFAULT_WEIGHTS` and the module's table of sources).
        verbosity: trait -> weight of the share of optional speech acts said.
        name_use: trait -> weight of the chance of addressing the person by name once.
        tease_floor: Below this rate the robot never teases (a jab needs a playful character).
    """

    weights: dict = field(default_factory=lambda: {k: dict(v) for k, v in DEFAULT_WEIGHTS.items()})
    verbosity: dict = field(default_factory=lambda: {"extraversion": 0.8, "agreeableness": 0.3})
    name_use: dict = field(default_factory=lambda: {"extraversion": 0.5, "agreeableness": 0.5})
    tease_floor: float = 0.55


def _clip(x: float) -> float:
    return max(0.0, min(1.0, x))


def _rate(weights: dict[str, float], centred: dict[str, float]) -> float:
    return _clip(0.5 + 0.5 * sum(w * centred[t] for t, w in weights.items()))


@dataclass(frozen=True)
class Style:
    """Target rates of the markers (each in [0, 1]) and the two count parameters.

    Attributes:
        rates: marker -> target rate (share of candidate speeches that carry it).
        verbosity: Share of the optional speech acts said (0: the required ones only).
        name_use: Chance of addressing the person by name (once).
        teases: Whether the robot may tease at all (``rates["tease"]`` above the floor).
        levels: The trait levels it came from (unit scale).
    """

    rates: dict
    verbosity: float
    name_use: float
    teases: bool
    levels: dict

    def to_dict(self) -> dict:
        return {"rates": {k: round(v, 3) for k, v in self.rates.items()}, "verbosity": round(self.verbosity, 3),
                "name_use": round(self.name_use, 3), "teases": self.teases}


def style_for(levels: dict[str, float] | None, config: StyleConfig | None = None) -> Style:
    """The style of a personality.

    Args:
        levels: trait -> level on the unit scale (all five traits; None: every trait Medium, the neutral profile).
        config: Weights (default :class:`StyleConfig`).

    Raises:
        ValueError: a trait is missing or a level is outside [0, 1] (names the trait and the allowed range).
    """
    config = config or StyleConfig()
    levels = dict(levels) if levels is not None else {t: 0.5 for t in TRAITS}
    for t in TRAITS:
        if t not in levels:
            raise ValueError(f"style_for: trait {t!r} missing; required: {', '.join(TRAITS)}")
        v = levels[t]
        if not isinstance(v, (int, float)) or not 0.0 <= float(v) <= 1.0:
            raise ValueError(f"style_for: trait {t!r} must be a level in [0, 1], got {v!r}")
    centred = {t: 2.0 * float(levels[t]) - 1.0 for t in TRAITS}
    rates = {m: _rate(config.weights[m], centred) for m in MARKERS}
    return Style(rates=rates, verbosity=_rate(config.verbosity, centred), name_use=_rate(config.name_use, centred),
                 teases=rates["tease"] >= config.tease_floor, levels={t: float(levels[t]) for t in TRAITS})


def marker_weight(rate: float, floor: float = 0.1) -> float:
    """How much a marker's presence matters: by how far its rate lies from 0.5 (a Medium trait leaves its markers
    free; an extreme one fixes them), never below ``floor``."""
    return max(floor, 2.0 * abs(rate - 0.5))


def style_distance(markers: dict[str, float], style: Style) -> float:
    """How far a candidate's markers (marker -> presence in [0, 1]) lie from the style's rates: the squared
    differences over every marker, each weighted by :func:`marker_weight` (0: a perfect fit). A marker the
    candidate lacks counts as 0."""
    return sum(marker_weight(r) * (min(1.0, markers.get(m, 0.0)) - r) ** 2 for m, r in style.rates.items())


def wording_fit(markers, style: Style) -> float:
    """How much the style favours a wording with these markers: the sum of ``rate - 0.5`` over them (positive:
    the wording says what this character would; 0 for a wording with no marker)."""
    return sum(style.rates.get(m, 0.5) - 0.5 for m in markers)
