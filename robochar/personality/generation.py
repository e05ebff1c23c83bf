"""LLM generation of character profiles in the paper's three ways: from trait levels, from a description, at random.

Every call goes through :class:`robochar.llm.StructuredLLM` with tight schemas (closed choices as enums, bounded
text), so even the embedded 135M model returns valid profiles. The prompts are ``prompts/personality_*.txt``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Annotated, Any, Literal

import numpy as np
from langchain_core.messages import HumanMessage, SystemMessage
from pydantic import BaseModel, Field, StringConstraints, create_model

from robochar.personality.lexicon import level_hints, lexicon_levels, marker_choices
from robochar.personality.profile import TRAITS, BigFive, CharacterProfile, Level
from robochar.prompts import render


@dataclass(frozen=True)
class GenerationConfig:
    """Length limits of generated text (they bound the reply, hence the time on the local model).

    Attributes:
        robot_role: Who the robot is, for the prompt.
        description_chars: Max characters of the description.
        style_chars: Max characters of the speaking style.
        behaviour_chars: Max characters of each trait behaviour.
        word_chars: Max characters of one extra-specification word.
        max_words: Max extra-specification words the LLM may choose.
        min_text_chars: Min characters of each generated text (no empty fields).
        use_lexicon: In description mode, let trait-marker adjectives in the text set the traits they mark (the
            small LLM misreads them); traits without markers keep the LLM's level.
    """

    robot_role: str = "a kitchen assistant robot arm that lives with its owner"
    description_chars: int = 240
    style_chars: int = 120
    behaviour_chars: int = 100
    word_chars: int = 20
    max_words: int = 3
    min_text_chars: int = 8
    use_lexicon: bool = True

    @classmethod
    def short(cls, **overrides: Any) -> GenerationConfig:
        """Short texts (CI, tests, quick notebook runs): about a third of the default decoding."""
        return cls(**({"description_chars": 100, "style_chars": 50, "behaviour_chars": 40} | overrides))


def _text(config: GenerationConfig, max_chars: int) -> Any:
    return (str, Field(min_length=config.min_text_chars, max_length=max_chars))


def _words(config: GenerationConfig, choices: list[str] | None = None) -> Any:
    """A list of 1..max_words words: a closed choice when ``choices`` is given, else short free strings."""
    if choices:
        word = Literal[tuple(choices)]
    else:
        word = Annotated[str, StringConstraints(min_length=2, max_length=config.word_chars)]
    return (list[word], Field(min_length=1, max_length=config.max_words))


def profile_text_schema(config: GenerationConfig, with_words: bool,
                        word_choices: list[str] | None = None) -> type[BaseModel]:
    """Pydantic model of the LLM's profile reply (extra words first when the LLM chooses them).

    Args:
        config: Length limits.
        with_words: The LLM also chooses the extra-specification words.
        word_choices: Closed list of words to choose from (else free short strings).
    """
    behaviours = create_model("TraitBehaviours", **{t: _text(config, config.behaviour_chars) for t in TRAITS})
    fields: dict[str, Any] = {"extra_specification": _words(config, word_choices)} if with_words else {}
    fields |= {"description": _text(config, config.description_chars),
               "speaking_style": _text(config, config.style_chars),
               "trait_behaviours": (behaviours, ...)}
    return create_model("CharacterTextWithWords" if with_words else "CharacterText", **fields)


def inferred_traits_schema(config: GenerationConfig, text: str = "") -> type[BaseModel]:
    """Pydantic model of the LLM's trait-inference reply: up to ``max_words`` words, then five closed levels.

    The words are a closed choice among the description's own words of four or more letters (when it has any).
    """
    choices = sorted({w.lower() for w in re.findall(r"[A-Za-z][a-z-]{3,}", text)} - set(TRAITS))
    return create_model("InferredTraits", extra_specification=_words(config, choices or None),
                        **{t: (Level, ...) for t in TRAITS})


def _level_line(trait: str, level: Level) -> str:
    hints = level_hints()[trait]
    hint = {Level.LOW: hints["low"], Level.MEDIUM_LOW: "somewhat " + hints["low"], Level.MEDIUM: hints["medium"],
            Level.MEDIUM_HIGH: "somewhat " + hints["high"], Level.HIGH: hints["high"]}[level]
    return f"- {trait.capitalize()}: {level.value} ({hint})"


def _trait_guide() -> str:
    return "\n".join(f"- {trait.capitalize()}: Low means {hints['low']}; High means {hints['high']}."
                     for trait, hints in ((t, level_hints()[t]) for t in TRAITS))


def _tidy(text: str) -> str:
    """Strip stray leading punctuation and, if the text was cut mid-sentence, drop the unfinished tail."""
    text = " ".join(text.split()).lstrip(".,;:-–(){}[]\" ").strip()
    if text and text[-1] not in ".!?\"')":
        end = max(text.rfind(". "), text.rfind("! "), text.rfind("? "))
        if end > 0:
            text = text[: end + 1]
    return text


def _as_traits(traits: BigFive | dict[str, Any]) -> BigFive:
    return traits if isinstance(traits, BigFive) else BigFive.model_validate(dict(traits))


def _describe(llm, name: str, traits: BigFive, extra: list[str] | None, config: GenerationConfig,
              stage: str, source: str) -> CharacterProfile:
    choose_words = extra is None
    schema = profile_text_schema(config, with_words=choose_words, word_choices=marker_choices(traits) or None)
    levels = "\n".join(_level_line(trait, getattr(traits, trait)) for trait in TRAITS)
    fields = render("personality_fields_profile", name=name)
    if choose_words:
        fields = render("personality_fields_words") + fields
    prompt = render("personality_from_traits", name=name, robot_role=config.robot_role, levels=levels,
                    extra="(choose them)" if choose_words else (", ".join(extra) or "none"),
                    fields=fields)
    reply = llm.call(stage, schema, [SystemMessage(render("personality_system")), HumanMessage(prompt)])
    words = list(reply.extra_specification) if choose_words else list(extra)
    return CharacterProfile(name=name, traits=traits, extra_specification=[w.strip() for w in words if w.strip()],
                            description=_tidy(reply.description), speaking_style=_tidy(reply.speaking_style),
                            trait_behaviours={t: _tidy(getattr(reply.trait_behaviours, t)) for t in TRAITS},
                            source=source)


def generate_profile_from_traits(llm, name: str, traits: BigFive | dict[str, Any], extra: list[str] | None = None,
                                 config: GenerationConfig = GenerationConfig()) -> CharacterProfile:
    """Describe a character from given trait levels and optional extra-specification words.

    Args:
        llm: A :class:`robochar.llm.StructuredLLM`.
        name: The character's name.
        traits: A :class:`BigFive` or a dict trait -> level (names parsed as in :meth:`Level.parse`).
        extra: Extra-specification words (e.g. ``["Calm", "Structured", "Efficient"]``); ``None`` or ``[]``: none.
        config: Text length limits and the robot's role.

    Returns:
        The validated profile (traits and words exactly as given; texts written by the LLM).
    """
    return _describe(llm, name, _as_traits(traits), list(extra or []), config, "personality_from_traits",
                     "generated from trait levels")


def generate_profile_from_description(llm, name: str, text: str,
                                      config: GenerationConfig = GenerationConfig()) -> CharacterProfile:
    """Infer trait levels and extra words from a free-text description, then describe the character.

    Two LLM calls: the inference (five closed-choice levels, at most ``config.max_words`` words), then the profile.
    With ``config.use_lexicon`` trait-marker adjectives in the text override the LLM's level of the traits they
    mark (:func:`lexicon_levels`), and the marker words found become the extra specification.

    Args:
        llm: A :class:`robochar.llm.StructuredLLM`.
        name: The character's name.
        text: Free-text description, e.g. "A curious and outgoing companion willing to explore and engage".
        config: Text length limits, robot role, lexicon switch.

    Raises:
        ValueError: Empty description.
    """
    if not text.strip():
        raise ValueError("text: the description is empty")
    prompt = render("personality_infer_traits", description=text.strip(), trait_guide=_trait_guide())
    reply = llm.call("personality_infer_traits", inferred_traits_schema(config, text),
                     [SystemMessage(render("personality_system")), HumanMessage(prompt)])
    levels = {trait: getattr(reply, trait) for trait in TRAITS}
    words = [word.strip().capitalize() for word in reply.extra_specification if word.strip().lower() not in TRAITS]
    source = f"generated from description: {text.strip()[:300]}"
    if config.use_lexicon:
        marked, markers = lexicon_levels(text)
        levels |= marked
        words = list(dict.fromkeys([m.capitalize() for m in markers] + words))
        source += f" (levels from markers: {', '.join(marked) or 'none'}; others from the LLM)"
    return _describe(llm, name, BigFive(**levels), words[: config.max_words], config, "personality_from_traits",
                     source)


def random_traits(seed: int | np.random.Generator) -> BigFive:
    """Trait levels drawn uniformly from the five levels with ``numpy.random.default_rng(seed)``."""
    rng = seed if isinstance(seed, np.random.Generator) else np.random.default_rng(seed)
    levels = list(Level)
    draws = rng.integers(0, len(levels), size=len(TRAITS))
    return BigFive(**{trait: levels[int(i)] for trait, i in zip(TRAITS, draws)})


def generate_random_profile(llm, name: str, seed: int | np.random.Generator,
                            config: GenerationConfig = GenerationConfig()) -> CharacterProfile:
    """Draw trait levels from a seeded RNG, then let the LLM choose extra words and describe the character."""
    traits = random_traits(seed)
    source = f"random (seed {seed})" if not isinstance(seed, np.random.Generator) else "random (generator)"
    return _describe(llm, name, traits, None, config, "personality_random", source)
