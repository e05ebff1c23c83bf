"""Objects a story adds to the kitchen: their fields, their geometry, and whether the gripper can take them.

A scenario file's ``objects:`` section declares them (format in ``data/scenarios/README.md``); its
``argument_values:`` section adds them to the action arguments that may be extended (e.g. which drinks exist). Both
the character's action space (:mod:`robochar.actions`) and the arm (:mod:`robochar.sim`) extend the built-in kitchen
of ``data/action_space.yaml`` with them through :func:`extend_objects` and :func:`extend_argument_types`, for that
story only. This module is plain Python (no MuJoCo): the scene builder turns a :class:`StoryObject` into bodies.

Units: metres, kilograms. Sizes are *full* extents (not MuJoCo's half sizes).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

#: Kinds of story objects (the built-in doorway is a `region`, which a story cannot add).
KINDS = ("container", "drink", "food", "item", "tool", "fixture")
#: Primitive shapes and the length of `size` each takes: box (x, y, z), cylinder (diameter, height), sphere (diameter).
SHAPE_SIZES = {"box": 3, "cylinder": 2, "sphere": 1}
#: Built-in bodies a story object may copy as its shape (free, graspable bodies of the kitchen).
BUILTIN_SHAPES = ("teapot", "kettle", "cup", "glass", "jasmine_tea", "sparkling_juice", "plate", "steak",
                  "ice_cream_bowl", "snack_box", "energy_bar")
#: Widest object the fingers close on (m): 2 x (0.09 m finger travel - 0.015 m clearance to open around it).
MAX_GRASP_WIDTH = 0.15
#: Narrowest object the fingers hold (m): the fingers close 6 mm inside each side and stop at 4 mm from the centre.
MIN_GRASP_WIDTH = 0.02
#: Heaviest object the arm carries (kg); lightest (kg) the physics keeps stable.
MAX_PAYLOAD_KG = 1.0
MIN_MASS_KG = 0.01
#: Tallest graspable object (m): taller ones hit the wrist when carried and tip when slid.
MAX_GRASP_HEIGHT = 0.3
#: Largest footprint (m, the longer horizontal side) of any story object on the counter.
MAX_FOOTPRINT = 0.4
#: Density (kg/m^3) of an object declared without a mass.
DEFAULT_DENSITY = 400.0
#: Fields a scenario may set on a built-in object (its description for that story).
BUILTIN_OVERRIDES = ("description",)


class StoryObject(BaseModel):
    """One object a story adds to the kitchen.

    Attributes:
        kind: One of KINDS.
        graspable: Whether the arm may pick it up (checked against the gripper's width, the payload and the height).
        shape: box, cylinder, sphere, or the name of a built-in body to copy (BUILTIN_SHAPES).
        size: Full extents (m): box [x, y, z], cylinder [diameter, height], sphere [diameter]; not for a built-in shape.
        colour: RGB or RGBA in [0, 1] (default: a neutral grey; a built-in shape keeps its colours unless given).
        mass: kg (default: from DEFAULT_DENSITY and the volume; a built-in shape keeps its own).
        description: Neutral words for the object (a story's facts about it, e.g. whose favourite, go in the profile).
        vessel: For a drink: the object it is poured from (default: the drink itself, e.g. a bottle).
    """

    model_config = ConfigDict(extra="forbid", frozen=True)
    kind: Literal["container", "drink", "food", "item", "tool", "fixture"]
    graspable: bool
    shape: str
    size: list[float] | None = None
    colour: list[float] | None = None
    mass: float | None = Field(default=None, gt=0.0)
    description: str = Field(min_length=1)
    vessel: str | None = None

    @field_validator("shape")
    @classmethod
    def _shape(cls, v: str) -> str:
        if v not in SHAPE_SIZES and v not in BUILTIN_SHAPES:
            raise ValueError(f"unknown shape {v!r}; allowed: {', '.join(SHAPE_SIZES)} or a built-in body: "
                             f"{', '.join(BUILTIN_SHAPES)}")
        return v

    @field_validator("colour")
    @classmethod
    def _colour(cls, v: list[float] | None) -> list[float] | None:
        if v is not None and (len(v) not in (3, 4) or not all(0.0 <= c <= 1.0 for c in v)):
            raise ValueError(f"colour must be [r, g, b] or [r, g, b, a] with each value in [0, 1], got {v!r}")
        return v

    @model_validator(mode="after")
    def _size_and_grip(self) -> "StoryObject":
        if self.shape in SHAPE_SIZES:
            n = SHAPE_SIZES[self.shape]
            if self.size is None or len(self.size) != n or not all(s > 0 for s in self.size):
                names = {"box": "[x, y, z]", "cylinder": "[diameter, height]", "sphere": "[diameter]"}[self.shape]
                raise ValueError(f"field 'size': a {self.shape} needs size {names}: {n} positive full extent(s) in "
                                 f"metres, got {self.size!r}")
            if self.footprint > MAX_FOOTPRINT:
                raise ValueError(f"field 'size': {self.footprint:.2f} m across does not fit on the counter "
                                 f"(at most {MAX_FOOTPRINT} m)")
            if self.mass is not None and self.mass < MIN_MASS_KG:
                raise ValueError(f"field 'mass': {self.mass} kg is lighter than {MIN_MASS_KG} kg")
        elif self.size is not None:
            raise ValueError(f"field 'size': shape {self.shape!r} is a built-in body with its own size; drop 'size' "
                             f"or use box, cylinder or sphere")
        if self.vessel is not None and self.kind != "drink":
            raise ValueError(f"field 'vessel': only a drink has a vessel (kind is {self.kind!r})")
        reason = self.grip_problem()
        if self.graspable and reason:
            raise ValueError(f"field 'graspable': the gripper cannot take it: {reason}; declare graspable: false or "
                             f"change the object")
        return self

    # --- geometry (primitive shapes; a built-in shape's numbers come from the scene) -----------------------------
    @property
    def extents(self) -> tuple[float, float, float]:
        """(narrow horizontal side, wide horizontal side, height) (m). The body's y axis is the narrow side."""
        s = self.size or [0.0]
        if self.shape == "box":
            return min(s[0], s[1]), max(s[0], s[1]), s[2]
        if self.shape == "cylinder":
            return s[0], s[0], s[1]
        return s[0], s[0], s[0]

    @property
    def footprint(self) -> float:
        """Longest horizontal extent (m)."""
        return self.extents[1]

    @property
    def volume(self) -> float:
        """m^3."""
        a, b, h = self.extents
        return {"box": a * b * h, "cylinder": math.pi * a * a * h / 4, "sphere": math.pi * a ** 3 / 6}[self.shape]

    @property
    def resolved_mass(self) -> float:
        """kg: the declared mass or DEFAULT_DENSITY x volume."""
        return self.mass if self.mass is not None else DEFAULT_DENSITY * self.volume

    def grip_problem(self) -> str:
        """Why the gripper cannot take this object ('' when it can): too wide, too narrow, too heavy or too tall."""
        if self.shape not in SHAPE_SIZES:
            return "" if self.mass is None or self.mass <= MAX_PAYLOAD_KG else \
                f"{self.mass:.2f} kg is heavier than the arm's payload of {MAX_PAYLOAD_KG} kg"
        width, _, height = self.extents
        if width > MAX_GRASP_WIDTH:
            return f"{width:.3f} m wide at its narrowest, wider than the {MAX_GRASP_WIDTH} m the gripper opens to"
        if width < MIN_GRASP_WIDTH:
            return f"{width:.3f} m wide, narrower than the {MIN_GRASP_WIDTH} m the fingers can hold"
        if self.resolved_mass > MAX_PAYLOAD_KG:
            return f"{self.resolved_mass:.2f} kg is heavier than the arm's payload of {MAX_PAYLOAD_KG} kg"
        if height > MAX_GRASP_HEIGHT:
            return f"{height:.2f} m tall, taller than the {MAX_GRASP_HEIGHT} m the arm carries"
        return ""

    def entry(self) -> dict[str, Any]:
        """The object as an action-space ``objects`` entry (kind, graspable, description, vessel, story shape)."""
        return {"kind": self.kind, "graspable": self.graspable, "description": self.description,
                **({"vessel": self.vessel} if self.vessel else {}), "story": self.model_dump()}


def extend_objects(builtin: Mapping[str, dict], story: Mapping[str, Any]) -> dict[str, dict]:
    """The built-in objects plus a story's (StoryObject, or a description override of a built-in object).

    Args:
        builtin: ``data/action_space.yaml``'s objects.
        story: Name -> StoryObject for new objects, or -> {"description": ...} for a built-in one.

    Returns:
        A new name -> entry mapping (built-in entries first); a story object's entry holds its shape under "story".

    Raises:
        ValueError: a built-in object given other fields than BUILTIN_OVERRIDES, or a vessel that is not an object.
    """
    out = {k: dict(v) for k, v in builtin.items()}
    for name, obj in story.items():
        if isinstance(obj, StoryObject):
            if name in builtin:
                raise ValueError(f"object {name!r} is built in; a story may only set {list(BUILTIN_OVERRIDES)} on it")
            out[name] = obj.entry()
            continue
        extra = sorted(set(obj) - set(BUILTIN_OVERRIDES))
        if name not in builtin or extra:
            raise ValueError(f"object {name!r}: fields {extra} are only for new objects; a built-in object takes "
                             f"{list(BUILTIN_OVERRIDES)}")
        out[name] = {**out[name], **obj}
    for name, entry in out.items():
        vessel = entry.get("vessel")
        if vessel is not None and (vessel not in out or not out[vessel].get("graspable")):
            raise ValueError(f"object {name!r}: vessel {vessel!r} is not a graspable object; allowed: "
                             f"{sorted(n for n, e in out.items() if e.get('graspable'))}")
    return out


def extendable_types(argument_types: Mapping[str, Any]) -> dict[str, dict]:
    """Argument types a story may add values to: name -> the fields a new value's object must match."""
    return {n: dict(t.get("extend") or {}) for n, t in argument_types.items() if isinstance(t, dict) and "values" in t}


def extend_argument_types(argument_types: Mapping[str, Any], objects: Mapping[str, dict],
                          values: Mapping[str, list]) -> dict[str, Any]:
    """The argument types with a story's extra values (closed lists are returned as lists).

    Raises:
        ValueError: a type that cannot be extended, or a value that is not an object matching the type's fields.
    """
    extendable = extendable_types(argument_types)
    out = {n: (list(t["values"]) if isinstance(t, dict) and "values" in t else t) for n, t in argument_types.items()}
    for type_name, new in values.items():
        if type_name not in extendable:
            raise ValueError(f"argument type {type_name!r} cannot be extended; allowed: {sorted(extendable)}")
        fields = extendable[type_name]
        for i, value in enumerate(new):
            meta = objects.get(value)
            if meta is None or not all(meta.get(k) == v for k, v in fields.items()):
                ok = sorted(o for o, m in objects.items() if all(m.get(k) == v for k, v in fields.items()))
                raise ValueError(f"{type_name}[{i}]: {value!r} is not an object with {fields}; allowed: {ok}")
            if value not in out[type_name]:
                out[type_name].append(value)
    return out


def why_not_allowed(objects: Mapping[str, dict], value: Any, scene: list[str] | None = None) -> str:
    """A reason an object-valued argument was refused ('' when the value is not an object)."""
    if not isinstance(value, str) or value not in objects:
        return ""
    meta = objects[value]
    if scene is not None and value not in scene:
        return f"{value!r} is not in the scene"
    if scene is not None and meta.get("vessel", value) not in scene:
        return f"{value!r} is poured from {meta['vessel']!r}, which is not in the scene"
    if not meta.get("graspable"):
        story = meta.get("story")
        problem = StoryObject.model_construct(**story).grip_problem() if story else ""
        return f"{value!r} cannot be grasped" + (f" ({problem})" if problem else " (graspable: false)")
    return f"{value!r} is not one of this argument's values"
