"""The structured-output methods a server backend can use (a setting; see :mod:`robochar.llm.servers`).

Kept apart from the server module so that checking a setting does not import the OpenAI and Ollama clients
(``langchain_openai`` alone takes ~1.8 s to import, which every local or replay run would pay).
"""

from __future__ import annotations

#: The values of ``LLMSettings.structured_output``.
STRUCTURED_METHODS = ("auto", "json_schema", "json_mode", "function_calling")
#: The order ``auto`` tries.
AUTO_ORDER = ("json_schema", "json_mode", "function_calling")


def check_method(method: str) -> str:
    """``method`` if it is one of :data:`STRUCTURED_METHODS`, else a ``ValueError`` naming the allowed ones."""
    if method not in STRUCTURED_METHODS:
        raise ValueError(f"structured_output {method!r} unknown; allowed: {', '.join(STRUCTURED_METHODS)}")
    return method
