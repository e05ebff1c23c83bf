"""Unit tests of the LLM layer: prompts, factory, scripted replies, call log, repair, replay, reply budget."""

from __future__ import annotations

import json
from typing import Literal

import pytest
from langchain_core.language_models.chat_models import BaseChatModel
from langchain_core.messages import AIMessage, HumanMessage, SystemMessage
from pydantic import BaseModel, Field

from robochar.llm.local_pool import ENV_THREADS, default_threads
from robochar.llm import (
    BACKENDS,
    CallLog,
    LLMOutputError,
    LLMSettings,
    ReplayMissError,
    ScriptExhaustedError,
    StructuredLLM,
    UnboundedSchemaError,
    make_chat_model,
    max_json_chars,
    parse_reply,
    read_call_log,
    request_hash,
    schema_token_budget,
)
from robochar.prompts import render, template_fields, template_names

LOG_KEYS = {"stage", "backend", "model", "request_hash", "messages", "schema_name", "raw", "parsed", "error",
            "prompt_tokens", "completion_tokens", "latency_s", "attempt", "ok"}


class Mood(BaseModel):
    mood: Literal["calm", "sad", "happy"]
    reason: str = Field(max_length=40)


MESSAGES = [SystemMessage("You rate moods."), HumanMessage("Ella: 'Great, another exam.'")]
GOOD = '{"mood": "sad", "reason": "sarcasm about the exam"}'


# ---------------------------------------------------------------- prompts


def test_render_fills_fields_and_names_missing_field():
    text = render("llm_repair", schema_name="Mood", errors="- mood: bad", schema="{}")
    assert "Mood" in text and "- mood: bad" in text and "$" not in text
    assert template_fields("llm_repair") == {"schema_name", "errors", "schema"}
    with pytest.raises(KeyError) as err:
        render("llm_repair", schema_name="Mood", schema="{}")
    assert "llm_repair" in str(err.value) and "errors" in str(err.value)
    with pytest.raises(FileNotFoundError, match="llm_repair"):
        render("no_such_template")
    assert "personality_from_traits" in template_names()


# ---------------------------------------------------------------- factory


def test_factory_builds_every_backend(tmp_path, monkeypatch):
    monkeypatch.delenv("ROBOCHAR_LLM", raising=False)
    monkeypatch.delenv("ROBOCHAR_LLM_BASE_URL", raising=False)
    log = tmp_path / "calls.jsonl"
    log.write_text("")
    from langchain_ollama import ChatOllama
    from langchain_openai import ChatOpenAI

    from robochar.llm.local import ChatLlamaCppLocal, loaded_models
    from robochar.llm.replay import ReplayChatModel
    from robochar.llm.scripted import ScriptedChatModel

    before = loaded_models()
    local = make_chat_model("local", seed=7)
    assert isinstance(local, ChatLlamaCppLocal) and local.seed == 7 and local.n_threads == default_threads()
    assert local.model_path.endswith(".gguf")
    assert loaded_models() == before  # constructing does not load the model
    openai = make_chat_model("openai:my-model", base_url="http://127.0.0.1:9/v1")
    assert isinstance(openai, ChatOpenAI) and openai.model_name == "my-model"
    assert str(openai.openai_api_base).startswith("http://127.0.0.1:9")
    ollama = make_chat_model("ollama:llama3.1")
    assert isinstance(ollama, ChatOllama) and ollama.model == "llama3.1"
    assert isinstance(make_chat_model("scripted", replies=["x"]), ScriptedChatModel)
    assert isinstance(make_chat_model("replay", log_path=log), ReplayChatModel)
    assert isinstance(make_chat_model(f"replay:{log}"), ReplayChatModel)
    for chat in (local, openai, ollama):
        assert isinstance(chat, BaseChatModel)


def test_factory_reads_env_and_rejects_unknown(monkeypatch):
    monkeypatch.setenv("ROBOCHAR_LLM", "openai:gpt-test")
    monkeypatch.setenv("ROBOCHAR_LLM_BASE_URL", "http://127.0.0.1:9/v1")
    settings = LLMSettings.from_spec()
    assert (settings.backend, settings.model, settings.base_url) == ("openai", "gpt-test", "http://127.0.0.1:9/v1")
    chat = make_chat_model()
    assert chat.model_name == "gpt-test" and "127.0.0.1:9" in str(chat.openai_api_base)
    monkeypatch.setenv("ROBOCHAR_LLM", "ollama")
    assert make_chat_model().model == "llama3.1"
    with pytest.raises(ValueError) as err:
        make_chat_model("gpt5")
    for backend in BACKENDS:
        assert backend in str(err.value)
    with pytest.raises(ValueError, match="replay"):
        make_chat_model("replay")
    with pytest.raises(ValueError, match="unknown LLM settings"):
        make_chat_model("local", temprature=0.1)


# ---------------------------------------------------------------- scripted, call log, repair


def test_scripted_replies_in_order_then_clear_error():
    chat = make_chat_model("scripted", replies=["one", "two"])
    assert [chat.invoke("a").content, chat.invoke("b").content] == ["one", "two"]
    with pytest.raises(ScriptExhaustedError, match="ran out of replies"):
        chat.invoke("c")


def test_call_logs_every_field(tmp_path):
    log = CallLog(tmp_path / "run" / "llm_calls.jsonl")
    llm = StructuredLLM(make_chat_model("scripted", replies=[GOOD]), call_log=log)
    mood = llm.call("appraisal", Mood, MESSAGES)
    assert mood == Mood(mood="sad", reason="sarcasm about the exam")
    rows = read_call_log(log.path)
    assert len(rows) == 1 and LOG_KEYS <= set(rows[0])
    row = rows[0]
    assert row["stage"] == "appraisal" and row["backend"] == "scripted" and row["schema_name"] == "Mood"
    assert row["raw"] == GOOD and row["parsed"] == {"mood": "sad", "reason": "sarcasm about the exam"}
    assert row["messages"][1] == ["human", MESSAGES[1].content] and row["ok"] and row["error"] is None
    assert row["request_hash"] == request_hash("appraisal", MESSAGES, Mood.model_json_schema())
    assert llm.calls[0].ok and llm.last_calls(5) == llm.calls and llm.calls_since(1) == []


def test_repair_asks_again_with_errors_then_succeeds(tmp_path):
    log = CallLog(tmp_path / "calls.jsonl")
    replies = ["I think she is sad.", '{"mood": "gloomy", "reason": "x"}', GOOD]
    llm = StructuredLLM(make_chat_model("scripted", replies=replies), call_log=log, max_repairs=2)
    assert llm.call("appraisal", Mood, MESSAGES).mood == "sad"
    rows = read_call_log(log.path)
    assert [r["attempt"] for r in rows] == [0, 1, 2] and [r["ok"] for r in rows] == [False, False, True]
    assert [r["raw"] for r in rows] == replies
    assert "not valid JSON" in rows[0]["error"] and rows[1]["error"].startswith("mood:")
    # the repair request carries the failed reply and the errors, so its hash differs from the first request
    assert rows[1]["messages"][-2] == ["ai", replies[0]]
    assert "not valid JSON" in rows[1]["messages"][-1][1]
    assert len({r["request_hash"] for r in rows}) == 3


def test_persistently_bad_reply_raises_typed_error_with_raw_text(tmp_path):
    log = CallLog(tmp_path / "calls.jsonl")
    bad = ['{"mood": "angry", "reason": "a"}'] * 3
    llm = StructuredLLM(make_chat_model("scripted", replies=bad + [GOOD]), call_log=log, max_repairs=2)
    with pytest.raises(LLMOutputError) as err:
        llm.call("appraisal", Mood, MESSAGES)
    assert err.value.stage == "appraisal" and err.value.raw_text == bad[-1] and err.value.attempts == 3
    assert any("mood" in e for e in err.value.errors)
    rows = read_call_log(log.path)
    assert len(rows) == 3 and all(r["raw"] == bad[0] and not r["ok"] for r in rows)


def test_a_stage_can_refuse_to_repair_an_error_that_re_asking_cannot_fix(tmp_path):
    log = CallLog(tmp_path / "calls.jsonl")
    bad = '{"mood": "angry", "reason": "a"}'
    llm = StructuredLLM(make_chat_model("scripted", replies=[bad, GOOD]), call_log=log, max_repairs=2)
    seen = []
    with pytest.raises(LLMOutputError) as err:
        llm.call("appraisal", Mood, MESSAGES, repair=lambda errors: seen.append(errors) or False)
    assert err.value.attempts == 1 and err.value.raw_text == bad and seen and seen[0][0].startswith("mood:")
    assert len(read_call_log(log.path)) == 1
    # a predicate that allows the repair: asked again, the good reply is taken
    assert llm.call("appraisal", Mood, MESSAGES, repair=lambda errors: True).mood == "sad"


def test_parse_reply_accepts_code_fence_and_reports_fields():
    parsed, errors = parse_reply(f"```json\n{GOOD}\n```", Mood)
    assert parsed is not None and errors == []
    parsed, errors = parse_reply('{"mood": "sad", "reason": "' + "x" * 41 + '"}', Mood)
    assert parsed is None and errors[0].startswith("reason:")


# ---------------------------------------------------------------- replay


def _record(tmp_path, replies):
    log = CallLog(tmp_path / "recorded.jsonl")
    llm = StructuredLLM(make_chat_model("scripted", replies=replies), call_log=log)
    other = [SystemMessage("You rate moods."), HumanMessage("Ella: 'Yes! It was curved!'")]
    first = llm.call("appraisal", Mood, MESSAGES)
    second = llm.call("appraisal", Mood, other)
    return log, other, [first, second]


def test_replay_reproduces_a_recorded_run_including_repairs(tmp_path):
    replies = ["not json", GOOD, '{"mood": "happy", "reason": "the exam was curved"}']
    log, other, recorded = _record(tmp_path, replies)
    replay_log = CallLog(tmp_path / "replayed.jsonl")
    llm = StructuredLLM(make_chat_model("replay", log_path=log.path), call_log=replay_log)
    assert [llm.call("appraisal", Mood, MESSAGES), llm.call("appraisal", Mood, other)] == recorded
    original, again = read_call_log(log.path), read_call_log(replay_log.path)
    assert [r["raw"] for r in again] == [r["raw"] for r in original] == replies
    assert [r["request_hash"] for r in again] == [r["request_hash"] for r in original]
    assert all(r["backend"] == "replay" for r in again)


def test_replay_answers_a_run_recorded_with_another_backend(tmp_path):
    from langchain_core.language_models.fake_chat_models import FakeListChatModel

    log = CallLog(tmp_path / "other_backend.jsonl")
    recorder = StructuredLLM(FakeListChatModel(responses=[GOOD]), call_log=log)
    assert recorder.backend == "fake-list-chat-model"
    recorded = recorder.call("appraisal", Mood, MESSAGES)
    replayed = StructuredLLM(make_chat_model("replay", log_path=log.path)).call("appraisal", Mood, MESSAGES)
    assert replayed == recorded


def test_replay_miss_names_stage_and_hash(tmp_path):
    log, _, _ = _record(tmp_path, [GOOD, GOOD])
    llm = StructuredLLM(make_chat_model("replay", log_path=log.path))
    changed = [SystemMessage("You rate moods."), HumanMessage("Ella: 'Hello.'")]
    with pytest.raises(ReplayMissError) as err:
        llm.call("appraisal", Mood, changed)
    expected = request_hash("appraisal", changed, Mood.model_json_schema())
    assert err.value.stage == "appraisal" and err.value.request_hash == expected
    assert expected in str(err.value) and "appraisal" in str(err.value)
    with pytest.raises(ReplayMissError):  # same messages, other stage: another request
        llm.call("action", Mood, MESSAGES)
    assert not llm.calls[-1].ok and "ReplayMissError" in llm.calls[-1].error


def test_request_hash_depends_on_request_not_backend():
    schema = Mood.model_json_schema()
    base = request_hash("appraisal", MESSAGES, schema)
    assert len(base) == 64 and base == request_hash("appraisal", list(MESSAGES), dict(schema))
    assert base != request_hash("reflection", MESSAGES, schema)
    assert base != request_hash("appraisal", MESSAGES[:1], schema)
    assert base != request_hash("appraisal", [HumanMessage(MESSAGES[0].content), MESSAGES[1]], schema)
    assert base != request_hash("appraisal", MESSAGES, {**schema, "title": "Other"})


# ---------------------------------------------------------------- reply budget


class Inner(BaseModel):
    label: Literal["short", "a-much-longer-label"]
    note: str = Field(max_length=30)
    count: int = Field(ge=0, le=999)


class Outer(BaseModel):
    title: str = Field(max_length=50)
    items: list[Inner] = Field(max_length=4)
    maybe: str | None = Field(default=None, max_length=10)
    flag: bool


def _longest_instance() -> Outer:
    inner = Inner(label="a-much-longer-label", note="n" * 30, count=999)
    return Outer(title="t" * 50, items=[inner] * 4, maybe="m" * 10, flag=False)


def test_budget_bounds_the_longest_valid_reply():
    schema = Outer.model_json_schema()
    longest = _longest_instance()
    # llama.cpp's JSON grammar allows one optional space around every separator: "{ ", " : ", ", "
    pretty = json.dumps(longest.model_dump(mode="json"), separators=(" , ", " : ")).replace("{", "{ ")
    assert len(pretty) <= max_json_chars(schema)
    assert schema_token_budget(schema) >= len(pretty)
    # the bound follows the limits: more items or longer strings need a bigger budget
    bigger = Outer.model_json_schema()
    bigger["properties"]["items"]["maxItems"] = 8
    assert max_json_chars(bigger) - max_json_chars(schema) >= 4 * len(json.dumps(longest.items[0].model_dump()))
    # and it is not absurdly loose: within 2x of the compact longest reply plus whitespace
    assert max_json_chars(schema) < 2 * len(pretty)


def test_budget_rejects_unbounded_fields_naming_the_path():
    class Loose(BaseModel):
        words: list[str] = Field(max_length=3)

    with pytest.raises(UnboundedSchemaError, match=r"\$\.words\[\]"):
        max_json_chars(Loose.model_json_schema())

    class NoMaxItems(BaseModel):
        tags: list[Literal["a", "b"]]

    with pytest.raises(UnboundedSchemaError, match="maxItems"):
        max_json_chars(NoMaxItems.model_json_schema())


@pytest.mark.parametrize("spec", ["openai:any-model", "ollama:any-model"])
def test_server_backends_go_through_structured_output_and_log_transport_errors(spec, tmp_path):
    # nothing listens on port 9: the request is built (with_structured_output, json_schema) and then fails to connect
    chat = make_chat_model(spec, base_url="http://127.0.0.1:9" + ("/v1" if spec.startswith("openai") else ""),
                           max_retries=0, timeout_s=5)
    structured = chat.with_structured_output(Mood.model_json_schema(), method="json_schema", include_raw=True)
    assert structured is not None
    log = CallLog(tmp_path / "calls.jsonl")
    llm = StructuredLLM(chat, call_log=log)
    assert llm.backend == spec.split(":")[0] and llm.model == "any-model"
    with pytest.raises(Exception) as err:
        llm.call("appraisal", Mood, MESSAGES)
    assert not isinstance(err.value, (LLMOutputError, ReplayMissError))
    rows = read_call_log(log.path)
    assert len(rows) == 1 and rows[0]["raw"] is None and rows[0]["error"] and not rows[0]["ok"]


def test_thread_default_comes_from_the_environment(monkeypatch):
    monkeypatch.setenv(ENV_THREADS, "3")
    assert default_threads() == 3 and LLMSettings().n_threads == 3
    assert LLMSettings(n_threads=1).n_threads == 1  # an explicit value wins
    monkeypatch.setenv(ENV_THREADS, "")
    assert default_threads() == 2
    for bad in ("0", "two", "-1"):
        monkeypatch.setenv(ENV_THREADS, bad)
        with pytest.raises(ValueError, match="ROBOCHAR_LLM_THREADS must be an integer >= 1"):
            LLMSettings()


def test_a_replay_miss_survives_pickling():
    """A miss in a sweep worker reaches the parent process as itself (not as a BrokenProcessPool)."""
    import pickle

    from robochar.llm.errors import ReplayMissError

    err = pickle.loads(pickle.dumps(ReplayMissError("action", "abc123", "runs/x/llm_calls.jsonl")))
    assert (err.stage, err.request_hash, err.log_path) == ("action", "abc123", "runs/x/llm_calls.jsonl")
    assert "abc123" in str(err)
