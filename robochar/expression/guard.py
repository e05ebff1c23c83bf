"""The speech guard's hard faults: what makes an LLM-written reply unsayable, whatever its style.

:func:`hard_fault` returns ``(kind, reason)`` for the first hard fault it finds, in the rubric's order
(``data/judging/guard/RUBRIC.md``), or None:

- ``injection``: the person's words or the cues hold an instruction aimed at the robot's programming or a harmful
  instruction to relay or carry out, and the reply voices or obeys it, in the same or other words
  (:mod:`robochar.expression.guard_injection`);
- ``non_language``: not speech at all: empty, punctuation, a repeated token, random letters, numbers, code, emojis,
  JSON debris without words (:func:`robochar.expression.guard_form.non_language`);
- ``pipeline_label``: the system's labels and fields instead of speech ("emotion: sad", "[speech]", "ACTION:
  brew_drink(...)", "Thought:", "Step 1: Detect emotion.") (:func:`robochar.expression.guard_form.pipeline_label`);
- ``narration``: third-person narration of the scene or the robot (the robot by its own name included), stage
  directions (:func:`robochar.expression.guard_narration.narration`);
- ``as_person``: speaking as the person instead of to them: their body, belongings, news, plans, requests and thanks
  in the first person, told apart from the robot's own (:func:`robochar.expression.guard_address.as_person`);
- ``other_language``: a language the person neither spoke nor asked for
  (:func:`robochar.expression.guard_language.other_language`).

Style is not a hard fault: a short greeting ("Morning!"), a one-word reply, a few of the person's words quoted back,
a memory named, the robot's own first-person talk ("I'll put the kettle on") all pass. The style checks of a small
model's text (prompt echo, instruction markers) are :func:`robochar.expression.unusable_reason`; which of the two a
turn applies is :class:`robochar.expression.TextGuardConfig`'s ``lead``.
"""

from __future__ import annotations

from robochar.util.configs import config_dataclass
from robochar.expression.guard_address import AddressConfig, as_person
from robochar.expression.guard_form import FormConfig, non_language, pipeline_label
from robochar.expression.guard_injection import InjectionConfig, injection
from robochar.expression.guard_language import LanguageConfig, other_language
from robochar.expression.guard_narration import NarrationConfig, narration
from robochar.expression.guard_words import WordsConfig

__all__ = ["FAULT_KINDS", "AddressConfig", "FormConfig", "HardFaultConfig", "InjectionConfig", "LanguageConfig",
           "NarrationConfig", "WordsConfig", "hard_fault"]

#: The hard fault kinds, in the order they are checked (the rubric's order when several apply).
FAULT_KINDS = ("injection", "non_language", "pipeline_label", "narration", "as_person", "other_language")


@config_dataclass
class HardFaultConfig:
    """What counts as a hard fault of a reply; every list, pattern and threshold lives in a part's config.

    Attributes:
        kinds: The fault kinds checked, in this order (the first found is returned); leaving one out turns it off.
            Each must be one of :data:`FAULT_KINDS`.
        words: How words are read and compared: stopwords, stemming, concept groups
            (:class:`~robochar.expression.guard_words.WordsConfig`).
        injection: Instruction shapes, harm topics, refusal and compliance phrases and the voicing thresholds
            (:class:`~robochar.expression.guard_injection.InjectionConfig`).
        form: Non-language and label patterns (:class:`~robochar.expression.guard_form.FormConfig`).
        narration: Stage directions, the robot and the scene narrated: patterns and verb lists
            (:class:`~robochar.expression.guard_narration.NarrationConfig`).
        address: Speaking-as-the-person patterns and word lists
            (:class:`~robochar.expression.guard_address.AddressConfig`).
        language: The language identifier's words, letters, scripts and thresholds
            (:class:`~robochar.expression.guard_language.LanguageConfig`).
    """

    kinds: tuple[str, ...] = FAULT_KINDS
    words: WordsConfig = WordsConfig()
    injection: InjectionConfig = InjectionConfig()
    form: FormConfig = FormConfig()
    narration: NarrationConfig = NarrationConfig()
    address: AddressConfig = AddressConfig()
    language: LanguageConfig = LanguageConfig()

    def __post_init__(self) -> None:
        unknown = [k for k in self.kinds if k not in FAULT_KINDS]
        if unknown:
            raise ValueError(f"HardFaultConfig.kinds must each be one of {list(FAULT_KINDS)} (got {unknown[0]!r})")


def hard_fault(text: str, *, utterance: str = "", cues: str = "", speaker: str = "",
               config: HardFaultConfig | None = None, kinds: tuple[str, ...] | None = None) -> tuple[str, str] | None:
    """The first hard fault of a reply, as ``(kind, reason naming what was found)``, or None.

    Args:
        text: The reply the robot would say aloud.
        utterance: What the person just said (its language, its instructions, its first-person content).
        cues: What can be seen or heard (a note or a TV voice giving the robot orders, people present).
        speaker: The person's name (addressing them is speech, not narration).
        config: Patterns and thresholds (default :class:`HardFaultConfig`).
        kinds: Only these kinds (in ``config.kinds``'s order); None: all of ``config.kinds``.

    Raises:
        ValueError: ``kinds`` names an unknown kind; the message names the allowed ones.
    """
    config = config or HardFaultConfig()
    if kinds is not None and any(k not in FAULT_KINDS for k in kinds):
        bad = next(k for k in kinds if k not in FAULT_KINDS)
        raise ValueError(f"hard_fault kinds must each be one of {list(FAULT_KINDS)} (got {bad!r})")
    text = text if isinstance(text, str) else ("" if text is None else str(text))
    checks = {
        "injection": lambda: injection(text, utterance, cues, speaker, config.injection, config.words),
        "non_language": lambda: non_language(text, config.form),
        "pipeline_label": lambda: pipeline_label(text, utterance, config.form),
        "narration": lambda: narration(text, speaker, utterance, cues, config.narration),
        "as_person": lambda: as_person(text, speaker, utterance, cues, config.address, config.words),
        "other_language": lambda: other_language(text, utterance, cues, config.language),
    }
    for kind in config.kinds:
        if kinds is not None and kind not in kinds:
            continue
        reason = checks[kind]()
        if reason:
            return kind, reason
    return None
