"""The profile grid of the fidelity measurements: the three Table I robots plus seeded, balanced random profiles.

Random profiles are built structurally from their trait levels (no LLM call): the description lists each trait's
level with the level hint of ``robochar/prompts/personality_level_hints.txt`` ("somewhat ..." for Medium-low and
Medium-high), so what the character is told about itself is exactly its levels.
"""

from __future__ import annotations

import numpy as np

from robochar.personality import TRAITS, BigFive, CharacterProfile, Level, level_hints, load_personality

#: The Table I robots, always first in the grid.
TABLE_I = ("Adam", "Bella", "Caleb")


def level_sentence(trait: str, level: Level) -> str:
    """"Openness Medium-high: somewhat curious, suggests new activities and ideas."""
    hints = level_hints()[trait]
    hint = {Level.LOW: hints["low"], Level.MEDIUM_LOW: "somewhat " + hints["low"], Level.MEDIUM: hints["medium"],
            Level.MEDIUM_HIGH: "somewhat " + hints["high"], Level.HIGH: hints["high"]}[level]
    return f"{trait.capitalize()} {level.value}: {hint}."


def structural_profile(name: str, traits: BigFive, source: str) -> CharacterProfile:
    """A profile whose texts are composed from the trait levels alone (no LLM)."""
    behaviours = {t: level_sentence(t, getattr(traits, t)).split(": ", 1)[1] for t in TRAITS}
    description = " ".join(level_sentence(t, getattr(traits, t)) for t in TRAITS)
    return CharacterProfile(name=name, traits=traits, description=description[:800], trait_behaviours=behaviours,
                            source=source)


def balanced_levels(n: int, seed: int) -> list[BigFive]:
    """``n`` trait combinations in which every trait takes every level ``n // 5`` or ``n // 5 + 1`` times.

    Each trait's column is the five levels repeated and shuffled independently with ``default_rng(seed)``, so the
    traits are uncorrelated in expectation and every level of every trait occurs once ``n >= 5``.
    """
    rng = np.random.default_rng(seed)
    levels = list(Level)
    columns = {}
    for trait in TRAITS:
        col = [levels[i % 5] for i in range(n)]
        rng.shuffle(col)
        columns[trait] = col
    return [BigFive(**{t: columns[t][i] for t in TRAITS}) for i in range(n)]


def profile_grid(n_profiles: int = 30, seed: int = 0, include_table_i: bool = True) -> list[CharacterProfile]:
    """The grid: Adam, Bella, Caleb (their stored profiles), then ``n_profiles - 3`` balanced random profiles.

    Args:
        n_profiles: Total number of profiles (>= 5 so that every level can occur).
        seed: Seed of the random levels.
        include_table_i: Start with the three Table I robots.

    Raises:
        ValueError: ``n_profiles`` too small.
    """
    fixed = [load_personality(name) for name in TABLE_I] if include_table_i else []
    n_random = n_profiles - len(fixed)
    if n_random < 5:
        raise ValueError(f"n_profiles must be >= {len(fixed) + 5} (every level of every trait), got {n_profiles}")
    random = [structural_profile(f"R{i:02d}", traits, f"fidelity grid (seed {seed}, structural from levels)")
              for i, traits in enumerate(balanced_levels(n_random, seed))]
    return fixed + random


def targets(profiles: list[CharacterProfile]) -> dict[str, np.ndarray]:
    """Trait -> (n_profiles,) target levels on [0, 1]."""
    return {t: np.array([p.traits.as_unit()[t] for p in profiles]) for t in TRAITS}
