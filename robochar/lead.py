"""Who leads a turn (``CharacterConfig.lead``): the LLM (``llm``), the structure (``structure``) or, with ``auto``,
``ROBOCHAR_LEAD`` if set, else the backend's kind.

The lead is resolved once per robot (:func:`resolve_lead`); the trace records which lead ran.

With the structure leading, ``CharacterConfig.calls = "needed"`` skips the LLM calls whose answer the structure
already fixes (:func:`asks_only_needed`): the appraisal (perception's reading) and the action call when one action is
offered. With the LLM leading, a capable model is asked everything whatever ``calls`` says.
"""

from __future__ import annotations

__all__ = ["CALLS", "LEADS", "LLM_LED_BACKENDS", "asks_only_needed", "check_calls", "check_lead", "resolve_lead"]

#: Values of ``CharacterConfig.lead``.
LEADS = ("llm", "structure", "auto")
#: Backends a capable model is served from: ``auto`` lets the LLM lead there.
LLM_LED_BACKENDS = ("openai", "ollama")
#: Values of ``CharacterConfig.calls``: ask the LLM every call of the turn (``all``, as before the switch), or only
#: the calls whose answer the structure does not already fix (``needed``; lead ``structure`` only).
CALLS = ("all", "needed")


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


def check_calls(calls: str, owner: str = "CharacterConfig") -> str:
    """``calls`` if it is one of :data:`CALLS`.

    Raises:
        ValueError: naming ``owner``'s field ``calls`` and the allowed values.
    """
    if not isinstance(calls, str) or calls not in CALLS:
        raise ValueError(f"{owner}: field 'calls' must be one of {', '.join(CALLS)}; got {calls!r}")
    return calls


def asks_only_needed(calls: str, lead: str) -> bool:
    """Whether a turn skips the calls the structure already answers: ``calls`` is ``needed`` and the lead that
    runs (:func:`resolve_lead`) is ``structure``."""
    return check_calls(calls) == "needed" and lead == "structure"
