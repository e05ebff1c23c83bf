"""The sentence planner of the composed speech: a dialogue act chosen from the situation, then grammatical templates.

When the LLM's speech is unusable (and every turn for the structure-only robot) the speech is composed from
structure. Its content is a sequence of dialogue acts chosen from the moment, never a fixed opener per emotion family:

* answer a request (the grounding's ``request``, followed), or offer an alternative and say why (not followed);
* greet (the words are a greeting) or see the person off (the words take leave: "time to go", "I'll be back");
* remind of a remembered object (the grounding's ``memory``);
* comfort (negative valence; sarcasm read as its opposite), celebrate (positive valence), acknowledge (neither);
* tease, for a personality whose way it is only; on a bad, sarcastic or leave-taking moment always followed by care;
* notice a perceived bodily state (tired, hungry, ...), which also shaped the action;
* ask what happened, on a bad or sarcastic moment when no memory was retrieved (the robot knows nothing of the
  context: a robot without memory asks, as a person who was not there would);
* ask, only when nothing is known (no perceived state, no request, no memory, the robot only speaks).

The robot without emotion perceives no emotion or valence (``valence=None``): its acts are plain and name no feeling.
Then comes the line of the chosen action (by moment: "Dinner will be ready when you're back" to someone leaving).
Phrases are the ``speech`` and ``actions`` sections of ``data/expression.yaml``; fields are filled with clean words
only (``ice_cream_bowl`` -> "ice cream bowl", ``student_id`` -> "student ID"). The planner never quotes the person.

``grounding`` (optional, filled elsewhere) is ``{"request": {"action", "args", "text"} | None, "followed_request":
bool | None, "alternative_reason": str | None, "memory": {"id", "text", "object"} | None, "states": [perceived
bodily states]}``. A perceived state (tired, hungry, thirsty, cold, unwell, relieved) is noticed after the opening
act ("You look worn out, Ben.") unless the opening already names it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

#: Upper-cased words inside object names.
_ACRONYMS = {"id": "ID", "tv": "TV", "usb": "USB", "pc": "PC"}
_TIMES = {1: "once", 2: "twice", 3: "three times"}
_WHEN = re.compile(r"\b((?:last|this|that) (?:semester|term|week|month|year|time|night|morning|evening|exam)|"
                   r"yesterday)\b", re.IGNORECASE)
_FIELD = re.compile(r"\{(\w+)\}")
_CLEAN = re.compile(r"^[A-Za-z][A-Za-z0-9' ,-]*$")
_LOWER_FIRST = {"no", "not", "the", "a", "an", "it", "its", "there", "this", "that", "too", "you", "they", "he",
                "she", "we", "my", "your", "their", "his", "her", "because", "since"}
#: Actions a reminder of a remembered object goes with (handing it, showing it, stopping at the door, words only).
REMIND_ACTIONS = ("hand_over", "hold_up", "fetch", "block_door", "speak_only")
DEFAULTS = {"drink": "tea", "object": "snack", "container": "glass", "style": "dance", "times": "twice",
            "request": "do that", "reason": "", "when": "last time"}


def words_of(value) -> str:
    """A value as clean words: underscores to spaces, known acronyms upper-cased, tap counts as words."""
    if isinstance(value, bool):
        return ""
    if isinstance(value, int):
        return _TIMES.get(value, "a few times")
    return " ".join(_ACRONYMS.get(w.lower(), w) for w in str(value).replace("_", " ").split())


def clean_clause(text: str | None) -> str:
    """A free-text reason reduced to a clause fit to follow a colon ("" when it is not clean words)."""
    text = " ".join(str(text or "").replace("_", " ").replace(": ", ", ").split()).rstrip(".!?;:, ")
    if not text or len(text) > 120 or not _CLEAN.match(text):
        return ""
    first = text.split()[0]
    return text[:1].lower() + text[1:] if first.lower() in _LOWER_FIRST else text


def first_clause(text: str | None) -> str:
    """The reason's first clause ("Priya is lactose intolerant: cow's milk ..." -> "Priya is lactose intolerant"),
    so the line that follows it (what the robot does instead) still fits the speech."""
    text = re.sub(r"\b(said|says|told (?:him|her|me|them|us))\s*:\s*", r"\1 ", str(text or ""))  # "X said: rule"
    return re.split(r"\s*(?::|;|,\s+so\b|\s+so\s+(?=she|he|they|i|we)\b|\s+and\s+|—|\s-\s)\s*", text,
                    maxsplit=1)[0]


def speech_grounding(grounding) -> dict | None:
    """The grounding in the planner's form ({request, followed_request, alternative_reason, memory}).

    Accepts that form, or a :class:`robochar.actions.grounding.Grounding` (or its ``to_dict()``): a vetoed request's
    ``reason`` becomes the alternative's reason, and the best memory proposal that names an object the memory.
    """
    if grounding is None:
        return None
    g = grounding.to_dict() if hasattr(grounding, "to_dict") else dict(grounding)
    out = {"request": g.get("request"), "followed_request": g.get("followed_request"),
           "alternative_reason": g.get("alternative_reason"), "memory": g.get("memory"),
           "states": list(g.get("states") or []), "recalled": g.get("recalled")}
    request = g.get("request") or {}
    if out["alternative_reason"] is None and request.get("vetoed_by"):
        out["alternative_reason"] = request.get("reason")
        out["followed_request"] = False if out["followed_request"] is None else out["followed_request"]
    if out["memory"] is None and g.get("proposals"):
        best = g["proposals"][0]
        obj = next((v for k, v in (best.get("args") or {}).items() if k == "object"), None)
        if obj:
            out["memory"] = {"id": best.get("memory_id"), "text": best.get("text", ""), "object": obj,
                             "followed": bool(g.get("followed_memory"))}
    return out


@dataclass(frozen=True)
class Situation:
    """What the planner knows of the turn.

    Attributes:
        speaker: The person.
        utterance: Their words (used to read a greeting or a leave-taking; never quoted).
        human_emotion: Their perceived emotion (None without emotion).
        valence: Their perceived valence in [-1, 1] (None without emotion: then every act is plain).
        sarcasm: Perception flagged sarcasm.
        action, args: The chosen action and its arguments.
        grounding: What was asked and what is remembered (module docstring), or None.
        style: The personality's way of speaking: ``tease``, ``warm``, ``practical`` or ``plain``.
        robot_emotion: The robot's emotion family (None without emotion).
    """

    speaker: str
    utterance: str = ""
    human_emotion: str | None = None
    valence: float | None = None
    sarcasm: bool = False
    action: str = "speak_only"
    args: dict = field(default_factory=dict)
    grounding: dict | None = None
    style: str = "plain"
    robot_emotion: str | None = None


def speaking_style(profile, phrases: dict) -> str:
    """The profile's way of speaking (``phrases["speech"]["styles"]``): the style whose words its description,
    speaking style and extra words use most; ``plain`` when none (the neutral profile) or no profile."""
    if profile is None:
        return "plain"
    text = " ".join([getattr(profile, "speaking_style", ""), getattr(profile, "description", ""),
                     " ".join(getattr(profile, "extra_specification", []) or [])]).lower()
    words = re.findall(r"[a-z]+", text)
    scores = {style: sum(words.count(w) for w in keys) for style, keys in phrases["speech"]["styles"].items()}
    best = max(scores, key=lambda s: scores[s]) if scores else "plain"
    return best if scores.get(best) else "plain"


def _has(words: str, keys) -> bool:
    low = " " + " ".join(re.findall(r"[a-z']+", words.lower().replace("\u2019", "'"))) + " "
    return any(f" {k} " in low for k in keys)


def moment(sit: Situation, phrases: dict) -> str:
    """The moment: ``greeting``, ``leaving``, ``sarcastic``, ``bad``, ``good``, ``neutral`` or ``unknown`` (no
    perceived state). A greeting and a leave-taking are read from the words, so the robot without emotion sees them."""
    sp = phrases["speech"]
    words = sit.utterance or ""
    first = " ".join(re.findall(r"[a-z']+", words.lower())[:2])
    if any(first == g or first.startswith(g + " ") for g in sp["greeting_words"]):
        return "greeting"
    if _has(words, sp["leaving_words"]):
        return "leaving"
    if sit.valence is None:
        return "unknown"
    if sit.sarcasm and sit.valence <= 0.15:
        return "sarcastic"
    if (sit.human_emotion or "").lower() == "neutral":
        return "neutral"  # a hungry or tired body lowers the valence, but no feeling was read: no frown to tease
    return "bad" if sit.valence < -0.15 else "good" if sit.valence > 0.15 else "neutral"


class _Filler:
    def __init__(self, sit: Situation, extra: dict | None = None):
        self.fields = {**DEFAULTS, "speaker": sit.speaker}
        self.fields.update({k: w for k, v in (sit.args or {}).items() if (w := words_of(v))})
        self.fields.update(extra or {})

    def __call__(self, template: str, **extra) -> str:
        fields = {**self.fields, **extra}
        return _FIELD.sub(lambda m: str(fields.get(m.group(1), "it")), template)


def _pick(options, rng) -> str:
    options = list(options)
    return options[int(rng.integers(len(options)))] if len(options) > 1 else options[0]


def _lines(table: dict, *keys: str):
    """The first of ``keys`` that ``table`` has (``default`` last)."""
    for key in (*keys, "default"):
        if key and key in table:
            return table[key]
    return None


def action_line(action: str, args: dict, where: str, phrases: dict, rng, fill) -> str:
    """What the robot says about the action, in the moment's variant (``default`` where it has none)."""
    entry = phrases["actions"].get(action, phrases["actions"]["speak_only"])
    if isinstance(entry, dict):
        entry = _lines(entry, where)
    return fill(_pick(entry, rng), **{k: w for k, v in (args or {}).items() if (w := words_of(v))})


def plan(sit: Situation, rng, phrases: dict) -> list[tuple[str, str]]:
    """The composed speech as (dialogue act, sentence) pairs, in order."""
    acts = phrases["speech"]["acts"]
    fill = _Filler(sit)
    where = moment(sit, phrases)
    plain = sit.valence is None
    emotion = (sit.human_emotion or "").lower()
    out: list[tuple[str, str]] = []

    def say(act: str, table: dict, *keys: str, **extra) -> None:
        out.append((act, fill(_pick(_lines(table, *keys), rng), **extra)))

    def act_line(action=sit.action, args=sit.args) -> None:
        out.append(("action", action_line(action, args, where, phrases, rng, fill)))

    g = speech_grounding(sit.grounding) or {}
    request = g.get("request") or None
    if request and request.get("action") and request.get("action") != "speak_only":
        req_action, req_args = request["action"], request.get("args") or {}
        followed = g.get("followed_request")
        if followed is None:
            followed = req_action == sit.action
        reason = clean_clause(first_clause(g.get("alternative_reason")))
        vetoed = g.get("alternative_reason") is not None
        if followed and not vetoed:
            say("answer", acts["answer"])
            act_line(*((sit.action, sit.args) if req_action == sit.action else (req_action, req_args)))
            return out
        if vetoed:  # a memory spoke against it: say so, and what instead (the alternative, when it was done)
            asked = _Filler(sit, {k: w for k, v in req_args.items() if (w := words_of(v))})
            verb = asked(phrases["speech"]["requests"].get(req_action, "do that"))
            say("alternative", acts["alternative"], "reason" if reason else "", request=verb, reason=reason)
            if sit.action != "speak_only":
                say("alternative", acts["alternative_offer"])
                act_line()
            return out
        # not done, and nothing spoke against it: no refusal is claimed; the moment decides the words below

    tease = sit.style == "tease" and not plain
    if where == "greeting":
        say("greet", acts["greet"])
        if tease:
            say("tease", acts["tease"], "greeting")
    elif where == "leaving":
        mood = "" if plain else "bad" if (sit.valence or 0) < -0.15 else "good" if (sit.valence or 0) > 0.15 else ""
        if tease:
            say("tease", acts["tease"], "leaving")
            say("care", acts["care"], "leaving")
        else:
            say("farewell", acts["farewell"], "" if plain else emotion, mood)
    elif where == "sarcastic":
        if tease:
            say("tease", acts["tease"], "sarcastic")
            say("care", acts["care"], "sarcastic")
        else:
            say("comfort", acts["comfort_sarcasm"], _disappointment_key(emotion, sit.valence, phrases))
    elif where == "bad":
        if tease:
            say("tease", acts["tease"], "bad")
            say("care", acts["care"], "bad")
        else:
            key = emotion if emotion not in phrases["speech"]["disappointment_emotions"] else \
                _disappointment_key(emotion, sit.valence, phrases)
            say("comfort", acts["comfort"], key)
    elif where == "good":
        if tease:
            say("tease", acts["tease"], "good")
        say("celebrate", acts["celebrate"], emotion)
    elif where == "neutral":
        say("tease" if tease else "acknowledge", acts["tease"] if tease else acts["acknowledge"],
            "neutral" if tease else "")
    else:  # unknown: the robot without emotion, or no perceived state
        if _legacy_opener(sit, phrases):
            out.append(("acknowledge", fill(_pick(phrases["openers"][sit.robot_emotion], rng))))
        elif sit.action == "speak_only" and not g.get("memory"):
            say("ask", acts["ask"])
            return out
        else:
            say("acknowledge", acts["acknowledge"])

    if where in ("bad", "sarcastic") and not plain and g.get("recalled") == 0:
        say("ask", acts["ask_what"])
    states = [st for st in g.get("states") or [] if st != emotion]
    if states and not plain:
        notice = phrases["speech"]["acts"]["notice"]
        if out and out[-1][0] == "acknowledge":
            out.pop()  # the state says more than "I hear you"
        say("notice", notice, states[0])
    memory = g.get("memory") or None
    remembered = words_of((memory or {}).get("object") or "")
    # A remembered object is named when the action goes with it, or, whatever the action, as the person leaves
    # (the moment one is reminded of what to take).
    goes_with = memory is not None and memory.get("followed", True) and sit.action in REMIND_ACTIONS
    if memory and remembered and (goes_with or where == "leaving"):
        when = _WHEN.search(memory.get("text") or "")
        say("remind", acts["remind"], "when" if when else "", object=remembered,
            when=when.group(1).lower() if when else "")
        if sit.action in ("hand_over", "hold_up") and words_of(sit.args.get("object", "")) == remembered:
            return out
    act_line()
    if not plain and where in ("bad", "sarcastic") and sit.style in acts["closing"]:
        say("closing", acts["closing"], sit.style)
    return out


def _disappointment_key(emotion: str, valence: float | None, phrases: dict) -> str:
    """The perceived emotion as a key, if a disappointment phrase fits it (a disappointment-type emotion with a
    negative valence), else "" (the default line)."""
    fits = emotion in phrases["speech"]["disappointment_emotions"] and valence is not None and valence < 0
    return emotion if fits else ""


def _legacy_opener(sit: Situation, phrases: dict) -> bool:
    """A caller that gives only the robot's emotion family (no perceived state): its opener, unless it would say
    what nothing perceived supports (a disappointment or a reply to sarcasm)."""
    family = sit.robot_emotion
    return bool(family) and family != "neutral" and family in phrases["openers"] and \
        family not in ("disappointment", "amusement")


def compose(sit: Situation, rng, phrases: dict) -> str:
    """The composed speech: the planned sentences joined."""
    return " ".join(line for _, line in plan(sit, rng, phrases))
