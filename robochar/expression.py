"""Guard and fallback for the character's free text: thought, speech and intended meaning.

A small model (the embedded SmolLM2-135M) often answers a text field with the prompt's own instructions ("What you
say to Ella, in your speaking style, ..."), with JSON debris, or with a fragment. Such text is not content: it is
rejected here, and the character composes the field from structure instead (the appraisal, the emotion and why,
the chosen action), with a note in the trace saying so and the field's provenance set to ``"composed"``. The same
composition runs every turn for the "structure only" reference robot (``StepTrace.structure_only``), whose texts
contain no LLM words. Phrases come from ``data/expression.yaml``; one phrase set serves every robot, with or without
emotion (the emotionless robot's composed speech is the neutral opener, not a procedural status message).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from robochar import DATA_DIR, yamlio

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


def unusable_reason(text: str, prompt: str, config: TextGuardConfig = TextGuardConfig()) -> str | None:
    """Why ``text`` cannot be used as content, or None if it can.

    Args:
        text: A generated field (speech, thought, intended meaning).
        prompt: The full prompt the model saw (system + user message).
        config: Thresholds.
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
    frac = echo_fraction(stripped, prompt, config.ngram)
    if frac >= config.max_echo_fraction:
        return f"echoes the prompt ({frac:.0%} of its {config.ngram}-grams)"
    return None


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


def _words_of(value) -> str:
    return str(value).replace("_", " ")


def _fill(template: str, speaker: str, args: dict) -> str:
    fields = {"speaker": speaker, "drink": "tea", "object": "snack", "style": "dance", "times": "twice"}
    fields.update({k: _words_of(v) for k, v in args.items()})
    return template.format(**fields)


def _pick(options: list[str], rng) -> str:
    return options[int(rng.integers(len(options)))] if len(options) > 1 else options[0]


def compose_speech(speaker: str, emotion_name: str | None, action: str, args: dict, rng,
                   phrases: dict | None = None) -> str:
    """Speech composed from the emotion family and the chosen action.

    Args:
        speaker: Who the robot talks to.
        emotion_name: The robot's emotion family (None without emotion: the neutral opener).
        action: The validated action name.
        args: Its validated arguments.
        rng: ``numpy.random.Generator`` (choice among equivalent phrasings).
        phrases: The phrase file (default ``data/expression.yaml``).
    """
    p = phrases or load_phrases()
    opener = _pick(p["openers"].get(emotion_name or "neutral", p["openers"]["neutral"]), rng)
    said = _pick(p["actions"].get(action, p["actions"]["speak_only"]), rng)
    return f"{_fill(opener, speaker, args)} {_fill(said, speaker, args)}"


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
    action_text = action_description.rstrip(".")
    action_text = action_text[:1].lower() + action_text[1:]
    meaning = intended_meaning.strip().rstrip(".")
    if human_emotion is None and emotion_name is None:
        trait = f", given my {top_trait[1].lower()} {top_trait[0]}" if top_trait else ""
        return f"I understand {speaker} this way: {meaning}. I will {action_text}{trait}."
    detect = f"I detect that {speaker} is {human_emotion or 'calm'}"
    detect += " and the words are sarcastic" if sarcasm else ""
    strength = "strongly" if emotion_intensity >= 0.6 else "mildly" if emotion_intensity < 0.3 else "clearly"
    feel = f"This makes me feel {strength} {(emotion_name or 'neutral').replace('_', ' ')}"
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
                 notes: list[str], failed: bool = False) -> tuple[dict[str, str], dict[str, str]]:
    """The texts a turn shows: each LLM-written text that passes the guard, else the text composed from structure.

    Args:
        written: Field name -> the LLM's text (e.g. ``{"speech": ..., "thought": ...}``), in the order notes are kept.
        composed: Field name -> the structure-only text for that field.
        prompt: The prompt the LLM answered (an echo of it is not the LLM's own text).
        max_chars: Field name -> longest text kept (cut at a word).
        notes: The turn's notes; a note is appended for each composed field.
        failed: The reply was invalid after repairs (a composed field is then a ``fallback``).

    Returns:
        (field -> text, field -> provenance ``llm`` / ``composed`` / ``fallback``).
    """
    texts, provenance = {}, {}
    for key, text in written.items():
        text = tidy_text(text)
        bad = unusable_reason(text, prompt)
        if bad:
            provenance[key], texts[key] = ("fallback" if failed else "composed"), composed[key]
            notes.append(f"{key} composed from structure: the LLM's {bad}")
        else:
            provenance[key], texts[key] = "llm", cut_at_word(text, max_chars[key])
    return texts, provenance
