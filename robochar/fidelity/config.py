"""The settings of a fidelity run (:class:`FidelityConfig`) and the LLM its backend names (:func:`make_llm`).

Below both :mod:`robochar.fidelity.run` (the whole run) and :mod:`robochar.fidelity.run_behaviour` (one profile
per process), which both need them.
"""

from __future__ import annotations

from typing import Annotated

from pydantic import Field
from pydantic.dataclasses import dataclass


#: Backends: "local" (embedded model; the inventory reads next-token probabilities), "first-option" (the pipeline's
#: structure alone: every structured request gets its schema's first valid value), or any robochar LLM spec
#: ("openai:gpt-4o-mini", "ollama:llama3.1", ...) for the user's own model.
STRUCTURE_BACKEND = "first-option"


@dataclass(frozen=True)
class FidelityConfig:
    """Settings of a fidelity run (a pydantic dataclass: out-of-range values raise a ``ValueError`` naming the field
    and its bound).

    Attributes:
        backend: See :data:`STRUCTURE_BACKEND`; the inventory needs an LLM, so with "first-option" it is skipped.
        n_profiles: Profiles in the grid (Table I three + balanced random ones).
        seed: Seed of the random profiles, the character RNG and the bootstraps.
        items_per_trait: Inventory items per trait (24 = all 120; fewer = the balanced quick subset).
        inventory: Run the inventory.
        behaviour: Run the behaviour measurement.
        n_situations: How many of the everyday situations (0 = all).
        n_boot: Bootstrap resamples for the intervals.
    """

    backend: str = "local"
    n_profiles: Annotated[int, Field(ge=8, description="Table I + every level")] = 30
    seed: int = 0
    items_per_trait: Annotated[int, Field(ge=1, le=24)] = 24
    inventory: bool = True
    behaviour: bool = True
    n_situations: int = 0
    n_boot: int = 2000


def make_llm(backend: str, call_log=None):
    """A :class:`robochar.llm.StructuredLLM` for ``backend``."""
    from robochar.fidelity.behaviour import FirstOptionChatModel
    from robochar.llm import StructuredLLM, make_chat_model

    chat = FirstOptionChatModel() if backend == STRUCTURE_BACKEND else make_chat_model(backend)
    return StructuredLLM(chat, call_log=call_log)
