"""The robot's voice: a character's speech generator with its style and its recent turns.

:class:`Voice` is what :mod:`robochar.character` holds: the style of its trait levels
(:func:`robochar.expression.style.style_for`), the selection bounds, and the last speeches (so a sentence is not
said twice in a row). :func:`reading_for` assembles the generator's input from the pipeline's own readings: the
perceived act, emotion, valence, sarcasm and states; the chosen action; grounding's record; the memories retrieved
this turn and the facts memory holds about the people the words name (``facts_about``, a callable, so this module
needs nothing of the memory package).
"""

from __future__ import annotations

import json

from robochar.expression.select import SelectConfig, Spoken, speak
from robochar.expression.style import Style, StyleConfig, style_for
from robochar.expression.understanding import Memory, Reading, names_in, understand


def memory_of(hit) -> Memory:
    """A retrieved memory (:class:`robochar.memory.Retrieved` or alike: ``id``, ``text``, ``kind``, ``metadata``)
    in the generator's form; an episode's own fields (who spoke, what they said) come from its stored record."""
    meta = dict(getattr(hit, "metadata", None) or {})
    fields = {}
    if meta.get("fields_json"):
        try:
            fields = json.loads(meta["fields_json"])
        except (TypeError, ValueError):
            fields = {}
    return Memory(id=str(hit.id), text=str(hit.text or ""), kind=str(getattr(hit, "kind", "") or meta.get("kind", "")),
                  subject=str(meta.get("subject") or ""), relation=str(meta.get("relation") or ""),
                  object=str(meta.get("object") or ""), people=tuple(meta.get("people") or ()),
                  objects=tuple(meta.get("objects") or ()), valence=float(meta.get("valence") or 0.0),
                  day=int(meta.get("day") or 0), hours=float(meta.get("time_hours") or 0.0),
                  speaker=str(meta.get("speaker") or fields.get("speaker") or ""),
                  said=str(fields.get("utterance") or ""), source=str(meta.get("source") or ""))


def reading_for(speaker: str, utterance: str, *, act: str = "statement", emotion: str | None = None,
                valence: float | None = None, sarcasm: bool = False, states=(), action: str = "speak_only",
                args: dict | None = None, intents=(), grounding: dict | None = None, hits=(),
                facts_about=None, robot_emotion: str | None = None, hour: float | None = None,
                descriptions: dict | None = None, emotion_valence: float | None = None,
                emotion_arousal: float | None = None) -> Reading:
    """What the robot understood this turn (the generator's input).

    Args:
        speaker, utterance: Who spoke and what they said.
        act: Perception's dialogue act of the words.
        emotion, valence, sarcasm: Perceived (None / False without emotion).
        emotion_valence, emotion_arousal: The emotion category's own valence and arousal
            (``robochar.perception.category_valences``, ``category_arousals``), or None.
        states: Bodily states perceived.
        action, args: The chosen action.
        intents: The action's intents (action space).
        grounding: Grounding's record (``Grounding.to_dict()``) or None.
        hits: This turn's retrieved memories (empty without memory).
        facts_about: ``name -> list of memories`` about a person the words name, or None (no memory).
        robot_emotion: The robot's emotion family.
        hour: The simulated hour of the day.
        descriptions: Object name -> description (to name an object in speech as it is described).
    """
    base = Reading(speaker=speaker, utterance=utterance or "", act=act or "statement", emotion=emotion,
                   valence=valence, emotion_valence=emotion_valence, emotion_arousal=emotion_arousal,
                   sarcasm=bool(sarcasm), states=list(states or ()), action=action,
                   args=dict(args or {}), action_intents=tuple(intents or ()), grounding=grounding,
                   recalled=len(list(hits)), robot_emotion=robot_emotion, hour=hour,
                   descriptions=dict(descriptions or {}))
    memories = [memory_of(h) for h in hits]
    name_facts = {}
    if facts_about is not None:
        known = {p for m in memories for p in m.people}
        for name in names_in(utterance or "", speaker, known | _capitalised(utterance)):
            found = [memory_of(h) for h in facts_about(name)]
            if found:
                name_facts[name] = found
    return understand(base, memories, name_facts)


def _capitalised(text: str) -> set[str]:
    return {w.strip(".,!?;:'\"") for w in (text or "").split() if w[:1].isupper()}


class Voice:
    """A character's speech generator.

    Args:
        levels: The five trait levels on the unit scale (None: all Medium).
        style_config: Weights of the style functions.
        select_config: Overgeneration and selection bounds.
    """

    def __init__(self, levels: dict | None, style_config: StyleConfig | None = None,
                 select_config: SelectConfig | None = None) -> None:
        self.style: Style = style_for(levels, style_config)
        self.config = select_config or SelectConfig()
        self.history: list[str] = []

    def say(self, reading: Reading, rng, remember: bool = True) -> Spoken:
        """The speech for ``reading``; ``remember`` adds it to the recent turns."""
        spoken = speak(reading, self.style, rng, self.history, self.config)
        if remember and spoken.text:
            self.history = (self.history + [spoken.text])[-self.config.history:]
        return spoken
