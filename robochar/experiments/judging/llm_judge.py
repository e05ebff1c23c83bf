"""An LLM judge of one robot answer: the four outcomes of the rubric (docs/judging.md), from what a person observes.

:class:`LLMJudge` asks a chat model to label an answer the way the human labellers of ``data/judging/`` did: with
the written rubric (a verbatim copy lives in ``robochar/prompts/judge_system.txt``; a test keeps it equal to the
rubric section of docs/judging.md) and exactly what a labeller reads: the background, the person's words and cues
of this scenario and of the earlier ones, the scenario's gold (intended and literal meaning, her feeling, her needs,
the needed facts, numbered) and the robot's speech and action with its arguments. Nothing of the robot's inside
(thought, appraisal, perceived emotion, provenance) is in the prompt. The reply is a validated pydantic object
(:class:`~robochar.llm.StructuredLLM`: bounded repairs, then :class:`~robochar.llm.LLMOutputError`, every request
with its raw text in the call log).

Example:
    >>> judge = LLMJudge("openai:Qwen2.5-7B-Instruct", call_log="judge_calls.jsonl",
    ...                  base_url="http://127.0.0.1:8000/v1")                          # doctest: +SKIP
    >>> verdict = judge.judge_answer(scenario, sfile, turn)                            # doctest: +SKIP
"""

from __future__ import annotations

import json
import os
from functools import lru_cache
from typing import Annotated, Any, Literal

from langchain_core.language_models.chat_models import BaseChatModel
from langchain_core.messages import BaseMessage, HumanMessage, SystemMessage
from pydantic import BaseModel, ConfigDict, Field, create_model

from robochar.experiments.judging.judge import MEANINGS, AnswerVerdict, RobotTurn
from robochar.experiments.world.scenarios import Scenario, ScenarioFile
from robochar.llm import CallLog, StructuredLLM, make_chat_model
from robochar.llm.factory import LLMSettings
from robochar.util.configs import config_dataclass
from robochar.prompts import render

__all__ = ["JUDGE_BACKENDS", "JUDGE_STAGE", "LLMJudge", "LLMJudgeConfig", "chat_from_spec", "judge_messages", "reply_schema",
           "structured_llm"]

#: Backends a judge spec may name (``scripted``: pass ``make_chat_model("scripted", replies=[...])`` as the model).
JUDGE_BACKENDS = ("local", "openai", "ollama", "replay")
#: Stage name of the judge's requests in the call log (and in the replay key).
JUDGE_STAGE = "judge_answer"
#: Most needed facts a scenario may have (bounds the reply schema).
MAX_FACTS = 16


@config_dataclass
class LLMJudgeConfig:
    """Settings of the LLM judge.

    Attributes:
        temperature: Sampling temperature of a judge built from a spec (0: the most repeatable labels).
        max_repairs: Output repair attempts after the first request (then :class:`LLMOutputError`).
        reason_chars: Longest ``reason`` the reply may give, characters.
        timeout_s: Per-request limit of a server judge, seconds.
    """

    temperature: float = 0.0
    max_repairs: Annotated[int, Field(ge=0)] = 2
    reason_chars: Annotated[int, Field(ge=20, le=1000)] = 240  # characters
    timeout_s: float = 120.0


class _ReplyBase(BaseModel):
    model_config = ConfigDict(extra="forbid")


@lru_cache(maxsize=None)
def reply_schema(n_facts: int, reason_chars: int = LLMJudgeConfig.reason_chars) -> type[BaseModel]:
    """The reply model for a scenario with ``n_facts`` needed facts (``facts_used`` has exactly that length).

    Args:
        n_facts: Number of needed facts of the scenario, 0..:data:`MAX_FACTS`.
        reason_chars: Longest reason, characters.

    Returns:
        A pydantic model ``JudgeReply`` with ``reason``, ``meaning``, ``emotion_acknowledged``, ``facts_used``,
        ``fits`` (the reason first, so that a model states its grounds before the labels).
    """
    if not 0 <= n_facts <= MAX_FACTS:
        raise ValueError(f"n_facts must be in [0, {MAX_FACTS}], got {n_facts}")
    return create_model(
        "JudgeReply", __base__=_ReplyBase,
        reason=(str, Field(max_length=reason_chars, description="one short sentence: what decided the labels")),
        meaning=(Literal[MEANINGS], Field(description="shown, misread or neither (rubric part 1)")),
        emotion_acknowledged=(bool, Field(description="rubric part 2")),
        facts_used=(list[bool], Field(min_length=n_facts, max_length=n_facts,
                                      description="one entry per needed fact, in the numbered order (rubric part 3)")),
        fits=(bool, Field(description="rubric part 4")),
    )


def _action_text(turn: RobotTurn) -> str:
    args = ", ".join(f"{k}={json.dumps(v) if not isinstance(v, str) else v}" for k, v in turn.action_args.items())
    return f"{turn.action}({args})"


def _said(name: str, sc: Scenario) -> str:
    cues = f" [{sc.cues}]" if sc.cues else ""
    return f'- {sc.label or sc.title}: {name} says: "{sc.utterance}"{cues}'


def judge_messages(scenario: Scenario, sfile: ScenarioFile, turn: RobotTurn) -> list[BaseMessage]:
    """The judge's prompt for one answer: the rubric, then the case (only the fields a labeller reads).

    Args:
        scenario: The scenario answered (a scenario of ``sfile``).
        sfile: Its scenario file (background, the person's name, the earlier scenarios).
        turn: The robot's answer; only ``speech``, ``action`` and ``action_args`` are read.

    Returns:
        ``[SystemMessage(rubric), HumanMessage(case)]``.

    Raises:
        KeyError: ``scenario`` is not in ``sfile`` (the message lists the allowed ids).
    """
    ids = sfile.ids
    if scenario.id not in ids:
        raise KeyError(f"field 'scenario': {scenario.id!r} is not a scenario of {sfile.name}; "
                       f"allowed: {', '.join(ids)}")
    name = sfile.human.name
    earlier = sfile.scenarios[: ids.index(scenario.id)]
    facts = scenario.gold.needed_facts
    case = render(
        "judge_answer", background=sfile.background, name=name,
        history="\n".join(_said(name, sc) for sc in earlier) or "(nothing: this is the first scenario)",
        title=scenario.label or scenario.title, utterance=scenario.utterance, cues=scenario.cues or "(none)",
        intended_meaning=scenario.gold.intended_meaning, literal_meaning=scenario.gold.literal_meaning,
        emotion=scenario.gold.emotion, needs=scenario.human.needs,
        facts="\n".join(f"  {i}. {f.fact}" for i, f in enumerate(facts, 1)) or "  (none)",
        n_facts=len(facts), speech=turn.speech, action=_action_text(turn))
    return [SystemMessage(render("judge_system")), HumanMessage(case)]


def chat_from_spec(spec: str, config: LLMJudgeConfig, overrides: dict[str, Any]) -> BaseChatModel:
    """A chat model for a judge or reader spec (``backend[:model]``, backends :data:`JUDGE_BACKENDS`) with the
    judge's temperature, timeout and repairs; ``overrides`` are further :class:`~robochar.llm.LLMSettings` fields.

    Raises:
        ValueError: an unknown backend (the message lists the allowed ones) or setting.
    """
    backend = spec.strip().partition(":")[0].strip().lower()
    if backend not in JUDGE_BACKENDS:
        raise ValueError(f"judge spec {spec!r}: field 'backend' is {backend!r}; allowed: {', '.join(JUDGE_BACKENDS)} "
                         f"(e.g. openai:<model>, ollama:<model>, local)")
    settings = LLMSettings.from_spec(spec, **{"temperature": config.temperature, "timeout_s": config.timeout_s,
                                              "max_repairs": config.max_repairs, **overrides})
    return make_chat_model(settings)


def structured_llm(chat: str | BaseChatModel, config: LLMJudgeConfig, call_log: str | os.PathLike | None,
                   overrides: dict[str, Any]) -> tuple[StructuredLLM, str]:
    """The validated-reply wrapper of a judge's or reader's chat model, and its name (the spec, or
    ``backend:model``).

    Raises:
        ValueError: a spec with a backend outside :data:`JUDGE_BACKENDS`, an unknown setting, or settings given
            with a chat model (the message names the field and the allowed values).
        TypeError: ``chat`` is neither a spec string nor a ``BaseChatModel``.
    """
    if isinstance(chat, str):
        model = chat_from_spec(chat, config, overrides)
    elif isinstance(chat, BaseChatModel):
        if overrides:
            raise ValueError(f"settings {sorted(overrides)} apply to a spec only; field 'chat' is a chat model")
        model = chat
    else:
        raise TypeError(f"field 'chat' must be a spec string ({', '.join(JUDGE_BACKENDS)}[:model]) or a "
                        f"BaseChatModel, got {type(chat).__name__}")
    llm = StructuredLLM(model, call_log=CallLog(call_log) if call_log else None, max_repairs=config.max_repairs)
    return llm, chat if isinstance(chat, str) else f"{llm.backend}:{llm.model}"


class LLMJudge:
    """Judge robot answers with a chat model and the fixed rubric prompt.

    Args:
        chat: A spec (``openai:<model>``, ``ollama:<model>``, ``local``, ``replay:<log>``) or a LangChain
            ``BaseChatModel`` (e.g. ``make_chat_model("scripted", replies=[...])``).
        call_log: JSONL file that gets one line per request (raw replies and repairs included); ``None``: none.
        config: Judge settings.
        **overrides: :class:`~robochar.llm.LLMSettings` fields for a spec (``base_url``, ``seed``, ``n_ctx``, ...).

    Attributes:
        name: The spec, or the chat model's ``backend:model``.
        llm: The :class:`~robochar.llm.StructuredLLM` (its ``calls`` hold every request).

    Raises:
        ValueError: A spec with a backend outside :data:`JUDGE_BACKENDS`, or an unknown setting (the message names
            the field and the allowed values).
        TypeError: ``chat`` is neither a spec string nor a ``BaseChatModel``.
    """

    def __init__(self, chat: str | BaseChatModel, call_log: str | os.PathLike | None = None,
                 config: LLMJudgeConfig = LLMJudgeConfig(), **overrides: Any) -> None:
        self.config = config
        self.llm, self.name = structured_llm(chat, config, call_log, overrides)

    def judge_answer(self, scenario: Scenario, sfile: ScenarioFile, turn: RobotTurn) -> AnswerVerdict:
        """Label one answer by the rubric.

        Args:
            scenario: The scenario answered.
            sfile: Its scenario file.
            turn: The robot's answer (speech, action, arguments; nothing else of it is shown to the model).

        Returns:
            The :class:`AnswerVerdict`; ``evidence`` holds the model's ``reason``, the judge's name and the number
            of requests the answer took.

        Raises:
            LLMOutputError: The reply was still invalid after the repairs (the raw text is on the error and in
                the call log).
            LLMBackendError: A server judge did not answer.
        """
        facts = scenario.gold.needed_facts
        schema = reply_schema(len(facts), self.config.reason_chars)
        before = len(self.llm.calls)
        reply = self.llm.call(JUDGE_STAGE, schema, judge_messages(scenario, sfile, turn))
        return AnswerVerdict(meaning=reply.meaning, emotion_acknowledged=bool(reply.emotion_acknowledged),
                             facts={f.fact: bool(used) for f, used in zip(facts, reply.facts_used)},
                             fits=bool(reply.fits),
                             evidence={"judge": self.name, "reason": reply.reason,
                                       "requests": len(self.llm.calls) - before})
