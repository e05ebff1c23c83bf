"""Reading ``data/action_space.yaml`` for the arm: the actions, their arguments and the values each may take.

The character pipeline has its own reader (robochar.actions); this one only needs what validating an arm command
takes, so the arm does not depend on the pipeline. Both read the same file and extend it with a story's objects and
argument values through :mod:`robochar.actions.objects`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from robochar import DATA_DIR
from robochar.util import yamlio
from robochar.actions.objects import extend_argument_types, extend_objects, why_not_allowed

ACTION_SPACE_PATH = DATA_DIR / "action_space.yaml"


@dataclass(frozen=True)
class ArmActionSpace:
    """Actions -> argument name -> (allowed values, default); objects -> fields (a story object's shape under
    "story"); the parsed file, kept so that :meth:`extended` can add a story to it."""

    objects: dict[str, dict]
    arguments: dict[str, dict[str, tuple[tuple, object]]]
    requires: dict[str, tuple[str, ...]]
    raw: dict | None = None

    @property
    def actions(self) -> tuple[str, ...]:
        return tuple(self.arguments)

    def extended(self, story_objects: dict | None = None, argument_values: dict | None = None) -> "ArmActionSpace":
        """The same file plus a story's objects (name -> StoryObject or description override) and argument values."""
        if self.raw is None:
            raise ValueError("this action space was not read from a file; use load_arm_action_space")
        return _parse(self.raw, "action space", story_objects, argument_values)

    def resolve(self, action: str, args: dict | None) -> dict:
        """Validated arguments of `action` with defaults filled in.

        Raises:
            ValueError: Unknown action, unknown argument, missing argument or a value outside the allowed ones; the
                message names it, says why an object is refused (e.g. too big for the gripper) and lists the
                allowed values.
        """
        if action not in self.arguments:
            raise ValueError(f"unknown action {action!r}; allowed actions: {sorted(self.arguments)}")
        spec = self.arguments[action]
        args = dict(args or {})
        unknown = sorted(set(args) - set(spec))
        if unknown:
            raise ValueError(f"action {action!r} has no argument(s) {unknown}; allowed arguments: {sorted(spec)}")
        resolved = {}
        for name, (allowed, default) in spec.items():
            if name not in args:
                if default is None:
                    raise ValueError(f"action {action!r} needs argument {name!r}; allowed values: {list(allowed)}")
                resolved[name] = default
                continue
            value = args[name]
            if value not in allowed:
                reason = why_not_allowed(self.objects, value)
                raise ValueError(f"action {action!r} argument {name!r} = {value!r} is not allowed"
                                 f"{f' ({reason})' if reason else ''}; allowed values: {list(allowed)}")
            resolved[name] = value
        return resolved


def _allowed_values(type_spec, objects: dict[str, dict]) -> tuple:
    if isinstance(type_spec, list):
        return tuple(type_spec)
    fields = type_spec["objects"]
    return tuple(n for n, o in objects.items() if all(o.get(k) == v for k, v in fields.items()))


def _parse(raw: dict, where: str, story_objects: dict | None = None,
           argument_values: dict | None = None) -> ArmActionSpace:
    objects = extend_objects(raw["objects"], story_objects or {})
    types = {name: _allowed_values(t, objects)
             for name, t in extend_argument_types(raw["argument_types"], objects, argument_values or {}).items()}
    arguments, requires = {}, {}
    for action, spec in raw["actions"].items():
        args = {}
        for arg, arg_spec in (spec.get("arguments") or {}).items():
            if arg_spec["type"] not in types:
                raise ValueError(f"{where}: action {action!r} argument {arg!r} has unknown type "
                                 f"{arg_spec['type']!r}; allowed types: {sorted(types)}")
            args[arg] = (types[arg_spec["type"]], arg_spec.get("default"))
        arguments[action] = args
        requires[action] = tuple(spec.get("requires") or ())
    return ArmActionSpace(objects=objects, arguments=arguments, requires=requires, raw=raw)


def load_arm_action_space(path: Path = ACTION_SPACE_PATH) -> ArmActionSpace:
    """Parse the action space file (schema at its top)."""
    return _parse(yamlio.safe_load(Path(path).read_text()), str(path))
