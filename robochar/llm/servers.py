"""Server backends: OpenAI-compatible and Ollama chat models with bounded calls and a structured-output method.

Servers differ in how they take a schema. ``structured_output`` (a setting: :data:`STRUCTURED_METHODS`) picks one:

=====================  ==============================================================================================
``json_schema``        ``response_format = {"type": "json_schema", ...}`` (OpenAI, vLLM, LM Studio; Ollama's native
                       ``format=<schema>``)
``json_mode``          JSON mode carrying the schema: ``response_format = {"type": "json_object", "schema": ...}``
                       (llama-cpp-python's server, LocalAI); on Ollama ``format="json"``
``function_calling``   one tool whose parameters are the schema, forced by ``tool_choice``; its arguments are the reply
``auto`` (default)     the first of those the server accepts. The first call to a server is the probe: a request the
                       server rejects with HTTP 400/422/500 naming ``response_format``/``tools`` moves on to the next
                       method; the method that answered is cached per (backend, base_url) for the process
=====================  ==============================================================================================

Whichever method carried it, the reply comes back as text (tool arguments as JSON) and :class:`StructuredLLM`
validates it the same way. Every call is bounded: ``timeout_s`` per request and ``max_retries`` transport retries,
on both backends (Ollama's client takes the timeout; the retries are done here with tenacity, as the OpenAI
client does them).
"""

from __future__ import annotations

import logging
import re
import threading
from typing import Any

from langchain_core.callbacks import CallbackManagerForLLMRun
from langchain_core.messages import AIMessage, BaseMessage
from langchain_core.outputs import ChatResult
from langchain_ollama import ChatOllama
from langchain_openai import ChatOpenAI
from tenacity import RetryCallState, Retrying, retry_if_exception, stop_after_attempt, wait_exponential

from robochar.llm.structured_methods import AUTO_ORDER, STRUCTURED_METHODS, check_method

__all__ = ["AUTO_ORDER", "STRUCTURED_METHODS", "ChatOllamaBounded", "ChatOpenAICompatible", "cached_method",
           "forget_methods", "invoke_structured", "is_unsupported_format_error"]

logger = logging.getLogger(__name__)

#: HTTP statuses with which servers reject a request format they do not support (llama-cpp-python: 500).
_UNSUPPORTED_STATUS = (400, 404, 415, 422, 500, 501)
_UNSUPPORTED_TEXT = re.compile(r"response_format|json_schema|json_object|tool_choice|\btools?\b|function", re.I)
_METHODS: dict[tuple[str, str], str] = {}
_METHODS_LOCK = threading.Lock()


class ChatOpenAICompatible(ChatOpenAI):
    """``ChatOpenAI`` that also carries robochar's structured-output method (for any OpenAI-compatible server)."""

    structured_output: str = "auto"
    """One of :data:`STRUCTURED_METHODS`."""


class ChatOllamaBounded(ChatOllama):
    """``ChatOllama`` with a request timeout (``client_kwargs={"timeout": ...}``) and transport retries.

    A request that fails to connect, drops, or gets HTTP 429/5xx is re-sent up to ``max_retries`` times with
    exponential backoff (0.5 s, 1 s, 2 s, ...); a timeout is not retried (the limit is the limit).
    """

    structured_output: str = "auto"
    """One of :data:`STRUCTURED_METHODS`."""
    max_retries: int = 2
    """Transport retries per request."""
    timeout_s: float | None = None
    """Request timeout, seconds (also given to the HTTP client)."""

    def _generate(
        self,
        messages: list[BaseMessage],
        stop: list[str] | None = None,
        run_manager: CallbackManagerForLLMRun | None = None,
        **kwargs: Any,
    ) -> ChatResult:
        retrying = Retrying(stop=stop_after_attempt(self.max_retries + 1), wait=wait_exponential(multiplier=0.5),
                            retry=retry_if_exception(_retryable), before_sleep=self._log_retry, reraise=True)
        return retrying(super()._generate, messages, stop=stop, run_manager=run_manager, **kwargs)

    def _log_retry(self, state: RetryCallState) -> None:
        """Log a failed request before tenacity waits and re-sends it."""
        logger.warning("ollama request failed (%s); retry %d of %d", state.outcome.exception(), state.attempt_number,
                       self.max_retries)


def _retryable(err: BaseException) -> bool:
    import httpx

    if isinstance(err, httpx.TimeoutException):
        return False
    if isinstance(err, (httpx.TransportError, ConnectionError)):
        return True
    status = getattr(err, "status_code", None)
    return isinstance(status, int) and (status == 429 or status >= 500)


def server_key(chat: Any, backend: str) -> tuple[str, str]:
    """The cache key of a server: (backend, base_url)."""
    url = getattr(chat, "openai_api_base", None) or getattr(chat, "base_url", None) or "default"
    return backend, str(url).rstrip("/")


def cached_method(chat: Any, backend: str) -> str | None:
    """The method ``auto`` settled on for this chat model's server, if it was probed in this process."""
    with _METHODS_LOCK:
        return _METHODS.get(server_key(chat, backend))


def forget_methods() -> None:
    """Clear the per-server cache of ``auto`` (a server was swapped for another at the same address)."""
    with _METHODS_LOCK:
        _METHODS.clear()


def is_unsupported_format_error(err: BaseException) -> bool:
    """Does ``err`` say the server does not take this request format (not that it is down or the input is bad)?"""
    status = getattr(err, "status_code", None)
    if status is None:
        status = getattr(getattr(err, "response", None), "status_code", None)
    return status in _UNSUPPORTED_STATUS and bool(_UNSUPPORTED_TEXT.search(str(err)))


def _invoke_with(chat: Any, backend: str, method: str, messages: list[BaseMessage],
                 json_schema: dict[str, Any]) -> AIMessage:
    if method == "json_mode" and backend == "openai":
        # langchain's json_mode sends no schema; servers that take one read it from response_format.schema
        return chat.invoke(messages, extra_body={"response_format": {"type": "json_object", "schema": json_schema}})
    runnable = chat.with_structured_output(json_schema, method=method, include_raw=True)
    return runnable.invoke(messages)["raw"]


def invoke_structured(chat: Any, backend: str, messages: list[BaseMessage], json_schema: dict[str, Any],
                      method: str = "auto") -> tuple[AIMessage, str]:
    """Send one structured request to a server backend.

    Args:
        chat: A ``ChatOpenAI``/``ChatOllama`` (or compatible) model.
        backend: ``openai`` or ``ollama``.
        messages: The prompt.
        json_schema: The reply's JSON schema.
        method: One of :data:`STRUCTURED_METHODS`.

    Returns:
        ``(raw AIMessage, method used)``.

    Raises:
        ValueError: Unknown method.
        Exception: The client's own error (connection, timeout, HTTP), or the last "unsupported" error when ``auto``
            found no method the server takes.
    """
    check_method(method)
    if method != "auto":
        return _invoke_with(chat, backend, method, messages, json_schema), method
    known = cached_method(chat, backend)
    if known is not None:
        return _invoke_with(chat, backend, known, messages, json_schema), known
    last: BaseException | None = None
    for candidate in AUTO_ORDER:
        try:
            reply = _invoke_with(chat, backend, candidate, messages, json_schema)
        except Exception as err:  # noqa: BLE001 - only "format not supported" moves on; the rest is raised
            if not is_unsupported_format_error(err):
                raise
            logger.info("%s server rejects structured_output=%s (%s); trying the next method", backend, candidate,
                        str(err)[:200])
            last = err
            continue
        with _METHODS_LOCK:
            _METHODS[server_key(chat, backend)] = candidate
        return reply, candidate
    assert last is not None
    raise last
