"""The copy check of the guard: whether a text that passed the guard copies the pipeline's own composed readings
(provenance ``"copied"``). Re-exported by :mod:`robochar.expression`."""

from __future__ import annotations

import re
from dataclasses import dataclass

#: Words that carry no content of their own: sharing them says nothing about copying.
STOPWORDS = frozenset("""
a an the and or but nor if so because as than then that this these those there here of to in on at by for with
from into onto about over under after before between through it its is are was were be been being am do does did
done have has had having will would shall should can could may might must i me my mine myself you your yours
yourself we us our ours they them their theirs he him his she her hers what which who whom whose when where why
how all any some no not only just very too also more most much such own same other each both few up down out off
again once now still even let oh ok okay yes yeah one i'm i'll i've i'd you're you'll you've you'd we're we'll
we've they're they'll he'll she'll don't doesn't didn't can't won't isn't aren't wasn't weren't couldn't
wouldn't shouldn't
""".split())

_CONTENT_TOKEN = re.compile(r"[a-z]+(?:'[a-z]+)*|\d+(?:\.\d+)?")
_SEGMENT_END = re.compile(r"[.!?;]+(?=\s|$)|\n")


@dataclass(frozen=True)
class CopyGuardConfig:
    """When a text that passed the guard copies the pipeline's own composed text (provenance ``"copied"``).

    A small model copies the readings the pipeline put in its prompt ("The words are sarcastic.", "Their emotion:
    stressed") into its speech or thought; the echo guard's 4-grams miss it when the words are rearranged or
    interleaved with the model's own ("The words are sarcastic, and I'm not sure how to explain it."). The copy
    check compares content words (lower-cased, possessive 's stripped, underscores splitting words, stopwords
    dropped) in n-grams that never span a sentence end: a text is a copy when it shares at least
    ``min_shared_ngrams`` of them with the readings and the shared n-grams cover at least ``max_copied_fraction``
    of its content words. Speech that names the same topic words in its own combinations shares no n-gram.

    Attributes:
        ngram: Length of the content-word n-grams compared (2: bigrams, e.g. "words sarcastic").
        min_shared_ngrams: A copy shares at least this many n-grams with the readings.
        max_copied_fraction: A copy has at least this fraction of its content words inside shared n-grams.
        stopwords: Words dropped before the n-grams are formed.
    """

    ngram: int = 2
    min_shared_ngrams: int = 1
    max_copied_fraction: float = 0.34
    stopwords: frozenset = STOPWORDS


def content_segments(text: str, stopwords: frozenset = STOPWORDS) -> list[list[str]]:
    """The content words of ``text``, one list per sentence (or clause ending in ';', or line).

    Args:
        text: Any text.
        stopwords: Words to drop.

    Returns:
        Lower-cased words without stopwords, possessive 's stripped (``person's`` -> ``person``), underscores
        splitting words (``human_emotion`` -> ``human``, ``emotion``); numbers are kept (``0.67``).
    """
    low = (text or "").lower().replace("\u2019", "'").replace("_", " ")
    out = []
    for segment in _SEGMENT_END.split(low):
        words = [w[:-2] if w.endswith("'s") else w for w in _CONTENT_TOKEN.findall(segment)]
        words = [w for w in words if w and w not in stopwords]
        if words:
            out.append(words)
    return out


def _ngrams(segments: list[list[str]], n: int) -> set[tuple[str, ...]]:
    return {tuple(ws[i:i + n]) for ws in segments for i in range(len(ws) - n + 1)}


def _copied(text: str, readings: str, config: CopyGuardConfig, others: str) -> tuple[int, float]:
    """(shared n-grams, fraction of the text's content words inside them)."""
    n = config.ngram
    segments = content_segments(text, config.stopwords)
    total = sum(len(ws) for ws in segments)
    if total < n:
        return 0, 0.0
    shared = _ngrams(content_segments(readings, config.stopwords), n)
    shared -= _ngrams(content_segments(others, config.stopwords), n)
    covered, found = 0, set()
    for ws in segments:
        inside = [False] * len(ws)
        for i in range(len(ws) - n + 1):
            if tuple(ws[i:i + n]) in shared:
                found.add(tuple(ws[i:i + n]))
                inside[i:i + n] = [True] * n
        covered += sum(inside)
    return len(found), covered / total


def copied_fraction(text: str, readings: str, config: CopyGuardConfig = CopyGuardConfig(), others: str = "") -> float:
    """Fraction of ``text``'s content words that lie in a content-word n-gram it shares with ``readings``.

    Args:
        text: An LLM-written text (speech, thought, intended meaning).
        readings: The text the pipeline composed for the prompt as its own readings and instructions (perception,
            appraisal, emotion and mood lines, notes, instructions); never the memories, the person's words or the
            offered actions.
        config: N-gram length and stopwords.
        others: The prompt's other texts (memories, the person's words, the offered actions, the LLM's own earlier
            text): an n-gram found there is not counted, since the LLM may have taken it from there.

    Returns:
        A value in [0, 1]; 0 when the text has fewer content words than ``config.ngram``.
    """
    return _copied(text, readings, config, others)[1]


def is_copy(text: str, readings: str, config: CopyGuardConfig = CopyGuardConfig(), others: str = "") -> bool:
    """Whether ``text`` copies ``readings``: at least ``config.min_shared_ngrams`` shared content-word n-grams
    covering at least ``config.max_copied_fraction`` of its content words (see :func:`copied_fraction`)."""
    shared, fraction = _copied(text, readings, config, others)
    return shared >= max(1, config.min_shared_ngrams) and fraction >= config.max_copied_fraction


def copy_note(key: str, text: str, readings: str, notes: list[str], others: str = "",
              config: CopyGuardConfig | None = None) -> bool:
    """Whether ``text`` copies ``readings`` (:func:`is_copy`); if it does, a note saying so is appended to ``notes``.

    Args:
        key: The field's name, for the note (``speech``, ``thought``, ``intended_meaning``).
        text: The LLM's text, as kept.
        readings: The pipeline's composed text in the prompt.
        notes: The turn's notes.
        others: The prompt's other texts the LLM may draw on.
        config: Bounds (default :class:`CopyGuardConfig`).
    """
    config = config or CopyGuardConfig()
    if not is_copy(text, readings, config, others):
        return False
    notes.append(f"{key} copies the pipeline's composed text "
                 f"(fraction {copied_fraction(text, readings, config, others):.2f})")
    return True
