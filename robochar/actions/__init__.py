"""The action space (``data/action_space.yaml``): loading, scene-aware validation and repair, the LLM reply schema,
and the ranking of the actions offered; the motion parameters that personality and mood give an action are
:mod:`robochar.actions.motion`'s (imported from here too).

Nothing invalid reaches the arm: :meth:`ActionSpace.validate` raises :class:`ActionValidationError` naming the field
and the allowed values; :meth:`ActionSpace.repair` fixes near misses (a close action or object name, a missing
argument with a default) and otherwise returns ``None`` so the pipeline falls back to ``speak_only``.

Example:
    >>> space = load_action_space()
    >>> space.validate("brew_drink", {"drink": "jasmine_tea"}, scene=["teapot", "cup", "jasmine_tea"])
    ActionChoice(name='brew_drink', args={'drink': 'jasmine_tea'}, ...)
"""

from __future__ import annotations

import difflib
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Literal, Union

from pydantic import BaseModel, ConfigDict, Field, create_model, model_validator

from robochar import DATA_DIR
from robochar.util import yamlio
from robochar.actions.motion import MotionConfig, MotionParams, motion_params
from robochar.actions.objects import extend_argument_types, extend_objects, why_not_allowed

ACTION_SPACE_PATH = DATA_DIR / "action_space.yaml"
FALLBACK_ACTION = "speak_only"
INTENTS = ("comfort", "nourish", "celebrate", "playful", "remind", "practical", "acknowledge", "greet")


class ActionValidationError(ValueError):
    """An action, argument or object that the action space or the scene does not allow.

    Attributes:
        field: What was wrong ("action", "args.<name>", "requires").
        value: The offending value.
        allowed: The allowed values.
    """

    def __init__(self, field: str, value: Any, allowed: list, reason: str = "") -> None:
        self.field, self.value, self.allowed, self.reason = field, value, list(allowed), reason
        super().__init__(f"{field}: {value!r} is not allowed here{f' ({reason})' if reason else ''}; "
                         f"allowed: {self.allowed}")


@dataclass(frozen=True)
class ArgSpec:
    name: str
    type: str
    default: Any = None


@dataclass(frozen=True)
class ActionSpec:
    """One action: name, one-line description, typed arguments, required scene objects, intents."""

    name: str
    description: str
    arguments: dict[str, ArgSpec]
    requires: tuple[str, ...] = ()
    intents: tuple[str, ...] = ()
    paper: tuple[str, ...] = ()


@dataclass
class ActionChoice:
    """A validated action for the arm.

    Attributes:
        name: Action name from the action space.
        args: Argument name -> value, every value allowed in the scene.
        repaired: The choice was repaired (names the change in ``notes``).
        fallback_reason: Why the pipeline fell back to ``speak_only`` (None if it did not).
        notes: Repairs applied.
    """

    name: str
    args: dict[str, Any] = field(default_factory=dict)
    repaired: bool = False
    fallback_reason: str | None = None
    notes: list[str] = field(default_factory=list)

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> "ActionChoice":
        return cls(**d)


class ActionSpace:
    """The actions, objects and argument types of ``data/action_space.yaml``, optionally extended by a story.

    Args:
        data: The parsed YAML (see the schema at the top of the file).
        story_objects: A story's objects (name -> :class:`robochar.actions.objects.StoryObject`, or a description override
            of a built-in object), added to the built-in kitchen for this space only.
        argument_values: A story's extra argument values (argument type -> object names), e.g. its drinks.

    Raises:
        ValueError: The file breaks its schema (names the action and field), or the story's additions do.
    """

    def __init__(self, data: dict, story_objects: dict | None = None, argument_values: dict | None = None) -> None:
        self.version = data.get("version")
        self._data = data
        self.objects: dict[str, dict] = extend_objects(data["objects"], story_objects or {})
        self.argument_types: dict[str, Any] = extend_argument_types(data["argument_types"], self.objects,
                                                                    argument_values or {})
        self.actions: dict[str, ActionSpec] = {}
        for name, spec in data["actions"].items():
            args = {}
            for arg, a in (spec.get("arguments") or {}).items():
                if a["type"] not in self.argument_types:
                    raise ValueError(f"action {name!r}: argument {arg!r} has unknown type {a['type']!r}; "
                                     f"allowed: {sorted(self.argument_types)}")
                args[arg] = ArgSpec(arg, a["type"], a.get("default"))
            for req in spec.get("requires") or []:
                if req not in self.objects:
                    raise ValueError(f"action {name!r}: requires unknown object {req!r}; "
                                     f"allowed: {sorted(self.objects)}")
            bad = set(spec.get("intents") or []) - set(INTENTS)
            if bad:
                raise ValueError(f"action {name!r}: unknown intents {sorted(bad)}; allowed: {list(INTENTS)}")
            self.actions[name] = ActionSpec(name, spec["description"], args, tuple(spec.get("requires") or ()),
                                            tuple(spec.get("intents") or ()), tuple(spec.get("paper") or ()))
        if FALLBACK_ACTION not in self.actions or self.actions[FALLBACK_ACTION].arguments:
            raise ValueError(f"the action space needs a {FALLBACK_ACTION!r} action without arguments")

    def extended(self, story_objects: dict | None = None, argument_values: dict | None = None) -> "ActionSpace":
        """This space's file plus a story's objects and argument values (see the constructor)."""
        return ActionSpace(self._data, story_objects, argument_values)

    # ------------------------------------------------------------------------------------------------ scene
    def known_objects(self, scene: list[str]) -> tuple[list[str], list[str]]:
        """Split scene object names into (known, unknown)."""
        known = [o for o in dict.fromkeys(scene) if o in self.objects]
        return known, [o for o in dict.fromkeys(scene) if o not in self.objects]

    def allowed_values(self, type_name: str, scene: list[str]) -> list:
        """Values an argument of ``type_name`` may take in ``scene``: object names must be present, and so must the
        vessel a drink is poured from."""
        spec = self.argument_types[type_name]
        present = set(scene)
        if isinstance(spec, dict):
            match = spec["objects"]
            values = [o for o, meta in self.objects.items() if all(meta.get(k) == v for k, v in match.items())]
        else:
            values = list(spec)

        def here(v: Any) -> bool:
            if not (isinstance(v, str) and v in self.objects):
                return True
            return v in present and self.objects[v].get("vessel", v) in present
        return [v for v in values if here(v)]

    def available(self, scene: list[str]) -> list[str]:
        """Actions whose required objects are in the scene and whose every argument has an allowed value."""
        present = set(scene)
        out = []
        for name, spec in self.actions.items():
            if not all(r in present for r in spec.requires):
                continue
            if all(self.allowed_values(a.type, scene) for a in spec.arguments.values()):
                out.append(name)
        return out

    # ------------------------------------------------------------------------------------------------ checks
    def validate(self, name: str, args: dict | None, scene: list[str]) -> ActionChoice:
        """Check an action against the space and the scene, filling defaults.

        Raises:
            ActionValidationError: Unknown action, unmet requirement, unknown/missing argument or disallowed value.
        """
        if name not in self.actions:
            raise ActionValidationError("action", name, sorted(self.actions))
        spec = self.actions[name]
        missing = [r for r in spec.requires if r not in set(scene)]
        if missing:
            raise ActionValidationError("requires", missing, sorted(set(scene) & set(self.objects)))
        args = dict(args or {})
        extra = set(args) - set(spec.arguments)
        if extra:
            raise ActionValidationError("args", sorted(extra), sorted(spec.arguments))
        out = {}
        for arg, a in spec.arguments.items():
            allowed = self.allowed_values(a.type, scene)
            value = args.get(arg, a.default)
            if value not in allowed:
                raise ActionValidationError(f"args.{arg}", value, allowed, why_not_allowed(self.objects, value, scene))
            out[arg] = value
        return ActionChoice(name, out)

    def repair(self, name: Any, args: Any, scene: list[str]) -> ActionChoice | None:
        """Fix near misses: close action/value names, dropped unknown arguments, defaults or the only value.

        Returns:
            A valid, ``repaired`` choice, or ``None`` if it cannot be made valid.
        """
        notes: list[str] = []
        available = self.available(scene)
        original, name = name, str(name or "").strip().lower().replace(" ", "_").replace("-", "_")
        if name != original and name in available:
            notes.append(f"action {original!r} -> {name!r}")
        if name not in available:
            close = difflib.get_close_matches(name, available, n=1, cutoff=0.6)
            if not close:
                return None
            notes.append(f"action {name!r} -> {close[0]!r}")
            name = close[0]
        spec = self.actions[name]
        args = dict(args) if isinstance(args, dict) else {}
        fixed = {}
        for key in args:
            if key not in spec.arguments:
                notes.append(f"dropped unknown argument {key!r}")
        for arg, a in spec.arguments.items():
            allowed = self.allowed_values(a.type, scene)
            value = args.get(arg)
            if isinstance(value, str):
                value = value.strip().lower().replace(" ", "_").replace("-", "_")
                if value != args[arg] and value in allowed:
                    notes.append(f"args.{arg} {args[arg]!r} -> {value!r}")
            if value not in allowed:
                close = difflib.get_close_matches(str(value), [str(v) for v in allowed], n=1, cutoff=0.6)
                if value is not None and close:
                    new = allowed[[str(v) for v in allowed].index(close[0])]
                elif a.default in allowed:
                    new = a.default
                elif len(allowed) == 1:
                    new = allowed[0]
                else:
                    return None
                notes.append(f"args.{arg} {args.get(arg)!r} -> {new!r}")
                value = new
            fixed[arg] = value
        choice = self.validate(name, fixed, scene)
        choice.repaired, choice.notes = bool(notes), notes
        return choice

    # ------------------------------------------------------------------------------------------------ LLM
    def describe(self, names: list[str], scene: list[str], max_listed: int | None = None,
                 many: str = "a thing at hand") -> str:
        """Prompt lines: one per action with its argument options.

        Args:
            names: The actions, in the order to list them.
            scene: The objects in the scene (they bound the argument options).
            max_listed: An argument with more options than this is shown as ``many`` instead of the list (the reply
                schema still holds it to the options); ``None``: every option is listed.
            many: The text for such an argument.
        """
        def shown(values: list) -> str:
            return many if max_listed is not None and len(values) > max_listed else "|".join(map(str, values))

        lines = []
        for n in names:
            spec = self.actions[n]
            opts = "; ".join(f"{a}: {shown(self.allowed_values(s.type, scene))}" for a, s in spec.arguments.items())
            lines.append(f"- {n}: {spec.description}" + (f" ({opts})" if opts else ""))
        return "\n".join(lines)

    def reply_schema(self, names: list[str], scene: list[str], max_thought_chars: int = 300,
                     max_speech_chars: int = 220, speech: bool = True) -> type[BaseModel]:
        """Pydantic schema of the action reply: ``thought``, ``action`` (a union over ``names``, each with its
        argument values as enums of what the scene allows) and ``speech`` (left out with ``speech=False``: the
        structure composes it), all bounded.
        """
        if not names:
            raise ValueError("reply_schema: no actions to offer")
        models = []
        for n in names:
            spec = self.actions[n]
            fields: dict = {"name": (Literal[n], ...)}  # type: ignore[valid-type]
            for arg, a in spec.arguments.items():
                allowed = self.allowed_values(a.type, scene)
                fields[arg] = (Literal[tuple(allowed)], ...)  # type: ignore[valid-type]
            models.append(create_model(f"Action_{n}", __config__=ConfigDict(extra="forbid"), **fields))
        action_type = models[0] if len(models) == 1 else Union[tuple(models)]  # type: ignore[valid-type]
        action_field = (action_type, ...) if len(models) == 1 else (action_type, Field(discriminator="name"))
        fields = {"thought": (str, Field(min_length=min(20, max_thought_chars), max_length=max_thought_chars)),
                  "action": action_field}
        if speech:
            fields["speech"] = (str, Field(min_length=min(10, max_speech_chars), max_length=max_speech_chars))
            return create_model("ActionReply", __config__=ConfigDict(extra="forbid"), **fields)
        # Not asked for speech, a model may still volunteer it: set aside (not an error), the schema unchanged.
        return create_model("ActionReply", __config__=ConfigDict(extra="forbid"),
                            __validators__={"_speech_set_aside": model_validator(mode="before")(_set_speech_aside)},
                            **fields)


def _set_speech_aside(cls, data):
    """Drop a volunteered ``speech`` key from a reply whose schema does not ask for one."""
    if isinstance(data, dict) and "speech" in data:
        data = {k: v for k, v in data.items() if k != "speech"}
    return data


def load_action_space(path: str | Path | None = None) -> ActionSpace:
    """Load ``data/action_space.yaml`` (or ``path``)."""
    with open(path or ACTION_SPACE_PATH, encoding="utf-8") as fh:
        return ActionSpace(yamlio.safe_load(fh))


# ---------------------------------------------------------------------------------------------------- ranking
@dataclass(frozen=True)
class RankConfig:
    """How the actions offered to the LLM are ranked (intent desires from affect and traits in [0, 1]).

    Attributes:
        candidates: Actions offered (speak_only is always added).
        jitter: Uniform noise on each score from the character's seeded RNG (the paper's non-determinism).
        secondary_intent: Weight of an action's other intents after its best one.
        meal_nourish: Baseline desire to feed the person.
        greeting_desire: The desire to greet when the words are a hello or a goodbye (perception's dialogue act).
    """

    candidates: int = 5
    jitter: float = 0.05
    secondary_intent: float = 0.1
    meal_nourish: float = 0.3
    greeting_desire: float = 0.6


def intent_desires(appraisal, emotion, traits: dict[str, float], config: RankConfig = RankConfig()) -> dict[str, float]:
    """How much the character wants each intent now, from the appraisal, the emotion and traits in [0, 1].

    The emotionless ablation (``emotion`` None) uses the same formulas without their affect terms: its appraisal
    has no perceived valence (0) and there is no concern or amusement; urgency and traits still count.
    """
    hv, t = appraisal.human_valence, traits
    amusement = emotion.candidates.get("amusement", 0.0) if emotion is not None else 0.0
    concern = emotion.candidates.get("concern", 0.0) if emotion is not None else 0.0
    return {
        "comfort": max(0.0, -hv) * (0.5 + 0.5 * t["agreeableness"]) + 0.5 * concern,
        "nourish": config.meal_nourish + 0.3 * max(0.0, -hv),
        "celebrate": max(0.0, hv) * (0.6 + 0.4 * t["extraversion"]),
        "playful": 0.5 * (t["openness"] + t["extraversion"]) * (0.3 + amusement) * (1.0 - 0.5 * t["agreeableness"]),
        "remind": t["conscientiousness"] * (0.3 + appraisal.urgency),
        "practical": 0.4 * t["conscientiousness"],
        "acknowledge": 0.2,
        "greet": 0.1,
    }


def rank_actions(space: ActionSpace, scene: list[str], desires: dict[str, float], rng,
                 config: RankConfig = RankConfig()) -> list[list]:
    """The available actions scored by their best intent's desire (+ a share of the others and seeded jitter);
    the top ``config.candidates`` as [name, score], best first, with ``speak_only`` always included."""
    scored = []
    for name in space.available(scene):
        weights = sorted((desires.get(i, 0.0) for i in space.actions[name].intents), reverse=True)
        score = (weights[0] if weights else 0.0) + config.secondary_intent * sum(weights[1:])
        scored.append([name, round(score + config.jitter * float(rng.uniform()), 4)])
    scored.sort(key=lambda s: (-s[1], s[0]))
    top = scored[: config.candidates]
    if FALLBACK_ACTION not in [s[0] for s in top]:
        top.append(next(s for s in scored if s[0] == FALLBACK_ACTION))
    return top
