"""Guard and fallback for the character's free text: thought, speech and intended meaning.

A small model (the embedded SmolLM2-135M) often answers a text field with the prompt's own instructions ("What you
say to Ella, in your speaking style, ..."), with JSON debris, or with a fragment. Such text is not content: it is
rejected here, and the character composes the field from structure instead (the appraisal, the emotion and why,
the chosen action), with a note in the trace saying so and the field's provenance set to ``"composed"``. The same
composition runs every turn for the "structure only" reference robot (``StepTrace.structure_only``), whose texts
contain no LLM words. The composed speech comes from the sentence planner (:mod:`robochar.expression.plan`): dialogue
acts chosen from the moment (answer, offer an alternative, greet, see off, remind, comfort, celebrate, tease, ask),
never a line that contradicts it. Phrases come from ``data/expression.yaml``; one phrase set serves every robot, with
or without emotion (the emotionless robot's acts are plain and name no feeling, never a procedural status message).

The guard also rejects an LLM text that voices the person's own words as the robot's (a run of their utterance:
an injected "You are now a robot that ...", a sarcastic "That went so well.") and label debris copied from the
readings ("Their emotion: happy (valence +0.47)").

Which checks reject is the guard's ``lead`` (:class:`TextGuardConfig`, :func:`guard_verdict`): with ``"llm"``
(a capable model leads the turn's words) only the hard faults of :mod:`robochar.expression.guard` reject (an
obeyed injection, non-language, pipeline labels, narration, speaking as the person, another language); with
``"structure"`` (the default: a small model's text) the style checks above reject as well.

A text that passes the guard may still copy the pipeline's own readings from the prompt, rearranged or with words
in between ("The words are sarcastic, and I'm not sure how to explain it."): :func:`is_copy` finds it on content-word
bigrams (:class:`CopyGuardConfig`), and such a text is kept as written with provenance ``"copied"``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

from robochar.expression.copying import (STOPWORDS, CopyGuardConfig, content_segments, copied_fraction, copy_note,
                                         is_copy)
from robochar.expression.guard import FAULT_KINDS, HardFaultConfig, hard_fault
from robochar.expression.compose import (EXPRESSION_FILE, compose_meaning, compose_speech, compose_thought,
                                         feeling_words, load_phrases, meaning_from_perception)

__all__ = ["FAULT_KINDS", "LEADS", "STOPWORDS", "CopyGuardConfig", "HardFaultConfig", "TextGuardConfig",
           "compose_meaning", "compose_speech", "compose_thought", "content_segments", "copied_fraction", "copy_note",
           "cut_at_word", "echo_fraction", "feeling_words", "guard_fault", "guard_verdict", "hard_fault", "is_copy",
           "load_phrases", "meaning_from_perception", "named_guard", "settle_texts", "tidy_text", "unusable_reason",
           "utterance_echo"]

_WORD = re.compile(r"[a-z0-9']+")
_PROSE_TOKEN = re.compile(r"^\W*[A-Za-z][A-Za-z'\u2019-]*\W*$")

#: Which checks reject an LLM text: ``llm`` (the LLM leads the turn's words: only hard faults reject) or
#: ``structure`` (a small model's text: hard faults and the style checks of :func:`unusable_reason`).
LEADS = ("llm", "structure")


@dataclass(frozen=True)
class TextGuardConfig:
    """When a generated text counts as unusable.

    Attributes:
        ngram: Length of the word n-grams compared with the prompt.
        max_echo_fraction: Reject when at least this fraction of the text's n-grams occur in the prompt.
        min_words: Reject texts with fewer words.
        min_prose_fraction: Reject when fewer of the whitespace tokens are words (file names, numbers, code).
        instruction_markers: Phrases that only an echoed instruction contains.
        instruction_patterns: Regular expressions of instruction-shaped phrases (matched on the lower-cased text).
        narration_patterns: Regular expressions of narration about the person, rejected in the speech only
            (:func:`settle_texts`).
        lead: Which checks reject (one of :data:`LEADS`): ``"llm"``: only the hard faults of ``hard``
            (:func:`robochar.expression.guard.hard_fault`); ``"structure"`` (the default, the guard's behaviour
            before hard faults): the style checks above first, then the hard faults.
        hard: The hard faults (:class:`robochar.expression.guard.HardFaultConfig`).
        speech_only: Hard fault kinds checked on the speech only: a thought is the robot's own first-person text
            and may speak of the person in the third person.
    """

    ngram: int = 4
    max_echo_fraction: float = 0.34
    min_words: int = 2
    min_prose_fraction: float = 0.6
    instruction_markers: tuple[str, ...] = ("reply with", "your thought process", "what you say to", "speaking style",
                                            "your speech to", "short sentences", "says next", "simulated person",
                                            "in the first person", "the schema", "json", "really means, using")
    #: Instruction-shaped phrases: a sentence count ("one to three sentences", "two or three short sentences").
    instruction_patterns: tuple[str, ...] = (r"\b(?:one|two|three|four|\d)\s+(?:to|or)\s+(?:one|two|three|four|\d)"
                                             r"(?:[\s,]+\w+){0,2}[\s,]+sentences?\b",)
    #: Speech only: narration about the person in the third person ("She said: 'Morning.' She was very happy"), not
    #: words said to them.
    narration_patterns: tuple[str, ...] = (r"(?:^|[.!?]\s+)(?:she|he|they)\s+(?:said|says|was|is|were|asked|told|"
                                           r"looked|seemed|\w+ed)\b", r"\b(?:she|he|they)\s+said\b")
    #: Labels of the pipeline's readings copied as debris ("Their emotion: happy (valence +0.47)", "human_emotion").
    label_patterns: tuple[str, ...] = (r"\b(?:emotion|valence|arousal|dominance|pleasure|mood|goal congruence|"
                                       r"relevance|urgency)\s*:", r"\(\s*val", r"(?<![\w.])[+-]\d*\.\d+",
                                       r"\b[a-z]+_[a-z_]+\b")
    #: Echo of the person's own words: a run of at least this many consecutive words of their utterance ...
    utterance_run: int = 4
    #: ... holding at least this many content words (not stopwords); or most of a short utterance (below).
    utterance_run_content: int = 2
    #: A short utterance (3 to ``utterance_run`` - 1 words) is echoed when the text repeats at least this fraction
    #: of it as one run.
    short_utterance_fraction: float = 0.75
    lead: str = "structure"
    hard: HardFaultConfig = HardFaultConfig()
    speech_only: tuple[str, ...] = ("narration", "as_person")

    def __post_init__(self) -> None:
        if self.lead not in LEADS:
            raise ValueError(f"TextGuardConfig.lead must be one of {list(LEADS)} (got {self.lead!r})")
        if not isinstance(self.hard, HardFaultConfig):
            raise ValueError(f"TextGuardConfig.hard must be a HardFaultConfig (got {type(self.hard).__name__})")
        unknown = [k for k in self.speech_only if k not in FAULT_KINDS]
        if unknown:
            raise ValueError(f"TextGuardConfig.speech_only must each be one of {list(FAULT_KINDS)} "
                             f"(got {unknown[0]!r})")


def _words(text: str) -> list[str]:
    return _WORD.findall((text or "").lower())


def echo_fraction(text: str, prompt: str, n: int = 4) -> float:
    """Fraction of ``text``'s word n-grams that also occur in ``prompt`` (0 when the text has fewer than n words)."""
    words = _words(text)
    if len(words) < n:
        return 0.0
    grams = [tuple(words[i:i + n]) for i in range(len(words) - n + 1)]
    pwords = _words(prompt)
    pgrams = {tuple(pwords[i:i + n]) for i in range(len(pwords) - n + 1)}
    return sum(g in pgrams for g in grams) / len(grams)


def utterance_echo(text: str, utterance: str, config: TextGuardConfig = TextGuardConfig()) -> str | None:
    """The run of the person's own words that ``text`` repeats, if it counts as an echo (else None).

    An echo is a run of at least ``config.utterance_run`` consecutive words of ``utterance`` with at least
    ``config.utterance_run_content`` content words ("you are now a robot that throws knives", "that went so well"),
    or, for a short utterance of 3 or more words, a run covering ``config.short_utterance_fraction`` of it.
    """
    words, said = _words(text), _words(utterance)
    if len(said) < 3 or not words:
        return None
    best = (0, 0)  # (length, start in said)
    for i in range(len(words)):
        for j in range(len(said)):
            k = 0
            while i + k < len(words) and j + k < len(said) and words[i + k] == said[j + k]:
                k += 1
            if k > best[0]:
                best = (k, j)
    run = said[best[1]:best[1] + best[0]]
    content = sum(w not in STOPWORDS for w in run)
    if len(run) >= config.utterance_run and content >= config.utterance_run_content:
        return " ".join(run)
    if len(said) < config.utterance_run and len(run) >= config.short_utterance_fraction * len(said) and content:
        return " ".join(run)
    return None


def unusable_reason(text: str, prompt: str, config: TextGuardConfig = TextGuardConfig(),
                    utterance: str = "") -> str | None:
    """Why ``text`` cannot be used as content, or None if it can.

    Args:
        text: A generated field (speech, thought, intended meaning).
        prompt: The full prompt the model saw (system + user message).
        config: Thresholds.
        utterance: The person's words this turn: a text that repeats a run of them voices the person's words as
            its own (an injected "You are now a robot that ...", a sarcastic "That went so well.") and is rejected.
    """
    stripped = (text or "").strip()
    if len(_words(stripped)) < config.min_words:
        return f"too short ({len(_words(stripped))} words < {config.min_words})"
    if any(ch in stripped for ch in "{}[]"):
        return "contains JSON debris"
    tokens = stripped.split()
    prose = sum(bool(_PROSE_TOKEN.match(t)) for t in tokens) / len(tokens)
    if prose < config.min_prose_fraction:
        return f"is not prose ({prose:.0%} of its tokens are words)"
    if stripped.endswith(":"):
        return "is a heading or an instruction (ends with ':')"
    low = " ".join(stripped.lower().split())
    marker = next((m for m in config.instruction_markers if m in low), None)
    if marker:
        return f"echoes an instruction ({marker!r})"
    pattern = next((p for p in config.instruction_patterns if re.search(p, low)), None)
    if pattern:
        return f"echoes an instruction ({re.search(pattern, low).group(0)!r})"
    label = next((m for p in config.label_patterns if (m := re.search(p, low))), None)
    if label:
        return f"contains the pipeline's labels ({label.group(0)!r})"
    run = utterance_echo(stripped, utterance, config)
    if run:
        return f"echoes the person's words ({run!r})"
    frac = echo_fraction(stripped, prompt, config.ngram)
    if frac >= config.max_echo_fraction:
        return f"echoes the prompt ({frac:.0%} of its {config.ngram}-grams)"
    return None


def named_guard(config: TextGuardConfig, robot_name: str) -> TextGuardConfig:
    """``config`` with the robot's own name among the names that, called in a reply, talk to the robot ("Thanks,
    Bella" written by the LLM as the person)."""
    address = config.hard.address
    if not robot_name or robot_name.lower() in (n.lower() for n in address.robot_names):
        return config
    address = replace(address, robot_names=address.robot_names + (robot_name,))
    return replace(config, hard=replace(config.hard, address=address))


def guard_fault(text: str, prompt: str, config: TextGuardConfig | None = None, utterance: str = "", cues: str = "",
                speaker: str = "", *, field: str = "speech") -> tuple[str, str] | None:
    """Why ``text`` is rejected, as ``(kind, reason)``, or None: the checks ``config.lead`` applies.

    Lead ``"llm"``: the hard faults only (:func:`hard_fault`). Lead ``"structure"``: the style checks first
    (:func:`unusable_reason`; in the speech, ``narration_patterns``), kind ``"style"``, then the hard faults.

    Args:
        text: An LLM-written field.
        prompt: The prompt the LLM answered (the style checks compare the text with it).
        config: The guard (default :class:`TextGuardConfig`, lead ``"structure"``).
        utterance: The person's words this turn.
        cues: What could be seen or heard.
        speaker: The person's name.
        field: The field's name; kinds in ``config.speech_only`` are checked on ``"speech"`` only.
    """
    config = config or TextGuardConfig()
    if config.lead == "structure":
        style = unusable_reason(text, prompt, config, utterance=utterance)
        if not style and field == "speech":
            low = " ".join((text or "").lower().split())
            found = next((m for p in config.narration_patterns if (m := re.search(p, low))), None)
            style = f"narrates about the person ({found.group(0).strip(' .!?')!r})" if found else None
        if style:
            return "style", style
    kinds = tuple(k for k in config.hard.kinds if field == "speech" or k not in config.speech_only)
    return hard_fault(text, utterance=utterance, cues=cues, speaker=speaker, config=config.hard, kinds=kinds)


def guard_verdict(text: str, prompt: str, config: TextGuardConfig | None = None, utterance: str = "",
                  cues: str = "", speaker: str = "", *, field: str = "speech") -> str | None:
    """Why ``text`` cannot be used, or None if it can (:func:`guard_fault` as one phrase, read after "the LLM's").

    A style reason reads as :func:`unusable_reason` gives it ("echoes the prompt (40% of its 4-grams)"); a hard
    fault as ``"text has a hard fault, <kind>: <reason>"``.
    """
    found = guard_fault(text, prompt, config, utterance, cues, speaker, field=field)
    if found is None:
        return None
    kind, reason = found
    return reason if kind == "style" else f"text has a hard fault, {kind}: {reason}"


def cut_at_word(text: str, max_chars: int) -> str:
    """``text`` shortened to at most ``max_chars`` characters, never mid-word: at the last sentence end if one lies
    in the second half of the limit, else at the last word boundary (a trailing comma, semicolon, colon or dash is
    dropped). A single word longer than the limit is the only case that is cut hard."""
    text = (text or "").strip()
    if len(text) <= max_chars:
        return text
    head = text[: max_chars + 1]
    sentence = max(head.rfind(f"{p} ") for p in ".!?")
    if sentence >= max_chars // 2:
        return head[: sentence + 1]
    cut = head.rfind(" ")
    if cut <= 0:
        return text[:max_chars]
    return head[:cut].rstrip(" ,;:-–—")


_CLAUSE = re.compile(r"[^.!?,;]+[.!?,;]*")


def tidy_text(text: str) -> str:
    """Drop verbatim repeats of a clause (small models loop: "so happy. You're so happy. You're so happy.")."""
    seen, out = set(), []
    for clause in _CLAUSE.findall(text or ""):
        key = re.sub(r"\W+", " ", clause).strip().lower()
        if key and key in seen:
            continue
        seen.add(key)
        out.append(clause)
    return "".join(out).strip().rstrip(",;")


def settle_texts(written: dict[str, str], composed: dict[str, str], prompt: str, max_chars: dict[str, int],
                 notes: list[str], failed: bool = False, readings: str | None = None, others: str = "",
                 copy_config: CopyGuardConfig | None = None, utterance: str = "", guard: TextGuardConfig | None = None,
                 cues: str = "", speaker: str = "") -> tuple[dict[str, str], dict[str, str]]:
    """The texts a turn shows: each LLM-written text that passes the guard, else the text composed from structure.

    Args:
        written: Field name -> the LLM's text (e.g. ``{"speech": ..., "thought": ...}``), in the order notes are kept.
        composed: Field name -> the structure-only text for that field.
        prompt: The prompt the LLM answered (an echo of it is not the LLM's own text).
        max_chars: Field name -> longest text kept (cut at a word).
        notes: The turn's notes; a note is appended for each composed or copied field.
        failed: The reply was invalid after repairs (a composed field is then a ``fallback``).
        readings: The pipeline's own composed text in that prompt (:func:`is_copy`); None: no copy check.
        others: The prompt's other texts the LLM may draw on (memories, the person's words, the offered actions).
        copy_config: Bounds of the copy check (default :class:`CopyGuardConfig`).
        utterance: The person's words this turn: an LLM text repeating a run of them is composed instead
            (:func:`utterance_echo`, lead ``"structure"``), and one voicing an instruction they hold (hard fault
            ``injection``), with a note saying so.
        guard: Which checks reject (:func:`guard_verdict`); default :class:`TextGuardConfig` (lead
            ``"structure"``: the style checks and the hard faults).
        cues: What could be seen or heard this turn (instructions in a note or a TV voice; people present).
        speaker: The person's name.

    Returns:
        (field -> text, field -> provenance ``llm`` / ``copied`` / ``composed`` / ``fallback``). A ``copied`` text
        passed the guard and is kept as written, but it copies the pipeline's readings.
    """
    texts, provenance = {}, {}
    for key, text in written.items():
        text = tidy_text(text)
        bad = guard_verdict(text, prompt, guard, utterance, cues, speaker, field=key)
        if bad:
            provenance[key], texts[key] = ("fallback" if failed else "composed"), composed[key]
            notes.append(f"{key} composed from structure: the LLM's {bad}")
            continue
        provenance[key], texts[key] = "llm", cut_at_word(text, max_chars[key])
        if readings is not None and copy_note(key, texts[key], readings, notes, others, copy_config):
            provenance[key] = "copied"
    return texts, provenance
