"""The pipeline's own composed text in a prompt (its "readings"), for the copy check of :mod:`robochar.expression`.

A turn's prompt holds two kinds of text. What the robot perceives or has: the person's words and cues, its memories,
its profile and the actions it is offered. And what the pipeline composed for the LLM: the instructions, perception's
summary, the appraisal summary, the emotion and mood lines and the notes on the input. The readings are the second
kind. They are the prompt built by the same code with every part of the first kind blanked, so they always match
what the LLM was shown, in every layout (``CharacterConfig.action_prompt``). An assistant message (the LLM's own
appraisal reply, continued in the ``"continuation"`` layout) is never a reading.

Example:
    >>> blank = blank_turn_prompt(turn_prompt)                                              # doctest: +SKIP
    >>> readings_text(blank.action_messages(summary, affect, BLANK, note))                   # doctest: +SKIP
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

from langchain_core.messages import AIMessage, BaseMessage

from robochar.prompts.action import ActionPromptParts
from robochar.prompts.turn import TurnPrompt

__all__ = ["BLANK", "blank_parts", "blank_turn_prompt", "prompt_text", "readings_text"]

#: What stands in for a blanked part: a line break, which ends a segment, so no n-gram of the copy check spans it.
BLANK = "\n"


def prompt_text(messages: Sequence[BaseMessage]) -> str:
    """The text of every message of a prompt, the assistant's too (what an echo of the prompt is looked for in)."""
    return "\n".join(str(m.content) for m in messages)


def readings_text(messages: Sequence[BaseMessage]) -> str:
    """The text of the system and human messages (assistant messages are the LLM's own words, never readings).

    Args:
        messages: A prompt built from blanked parts (:func:`blank_turn_prompt`, :func:`blank_parts`).
    """
    return "\n".join(str(m.content) for m in messages if not isinstance(m, AIMessage))


def blank_turn_prompt(prompt: TurnPrompt) -> TurnPrompt:
    """The shared layout's prompt without the profile, the memories and the event (what the robot has or
    perceives); the instructions, perception, mood and notes stay.

    Args:
        prompt: The turn's :class:`robochar.prompts.turn.TurnPrompt`.
    """
    return replace(prompt, profile_text=BLANK, memories=BLANK, percept=BLANK)


def blank_parts(parts: ActionPromptParts, appraisal: str) -> ActionPromptParts:
    """The action prompt's parts without the profile, the event, the memories and the offered actions.

    Args:
        parts: The parts the action prompt was built from.
        appraisal: The appraisal summary as a reading: the summary shown, without the LLM's own intended meaning.
    """
    return replace(parts, profile_text=BLANK, percept_text=BLANK, memories=BLANK, actions=BLANK, appraisal=appraisal)
