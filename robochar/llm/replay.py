"""Replay backend: answers each request from a recorded call log, keyed by request hash."""

from __future__ import annotations

from collections import defaultdict
from pathlib import Path
from typing import Any

from langchain_core.callbacks import CallbackManagerForLLMRun
from langchain_core.language_models.chat_models import BaseChatModel
from langchain_core.messages import AIMessage, BaseMessage
from langchain_core.outputs import ChatGeneration, ChatResult
from pydantic import PrivateAttr

from robochar.llm.calllog import read_call_log
from robochar.llm.errors import ReplayMissError
from robochar.llm.hashing import request_hash


class ReplayChatModel(BaseChatModel):
    """Chat model that returns the recorded raw reply for each request.

    Requests are matched by :func:`~robochar.llm.hashing.request_hash`, so ``stage`` and ``json_schema`` must be
    passed as call kwargs (``StructuredLLM`` does). When one request was recorded several times, the recorded
    replies are returned in their recorded order; asked more often than recorded, the last one is repeated. A
    request that was never recorded raises :class:`ReplayMissError`; nothing is ever made up.

    Args:
        log_path: The JSONL call log of the recorded run.
    """

    log_path: str
    _replies: dict[str, list[dict[str, Any]]] = PrivateAttr(default_factory=dict)
    _served: dict[str, int] = PrivateAttr(default_factory=dict)

    def model_post_init(self, context: Any) -> None:
        replies: dict[str, list[dict[str, Any]]] = defaultdict(list)
        for row in read_call_log(Path(self.log_path)):
            if row.get("raw") is not None and row.get("request_hash"):
                replies[row["request_hash"]].append(row)
        self._replies = dict(replies)
        self._served = defaultdict(int)

    @property
    def recorded_requests(self) -> int:
        """Number of distinct recorded request hashes."""
        return len(self._replies)

    def _generate(
        self,
        messages: list[BaseMessage],
        stop: list[str] | None = None,
        run_manager: CallbackManagerForLLMRun | None = None,
        *,
        stage: str | None = None,
        json_schema: dict[str, Any] | None = None,
        **kwargs: Any,
    ) -> ChatResult:
        if stage is None:
            raise ValueError("the replay backend needs stage= (and json_schema=) to find a reply; call it via StructuredLLM")
        key = request_hash(stage, messages, json_schema)
        rows = self._replies.get(key)
        if not rows:
            raise ReplayMissError(stage, key, self.log_path)
        index = min(self._served[key], len(rows) - 1)
        self._served[key] += 1
        row = rows[index]
        prompt_tokens, completion_tokens = int(row.get("prompt_tokens") or 0), int(row.get("completion_tokens") or 0)
        message = AIMessage(
            content=row["raw"],
            usage_metadata={
                "input_tokens": prompt_tokens,
                "output_tokens": completion_tokens,
                "total_tokens": prompt_tokens + completion_tokens,
            },
            response_metadata={
                "model_name": row.get("model", "replay"),
                "recorded_backend": row.get("backend"),
                "finish_reason": row.get("finish_reason"),
            },
        )
        return ChatResult(generations=[ChatGeneration(message=message)])

    @property
    def _llm_type(self) -> str:
        return "replay"
