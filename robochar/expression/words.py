"""Words of structure: object names and free-text reasons made fit to say (used by the speech generator).

``ice_cream_bowl`` -> "ice cream bowl", ``student_id`` -> "student ID", a tap count 2 -> "twice"; a memory's
reason reduced to a clean clause that can follow a colon.
"""

from __future__ import annotations

import re

#: Upper-cased words inside object names.
_ACRONYMS = {"id": "ID", "tv": "TV", "usb": "USB", "pc": "PC"}
_TIMES = {1: "once", 2: "twice", 3: "three times"}
_CLEAN = re.compile(r"^[A-Za-z][A-Za-z0-9' ,-]*$")
_LOWER_FIRST = {"no", "not", "the", "a", "an", "it", "its", "there", "this", "that", "too", "you", "they", "he",
                "she", "we", "my", "your", "their", "his", "her", "because", "since"}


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
    """The reason's first clause ("Sam is allergic to nuts: the cake ..." -> "Sam is allergic to nuts"),
    so the line that follows it (what the robot does instead) still fits the speech."""
    text = re.sub(r"\b(said|says|told (?:him|her|me|them|us))\s*:\s*", r"\1 ", str(text or ""))  # "X said: rule"
    return re.split(r"\s*(?::|;|,\s+so\b|\s+so\s+(?=she|he|they|i|we)\b|\s+and\s+|—|\s-\s)\s*", text,
                    maxsplit=1)[0]
