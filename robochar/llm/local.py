"""Local backend: a LangChain chat model over llama-cpp-python, by default the embedded SmolLM2-135M-Instruct.

Shaped like a LangChain partner package (``ChatLlamaCppLocal`` with ``_generate``/``_stream``,
``with_structured_output``, standard params ``temperature``/``max_tokens``/``stop``), and tested with
``langchain_tests.unit_tests.ChatModelUnitTests``. The ``llama_cpp.Llama`` object is loaded once per process and
shared (:func:`~robochar.llm.local_pool.get_pool`, keyed by model path, context size and thread count);
constructing a chat model is cheap. The embedded GGUF is found by :func:`robochar.llm.model_files.embedded_model_path`.

Structured replies: pass ``response_format={"type": "json_object", "schema": <JSON schema>}``; llama.cpp then
decodes under a grammar made from the schema, and ``max_tokens`` (unless given) is sized from the schema by
:func:`robochar.llm.budget.schema_token_budget`, so a valid reply is never cut off.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Iterator
from operator import itemgetter
from pathlib import Path
from typing import Any, Literal

from langchain_core.callbacks import CallbackManagerForLLMRun
from langchain_core.language_models import LanguageModelInput
from langchain_core.language_models.chat_models import BaseChatModel, LangSmithParams
from langchain_core.messages import AIMessage, AIMessageChunk, BaseMessage
from langchain_core.messages.ai import UsageMetadata
from langchain_core.output_parsers import JsonOutputParser, PydanticOutputParser
from langchain_core.outputs import ChatGeneration, ChatGenerationChunk, ChatResult
from langchain_core.runnables import Runnable, RunnableMap, RunnablePassthrough
from langchain_core.utils.function_calling import convert_to_json_schema
from pydantic import BaseModel, Field, PrivateAttr, field_validator

from robochar.llm.budget import BudgetConfig, UnboundedSchemaError, schema_token_budget
from robochar.llm.local_pool import (OMP_WAIT_POLICY, CallStats, ContextPool, call_stats, default_threads, get_pool,
                                     loaded_models, prime_prefix)
from robochar.llm.model_files import (EMBEDDED_GGUF, EMBEDDED_PACKAGE, WEIGHT_CHOICES, embedded_model_path,
                                      resolve_weights)
from robochar.llm.prefix_cache import PrefixStateCache, default_folder, restore_stable_prefix
from robochar.llm.schema_fill import chat_prompt_tokens, fill_schema, fillable

__all__ = ["EMBEDDED_GGUF", "EMBEDDED_PACKAGE", "OMP_WAIT_POLICY", "ChatLlamaCppLocal", "embedded_model_path",
           "get_llama", "get_pool", "loaded_models"]

logger = logging.getLogger(__name__)

_ROLES = {"system": "system", "human": "user", "ai": "assistant", "tool": "tool"}


def get_llama(model_path: str | Path, n_ctx: int, n_threads: int, **config: Any) -> tuple[Any, threading.Lock]:
    """The first ``llama_cpp.Llama`` of the pool for (path, n_ctx, n_threads), loaded on first use, and its lock.

    Args:
        model_path: GGUF file.
        n_ctx: Context window in tokens.
        n_threads: CPU threads for decoding.
        **config: ``n_batch``, ``n_ubatch``, ``flash_attn``, ``n_slots`` (see :func:`get_pool`).

    Returns:
        ``(llama_cpp.Llama, lock)``; hold the lock while using the ``Llama``.
    """
    pool = get_pool(model_path, n_ctx, n_threads, **config)
    with pool.lock:
        llama = pool.first()
    logger.debug("model ready: %s", pool.key)
    return llama, pool.lock


def _to_llama_messages(messages: list[BaseMessage]) -> list[dict[str, str]]:
    converted = []
    for message in messages:
        role = _ROLES.get(message.type)
        if role is None:
            raise ValueError(f"message type {message.type!r} not supported; allowed: {sorted(_ROLES)}")
        content = message.content
        if not isinstance(content, str):  # content blocks: keep the text parts
            content = "".join(block if isinstance(block, str) else str(block.get("text", "")) for block in content)
        converted.append({"role": role, "content": content})
    return converted


def _prefix_key(messages: list[dict[str, str]]) -> str:
    """The text a request's prompt starts with, in order: what the context pool matches prefixes on."""
    return "".join(f"\x00{m['role']}\x01{m['content']}" for m in messages)


def _usage(usage: dict[str, Any] | None) -> UsageMetadata:
    prompt, completion = int((usage or {}).get("prompt_tokens", 0)), int((usage or {}).get("completion_tokens", 0))
    return UsageMetadata(input_tokens=prompt, output_tokens=completion, total_tokens=prompt + completion)


_SAMPLED_KEPT = 8  # replies whose sampled tokens are kept for exact_history


class ChatLlamaCppLocal(BaseChatModel):
    """Chat model over a GGUF file run in-process by llama-cpp-python.

    Example:
        >>> chat = ChatLlamaCppLocal()                     # embedded SmolLM2-135M-Instruct
        >>> chat.invoke("Say hi").content                  # doctest: +SKIP
        >>> chat.invoke(msgs, response_format={"type": "json_object", "schema": Model.model_json_schema()})
    """

    model_path: str = Field(default_factory=lambda: str(embedded_model_path()))
    """GGUF file (default: the embedded SmolLM2-135M-Instruct)."""
    weights: str = "auto"
    """Encoding of the weights loaded: ``"auto"`` (the embedded Q4_1 model re-encoded as Q8_0, nearly lossless and
    faster on CPU; any other file as it is), ``"as_is"``, ``"q8_0"`` or ``"f16"`` (see
    :mod:`robochar.llm.model_files`)."""
    n_ctx: int = 4096
    """Context window in tokens (SmolLM2 was trained with 8192)."""
    n_threads: int = Field(default_factory=default_threads)
    """CPU threads (default ``ROBOCHAR_LLM_THREADS``, else 2: the machine has 2 cores)."""
    temperature: float = 0.2
    """Sampling temperature; 0 is greedy."""
    top_p: float = 0.95
    """Nucleus sampling mass."""
    repeat_penalty: float = 1.1
    """Penalty on repeating recent tokens (1.0: none); the 135M model loops without it."""
    seed: int = 0
    """Sampling seed, passed to llama.cpp on every call (same prompt + seed -> same reply)."""
    max_tokens: int | None = None
    """Completion budget; ``None``: sized from the response schema, else the rest of the context."""
    stop: list[str] | None = None
    """Stop strings."""
    streaming: bool = False
    """Stream tokens when invoked (callbacks see each token)."""
    budget: BudgetConfig = Field(default_factory=BudgetConfig)
    """How ``max_tokens`` is derived from a response schema."""
    n_batch: int = 512
    """Logical batch of prompt evaluation, tokens."""
    n_ubatch: int = 512
    """Physical batch of prompt evaluation, tokens."""
    flash_attn: bool = False
    """llama.cpp flash attention."""
    fill_structure: bool = True
    """Replies to an object schema: write the JSON structure and decode only the values, each under its own
    grammar (:mod:`robochar.llm.schema_fill`); False: decode the whole reply under one grammar."""
    jump_enums: bool = True
    """With ``fill_structure``: a string enum's value is sampled only until one value is left and the rest is
    written (:func:`robochar.llm.schema_fill.fill_schema`); False: every token of it is decoded."""
    grammar_check_first: bool = True
    """Check a schema's grammar on the sampled token first, over the whole vocabulary only when it is rejected
    (llama.cpp's own server does this); False: llama-cpp-python's chain (grammar over every token, every step)."""
    n_slots: int = 4
    """llama.cpp contexts kept per model, so that each kind of prompt (appraisal, action, ...) keeps its prefix in
    the KV cache between turns; 1: a single shared context."""
    exact_history: bool = False
    """Give an assistant message that this model wrote with schema filling back as the tokens it sampled (not its
    text re-tokenised), so a schema-filled request that continues the conversation reuses the whole KV cache; off by
    default (it changes what a repair request evaluates, so recorded runs with repairs would not be reproduced)."""
    prefix_cache: bool = True
    """Load the KV state of a system message that another process already evaluated, and save the ones evaluated
    here (:mod:`robochar.llm.prefix_cache`; the folder: ``ROBOCHAR_LLM_PREFIX_CACHE``, ``off`` for none)."""
    _stats: list[CallStats] = PrivateAttr(default_factory=list)
    _sampled: dict[str, list[int]] = PrivateAttr(default_factory=dict)
    _loaded_path: Path | None = PrivateAttr(default=None)

    @property
    def _llm_type(self) -> str:
        return "llamacpp-local"

    @property
    def call_stats(self) -> list[CallStats]:
        """Counters of every non-streamed call of this chat model, in order (see :class:`CallStats`)."""
        return self._stats

    @field_validator("weights")
    @classmethod
    def _known_weights(cls, value: str) -> str:
        if value not in WEIGHT_CHOICES:
            raise ValueError(f"weights: unknown setting {value!r}; allowed: {', '.join(WEIGHT_CHOICES)}")
        return value

    def loaded_model_path(self) -> Path:
        """The GGUF actually loaded: ``model_path`` after the ``weights`` setting (derived once, then cached)."""
        if self._loaded_path is None:
            embedded = False
            try:
                embedded = Path(self.model_path).resolve() == embedded_model_path().resolve()
            except FileNotFoundError:
                pass
            self._loaded_path = resolve_weights(self.model_path, self.weights, embedded)
        return self._loaded_path

    def _prefix_states(self, llama: Any) -> PrefixStateCache | None:
        folder = default_folder() if self.prefix_cache else None  # read at every call, like the threads file
        if folder is None:
            return None
        states = self.pool().prefix_states
        if folder not in states:
            states[folder] = PrefixStateCache(folder, llama)
        return states[folder]

    def pool(self) -> ContextPool:
        """The process-wide context pool this chat model runs on."""
        return get_pool(self.loaded_model_path(), self.n_ctx, self.n_threads, n_batch=self.n_batch,
                        n_ubatch=self.n_ubatch, flash_attn=self.flash_attn, n_slots=self.n_slots,
                        grammar_check_first=self.grammar_check_first)

    @property
    def model_name(self) -> str:
        """The model file's name (e.g. ``SmolLM2-135M-Instruct-Q4_1.gguf``)."""
        return self.loaded_model_path().name

    @property
    def _identifying_params(self) -> dict[str, Any]:
        return {"model_path": self.model_path, "weights": self.weights, "n_ctx": self.n_ctx,
                "temperature": self.temperature, "seed": self.seed, "max_tokens": self.max_tokens}

    def _get_ls_params(self, stop: list[str] | None = None, **kwargs: Any) -> LangSmithParams:
        params = LangSmithParams(
            ls_provider="llamacpp",
            ls_model_name=kwargs.get("model", self.model_name),
            ls_model_type="chat",
            ls_temperature=kwargs.get("temperature", self.temperature),
        )
        max_tokens = kwargs.get("max_tokens", self.max_tokens)
        if max_tokens is not None:
            params["ls_max_tokens"] = max_tokens
        if stop or self.stop:
            params["ls_stop"] = stop or self.stop
        return params

    def _completion_kwargs(self, stop: list[str] | None, kwargs: dict[str, Any]) -> dict[str, Any]:
        kwargs = dict(kwargs)
        kwargs.pop("model", None)
        response_format = kwargs.pop("response_format", None)
        max_tokens = kwargs.pop("max_tokens", self.max_tokens)
        if max_tokens is None and response_format and response_format.get("schema"):
            try:
                max_tokens = schema_token_budget(response_format["schema"], self.budget)
            except UnboundedSchemaError as err:
                logger.warning("%s; using the rest of the context as max_tokens", err)
        call = {
            "temperature": kwargs.pop("temperature", self.temperature),
            "top_p": kwargs.pop("top_p", self.top_p),
            "repeat_penalty": kwargs.pop("repeat_penalty", self.repeat_penalty),
            "seed": kwargs.pop("seed", self.seed),
            "max_tokens": max_tokens if max_tokens is not None else -1,  # -1: up to the context window
            "stop": stop if stop is not None else self.stop,
        }
        if response_format is not None:
            call["response_format"] = response_format
        call.update(kwargs)
        return call

    def _generate(
        self,
        messages: list[BaseMessage],
        stop: list[str] | None = None,
        run_manager: CallbackManagerForLLMRun | None = None,
        **kwargs: Any,
    ) -> ChatResult:
        if self.streaming:
            chunks = list(self._stream(messages, stop=stop, run_manager=run_manager, **kwargs))
            merged = chunks[0]
            for chunk in chunks[1:]:
                merged += chunk
            message = AIMessage(content=merged.message.content, usage_metadata=merged.message.usage_metadata,
                                response_metadata=merged.message.response_metadata)
            return ChatResult(generations=[ChatGeneration(message=message)])
        call = self._completion_kwargs(stop, kwargs)
        converted = _to_llama_messages(messages)
        schema = (call.get("response_format") or {}).get("schema")
        with self.pool().use(_prefix_key(converted)) as (slot, llama):
            start = time.perf_counter()
            try:
                prompt = chat_prompt_tokens(llama, converted, self._sampled if self.exact_history else None)
            except ValueError:  # no chat template in the GGUF: llama-cpp-python's fallback format, not filled
                prompt = None
            if prompt is not None and converted and converted[0]["role"] == "system":
                restore_stable_prefix(llama, prompt, self._prefix_states(llama))
            fill = self.fill_structure and fillable(schema) and prompt is not None
            if fill:
                response = self._fill(llama, prompt, schema, call)
            else:
                if prompt is not None:
                    prime_prefix(llama, prompt)
                response = llama.create_chat_completion(messages=converted, **call)
            self._stats.append(call_stats(slot, llama, response.get("usage"), time.perf_counter() - start))
        choice = response["choices"][0]
        metadata = {"model_name": self.model_name, "finish_reason": choice.get("finish_reason"),
                    "max_tokens": call["max_tokens"], "n_threads": self._stats[-1].n_threads}
        if fill:
            metadata["structure"] = response["structure"]
        message = AIMessage(content=choice["message"].get("content") or "",
                            usage_metadata=_usage(response.get("usage")), response_metadata=metadata)
        return ChatResult(generations=[ChatGeneration(message=message)])

    def _fill(self, llama: Any, prompt: list[int], schema: dict[str, Any], call: dict[str, Any]) -> dict[str, Any]:
        """One reply by :func:`~robochar.llm.schema_fill.fill_schema`, shaped like a chat completion."""
        sampling = {k: call[k] for k in ("temperature", "top_p", "repeat_penalty", "seed")}
        filled = fill_schema(llama, prompt, schema, sampling, self.budget, jump_enums=self.jump_enums)
        if self.exact_history and filled.reply_tokens:
            self._sampled[filled.text] = filled.reply_tokens
            while len(self._sampled) > _SAMPLED_KEPT:
                self._sampled.pop(next(iter(self._sampled)))
        completion = filled.decoded_tokens + filled.forced_tokens
        return {"choices": [{"message": {"content": filled.text}, "finish_reason": filled.finish_reason}],
                "usage": {"prompt_tokens": filled.prompt_tokens, "completion_tokens": completion,
                          "forced_tokens": filled.forced_tokens},
                "structure": {"method": "schema_fill", "decoded_tokens": filled.decoded_tokens,
                              "forced_tokens": filled.forced_tokens, "values": filled.values}}

    def _stream(
        self,
        messages: list[BaseMessage],
        stop: list[str] | None = None,
        run_manager: CallbackManagerForLLMRun | None = None,
        **kwargs: Any,
    ) -> Iterator[ChatGenerationChunk]:
        call = self._completion_kwargs(stop, kwargs)
        converted = _to_llama_messages(messages)
        completion_tokens = 0
        with self.pool().use(_prefix_key(converted)) as (_, llama):
            import llama_cpp  # loaded with the model by the pool

            for part in llama.create_chat_completion(messages=converted, stream=True, **call):
                choice = part["choices"][0]
                text = choice.get("delta", {}).get("content") or ""
                finish = choice.get("finish_reason")
                if not text and finish is None:
                    continue
                completion_tokens += 1 if text else 0  # llama-cpp-python streams one token per text chunk
                # the final chunk carries the usage (llama.cpp's stream reports none): the context now holds the
                # prompt and the streamed tokens
                usage = _usage({"prompt_tokens": max(0, int(llama.n_tokens) - completion_tokens),
                                "completion_tokens": completion_tokens}) if finish else None
                chunk = ChatGenerationChunk(message=AIMessageChunk(
                    content=text, usage_metadata=usage,
                    response_metadata={"finish_reason": finish, "model_name": self.model_name,
                                       "n_threads": int(llama_cpp.llama_n_threads(llama.ctx))} if finish else {},
                ))
                if run_manager and text:
                    run_manager.on_llm_new_token(text, chunk=chunk)
                yield chunk

    def with_structured_output(
        self,
        schema: dict[str, Any] | type,
        *,
        method: Literal["json_schema", "function_calling", "json_mode"] = "json_schema",
        include_raw: bool = False,
        strict: bool | None = None,
        **kwargs: Any,
    ) -> Runnable[LanguageModelInput, dict[str, Any] | BaseModel]:
        """Structured replies by grammar-constrained decoding.

        Args:
            schema: A pydantic model class, or a JSON schema / OpenAI function dict.
            method: ``"json_schema"`` (default) constrains decoding to the schema; ``"json_mode"`` only to JSON;
                ``"function_calling"`` is served like ``"json_schema"`` (llama.cpp has no native tool calls here).
            include_raw: Return ``{"raw", "parsed", "parsing_error"}`` instead of the parsed value.
            strict: Accepted for interface compatibility; constrained decoding is always strict.

        Returns:
            A runnable producing the parsed reply (a pydantic instance for a pydantic schema, else a dict).
        """
        if method not in ("json_schema", "function_calling", "json_mode"):
            raise ValueError(f"method {method!r} not supported; allowed: json_schema, function_calling, json_mode")
        from pydantic import v1 as pydantic_v1

        is_pydantic = isinstance(schema, type) and issubclass(schema, BaseModel)
        is_pydantic_v1 = isinstance(schema, type) and issubclass(schema, pydantic_v1.BaseModel)
        json_schema = schema.model_json_schema() if is_pydantic else convert_to_json_schema(schema)
        response_format = {"type": "json_object"}
        if method != "json_mode":
            response_format["schema"] = json_schema
        # ls_structured_output_format: the schema as callbacks/tracing see it (langchain-core pops it before _generate)
        bound = self.bind(response_format=response_format, ls_structured_output_format={
            "kwargs": {"method": method, "strict": strict}, "schema": convert_to_json_schema(schema)})
        parser = PydanticOutputParser(pydantic_object=schema) if is_pydantic or is_pydantic_v1 else JsonOutputParser()
        if not include_raw:
            return bound | parser
        parse = RunnablePassthrough.assign(parsed=itemgetter("raw") | parser, parsing_error=lambda _: None)
        fallback = RunnablePassthrough.assign(parsed=lambda _: None)
        return RunnableMap(raw=bound) | parse.with_fallbacks([fallback], exception_key="parsing_error")
