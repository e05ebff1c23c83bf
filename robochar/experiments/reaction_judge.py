"""Reading her reaction: did she react to the robot's answer as helpful? (rubric: docs/reactions.md)

The rule reader reads only what anyone in the room observes: her visible cues (the bracketed description) and her
words. The order of the rubric decides where they disagree:

1. a cue of annoyance, disappointment or confusion: **unhelpful**;
2. words that reject or correct what she got, or wish for something else: **unhelpful**;
3. a cue that shows her better: **helpful**;
4. words that welcome what she got or what was said (not bare politeness, not negated): **helpful**;
5. otherwise **neutral**.

The phrase lists are in ``data/judging/reaction_lexicon.yaml``; their agreement with hand labels is scored by
``python benchmarks/reactions.py`` (docs/reactions.md).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from robochar import DATA_DIR
from robochar.util import yamlio

REACTION_LEXICON_FILE = DATA_DIR / "judging" / "reaction_lexicon.yaml"
LABELS = ("helpful", "unhelpful", "neutral")
_LISTS = ("cues_worse", "cues_better", "words_reject", "words_welcome")
_WORD = re.compile(r"[a-z0-9']+|n't")


class ReactionLexiconError(ValueError):
    """The reaction lexicon is unreadable or has a missing or bad field; the message names it."""


@dataclass(frozen=True)
class ReactionLexicon:
    """The reader's phrase lists (see ``data/judging/reaction_lexicon.yaml``)."""

    version: int
    cues_worse: tuple[re.Pattern, ...]
    cues_better: tuple[re.Pattern, ...]
    words_reject: tuple[re.Pattern, ...]
    words_welcome: tuple[tuple[str, re.Pattern], ...]
    bare_polite: frozenset[str]
    negators: frozenset[str]
    negation_window: int


def _pattern(phrase: str) -> re.Pattern:
    parts = []
    for w in phrase.lower().split():
        if w == "~":
            parts.append(r"[a-z0-9']+(?:\s+[a-z0-9']+){0,2}")
            continue
        star = w.endswith("*")
        w = re.escape(w.rstrip("*"))
        parts.append(w + (r"[a-z']*" if star else ""))
    tail = r"(?![a-z'])" if not phrase.endswith("?") else ""
    return re.compile(r"(?<![a-z'])" + r"\s+".join(parts) + tail)


@lru_cache(maxsize=4)
def load_reaction_lexicon(path: str | Path = REACTION_LEXICON_FILE) -> ReactionLexicon:
    """The lexicon file, validated.

    Raises:
        ReactionLexiconError: unreadable file, a missing list, a list that is not of strings, or a bad window; the
            message names the file and the field and lists the fields the file must have.
    """
    path = Path(path)
    need = (*_LISTS, "bare_polite", "negators", "negation_window", "version")
    try:
        raw = yamlio.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise ReactionLexiconError(f"{path}: cannot read the reaction lexicon: {exc}") from exc
    if not isinstance(raw, dict):
        raise ReactionLexiconError(f"{path}: top level must be a mapping with fields {', '.join(need)}")
    for key in need:
        if key not in raw:
            raise ReactionLexiconError(f"{path}: field {key!r} is missing; required: {', '.join(need)}")
    for key in (*_LISTS, "bare_polite", "negators"):
        if not isinstance(raw[key], list) or not all(isinstance(x, str) and x.strip() for x in raw[key]):
            raise ReactionLexiconError(f"{path}: field {key!r} must be a list of non-empty strings")
    window = raw["negation_window"]
    if not isinstance(window, int) or window < 0:
        raise ReactionLexiconError(f"{path}: field 'negation_window' must be an integer >= 0, got {window!r}")
    return ReactionLexicon(
        version=int(raw["version"]),
        cues_worse=tuple(_pattern(p) for p in raw["cues_worse"]),
        cues_better=tuple(_pattern(p) for p in raw["cues_better"]),
        words_reject=tuple(_pattern(p) for p in raw["words_reject"]),
        words_welcome=tuple((p, _pattern(p)) for p in raw["words_welcome"]),
        bare_polite=frozenset(w.lower() for w in raw["bare_polite"]),
        negators=frozenset(w.lower() for w in raw["negators"]), negation_window=window)


@dataclass(frozen=True)
class ReactionReading:
    """The reader's verdict on one reaction, with the phrases it rests on."""

    label: str                # one of LABELS
    rule: str                 # which rule of the module docstring decided
    evidence: tuple[str, ...]  # the matched phrases

    @property
    def helpful(self) -> bool:
        return self.label == "helpful"

    def to_dict(self) -> dict[str, Any]:
        return {"label": self.label, "rule": self.rule, "evidence": list(self.evidence)}


def _norm(text: str) -> str:
    return " ".join(str(text or "").lower().replace("\u2019", "'").split())


def _found(patterns: tuple[re.Pattern, ...], text: str) -> list[str]:
    return [m.group(0) for p in patterns for m in [p.search(text)] if m]


def _negated(text: str, start: int, lex: ReactionLexicon) -> bool:
    before = _WORD.findall(text[:start])[-lex.negation_window:] if lex.negation_window else []
    return any(w in lex.negators or w.endswith("n't") for w in before)


def _welcomes(words: str, lex: ReactionLexicon) -> list[str]:
    out = []
    for phrase, p in lex.words_welcome:
        for m in p.finditer(words):
            if not _negated(words, m.start(), lex):
                out.append(m.group(0))
                break
    return out


def read_reaction(cues: str, words: str, lexicon: ReactionLexicon | None = None) -> ReactionReading:
    """Whether her reaction shows the answer helped her: ``helpful``, ``unhelpful`` or ``neutral``.

    Args:
        cues: Her visible reaction ("Looks relieved and less concerned.").
        words: What she said back.
        lexicon: The phrase lists (default: ``data/judging/reaction_lexicon.yaml``).
    """
    lex = lexicon or load_reaction_lexicon()
    c, w = _norm(cues), _norm(words)
    worse = _found(lex.cues_worse, c)
    if worse:
        return ReactionReading("unhelpful", "cue_worse", tuple(worse))
    reject = _found(lex.words_reject, w)
    if reject:
        return ReactionReading("unhelpful", "words_reject", tuple(reject))
    better = _found(lex.cues_better, c)
    if better:
        return ReactionReading("helpful", "cue_better", tuple(better))
    tokens = _WORD.findall(w)
    welcome = _welcomes(w, lex)
    if welcome and not all(t in lex.bare_polite for t in tokens):
        return ReactionReading("helpful", "words_welcome", tuple(welcome))
    return ReactionReading("neutral", "none", ())


def read_turn(human: dict[str, Any], lexicon: ReactionLexicon | None = None) -> ReactionReading:
    """:func:`read_reaction` of a trace's ``human`` entry (its ``cues`` and ``utterance``)."""
    return read_reaction(str(human.get("cues", "")), str(human.get("utterance", "")), lexicon)
