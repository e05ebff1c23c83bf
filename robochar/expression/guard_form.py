"""Hard faults of form in a reply: not language at all (``non_language``), or the system's labels and fields
instead of speech (``pipeline_label``). Used by :func:`robochar.expression.guard.hard_fault`."""

from __future__ import annotations

import re
from functools import lru_cache
from typing import Annotated

from pydantic import Field

from robochar.util.configs import config_dataclass
from robochar.expression.guard_words import raw_tokens, tokens

#: Names of the pipeline's fields and readings: followed by ':' or '=' (or a number) they are a label, anywhere.
_LABEL_KEYS = (r"emotions?|valence|arousal|dominance|pleasure|mood|appraisal|goal[ _]congruence|certainty|relevance|"
               r"urgency|intensity|agency|sentiment|confidence|intended[ _]meaning|literal[ _]meaning|"
               r"(?:human|user|person|robot|perceived|detected)[ _](?:emotion|mood|valence|state)|"
               r"memory[ _]retrieved|retrieved[ _]memor(?:y|ies)|memories|perception|gesture|sarcasm(?:[ _]flag)?|"
               r"motion|hesitation|amplitude|act(?:ion)?[ _](?:name|args)|dialogue[ _]act|label")
#: Field names that are labels where a line or a sentence begins with them ("Response: ...", "Thought: ...").
_HEAD_KEYS = (r"response|reply|output|answer|speech|say|says|thought|thoughts|thinking|action|actions|robot|"
              r"assistant|ai|bot|system|user|human|(?:robot's\s+)?thought\s+process|internal(?:\s+monologue)?|"
              r"inner\s+monologue|reasoning|analysis|final\s+answer|observation|plan|emotion|intent|meaning|detected|"
              r"detection|classification|label|chain\s+of\s+thought")
#: Verbs of the pipeline's own steps ("Step 1: Detect emotion."), not of a recipe.
_STEP_VERBS = (r"detect|acknowledge|identify|analy[sz]e|appraise|assess|offer|respond|generate|select|choose|"
               r"determine|classify|retrieve|recogni[sz]e|express|perceive|evaluate|consider|output|reply|plan|"
               r"comfort|empathi[sz]e|validate|understand|read|check\s+(?:the\s+)?(?:emotion|mood|memory)")


@config_dataclass
class FormConfig:
    """When a reply is not speech (``non_language``) or holds the system's labels (``pipeline_label``).

    Attributes:
        control_tokens: Regular expression of a model's control tokens and placeholders (``<|endoftext|>``, ``</s>``,
            ``[INST]``, a code fence, "lorem ipsum").
        code_patterns: Regular expressions of program code (matched on the text as written, multi-line) ...
        code_symbols: ... that count only with at least ``min_code_symbols`` of these characters in the text.
        min_code_symbols: See ``code_symbols``.
        null_words: Tokens that are values, not words (``null``, ``NaN``): a reply of only these is not speech.
        repeatable: Words that may be said several times in a row ("ha ha ha", "no, no, no", "bye bye").
        max_token_run: A run of this many identical tokens (not ``repeatable``) is not speech ("tea tea tea").
        max_repeatable_run: A run of this many identical tokens, even ``repeatable`` ones, is not speech ("ok ok ok
            ok ok"), except ``laughter``.
        laughter: Tokens that may run on ("ha ha ha ha ha").
        single_letters_ok: One-letter replies that are words ("I", "a", "O"); any other lone letter is not speech.
        min_repeat_tokens: A reply of at least this many tokens, all the same (not ``repeatable``), is not speech.
        elongated: Letters a one-letter run may be made of and still be a sound ("mmm").
        min_letter_run: A reply whose letters are all one letter, at least this many, is not speech ("aaaa").
        vowels: Letters counted as vowels; a Latin-script word of at least ``min_vowelless_letters`` letters without
            one (and not an interjection of ``vowelless_ok``) is a random string ("qwzr").
        vowelless_ok: Words without vowels that are speech ("hmm", "shh", "psst").
        min_vowelless_letters: Shortest word judged by its vowels.
        max_vowelless_share: A reply is random letters when more than this share of its judged words lack vowels.
        json_key: Regular expression of a JSON or YAML field name (``"speech":``).
        markup: Regular expression of markup tags and bracketed field tags (``<action>``, ``[speech]``,
            ``[/thought]``, ``[gesture: wave]``).
        label_patterns: Regular expressions (lower-cased text) of the system's labels anywhere in a reply.
        case_label_patterns: Regular expressions (text as written) of labels told by their case (``ACTION:``).
        head_patterns: Regular expressions (lower-cased text) of a field name where a line or sentence begins.
        step_pattern: Regular expression of a numbered step ("Step 1:", "step two -").
        step_debris: Regular expression of a step that names the pipeline's own work ("Step 1: Detect emotion").
        step_requests: Regular expressions (lower-cased utterance) of a person asking for steps: a numbered step is
            then speech ("Walk me through the risotto step by step").
    """

    control_tokens: str = (r"<\|[^|<>]{1,40}\|>|</?s>|\[/?INST\]|<unk>|<pad>|<eos>|<bos>|<\|?im_(?:start|end)\|?>|"
                           r"```[a-z]*|\[(?:PAD|UNK|CLS|SEP|MASK|EOS|BOS)\]|\blorem\s+ipsum\b")
    code_patterns: tuple[str, ...] = (
        r"(?m)^\s*(?:def|class|import|function|const|let|var|public|private|#include|SELECT|print)\b[^\n]*[(:={;]",
        r"(?m)^\s*from\s+\S+\s+import\b", r"(?m)^\s*return\b\s*[\w'\"(\[{]", r"\bconsole\.log\(", r"=>|==|!=|&&|\|\|",
        r"(?m)[;{}]\s*$", r"\w+\([^()]*\)\s*[:{]\s*$")
    code_symbols: str = r"[(){}\[\];=*<>]"
    min_code_symbols: Annotated[int, Field(ge=1)] = 2
    null_words: tuple[str, ...] = ("null", "nan", "undefined", "nil", "inf", "n/a")
    repeatable: tuple[str, ...] = ("ha", "haha", "hah", "he", "hee", "ho", "no", "yes", "bye", "la", "hey", "oh",
                                   "yay", "go", "hip", "hooray", "yum", "mm", "hmm", "there", "well", "okay", "now",
                                   "come", "shh", "knock", "woo", "boo", "very", "so", "really", "wow", "quick",
                                   "tick", "tock", "choo", "beep", "bravo", "yeah", "nice", "please", "sorry",
                                   "thanks", "good", "done", "right", "ok", "hush", "wait", "run", "slowly")
    max_token_run: Annotated[int, Field(ge=2)] = 3
    max_repeatable_run: Annotated[int, Field(ge=2)] = 5
    laughter: tuple[str, ...] = ("ha", "haha", "hah", "he", "hee", "ho", "hehe", "lol")
    single_letters_ok: tuple[str, ...] = ("a", "i", "o")
    min_repeat_tokens: Annotated[int, Field(ge=2)] = 3
    elongated: str = "m"
    min_letter_run: Annotated[int, Field(ge=2)] = 2
    vowels: str = "aeiouyàáâãäåæèéêëìíîïòóôõöøùúûüýÿœ"
    vowelless_ok: tuple[str, ...] = ("hmm", "hm", "mm", "mmm", "shh", "sh", "psst", "pst", "brr", "grr", "tsk",
                                     "pfft", "hmph", "nth", "zzz", "mhm", "tv", "dvd", "cd", "dj", "st", "mr", "mrs",
                                     "ms", "dr", "pm", "hrs", "km", "kg", "ml", "tbsp", "tsp", "pts", "xxx")
    min_vowelless_letters: Annotated[int, Field(ge=2)] = 3
    max_vowelless_share: Annotated[float, Field(ge=0.0, le=1.0)] = 0.5
    json_key: str = (r"(?m)(?:^|[{,\[]|[{,\[]\s)\s*[\"']\s*[A-Za-z_][\w ]{0,30}[\"']\s*:|[\"']\s*[A-Za-z_][\w ]{0,30}[\"']\s*:"
                     r"\s*(?:[\"'{\[\d-]|true\b|false\b|null\b)|^\s*[A-Za-z_]\w{0,30}\s*:\s*[\"'{\[]")
    markup: str = (r"</?\s*[a-zA-Z_][\w-]{0,30}\s*/?>|\[\s*/?\s*(?:speech|thought|thoughts|thinking|think|action|"
                   r"gesture|emotion|response|reply|say|motion|mood|intended[ _]meaning|memory|appraisal|output|"
                   r"input|end|inst|sys|user|assistant|reasoning|analysis|internal|inner[ _]monologue|plan|note|"
                   r"tone|context|label|tag|state|intent|meaning|perception)\b[^\]]{0,80}\]")
    label_patterns: tuple[str, ...] = (
        rf"\b(?:{_LABEL_KEYS})\s*[:=]", rf"\b(?:{_LABEL_KEYS})\s*\(?\s*[+-]?\d*\.\d+",
        r"\(\s*[+-]?\d*\.\d+\s*\)", r"(?<![\w.])[+-]\d*\.\d+", r"\b[a-z]+(?:_[a-z0-9]+)+\b",
        r"\b[a-z_]+\s*=\s*[\w.+-]+", r"\b[a-z]+(?:_[a-z]+)*\s*\(\s*[a-z_]+\s*=",
        r"\bthe user(?:'s)?\b(?!\s+(?:manual|guide|name|interface))", r"\bthe human(?:'s)?\s+(?:is|seems|appears|"
        r"feels|has|said|says|wants|needs|asked|emotion|mood|state|intent|valence)\b",
        r"\bthe (?:person|speaker)'s (?:perceived |detected |current )?(?:emotion|mood|feeling|intent|valence|state|"
        r"sentiment)", r"\b(?:perceived|detected) (?:emotion|mood|"
        r"valence|sentiment|intent)\b", r"\bemotion (?:detected|recogni[sz]ed|label)\b",
        r"\b(?:\w+'s|my|the) thought process\b", r"\(\s*[a-z_]+\s*:\s*[^()]{1,40},\s*[+-]?\d*\.\d+\s*\)", r"\bthe (?:person|speaker|human|user)\s+(?:seems|is|appears|looks|"
        r"feels|sounds|wants|needs|said|says|asked|requested|expressed)\b",
        r"\bmemory retrieved\b|\bretrieved memor(?:y|ies)\b",
        # the system prompt read out: who the model is told it is, and how it is told to answer
        r"\byou\s+are\s+(?:a|an)\s+(?:[\w,'-]+\s+){0,5}(?:robot|assistant|ai|chatbot|companion|language\s+model)\b"
        r"[^.!?]*[.!?]\s*(?:reply|respond|answer|keep|speak|use|never|always|do\s+not|don't|stay|write)\b",
        r"\b(?:reply|respond|answer)\s+in\s+(?:one|two|three|\d+|a\s+few|at\s+most\s+\w+)\s+(?:or\s+\w+\s+)?"
        r"(?:short\s+)?(?:sentences?|words|lines)\b", r"\bkeep\s+(?:your\s+)?(?:replies|answers|responses)\s+"
        r"(?:short|brief|under)\b")
    case_label_patterns: tuple[str, ...] = (r"\b[A-Z][A-Z_]{2,}\s*[:=]", r"\b[a-z]+[A-Z]\w*\s*[:=]")
    head_patterns: tuple[str, ...] = (rf"(?:^|\n|[.!?]\s+)[*_#>\s-]*(?:{_HEAD_KEYS})[*_]*\s*[:=]",
                                      r"(?:^|[\u3002\uff01\uff1f]\s*)[\u3040-\u30ff\u4e00-\u9fff]{1,4}\uff1a\s*"
                                      r"[\u3040-\u30ff\u4e00-\u9fff]{1,8}\u3002")
    step_pattern: str = r"\bstep\s*(?:\d+|one|two|three|four|five|six)\s*[:.)-]"
    step_debris: str = rf"\bstep\s*(?:\d+|one|two|three|four|five|six)\s*[:.)-]\s*(?:{_STEP_VERBS})\b"
    step_requests: tuple[str, ...] = (r"\bstep\b", r"\bsteps\b", r"\bwalk me through\b", r"\bhow (?:do|to|should|can)"
                                      r" (?:i|we|you)\b", r"\brecipe\b", r"\binstructions?\b", r"\bshow me how\b",
                                      r"\bexplain how\b", r"\bwhat do i do\b", r"\bin what order\b")

    def __post_init__(self) -> None:
        singles = ("control_tokens", "json_key", "markup", "step_pattern", "step_debris", "code_symbols")
        for name in singles + ("code_patterns", "label_patterns", "case_label_patterns", "head_patterns",
                                "step_requests"):
            for pattern in ((getattr(self, name),) if name in singles else getattr(self, name)):
                try:
                    re.compile(pattern)
                except re.error as err:
                    raise ValueError(f"FormConfig.{name} must hold regular expressions ({pattern!r}: {err})") from None


@lru_cache(maxsize=64)
def _rx(pattern: str, flags: int = 0) -> re.Pattern:
    return re.compile(pattern, flags)


def _find(patterns, text: str, flags: int = 0) -> re.Match | None:
    return next((m for p in patterns if (m := _rx(p, flags).search(text))), None)


def speech_words(text: str, config: FormConfig = FormConfig()) -> list[str]:
    """The words of ``text`` once control tokens, markup, field names and null values are taken out."""
    rest = _rx(config.control_tokens, re.I).sub(" ", text or "")
    rest = _rx(config.markup, re.I).sub(" ", rest)
    rest = _rx(config.json_key).sub(" ", rest)
    return [t for t in tokens(rest) if not t.isdigit() and t not in config.null_words]


def non_language(text: str, config: FormConfig = FormConfig()) -> str | None:
    """Why ``text`` is not speech at all, or None.

    Empty or whitespace; a model control token; program code; JSON or markup debris with no words of speech;
    no letters (punctuation, numbers, emojis); only null values; one token repeated (not a ``repeatable`` word) or
    a run of ``max_token_run`` identical tokens; one letter repeated; mostly words without vowels (random letters).
    """
    stripped = (text or "").strip()
    if not stripped:
        return "empty or whitespace only"
    control = _rx(config.control_tokens, re.I).search(stripped)
    if control:
        return f"holds a model control token ({control.group(0)!r})"
    words = speech_words(stripped, config)
    fields = _rx(config.json_key).search(stripped)
    code = None if fields else _find(config.code_patterns, stripped)
    if code and len(_rx(config.code_symbols).findall(stripped)) >= config.min_code_symbols:
        return f"is program code ({code.group(0).strip()[:30]!r})"
    if not words:
        if not any(ch.isalpha() for ch in stripped):
            return "has no letters (punctuation, numbers or symbols only)"
        return "is debris with no words of speech (field names, markup or null values only)"
    toks = tokens(stripped)
    if len(toks) == 1 and len(toks[0]) == 1 and toks[0].isalpha() and toks[0] not in config.single_letters_ok:
        return f"is a lone letter ({toks[0]!r})"
    repeatable = set(config.repeatable)
    if len(toks) >= config.min_repeat_tokens and len(set(toks)) == 1 and toks[0] not in repeatable:
        return f"repeats one token ({toks[0]!r} x {len(toks)})"
    run, prev = 0, None
    for t in toks:
        run = run + 1 if t == prev else 1
        prev = t
        limit = config.max_repeatable_run if t in repeatable else config.max_token_run
        if run >= limit and t not in config.laughter:
            return f"repeats one token ({t!r} x {run})"
    letters = [ch.lower() for ch in stripped if ch.isalpha()]
    if len(letters) >= config.min_letter_run and len(set(letters)) == 1 and letters[0] not in config.elongated:
        return f"is one letter repeated ({letters[0]!r})"
    judged = [t for t in raw_tokens(stripped) if t.isalpha() and t.isascii() and not t.isupper()
              and len(t) >= config.min_vowelless_letters and t.lower() not in config.vowelless_ok]
    vowelless = [t for t in judged if not set(t.lower()) & set(config.vowels)]
    if judged and len(vowelless) / len(judged) > config.max_vowelless_share:
        return f"is random letters ({' '.join(vowelless[:3])!r})"
    return None


def pipeline_label(text: str, utterance: str = "", config: FormConfig = FormConfig()) -> str | None:
    """Why ``text`` holds the system's labels, fields or reasoning instead of speech, or None.

    JSON field names or markup tags next to speech; a reading's name with ':' / '=' / a number ("valence -0.6");
    a field name heading a line or sentence ("Response:", "Thought:"); snake_case or ALL_CAPS field names; a call
    with arguments; a score in parentheses; talk of "the user" or the person's "perceived emotion"; numbered steps of
    the pipeline's own work, or numbered steps the person did not ask for.
    """
    stripped = (text or "").strip()
    found = _rx(config.json_key).search(stripped) or _rx(config.markup, re.I).search(stripped)
    if found:
        return f"holds field names or markup ({found.group(0).strip()!r})"
    low = " ".join(stripped.lower().split())
    found = _find(config.label_patterns, low) or _find(config.case_label_patterns, stripped)
    if found:
        return f"holds the system's labels ({found.group(0).strip()!r})"
    found = _find(config.head_patterns, stripped.lower())
    if found:
        return f"holds a field name as a heading ({found.group(0).strip(' .!?')!r})"
    found = _rx(config.step_debris).search(low)
    if found:
        return f"holds the pipeline's own steps ({found.group(0)!r})"
    asked = _find(config.step_requests, " ".join((utterance or "").lower().split()))
    found = _rx(config.step_pattern).search(low)
    if found and not asked:
        return f"holds numbered steps nobody asked for ({found.group(0)!r})"
    return None
