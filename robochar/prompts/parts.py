"""The pieces of text every prompt layout of a turn is made of: the profile, the retrieved memories, the event as the
robot perceives it, the notes on its input, the mood, the emotion and mood lines and the appraisal of the action call.

The three layouts (``CharacterConfig.action_prompt``: shared, separate, continuation) put them in different places;
the texts themselves are the same, so they are written here once.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from robochar.emotion import PAD
from robochar.prompts import render

__all__ = ["affect_text", "appraisal_line", "appraisal_summaries", "input_note", "memories_text", "mood_text",
           "percept_line", "percept_text", "profile_text"]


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


def percept_text(percept: Any, emotion: bool) -> str:
    """The percept as the robot perceives it: with its cues, or (emotion off) the words only."""
    return percept.describe() if emotion else f'{percept.speaker}: "{percept.utterance}"'


def percept_line(percept: Any, emotion: bool) -> str:
    """The percept as perceived, with place and time (the event in the appraisal prompt and the shared one)."""
    return f"{percept_text(percept, emotion)} ({percept.location}, {percept.time})"


def input_note(stage: str, flags: Sequence[str], speaker: str) -> str:
    """The ``stage`` call's notes on the input, one a line (templates ``<stage>_note_injection`` for a suspected
    injection, ``<stage>_note_empty`` for an empty utterance), or ""."""
    parts = []
    if "injection_suspected" in flags:
        parts.append(render(f"{stage}_note_injection", speaker=speaker).strip())
    if "empty_utterance" in flags:
        parts.append(render(f"{stage}_note_empty", speaker=speaker).strip())
    return "\n".join(parts)


def affect_text(emotion: Any, mood: PAD | None) -> str:
    """The action call's emotion and mood lines (template ``action_affect``); ``emotion`` may be None."""
    return render("action_affect", emotion=emotion.describe() if emotion else "", mood=mood_text(mood))


def appraisal_summaries(appraisal: Any, meaning_prov: str, emotion: bool) -> tuple[str, str]:
    """The appraisal summary (shown, reading): as the action call shows it and the episode stores it, and as a
    reading of the pipeline's for the copy check.

    The robot with emotion is shown the whole summary. The emotionless robot sees only what it perceives and its
    own LLM appraisal: a meaning the pipeline composed (``composed``, ``fallback``) is left out, and a fallen-back
    appraisal (nothing of the LLM's) is not shown at all. As a reading for the copy check the LLM's own meaning
    (``llm``) is left out: repeating its own words is not copying the pipeline.
    """
    own = meaning_prov in ("llm", "copied")
    if emotion or own:
        shown = appraisal.summary()
    else:
        shown = "" if appraisal.source == "fallback" else appraisal.summary(meaning=False)
    reading = appraisal.summary(meaning=False) if shown and meaning_prov == "llm" else shown
    return shown, reading
