"""Personality: the ordinal scale, profile validation, Table I characters, and generation with a scripted LLM."""

from __future__ import annotations

import json

import numpy as np
import pytest

from robochar.llm import StructuredLLM, make_chat_model, schema_token_budget
from robochar.personality import (
    TRAITS,
    BigFive,
    CharacterProfile,
    GenerationConfig,
    Level,
    available_personalities,
    generate_profile_from_description,
    generate_profile_from_traits,
    generate_random_profile,
    inferred_traits_schema,
    lexicon_levels,
    marker_choices,
    trait_markers,
    load_personality,
    neutral_profile,
    profile_text_schema,
    random_traits,
    save_profile,
)

# Table I of the paper, transcribed: robot -> (extra specification, O, C ("Consciousness"), E, A, N)
TABLE_I = {
    "Adam": ("Calm, Structured, Efficient", "Low", "High", "Medium-low", "Medium-high", "Medium-low"),
    "Bella": ("Empathetic, Thoughtful, Warm", "Medium", "Medium-high", "Medium", "High", "Medium-high"),
    "Caleb": ("Mean, Humorous, Caring", "High", "Medium-low", "High", "Medium-low", "Medium-low"),
}


# ---------------------------------------------------------------- scale


def test_scale_maps_exactly_and_in_order():
    assert [level.value for level in Level] == ["Low", "Medium-low", "Medium", "Medium-high", "High"]
    assert [level.unit for level in Level] == [0.0, 0.25, 0.5, 0.75, 1.0]
    for level in Level:
        assert Level.from_unit(level.unit) is level


@pytest.mark.parametrize("text, expected", [
    ("low", Level.LOW), ("MEDIUM", Level.MEDIUM), ("medium-high", Level.MEDIUM_HIGH),
    ("Medium high", Level.MEDIUM_HIGH), ("medium_low", Level.MEDIUM_LOW), (" High ", Level.HIGH),
    ("low-medium", Level.MEDIUM_LOW), (0.75, Level.MEDIUM_HIGH), (Level.LOW, Level.LOW),
])
def test_level_parse_accepts_documented_spellings(text, expected):
    assert Level.parse(text) is expected


@pytest.mark.parametrize("bad", ["very high", "mid", "", 0.6, True, None])
def test_bad_level_names_trait_and_allowed_levels(bad):
    traits = dict(zip(TRAITS, ["Low"] * 5)) | {"neuroticism": bad}
    with pytest.raises(ValueError) as err:
        BigFive(**traits)
    message = str(err.value)
    assert "neuroticism" in message and "Low, Medium-low, Medium, Medium-high, High" in message


def test_bigfive_as_unit_and_labels():
    traits = BigFive(openness="High", conscientiousness="medium-low", extraversion="Medium",
                     agreeableness="low", neuroticism="Medium high")
    assert traits.as_unit() == {"openness": 1.0, "conscientiousness": 0.25, "extraversion": 0.5,
                                "agreeableness": 0.0, "neuroticism": 0.75}
    assert traits.as_labels()["neuroticism"] == "Medium-high"
    with pytest.raises(ValueError, match="openness"):
        BigFive(conscientiousness="Low", extraversion="Low", agreeableness="Low", neuroticism="Low")


# ---------------------------------------------------------------- stored characters


@pytest.mark.parametrize("name", sorted(TABLE_I))
def test_table_i_characters_load_exactly(name):
    words, *levels = TABLE_I[name]
    for spelling in (name, name.lower(), name.upper()):
        profile = load_personality(spelling)
        assert profile.name == name
        assert profile.traits.as_labels() == dict(zip(TRAITS, levels))
        assert ", ".join(profile.extra_specification) == words
        assert profile.description and profile.speaking_style and set(profile.trait_behaviours) == set(TRAITS)


def test_unknown_personality_lists_the_names():
    assert available_personalities() == ["Adam", "Bella", "Caleb"]
    with pytest.raises(ValueError) as err:
        load_personality("Dave")
    assert "Dave" in str(err.value) and "Adam, Bella, Caleb" in str(err.value)


def test_profile_validation_names_the_field(tmp_path):
    good = load_personality("bella").model_dump(mode="json")
    with pytest.raises(ValueError, match="unknown trait.*humour"):
        CharacterProfile.model_validate(good | {"trait_behaviours": good["trait_behaviours"] | {"humour": "x"}})
    partial = {k: v for k, v in good["trait_behaviours"].items() if k != "neuroticism"}
    with pytest.raises(ValueError, match="missing trait.*neuroticism"):
        CharacterProfile.model_validate(good | {"trait_behaviours": partial})
    with pytest.raises(ValueError, match="colour"):
        CharacterProfile.model_validate(good | {"colour": "red"})
    with pytest.raises(ValueError, match="description"):
        CharacterProfile.model_validate(good | {"description": "x" * 801})
    bad_file = tmp_path / "odd.yaml"
    bad_file.write_text("name: Odd\ntraits: {openness: sky-high, conscientiousness: Low, extraversion: Low,"
                        " agreeableness: Low, neuroticism: Low}\n")
    with pytest.raises(ValueError, match="openness.*sky-high"):
        load_personality(str(bad_file))


def test_save_and_load_round_trip(tmp_path):
    caleb = load_personality("caleb")
    path = save_profile(caleb, tmp_path / "out" / "caleb_copy.yaml")
    assert load_personality(str(path)) == caleb


def test_neutral_profile_is_all_medium_without_words():
    neutral = neutral_profile()
    assert set(neutral.traits.as_unit().values()) == {0.5}
    assert neutral.extra_specification == [] and neutral.trait_behaviours == {} and neutral.description == ""


# ---------------------------------------------------------------- generation (scripted LLM)


def _profile_reply(words=None, text="Adam helps with calm, practical steps. He keeps the kitchen in order."):
    reply = {"description": text, "speaking_style": "Short, plain sentences.",
             "trait_behaviours": {t: f". Shows {t} in small acts. It is cut mid-sen" for t in TRAITS}}
    if words is not None:
        reply = {"extra_specification": words} | reply
    return json.dumps(reply)


def test_generation_schemas_are_bounded_and_closed():
    config = GenerationConfig()
    for schema in (profile_text_schema(config, True), profile_text_schema(config, False),
                   inferred_traits_schema(config)):
        assert 0 < schema_token_budget(schema.model_json_schema()) < 2000
    levels = inferred_traits_schema(config).model_json_schema()["$defs"]["Level"]["enum"]
    assert levels == [level.value for level in Level]
    small = GenerationConfig(description_chars=60, style_chars=40, behaviour_chars=30)
    assert (schema_token_budget(profile_text_schema(small, False).model_json_schema())
            < schema_token_budget(profile_text_schema(config, False).model_json_schema()))


def test_generate_from_traits_keeps_given_levels_and_words():
    llm = StructuredLLM(make_chat_model("scripted", replies=[_profile_reply()]))
    words, *levels = TABLE_I["Adam"]
    traits = dict(zip(TRAITS, levels))
    profile = generate_profile_from_traits(llm, "Adam", traits, extra=words.split(", "))
    assert profile.traits.as_labels() == traits and profile.extra_specification == ["Calm", "Structured", "Efficient"]
    # tidied: no leading punctuation, unfinished tail dropped
    assert profile.trait_behaviours["openness"] == "Shows openness in small acts."
    prompt = llm.calls[0].messages[1][1]
    assert "Openness: Low (prefers familiar routines" in prompt
    assert "Agreeableness: Medium-high (somewhat warm" in prompt and "Calm, Structured, Efficient" in prompt
    assert llm.calls[0].stage == "personality_from_traits" and llm.calls[0].schema_name == "CharacterText"


def test_random_profile_levels_come_from_the_seed():
    assert random_traits(3) == random_traits(3)
    draws = [random_traits(seed) for seed in range(40)]
    assert len({d.as_labels()["openness"] for d in draws}) == 5  # every level is reachable
    assert len({tuple(d.as_labels().values()) for d in draws}) > 30
    assert random_traits(np.random.default_rng(5)) == random_traits(5)
    # the LLM picks the words from markers that fit the drawn levels; other words are rejected and repaired
    choices = marker_choices(random_traits(3))
    assert choices and set(choices) <= {w.capitalize() for t in trait_markers().values() for p in t.values() for w in p}
    replies = [_profile_reply(words=["Witty"]), _profile_reply(words=choices[:2])]
    llm = StructuredLLM(make_chat_model("scripted", replies=replies))
    profile = generate_random_profile(llm, "Rex", seed=3)
    assert profile.traits == random_traits(3) and profile.extra_specification == choices[:2]
    assert [c.ok for c in llm.calls] == [False, True] and "extra_specification" in llm.calls[0].error
    assert llm.calls[0].schema_name == "CharacterTextWithWords" and "seed 3" in profile.source


def test_generate_from_description_combines_llm_and_markers():
    text = "A curious and outgoing companion willing to explore and engage in interactions."
    inferred = json.dumps({"extra_specification": ["companion"], "openness": "Low",
                           "conscientiousness": "High", "extraversion": "Low", "agreeableness": "Medium-high",
                           "neuroticism": "Medium"})
    llm = StructuredLLM(make_chat_model("scripted", replies=[inferred, _profile_reply()]))
    profile = generate_profile_from_description(llm, "Dora", text)
    labels = profile.traits.as_labels()
    assert labels["openness"] == "High" and labels["extraversion"] == "Medium-high"  # from the markers
    assert labels["conscientiousness"] == "High" and labels["agreeableness"] == "Medium-high"  # from the LLM
    assert profile.extra_specification == ["Curious", "Outgoing", "Explore"]  # markers first, max_words=3
    assert [c.stage for c in llm.calls] == ["personality_infer_traits", "personality_from_traits"]
    # without the lexicon the LLM's levels and words stand
    llm = StructuredLLM(make_chat_model("scripted", replies=[inferred, _profile_reply()]))
    plain = generate_profile_from_description(llm, "Dora", text, config=GenerationConfig(use_lexicon=False))
    assert plain.traits.as_labels()["openness"] == "Low" and plain.extra_specification == ["Companion"]
    # the LLM's words are a closed choice among the description's own words
    choices = inferred_traits_schema(GenerationConfig(), text).model_json_schema()["properties"]
    assert set(choices["extra_specification"]["items"]["enum"]) == {
        "curious", "outgoing", "companion", "willing", "explore", "engage", "interactions"}
    with pytest.raises(ValueError, match="empty"):
        generate_profile_from_description(llm, "Dora", "  ")


def test_lexicon_levels_rules():
    assert lexicon_levels("calm")[0] == {"neuroticism": Level.MEDIUM_LOW}
    assert lexicon_levels("calm, relaxed and steady")[0]["neuroticism"] is Level.LOW
    assert lexicon_levels("kind but rude")[0]["agreeableness"] is Level.MEDIUM
    assert lexicon_levels("a robot arm")[0] == {}
