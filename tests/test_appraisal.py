"""The appraisal schema (closed choices, bounded), blending with perception priors, and the fallback."""

import pytest
from pydantic import ValidationError

from robochar.appraisal import (
    AppraisalConfig,
    build_appraisal,
    fallback_appraisal,
    make_appraisal_schema,
    perception_priors,
)
from robochar.llm import schema_token_budget
from robochar.perception import PerceptionFeatures


def features(valence=-0.6, sarcasm=True, mismatch=0.5, arousal=0.4):
    return PerceptionFeatures(utterance="That went so well.", words_valence=0.41, cue_valence=-0.7, cue_arousal=arousal,
                              valence=valence, arousal=arousal, emotion="disappointed",
                              emotion_probs={"disappointed": 0.5, "stressed": 0.3, "frustrated": 0.2},
                              mismatch=mismatch, sarcasm_score=0.7 if sarcasm else 0.0, sarcasm=sarcasm)


REPLY = {"literal_meaning": "It went well.", "intended_meaning": "It went badly.", "human_emotion": "stressed",
         "relevance_to_goals": "low", "relevance_to_human": "high", "goal_congruence": "positive",
         "certainty": "high", "agency": "circumstance", "coping_potential": "medium", "controllability": "low",
         "urgency": "none", "norm_compatibility": "conforms"}


def test_schema_closes_emotions_and_memory_ids():
    schema = make_appraisal_schema(["disappointed", "stressed"], ["ep-1", "sem-2"])
    schema_token_budget(schema.model_json_schema())
    ok = schema.model_validate({**REPLY, "memory_ids_used": ["ep-1"]})
    assert ok.memory_ids_used == ["ep-1"]
    for bad in ({"human_emotion": "happy"}, {"memory_ids_used": ["ep-99"]}, {"certainty": 0.7},
                {"agency": "robot"}, {"intended_meaning": "x" * 500}, {"extra": 1}):
        with pytest.raises(ValidationError):
            schema.model_validate({**REPLY, **bad})
    no_memory = make_appraisal_schema(["stressed"], [])
    assert "memory_ids_used" not in no_memory.model_json_schema()["properties"]
    with pytest.raises(ValueError, match="emotion_candidates"):
        make_appraisal_schema([], [])


def test_emotionless_schema_has_no_emotion_but_the_same_meaning_fields():
    props = make_appraisal_schema(None, [], emotion=False).model_json_schema()["properties"]
    full = make_appraisal_schema(["stressed"], []).model_json_schema()["properties"]
    assert "human_emotion" not in props and "intended_meaning" in props and "literal_meaning" in props
    assert set(full) - set(props) == {"human_emotion"}


def test_blend_with_perception_priors():
    cfg = AppraisalConfig(prior_weight=0.6)
    f = features()
    schema = make_appraisal_schema(["disappointed", "stressed"], ["ep-1"])
    a = build_appraisal(schema.model_validate({**REPLY, "memory_ids_used": ["ep-1"]}), f, ["ep-1"], cfg)
    assert a.goal_congruence == pytest.approx(0.6 * -0.6 + 0.4 * 0.5)      # LLM said "positive"
    assert a.certainty == pytest.approx(0.6 * (1 - 0.5 * 0.5) + 0.4 * 1.0)
    assert a.human_valence == -0.6 and a.sarcasm and a.incongruity == pytest.approx(0.7)
    assert a.human_emotion == "stressed" and a.memory_ids == ["ep-1"]
    assert a.agency == "circumstance" and a.norm_compatibility == 1.0
    llm_only = build_appraisal(schema.model_validate(REPLY), f, [], AppraisalConfig(prior_weight=0.0))
    assert llm_only.goal_congruence == 0.5
    assert 1 <= a.importance() <= 10 and type(a).from_dict(a.to_dict()) == a


def test_importance_grows_with_relevance_and_valence():
    schema = make_appraisal_schema(["disappointed", "stressed"], [])
    strong = build_appraisal(schema.model_validate(REPLY), features(valence=-0.9, arousal=0.9), [])
    weak = build_appraisal(schema.model_validate({**REPLY, "relevance_to_human": "none", "relevance_to_goals": "none",
                                                  "goal_congruence": "neutral"}), features(valence=0.0, arousal=-0.5,
                                                                                           sarcasm=False, mismatch=0),
                           [], AppraisalConfig(prior_weight=0.0))
    assert strong.importance() > weak.importance()


def test_fallback_reads_sarcasm_from_perception():
    a = fallback_appraisal("That went so well.", features(), "bad json")
    assert a.source == "fallback" and a.sarcasm and a.goal_congruence < 0 and "opposite" in a.intended_meaning
    assert perception_priors(None) == {}
    lit = fallback_appraisal("", None, "bad")
    assert lit.human_emotion is None and lit.literal_meaning == "(nothing was said)"
