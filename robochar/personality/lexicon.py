"""The trait words: what each trait looks like at its levels, and the adjectives that mark each trait's poles.

Both tables are prompt files (``prompts/personality_level_hints.txt``, ``prompts/personality_trait_markers.txt``),
read once. :func:`lexicon_levels` reads trait levels off the marker adjectives in a text.
"""

from __future__ import annotations

import re
from functools import lru_cache

from robochar.personality.profile import TRAITS, BigFive, Level
from robochar.prompts import read
from robochar.util import yamlio


def marker_choices(traits: BigFive) -> list[str]:
    """Marker adjectives that fit the levels (high-pole markers for Medium-high/High, low-pole for Low/Medium-low)."""
    words: set[str] = set()
    for trait in TRAITS:
        unit = getattr(traits, trait).unit
        if unit != 0.5:
            words |= trait_markers()[trait]["high" if unit > 0.5 else "low"]
    return sorted(w.capitalize() for w in words)


@lru_cache(maxsize=1)
def level_hints() -> dict[str, dict[str, str]]:
    """What each trait looks like at its low, middle and high end (``prompts/personality_level_hints.txt``)."""
    table = yamlio.safe_load(read("personality_level_hints"))
    for trait in TRAITS:
        if set(table.get(trait, {})) != {"low", "medium", "high"}:
            raise ValueError(f"personality_level_hints: {trait} needs exactly the keys low, medium, high")
    return table


@lru_cache(maxsize=1)
def trait_markers() -> dict[str, dict[str, frozenset[str]]]:
    """Trait-marker adjectives per trait and pole (``prompts/personality_trait_markers.txt``)."""
    table = yamlio.safe_load(read("personality_trait_markers"))
    return {trait: {pole: frozenset(table[trait][pole]) for pole in ("high", "low")} for trait in TRAITS}


def lexicon_levels(text: str) -> tuple[dict[str, Level], list[str]]:
    """Trait levels marked by adjectives in ``text``, and the marker words found (in order of appearance).

    One pole's markers only: one marker gives Medium-high/Medium-low, two or more High/Low; both poles give Medium;
    traits without markers are absent from the result.
    """
    words = re.findall(r"[a-z]+(?:-[a-z]+)*", text.lower())
    levels: dict[str, Level] = {}
    for trait, poles in trait_markers().items():
        high = sum(word in poles["high"] for word in words)
        low = sum(word in poles["low"] for word in words)
        if high and low:
            levels[trait] = Level.MEDIUM
        elif high:
            levels[trait] = Level.HIGH if high >= 2 else Level.MEDIUM_HIGH
        elif low:
            levels[trait] = Level.LOW if low >= 2 else Level.MEDIUM_LOW
    markers = set().union(*(poles["high"] | poles["low"] for poles in trait_markers().values()))
    found = list(dict.fromkeys(word for word in words if word in markers))
    return levels, found
