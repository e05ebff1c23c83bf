"""Guard and fallback for the character's free text: thought, speech and intended meaning.

A small model (the embedded SmolLM2-135M) often answers a text field with the prompt's own instructions ("What you
say to Ella, in your speaking style, ..."), with JSON debris, or with a fragment. Such text is not content: it is
rejected here, and the character composes the field from structure instead (the appraisal, the emotion and why,
the chosen action), with a note in the trace saying so. Phrases come from ``data/expression.yaml``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import yaml

from robochar import DATA_DIR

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
    """

    ngram: int = 4
    max_echo_fraction: float = 0.34
    min_words: int = 2
    min_prose_fraction: float = 0.6
    instruction_markers: tuple[str, ...] = ("reply with", "your thought process", "what you say to", "in your speaking style",
                                            "one to three short sentences", "two or three short sentences",
                                            "the schema", "json", "procedural log in", "really means, using")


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
    low = stripped.lower()
    marker = next((m for m in config.instruction_markers if m in low), None)
    if marker:
        return f"echoes an instruction ({marker!r})"
    frac = echo_fraction(stripped, prompt, config.ngram)
    if frac >= config.max_echo_fraction:
        return f"echoes the prompt ({frac:.0%} of its {config.ngram}-grams)"
    return None


@lru_cache(maxsize=4)
def load_phrases(path: Path = EXPRESSION_FILE) -> dict:
    """The phrase file, checked for its three top-level fields (openers, actions, literal).

    Raises:
        ValueError: a top-level field is missing; the message names it and the required fields.

    That every action of the action space and every emotion family has a line is asserted by
    ``tests/test_expression.py``; a missing one falls back to the ``speak_only`` / ``neutral`` line.
    """
    data = yaml.safe_load(Path(path).read_text())
    for key in ("openers", "actions", "literal"):
        if key not in data:
            raise ValueError(f"{path}: missing top-level field {key!r} (fields: openers, actions, literal)")
    return data


def _words_of(value) -> str:
    return str(value).replace("_", " ")


def _fill(template: str, speaker: str, args: dict) -> str:
    fields = {"speaker": speaker, "drink": "tea", "object": "snack", "style": "dance", "times": "twice"}
    fields.update({k: _words_of(v) for k, v in args.items()})
    return template.format(**fields)


def _pick(options: list[str], rng) -> str:
    return options[int(rng.integers(len(options)))] if len(options) > 1 else options[0]


def compose_speech(speaker: str, emotion_name: str | None, action: str, args: dict, rng, literal: bool = False,
                   phrases: dict | None = None) -> str:
    """Speech composed from the emotion family and the chosen action.

    Args:
        speaker: Who the robot talks to.
        emotion_name: The robot's emotion family (None in the emotionless ablation).
        action: The validated action name.
        args: Its validated arguments.
        rng: ``numpy.random.Generator`` (choice among equivalent phrasings).
        literal: The emotionless ablation's procedural style.
        phrases: The phrase file (default ``data/expression.yaml``).
    """
    p = phrases or load_phrases()
    if literal:
        lit = p["literal"]
        line = lit["actions"].get(action, lit["actions"]["default"])
        return f"{lit['opener']} " + line.format(action=_words_of(action))
    opener = _pick(p["openers"].get(emotion_name or "neutral", p["openers"]["neutral"]), rng)
    said = _pick(p["actions"].get(action, p["actions"]["speak_only"]), rng)
    return f"{_fill(opener, speaker, args)} {_fill(said, speaker, args)}"


def compose_thought(speaker: str, human_emotion: str | None, sarcasm: bool, intended_meaning: str,
                    emotion_name: str | None, emotion_intensity: float, action_description: str,
                    top_trait: tuple[str, str] | None, literal: bool = False, literal_meaning: str = "") -> str:
    """A first-person thought process in the paper's shape: what I detect, what I feel and why, what I will do.

    Args:
        speaker: The person.
        human_emotion: Their perceived emotion (None in the emotionless ablation).
        sarcasm: Perception flagged sarcasm.
        intended_meaning: The appraisal's (validated) intended meaning.
        emotion_name: The robot's emotion family; ``emotion_intensity`` its intensity in [0, 1].
        action_description: The chosen action's one-line description.
        top_trait: (trait, level) that most shapes the response, e.g. ("agreeableness", "High").
        literal: The emotionless ablation's procedural log.
        literal_meaning: What the words say (for the procedural log).
    """
    action_text = action_description.rstrip(".")
    action_text = action_text[:1].lower() + action_text[1:]
    if literal:
        return (f"Detected auditory input: {literal_meaning.rstrip('.')}. Evaluating relevance: no change to the "
                f"cooking task required. Evaluating response: {action_text}.")
    detect = f"I detect that {speaker} is {human_emotion or 'calm'}"
    detect += " and the words are sarcastic" if sarcasm else ""
    strength = "strongly" if emotion_intensity >= 0.6 else "mildly" if emotion_intensity < 0.3 else "clearly"
    feel = f"This makes me feel {strength} {(emotion_name or 'neutral').replace('_', ' ')}"
    if top_trait:
        feel += f", given my {top_trait[1].lower()} {top_trait[0]}"
    return f"{detect}: {intended_meaning.rstrip('.')}. {feel}. I will {action_text}."


def meaning_from_perception(speaker: str, utterance: str, human_emotion: str | None, sarcasm: bool) -> str:
    """The intended meaning read from perception alone (when the LLM's reading is unusable)."""
    said = (utterance or "nothing").strip().rstrip(".!?")
    if sarcasm:
        return f"sarcasm: '{said}' means the opposite; {speaker} is {human_emotion or 'upset'}"
    return f"{speaker} is {human_emotion or 'calm'} and means what they say: '{said}'"
