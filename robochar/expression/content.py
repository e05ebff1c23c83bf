"""Content planning: the speech acts of a turn, chosen from what the robot understood, before any wording.

:func:`plan_acts` reads a :class:`robochar.expression.understanding.Reading` and returns the acts to say, in order,
each marked required (said whatever the personality) or optional (said by a more talkative character: the style's
``verbosity`` decides how many). The rules are general; each names the part of the reading it rests on:

* **answer or decline a request** (grounding's request, followed or vetoed by a memory, with the memory's reason
  and what is done instead);
* **greet** (the words are a greeting), **see off** (a farewell: the person is leaving), **thank back** (thanks);
* **name the feeling** (perceived emotion and valence; never without emotion) or a **bodily state** perceived;
* **link** a person the words name to what memory says of them;
* **say the understood meaning** where it differs from the words: sarcasm read as its opposite (about the event
  the words point to, when memory knows it), good news about a remembered worry (the worry is over);
* **encourage** a person leaving for a remembered event, **remind** them of what memory says they need to take;
* **comfort**, **celebrate** or **tease** (a playful character only: a joke about the situation or itself);
* **announce the action** (what the arm does, with its object, "your favourite" where memory says so);
* **ask what happened** on a bad moment when no memory was retrieved (a robot that was not there asks);
* **suggest an order** (food first, rest first) for an orderly character when the action feeds or rests.

Without emotion (``Reading.plain``) no feeling is named and no sarcasm read: the robot acknowledges what it heard,
says what it knows and what it does.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from robochar.expression.understanding import Reading, points_back

#: Actions that put food in front of the person (a "food first" suggestion goes with them).
NOURISHING = ("serve_dish", "slide_plate", "open_cabinet")
#: Words of arriving home ("I'm home", "I'm back", "back again"): a greeting that welcomes back.
_RETURN = re.compile(r"\b(i\W?m|i am|we\W?re|we are) (home|back)\b|\bback (again|home)\b", re.IGNORECASE)
#: Actions whose line is the act itself (nothing to announce).
SILENT = ("speak_only", "wave", "tap_counter")


@dataclass(frozen=True)
class Act:
    """One speech act: its kind (a key of the wordings file), required or optional, and its slot values."""

    kind: str
    required: bool = True
    slots: dict = field(default_factory=dict)


def _request(reading: Reading) -> tuple[dict | None, bool, str]:
    """(request, vetoed, reason) from grounding."""
    g = reading.grounding or {}
    req = g.get("request") or None
    if not req or not req.get("action") or req.get("action") == "speak_only":
        return None, False, ""
    vetoed = bool(req.get("vetoed_by"))
    return req, vetoed, str(req.get("reason") or "") if vetoed else ""


def _item_to_take(reading: Reading) -> str:
    """An object memory proposes handing over as the person leaves (grounding's best memory proposal of an item
    the chosen action hands over, or that action's own object)."""
    g = reading.grounding or {}
    if reading.action in ("hand_over", "hold_up", "fetch") and reading.args.get("object"):
        first = g.get("first") or {}
        if first.get("source") == "memory" and first.get("args", {}).get("object") == reading.args["object"]:
            return reading.args["object"]
    for p in g.get("proposals") or []:
        if p.get("action") == "hand_over" and p.get("args", {}).get("object"):
            return p["args"]["object"]
    return ""


#: States whose notice says what the action should answer ("You need food" goes with food, not with a glass of
#: water): noticed only when the action is what grounding proposed for the state, or the robot only speaks.
ANSWERED_STATES = ("hungry", "thirsty")


def _noticed(reading: Reading) -> list[str]:
    """The perceived states to notice aloud (not the emotion itself; a hunger or thirst only when answered)."""
    g = reading.grounding or {}
    answered = bool(g.get("followed_perception")) or reading.action in SILENT
    return [s for s in reading.states if s != (reading.emotion or "") and (s not in ANSWERED_STATES or answered)]


def plan_acts(reading: Reading, teases: bool) -> list[Act]:
    """The acts of the turn, in the order they are said.

    Args:
        reading: What the robot understood.
        teases: The character is playful enough to tease (:attr:`robochar.expression.style.Style.teases`).
    """
    acts: list[Act] = []
    mood, plain = reading.mood, reading.plain
    acting = reading.action not in SILENT
    action_act = Act("action", required=acting)
    req, vetoed, reason = _request(reading)
    named = [(w, f) for w, f in reading.named if f]
    # a link is said on good news (with the event it is tied to: "So Mike came through on the fluids final!", which
    # also says the worry is over) and for the plain robot; on a bad moment it is optional
    link = [Act("link", required=plain or mood == "good", slots={"who": w, "fact": f}) for w, f in named[:1]]
    link += [Act("greet_guest", slots={"who": w}) for w in reading.guests[:1]]

    if req is not None:
        if vetoed:
            acts.append(Act("decline", slots={"request": req, "reason": reason}))
            if acting:
                acts += [Act("instead", required=False), action_act]
            return acts
        if not plain and mood == "bad":
            acts.append(Act("feel_bad", required=False))
        acts.append(Act("answer"))
        states = _noticed(reading) if not plain else []
        if states:
            acts.append(Act("notice", required=False, slots={"state": states[0]}))
        acts += [action_act] + link
        return acts

    if reading.act == "farewell":
        item = _item_to_take(reading)
        acts.append(Act("farewell", required=not item))
        if not plain and mood == "bad":
            acts.append(Act("feel_bad", required=False))
        if teases and not plain:
            acts.append(Act("tease_leaving", required=False))
        if item:
            acts.append(Act("remind", slots={"obj": item}))
        if not plain and mood == "bad":
            acts.append(Act("encourage_nervous", slots={"topic": reading.topic}))
        elif not plain and reading.topic:
            acts.append(Act("encourage", required=False, slots={"topic": reading.topic}))
        if acting and reading.action not in ("hand_over",):
            acts.append(action_act)
        return acts

    if reading.act == "greeting":
        returning = bool(_RETURN.search(reading.utterance or ""))
        morning = reading.hour is not None and reading.hour < 11.0
        acts.append(Act("greet_return" if returning else "greet_morning" if morning else "greet"))
    elif reading.act == "thanks":
        acts.append(Act("thanks"))
    if plain:
        if reading.act not in ("greeting", "thanks"):
            acts.append(Act("noted"))
        return acts + link + [action_act]

    states = _noticed(reading)
    if mood == "bad":
        acts.append(Act("feel_bad", required=not states))
        if states:
            acts.append(Act("notice", slots={"state": states[0]}))
        acts += link
        if reading.sarcasm:
            acts.append(Act("meaning_bad", slots={"topic": reading.topic}))
        elif reading.topic and not named:
            acts.append(Act("meaning_topic_bad", slots={"topic": reading.topic}))
        # a joke lifts an aroused bad mood (frustration, annoyance), not a low one (sadness, disappointment, grief):
        # there teasing clashes with what the person shows (Martin et al. 2003: affiliative humour needs a
        # listener open to it)
        if teases and not (reading.emotion_arousal is not None and reading.emotion_arousal < 0):
            acts += [Act("tease_bad", required=False), Act("care", required=False)]
        acts.append(Act("comfort", required=not acting))
        acts.append(action_act)
        if reading.recalled == 0 and not reading.topic and (reading.sarcasm or points_back(reading.utterance)):
            acts.append(Act("ask_what"))  # the words point to something the robot was not there for
        elif reading.action in NOURISHING:
            acts.append(Act("plan_food", required=False))
        elif "tired" in states:
            acts.append(Act("rest", required=False))
        return acts
    if mood == "good":
        if reading.act != "thanks":
            # praise ("well done") for a remembered worry now over; else shared joy
            acts.append(Act("praise" if reading.topic and reading.worry else "celebrate"))
        acts.append(Act("feel_good"))
        acts += link
        if reading.topic and reading.worry:  # said by the link already when a named person is tied to the event
            acts.append(Act("meaning_good", required=not (named and reading.topic), slots={"topic": reading.topic}))
        elif reading.topic:
            acts.append(Act("good_news", required=False, slots={"topic": reading.topic}))
        if teases:
            acts.append(Act("tease_good", required=False))
        acts.append(action_act)
        return acts
    # neutral
    if states:
        acts.append(Act("notice", slots={"state": states[0]}))
    elif reading.act not in ("greeting", "thanks") and not named and not acting:
        acts.append(Act("ask"))
    acts += link + [action_act]
    if "tired" in states and reading.action not in NOURISHING:
        acts.append(Act("rest", required=False))
    return acts
