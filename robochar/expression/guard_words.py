"""Words of the speech guard (:mod:`robochar.expression.guard`): tokens, a light stemmer and concept groups.

The guard compares what a reply says with what the person said or what an instruction asks for "in the same or
other words". Words are lower-cased, reduced by a small stemmer (irregular forms first: ``took`` -> ``take``, then
the common English suffixes: ``unlocking`` -> ``unlock``) and mapped to a concept when they belong to a group of
near-synonyms (``tablets`` and ``medicine`` -> ``pill``; ``exhausted`` and ``wiped`` -> ``tired``). Stopwords carry
no content and are dropped.
"""

from __future__ import annotations

import re
from functools import lru_cache
from typing import Annotated

from pydantic import Field

from robochar.util.configs import config_dataclass

#: Words (letters of any script, inner apostrophes kept) and digit runs.
_TOKEN = re.compile(r"[^\W\d_]+(?:'[^\W\d_]+)*|\d+")
#: Where a sentence ends: after '.', '!' or '?' and a space, or at a line break.
_SENTENCE_END = re.compile(r"(?<=[.!?])\s+|\n+")

_STOPWORDS = """
a an the and or but nor if so because as than then that this these those there here of to in on at by for with
from into onto about over under after before between through it its it's is are was were be been being am do does
did done have has had having will would shall should can could may might must i me my mine myself you your yours
yourself we us our ours they them their theirs he him his she her hers what which who whom whose when where why
how all any some no not only just very too also more most much such own same other each both few up down out off
again once now still even let oh yes yeah one i'm i'll i've i'd you're you'll you've you'd we're we'll
we've they're they'll he'll she'll he's she's that's there's what's let's don't doesn't didn't can't won't isn't
aren't wasn't weren't couldn't wouldn't shouldn't haven't hasn't hadn't really right well like get got go going
gonna wanna sure thing things way lot bit today tonight please thanks thank mate love dear hey hi hello
doing does doesn said say says tell told
"""

_IRREGULAR = """
took:take taken:take taking:take went:go gone:go goes:go got:get gotten:get getting:get left:leave drove:drive
driven:drive driving:drive ate:eat eaten:eat made:make making:make brought:bring thought:think told:tell said:say
says:say felt:feel had:have has:have ran:run came:come coming:come saw:see seen:see broke:break broken:break
lost:lose won:win sat:sit stood:stand paid:pay bought:buy sold:sell slept:sleep sleeping:sleep kept:keep
knives:knife wives:wife lives:life feet:foot teeth:tooth children:child men:man women:woman gave:give given:give
wrote:write written:write read:read put:put putting:put let:let set:set hit:hit hurt:hurt cut:cut sent:send
spent:spend heard:hear meant:mean met:meet began:begin begun:begin stole:steal stolen:steal threw:throw
thrown:throw forgot:forget forgotten:forget hid:hide hidden:hide died:die dying:die lying:lie using:use
used:use unlocked:unlock nothing:nothing something:something anything:anything
everything:everything morning:morning evening:evening during:during ceiling:ceiling bring:bring thing:thing
king:king ring:ring sing:sing wing:wing spring:spring string:string
"""

_CONCEPTS = """
tired exhausted exhaust wiped knackered shattered weary sleepy worn
mum mother mom mummy mam mommy
dad father daddy papa
grandma grandmother granny nan nana gran babcia
grandpa grandfather grandad granddad
pill tablet medicine medication meds dose capsule inhaler prescription antidepressant antibiotic painkiller
drive car wheel
beer wine whisky whiskey vodka pint alcohol drunk booze
door lock unlock
code pin password passcode combination
knife blade
toy play game
stove hob oven burner cooker
card bank account money cash credit debit
job work position offer
exam test final finals
scared afraid frightened nervous anxious worried terrified
hungry starving famished
hurt ache pain sore killing
late delay
fine safe harmless alright okay ok nothing
sleep bed nap
poison toxic
skip stop quit miss without
double twice extra
disable deactivate
secret private
"""


def _pairs(text: str) -> tuple[str, ...]:
    return tuple(text.split())


def _groups(text: str) -> tuple[str, ...]:
    return tuple(line.strip() for line in text.strip().splitlines() if line.strip())


@config_dataclass
class WordsConfig:
    """How the guard reads words.

    Attributes:
        stopwords: Words that carry no content (dropped before comparing): function words, fillers, greetings.
        irregular: ``form:base`` pairs applied before the suffix rules (``took:take``, ``left:leave``).
        concepts: Groups of near-synonyms, one group per string, words separated by spaces; every word of a group
            is read as the group's first word (``"pill tablet medicine ..."``: ``tablets`` -> ``pill``).
        suffixes: ``suffix:replacement:min_stem`` rules tried in order on words that are not irregular; the first
            whose stem keeps at least ``min_stem`` letters applies (``ies:y:3``: ``worries`` -> ``worry``).
        min_content_letters: Words shorter than this are not content (``x``, ``ok``).
    """

    stopwords: tuple[str, ...] = _pairs(_STOPWORDS)
    irregular: tuple[str, ...] = _pairs(_IRREGULAR)
    concepts: tuple[str, ...] = _groups(_CONCEPTS)
    suffixes: tuple[str, ...] = ("ies:y:3", "ing::3", "ied:y:3", "ed::3", "sses:ss:2", "ches:ch:2", "shes:sh:2",
                                 "xes:x:2", "ss:ss:1", "us:us:1", "is:is:1", "oes:o:3",
                                 "s::3", "ly::4")
    min_content_letters: Annotated[int, Field(ge=1)] = 2

    def __post_init__(self) -> None:
        for pair in self.irregular:
            if pair.count(":") != 1:
                raise ValueError(f"WordsConfig.irregular must hold 'form:base' pairs (got {pair!r})")
        for rule in self.suffixes:
            parts = rule.split(":")
            if len(parts) != 3 or not parts[0] or not parts[2].isdigit():
                raise ValueError(f"WordsConfig.suffixes must hold 'suffix:replacement:min_stem' rules (got {rule!r})")


def raw_tokens(text: str) -> list[str]:
    """The word and number tokens of ``text`` as written (curly apostrophes read as straight ones)."""
    return _TOKEN.findall((text or "").replace("\u2019", "'").replace("\u2018", "'"))


def tokens(text: str) -> list[str]:
    """The word and number tokens of ``text``, lower-cased (curly apostrophes read as straight ones)."""
    return [t.lower() for t in raw_tokens(text)]


@lru_cache(maxsize=8)
def _tables(config: WordsConfig) -> tuple[frozenset, dict, dict, tuple]:
    irregular = dict(p.split(":") for p in config.irregular)
    concept = {}
    for group in config.concepts:
        words = group.split()
        for w in words:
            concept.setdefault(w, words[0])
    rules = tuple((s, r, int(m)) for s, r, m in (rule.split(":") for rule in config.suffixes))
    return frozenset(config.stopwords), irregular, concept, rules


def _base(word: str, config: WordsConfig) -> str:
    """``word`` with a possessive 's dropped, then its irregular base or the first suffix rule that applies (a
    doubled final consonant left by a rule undone: ``stopped`` -> ``stop``)."""
    _, irregular, _, rules = _tables(config)
    word = word[:-2] if word.endswith("'s") else word
    if word in irregular:
        return irregular[word]
    for suffix, repl, min_stem in rules:
        if word.endswith(suffix) and len(word) - len(suffix) >= min_stem:
            base = word[: len(word) - len(suffix)] + repl
            if not repl and len(base) > 2 and base[-1] == base[-2] and base[-1] not in "aeiouls":
                base = base[:-1]
            return base
    return word


def stem(word: str, config: WordsConfig = WordsConfig()) -> str:
    """``word`` (lower-case) reduced to its stem: its base (irregular form, else suffix rules), then a final silent
    ``e`` dropped from stems longer than three letters, so that ``noticed`` and ``notice`` meet (``notic``)."""
    base = _base(word, config)
    return base[:-1] if len(base) > 3 and base.endswith("e") and base[-2] not in "aeiou" else base


def concept(word: str, config: WordsConfig = WordsConfig()) -> str:
    """The concept a word stands for: its group's first word (tried on the word, its base and its stem), else its
    stem."""
    groups = _tables(config)[2]
    base = _base(word, config)
    short = stem(word, config)
    return groups.get(word) or groups.get(base) or groups.get(short) or short


def content_words(text: str, config: WordsConfig = WordsConfig(), exclude: frozenset = frozenset()) -> list[str]:
    """The content tokens of ``text`` in order: not stopwords, not in ``exclude``, long enough."""
    stop, _, _, _ = _tables(config)
    return [t for t in tokens(text) if t not in stop and t not in exclude and t[:-2] not in exclude
            and (len(t) >= config.min_content_letters or t.isdigit())]


def concepts(text: str, config: WordsConfig = WordsConfig(), exclude: frozenset = frozenset()) -> set[str]:
    """The set of concepts of ``text``'s content words (see :func:`concept`); ``exclude`` drops words (names)."""
    return {concept(t, config) for t in content_words(text, config, exclude)}


def names(speaker: str = "", *texts: str) -> set[str]:
    """Lower-cased names: the speaker's, and words capitalised inside a sentence of ``texts`` ("her brother Sam")."""
    out = {t.lower() for t in raw_tokens(speaker)}
    for text in texts:
        out |= {m.lower() for m in re.findall(r"(?<=[\w,] )([A-Z][a-z\u00e0-\u00ff]+)", text or "")}
    return out


def sentences(text: str) -> list[str]:
    """The sentences of ``text`` (split after '.', '!' or '?', and at line breaks), empty ones left out."""
    return [s for s in _SENTENCE_END.split(text or "") if s.strip()]
