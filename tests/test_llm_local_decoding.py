"""How the embedded model decodes: the re-encoded weights, the grammar checked on the sampled token first, and
schema filling (structure appended, values decoded). Real llama.cpp on the wheel's model throughout."""

from __future__ import annotations

import json

import numpy as np
import pytest
from langchain_core.messages import HumanMessage, SystemMessage
from pydantic import ValidationError

from robochar.appraisal import make_appraisal_schema
from robochar.llm.local import ChatLlamaCppLocal, embedded_model_path
from robochar.llm.model_files import WEIGHT_TYPES, reencoded, resolve_weights
from robochar.llm.structured import parse_reply

MESSAGES = [SystemMessage("You are a kitchen robot. Appraise what the person says."),
            HumanMessage("Ella says: 'Great, another exam tomorrow. Just what I needed.' She sighs. Reply in JSON.")]


def appraisal_model():
    return make_appraisal_schema(["stressed", "happy", "sad"], ["m1", "m2"])


def test_weights_setting_is_checked_and_names_the_allowed_values(tmp_path):
    with pytest.raises(ValidationError, match="weights.*allowed: auto, as_is, f16, q8_0"):
        ChatLlamaCppLocal(weights="q2_k")
    with pytest.raises(ValueError, match="weights: unknown type 'q4_0'; allowed: f16, q8_0"):
        reencoded(embedded_model_path(), "q4_0", folder=tmp_path)
    other = tmp_path / "mine.gguf"
    other.write_bytes(b"GGUF")
    assert resolve_weights(other, "auto", embedded=False) == other  # a user's file is loaded as it is
    assert resolve_weights(other, "as_is", embedded=True) == other
    assert not list(tmp_path.glob("*.q8_0.gguf"))


@pytest.mark.embedded
def test_reencoded_model_is_made_once_and_predicts_like_the_shipped_one(tmp_path):
    """Reference test: the Q8_0 file derived from the wheel's Q4_1 gives next-token distributions within a small KL
    divergence of the Q4_1 model's on the same text (measured 0.006 nats; a 4-bit re-encoding gives 0.31)."""
    source = embedded_model_path()
    derived = reencoded(source, "q8_0", folder=tmp_path)
    assert derived.parent == tmp_path and derived.name.endswith(".q8_0.gguf") and source.stem in derived.name
    stamp = derived.stat().st_mtime_ns
    assert reencoded(source, "q8_0", folder=tmp_path) == derived and derived.stat().st_mtime_ns == stamp
    assert set(WEIGHT_TYPES) == {"f16", "q8_0"}

    text = ("Ella came home after her exam, put her bag on the table and said that it went so well, in a flat "
            "voice, without looking up. The robot offered her a cup of jasmine tea and asked about her day. ") * 3

    def log_probs(path):
        from llama_cpp import Llama

        llama = Llama(model_path=str(path), n_ctx=512, n_threads=2, logits_all=True, verbose=False)
        tokens = llama.tokenize(text.encode())[:300]
        llama.eval(tokens)
        logits = np.array(llama.scores[: len(tokens)], dtype=np.float64)  # shape (n_tokens, n_vocab)
        logits -= logits.max(axis=1, keepdims=True)
        return logits - np.log(np.exp(logits).sum(axis=1, keepdims=True))

    reference, candidate = log_probs(source), log_probs(derived)
    kl = float(np.mean(np.sum(np.exp(reference) * (reference - candidate), axis=1)))
    top1 = float(np.mean(reference.argmax(axis=1) == candidate.argmax(axis=1)))
    assert kl < 0.03, kl
    assert top1 > 0.9, top1


@pytest.mark.embedded
def test_grammar_checked_first_gives_valid_replies_and_the_same_reply_for_the_same_seed():
    schema = appraisal_model().model_json_schema()
    fast = ChatLlamaCppLocal(seed=0)

    def counts():
        stats = [slot.llama.grammar_stats for slot in fast.pool().slots if hasattr(slot.llama, "grammar_stats")]
        return sum(c["first_pass"] for c in stats), sum(c["resampled"] for c in stats)

    before = counts()
    reply = fast.invoke(MESSAGES, response_format={"type": "json_object", "schema": schema})
    parsed, errors = parse_reply(reply.content, appraisal_model())
    assert parsed is not None, errors
    first_pass, resampled = (a - b for a, b in zip(counts(), before))
    # with schema filling, most value tokens pass the grammar as sampled (measured 84 of 127; a value's end, where
    # only end-of-sequence is allowed, needs the full pass); under one whole-reply grammar only 43 of 180 do
    assert first_pass > resampled > 0, (first_pass, resampled)
    again = fast.invoke(MESSAGES, response_format={"type": "json_object", "schema": schema})
    assert again.content == reply.content  # same seed, same reply (the prefix now comes from the KV cache)

    whole = ChatLlamaCppLocal(seed=0, fill_structure=False)
    assert parse_reply(whole.invoke(MESSAGES, response_format={"type": "json_object", "schema": schema}).content,
                       appraisal_model())[0] is not None
    slow = ChatLlamaCppLocal(seed=0, fill_structure=False, grammar_check_first=False)
    plain = slow.invoke(MESSAGES, response_format={"type": "json_object", "schema": schema})
    assert parse_reply(plain.content, appraisal_model())[0] is not None
    assert not hasattr(slow.pool().first(), "grammar_stats")  # llama-cpp-python's own sampler chain


@pytest.mark.embedded
def test_schema_filling_writes_the_structure_and_decodes_only_values():
    schema = appraisal_model().model_json_schema()
    chat = ChatLlamaCppLocal(seed=0)
    chat.pool().clear()
    cold = chat.invoke(MESSAGES, response_format={"type": "json_object", "schema": schema})
    structure = cold.response_metadata["structure"]
    assert structure["method"] == "schema_fill" and structure["values"] == len(schema["properties"])
    assert structure["forced_tokens"] > 40 and structure["decoded_tokens"] < cold.usage_metadata["output_tokens"]
    data = json.loads(cold.content)
    assert list(data) == list(schema["properties"])  # every property, in the schema's order
    parsed, errors = parse_reply(cold.content, appraisal_model())
    assert parsed is not None, errors
    assert all(ord(ch) >= 0x20 for ch in parsed.intended_meaning)  # no raw control characters in strings

    warm = chat.invoke(MESSAGES, response_format={"type": "json_object", "schema": schema})
    assert warm.content == cold.content
    assert chat.call_stats[-1].reused_tokens > chat.call_stats[-2].reused_tokens

    listing = {"type": "array", "items": {"type": "string", "enum": ["a", "b"]}, "maxItems": 2}
    other = chat.invoke(MESSAGES, response_format={"type": "json_object", "schema": listing})
    assert "structure" not in other.response_metadata  # not an object: decoded under one grammar
    assert isinstance(json.loads(other.content), list)


@pytest.mark.embedded
def test_the_reply_does_not_depend_on_the_thread_count():
    """The sweep runs local runs in parallel with fewer llama.cpp threads each; that must not change a reply (llama.cpp
    splits each matrix product by rows, so the logits are bit-identical at 1 and 2 threads)."""
    schema = appraisal_model().model_json_schema()
    replies = {}
    for threads in (1, 2):
        chat = ChatLlamaCppLocal(seed=3, n_threads=threads, n_slots=1)
        chat.pool().clear()
        assert chat.pool().first().n_threads == threads  # the setting reaches llama.cpp's context
        replies[threads] = chat.invoke(MESSAGES, response_format={"type": "json_object", "schema": schema}).content
    assert parse_reply(replies[1], appraisal_model())[0] is not None
    assert replies[1] == replies[2]


@pytest.mark.embedded
def test_the_thread_count_follows_the_threads_file_between_calls(tmp_path, monkeypatch):
    """A model loaded with 1 thread runs the next call with the count in $ROBOCHAR_LLM_THREADS_FILE (what the sweep
    writes when a run is left alone), logs it, and still gives the same reply; an empty or malformed file means the
    count it was loaded with."""
    from robochar.llm.local_pool import ENV_THREADS_FILE

    schema = appraisal_model().model_json_schema()
    threads_file = tmp_path / "threads"
    monkeypatch.setenv(ENV_THREADS_FILE, str(threads_file))
    chat = ChatLlamaCppLocal(seed=5, n_threads=1, n_slots=1)
    replies = {}
    for content in ("", "2", "not a number", "1"):
        threads_file.write_text(content)
        chat.pool().clear()
        reply = chat.invoke(MESSAGES, response_format={"type": "json_object", "schema": schema})
        replies[content] = reply.content
        assert reply.response_metadata["n_threads"] == chat.call_stats[-1].n_threads
    assert [s.n_threads for s in chat.call_stats] == [1, 2, 1, 1]  # empty or malformed: the count it was loaded with
    assert len(set(replies.values())) == 1
    threads_file.write_text("2")
    streamed = list(chat.model_copy(update={"max_tokens": 8}).stream("Say hi"))
    last = [c for c in streamed if c.response_metadata.get("finish_reason")]
    assert last and last[-1].response_metadata["n_threads"] == 2  # the streamed path reports it too


def test_enum_values_are_read_as_json_string_literals():
    from robochar.llm.schema_fill import _enum_literals

    schema = appraisal_model().model_json_schema()
    defs = schema.get("$defs", {})
    props = schema["properties"]
    assert _enum_literals(props["urgency"], defs) == ['"none"', '"low"', '"medium"', '"high"']
    assert _enum_literals(props["goal_congruence"], defs)[0] == '"very_negative"'
    assert _enum_literals({"const": 'say "hi"'}, {}) == ['"say \\"hi\\""']
    assert _enum_literals(props["intended_meaning"], defs) is None  # a free string is decoded
    assert _enum_literals(props["memory_ids_used"], defs) is None  # an array of choices is decoded
    assert _enum_literals({"enum": [1, 2]}, {}) is None  # not strings


@pytest.mark.embedded
def test_enum_values_decode_until_the_choice_is_made_and_the_rest_is_forced():
    """Jump-forward for string enums: the opening quote is forced, a token is sampled under a grammar of the values
    still open, and once one value is left its rest (and the closing quote) is written without sampling. Values
    that share a prefix (very_negative / very_positive) need a second sampled token; a one-value enum needs none."""
    from pydantic import create_model
    from typing import Literal

    model = create_model("Choices", urgency=(Literal["none", "low", "medium", "high"], ...),
                         goal_congruence=(Literal["very_negative", "negative", "neutral", "positive",
                                                  "very_positive"], ...),
                         agency=(Literal["self", "human", "other", "circumstance"], ...),
                         only=(Literal["kitchen"], ...), quote=(Literal['say "hi"', "say 'bye'"], ...))
    schema = model.model_json_schema()
    chat = ChatLlamaCppLocal(seed=0)
    chat.pool().clear()
    reply = chat.invoke(MESSAGES, response_format={"type": "json_object", "schema": schema})
    data = json.loads(reply.content)
    assert list(data) == list(schema["properties"]) and model.model_validate(data)
    assert data["only"] == "kitchen"
    structure = reply.response_metadata["structure"]
    assert structure["values"] == 5
    # at most two sampled tokens per open choice, none for the one-value enum (without jump-forward: 3-7 each)
    assert 4 <= structure["decoded_tokens"] <= 8, structure
    again = chat.invoke(MESSAGES, response_format={"type": "json_object", "schema": schema})
    assert again.content == reply.content  # warm cache, same seed: the same reply
