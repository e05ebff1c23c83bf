"""The scenario file's schema: the story, the person's hidden profile and the turns, each field validated.

The models check names against a validation context (the action space's objects and actions, the story's objects)
that :func:`robochar.experiments.world.scenarios.load_scenario_file` passes; without one, names are not checked.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, ValidationInfo, field_validator, model_validator

from robochar.util.clock import SimTime
from robochar.actions.objects import BUILTIN_OVERRIDES, StoryObject, extend_argument_types, extend_objects
from robochar.percept import Percept
from robochar.experiments.world.keywords import normalise_text

SUPPORTED_VERSIONS = (1,)

#: Names a story object may not take (the named places on the counter).
RESERVED_NAMES = ("counter_front", "counter_side")


def _story_objects(raw: Any, info: ValidationInfo) -> dict[str, Any]:
    """Validate the ``objects`` section: new objects are StoryObjects, built-in ones take only a description."""
    if raw is None:
        return {}
    if not isinstance(raw, dict):
        raise ValueError("must be a mapping of object name -> fields (see data/scenarios/README.md)")
    builtin = (info.context or {}).get("builtin_objects") or {}
    out: dict[str, Any] = {}
    for name, fields in raw.items():
        if not isinstance(name, str) or not re.fullmatch(r"[a-z][a-z0-9_]*", name) or name in RESERVED_NAMES:
            raise ValueError(f"object name {name!r} must be lower_snake_case and not one of {list(RESERVED_NAMES)}")
        if not isinstance(fields, dict):
            raise ValueError(f"object {name!r}: must be a mapping of fields")
        if name in builtin:
            extra = sorted(set(fields) - set(BUILTIN_OVERRIDES))
            if extra:
                raise ValueError(f"object {name!r} is built in; field(s) {extra} cannot be set on it; allowed: "
                                 f"{', '.join(BUILTIN_OVERRIDES)} (declare a new object under another name)")
            desc = fields.get("description")
            if not isinstance(desc, str) or not desc.strip():
                raise ValueError(f"object {name!r}: field 'description' must be a non-empty text")
            out[name] = {"description": normalise_text(desc)}
            continue
        try:
            out[name] = StoryObject.model_validate(fields)
        except ValidationError as exc:
            problems = []
            for e in exc.errors():
                where = ".".join(str(p) for p in e["loc"])
                msg = e["msg"].removeprefix("Value error, ")
                if e["type"] == "extra_forbidden":
                    msg = f"unknown field; allowed: {', '.join(StoryObject.model_fields)}"
                elif e["type"] == "missing":
                    msg = "missing required field"
                elif e["type"] == "literal_error":
                    msg = f"{msg} (got {e.get('input')!r})"
                problems.append(f"field {where!r}: {msg}" if where else msg)
            raise ValueError(f"object {name!r}: " + "; ".join(problems)) from None
    extend_objects(builtin, out)  # a drink's vessel must be a graspable object (raises naming the object)
    return out


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


def _check_objects(names: list[str], info: ValidationInfo) -> list[str]:
    allowed = (info.context or {}).get("objects")
    if allowed is None:
        return names
    for i, name in enumerate(names):
        if name not in allowed:
            raise ValueError(f"unknown object {name!r} at position {i}; allowed: {', '.join(sorted(allowed))}")
    return names


class TimeSpec(_Strict):
    """Simulated time of a scenario: ``day`` >= 1, ``hour`` in [0, 24)."""

    day: int = Field(ge=1)
    hour: float = Field(ge=0.0, lt=24.0)

    def to_simtime(self) -> SimTime:
        return SimTime(day=self.day, hour=self.hour)


class NeededFact(_Strict):
    """A fact of the story a good answer uses, with the keywords that show it in the speech or the action.

    ``sources`` names where the story states the fact: seed memory ids and/or ``background``. A keyword of the fact
    must not occur in any other seed memory, in the background (unless the background is a source) or in any of the
    person's utterances and cues (``tests/test_judge_gold.py``), so a hit is evidence of this fact and nothing else.
    """

    fact: str = Field(min_length=1)
    keywords: list[str] = Field(min_length=1)
    sources: list[str] = Field(default_factory=list)


def _check_specs(specs: list[str], info: ValidationInfo) -> list[str]:
    """``action`` / ``action:object`` specs checked against the action space and the story's objects."""
    ctx = info.context or {}
    actions, objects = ctx.get("actions"), ctx.get("objects")
    for i, spec in enumerate(specs):
        name, _, obj = spec.partition(":")
        if actions is not None and name not in actions:
            raise ValueError(f"unknown action {name!r} in {spec!r} at position {i}; "
                             f"allowed: {', '.join(sorted(actions))}")
        if obj and objects is not None and obj not in objects:
            raise ValueError(f"unknown object {obj!r} in {spec!r} at position {i}; "
                             f"allowed: {', '.join(sorted(objects))}")
    return specs


class Gold(_Strict):
    """Gold labels of one scenario (what the person really feels and means)."""

    emotion: str = Field(min_length=1)
    emotion_keywords: list[str] = Field(min_length=1)
    valence: float = Field(ge=-1.0, le=1.0)  # her valence on arrival, before the robot answers
    arousal: float = Field(ge=0.0, le=1.0)
    literal_meaning: str = Field(min_length=1)
    intended_meaning: str = Field(min_length=1)
    meaning_keywords: list[str] = Field(min_length=1)
    misreading_keywords: list[str] = Field(default_factory=list)
    needed_facts: list[NeededFact] = Field(default_factory=list)
    sarcasm: bool = False  # the words say the opposite of what is meant (as in data/perception/appendix_cues.yaml)
    # The explicit request in her words as an ``action`` or ``action:object`` spec ("pour:milk"), or None. What
    # answers it well is the scenario's ``human.helpful_actions`` (the request itself, or the alternative her own rule
    # or health asks for).
    request: str | None = None

    @field_validator("literal_meaning", "intended_meaning", "emotion")
    @classmethod
    def _norm(cls, v: str) -> str:
        return normalise_text(v)

    @field_validator("request")
    @classmethod
    def _known_request(cls, v: str | None, info: ValidationInfo) -> str | None:
        if v is not None:
            _check_specs([v], info)
        return v


class ActionRef(_Strict):
    """An action of the action space with its arguments."""

    name: str
    args: dict[str, Any] = Field(default_factory=dict)

    @field_validator("name")
    @classmethod
    def _known_action(cls, v: str, info: ValidationInfo) -> str:
        allowed = (info.context or {}).get("actions")
        if allowed is not None and v not in allowed:
            raise ValueError(f"unknown action {v!r}; allowed: {', '.join(sorted(allowed))}")
        return v


class ScenarioHumanNeeds(_Strict):
    """What the person needs in this scenario (hidden from the robot).

    ``helpful_actions`` are ``action`` or ``action:object`` specs; an ``action:object`` spec matches when the action
    has that object (or drink) among its arguments. ``needed_objects`` are objects she needs this turn, handed to
    her or named in the robot's speech (e.g. the student ID she forgot once). ``misread`` are words that show her the
    robot took her the wrong way this turn (she knows what she meant). Every keyword list is written from her
    profile and the story, never from published answers (``tests/test_human.py`` checks the reference answers).
    """

    needs: str = Field(min_length=1)
    helpful_actions: list[str] = Field(default_factory=list)
    helpful: list[str] = Field(default_factory=list)  # extra helpful keywords for this scenario
    annoying: list[str] = Field(default_factory=list)  # extra annoying keywords for this scenario
    misread: list[str] = Field(default_factory=list)  # words that show the robot misread her this turn
    needed_objects: list[str] = Field(default_factory=list)  # objects she needs handed over or named this turn

    @field_validator("needed_objects")
    @classmethod
    def _needed(cls, v: list[str], info: ValidationInfo) -> list[str]:
        return _check_objects(v, info)

    @field_validator("helpful_actions")
    @classmethod
    def _known_specs(cls, specs: list[str], info: ValidationInfo) -> list[str]:
        return _check_specs(specs, info)


class ReferenceAnswer(_Strict):
    """A published robot answer and the person's reaction to it (e.g. the paper's appendix)."""

    robot: str
    action: ActionRef
    action_text: str = ""
    thought: str = ""
    speech: str = ""
    reaction_cues: str = ""
    reaction: str = ""
    direction: Literal["better", "same", "worse"]

    @field_validator("action_text", "thought", "speech", "reaction_cues", "reaction")
    @classmethod
    def _norm(cls, v: str) -> str:
        return normalise_text(v)


class Scenario(_Strict):
    """One interaction turn: what the person says and does, when, where, and the gold labels."""

    id: str = Field(min_length=1, pattern=r"^[A-Za-z0-9_.-]+$")
    title: str = Field(min_length=1)
    label: str = ""
    time: TimeSpec
    location: str | None = None  # defaults to the file's location
    utterance: str
    cues: str = ""
    scene_objects: list[str] | None = None  # defaults to the file's scene_objects
    gold: Gold
    human: ScenarioHumanNeeds
    reference: list[ReferenceAnswer] = Field(default_factory=list)

    @field_validator("utterance", "cues", "title", "label")
    @classmethod
    def _norm(cls, v: str) -> str:
        return normalise_text(v)

    @field_validator("scene_objects")
    @classmethod
    def _objects(cls, v: list[str] | None, info: ValidationInfo) -> list[str] | None:
        return None if v is None else _check_objects(v, info)


class HumanProfile(_Strict):
    """The simulated human's hidden profile (never shown to the robot); keyword lists as in the README."""

    name: str = Field(min_length=1)
    persona: str = Field(min_length=1)
    needs: list[str] = Field(default_factory=list)
    likes: list[str] = Field(default_factory=list)
    helpful: list[str] = Field(default_factory=list)
    annoying: list[str] = Field(default_factory=list)
    engagement: float = Field(default=0.7, ge=0.0, le=1.0)  # willingness to keep talking before the first scenario

    @field_validator("persona")
    @classmethod
    def _norm(cls, v: str) -> str:
        return normalise_text(v)


class SeedMemory(BaseModel):
    """An inline seed memory; only ``text`` is required here, the memory store validates the rest on load."""

    model_config = ConfigDict(extra="allow", frozen=True)
    text: str = Field(min_length=1)


class ScenarioFile(_Strict):
    """A whole scenario file, validated. Use :func:`load_scenario_file`, which also resolves ``seed_memories``."""

    version: int
    name: str = Field(min_length=1, pattern=r"^[A-Za-z0-9_.-]+$")
    title: str = ""
    source: str = ""
    location: str = "kitchen"
    background: str = Field(min_length=1)
    seed_memories: str | list[SeedMemory] | None = None
    objects: dict[str, Any] = Field(default_factory=dict)  # the story's own objects (and built-in descriptions)
    argument_values: dict[str, list[str]] = Field(default_factory=dict)  # e.g. {drink: [cocoa]}
    scene_objects: list[str] = Field(min_length=1)
    human: HumanProfile
    scenarios: list[Scenario] = Field(min_length=1)
    path: Path | None = None  # set by the loader

    @field_validator("version")
    @classmethod
    def _version(cls, v: int) -> int:
        if v not in SUPPORTED_VERSIONS:
            raise ValueError(f"unsupported version {v!r}; allowed: {', '.join(map(str, SUPPORTED_VERSIONS))}")
        return v

    @field_validator("background")
    @classmethod
    def _norm(cls, v: str) -> str:
        return normalise_text(v)

    @field_validator("objects", mode="before")
    @classmethod
    def _story(cls, v: Any, info: ValidationInfo) -> dict[str, Any]:
        return _story_objects(v, info)

    @field_validator("argument_values")
    @classmethod
    def _values(cls, v: dict[str, list[str]], info: ValidationInfo) -> dict[str, list[str]]:
        ctx = info.context or {}
        if not v or "argument_types" not in ctx or "objects" not in info.data:
            return v
        objects = extend_objects(ctx["builtin_objects"], info.data["objects"])
        extend_argument_types(ctx["argument_types"], objects, v)  # raises naming the type, position and value
        return v

    @field_validator("scene_objects")
    @classmethod
    def _objects(cls, v: list[str], info: ValidationInfo) -> list[str]:
        return _check_objects(v, info)

    @model_validator(mode="after")
    def _ids_and_order(self) -> "ScenarioFile":
        seen: set[str] = set()
        last: SimTime | None = None
        for i, sc in enumerate(self.scenarios):
            if sc.id in seen:
                raise ValueError(f"duplicate scenario id {sc.id!r} at position {i}")
            seen.add(sc.id)
            t = sc.time.to_simtime()
            if last is not None and t <= last:
                raise ValueError(f"scenario {sc.id!r}: time {t} is not after the previous scenario's time {last}; "
                                 f"scenarios are played in file order on one clock")
            last = t
        return self

    # --- accessors -------------------------------------------------------------------------------------------------
    @property
    def ids(self) -> list[str]:
        return [s.id for s in self.scenarios]

    def get(self, scenario_id: str) -> Scenario:
        for s in self.scenarios:
            if s.id == scenario_id:
                return s
        raise KeyError(f"no scenario {scenario_id!r} in {self.path}; allowed: {', '.join(self.ids)}")

    def select(self, ids: list[str] | None) -> list[Scenario]:
        """The scenarios to play, in file order; ``None`` or ``[]`` means all. Unknown ids raise naming the options."""
        if not ids:
            return list(self.scenarios)
        unknown = [i for i in ids if i not in self.ids]
        if unknown:
            raise ValueError(f"unknown scenario id(s) {unknown} for {self.path}; allowed: {', '.join(self.ids)}")
        return [s for s in self.scenarios if s.id in ids]

    def percept(self, scenario: Scenario) -> Percept:
        """The robot's percept of a scenario (speaker, words, cues, place, time, objects in the scene)."""
        return Percept(speaker=self.human.name, utterance=scenario.utterance, cues=scenario.cues,
                       location=scenario.location or self.location, time=scenario.time.to_simtime(),
                       scene_objects=list(scenario.scene_objects or self.scene_objects))

    def action_space(self):
        """The character's action space: ``data/action_space.yaml`` plus this story's objects and argument values."""
        from robochar.actions import load_action_space

        return load_action_space().extended(self.objects, self.argument_values)

    def make_arm(self, seed: int = 0, **kwargs: Any):
        """The simulated arm for this story: the built-in kitchen with the objects of every scenario, the story's
        objects added at free places drawn from `seed` (kwargs go to :class:`robochar.sim.KitchenArm`)."""
        from robochar.sim import KitchenArm
        from robochar.sim.action_space import load_arm_action_space

        space = load_arm_action_space().extended(self.objects, self.argument_values)
        return KitchenArm(seed=seed, objects=self.all_scene_objects(), person=self.human.name, action_space=space,
                          **kwargs)

    def all_scene_objects(self) -> list[str]:
        """Every object present in some scenario, in first-seen order (the arm's scene for the whole run)."""
        names = list(self.scene_objects)
        for sc in self.scenarios:
            names += [o for o in sc.scene_objects or [] if o not in names]
        return names

    def seed_memory_path(self) -> Path | None:
        """The seed memory file, resolved relative to the scenario file (``None`` if inline or absent)."""
        if isinstance(self.seed_memories, str):
            base = self.path.parent if self.path else Path.cwd()
            return (base / self.seed_memories).resolve()
        return None
