"""Prompt templates (``robochar/prompts/*.txt``) and the one function that renders them.

Templates use :class:`string.Template` syntax: ``$field`` or ``${field}``; a literal dollar sign is ``$$``.
Keeping every prompt in a file (never an inline string) lets researchers read, diff and edit the prompts of a study.
"""

from __future__ import annotations

import string
from functools import lru_cache
from importlib import resources

__all__ = ["read", "render", "template_fields", "template_names"]

_SUFFIX = ".txt"


@lru_cache(maxsize=None)
def _load(name: str) -> string.Template:
    return string.Template(read(name))


def read(name: str) -> str:
    """The raw text of ``robochar/prompts/<name>.txt`` (for prompt tables that are not templates)."""
    resource = resources.files(__name__).joinpath(name + _SUFFIX)
    if not resource.is_file():
        raise FileNotFoundError(
            f"prompt file {name!r} not found in robochar/prompts/; available: {', '.join(template_names())}"
        )
    return resource.read_text(encoding="utf-8")


def template_names() -> list[str]:
    """Names of the available templates (file names without ``.txt``), sorted."""
    return sorted(
        entry.name[: -len(_SUFFIX)]
        for entry in resources.files(__name__).iterdir()
        if entry.name.endswith(_SUFFIX)
    )


def template_fields(name: str) -> set[str]:
    """The ``$field`` names a template expects.

    Args:
        name: Template name, e.g. ``"personality_from_traits"``.

    Returns:
        The set of identifiers referenced by the template.
    """
    return set(_load(name).get_identifiers())


def render(name: str, /, **fields: object) -> str:
    """Render ``robochar/prompts/<name>.txt`` with ``fields``.

    Args:
        name: Template name without the ``.txt`` suffix.
        **fields: Values for the template's ``$field`` placeholders; converted with ``str``. Extra fields are ignored.

    Returns:
        The rendered prompt text.

    Raises:
        FileNotFoundError: No template of that name (the message lists the available ones).
        KeyError: A placeholder of the template has no value; the message names the template and the field.
    """
    template = _load(name)
    try:
        return template.substitute({key: str(value) for key, value in fields.items()})
    except KeyError as err:
        field = err.args[0]
        raise KeyError(f"prompt template {name!r} needs field {field!r} (given: {sorted(fields)})") from None
