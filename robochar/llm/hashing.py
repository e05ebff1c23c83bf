"""Request hashing: the key under which a call is logged and replayed.

The hash covers what determines the question, not who answers it: the stage name, the messages as
``(role, content)`` pairs and the JSON schema of the expected reply. Backend, model, temperature and seed are left
out on purpose, so a run recorded with any backend can be replayed by the ``replay`` backend.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Sequence
from typing import Any

from langchain_core.messages import BaseMessage


def message_pairs(messages: Sequence[BaseMessage]) -> list[list[Any]]:
    """Messages as ``[role, content]`` pairs (role is LangChain's ``type``: system, human, ai, tool)."""
    return [[message.type, message.content] for message in messages]


def canonical_json(value: Any) -> str:
    """JSON with sorted keys and no whitespace: equal values give equal strings."""
    return json.dumps(value, sort_keys=True, separators=(",", ":"), ensure_ascii=False)


def request_hash(stage: str, messages: Sequence[BaseMessage], json_schema: dict[str, Any] | None) -> str:
    """SHA-256 (hex) of the canonical JSON of ``(stage, messages, json_schema)``.

    Args:
        stage: Pipeline stage name.
        messages: The prompt messages, in order.
        json_schema: The JSON schema of the expected reply (``None`` for free text).

    Returns:
        64 hex characters.
    """
    payload = canonical_json({"stage": stage, "messages": message_pairs(messages), "schema": json_schema})
    return hashlib.sha256(payload.encode("utf-8")).hexdigest()
