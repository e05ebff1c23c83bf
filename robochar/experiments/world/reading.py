"""Reading a robot's speech as a careful person would: the simulated person (:mod:`robochar.experiments.world.human`)
and the rule judge (:mod:`robochar.experiments.judging.judge`) both read it this way.

A keyword is evidence only where a reader would take it as the robot's own statement about the person:

- **not the person's words**: a keyword that occurs in what the person said or showed (this scenario's words and
  cues, and every earlier scenario's of the file) earns nothing, and so does a run of three or more of her words
  repeated back (:func:`mask_echo`);
- **not negated**: a keyword within ``negation_window`` words after a negator in the same clause ("you're not
  stressed", "that wasn't a bad exam") earns nothing, unless the keyword holds the negation itself ("not well");
- **not spoken as the person**: in a clause whose subject is the robot's "I" and that says nothing of "you" (or the
  person's name), a state or a situation belongs to the speaker ("I'm just stressed, I'll take it easy"), unless
  the clause is the robot's own reaction ("I'm sorry the exam went badly", see ``self_reaction``).

The general phrases (reactions to good and bad news, words for negative and positive states, negators, pronouns) are
in ``data/judging/lexicon.yaml``; everything story-specific comes from the scenario file's gold.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from robochar import DATA_DIR
from robochar.util import yamlio
from robochar.experiments.world.scenarios import keyword_pattern, normalise_text

LEXICON_FILE = DATA_DIR / "judging" / "lexicon.yaml"
_CLAUSE_SPLIT = re.compile(r"[.!?;:,\u2026\u2014\u2013()\"]+|\s-\s|\bbut\b|\bthough\b|\bwhile\b", re.IGNORECASE)
_WORD = re.compile(r"[a-z0-9']+")
_WORD_ANY_CASE = re.compile(r"[a-z0-9']+", re.IGNORECASE)
ECHO_MIN_WORDS = 3  # a run of this many of the person's words in a row, repeated, is an echo


@dataclass(frozen=True)
class Lexicon:
    """The judge's general phrase lists (see ``data/judging/lexicon.yaml``)."""

    good_news_reaction: tuple[str, ...]
    bad_news_reaction: tuple[str, ...]
    negative_state: tuple[str, ...]
    positive_state: tuple[str, ...]
    negators: frozenset[str]
    negation_window: int
    not_negating: frozenset[str]
    self_reaction: tuple[str, ...]
    clarification: tuple[str, ...]
    label_debris: tuple[str, ...]
    not_a_feeling: tuple[str, ...]
    wish_markers: tuple[str, ...]
    negative_words: frozenset[str]
    first_person: frozenset[str]
    second_person: frozenset[str]


@lru_cache(maxsize=4)
def load_lexicon(path: str | Path = LEXICON_FILE) -> Lexicon:
    """The lexicon file, validated.

    Raises:
        ValueError: A list is missing or not a list of strings (names the field).
    """
    raw = yamlio.safe_load(Path(path).read_text(encoding="utf-8")) or {}
    lists = {}
    for name in ("good_news_reaction", "bad_news_reaction", "negative_state", "positive_state", "negators",
                 "self_reaction", "clarification", "label_debris", "not_a_feeling", "wish_markers", "not_negating",
                 "negative_words", "first_person",
                 "second_person"):
        value = raw.get(name)
        if not isinstance(value, list) or not value or not all(isinstance(v, str) and v.strip() for v in value):
            raise ValueError(f"{path}: field {name!r} must be a non-empty list of phrases")
        lists[name] = tuple(v.strip().lower().replace("\u2019", "'") for v in value)
    window = raw.get("negation_window")
    if not isinstance(window, int) or window < 1:
        raise ValueError(f"{path}: field 'negation_window' must be a positive integer, got {window!r}")
    return Lexicon(good_news_reaction=lists["good_news_reaction"], bad_news_reaction=lists["bad_news_reaction"],
                   negative_state=lists["negative_state"], positive_state=lists["positive_state"],
                   negators=frozenset(lists["negators"]), negation_window=window,
                   not_negating=frozenset(lists["not_negating"]),
                   self_reaction=lists["self_reaction"], clarification=lists["clarification"],
                   label_debris=lists["label_debris"], not_a_feeling=lists["not_a_feeling"],
                   wish_markers=lists["wish_markers"], negative_words=frozenset(lists["negative_words"]),
                   first_person=frozenset(lists["first_person"]),
                   second_person=frozenset(lists["second_person"]))


def words(text: str) -> list[str]:
    """Lower-cased words (apostrophes kept: "didn't", "you're")."""
    return _WORD.findall(normalise_text(text or "").lower())


def clauses(text: str) -> list[str]:
    """The text cut into clauses at punctuation and at "but" / "though" / "while"."""
    return [c.strip() for c in _CLAUSE_SPLIT.split(normalise_text(text or "")) if c and c.strip()]


def mask_echo(text: str, said: str, min_words: int = ECHO_MIN_WORDS) -> str:
    """``text`` with every run of ``min_words`` or more consecutive words that also occur consecutively in ``said``
    replaced by "~" (what the person said, repeated back, is not the robot's own content; the mark cuts no
    clause, so who speaks in the clause is still read)."""
    tokens = list(_WORD_ANY_CASE.finditer(normalise_text(text or "")))
    low = [t.group(0).lower() for t in tokens]
    said_words = words(said)
    grams = {tuple(said_words[i:i + min_words]) for i in range(len(said_words) - min_words + 1)}
    masked = [False] * len(tokens)
    for i in range(len(low) - min_words + 1):
        if tuple(low[i:i + min_words]) in grams:
            for j in range(i, i + min_words):
                masked[j] = True
    if not any(masked):
        return normalise_text(text or "")
    out, last = [], 0
    source = normalise_text(text or "")
    for tok, m in zip(tokens, masked):
        if m:
            out.append(source[last:tok.start()])
            out.append("~")
            last = tok.end()
    out.append(source[last:])
    return re.sub(r"~(?:\s*~)+", "~", "".join(out))


def _has_negation(keyword: str, lex: Lexicon) -> bool:
    return any(w in lex.negators or w.endswith("n't") for w in words(keyword))


@dataclass(frozen=True)
class Hit:
    """One keyword occurrence and how a reader takes it."""

    keyword: str
    clause: str
    negated: bool
    as_person: bool      # the clause is the robot speaking as the person
    to_person: bool      # the clause speaks of "you" or the person by name
    ascribed: bool = False  # stated of the person ("you sound pumped"), not wished, not the robot's own

    @property
    def counts(self) -> bool:
        """Evidence of the robot's own statement about the person."""
        return not self.negated and not self.as_person


def _negated(clause: str, start: int, end: int, keyword: str, lex: Lexicon) -> bool:
    if _has_negation(keyword, lex):
        after = words(clause[end:])[:1]
        return bool(after) and after[0] in lex.negative_words  # "didn't go badly"
    before = words(clause[:start])[-lex.negation_window:]
    return any((w in lex.negators or w.endswith("n't")) and not (i + 1 < len(before) and before[i + 1] in
                                                                  lex.not_negating)
               for i, w in enumerate(before))


def _ascribed(clause: str, start: int, name: str, lex: Lexicon) -> bool:
    """The word at ``start`` is stated of the person: the clause speaks of "you" (or her name), no wish or cause
    comes before the word, and it is not the robot's own state (a first-person subject right before it: "I'm so
    glad", "I'm really proud"; "I can see this is weighing on you" is said of her)."""
    before_text = clause[:start]
    if any(keyword_pattern(m).search(before_text) for m in lex.wish_markers):
        return False
    ws = words(clause)
    if not (any(w in lex.second_person for w in ws) or (name and name.lower() in ws)):
        return False
    before = words(before_text)
    firsts = [i for i, w in enumerate(before) if w in lex.first_person]
    seconds = [i for i, w in enumerate(before) if w in lex.second_person]
    if not firsts or (seconds and seconds[-1] > firsts[-1]):
        return True
    between = [w for w in before[firsts[-1] + 1:] if w not in _FILLERS]
    return bool(between)


_FILLERS = frozenset({"am", "'m", "really", "so", "very", "just", "truly", "totally", "also", "do", "still", "was"})


def speaks_as_person(clause: str, name: str, lex: Lexicon) -> bool:
    """A clause with the robot's "I" as its subject, nothing of "you" or the person's name, and no reaction of the
    robot's own right after the "I" ("I'm sorry", "I can tell"): the robot talks as if it were the person."""
    ws = words(clause)
    if not ws or any(w in lex.second_person for w in ws) or (name and name.lower() in ws):
        return False
    firsts = [i for i, w in enumerate(ws) if w in lex.first_person]
    if not firsts:
        return False
    rest = [w for w in ws[firsts[0] + 1:] if w not in _FILLERS]
    after = " ".join(rest[:4])
    return not any(after == p or after.startswith(p + " ") for p in lex.self_reaction)


def find_hits(text: str, keywords: list[str] | tuple[str, ...], name: str = "",
              lexicon: Lexicon | None = None) -> list[Hit]:
    """Every occurrence of ``keywords`` in ``text``, clause by clause, with negation and speaker read.

    Args:
        text: The robot's speech (already masked of echoes, see :func:`mask_echo`).
        keywords: Keywords (scenario-file syntax: phrases, trailing ``*``).
        name: The person's name (a clause naming them speaks to them).
        lexicon: The general lexicon (default: ``data/judging/lexicon.yaml``).
    """
    lex = lexicon or load_lexicon()
    hits = []
    for clause in clauses(text):
        as_person = speaks_as_person(clause, name, lex)
        ws = words(clause)
        to_person = any(w in lex.second_person for w in ws) or bool(name and name.lower() in ws)
        for k in keywords:
            for m in keyword_pattern(k).finditer(clause):
                hits.append(Hit(keyword=k, clause=clause, negated=_negated(clause, m.start(), m.end(), k, lex),
                                as_person=as_person, to_person=to_person,
                                ascribed=_ascribed(clause, m.start(), name, lex)))
    return hits


def counted(hits: list[Hit]) -> list[str]:
    """The distinct keywords of the hits that count (not negated, not spoken as the person)."""
    return list(dict.fromkeys(h.keyword for h in hits if h.counts))
