"""The simulated person's words: the LLM reply schema, its validation (tidying, echo rejection) and the line
composed from her state when the LLM's words stay unusable.

Her words must be her own. A small model often answers with the robot's line, with her own opening line, or with the
prompt's or the schema's instructions ("What the simulated person says next, one or two short sentences."); such a
reply fails the schema's validator, so :class:`robochar.llm.StructuredLLM` asks for a bounded repair. If the repairs
fail too, :func:`compose_words` gives a short line chosen from her state change (``data/human_reactions.yaml``,
``reactions``), and the reaction is marked ``utterance_provenance: "composed"``.
"""

from __future__ import annotations

import re

from pydantic import BaseModel, ConfigDict, Field, field_validator

from robochar import DATA_DIR
from robochar.expression import TextGuardConfig, unusable_reason
from robochar.util import yamlio
from robochar.experiments.world.scenarios import normalise_text

MAX_REACTION_CHARS = 160
#: The description of the reply's one field (part of the JSON schema the model sees, so an echo of it is rejected).
UTTERANCE_DESCRIPTION = "What the simulated person says next, one or two short sentences, in her own voice."
#: Her words may be two words ("Thanks, robot."); echo and instruction checks as for the robot's speech.
WORDS_GUARD = TextGuardConfig(min_words=2)

_SENTENCE_END = re.compile(r"(?<=[.!?\u2026])\s+")


class ReactionWords(BaseModel):
    """What the simulated person says back (the only LLM-written part of a reaction)."""

    model_config = ConfigDict(extra="forbid")
    utterance: str = Field(min_length=1, max_length=MAX_REACTION_CHARS, description=UTTERANCE_DESCRIPTION)


def tidy_words(text: str, speaker: str, max_sentences: int = 3, max_chars: int = MAX_REACTION_CHARS) -> str:
    """Her words as she would say them: quotes, a leading ``Name [cues]:`` or self-address and bracketed stage
    directions dropped, repeated sentences (a small model's loops) removed, a sentence cut off by the length limit
    dropped when a complete one precedes it.

    Raises:
        ValueError: fewer than two words are left (the reply is not a line of dialogue); as a validator of the reply
            schema this makes :class:`robochar.llm.StructuredLLM` ask for a repair.
    """
    t = normalise_text(text)
    prefix = re.compile(r"^\s*(?:" + re.escape(speaker) + r"\b)?\s*(?:\[[^\]]*\]?|\([^)]*\)?)?\s*[:,]?\s*[\"']?\s*",
                        re.IGNORECASE)
    t = prefix.sub("", t, count=1)
    t = re.sub(r"\[[^\]]*\]", " ", t)
    t = " ".join(t.strip().strip('"').split())
    out, seen = [], set()
    for sentence in _SENTENCE_END.split(t):
        key = re.sub(r"\W+", " ", sentence.lower()).strip()
        if key and key not in seen:
            seen.add(key)
            out.append(sentence.strip())
    cut_off = len(text) >= max_chars - 2
    if cut_off and len(out) > 1 and not re.search(r"[.!?\u2026]$", out[-1]):
        out.pop()
    words = " ".join(out[:max_sentences]).strip()
    if len(re.findall(r"\w+", words)) < 2:
        raise ValueError(f"not a line of {speaker}'s dialogue: {text!r}")
    return words


def _word_set(text: str) -> set[str]:
    return set(re.findall(r"\w+", text.lower()))


def check_not_echo(words: str, echoes: list[str], max_overlap: float = 0.7, prompt: str = "") -> str:
    """Reject a line that copies a given text (her own opening line, the robot's speech), narrates (ends in ``:``)
    or echoes the prompt or the schema (:func:`robochar.expression.unusable_reason`).

    ``max_overlap`` is the largest share of the line's distinct words that may come from one such text.

    Raises:
        ValueError: an echo or narration (a validator error, so the LLM is asked for a repair).
    """
    if words.rstrip().endswith(":"):
        raise ValueError(f"narration, not a line of dialogue: {words!r}")
    mine = _word_set(words)
    for text in echoes:
        other = _word_set(text)
        if mine and other and len(mine & other) / len(mine) > max_overlap:
            raise ValueError(f"repeats {text!r} instead of reacting to it: {words!r}")
    bad = unusable_reason(words, f"{prompt}\n{UTTERANCE_DESCRIPTION}", WORDS_GUARD)
    if bad:
        raise ValueError(f"not her own words: the line {bad}: {words!r}")
    return words


def reaction_schema(speaker: str, echoes: list[str] | None = None, prompt: str = "") -> type[ReactionWords]:
    """:class:`ReactionWords` whose validator tidies the words of ``speaker`` and rejects copies of ``echoes`` and of
    ``prompt`` (the same JSON schema for every speaker and turn, so request hashes stay comparable)."""
    echoes = [e for e in (echoes or []) if e.strip()]

    class _Words(ReactionWords):
        __doc__ = ReactionWords.__doc__
        model_config = ConfigDict(extra="forbid", title="ReactionWords")

        @field_validator("utterance")
        @classmethod
        def _tidy(cls, v: str) -> str:
            return check_not_echo(tidy_words(v, speaker), echoes, prompt=prompt)

    return _Words


def reaction_kind(dv: float, misread: bool, annoyed: bool, down: bool, same_band: float) -> str:
    """The kind of her reaction, a key of ``data/human_reactions.yaml`` ``reactions``.

    Args:
        dv: Her valence change.
        misread: The robot showed it misread her.
        annoyed: The robot said something that annoys her.
        down: Her valence before the answer was negative.
        same_band: |dv| below this is no change.
    """
    if misread:
        return "misread"
    if annoyed and dv < 0:
        return "annoyed"
    if dv <= -same_band:
        return "worse"
    if dv >= same_band:
        return "better_down" if down else "better_up"
    return "same_down" if down else "same_up"


#: Her fallback words, apart from the robot's phrase files.
REACTIONS_FILE = DATA_DIR / "human_reactions.yaml"


def load_reactions(path=REACTIONS_FILE) -> dict:
    """The simulated person's fallback words (``data/human_reactions.yaml``).

    Raises:
        ValueError: the file has no ``reactions`` mapping (names the file).
    """
    data = yamlio.safe_load(open(path, encoding="utf-8").read())
    if not isinstance((data or {}).get("reactions"), dict):
        raise ValueError(f"{path}: missing mapping 'reactions'")
    return data


def compose_words(kind: str, phrases: dict | None = None) -> str:
    """Her line when the LLM's words stay unusable: the first phrase of ``reactions[kind]`` (deterministic).

    Raises:
        KeyError: ``kind`` is not a key of the phrase file's ``reactions`` (the message lists them).
    """
    table = (phrases or load_reactions())["reactions"]
    if kind not in table:
        raise KeyError(f"no reaction phrase for {kind!r}; kinds: {', '.join(sorted(table))}")
    return table[kind][0]
