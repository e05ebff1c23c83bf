"""Big Five personality as typed data, the Table I characters, and LLM generation of character profiles.

The paper's ordinal scale has five levels, mapped exactly onto [0, 1]:
Low 0, Medium-low 0.25, Medium 0.5, Medium-high 0.75, High 1.

A profile is generated in the paper's three ways, always through :class:`robochar.llm.StructuredLLM` with tight
schemas (closed choices as enums, bounded text), so even the embedded 135M model returns valid profiles:
:func:`generate_profile_from_traits` (levels + optional extra words), :func:`generate_profile_from_description`
(the LLM infers the levels), :func:`generate_random_profile` (levels drawn from a seeded RNG, then described).

The modules: :mod:`~robochar.personality.profile` (the levels, the profile, the stored characters),
:mod:`~robochar.personality.lexicon` (the trait words of the prompts and the marker adjectives),
:mod:`~robochar.personality.generation` (the reply schemas and the three ways of generating).
"""

from robochar.personality.generation import (GenerationConfig, generate_profile_from_description,
                                             generate_profile_from_traits, generate_random_profile,
                                             inferred_traits_schema, profile_text_schema, random_traits)
from robochar.personality.lexicon import level_hints, lexicon_levels, marker_choices, trait_markers
from robochar.personality.profile import (PERSONALITY_DIR, TRAITS, BigFive, CharacterProfile, Level,
                                          available_personalities, load_personality, neutral_profile, save_profile)

__all__ = [
    "TRAITS", "Level", "BigFive", "CharacterProfile", "GenerationConfig", "PERSONALITY_DIR",
    "available_personalities", "load_personality", "save_profile", "neutral_profile",
    "generate_profile_from_traits", "generate_profile_from_description", "generate_random_profile",
    "random_traits", "level_hints", "lexicon_levels", "trait_markers", "marker_choices", "profile_text_schema", "inferred_traits_schema",
]
