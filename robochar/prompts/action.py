"""The messages of the action call (LLM call 2) in the layouts before the shared one.

Three layouts, chosen by ``CharacterConfig.action_prompt``:

* ``"shared"`` (default): one system prompt and one context for both calls of the turn, each call's own request
  last; built by :mod:`robochar.prompts.turn`, not here.
* ``"separate"`` (the layout of the sweeps recorded before ``"shared"``): the action's own system prompt
  (``action_system``) and one human message (``action``) that repeats the event and the memories.
* ``"continuation"``: the appraisal's messages, the appraisal reply as the assistant's turn, then one human message
  (``action_continue``) with the action instructions, the appraisal summary, the emotion and mood and the offered
  actions. The event and the memories are not repeated, and the whole appraisal exchange is a prefix that a
  prefix-caching backend (llama.cpp's KV cache, OpenAI-compatible servers, Ollama) has already evaluated, so the call
  evaluates only its new message. It changes the prompt, so its replies differ from the separate layout's.

Without a usable appraisal reply (the appraisal fell back) the continuation layout sends the separate one.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass

from langchain_core.messages import AIMessage, BaseMessage, HumanMessage, SystemMessage

from robochar.prompts.parts import appraisal_line
from robochar.prompts import render

__all__ = ["ACTION_PROMPTS", "ActionPromptParts", "action_messages", "check_action_prompt", "salvage_action_reply"]

ACTION_PROMPTS = ("shared", "separate", "continuation")


def check_action_prompt(layout: str) -> str:
    """``layout`` if it is one of :data:`ACTION_PROMPTS`, else a ``ValueError`` naming the allowed values."""
    if layout not in ACTION_PROMPTS:
        raise ValueError(f"CharacterConfig.action_prompt must be one of {', '.join(ACTION_PROMPTS)}; got {layout!r}")
    return layout


@dataclass(frozen=True)
class ActionPromptParts:
    """The texts the action prompt is made of (all already rendered by the pipeline).

    Attributes:
        name: The robot's name.
        profile_text: The profile block of the system prompt.
        percept_text: The event as the robot perceives it.
        note: Notes on the input (empty utterance, suspected injection), or "".
        appraisal: The appraisal summary (:meth:`robochar.appraisal.Appraisal.summary`), or "" to leave the
            appraisal line out.
        affect: The emotion and mood lines, or "" without emotion.
        feel: The thought instruction's feeling clause, or "" without emotion.
        memories: The retrieved memories as text.
        actions: The offered actions, most fitting first.
        speaker: The person's name.
        speech: Whether the reply holds the robot's speech (False: the structure composes it; lead ``structure``).
    """

    name: str
    profile_text: str
    percept_text: str
    note: str
    appraisal: str
    affect: str
    feel: str
    memories: str
    actions: str
    speaker: str
    speech: bool = True


def action_messages(layout: str, parts: ActionPromptParts, appraisal_messages: Sequence[BaseMessage] = (),
                    appraisal_reply: str | None = None) -> list[BaseMessage]:
    """The action call's messages in ``layout``.

    Args:
        layout: One of :data:`ACTION_PROMPTS`.
        parts: The prompt's texts.
        appraisal_messages: The appraisal call's messages (continuation only).
        appraisal_reply: The appraisal reply's raw text as the model wrote it (continuation only); ``None`` when the
            appraisal fell back, which sends the separate layout.

    Returns:
        The messages, system message first.
    """
    if check_action_prompt(layout) == "shared":
        raise ValueError("action_messages: the shared layout is built by robochar.prompts.turn.TurnPrompt")
    if layout == "continuation" and appraisal_reply and appraisal_messages:
        human = render("action_continue", speaker=parts.speaker, feel=parts.feel, note=parts.note,
                       speech_field=speech_field(parts.speaker, parts.speech),
                       appraisal_line=appraisal_line(parts.appraisal), affect=parts.affect, actions=parts.actions)
        return [*appraisal_messages, AIMessage(content=appraisal_reply), HumanMessage(content=human)]
    system = render("action_system", name=parts.name, profile=parts.profile_text)
    human = render("action", percept=parts.percept_text, note=parts.note,
                   appraisal_line=appraisal_line(parts.appraisal), affect=parts.affect, feel=parts.feel,
                   memories=parts.memories, actions=parts.actions, speaker=parts.speaker,
                   speech_field=speech_field(parts.speaker, parts.speech))
    return [SystemMessage(content=system), HumanMessage(content=human)]


def speech_field(speaker: str, asked: bool) -> str:
    """The reply's speech instruction (``speech_field.txt``), or "" when the LLM is not asked for speech."""
    return render("speech_field", speaker=speaker) if asked else ""


def salvage_action_reply(raw: str) -> tuple[str | None, dict, str, str]:
    """Best-effort (action name or None, args, thought, speech) from an invalid reply; data only, never executed."""
    try:
        data = json.loads(raw)
    except (json.JSONDecodeError, TypeError):
        return None, {}, "", ""
    if not isinstance(data, dict):
        return None, {}, "", ""
    action = data.get("action")
    name, args = None, {}
    if isinstance(action, dict):
        args = {k: v for k, v in action.items() if k != "name"}
        name = action.get("name")
    elif isinstance(action, str):
        name = action
        args = data.get("args") if isinstance(data.get("args"), dict) else {}
    text = lambda k: data[k].strip() if isinstance(data.get(k), str) else ""  # noqa: E731
    return name, args, text("thought"), text("speech")
