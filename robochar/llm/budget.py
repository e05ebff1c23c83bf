"""Upper bound on the length of a JSON reply, computed from its JSON schema.

A reply cut off by ``max_tokens`` is invalid JSON, so the local backend sizes ``max_tokens`` from the schema:
every string needs ``maxLength`` (or an ``enum``/``const``), every array ``maxItems``. The bound counts characters
of the compact JSON serialisation plus an allowance for whitespace between tokens; with byte-level BPE a token is
at least one character for ASCII text, so the character bound is a token bound. A margin covers escapes and
non-ASCII characters.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from typing import Any

__all__ = ["BudgetConfig", "UnboundedSchemaError", "max_json_chars", "schema_token_budget"]


class UnboundedSchemaError(ValueError):
    """A schema has a field without a length bound (string without maxLength, array without maxItems)."""


@dataclass(frozen=True)
class BudgetConfig:
    """How the reply budget is derived from the schema bound.

    Attributes:
        tokens_per_char: Tokens per character of JSON (1.0: every ASCII character its own token, the worst case).
        whitespace_per_gap: Characters of whitespace allowed between two JSON tokens (the grammar permits a few).
        margin: Multiplier on the bound (escapes, non-ASCII characters).
        extra_tokens: Tokens added after the margin (end-of-turn tokens and the like).
        number_chars: Characters allowed for a number without bounds.
    """

    tokens_per_char: float = 1.0
    whitespace_per_gap: int = 2
    margin: float = 1.25
    extra_tokens: int = 16
    number_chars: int = 24


def _resolve(node: dict[str, Any], root: dict[str, Any]) -> dict[str, Any]:
    ref = node.get("$ref")
    if ref is None:
        return node
    if not ref.startswith("#/"):
        raise UnboundedSchemaError(f"cannot resolve non-local $ref {ref!r}")
    target: Any = root
    for part in ref[2:].split("/"):
        target = target[part]
    return _resolve(target, root)


def _number_chars(node: dict[str, Any], config: BudgetConfig) -> int:
    low, high = node.get("minimum"), node.get("maximum")
    if node.get("type") == "integer" and low is not None and high is not None:
        return max(len(str(int(low))), len(str(int(high))))
    return config.number_chars


def max_json_chars(schema: dict[str, Any], config: BudgetConfig = BudgetConfig(), *, _root=None, _path="$") -> int:
    """Longest compact JSON text (characters) that can match ``schema``, plus whitespace allowance.

    Args:
        schema: A JSON schema (pydantic's ``model_json_schema()`` output, with ``$defs``/``$ref``).
        config: Whitespace and number allowances.

    Returns:
        An upper bound on the reply length in characters.

    Raises:
        UnboundedSchemaError: A string lacks ``maxLength`` or an array lacks ``maxItems``; the message names the path.
    """
    root = schema if _root is None else _root
    node = _resolve(schema, root)
    gap = config.whitespace_per_gap
    if "const" in node:
        return len(json.dumps(node["const"]))
    if "enum" in node:
        return max(len(json.dumps(value)) for value in node["enum"])
    for key in ("anyOf", "oneOf"):
        if key in node:
            return max(max_json_chars(option, config, _root=root, _path=_path) for option in node[key])
    if "allOf" in node:
        return max(max_json_chars(option, config, _root=root, _path=_path) for option in node["allOf"])
    kind = node.get("type")
    if isinstance(kind, list):
        return max(max_json_chars({**node, "type": k}, config, _root=root, _path=_path) for k in kind)
    if kind == "object" or "properties" in node:
        properties = node.get("properties", {})
        if node.get("additionalProperties") not in (None, False):
            raise UnboundedSchemaError(f"{_path}: objects with additionalProperties have no length bound")
        total = 2 + gap
        for name, child in properties.items():
            # "name": value, plus separators and whitespace
            total += len(json.dumps(name)) + 2 + 2 * gap
            total += max_json_chars(child, config, _root=root, _path=f"{_path}.{name}")
        return total
    if kind == "array":
        if "maxItems" not in node:
            raise UnboundedSchemaError(f"{_path}: array needs maxItems so the reply length is bounded")
        items = node.get("items", {})
        item_chars = max_json_chars(items, config, _root=root, _path=f"{_path}[]") if items else 0
        if "prefixItems" in node:
            item_chars = max([item_chars] + [max_json_chars(p, config, _root=root, _path=f"{_path}[]")
                                             for p in node["prefixItems"]])
        return 2 + gap + int(node["maxItems"]) * (item_chars + 1 + gap)
    if kind == "string":
        if "maxLength" not in node:
            raise UnboundedSchemaError(f"{_path}: string needs max_length (maxLength) so the reply length is bounded")
        return 2 + int(node["maxLength"])
    if kind in ("integer", "number"):
        return _number_chars(node, config)
    if kind == "boolean":
        return 5
    if kind == "null":
        return 4
    raise UnboundedSchemaError(f"{_path}: cannot bound a schema node without a type: {sorted(node)}")


def schema_token_budget(schema: dict[str, Any], config: BudgetConfig = BudgetConfig()) -> int:
    """``max_tokens`` for a reply matching ``schema``: the character bound times tokens per char and margin.

    Args:
        schema: The reply's JSON schema.
        config: Budget parameters.

    Returns:
        A token budget that a valid reply cannot exceed.

    Raises:
        UnboundedSchemaError: See :func:`max_json_chars`.
    """
    chars = max_json_chars(schema, config)
    return int(math.ceil(chars * config.tokens_per_char * config.margin)) + config.extra_tokens
