"""Big Five levels as typed data, the character profile, and the stored characters (``data/personalities/``).

The paper's ordinal scale has five levels, mapped exactly onto [0, 1]:
Low 0, Medium-low 0.25, Medium 0.5, Medium-high 0.75, High 1.
"""

from __future__ import annotations

import re
from enum import Enum
from pathlib import Path
from typing import Annotated, Any

import yaml
from pydantic import BaseModel, ConfigDict, Field, StringConstraints, field_validator

from robochar import DATA_DIR
from robochar.util import yamlio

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
