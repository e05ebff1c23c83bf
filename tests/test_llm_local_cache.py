"""The local backend's context pool: prefix choice (logic) and, on the embedded model, that reusing the KV cache of a
prompt prefix changes nothing in the replies (cold vs warm, same seed)."""

from __future__ import annotations

import pytest

from robochar.llm.local_pool import ContextPool, PoolKey, _Slot, common_prefix_len


def test_common_prefix_len():
    assert common_prefix_len("abcdef", "abcxyz") == 3
    assert common_prefix_len("abc", "abcdef") == 3
    assert common_prefix_len("", "abc") == 0
    assert common_prefix_len("x" * 1000 + "a", "x" * 1000 + "b") == 1000


def test_pool_prefers_longest_prefix_then_least_recently_used():
    pool = ContextPool(PoolKey("unused.gguf", 512, 1), n_slots=3, min_reuse_chars=10)
    pool.slots = [_Slot(None, "system: appraise" + "x" * 50, tick=1), _Slot(None, "system: act" + "y" * 50, tick=2),
                  _Slot(None, "system: reflect" + "z" * 50, tick=3)]
    pool._tick = 3
    assert pool.choose("system: act" + "y" * 50 + " turn 2") == 1
    assert pool.choose("system: appraise" + "x" * 50 + " turn 2") == 0
    # nothing long enough in common: the least recently used context is taken (no new one: the pool is full)
    assert pool.choose("something else entirely") == 0
    with pytest.raises(ValueError, match="n_slots"):
        ContextPool(PoolKey("unused.gguf", 512, 1), n_slots=0)


@pytest.mark.embedded
def test_kv_reuse_does_not_change_replies():
    """The same request answered from a cold pool and after a request sharing its prefix gives the same reply
    (same seed), and the warm call really reused the prefix."""
    from langchain_core.messages import HumanMessage, SystemMessage

    from robochar.llm import make_chat_model

    system = SystemMessage("You are a kitchen robot with a calm personality. " * 8)
    first = [system, HumanMessage("Ella says: 'I failed my exam.' Reply in one sentence.")]
    second = [system, HumanMessage("Ella says: 'I passed my exam!' Reply in one sentence.")]
    # its own pool (another n_ctx): the single-context setting must not carry over to the other tests' pool
    # (no saved system-message state: this test is about the context's own cache)
    chat = make_chat_model("local", seed=3).model_copy(update={"n_slots": 1, "max_tokens": 24, "n_ctx": 2048,
                                                                "prefix_cache": False})
    chat.pool().clear()
    cold = chat.invoke(second).content
    assert chat.call_stats[-1].reused_tokens == 0
    chat.pool().clear()
    chat.invoke(first)
    warm = chat.invoke(second).content
    stats = chat.call_stats[-1]
    assert stats.reused_tokens > 50 and stats.evaluated_tokens < stats.prompt_tokens
    assert warm == cold


@pytest.mark.embedded
@pytest.mark.slow
def test_character_turn_same_seed_cold_and_warm_cache_identical():
    """A Character turn (memory off) with the same seed gives the same replies from a cold pool and from a pool
    warmed by a different turn and by the same turn: the KV-cache reuse never changes what the robot says."""
    from robochar.character import Character, CharacterConfig
    from robochar.util.clock import SimTime
    from robochar.llm import StructuredLLM, make_chat_model
    from robochar.percept import Percept
    from robochar.personality import load_personality

    scene = ["teapot", "cup", "jasmine_tea", "plate", "cabinet", "door"]
    other = Percept("Ella", "Good morning!", "Smiles.", time=SimTime(1, 8.0), scene_objects=scene)
    percept = Percept("Ella", "That went so well.", "Looks concerned and speaks in a dry and flat voice.",
                      time=SimTime(2, 15.0), scene_objects=scene)

    def turn(warm_with=None):
        chat = make_chat_model("local", seed=0)
        if warm_with is not None:
            Character(load_personality("Caleb"), StructuredLLM(chat), config=CharacterConfig(memory=False),
                      seed=0).step(warm_with)
        llm = StructuredLLM(chat)
        Character(load_personality("Caleb"), llm, config=CharacterConfig(memory=False), seed=0).step(percept)
        return [c.raw for c in llm.calls], chat.call_stats[-len(llm.calls):]

    make_chat_model("local").pool().clear()
    cold, cold_stats = turn()
    warm, warm_stats = turn(warm_with=other)
    again, again_stats = turn(warm_with=percept)
    assert cold == warm == again
    assert sum(s.reused_tokens for s in warm_stats) > sum(s.reused_tokens for s in cold_stats)
    assert sum(s.reused_tokens for s in again_stats) > sum(s.reused_tokens for s in warm_stats)


@pytest.mark.embedded
def test_exact_history_continues_after_the_models_own_reply_from_the_kv_cache():
    """With ``exact_history`` a conversation continued after the model's structured reply reuses the KV cache through
    the whole reply (the sampled tokens spell the reply exactly); without it the re-tokenised reply may part from the
    cache earlier, never later."""
    from langchain_core.messages import AIMessage, HumanMessage, SystemMessage
    from typing import Literal

    from pydantic import BaseModel, Field

    from robochar.llm import make_chat_model

    class Reading(BaseModel):
        feeling: str = Field(max_length=60)
        level: Literal["low", "medium", "high"]

    schema = {"type": "json_object", "schema": Reading.model_json_schema()}
    system = SystemMessage("You are a kitchen robot arm with a calm personality. Answer with JSON only.")
    ask = HumanMessage("Ella says: 'I failed my exam.' How does she feel, and how strongly?")
    reused = {}
    for exact in (False, True):
        chat = make_chat_model("local", seed=5).model_copy(update={"n_slots": 1, "n_ctx": 2048,
                                                                    "exact_history": exact})
        chat.pool().clear()
        reply = chat.invoke([system, ask], response_format=schema)
        first = chat.call_stats[-1]
        Reading.model_validate_json(reply.content)
        follow = [system, ask, AIMessage(reply.content), HumanMessage("And how does she feel tomorrow?")]
        chat.invoke(follow, response_format=schema)
        reused[exact] = chat.call_stats[-1].reused_tokens
        completion = reply.usage_metadata["output_tokens"]
        if exact:  # the prompt and every reply token but the closing brace (never evaluated) are in the cache
            assert reused[exact] >= first.prompt_tokens + completion - 2
    assert reused[True] >= reused[False]


_SAVE_IN_CHILD = """
import sys
from langchain_core.messages import HumanMessage, SystemMessage
from robochar.llm import make_chat_model
chat = make_chat_model("local", seed=2).model_copy(update={"n_slots": 1, "max_tokens": 16})
print(chat.invoke([SystemMessage(sys.argv[1]), HumanMessage(sys.argv[2])]).content)
"""


@pytest.mark.embedded
def test_a_system_message_evaluated_by_one_process_is_loaded_by_the_next(tmp_path, monkeypatch):
    """The KV state of a system message is saved by the process that evaluates it first and loaded by a later one:
    the later call evaluates only the rest, and the reply is the one a cold evaluation gives. A state file that
    does not hold the prompt's tokens is ignored; the folder keeps only the most recently used files."""
    import subprocess
    import sys

    from langchain_core.messages import HumanMessage, SystemMessage

    from robochar.llm import make_chat_model
    from robochar.llm.prefix_cache import ENV_PREFIX_CACHE, MIN_TOKENS, PrefixStateCache, stable_prefix_len

    folder = tmp_path / "kv"
    monkeypatch.setenv(ENV_PREFIX_CACHE, str(folder))
    system = "You are a kitchen robot with a warm personality; you remember what matters to Ella. " * 6
    ask = "Ella says: 'My exam is tomorrow.' Reply in one sentence."
    child = subprocess.run([sys.executable, "-c", _SAVE_IN_CHILD, system, ask], capture_output=True, text=True,
                           timeout=600, check=True)
    (saved,) = folder.glob("*.kv")  # one state: the system message's

    chat = make_chat_model("local", seed=2).model_copy(update={"n_slots": 1, "max_tokens": 16})
    chat.pool().clear()
    loaded = chat.invoke([SystemMessage(system), HumanMessage(ask)]).content
    stats = chat.call_stats[-1]
    llama = chat.pool().first()
    stable = stable_prefix_len(llama, llama.tokenize(f"<|im_start|>system\n{system}<|im_end|>\n".encode(),
                                                     add_bos=False, special=True))
    assert stable >= MIN_TOKENS and stats.reused_tokens >= stable  # the system message was not evaluated
    assert loaded == child.stdout.rstrip("\n")

    cold_chat = chat.model_copy(update={"prefix_cache": False})
    cold_chat.pool().clear()
    assert cold_chat.invoke([SystemMessage(system), HumanMessage(ask)]).content == loaded
    assert cold_chat.call_stats[-1].reused_tokens == 0

    saved.write_bytes(saved.read_bytes()[:40])  # a broken file: ignored, the prompt is evaluated
    chat.pool().clear()
    assert chat.invoke([SystemMessage(system), HumanMessage(ask)]).content == loaded
    assert chat.call_stats[-1].reused_tokens == 0

    cache = PrefixStateCache(folder, llama)
    for i in range(5):
        (folder / f"old{i}.kv").write_bytes(b"x")
    cache.prune(keep=2)
    assert len(list(folder.glob("*.kv"))) == 2
    monkeypatch.setenv(ENV_PREFIX_CACHE, "off")
    from robochar.llm.prefix_cache import default_folder

    assert default_folder() is None
