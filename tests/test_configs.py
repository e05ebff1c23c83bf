"""Config dataclasses checked by pydantic (robochar.util.configs): a bad value names the class, the field and what
is allowed; a good config is an ordinary frozen dataclass (asdict, equality, hashing unchanged)."""

import dataclasses

import numpy as np
import pytest

from robochar.actions.grounding import GroundingConfig
from robochar.actions.motion import MotionParams
from robochar.embeddings import EmbedderConfig
from robochar.experiments.judging.llm_judge import LLMJudgeConfig
from robochar.memory.config import MemoryConfig, RetrievalWeights
from robochar.perception.situation import SituationConfig


@pytest.mark.parametrize("make, message", [
    (lambda: MotionParams(speed=3.0), r"MotionParams\.speed must be <= 2 \(got 3\.0\)"),
    (lambda: MotionParams(hesitation=-1), r"MotionParams\.hesitation must be >= 0"),
    (lambda: EmbedderConfig(max_length=1000), r"EmbedderConfig\.max_length must be <= 512"),
    (lambda: EmbedderConfig(batch_size=1.5), r"EmbedderConfig\.batch_size must be a valid integer"),
    (lambda: LLMJudgeConfig(reason_chars=5), r"LLMJudgeConfig\.reason_chars must be >= 20"),
    (lambda: SituationConfig(prototype_min=0.0), r"SituationConfig\.prototype_min must be > 0"),
    (lambda: RetrievalWeights(relevance=150), r"RetrievalWeights\.relevance must be <= 100"),
    (lambda: GroundingConfig(request_offer="always"), r"GroundingConfig\.request_offer must be one of \['only'"),
    (lambda: RetrievalWeights(recency=0, importance=0, relevance=0), r"^RetrievalWeights: at least one of"),
    (lambda: MemoryConfig(candidates_per_kind=0), r"MemoryConfig\.candidates_per_kind must be >= 1"),
    (lambda: MemoryConfig(fusion="best"), r"MemoryConfig\.fusion must be one of \[.rrf."),
    (lambda: MemoryConfig(contradiction_cosine=0.99), r"^MemoryConfig.contradiction_cosine must be <= merge_cosine"),
])
def test_a_bad_value_names_the_class_the_field_and_what_is_allowed(make, message):
    with pytest.raises(ValueError, match=message):
        make()


def test_a_checked_config_is_an_ordinary_frozen_dataclass():
    m = MotionParams(speed=np.float64(1.3))
    assert dataclasses.asdict(m) == {"speed": 1.3, "amplitude": 1.0, "hesitation": 0.0}
    assert m == MotionParams(speed=1.3) and hash(m) == hash(MotionParams(speed=1.3))
    with pytest.raises(dataclasses.FrozenInstanceError):
        m.speed = 2.0
    assert dataclasses.replace(GroundingConfig(), agreed_offer="first").agreed_offer == "first"
    assert MemoryConfig.from_dict(MemoryConfig().to_dict()) == MemoryConfig()


def test_declared_choices_are_the_registries():
    import typing

    from robochar.llm.factory import BACKENDS, LLMSettings
    from robochar.llm.structured_methods import STRUCTURED_METHODS
    from robochar.actions.grounding import AGREED_OFFERS, REQUEST_OFFERS
    from robochar.memory.config import FORGETTING, FUSIONS

    def choices(cls, name):
        hints = typing.get_type_hints(cls, include_extras=True)
        return typing.get_args(hints[name])

    assert choices(LLMSettings, "backend") == BACKENDS
    assert choices(LLMSettings, "structured_output") == STRUCTURED_METHODS
    assert choices(GroundingConfig, "request_offer") == REQUEST_OFFERS
    assert choices(GroundingConfig, "agreed_offer") == AGREED_OFFERS
    assert choices(MemoryConfig, "forgetting") == FORGETTING and choices(MemoryConfig, "fusion") == FUSIONS
    with pytest.raises(ValueError, match=r"LLMSettings\.n_threads must be >= 1"):
        LLMSettings(n_threads=0)
