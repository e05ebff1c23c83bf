"""An LLM reader of her reaction (rubric: docs/reactions.md), beside the rule reader of
:mod:`robochar.experiments.judging.reaction_judge`, for a user who has a capable chat model.

:class:`LLMReactionReader` asks a chat model for the label a human labeller gives, with the rubric verbatim in its
system prompt (``robochar/prompts/reaction_system.txt``; a test keeps it equal to the rubric section of
docs/reactions.md) and exactly what a labeller reads: the situation, the robot's speech and action with its
arguments and whether the arm did it, her cues and her words. The reply is a validated pydantic object
(:class:`~robochar.llm.StructuredLLM`: bounded repairs, then :class:`~robochar.llm.LLMOutputError` with the raw text
in the call log). ``python benchmarks/reactions.py --reader openai:<model>`` scores it against the hand labels.

Example:
    >>> reader = LLMReactionReader("openai:Qwen2.5-7B-Instruct", base_url="http://127.0.0.1:8000/v1")  # doctest: +SKIP
    >>> reader.read_item(item).label                                                                 # doctest: +SKIP
    'helpful'
"""

from __future__ import annotations

import json
import os
from typing import Any, Literal

from langchain_core.language_models.chat_models import BaseChatModel
from langchain_core.messages import BaseMessage, HumanMessage, SystemMessage
from pydantic import BaseModel, ConfigDict, Field

from robochar.experiments.judging.llm_judge import LLMJudgeConfig, structured_llm
from robochar.experiments.judging.reaction_judge import LABELS, ReactionReading
from robochar.prompts import render

__all__ = ["READER_STAGE", "LLMReactionReader", "ReactionReply", "reaction_messages"]

#: Stage name of the reader's requests in the call log.
READER_STAGE = "read_reaction"


class ReactionReply(BaseModel):
    """The reader's reply: its grounds first, then the label."""

    model_config = ConfigDict(extra="forbid")
    reason: str = Field(max_length=240, description="one short sentence: what in her cues or words decided it")
    label: Literal[LABELS] = Field(description="helpful, unhelpful or neutral, by the rubric")


def _action_text(robot: dict[str, Any]) -> str:
    args = ", ".join(f"{k}={v if isinstance(v, str) else json.dumps(v)}" for k, v in (robot.get("args") or {}).items())
    return f"{robot.get('action', 'speak_only')}({args})"


def reaction_messages(item: dict[str, Any]) -> list[BaseMessage]:
    """The reader's prompt for one labelled-reaction item (``situation``, ``robot``, ``reaction``; the format of
    ``data/judging/reactions/``): the rubric, then the case. Nothing else of the item (its label, note, source or
    category) is shown.

    Raises:
        KeyError: the item lacks ``situation``, ``robot`` or ``reaction`` (the message names the field).
    """
    for key in ("situation", "robot", "reaction"):
        if key not in item:
            raise KeyError(f"field {key!r} is missing from the reaction item {item.get('id', '?')!r}")
    sit, robot, reaction = item["situation"], item["robot"], item["reaction"]
    arm = robot.get("arm_did_it")
    case = render("reaction_read", title=sit.get("title", ""), her_words=sit.get("her_words", ""),
                  her_cues=sit.get("her_cues", "") or "(none)", speech=robot.get("speech", ""),
                  action=_action_text(robot), arm={True: "yes", False: "no", None: "(not recorded)"}[arm],
                  cues=reaction.get("cues", "") or "(none)", words=reaction.get("words", ""))
    return [SystemMessage(render("reaction_system")), HumanMessage(case)]


class LLMReactionReader:
    """Read reactions with a chat model and the fixed rubric prompt.

    Args:
        chat: A spec (``openai:<model>``, ``ollama:<model>``, ``local``, ``replay:<log>``) or a LangChain
            ``BaseChatModel``.
        call_log: JSONL file that gets one line per request (raw replies and repairs included); ``None``: none.
        config: Temperature, repairs and timeout (the LLM judge's settings).
        **overrides: :class:`~robochar.llm.LLMSettings` fields for a spec (``base_url``, ``seed``, ...).

    Raises:
        ValueError: a spec with an unknown backend or setting (the message names the field and the allowed values).
        TypeError: ``chat`` is neither a spec string nor a ``BaseChatModel``.
    """

    def __init__(self, chat: str | BaseChatModel, call_log: str | os.PathLike | None = None,
                 config: LLMJudgeConfig = LLMJudgeConfig(), **overrides: Any) -> None:
        self.llm, self.name = structured_llm(chat, config, call_log, overrides)

    def read_item(self, item: dict[str, Any]) -> ReactionReading:
        """The label of one reaction item; ``evidence`` holds the model's reason.

        Raises:
            LLMOutputError: the reply stayed invalid after the repairs (raw text on the error and in the call log).
        """
        reply = self.llm.call(READER_STAGE, ReactionReply, reaction_messages(item))
        return ReactionReading(reply.label, "llm", (reply.reason,))
