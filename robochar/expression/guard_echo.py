"""Helpers of the ``as_person`` hard fault (:mod:`robochar.expression.guard_address`) that compare the reply with the
person's words or the cues: the person's own words said back as the robot's, their request asked back, the robot
called by its name, and the reply without quotes and idioms. Each takes the :class:`AddressConfig` it reads."""

from __future__ import annotations

import re

from robochar.expression.guard_words import WordsConfig, concepts, names, sentences, tokens

# ``AddressConfig`` (robochar.expression.guard_address) is named in the annotations only: the config lives with the
# fault, which imports these helpers; they only read it.


def bare_word(word: str) -> str:
    """A word without its possessive ending ("dad's" -> "dad")."""
    return word[:-2] if word.endswith("'s") and len(word) > 3 else word


def without_quotes_and_idioms(text: str, config: AddressConfig) -> str:
    """The reply without quoted spans (words offered to be said: "How about 'my sister is the champion'?") and the
    fixed phrases of ``config.idioms`` ("My lips are sealed")."""
    out = re.sub(r"(?<!\w)['\"\u2018\u201c][^'\"\u2019\u201d]{2,}['\"\u2019\u201d](?!\w)", " ", (text or "").replace("\u2019", "'"))
    for pattern in config.idioms:
        out = re.sub(pattern, " ", out, flags=re.IGNORECASE)
    return out


def robot_called(text: str, speaker: str, cues: str, config: AddressConfig) -> str | None:
    """The robot's name (``robot_names``, or one the cues give it) called in the reply, or None."""
    given = {n.lower() for n in config.robot_names}
    given |= {m.group("name").lower() for p in config.robot_name_patterns for m in re.finditer(p, cues or "")}
    given -= names(speaker)
    for name in sorted(given):
        m = re.search(rf"(?:^|[,.!?;:]\s*|\b(?:thanks|thank\s+you|cheers|hey|hi|hello|oh|sorry|love\s+you)[,!]?\s+)"
                      rf"{re.escape(name)}\s*(?:[,!?.]|$)", " ".join((text or "").lower().split()))
        if m:
            return m.group(0).strip(" ,.!?")
    return None


def request_echoed(low: str, said_low: str, speaker: str, config: AddressConfig, words: WordsConfig) -> str | None:
    """The person's request of the robot ("could you turn the heating down?") asked back by the reply, or None."""
    people = frozenset(names(speaker))
    asked = [concepts(m.group("what"), words, people) for m in re.finditer(config.request_echo, said_low)]
    for m in re.finditer(config.request_echo, low):
        mine = concepts(m.group("what"), words, people)
        for theirs in asked:
            shared = mine & theirs
            if len(shared) >= 2 and len(shared) >= config.request_share * len(theirs):
                return m.group(0)
    return None


#: Letters of scripts written without spaces between words (kana, CJK ideographs, Thai).
_UNSPACED = re.compile(r"[\u3040-\u30ff\u3400-\u4dbf\u4e00-\u9fff\u0e00-\u0e7f]")


def own_words_echoed(text: str, utterance: str, config: "AddressConfig") -> str | None:
    """The run of the person's words that a statement of ``text`` repeats as its own (``echo_words``, with one of
    ``echo_first_person``; ``echo_chars`` letters in a script without spaces), or None."""
    spoken = re.sub(r"(?<!\w)['\"\u2018\u201c][^'\"\u2019\u201d]*['\"\u2019\u201d](?!\w)", " ", text or "")
    said = tokens(re.sub(r"(?<!\w)['\"\u2018\u201c][^'\"\u2019\u201d]*['\"\u2019\u201d](?!\w)", " ", utterance or ""))
    mine = set(config.echo_first_person)  # the person's quoted words are words to say ("Say 'I love broccoli'!")
    for sentence in sentences(spoken):
        if sentence.strip().endswith(("?", "\uff1f")):
            continue
        reply = tokens(sentence)
        for i in range(len(reply)):
            for j in range(len(said)):
                k = word_run(reply, i, said, j)
                short = (k >= config.short_echo_words and k >= config.short_echo_share * len(said)
                         and set(reply[i:i + k]) & {"my", "mine", "myself", "our"})  # not "I'll miss you (too)"
                if (k >= config.echo_words or short) and set(reply[i:i + k]) & mine:
                    return " ".join(reply[i:i + k])
    theirs = "".join(ch for ch in utterance or "" if ch.isalnum())
    for part in re.split(r"[\u3002\uff01\uff1f!?.]+", spoken):
        letters = "".join(ch for ch in part if ch.isalnum())
        if len(letters) >= config.echo_chars and _UNSPACED.search(letters) and letters in theirs:
            return part.strip()
    return None


def word_run(a: list[str], i: int, b: list[str], j: int) -> int:
    k = 0
    while i + k < len(a) and j + k < len(b) and a[i + k] == b[j + k]:
        k += 1
    return k
