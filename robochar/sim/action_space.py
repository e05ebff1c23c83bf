"""Reading ``data/action_space.yaml`` for the arm: the actions, their arguments and the values each may take.

The character pipeline has its own reader (robochar.actions); this one only needs what validating an arm command
takes, so the arm does not depend on the pipeline. Both read the same file.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import yaml

from robochar import DATA_DIR

ACTION_SPACE_PATH = DATA_DIR / "action_space.yaml"


@dataclass(frozen=True)
class ArmActionSpace:
    """Actions -> argument name -> (allowed values, default); objects -> fields."""

    objects: dict[str, dict]
    arguments: dict[str, dict[str, tuple[tuple, object]]]
    requires: dict[str, tuple[str, ...]]

    @property
    def actions(self) -> tuple[str, ...]:
        return tuple(self.arguments)

    def resolve(self, action: str, args: dict | None) -> dict:
        """Validated arguments of `action` with defaults filled in.

        Raises:
            ValueError: Unknown action, unknown argument, missing argument or a value outside the allowed ones; the
                message names it and lists the allowed values.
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
                raise ValueError(f"action {action!r} argument {name!r} = {value!r} is not allowed; "
                                 f"allowed values: {list(allowed)}")
            resolved[name] = value
        return resolved


def _allowed_values(type_spec, objects: dict[str, dict]) -> tuple:
    if isinstance(type_spec, list):
        return tuple(type_spec)
    fields = type_spec["objects"]
    return tuple(n for n, o in objects.items() if all(o.get(k) == v for k, v in fields.items()))


def load_arm_action_space(path: Path = ACTION_SPACE_PATH) -> ArmActionSpace:
    """Parse the action space file (schema at its top)."""
    raw = yaml.safe_load(Path(path).read_text())
    objects = raw["objects"]
    types = {name: _allowed_values(t, objects) for name, t in raw["argument_types"].items()}
    arguments, requires = {}, {}
    for action, spec in raw["actions"].items():
        args = {}
        for arg, arg_spec in (spec.get("arguments") or {}).items():
            if arg_spec["type"] not in types:
                raise ValueError(f"{path}: action {action!r} argument {arg!r} has unknown type "
                                 f"{arg_spec['type']!r}; allowed types: {sorted(types)}")
            args[arg] = (types[arg_spec["type"]], arg_spec.get("default"))
        arguments[action] = args
        requires[action] = tuple(spec.get("requires") or ())
    return ArmActionSpace(objects=objects, arguments=arguments, requires=requires)
