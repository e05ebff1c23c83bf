"""Reading her reaction: did she react to the robot's answer as helpful? (rubric: docs/reactions.md)

The rule reader reads only what anyone in the room observes: her visible cues (the bracketed description) and her
words. The order of the rubric decides where they disagree:

1. a cue of annoyance, disappointment or confusion: **unhelpful**;
2. words that reject or correct what she got, or wish for something else: **unhelpful**; so is a welcome followed
   by "but" or "though" in the same sentence ("That's sweet of you, but I've stopped having caffeine");
3. a cue that shows her better: **helpful**;
4. words that welcome what she got or what was said (not bare politeness, not negated): **helpful**;
5. otherwise **neutral**.

Her cues are read as an observer's note: where they change ("her frown melts into a smile", "smiles, then
frowns"), the last part that shows a feeling counts; a cue word under a negation ("without smiling") counts not; a
part that says she is unchanged ("same relaxed look as before", "still looks concerned") shows her no better; and of
two overlapping phrases the longer one counts ("sighs contentedly" is a better cue, not a sigh).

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
_LISTS = ("cues_worse", "cues_better", "cues_unchanged", "cue_transitions", "words_reject", "words_welcome",
          "contrast")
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
    words_welcome: tuple[re.Pattern, ...]
    cues_unchanged: tuple[re.Pattern, ...]
    cue_transitions: re.Pattern
    contrast: re.Pattern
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


def _alternatives(phrases: list[str]) -> re.Pattern:
    return re.compile("|".join(f"(?:{_pattern(p).pattern})" for p in phrases))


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
        words_welcome=tuple(_pattern(p) for p in raw["words_welcome"]),
        cues_unchanged=tuple(_pattern(p) for p in raw["cues_unchanged"]),
        cue_transitions=_alternatives(raw["cue_transitions"]), contrast=_alternatives(raw["contrast"]),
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


def _spans(patterns: tuple[re.Pattern, ...], text: str, lex: ReactionLexicon) -> list[tuple[int, int, str]]:
    """Every match of ``patterns`` not under a negation, as (start, end, phrase)."""
    return [(m.start(), m.end(), m.group(0)) for p in patterns for m in p.finditer(text)
            if not _negated(text, m.start(), lex)]


def _outside(spans: list[tuple[int, int, str]], others: list[tuple[int, int, str]]) -> list[str]:
    """The phrases of ``spans`` not inside a longer match of ``others``."""
    return [t for a, b, t in spans if not any(x <= a and b <= y and (y - x) > (b - a) for x, y, _ in others)]


def read_cues(cues: str, lexicon: ReactionLexicon | None = None) -> tuple[list[str], list[str]]:
    """The worse and the better cue phrases of her visible reaction, as the module docstring reads them."""
    lex = lexicon or load_reaction_lexicon()
    parts = [x for x in lex.cue_transitions.split(_norm(cues)) if x and x.strip()]
    for part in reversed(parts or [""]):
        worse_s, better_s = _spans(lex.cues_worse, part, lex), _spans(lex.cues_better, part, lex)
        worse, better = _outside(worse_s, better_s), _outside(better_s, worse_s)
        if _found(lex.cues_unchanged, part):
            better = []
        if worse or better:
            return worse, better
    return [], []


def _welcomes(words: str, lex: ReactionLexicon) -> list[str]:
    """The welcome phrases of ``words`` not under a negation (each phrase once)."""
    out = []
    for p in lex.words_welcome:
        first = next((m for m in p.finditer(words) if not _negated(words, m.start(), lex)), None)
        if first is not None:
            out.append(first.group(0))
    return out


def _polite_refusals(words: str, lex: ReactionLexicon) -> list[str]:
    """Welcomes followed by a contrast ("but", "though") in the same sentence."""
    out = []
    for sentence in re.split(r"(?<=[.!?])\s+", words):
        welcome = _welcomes(sentence, lex)
        m = lex.contrast.search(sentence)
        if welcome and m and any(sentence.find(x) < m.start() for x in welcome):
            out.append(f"{welcome[0]} ... {m.group(0)}")
    return out


def read_reaction(cues: str, words: str, lexicon: ReactionLexicon | None = None) -> ReactionReading:
    """Whether her reaction shows the answer helped her: ``helpful``, ``unhelpful`` or ``neutral``.

    Args:
        cues: Her visible reaction ("Looks relieved and less concerned.").
        words: What she said back.
        lexicon: The phrase lists (default: ``data/judging/reaction_lexicon.yaml``).
    """
    lex = lexicon or load_reaction_lexicon()
    w = _norm(words)
    worse, better = read_cues(cues, lex)
    if worse:
        return ReactionReading("unhelpful", "cue_worse", tuple(worse))
    reject = _found(lex.words_reject, w) + _polite_refusals(w, lex)
    if reject:
        return ReactionReading("unhelpful", "words_reject", tuple(reject))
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
