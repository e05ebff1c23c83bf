"""Behavioural fidelity with the structure-only LLM (first valid value of each schema): real Character turns on a
small grid, observables a person can see, and recovery of extraversion from motion."""

import json

import numpy as np
import pytest

from robochar.fidelity.behaviour import (OBSERVABLES, FirstOptionChatModel, _first_value, load_situations,
                                         profile_features, recovery, run_behaviour)
from robochar.fidelity.profiles import profile_grid, targets
from robochar.fidelity.stats import spearman
from robochar.llm import StructuredLLM


def test_first_value_of_a_schema():
    schema = {"type": "object", "required": ["a", "b", "c", "d"], "$defs": {"X": {"enum": ["x1", "x2"]}},
              "properties": {"a": {"$ref": "#/$defs/X"}, "b": {"type": "string", "minLength": 60, "maxLength": 70},
                             "c": {"anyOf": [{"type": "null"}, {"type": "integer", "minimum": 2, "maximum": 4}]},
                             "d": {"type": "array", "minItems": 2, "items": {"const": "k"}}}}
    value = _first_value(schema, schema["$defs"])
    assert value["a"] == "x1" and 60 <= len(value["b"]) <= 70 and value["c"] == 3 and value["d"] == ["k", "k"]


def test_situations_are_everyday_and_valid():
    from robochar.actions import load_action_space

    situations = load_situations()
    assert len(situations) >= 20
    known = set(load_action_space().objects)
    for s in situations:
        assert set(s.scene_objects) <= known and s.speaker == "Sam"
    exam = open("data/scenarios/exam_week.yaml", encoding="utf-8").read()
    assert not any(s.utterance in exam for s in situations)


@pytest.fixture(scope="module")
def small_run(tmp_path_factory):
    from robochar.perception import get_perception

    profiles = profile_grid(10, seed=0)
    situations = load_situations()[:4]
    path = tmp_path_factory.mktemp("beh") / "trace.jsonl"
    rows = run_behaviour(profiles, situations, lambda: StructuredLLM(FirstOptionChatModel()), seed=0,
                         perception=get_perception(), trace_path=path)
    return profiles, situations, rows, path


def test_structure_only_run_records_observables(small_run):
    profiles, situations, rows, path = small_run
    assert len(rows) == len(profiles) * len(situations)
    assert all(set(OBSERVABLES) <= set(r) for r in rows)
    lines = path.read_text().splitlines()
    assert len(lines) == len(rows) and "trace" in json.loads(lines[0])
    assert profile_features(profiles, rows).shape == (len(profiles), len(OBSERVABLES))


def test_extraversion_shows_in_motion_amplitude(small_run):
    profiles, _, rows, _ = small_run
    x = profile_features(profiles, rows)
    amp = x[:, OBSERVABLES.index("amplitude")]
    assert spearman(targets(profiles)["extraversion"], amp) > 0.6
    summary = recovery(profiles, rows, n_boot=100)
    assert set(summary["traits"]) == {"openness", "conscientiousness", "extraversion", "agreeableness",
                                      "neuroticism"}
    assert not np.isnan(summary["traits"]["extraversion"]["rho"])
