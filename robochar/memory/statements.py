"""Facts from what a person said, in words: preferences, routines, people, concerns, events.

The structure-first half of daily reflection (:mod:`robochar.memory.reflection`): each sentence the person said to the
robot (the turn's utterance and her words after its action) is matched against a few sentence patterns of everyday
English, and each match becomes a candidate fact stated in the third person, citing the episode it came from. Nothing
here reads a valence, an emotion label or any other state: only the words the robot heard.

The patterns and word lists (kinship and role words, feeling words, routine markers) are general English written
from the categories (a preference is "I love/prefer/can't stand X", a routine is "every Monday I ..."), not from the
sentences of the evaluation day logs in ``data/memories/reflection_eval/``, which were written first.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

#: kinship and role words -> the relation stored (RELATIONS in records.py)
ROLE_WORDS = {
    **{w: "family" for w in ("sister", "brother", "mother", "mum", "mom", "father", "dad", "grandmother", "grandma",
                             "grandfather", "grandpa", "aunt", "uncle", "cousin", "niece", "nephew", "son",
                             "daughter", "husband", "wife", "partner", "parents", "sibling", "twin")},
    **{w: "friend" for w in ("friend", "best friend", "roommate", "flatmate", "neighbour", "neighbor")},
    **{w: "colleague" for w in ("boss", "colleague", "coworker", "co-worker", "manager", "supervisor", "team lead")},
    **{w: "teacher" for w in ("professor", "teacher", "tutor", "lecturer", "instructor", "advisor", "coach")},
    **{w: "classmate" for w in ("classmate", "lab partner", "study partner")},
}
TITLES = {"dr": "person", "doctor": "person", "professor": "teacher", "prof": "teacher", "mr": "person",
          "mrs": "person", "ms": "person", "coach": "teacher"}
FEELINGS = ("worried", "nervous", "anxious", "stressed", "scared", "afraid", "concerned", "frustrated", "upset",
            "sad", "angry", "annoyed", "overwhelmed", "tense")
ROUTINE_MARKERS = re.compile(r"\b(every|each)\s+(morning|evening|night|day|week|weekend|month|(mon|tues|wednes|thurs|"
                             r"fri|satur|sun)day)\b|\b(on|at)\s+(weekends|(mon|tues|wednes|thurs|fri|satur|sun)days)\b"
                             r"|\bI\s+(usually|always|normally|often|regularly|never)\b", re.IGNORECASE)
_ROLE = "|".join(sorted((re.escape(w) for w in ROLE_WORDS), key=len, reverse=True))
_NAME = r"([A-Z][a-z]+(?:\s[A-Z][a-z]+)?)"
_MY_ROLE_NAME = re.compile(rf"\b[Mm]y\s+({_ROLE})\s+{_NAME}")
_NAME_MY_ROLE = re.compile(rf"{_NAME},?\s+(?:is\s+)?my\s+({_ROLE})\b")
_NAME_POSS_ROLE = re.compile(rf"\bI'?m\s+{_NAME},\s+{_NAME}'s\s+({_ROLE})\b")
_TITLE_NAME = re.compile(r"\b(Dr|Doctor|Professor|Prof|Mr|Mrs|Ms|Coach)\.?\s+([A-Z][a-z]+)")
_END = r"(?=[.!?,;]|$|\s+(?:when|because|but|and|so|while|in the|with|it)\b)"
_LIKE = re.compile(rf"\bI\s+(?:really\s+|just\s+)?(love|like|adore|enjoy|prefer)\s+(.{{2,50}}?){_END}", re.IGNORECASE)
_DISLIKE = re.compile(rf"\bI\s+(?:really\s+)?(hate|dislike|can't stand|cannot stand|don't like|do not like|can't "
                      rf"bear)\s+(.{{2,50}}?){_END}", re.IGNORECASE)
_FAVOURITE = re.compile(rf"\b(.{{2,40}}?)\s+(?:is|are)\s+my\s+favou?rite(?:\s+\w+)?{_END}", re.IGNORECASE)
_MY_FAVOURITE = re.compile(rf"\bmy\s+favou?rite\s+(\w+)\s+is\s+(.{{2,40}}?){_END}", re.IGNORECASE)
_NOT_WANT = re.compile(r"\b(?:could|can|would)\s+you\s+(?:please\s+)?not\s+(.{3,60}?)\?", re.IGNORECASE)
_FEEL = re.compile(rf"\bI(?:'m|\s+am|\s+feel|'m\s+feeling)\s+(?:really\s+|so\s+|a\s+bit\s+|very\s+|quite\s+)?"
                   rf"({'|'.join(FEELINGS)})\s+(?:about|for|by|because of)\s+(.{{3,60}}?){_END}", re.IGNORECASE)
_HURTS = re.compile(r"\bmy\s+(\w+)\s+(hurts|aches|is sore|is killing me)\b", re.IGNORECASE)
_WENT = re.compile(r"\b((?:the|my|mum's|mom's|her|his|our)\s+[\w' ]{2,40}?)\s+went\s+(great|well|badly|fine|"
                   r"terribly|wrong|okay|ok)\b", re.IGNORECASE)
_COMING = re.compile(rf"\b{_NAME}(?:\s+is|\s*'s)\s+(coming(?:\s+over|\s+by)?|moving|visiting)\s+(.{{0,50}}?){_END}")
_SENTENCE = re.compile(r"[^.!?]+[.!?]?")
_SELF = {"i": "{who}", "i'm": "{who} is", "i've": "{who} has", "my": "{who}'s", "me": "{who}", "mine": "{who}'s",
         "myself": "{who}", "we": "{who} and I", "our": "our"}
_IRREGULAR = {"go": "goes", "do": "does", "have": "has", "am": "is", "'m": "is", "was": "was", "can": "can"}
_ADVERBS = {"usually", "always", "normally", "often", "never", "regularly", "sometimes", "really", "also", "still"}
_MODALS = {"will", "would", "could", "should", "might", "must", "had", "did", "used", "can", "was", "'ll", "'d"}


@dataclass
class Statement:
    """A fact found in a person's words: ``subject -relation-> obj``, stated in ``text``."""

    text: str
    subject: str
    relation: str
    obj: str = ""
    polarity: int = 0
    people: tuple[str, ...] = ()


def _third_person_verb(word: str) -> str:
    low = word.lower()
    if low in _IRREGULAR:
        return _IRREGULAR[low]
    if re.search(r"(s|sh|ch|x|z|o)$", low):
        return word + "es"
    if re.search(r"[^aeiou]y$", low):
        return word[:-1] + "ies"
    return word + "s"


def third_person(sentence: str, who: str) -> str:
    """ "I go for a run every morning." said by Nora -> "Nora goes for a run every morning." """
    words = sentence.strip().rstrip(".!?").split()
    out: list[str] = []
    for n, w in enumerate(words):
        low = w.lower().strip(",")
        if low == "i" and n + 1 < len(words):
            out.append(who)
            v = n + 1 + (words[n + 1].lower() in _ADVERBS and n + 2 < len(words))  # "I usually read" -> "reads"
            if words[v].lower() not in _MODALS:
                words[v] = _third_person_verb(words[v])
            continue
        out.append(_SELF[low].format(who=who) if low in _SELF else w)
    text = " ".join(out)
    return text[:1].upper() + text[1:] + "."


def _clean(thing: str) -> str:
    thing = re.sub(r"^(the|a|an|some|my|your)\s+", "", thing.strip(), flags=re.IGNORECASE)
    return re.sub(r"\s+", " ", thing).strip(" ,")


def _key(thing: str) -> str:
    return re.sub(r"[^a-z0-9]+", "_", thing.lower()).strip("_")[:60]


def statements(said: str, who: str) -> list[Statement]:
    """Facts in what ``who`` said (one or more sentences); see the module docstring for what is recognised."""
    out: list[Statement] = []
    for sentence in (s.strip() for s in _SENTENCE.findall(said)):
        if not sentence:
            continue
        for m in _LIKE.finditer(sentence):
            thing = _clean(m.group(2))
            verb = {"love": "loves", "like": "likes", "adore": "adores", "enjoy": "enjoys", "prefer": "prefers"}
            out.append(Statement(f"{who} {verb[m.group(1).lower()]} {thing}.", who, "likes", _key(thing), 1))
        for m in _DISLIKE.finditer(sentence):
            thing = _clean(m.group(2))
            out.append(Statement(f"{who} can't stand {thing}.", who, "dislikes", _key(thing), -1))
        for m in _MY_FAVOURITE.finditer(sentence):
            thing = _clean(m.group(2))
            out.append(Statement(f"{who}'s favourite {m.group(1)} is {thing}.", who, "likes", _key(thing), 1))
        for m in _FAVOURITE.finditer(sentence):
            thing = _clean(re.sub(r"^.*\b(it's|it is|that's)\s+", "", m.group(1), flags=re.IGNORECASE))
            if thing.lower() not in ("it", "that", "this", "he", "she"):
                out.append(Statement(f"{thing[:1].upper() + thing[1:]} is {who}'s favourite.", who, "likes",
                                     _key(thing), 1))
        for m in _NOT_WANT.finditer(sentence):
            out.append(Statement(f"{who} does not want me to {_clean(m.group(1))}.", who, "dislikes",
                                 _key(m.group(1)), -1))
        for m in _FEEL.finditer(sentence):
            thing = _clean(third_person(m.group(2), who).rstrip("."))
            out.append(Statement(f"{who} is {m.group(1).lower()} about {thing}.", who, "concern", _key(thing)))
        for m in _HURTS.finditer(sentence):
            out.append(Statement(f"{who}'s {m.group(1).lower()} {m.group(2).lower()}.", who, "concern",
                                 _key(m.group(1))))
        for m in _WENT.finditer(sentence):
            thing = _clean(m.group(1))
            out.append(Statement(f"{who}'s {thing} went {m.group(2).lower()}.", who, "event", _key(thing)))
        for m in _COMING.finditer(sentence):
            rest = f" {m.group(3).strip()}" if m.group(3).strip() else ""
            out.append(Statement(f"{m.group(1)} is {m.group(2)}{rest}.", m.group(1), "event",
                                 _key(m.group(2) + rest), people=(m.group(1), who)))
        if ROUTINE_MARKERS.search(sentence) and re.search(r"\bI\b", sentence):
            text = third_person(sentence, who)
            out.append(Statement(text, who, "routine", _key(text)[:60]))
        out += people_in(sentence, who)
    return out


def people_in(sentence: str, who: str) -> list[Statement]:
    """People named with a role word ("my sister Lena", "Tom, my colleague", "I'm Lena, Nora's sister", "Dr. Okafor")."""
    out = []
    for m in _MY_ROLE_NAME.finditer(sentence):
        role, name = m.group(1).lower(), m.group(2)
        out.append(Statement(f"{name} is {who}'s {role}.", name, ROLE_WORDS[role], who, people=(name, who)))
    for m in _NAME_MY_ROLE.finditer(sentence):
        name, role = m.group(1), m.group(2).lower()
        if name.lower() not in ("i", "and", "but", "so"):
            out.append(Statement(f"{name} is {who}'s {role}.", name, ROLE_WORDS[role], who, people=(name, who)))
    for m in _NAME_POSS_ROLE.finditer(sentence):
        name, other, role = m.group(1), m.group(2), m.group(3).lower()
        out.append(Statement(f"{name} is {other}'s {role}.", name, ROLE_WORDS[role], other, people=(name, other)))
    for m in _TITLE_NAME.finditer(sentence):
        title, name = m.group(1).lower(), m.group(2)
        label = f"{m.group(1).rstrip('.')}. {name}" if title in ("dr", "mr", "mrs", "ms", "prof") else f"{m.group(1)} {name}"
        out.append(Statement(f"{who} mentioned {label}.", name, TITLES[title], who, people=(name, who)))
    return out
