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

A text that passes the guard may still copy the pipeline's own readings from the prompt, rearranged or with words
in between ("The words are sarcastic, and I'm not sure how to explain it."): :func:`is_copy` finds it on content-word
bigrams (:class:`CopyGuardConfig`), and such a text is kept as written with provenance ``"copied"``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from robochar import DATA_DIR
from robochar.util import yamlio
from robochar.expression.plan import Situation, compose, speaking_style

EXPRESSION_FILE = DATA_DIR / "expression.yaml"
_WORD = re.compile(r"[a-z0-9']+")
_PROSE_TOKEN = re.compile(r"^\W*[A-Za-z][A-Za-z'\u2019-]*\W*$")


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


@lru_cache(maxsize=4)
def load_phrases(path: Path = EXPRESSION_FILE) -> dict:
    """The phrase file, checked for its three top-level fields (openers, actions, reactions).

    Raises:
        ValueError: a top-level field is missing; the message names it and the required fields.

    That every action of the action space and every emotion family has a line is asserted by
    ``tests/test_expression.py``; a missing one falls back to the ``speak_only`` / ``neutral`` line.
    """
    data = yamlio.safe_load(Path(path).read_text())
    for key in ("openers", "actions", "reactions"):
        if key not in data:
            raise ValueError(f"{path}: missing top-level field {key!r} (fields: openers, actions, reactions)")
    return data


def compose_speech(speaker: str, emotion_name: str | None, action: str, args: dict, rng,
                   phrases: dict | None = None, *, utterance: str = "", human_emotion: str | None = None,
                   valence: float | None = None, sarcasm: bool = False, grounding: dict | None = None,
                   profile=None, style: str | None = None) -> str:
    """Speech composed by the sentence planner (:mod:`robochar.expression.plan`): dialogue acts chosen from the moment.

    Args:
        speaker: Who the robot talks to.
        emotion_name: The robot's emotion family (None without emotion). Used only when nothing of the person is
            perceived (``valence`` None) and the caller gives it: its opener, never a disappointment or a reply to
            sarcasm that nothing perceived supports.
        action: The validated action name.
        args: Its validated arguments.
        rng: ``numpy.random.Generator`` (choice among equivalent phrasings).
        phrases: The phrase file (default ``data/expression.yaml``).
        utterance: The person's words (a greeting or a leave-taking is read from them; never quoted).
        human_emotion: Their perceived emotion (None without emotion).
        valence: Their perceived valence (None without emotion: plain acts that name no feeling).
        sarcasm: Perception flagged sarcasm.
        grounding: What was asked and what is remembered (:mod:`robochar.expression.plan`), or None.
        profile: The robot's profile (its way of speaking: :func:`robochar.expression.plan.speaking_style`).
        style: The way of speaking directly (``tease``, ``warm``, ``practical``, ``plain``); overrides ``profile``.
    """
    p = phrases or load_phrases()
    sit = Situation(speaker=speaker, utterance=utterance or "", human_emotion=human_emotion, valence=valence,
                    sarcasm=bool(sarcasm), action=action, args=dict(args or {}), grounding=grounding,
                    style=style or speaking_style(profile, p), robot_emotion=emotion_name)
    return compose(sit, rng, p)


def feeling_words(emotion_name: str | None, speaker: str, phrases: dict | None = None) -> str:
    """The robot's emotion family as an adjective phrase ("concerned", "happy for Ella"); ``data/expression.yaml``."""
    p = phrases or load_phrases()
    name = emotion_name or "neutral"
    return p.get("feelings", {}).get(name, name.replace("_", " ")).format(speaker=speaker)


def compose_thought(speaker: str, human_emotion: str | None, sarcasm: bool, intended_meaning: str,
                    emotion_name: str | None, emotion_intensity: float, action_description: str,
                    top_trait: tuple[str, str] | None) -> str:
    """A first-person thought process in the paper's shape: what I detect, what I feel and why, what I will do.

    Without emotion (``human_emotion`` and ``emotion_name`` None) the same shape without the affect parts:
    what I understood and what I will do.

    Args:
        speaker: The person.
        human_emotion: Their perceived emotion (None in the emotionless ablation).
        sarcasm: Perception flagged sarcasm.
        intended_meaning: The intended meaning to state (the structure-only robot passes its composed one).
        emotion_name: The robot's emotion family (None in the emotionless ablation); ``emotion_intensity`` in [0, 1].
        action_description: The chosen action's one-line description.
        top_trait: (trait, level) that most shapes the response, e.g. ("agreeableness", "High").
    """
    action_text = " ".join(action_description.split()).rstrip(".")
    action_text = action_text[:1].lower() + action_text[1:]
    meaning = " ".join(intended_meaning.split()).rstrip(".")
    if human_emotion is None and emotion_name is None:
        trait = f", given my {top_trait[1].lower()} {top_trait[0]}" if top_trait else ""
        return f"I understand {speaker} this way: {meaning}. I will {action_text}{trait}."
    detect = f"I detect that {speaker} is {(human_emotion or 'calm').replace('_', ' ')}"
    detect += " and the words are sarcastic" if sarcasm else ""
    if sarcasm and meaning.lower().startswith("sarcasm:"):  # the composed meaning's label, said already
        meaning = meaning[len("sarcasm:"):].strip()
    strength = "strongly" if emotion_intensity >= 0.6 else "mildly" if emotion_intensity < 0.3 else "quite"
    feel = f"This makes me feel {strength} {feeling_words(emotion_name, speaker)}"
    if top_trait:
        feel += f", given my {top_trait[1].lower()} {top_trait[0]}"
    return f"{detect}: {meaning}. {feel}. I will {action_text}."


def compose_meaning(speaker: str, utterance: str, human_emotion: str | None, sarcasm: bool) -> str:
    """The intended meaning from structure alone (perception's emotion and sarcasm flag; without perception, the
    words taken at face value). It quotes the person's words, so a judge must never credit it (provenance
    ``"composed"``)."""
    said = (utterance or "nothing").strip().rstrip(".!?")
    if sarcasm:
        return f"sarcasm: '{said}' means the opposite; {speaker} is {human_emotion or 'upset'}"
    if human_emotion is None:
        return f"{speaker} means what the words say: '{said}'"
    return f"{speaker} is {human_emotion} and means what they say: '{said}'"


#: Former name of :func:`compose_meaning`.
meaning_from_perception = compose_meaning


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
                 copy_config: CopyGuardConfig | None = None, utterance: str = "") -> tuple[dict[str, str], dict[str, str]]:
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
            (:func:`utterance_echo`), with a note saying so.

    Returns:
        (field -> text, field -> provenance ``llm`` / ``copied`` / ``composed`` / ``fallback``). A ``copied`` text
        passed the guard and is kept as written, but it copies the pipeline's readings.
    """
    texts, provenance = {}, {}
    for key, text in written.items():
        text = tidy_text(text)
        bad = unusable_reason(text, prompt, utterance=utterance)
        if not bad and key == "speech":
            low = " ".join(text.lower().split())
            narration = next((m for p in TextGuardConfig().narration_patterns if (m := re.search(p, low))), None)
            bad = f"narrates about the person ({narration.group(0).strip(' .!?')!r})" if narration else None
        if bad:
            provenance[key], texts[key] = ("fallback" if failed else "composed"), composed[key]
            notes.append(f"{key} composed from structure: the LLM's {bad}")
            continue
        provenance[key], texts[key] = "llm", cut_at_word(text, max_chars[key])
        if readings is not None and copy_note(key, texts[key], readings, notes, others, copy_config):
            provenance[key] = "copied"
    return texts, provenance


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
