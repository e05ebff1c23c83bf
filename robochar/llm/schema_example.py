"""The first valid value of a JSON schema: what a model that has no words of its own answers.

``$ref`` is followed, ``const`` and the first ``enum`` value are taken, a union takes its first option that is not
``null``, an object gets every property, an array its ``minItems`` items, a number the middle of its range, a
boolean ``False``. Strings come from ``string(node, name)`` (``name``: the property the string fills); by default
the shortest the schema allows, ``minLength`` characters of "x x x".

The ``structure`` backend of the month (:mod:`robochar.experiments.running.adaptation_llm`) and the scripted models of
the tests answer with it.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

__all__ = ["schema_example", "shortest_string"]


def shortest_string(node: dict[str, Any], name: str = "") -> str:
    """The shortest string ``node`` allows: ``minLength`` characters of "x x x" (empty when it has none)."""
    n = int(node.get("minLength", 0))
    return ("x " * n)[:n] if n else ""


def schema_example(node: dict[str, Any], root: dict[str, Any],
                   string: Callable[[dict[str, Any], str], str] = shortest_string, name: str = "",
                   walk: Callable[[dict[str, Any], dict[str, Any], str], Any] | None = None) -> Any:
    """The first valid value of ``node`` (a part of the schema ``root``), strings from ``string``.

    Args:
        walk: What answers the parts inside ``node`` (``walk(part, root, name)``); default this function with the
            same ``string``. A model that prefers some values passes its own method, which ends in this function.
    """
    if walk is None:
        def walk(part: dict[str, Any], root: dict[str, Any], name: str) -> Any:
            return schema_example(part, root, string, name)
    if "$ref" in node:
        target: Any = root
        for part in node["$ref"][2:].split("/"):
            target = target[part]
        return walk(target, root, name)
    if "const" in node:
        return node["const"]
    if "enum" in node:
        return node["enum"][0]
    for key in ("anyOf", "oneOf", "allOf"):
        if key in node:
            options = [o for o in node[key] if o.get("type") != "null"] or node[key]
            return walk(options[0], root, name)
    kind = node.get("type")
    if kind == "object" or "properties" in node:
        return {k: walk(v, root, k) for k, v in node.get("properties", {}).items()}
    if kind == "array":
        return [walk(node.get("items", {}), root, name) for _ in range(int(node.get("minItems", 0)))]
    if kind == "string":
        return string(node, name)
    if kind in ("integer", "number"):
        mid = (node.get("minimum", 0) + node.get("maximum", 1)) / 2
        return int(round(mid)) if kind == "integer" else mid
    return False if kind == "boolean" else None
