"""The real embedded model (SmolLM2-135M via llama-cpp-python) generates a profile from Table I levels."""

from __future__ import annotations

import pytest

from robochar.llm import CallLog, StructuredLLM, make_chat_model, read_call_log
from robochar.llm.local import get_llama, loaded_models
from robochar.personality import TRAITS, CharacterProfile, GenerationConfig, generate_profile_from_traits, load_personality

# Short texts keep the run to a few seconds of decoding on 2 cores.
SHORT = GenerationConfig.short()


@pytest.mark.embedded
def test_embedded_model_generates_a_valid_profile_from_table_i(tmp_path):
    adam = load_personality("Adam")
    log = CallLog(tmp_path / "llm_calls.jsonl")
    chat = make_chat_model("local", seed=0)
    llm = StructuredLLM(chat, call_log=log, max_repairs=1)
    profile = generate_profile_from_traits(llm, "Adam", adam.traits, adam.extra_specification, config=SHORT)

    assert isinstance(CharacterProfile.model_validate(profile.model_dump()), CharacterProfile)
    assert profile.traits == adam.traits and profile.extra_specification == adam.extra_specification
    assert 0 < len(profile.description) <= SHORT.description_chars
    assert set(profile.trait_behaviours) == set(TRAITS)
    assert all(0 < len(text) <= SHORT.behaviour_chars for text in profile.trait_behaviours.values())

    rows = read_call_log(log.path)
    assert rows[-1]["ok"] and rows[-1]["backend"] == "local" and rows[-1]["model"].endswith(".gguf")
    assert rows[-1]["finish_reason"] == "stop"  # ended by the grammar, not cut off by max_tokens
    assert rows[-1]["prompt_tokens"] > 100 and rows[-1]["completion_tokens"] > 20
    assert rows[-1]["parsed"]["trait_behaviours"]["openness"]

    # the model is loaded once per process and reused by a second chat model with the same settings
    key_count = len(loaded_models())
    again = make_chat_model("local", seed=1)
    assert again.invoke("Say OK.", max_tokens=4).content is not None
    assert len(loaded_models()) == key_count
    assert get_llama(chat.model_path, chat.n_ctx, chat.n_threads)[0] is get_llama(again.model_path, again.n_ctx,
                                                                                 again.n_threads)[0]

    # the recorded real-model run replays exactly, without the model
    replay = StructuredLLM(make_chat_model("replay", log_path=log.path))
    assert generate_profile_from_traits(replay, "Adam", adam.traits, adam.extra_specification, config=SHORT) == profile
