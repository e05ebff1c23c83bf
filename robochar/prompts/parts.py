"""The pieces of text every prompt layout of a turn is made of: the profile, the retrieved memories, the mood and the
appraisal line of the action call.

The three layouts (``CharacterConfig.action_prompt``: shared, separate, continuation) put them in different places;
the texts themselves are the same, so they are written here once.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from robochar.emotion import PAD
from robochar.prompts import render

__all__ = ["appraisal_line", "memories_text", "mood_text", "profile_text"]


def profile_text(profile: Any) -> str:
    """The profile for prompts: name, traits, extra words, description and speaking style.

    Short prompts decode faster on the embedded model, so the per-trait behaviour texts are left to the profile file.

    Args:
        profile: A :class:`robochar.personality.CharacterProfile`.
    """
    lines = [f"Name: {profile.name}",
             "Big Five: " + ", ".join(f"{t} {lvl}" for t, lvl in profile.traits.as_labels().items())]
    if profile.extra_specification:
        lines.append("Extra specification: " + ", ".join(profile.extra_specification))
    lines += [f"Description: {profile.description}"] if profile.description else []
    lines += [f"Speaking style: {profile.speaking_style}"] if profile.speaking_style else []
    return "\n".join(lines)


def memories_text(memories: Sequence[Any], max_chars: int) -> str:
    """One line per memory, ``[id] text`` with the text cut at ``max_chars`` characters; ``(nothing)`` for none.

    Args:
        memories: Objects with ``id`` and ``text`` (retrieved memories, in the order they are shown).
        max_chars: Characters of text kept per memory.
    """
    if not memories:
        return "(nothing)"
    return "\n".join(f"[{m.id}] {m.text[:max_chars]}" for m in memories)


def mood_text(mood: PAD | None) -> str:
    """The mood as its label and PAD values (``relaxed (pleasure +0.10, arousal -0.15, dominance +0.80)``), or
    ``(none)`` without emotion."""
    if mood is None:
        return "(none)"
    return f"{mood.label()} (pleasure {mood.pleasure:+.2f}, arousal {mood.arousal:+.2f}, " \
           f"dominance {mood.dominance:+.2f})"


def appraisal_line(summary: str) -> str:
    """The action call's appraisal line (template ``action_appraisal``: ``Your appraisal: <summary>`` and a newline),
    or "" when there is no summary to show (the emotionless robot whose appraisal fell back: nothing of the LLM's is
    left to show).

    Args:
        summary: The appraisal as the action call shows it (:meth:`robochar.appraisal.Appraisal.summary`), or "".
    """
    return render("action_appraisal", appraisal=summary) if summary else ""
