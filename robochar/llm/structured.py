"""StructuredLLM: ask any chat model for a pydantic object; validate, repair a bounded number of times, log."""

from __future__ import annotations

import json
import re
import time
from collections.abc import Callable, Sequence
from typing import Any, TypeVar

from langchain_core.language_models.chat_models import BaseChatModel
from langchain_core.messages import AIMessage, BaseMessage, HumanMessage
from pydantic import BaseModel, ValidationError

from robochar.llm.calllog import CallLog, CallRecord
from robochar.llm.errors import LLMBackendError, LLMOutputError, LLMTimeoutError
from robochar.llm.hashing import canonical_json, message_pairs, request_hash
from robochar.prompts import render

__all__ = ["StructuredLLM", "backend_and_model", "parse_reply"]

T = TypeVar("T", bound=BaseModel)
_FENCE = re.compile(r"^\s*```(?:json)?\s*(.*?)\s*```\s*$", re.DOTALL)
_BACKEND_OF_TYPE = {"llamacpp-local": "local", "openai-chat": "openai", "chat-ollama": "ollama",
                    "scripted": "scripted", "replay": "replay"}
#: Backends that talk to a server: their client errors become :class:`LLMBackendError`.
SERVER_BACKENDS = ("openai", "ollama")
#: Top-level modules whose exceptions are transport/server failures.
_TRANSPORT_MODULES = ("openai", "httpx", "httpcore", "httpx2", "httpcore2", "ollama", "urllib3", "requests")


def _causes(err: BaseException) -> list[BaseException]:
    """``err`` and the exceptions it was raised from (client libraries wrap each other's errors)."""
    chain: list[BaseException] = []
    while err is not None and err not in chain:
        chain.append(err)
        err = err.__cause__ or err.__context__
    return chain


def _is_timeout(err: BaseException) -> bool:
    import httpx

    return any(isinstance(e, (TimeoutError, httpx.TimeoutException)) or "Timeout" in type(e).__name__
               for e in _causes(err))


def _is_transport(err: BaseException) -> bool:
    return any(isinstance(e, (ConnectionError, TimeoutError)) or type(e).__module__.split(".")[0] in _TRANSPORT_MODULES
               for e in _causes(err))


def _server_timeout(chat: BaseChatModel) -> float | None:
    value = getattr(chat, "request_timeout", None) or getattr(chat, "timeout_s", None)
    return float(value) if isinstance(value, (int, float)) else None


def _server_url(chat: BaseChatModel) -> str | None:
    url = getattr(chat, "openai_api_base", None) or getattr(chat, "base_url", None)
    return str(url) if url else None


def backend_and_model(chat: BaseChatModel) -> tuple[str, str]:
    """The backend name and model name of a chat model (for the call log)."""
    llm_type = chat._llm_type
    backend = _BACKEND_OF_TYPE.get(llm_type, llm_type)
    model = getattr(chat, "model_name", None) or getattr(chat, "model", None) or backend
    return backend, str(model)


def parse_reply(text: str, schema: type[T]) -> tuple[T | None, list[str]]:
    """Parse and validate a raw reply.

    Args:
        text: The raw reply (a JSON object, optionally inside a Markdown code fence).
        schema: The pydantic model to validate against.

    Returns:
        ``(object, [])`` when valid, else ``(None, errors)`` with one readable string per problem.
    """
    fenced = _FENCE.match(text)
    body = fenced.group(1) if fenced else text.strip()
    try:
        data = json.loads(body, strict=False)  # strict=False: tolerate raw newlines inside strings
    except json.JSONDecodeError as err:
        return None, [f"not valid JSON ({err.msg} at character {err.pos})"]
    try:
        return schema.model_validate(data), []
    except ValidationError as err:
        problems = []
        for item in err.errors():
            where = ".".join(str(part) for part in item["loc"]) or "(top level)"
            problems.append(f"{where}: {item['msg']}")
        return None, problems


class StructuredLLM:
    """Typed calls to a chat model: every stage asks for a pydantic model and gets a validated instance.

    On the ``local`` backend decoding is constrained by the schema (and the reply budget sized from it); on
    OpenAI/Ollama the chat model's ``structured_output`` method carries the schema (JSON schema, JSON mode with the
    schema, or tool calling; ``auto`` probes the server once, see :mod:`robochar.llm.servers`); ``scripted`` and
    ``replay`` return their recorded text. The reply text is validated the same way whichever method carried it; a
    bad reply is re-asked with the errors (template ``llm_repair``) up to ``max_repairs`` times, then
    :class:`LLMOutputError` is raised. A server that cannot answer (down, dropped, HTTP error, over ``timeout_s``)
    raises :class:`LLMBackendError` (:class:`LLMTimeoutError`). Every request (repairs included) is a
    :class:`CallRecord` in :attr:`calls` and a line in the call log.

    Args:
        chat: Any LangChain chat model (see :func:`robochar.llm.make_chat_model`).
        call_log: Where to append the JSONL call log lines; ``None`` keeps records in memory only.
        max_repairs: Repair attempts after the first request.
    """

    def __init__(self, chat: BaseChatModel, call_log: CallLog | None = None, max_repairs: int = 2) -> None:
        if max_repairs < 0:
            raise ValueError(f"max_repairs must be >= 0, got {max_repairs}")
        self.chat = chat
        self.call_log = call_log
        self.max_repairs = max_repairs
        self.backend, self.model = backend_and_model(chat)
        self.calls: list[CallRecord] = []
        self._method: str | None = None  # the structured-output method of the last server call

    def last_calls(self, n: int) -> list[CallRecord]:
        """The last ``n`` call records (fewer if fewer were made)."""
        return self.calls[-n:] if n > 0 else []

    def calls_since(self, index: int) -> list[CallRecord]:
        """Records made after ``len(llm.calls)`` was ``index`` (e.g. the calls of one pipeline step)."""
        return self.calls[index:]

    def call(self, stage: str, schema: type[T], messages: Sequence[BaseMessage],
             repair: Callable[[list[str]], bool] | None = None) -> T:
        """Ask for a ``schema`` instance.

        Args:
            stage: Stage name for the log and the request hash (e.g. ``"appraisal"``).
            schema: Pydantic model class of the reply; keep strings bounded (``max_length``) and choices closed.
            messages: The prompt messages.
            repair: Whether a reply with these validation errors is re-asked (``None``: always, up to
                ``max_repairs``). A stage passes it when re-asking cannot help, so the error is raised at once.

        Returns:
            The validated reply.

        Raises:
            LLMOutputError: Still invalid after ``max_repairs`` repairs (raw text and errors attached).
            LLMBackendError: A server backend did not answer (``LLMTimeoutError``: over its time limit).
            ReplayMissError: On the replay backend, a request that was not recorded.
        """
        json_schema = schema.model_json_schema()
        base = list(messages)
        request = base
        raw, errors = "", []
        for attempt in range(self.max_repairs + 1):
            record = CallRecord(stage=stage, backend=self.backend, model=self.model,
                                request_hash=request_hash(stage, request, json_schema), attempt=attempt,
                                schema_name=json_schema.get("title", schema.__name__),
                                messages=message_pairs(request))
            start = time.perf_counter()
            try:
                reply = self._invoke(stage, request, json_schema)
            except Exception as err:
                record.latency_s = time.perf_counter() - start
                record.error = f"{type(err).__name__}: {err}"
                self._record(record)
                if self.backend in SERVER_BACKENDS and _is_transport(err):
                    reason = f"{type(err).__name__}: {' '.join(str(err).split())[:400]}"
                    if _is_timeout(err):
                        raise LLMTimeoutError(stage, self.backend, _server_url(self.chat), reason,
                                              _server_timeout(self.chat)) from err
                    raise LLMBackendError(stage, self.backend, _server_url(self.chat), reason) from err
                raise
            record.latency_s = time.perf_counter() - start
            record.structured_output = self._method
            raw = _reply_text(reply)
            record.raw = raw
            usage = reply.usage_metadata or {}
            record.prompt_tokens = int(usage.get("input_tokens", 0))
            record.completion_tokens = int(usage.get("output_tokens", 0))
            record.finish_reason = reply.response_metadata.get("finish_reason")
            record.model = str(reply.response_metadata.get("model_name") or self.model)
            record.n_threads = reply.response_metadata.get("n_threads")
            parsed, errors = parse_reply(raw, schema)
            if parsed is not None:
                record.parsed = parsed.model_dump(mode="json")
                self._record(record)
                return parsed
            if record.finish_reason == "length":
                errors.append("the reply was cut off by the token budget")
            record.error = "; ".join(errors)
            self._record(record)
            if repair is not None and not repair(errors):
                raise LLMOutputError(stage, raw, errors, attempts=attempt + 1)
            repair_text = render("llm_repair", schema_name=record.schema_name,
                                 errors="\n".join(f"- {e}" for e in errors),
                                 schema=canonical_json(json_schema))
            request = base + [AIMessage(content=raw), HumanMessage(content=repair_text)]
        raise LLMOutputError(stage, raw, errors, attempts=self.max_repairs + 1)

    def _record(self, record: CallRecord) -> None:
        self.calls.append(record)
        if self.call_log is not None:
            self.call_log.append(record)

    def _invoke(self, stage: str, messages: list[BaseMessage], json_schema: dict[str, Any]) -> AIMessage:
        if self.backend == "local":
            return self.chat.invoke(messages, response_format={"type": "json_object", "schema": json_schema})
        if self.backend == "replay":
            return self.chat.invoke(messages, stage=stage, json_schema=json_schema)
        if self.backend == "scripted":
            return self.chat.invoke(messages)
        if self.backend in SERVER_BACKENDS:
            from robochar.llm.servers import invoke_structured

            reply, self._method = invoke_structured(self.chat, self.backend, messages, json_schema,
                                                    getattr(self.chat, "structured_output", "auto"))
            return reply
        try:
            runnable = self.chat.with_structured_output(json_schema, method="json_schema", include_raw=True)
        except NotImplementedError:
            return self.chat.invoke(messages)
        return runnable.invoke(messages)["raw"]


def _reply_text(reply: AIMessage) -> str:
    """The reply as text: tool-call arguments as JSON when a tool carried it, else the content."""
    if getattr(reply, "tool_calls", None):
        return canonical_json(reply.tool_calls[0].get("args") or {})
    return reply.content if isinstance(reply.content, str) else canonical_json(reply.content)
