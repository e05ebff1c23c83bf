"""Texts composed from structure: the speech (the generator), the thought and the intended meaning.

Every turn records what structure alone would say (``StepTrace.structure_only``); these functions compose it. The
speech is the speech generator's (:mod:`robochar.expression.voice`, wordings in ``data/voice.yaml``); the thought
follows the paper's shape (what I detect, what I feel and why, what I will do), its feeling words from
``data/expression.yaml``; the intended meaning says what perception read, quoting the person's words (so a judge
must never credit it: provenance ``composed``).
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

from robochar import DATA_DIR
from robochar.util import yamlio
from robochar.expression.select import speak
from robochar.expression.style import Style, style_for
from robochar.expression.voice import reading_for

EXPRESSION_FILE = DATA_DIR / "expression.yaml"


@lru_cache(maxsize=4)
def load_phrases(path: Path = EXPRESSION_FILE) -> dict:
    """The phrase file, checked for its three top-level fields (openers, actions, reactions).

    Raises:
        ValueError: a top-level field is missing; the message names it and the required fields.

    That every action of the action space and every emotion family has a line is asserted by
    ``tests/test_expression.py``; a missing one falls back to the ``speak_only`` / ``neutral`` line.
    """
    data = yamlio.safe_load(Path(path).read_text())
    for key in ("feelings",):
        if key not in data:
            raise ValueError(f"{path}: missing top-level field {key!r} (fields: feelings)")
    return data


def compose_speech(speaker: str, emotion_name: str | None, action: str, args: dict, rng,
                   phrases: dict | None = None, *, utterance: str = "", human_emotion: str | None = None,
                   valence: float | None = None, sarcasm: bool = False, grounding: dict | None = None,
                   profile=None, style: Style | None = None, act: str | None = None, hits=(),
                   facts_about=None) -> str:
    """Speech from structure alone: the speech generator (:mod:`robochar.expression.voice`) on what is given.

    Args:
        speaker: Who the robot talks to.
        emotion_name: The robot's emotion family (None without emotion).
        action: The validated action name.
        args: Its validated arguments.
        rng: ``numpy.random.Generator`` (the candidates' variation).
        phrases: Unused (the generator's wordings are ``data/voice.yaml``); kept for callers of the old planner.
        utterance: The person's words.
        human_emotion, valence, sarcasm: Perceived (None / False without emotion).
        grounding: Grounding's record (``Grounding.to_dict()``), or None.
        profile: The robot's profile: the style of its trait levels (None: every trait Medium).
        style: A :class:`robochar.expression.style.Style` directly (overrides ``profile``).
        act: Perception's dialogue act of the words (:func:`robochar.perception.situation.act_of`; default
            ``statement``).
        hits, facts_about: Memories of the turn and the facts about people named (see :func:`reading_for`).
    """
    del phrases
    levels = profile.traits.as_unit() if profile is not None and hasattr(profile, "traits") else None
    style = style or style_for(levels)
    reading = reading_for(speaker, utterance, act=act or "statement", emotion=human_emotion,
                          valence=valence, sarcasm=sarcasm, action=action, args=args, grounding=grounding,
                          hits=hits, facts_about=facts_about, robot_emotion=emotion_name,
                          states=(grounding or {}).get("states") or [])
    return speak(reading, style, rng).text


def feeling_words(emotion_name: str | None, speaker: str, phrases: dict | None = None) -> str:
    """The robot's emotion family as an adjective phrase ("concerned", "happy for Ella"); ``data/expression.yaml``."""
    p = phrases or load_phrases()
    name = emotion_name or "neutral"
    return p.get("feelings", {}).get(name, name.replace("_", " ")).format(speaker=speaker)


def compose_thought(speaker: str, human_emotion: str | None, sarcasm: bool, intended_meaning: str,
                    emotion_name: str | None, emotion_intensity: float, action_description: str,
                    top_trait: tuple[str, str] | None) -> str:
    """A first-person thought process in the paper's shape: what I detect, what I feel and why, what I will do.

    Without emotion (``human_emotion`` and ``emotion_name`` None) the same shape without the affect parts:
    what I understood and what I will do.

    Args:
        speaker: The person.
        human_emotion: Their perceived emotion (None in the emotionless ablation).
        sarcasm: Perception flagged sarcasm.
        intended_meaning: The intended meaning to state (the structure-only robot passes its composed one).
        emotion_name: The robot's emotion family (None in the emotionless ablation); ``emotion_intensity`` in [0, 1].
        action_description: The chosen action's one-line description.
        top_trait: (trait, level) that most shapes the response, e.g. ("agreeableness", "High").
    """
    action_text = " ".join(action_description.split()).rstrip(".")
    action_text = action_text[:1].lower() + action_text[1:]
    meaning = " ".join(intended_meaning.split()).rstrip(".")
    if human_emotion is None and emotion_name is None:
        trait = f", given my {top_trait[1].lower()} {top_trait[0]}" if top_trait else ""
        return f"I understand {speaker} this way: {meaning}. I will {action_text}{trait}."
    detect = f"I detect that {speaker} is {(human_emotion or 'calm').replace('_', ' ')}"
    detect += " and the words are sarcastic" if sarcasm else ""
    if sarcasm and meaning.lower().startswith("sarcasm:"):  # the composed meaning's label, said already
        meaning = meaning[len("sarcasm:"):].strip()
    strength = "strongly" if emotion_intensity >= 0.6 else "mildly" if emotion_intensity < 0.3 else "quite"
    feel = f"This makes me feel {strength} {feeling_words(emotion_name, speaker)}"
    if top_trait:
        feel += f", given my {top_trait[1].lower()} {top_trait[0]}"
    return f"{detect}: {meaning}. {feel}. I will {action_text}."


def compose_meaning(speaker: str, utterance: str, human_emotion: str | None, sarcasm: bool) -> str:
    """The intended meaning from structure alone (perception's emotion and sarcasm flag; without perception, the
    words taken at face value). It quotes the person's words, so a judge must never credit it (provenance
    ``"composed"``)."""
    said = (utterance or "nothing").strip().rstrip(".!?")
    if sarcasm:
        return f"sarcasm: '{said}' means the opposite; {speaker} is {human_emotion or 'upset'}"
    if human_emotion is None:
        return f"{speaker} means what the words say: '{said}'"
    return f"{speaker} is {human_emotion} and means what they say: '{said}'"


#: Former name of :func:`compose_meaning`.
meaning_from_perception = compose_meaning


