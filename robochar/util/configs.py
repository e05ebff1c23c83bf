"""Config dataclasses checked by pydantic: ranges and choices declared on the fields, not re-checked by hand.

:func:`config_dataclass` makes a frozen dataclass whose fields pydantic validates (``Annotated[float, Field(ge=0,
le=1)]``, ``Literal["only", "first"]``); a bad value raises :class:`ValueError` whose message names the class and
the field, says what is allowed and what was given (``MotionParams.speed must be <= 2 (got 3.0)``), as every
error in the project does. The instances are ordinary dataclasses to the rest of the code (``dataclasses.asdict``,
``replace``, hashing, equality), so resolved configs written to run folders are unchanged.

Example:
    >>> @config_dataclass
    ... class Knobs:
    ...     weight: Annotated[float, Field(ge=0.0, le=1.0)] = 0.5
    >>> Knobs(weight=2.0)
    Traceback (most recent call last):
    ValueError: Knobs.weight must be <= 1 (got 2.0)
"""

from __future__ import annotations

import functools
from typing import Any

from pydantic import ConfigDict, ValidationError
from pydantic.dataclasses import dataclass as pydantic_dataclass

_BOUNDS = {"greater_than_equal": ">= {ge}", "less_than_equal": "<= {le}", "greater_than": "> {gt}",
           "less_than": "< {lt}"}


def _message(cls_name: str, error: ValidationError) -> str:
    """One line per bad field: ``Class.field must be <what is allowed> (got <value>)``."""
    lines = []
    for e in error.errors(include_url=False):
        field = ".".join(str(p) for p in e.get("loc", ())) or "?"
        ctx = e.get("ctx") or {}
        kind = e.get("type", "")
        if kind == "value_error" and "error" in ctx:  # raised by the class's own __post_init__: its message as is
            lines.append(str(ctx["error"]))
            continue
        if kind in _BOUNDS:
            allowed = _BOUNDS[kind].format(**{k: _num(v) for k, v in ctx.items()})
        elif kind == "literal_error":  # pydantic says "'a', 'b' or 'c'"
            allowed = f"one of [{str(ctx.get('expected', '')).replace(' or ', ', ')}]"
        else:
            allowed = e.get("msg", "valid").replace("Input should be ", "")
        lines.append(f"{cls_name}.{field} must be {allowed} (got {e.get('input')!r})")
    return "; ".join(lines)


def _num(v: Any) -> str:
    return f"{v:g}" if isinstance(v, float) else str(v)


def config_dataclass(cls: type | None = None, *, frozen: bool = True):
    """Decorate a config class: a (frozen) pydantic dataclass with the project's error messages.

    Args:
        cls: The class (its fields annotated with pydantic constraints).
        frozen: Immutable instances (the default, as every config of the project).

    Returns:
        The dataclass. Its ``__post_init__``, if any, still runs after the fields are checked (for checks that
        relate two fields).
    """

    def wrap(c: type) -> type:
        dc = pydantic_dataclass(c, frozen=frozen, config=ConfigDict(arbitrary_types_allowed=True))
        init = dc.__init__

        @functools.wraps(init)
        def __init__(self, *args: Any, **kwargs: Any) -> None:
            try:
                init(self, *args, **kwargs)
            except ValidationError as err:
                raise ValueError(_message(c.__name__, err)) from None

        dc.__init__ = __init__
        return dc

    return wrap(cls) if cls is not None else wrap
