"""Who leads a turn (``CharacterConfig.lead``): the LLM (``llm``), the structure (``structure``) or, with ``auto``,
``ROBOCHAR_LEAD`` if set, else the backend's kind.

The lead is resolved once per robot (:func:`resolve_lead`); the trace records which lead ran.
"""

from __future__ import annotations

__all__ = ["LEADS", "LLM_LED_BACKENDS", "check_lead", "resolve_lead"]

#: Values of ``CharacterConfig.lead``.
LEADS = ("llm", "structure", "auto")
#: Backends a capable model is served from: ``auto`` lets the LLM lead there.
LLM_LED_BACKENDS = ("openai", "ollama")


def check_lead(lead: str) -> str:
    """``lead`` if it is one of :data:`LEADS`.

    Raises:
        ValueError: naming the field and the allowed values.
    """
    if lead not in LEADS:
        raise ValueError(f"CharacterConfig: field 'lead' must be one of {', '.join(LEADS)}; got {lead!r}")
    return lead


def resolve_lead(lead: str, backend: str, environ=None) -> str:
    """The lead that runs: ``lead`` unless ``auto``; then ``ROBOCHAR_LEAD`` (``llm`` or ``structure``) if set, else
    ``llm`` for :data:`LLM_LED_BACKENDS` and ``structure`` otherwise.

    Raises:
        ValueError: ``lead`` or ``ROBOCHAR_LEAD`` is not an allowed value (names it and the values).
    """
    import os

    check_lead(lead)
    if lead != "auto":
        return lead
    env = (os.environ if environ is None else environ).get("ROBOCHAR_LEAD", "").strip()
    if env:
        if env not in ("llm", "structure", "auto"):
            raise ValueError(f"ROBOCHAR_LEAD must be one of llm, structure, auto; got {env!r}")
        if env != "auto":
            return env
    return "llm" if backend in LLM_LED_BACKENDS else "structure"
