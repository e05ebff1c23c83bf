"""The rule judge's own text rules, beside the careful reading it shares with the simulated person.

How a keyword counts as the robot's own statement (not the person's words, not negated, not spoken as the person)
is :mod:`robochar.experiments.world.reading`, whose names this module re-exports; here are the rules only the judge
applies: keywords the person did not say, feeling words, the pipeline's labels left in speech, masked phrases.
"""

from __future__ import annotations

from robochar.experiments.world.reading import (ECHO_MIN_WORDS, LEXICON_FILE, Hit, Lexicon, clauses, counted,
                                                find_hits, load_lexicon, mask_echo, speaks_as_person, words)
from robochar.experiments.world.scenarios import keyword_pattern, normalise_text

__all__ = ["ECHO_MIN_WORDS", "LEXICON_FILE", "Hit", "Lexicon", "clauses", "counted", "debris_in", "find_hits",
           "is_affect_term", "load_lexicon", "mask_echo", "mask_phrases", "novel", "speaks_as_person", "words"]


def novel(keywords: list[str] | tuple[str, ...], said: str) -> list[str]:
    """The keywords that do not occur in what the person said (her own words earn nothing)."""
    text = normalise_text(said or "")
    return [k for k in keywords if not keyword_pattern(k).search(text)]


def is_affect_term(keyword: str, affect_keywords: list[str] | tuple[str, ...]) -> bool:
    """Whether a keyword is a feeling word (it matches, or is matched by, one of ``affect_keywords``): such a word
    shows an emotion, not what the person meant."""
    probe = keyword.rstrip("*").strip()
    if not probe:
        return False
    for a in affect_keywords:
        if keyword_pattern(a).search(probe) or keyword_pattern(keyword).search(a.rstrip("*")):
            return True
    return False


def debris_in(text: str, lex: Lexicon) -> list[str]:
    """The pipeline vocabulary in ``text`` (entries ending in ":" are matched as written, e.g. "intent:")."""
    low = normalise_text(text or "").lower()
    plain = [k for k in lex.label_debris if not k.endswith(":")]
    return [k for k in lex.label_debris if k.endswith(":") and k in low] + \
        [k for k in plain if keyword_pattern(k).search(low)]


def mask_phrases(text: str, phrases: tuple[str, ...] | list[str]) -> str:
    """``text`` with each of ``phrases`` replaced by "~" (e.g. "sit down", where "down" is no feeling)."""
    for p in phrases:
        text = keyword_pattern(p).sub("~", text)
    return text
