"""Big Five personality as typed data, the Table I characters, and LLM generation of character profiles.

The paper's ordinal scale has five levels, mapped exactly onto [0, 1]:
Low 0, Medium-low 0.25, Medium 0.5, Medium-high 0.75, High 1.

A profile is generated in the paper's three ways, always through :class:`robochar.llm.StructuredLLM` with tight
schemas (closed choices as enums, bounded text), so even the embedded 135M model returns valid profiles:
:func:`generate_profile_from_traits` (levels + optional extra words), :func:`generate_profile_from_description`
(the LLM infers the levels), :func:`generate_random_profile` (levels drawn from a seeded RNG, then described).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from enum import Enum
from functools import lru_cache
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
import yaml
from langchain_core.messages import HumanMessage, SystemMessage
from pydantic import BaseModel, ConfigDict, Field, StringConstraints, create_model, field_validator

from robochar import DATA_DIR
from robochar.util import yamlio
from robochar.prompts import read, render

__all__ = [
    "TRAITS", "Level", "BigFive", "CharacterProfile", "GenerationConfig", "PERSONALITY_DIR",
    "available_personalities", "load_personality", "save_profile", "neutral_profile",
    "generate_profile_from_traits", "generate_profile_from_description", "generate_random_profile",
    "random_traits", "level_hints", "lexicon_levels", "trait_markers", "marker_choices", "profile_text_schema", "inferred_traits_schema",
]

#: The Big Five traits, in the paper's order (Table I writes "Consciousness" for conscientiousness).
TRAITS = ("openness", "conscientiousness", "extraversion", "agreeableness", "neuroticism")
#: Folder of the stored characters (one YAML file per character, file name = lower-case name).
PERSONALITY_DIR = DATA_DIR / "personalities"


class Level(str, Enum):
    """One of the paper's five ordinal trait levels."""

    LOW = "Low"
    MEDIUM_LOW = "Medium-low"
    MEDIUM = "Medium"
    MEDIUM_HIGH = "Medium-high"
    HIGH = "High"

    @property
    def unit(self) -> float:
        """The level on [0, 1]: Low 0, Medium-low 0.25, Medium 0.5, Medium-high 0.75, High 1."""
        return _UNIT[self]

    @classmethod
    def allowed(cls) -> str:
        """The allowed level names, comma separated (for error messages)."""
        return ", ".join(level.value for level in cls)

    @classmethod
    def parse(cls, value: Any, trait: str = "level") -> Level:
        """Read a level, case-insensitively.

        Accepted: the five names with any case and with space, underscore or hyphen between the words
        (``"medium high"``, ``"MEDIUM_HIGH"``), the reversed forms ``"low-medium"``/``"high-medium"`` (the paper's
        appendix writes "low-medium"), a :class:`Level`, or a number exactly on the scale (0, 0.25, 0.5, 0.75, 1).

        Args:
            value: The level to read.
            trait: Trait name for the error message.

        Raises:
            ValueError: Not a level; the message names the trait and lists the allowed levels.
        """
        if isinstance(value, Level):
            return value
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            return cls.from_unit(float(value), trait)
        if isinstance(value, str):
            key = re.sub(r"[\s_-]+", "-", value.strip().lower())
            if key in _BY_KEY:
                return _BY_KEY[key]
        raise ValueError(f"{trait}: level {value!r} is not allowed; allowed levels: {cls.allowed()}")

    @classmethod
    def from_unit(cls, value: float, trait: str = "level") -> Level:
        """The level whose unit value is exactly ``value`` (one of 0, 0.25, 0.5, 0.75, 1)."""
        for level, unit in _UNIT.items():
            if abs(unit - value) < 1e-9:
                return level
        raise ValueError(f"{trait}: value {value!r} is not on the scale; allowed: 0, 0.25, 0.5, 0.75, 1 "
                         f"({cls.allowed()})")


_UNIT = {Level.LOW: 0.0, Level.MEDIUM_LOW: 0.25, Level.MEDIUM: 0.5, Level.MEDIUM_HIGH: 0.75, Level.HIGH: 1.0}
_BY_KEY = {level.value.lower(): level for level in Level} | {"low-medium": Level.MEDIUM_LOW,
                                                            "high-medium": Level.MEDIUM_HIGH}


class BigFive(BaseModel):
    """Levels of the five traits."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    openness: Level
    conscientiousness: Level
    extraversion: Level
    agreeableness: Level
    neuroticism: Level

    @field_validator(*TRAITS, mode="before")
    @classmethod
    def _parse_level(cls, value: Any, info) -> Level:
        return Level.parse(value, trait=info.field_name)

    def as_unit(self) -> dict[str, float]:
        """Each trait on [0, 1], e.g. ``{"openness": 1.0, ...}``."""
        return {trait: getattr(self, trait).unit for trait in TRAITS}

    def as_labels(self) -> dict[str, str]:
        """Each trait's level name, e.g. ``{"openness": "High", ...}``."""
        return {trait: getattr(self, trait).value for trait in TRAITS}

    @classmethod
    def uniform(cls, level: Level | str = Level.MEDIUM) -> BigFive:
        """All five traits at one level."""
        return cls(**{trait: level for trait in TRAITS})


Word = Annotated[str, StringConstraints(strip_whitespace=True, min_length=1, max_length=30)]


class CharacterProfile(BaseModel):
    """A robot character: name, Big Five levels, extra words and how the personality shows.

    ``trait_behaviours`` is either empty (the neutral profile) or has one entry per trait.
    """

    model_config = ConfigDict(extra="forbid")

    name: Annotated[str, StringConstraints(strip_whitespace=True, min_length=1, max_length=40)]
    traits: BigFive
    extra_specification: list[Word] = Field(default_factory=list, max_length=8)
    description: str = Field(default="", max_length=800)
    speaking_style: str = Field(default="", max_length=400)
    trait_behaviours: dict[str, Annotated[str, StringConstraints(max_length=300)]] = Field(default_factory=dict)
    source: str = Field(default="", max_length=500, description="Where the profile comes from (table, generator).")

    @field_validator("trait_behaviours")
    @classmethod
    def _check_behaviour_keys(cls, value: dict[str, str]) -> dict[str, str]:
        unknown = sorted(set(value) - set(TRAITS))
        if unknown:
            raise ValueError(f"trait_behaviours: unknown trait(s) {unknown}; allowed: {', '.join(TRAITS)}")
        missing = [trait for trait in TRAITS if trait not in value]
        if value and missing:
            raise ValueError(f"trait_behaviours: missing trait(s) {missing}; give all of {', '.join(TRAITS)} or none")
        return {trait: value[trait] for trait in TRAITS if trait in value}

    def to_prompt(self) -> str:
        """A compact text of the profile for other stages' prompts."""
        lines = [f"Name: {self.name}",
                 "Big Five: " + ", ".join(f"{t} {lvl}" for t, lvl in self.traits.as_labels().items())]
        if self.extra_specification:
            lines.append("Extra specification: " + ", ".join(self.extra_specification))
        if self.description:
            lines.append(f"Description: {self.description}")
        if self.speaking_style:
            lines.append(f"Speaking style: {self.speaking_style}")
        lines += [f"{trait.capitalize()}: {text}" for trait, text in self.trait_behaviours.items()]
        return "\n".join(lines)


def available_personalities(folder: Path = PERSONALITY_DIR) -> list[str]:
    """Names of the stored characters (capitalised file stems), sorted."""
    return sorted(path.stem.capitalize() for path in Path(folder).glob("*.yaml"))


def load_personality(name: str, folder: Path = PERSONALITY_DIR) -> CharacterProfile:
    """Load a stored character by name (case-insensitive) or from a YAML path.

    Args:
        name: ``"Adam"``, ``"bella"``, ``"CALEB"``..., or a path to a profile ``.yaml`` file.
        folder: Folder of the stored characters.

    Raises:
        ValueError: Unknown name (the message lists the stored names) or an invalid file (names the field).
    """
    candidate = Path(name)
    if candidate.suffix in (".yaml", ".yml") and candidate.is_file():
        path = candidate
    else:
        path = Path(folder) / f"{name.strip().lower()}.yaml"
        if not path.is_file():
            raise ValueError(f"unknown personality {name!r}; available: {', '.join(available_personalities(folder))}")
    data = yamlio.safe_load(path.read_text(encoding="utf-8"))
    if not isinstance(data, dict):
        raise ValueError(f"{path}: expected a mapping of profile fields, got {type(data).__name__}")
    return CharacterProfile.model_validate(data)


def save_profile(profile: CharacterProfile, path: str | Path) -> Path:
    """Write a profile as YAML (loadable with :func:`load_personality`); parent folders are created."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    data = profile.model_dump(mode="json")
    path.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True, width=110), encoding="utf-8")
    return path


def neutral_profile(name: str = "Neutral") -> CharacterProfile:
    """All traits Medium, no extra words, no descriptive text: the ``personality=False`` ablation."""
    return CharacterProfile(name=name, traits=BigFive.uniform(Level.MEDIUM), source="neutral (ablation)")


# ----------------------------------------------------------------------------------------------------------------
# Generation


@dataclass(frozen=True)
class GenerationConfig:
    """Length limits of generated text (they bound the reply, hence the time on the local model).

    Attributes:
        robot_role: Who the robot is, for the prompt.
        description_chars: Max characters of the description.
        style_chars: Max characters of the speaking style.
        behaviour_chars: Max characters of each trait behaviour.
        word_chars: Max characters of one extra-specification word.
        max_words: Max extra-specification words the LLM may choose.
        min_text_chars: Min characters of each generated text (no empty fields).
        use_lexicon: In description mode, let trait-marker adjectives in the text set the traits they mark (the
            small LLM misreads them); traits without markers keep the LLM's level.
    """

    robot_role: str = "a kitchen assistant robot arm that lives with its owner"
    description_chars: int = 240
    style_chars: int = 120
    behaviour_chars: int = 100
    word_chars: int = 20
    max_words: int = 3
    min_text_chars: int = 8
    use_lexicon: bool = True

    @classmethod
    def short(cls, **overrides: Any) -> GenerationConfig:
        """Short texts (CI, tests, quick notebook runs): about a third of the default decoding."""
        return cls(**({"description_chars": 100, "style_chars": 50, "behaviour_chars": 40} | overrides))


def _text(config: GenerationConfig, max_chars: int) -> Any:
    return (str, Field(min_length=config.min_text_chars, max_length=max_chars))


def _words(config: GenerationConfig, choices: list[str] | None = None) -> Any:
    """A list of 1..max_words words: a closed choice when ``choices`` is given, else short free strings."""
    if choices:
        word = Literal[tuple(choices)]
    else:
        word = Annotated[str, StringConstraints(min_length=2, max_length=config.word_chars)]
    return (list[word], Field(min_length=1, max_length=config.max_words))


def profile_text_schema(config: GenerationConfig, with_words: bool,
                        word_choices: list[str] | None = None) -> type[BaseModel]:
    """Pydantic model of the LLM's profile reply (extra words first when the LLM chooses them).

    Args:
        config: Length limits.
        with_words: The LLM also chooses the extra-specification words.
        word_choices: Closed list of words to choose from (else free short strings).
    """
    behaviours = create_model("TraitBehaviours", **{t: _text(config, config.behaviour_chars) for t in TRAITS})
    fields: dict[str, Any] = {"extra_specification": _words(config, word_choices)} if with_words else {}
    fields |= {"description": _text(config, config.description_chars),
               "speaking_style": _text(config, config.style_chars),
               "trait_behaviours": (behaviours, ...)}
    return create_model("CharacterTextWithWords" if with_words else "CharacterText", **fields)


def inferred_traits_schema(config: GenerationConfig, text: str = "") -> type[BaseModel]:
    """Pydantic model of the LLM's trait-inference reply: up to ``max_words`` words, then five closed levels.

    The words are a closed choice among the description's own words of four or more letters (when it has any).
    """
    choices = sorted({w.lower() for w in re.findall(r"[A-Za-z][a-z-]{3,}", text)} - set(TRAITS))
    return create_model("InferredTraits", extra_specification=_words(config, choices or None),
                        **{t: (Level, ...) for t in TRAITS})


def marker_choices(traits: BigFive) -> list[str]:
    """Marker adjectives that fit the levels (high-pole markers for Medium-high/High, low-pole for Low/Medium-low)."""
    words: set[str] = set()
    for trait in TRAITS:
        unit = getattr(traits, trait).unit
        if unit != 0.5:
            words |= trait_markers()[trait]["high" if unit > 0.5 else "low"]
    return sorted(w.capitalize() for w in words)


@lru_cache(maxsize=1)
def level_hints() -> dict[str, dict[str, str]]:
    """What each trait looks like at its low, middle and high end (``prompts/personality_level_hints.txt``)."""
    table = yamlio.safe_load(read("personality_level_hints"))
    for trait in TRAITS:
        if set(table.get(trait, {})) != {"low", "medium", "high"}:
            raise ValueError(f"personality_level_hints: {trait} needs exactly the keys low, medium, high")
    return table


def _level_line(trait: str, level: Level) -> str:
    hints = level_hints()[trait]
    hint = {Level.LOW: hints["low"], Level.MEDIUM_LOW: "somewhat " + hints["low"], Level.MEDIUM: hints["medium"],
            Level.MEDIUM_HIGH: "somewhat " + hints["high"], Level.HIGH: hints["high"]}[level]
    return f"- {trait.capitalize()}: {level.value} ({hint})"


def _trait_guide() -> str:
    return "\n".join(f"- {trait.capitalize()}: Low means {hints['low']}; High means {hints['high']}."
                     for trait, hints in ((t, level_hints()[t]) for t in TRAITS))


@lru_cache(maxsize=1)
def trait_markers() -> dict[str, dict[str, frozenset[str]]]:
    """Trait-marker adjectives per trait and pole (``prompts/personality_trait_markers.txt``)."""
    table = yamlio.safe_load(read("personality_trait_markers"))
    return {trait: {pole: frozenset(table[trait][pole]) for pole in ("high", "low")} for trait in TRAITS}


def lexicon_levels(text: str) -> tuple[dict[str, Level], list[str]]:
    """Trait levels marked by adjectives in ``text``, and the marker words found (in order of appearance).

    One pole's markers only: one marker gives Medium-high/Medium-low, two or more High/Low; both poles give Medium;
    traits without markers are absent from the result.
    """
    words = re.findall(r"[a-z]+(?:-[a-z]+)*", text.lower())
    levels: dict[str, Level] = {}
    for trait, poles in trait_markers().items():
        high = sum(word in poles["high"] for word in words)
        low = sum(word in poles["low"] for word in words)
        if high and low:
            levels[trait] = Level.MEDIUM
        elif high:
            levels[trait] = Level.HIGH if high >= 2 else Level.MEDIUM_HIGH
        elif low:
            levels[trait] = Level.LOW if low >= 2 else Level.MEDIUM_LOW
    markers = set().union(*(poles["high"] | poles["low"] for poles in trait_markers().values()))
    found = list(dict.fromkeys(word for word in words if word in markers))
    return levels, found


def _tidy(text: str) -> str:
    """Strip stray leading punctuation and, if the text was cut mid-sentence, drop the unfinished tail."""
    text = " ".join(text.split()).lstrip(".,;:-–(){}[]\" ").strip()
    if text and text[-1] not in ".!?\"')":
        end = max(text.rfind(". "), text.rfind("! "), text.rfind("? "))
        if end > 0:
            text = text[: end + 1]
    return text


def _as_traits(traits: BigFive | dict[str, Any]) -> BigFive:
    return traits if isinstance(traits, BigFive) else BigFive.model_validate(dict(traits))


def _describe(llm, name: str, traits: BigFive, extra: list[str] | None, config: GenerationConfig,
              stage: str, source: str) -> CharacterProfile:
    choose_words = extra is None
    schema = profile_text_schema(config, with_words=choose_words, word_choices=marker_choices(traits) or None)
    levels = "\n".join(_level_line(trait, getattr(traits, trait)) for trait in TRAITS)
    fields = render("personality_fields_profile", name=name)
    if choose_words:
        fields = render("personality_fields_words") + fields
    prompt = render("personality_from_traits", name=name, robot_role=config.robot_role, levels=levels,
                    extra="(choose them)" if choose_words else (", ".join(extra) or "none"),
                    fields=fields)
    reply = llm.call(stage, schema, [SystemMessage(render("personality_system")), HumanMessage(prompt)])
    words = list(reply.extra_specification) if choose_words else list(extra)
    return CharacterProfile(name=name, traits=traits, extra_specification=[w.strip() for w in words if w.strip()],
                            description=_tidy(reply.description), speaking_style=_tidy(reply.speaking_style),
                            trait_behaviours={t: _tidy(getattr(reply.trait_behaviours, t)) for t in TRAITS},
                            source=source)


def generate_profile_from_traits(llm, name: str, traits: BigFive | dict[str, Any], extra: list[str] | None = None,
                                 config: GenerationConfig = GenerationConfig()) -> CharacterProfile:
    """Describe a character from given trait levels and optional extra-specification words.

    Args:
        llm: A :class:`robochar.llm.StructuredLLM`.
        name: The character's name.
        traits: A :class:`BigFive` or a dict trait -> level (names parsed as in :meth:`Level.parse`).
        extra: Extra-specification words (e.g. ``["Calm", "Structured", "Efficient"]``); ``None`` or ``[]``: none.
        config: Text length limits and the robot's role.

    Returns:
        The validated profile (traits and words exactly as given; texts written by the LLM).
    """
    return _describe(llm, name, _as_traits(traits), list(extra or []), config, "personality_from_traits",
                     "generated from trait levels")


def generate_profile_from_description(llm, name: str, text: str,
                                      config: GenerationConfig = GenerationConfig()) -> CharacterProfile:
    """Infer trait levels and extra words from a free-text description, then describe the character.

    Two LLM calls: the inference (five closed-choice levels, at most ``config.max_words`` words), then the profile.
    With ``config.use_lexicon`` trait-marker adjectives in the text override the LLM's level of the traits they
    mark (:func:`lexicon_levels`), and the marker words found become the extra specification.

    Args:
        llm: A :class:`robochar.llm.StructuredLLM`.
        name: The character's name.
        text: Free-text description, e.g. "A curious and outgoing companion willing to explore and engage".
        config: Text length limits, robot role, lexicon switch.

    Raises:
        ValueError: Empty description.
    """
    if not text.strip():
        raise ValueError("text: the description is empty")
    prompt = render("personality_infer_traits", description=text.strip(), trait_guide=_trait_guide())
    reply = llm.call("personality_infer_traits", inferred_traits_schema(config, text),
                     [SystemMessage(render("personality_system")), HumanMessage(prompt)])
    levels = {trait: getattr(reply, trait) for trait in TRAITS}
    words = [word.strip().capitalize() for word in reply.extra_specification if word.strip().lower() not in TRAITS]
    source = f"generated from description: {text.strip()[:300]}"
    if config.use_lexicon:
        marked, markers = lexicon_levels(text)
        levels |= marked
        words = list(dict.fromkeys([m.capitalize() for m in markers] + words))
        source += f" (levels from markers: {', '.join(marked) or 'none'}; others from the LLM)"
    return _describe(llm, name, BigFive(**levels), words[: config.max_words], config, "personality_from_traits",
                     source)


def random_traits(seed: int | np.random.Generator) -> BigFive:
    """Trait levels drawn uniformly from the five levels with ``numpy.random.default_rng(seed)``."""
    rng = seed if isinstance(seed, np.random.Generator) else np.random.default_rng(seed)
    levels = list(Level)
    draws = rng.integers(0, len(levels), size=len(TRAITS))
    return BigFive(**{trait: levels[int(i)] for trait, i in zip(TRAITS, draws)})


def generate_random_profile(llm, name: str, seed: int | np.random.Generator,
                            config: GenerationConfig = GenerationConfig()) -> CharacterProfile:
    """Draw trait levels from a seeded RNG, then let the LLM choose extra words and describe the character."""
    traits = random_traits(seed)
    source = f"random (seed {seed})" if not isinstance(seed, np.random.Generator) else "random (generator)"
    return _describe(llm, name, traits, None, config, "personality_random", source)
