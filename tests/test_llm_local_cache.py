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
    chat = make_chat_model("local", seed=3).model_copy(update={"n_slots": 1, "max_tokens": 24})
    chat.pool().clear()
    cold = chat.invoke(second).content
    assert chat.call_stats[-1].reused_tokens == 0
    chat.pool().clear()
    chat.invoke(first)
    warm = chat.invoke(second).content
    stats = chat.call_stats[-1]
    assert stats.reused_tokens > 50 and stats.evaluated_tokens < stats.prompt_tokens
    assert warm == cold
