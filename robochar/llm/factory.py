"""Backend selection: one setting (argument, env var ``ROBOCHAR_LLM`` or notebook parameter) picks the chat model.

Spec strings are ``backend[:model]``:

=====================  ================================================================================
``local``              embedded SmolLM2-135M-Instruct (llama-cpp-python, in process); ``local:/path/x.gguf``
``openai:gpt-4o-mini`` langchain-openai; with ``ROBOCHAR_LLM_BASE_URL`` any OpenAI-compatible server
``ollama:llama3.1``    langchain-ollama (``ROBOCHAR_LLM_BASE_URL`` overrides the Ollama address)
``scripted``           canned replies in order (tests), ``replies=[...]``
``replay:<log.jsonl>`` answers from a recorded call log (or ``log_path=``)
=====================  ================================================================================

Server backends are bounded: ``timeout_s`` per request and ``max_retries`` transport retries on both, and the
structured-output method is the setting ``structured_output`` (env ``ROBOCHAR_LLM_STRUCTURED_OUTPUT``; see
:mod:`robochar.llm.servers`).
"""

from __future__ import annotations

import os
from dataclasses import field, fields, replace
from typing import Annotated, Any, Literal

from langchain_core.language_models.chat_models import BaseChatModel

from pydantic import Field

from robochar.llm.local_pool import default_threads
from robochar.util.configs import config_dataclass

__all__ = ["BACKENDS", "DEFAULT_MODELS", "ENV_BASE_URL", "ENV_SPEC", "ENV_STRUCTURED_OUTPUT", "LLMSettings",
           "make_chat_model"]

BACKENDS = ("local", "openai", "ollama", "scripted", "replay")
ENV_SPEC = "ROBOCHAR_LLM"
ENV_BASE_URL = "ROBOCHAR_LLM_BASE_URL"
ENV_STRUCTURED_OUTPUT = "ROBOCHAR_LLM_STRUCTURED_OUTPUT"
#: Model used when a spec names only the backend.
DEFAULT_MODELS = {"openai": "gpt-4o-mini", "ollama": "llama3.1"}
#: API key sent to an OpenAI-compatible server given by base_url when OPENAI_API_KEY is unset (local servers ignore it).
PLACEHOLDER_API_KEY = "not-needed"


@config_dataclass
class LLMSettings:
    """Everything that selects and configures a chat model.

    Attributes:
        backend: One of :data:`BACKENDS`.
        model: Model name (openai/ollama), GGUF path (local, default: embedded), or log path (replay).
        base_url: OpenAI-compatible or Ollama server address.
        temperature: Sampling temperature.
        seed: Sampling seed (local, openai and ollama pass it on).
        n_ctx: Context window of the local model, tokens.
        n_threads: CPU threads of the local model (default: ``ROBOCHAR_LLM_THREADS``, else 2).
        timeout_s: Request timeout of server backends, seconds (each attempt; a call takes at most about
            ``timeout_s * (max_retries + 1)`` plus backoff).
        max_retries: Transport retries of server backends (not output repairs).
        max_repairs: Output repair attempts of :class:`~robochar.llm.StructuredLLM`.
        structured_output: How server backends carry the schema: ``auto``, ``json_schema``, ``json_mode`` or
            ``function_calling`` (:mod:`robochar.llm.servers`).
    """

    backend: Literal["local", "openai", "ollama", "scripted", "replay"] = "local"  # BACKENDS
    model: str | None = None
    base_url: str | None = None
    temperature: float = 0.2
    seed: int = 0
    n_ctx: int = 4096
    n_threads: Annotated[int, Field(ge=1, strict=True)] = field(default_factory=default_threads)  # CPU threads
    timeout_s: Annotated[float, Field(gt=0.0)] = 120.0  # every server call is bounded
    max_retries: Annotated[int, Field(ge=0)] = 2
    max_repairs: int = 2
    structured_output: Literal["auto", "json_schema", "json_mode", "function_calling"] = "auto"  # STRUCTURED_METHODS

    @classmethod
    def from_spec(cls, spec: str | None = None, **overrides: Any) -> LLMSettings:
        """Settings from a ``backend[:model]`` string; ``None`` reads ``ROBOCHAR_LLM`` (default ``local``).

        ``ROBOCHAR_LLM_BASE_URL`` fills ``base_url`` unless given in ``overrides``.

        Raises:
            ValueError: Unknown backend (the message lists the allowed ones) or unknown override name.
        """
        if spec is None:
            spec = os.environ.get(ENV_SPEC, "").strip() or "local"
        backend, _, model = spec.strip().partition(":")
        backend = backend.strip().lower()
        if backend not in BACKENDS:
            raise ValueError(f"LLM spec {spec!r}: backend {backend!r} unknown; allowed: {', '.join(BACKENDS)}")
        names = {f.name for f in fields(cls)}
        unknown = set(overrides) - names
        if unknown:
            raise ValueError(f"unknown LLM settings {sorted(unknown)}; allowed: {sorted(names)}")
        values: dict[str, Any] = {"backend": backend, "model": model.strip() or None,
                                  "base_url": os.environ.get(ENV_BASE_URL) or None}
        if os.environ.get(ENV_STRUCTURED_OUTPUT, "").strip():
            values["structured_output"] = os.environ[ENV_STRUCTURED_OUTPUT].strip().lower()
        values.update({key: value for key, value in overrides.items() if value is not None})
        return cls(**values)

    @property
    def spec(self) -> str:
        """The ``backend[:model]`` string of these settings."""
        return f"{self.backend}:{self.model}" if self.model else self.backend

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict (for a run's resolved config)."""
        return {f.name: getattr(self, f.name) for f in fields(self)}


def make_chat_model(
    spec: str | LLMSettings | None = None,
    *,
    replies: list[Any] | None = None,
    log_path: str | os.PathLike | None = None,
    **overrides: Any,
) -> BaseChatModel:
    """Build the chat model for a backend.

    Args:
        spec: ``"local"``, ``"openai:gpt-4o-mini"``, ``"ollama:llama3.1"``, ``"scripted"``, ``"replay:<log>"``, an
            :class:`LLMSettings`, or ``None`` for the ``ROBOCHAR_LLM`` env var (default ``local``).
        replies: Replies of the ``scripted`` backend, returned in order.
        log_path: Call log the ``replay`` backend answers from.
        **overrides: :class:`LLMSettings` fields (``model``, ``base_url``, ``temperature``, ``seed``, ...).

    Returns:
        A LangChain ``BaseChatModel``.

    Raises:
        ValueError: Unknown backend or setting; ``replay`` without a log; ``scripted`` without replies.
    """
    if isinstance(spec, LLMSettings):
        settings = replace(spec, **{k: v for k, v in overrides.items() if v is not None})
    else:
        settings = LLMSettings.from_spec(spec, **overrides)
    backend = settings.backend
    if backend == "local":
        from robochar.llm.local import ChatLlamaCppLocal

        kwargs: dict[str, Any] = {"n_ctx": settings.n_ctx, "n_threads": settings.n_threads,
                                  "temperature": settings.temperature, "seed": settings.seed}
        if settings.model:
            kwargs["model_path"] = settings.model
        return ChatLlamaCppLocal(**kwargs)
    if backend == "openai":
        from robochar.llm.servers import ChatOpenAICompatible

        kwargs = {"model": settings.model or DEFAULT_MODELS["openai"], "temperature": settings.temperature,
                  "seed": settings.seed, "timeout": settings.timeout_s, "max_retries": settings.max_retries,
                  "structured_output": settings.structured_output}
        if settings.base_url:
            kwargs["base_url"] = settings.base_url
            if not os.environ.get("OPENAI_API_KEY"):
                kwargs["api_key"] = PLACEHOLDER_API_KEY
        return ChatOpenAICompatible(**kwargs)
    if backend == "ollama":
        from robochar.llm.servers import ChatOllamaBounded

        kwargs = {"model": settings.model or DEFAULT_MODELS["ollama"], "temperature": settings.temperature,
                  "seed": settings.seed, "num_ctx": settings.n_ctx, "timeout_s": settings.timeout_s,
                  "max_retries": settings.max_retries, "structured_output": settings.structured_output,
                  "client_kwargs": {"timeout": settings.timeout_s}}
        if settings.base_url:
            kwargs["base_url"] = settings.base_url
        return ChatOllamaBounded(**kwargs)
    if backend == "scripted":
        from robochar.llm.scripted import ScriptedChatModel

        if not replies:
            raise ValueError("the scripted backend needs replies=[...] (the replies, in order)")
        return ScriptedChatModel(replies=list(replies))
    from robochar.llm.replay import ReplayChatModel

    source = log_path or settings.model
    if not source:
        raise ValueError("the replay backend needs a call log: make_chat_model('replay', log_path=...) or 'replay:<path>'")
    return ReplayChatModel(log_path=str(source))
