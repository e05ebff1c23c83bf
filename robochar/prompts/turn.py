"""The ``"shared"`` layout of a turn's two LLM calls: one system prompt and one context, then each call's request.

A turn asks the LLM twice (the appraisal, then the action). In this layout (``CharacterConfig.action_prompt``, the
default) both calls are one prompt up to their last part:

1. the system prompt (``turn_system``): who the robot is and the instructions of both calls. It is the same in every
   call of a robot, so it is evaluated once per run and then read from the cache (a catalogue of every action here
   was measured and dropped: the deeper context made every later token slower, ``docs/llm.md``);
2. the turn's context (``turn_context``): the retrieved memories (in the order they were stored, oldest first, so a
   memory retrieved again sits where it sat before), the event, perception and mood. It is the same in both calls of
   a turn;
3. the call's own request: ``turn_appraisal`` (the emotion candidates) or ``turn_action`` (the appraisal summary,
   the emotion and mood, the actions offered now, most fitting first, with the values their arguments may take).

Stable parts come first, so a prefix-caching backend (llama.cpp's KV cache, OpenAI-compatible servers, Ollama)
evaluates the system prompt once per run and the context once per turn (``benchmarks/turn.py`` measures it). Without
emotion the perception, mood, emotion field and emotion lines are left out, nothing else changes (as in the other
layouts).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from langchain_core.messages import BaseMessage, HumanMessage, SystemMessage

from robochar.prompts.parts import appraisal_line
from robochar.prompts import render

__all__ = ["TurnPrompt", "offered_actions", "oldest_first"]

#: An argument with more allowed values than this is offered as "a thing at hand" (the reply grammar still holds
#: it to the allowed values); shorter lists are spelled out.
MAX_LISTED_VALUES = 6


def offered_actions(space, names: Sequence[str], scene: Sequence[str]) -> str:
    """The actions offered now, in the given order (most fitting first), with the values their arguments may take.

    The things at hand are listed once; an argument that may be nearly any of them says so instead of listing them
    again (the reply's schema holds it to the allowed values either way).

    Args:
        space: A :class:`robochar.actions.ActionSpace`.
        names: The offered actions' names, most fitting first.
        scene: The objects in the scene.
    """
    at_hand = [o for o in scene if o in space.objects]
    header = [f"Things at hand: {', '.join(at_hand) if at_hand else '(none)'}.",
              "Actions you can take now, the most fitting first:"]
    return "\n".join(header + [space.describe(list(names), list(scene), max_listed=MAX_LISTED_VALUES)])


def oldest_first(hits: Sequence) -> list:
    """Retrieved memories in the order they were stored (``time_hours`` of their metadata, then id).

    Args:
        hits: :class:`robochar.memory.Retrieved` results, in any order.
    """
    return sorted(hits, key=lambda h: (float(h.metadata.get("time_hours", 0.0)), h.id))


@dataclass(frozen=True)
class TurnPrompt:
    """The two calls' shared system prompt and context of one turn.

    Attributes:
        name: The robot's name.
        profile_text: The profile block.
        memories: The retrieved memories as text, oldest first.
        percept: The event as the robot perceives it, with place and time.
        note: Notes on the input (empty utterance, suspected injection), or "".
        perception: What perception measured, or "" without emotion.
        mood: The mood before the turn, or "" without emotion.
        emotion: Whether the robot perceives emotion (the emotion field and lines are left out otherwise).
        speech: Whether the action reply holds the robot's speech (False with lead ``structure``).
    """

    name: str
    profile_text: str
    memories: str
    percept: str
    note: str
    perception: str
    mood: str
    emotion: bool = True
    speech: bool = True

    def _head(self) -> list[BaseMessage]:
        system = render("turn_system", name=self.name, profile=self.profile_text,
                        emotion_field=render("appraisal_emotion_field") if self.emotion else "",
                        feel=render("action_feel").rstrip("\n") if self.emotion else "",
                        speech_field=render("speech_field", speaker="the person") if self.speech else "")
        perception = render("appraisal_perception", perception=self.perception) if self.emotion else ""
        mood = render("appraisal_mood", mood=self.mood) if self.emotion else "\n"
        context = render("turn_context", memories=self.memories, percept=self.percept,
                         note=f"{self.note}\n" if self.note else "", perception=perception, mood=mood)
        return [SystemMessage(content=system), HumanMessage(content=context)]

    def appraisal_messages(self, candidates: list[str] | None) -> list[BaseMessage]:
        """The appraisal call: system prompt, then the context and the request in one human message.

        Args:
            candidates: Allowed values of the person's emotion (perception's top candidates), or ``None``.
        """
        system, context = self._head()
        tail = f"The person's emotion is one of: {', '.join(candidates)}.\n" if self.emotion and candidates else ""
        return [system, HumanMessage(content=context.content + render("turn_appraisal", candidates=tail))]

    def action_messages(self, appraisal: str, affect: str, actions: str, note: str = "") -> list[BaseMessage]:
        """The action call: the same system prompt and context, then its own request.

        Args:
            appraisal: The appraisal summary, or "" to leave the appraisal line out.
            affect: The emotion and mood lines, or "" without emotion.
            actions: The actions offered now with their argument values, most fitting first.
            note: The action call's notes on the input, or "".
        """
        system, context = self._head()
        tail = render("turn_action", appraisal_line=appraisal_line(appraisal), affect=affect,
                      note=f"{note}\n" if note else "", actions=actions)
        return [system, HumanMessage(content=context.content + tail)]
