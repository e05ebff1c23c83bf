"""Scripted backend: canned replies, returned in order (unit tests of pipeline logic)."""

from __future__ import annotations

from typing import Any

from langchain_core.callbacks import CallbackManagerForLLMRun
from langchain_core.language_models.fake_chat_models import GenericFakeChatModel
from langchain_core.messages import AIMessage, BaseMessage
from langchain_core.outputs import ChatResult

from robochar.llm.errors import ScriptExhaustedError


class ScriptedChatModel(GenericFakeChatModel):
    """LangChain's ``GenericFakeChatModel`` that fails clearly when its replies run out (instead of cycling).

    Args:
        replies: The replies, in the order they are to be returned (strings or ``AIMessage``).

    Attributes:
        served: How many replies were returned so far.
    """

    total: int = 0
    served: int = 0

    def __init__(self, replies: list[str | AIMessage] | None = None, **kwargs: Any) -> None:
        replies = list(replies or [])
        super().__init__(messages=iter(replies), total=len(replies), **kwargs)

    def _generate(
        self,
        messages: list[BaseMessage],
        stop: list[str] | None = None,
        run_manager: CallbackManagerForLLMRun | None = None,
        **kwargs: Any,
    ) -> ChatResult:
        try:
            result = super()._generate(messages, stop=stop, run_manager=run_manager, **kwargs)
        except StopIteration:
            raise ScriptExhaustedError(
                f"scripted chat model ran out of replies: all {self.total} were used; give more replies"
            ) from None
        self.served += 1
        return result

    @property
    def _llm_type(self) -> str:
        return "scripted"
