"""The ``openai:`` backend end to end against llama-cpp-python's own OpenAI-compatible server, and the failures a
user meets with a server: it stops mid-run, it answers with text that is not JSON, it is too slow.

The real server (``python -m llama_cpp.server`` with the embedded SmolLM2-135M GGUF) runs on 127.0.0.1 on a free
port; the failure cases that the real server cannot be made to show on demand (bad JSON, slowness, a 503) use
``tests/fake_llm_server.py``, a separate process on 127.0.0.1.
"""

from __future__ import annotations

import json
import threading
import time
from pathlib import Path
from typing import Literal

import pytest
from langchain_core.messages import HumanMessage, SystemMessage
from pydantic import BaseModel, Field
from servers import SERVER_MODEL, fake_server, llama_server, requests_seen, start_llama_server, stop

from robochar.character import Character, CharacterConfig
from robochar.util.clock import SimTime
from robochar.experiments import RunConfig, SweepConfig, load_run, run_experiment, run_sweep
from robochar.experiments.running.runfolder import CALLS_FILE, DONE_MARKER, is_finished, read_jsonl
from robochar.experiments.sweep import plan
from robochar.llm import CallLog, LLMOutputError, StructuredLLM, make_chat_model, read_call_log
from robochar.llm.errors import LLMBackendError, LLMTimeoutError
from robochar.llm.servers import cached_method, forget_methods
from robochar.memory import MemoryStore
from robochar.percept import Percept
from robochar.personality import load_personality

SCENE = ["teapot", "cup", "jasmine_tea", "plate", "ice_cream_bowl", "cabinet", "steak", "snack_box", "door"]


class Mood(BaseModel):
    mood: Literal["calm", "sad", "happy"]
    reason: str = Field(max_length=40)


MESSAGES = [SystemMessage("You rate moods. Answer in JSON."), HumanMessage("Ella: 'Great, another exam.'")]


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    """llama-cpp-python's server on the embedded model, for the whole module."""
    with llama_server(tmp_path_factory.mktemp("llama_server")) as (proc, url):
        yield url


def _chat(url: str, **overrides):
    return make_chat_model(f"openai:{SERVER_MODEL}", base_url=url, **{"timeout_s": 120, **overrides})


# ---------------------------------------------------------------- the real server


@pytest.mark.embedded
def test_each_structured_output_method_on_the_real_server(server, tmp_path):
    forget_methods()
    # llama-cpp-python's server accepts response_format "text" or "json_object": json_schema is rejected (HTTP 500)
    with pytest.raises(LLMBackendError, match="response_format|json_schema"):
        StructuredLLM(_chat(server, structured_output="json_schema", max_retries=0)).call("mood", Mood, MESSAGES)
    # JSON mode with the schema, and one forced tool: both constrained by the schema, both validated the same way
    for method in ("json_mode", "function_calling"):
        llm = StructuredLLM(_chat(server, structured_output=method), call_log=CallLog(tmp_path / f"{method}.jsonl"))
        assert isinstance(llm.call("mood", Mood, MESSAGES), Mood)
        (row,) = read_call_log(tmp_path / f"{method}.jsonl")
        assert row["ok"] and row["backend"] == "openai" and row["structured_output"] == method
        assert Mood.model_validate_json(row["raw"]) and row["completion_tokens"] > 0
    # auto: the first call probes (json_schema refused, json_mode taken) and the choice is cached for this server
    chat = _chat(server)
    llm = StructuredLLM(chat, call_log=CallLog(tmp_path / "auto.jsonl"))
    assert isinstance(llm.call("mood", Mood, MESSAGES), Mood)
    assert cached_method(chat, "openai") == "json_mode"
    assert [r["structured_output"] for r in read_call_log(tmp_path / "auto.jsonl")] == ["json_mode"]


@pytest.mark.embedded
@pytest.mark.slow
def test_a_character_turn_through_the_server(server, tmp_path):
    llm = StructuredLLM(_chat(server), call_log=CallLog(tmp_path / "calls.jsonl"))
    character = Character(load_personality("Caleb"), llm, memory=MemoryStore(tmp_path / "memory", robot="caleb"),
                          config=CharacterConfig(), seed=0)
    t0 = time.perf_counter()
    trace = character.step(Percept("Ella", "That went so well.", "Looks concerned and speaks in a dry and flat voice.",
                                   time=SimTime(2, 15.0), scene_objects=SCENE))
    print(f"server turn: {time.perf_counter() - t0:.1f} s, {len(trace.llm_calls)} LLM calls")
    rows = read_call_log(tmp_path / "calls.jsonl")
    assert [r["stage"] for r in rows if r["attempt"] == 0] == ["appraisal", "action"]
    assert all(r["backend"] == "openai" and r["structured_output"] == "json_mode" for r in rows)
    assert all(r["prompt_tokens"] > 0 and r["completion_tokens"] > 0 for r in rows if r["ok"])
    assert trace.action.name in character.action_space.available(SCENE)
    character.action_space.validate(trace.action.name, trace.action.args, SCENE)
    assert trace.emotion is not None and trace.episode_id
    # a server backend leads by default (lead "auto"): every action the scene allows is offered, and the speech
    # is the model's unless the guard finds a hard fault (then it is composed, and a note says why)
    assert character.lead == trace.lead == "llm"
    assert {n for n, _ in trace.action_candidates} == set(character.action_space.available(SCENE))
    assert trace.provenance["speech"] == "llm" or any("speech composed" in n for n in trace.notes)


# ---------------------------------------------------------------- failures


@pytest.mark.embedded
@pytest.mark.slow
def test_server_stopped_mid_run_breaks_the_run_and_the_sweep_resumes_it(tmp_path):
    proc, url = start_llama_server(tmp_path)
    runs = tmp_path / "runs"
    cfg = RunConfig(robot="caleb", ablation="no_memory", backend="openai", model=SERVER_MODEL, base_url=url,
                    scenarios=["I"], arm=False, runs_dir=str(runs))
    run_dir = cfg.resolved_run_dir()
    outcome: dict = {}

    def play() -> None:
        try:
            outcome["dir"] = run_experiment(cfg)
        except BaseException as err:  # noqa: BLE001 - the test inspects it
            outcome["error"] = err

    worker = threading.Thread(target=play)
    try:
        worker.start()
        deadline = time.monotonic() + 300
        while len(read_jsonl(run_dir / CALLS_FILE)) < 1 and time.monotonic() < deadline and worker.is_alive():
            time.sleep(0.2)
        assert read_jsonl(run_dir / CALLS_FILE), "the run made no LLM call before the deadline"
    finally:
        stop(proc)  # the server goes away in the middle of the run
    worker.join(timeout=600)
    error = outcome.get("error")
    assert isinstance(error, LLMBackendError), f"expected LLMBackendError, got {outcome}"
    assert error.backend == "openai" and "127.0.0.1" in str(error)
    assert not (run_dir / DONE_MARKER).exists() and not is_finished(run_dir)
    assert read_jsonl(run_dir / CALLS_FILE)[-1]["ok"] is False  # the failed request is in the log

    sweep = SweepConfig(robots=["caleb+no_memory"], seeds=[0], backends=["openai"], model=SERVER_MODEL, scenarios=["I"],
                        arm=False, runs_dir=str(runs), figures=False, progress=False)
    proc, url2 = start_llama_server(tmp_path)  # the server is back (the run id does not depend on its address)
    try:
        sweep.base_url = url2
        todo, skip = plan(sweep)
        assert [Path(r.run_dir).name for r in todo] == [run_dir.name] and skip == []
        result = run_sweep(sweep)
    finally:
        stop(proc)
    assert result["done"] == [run_dir.name] and result["failed"] == {}
    # the resumed run is a whole one-scenario experiment through the server
    run = load_run(run_dir)
    assert is_finished(run_dir) and [r["scenario_id"] for r in run["trace"]] == ["I"]
    assert run_dir.name == f"exam_week-caleb-no_memory-openai_{SERVER_MODEL}-s0-I"
    assert run["config"]["llm"]["backend"] == "openai" and run["metrics"]["scenarios"]["I"] is not None
    calls = [c for c in read_call_log(run_dir / CALLS_FILE) if c["ok"]]
    assert calls and all(c["backend"] == "openai" and c["structured_output"] == "json_mode" for c in calls)


def test_reply_that_is_not_json_is_repaired_then_a_typed_error_with_the_raw_text(tmp_path):
    with fake_server("badjson", tmp_path) as (url, requests):
        log = CallLog(tmp_path / "calls.jsonl")
        llm = StructuredLLM(make_chat_model("openai:fake", base_url=f"{url}/v1", structured_output="json_mode",
                                            timeout_s=10, max_retries=0), call_log=log, max_repairs=2)
        with pytest.raises(LLMOutputError) as err:
            llm.call("mood", Mood, MESSAGES)
        seen = requests_seen(requests)
    assert err.value.attempts == 3 and "not valid JSON" in err.value.errors[0]
    assert err.value.raw_text.startswith("Sure! Here is the JSON")
    rows = read_call_log(log.path)
    assert [r["attempt"] for r in rows] == [0, 1, 2] and all(r["raw"] == err.value.raw_text for r in rows)
    assert len(seen) == 3  # bounded: one request and two repairs, nothing more
    # the repair requests carried the bad reply back with the errors; JSON mode carried the schema every time
    assert seen[1]["body"]["messages"][-2]["content"] == err.value.raw_text
    assert all(s["body"]["response_format"] == {"type": "json_object", "schema": Mood.model_json_schema()}
               for s in seen)


@pytest.mark.parametrize("backend", ["openai", "ollama"])
def test_slow_server_times_out_at_the_configured_limit(backend, tmp_path):
    with fake_server("slow", tmp_path) as (url, requests):
        base = f"{url}/v1" if backend == "openai" else url
        llm = StructuredLLM(make_chat_model(f"{backend}:fake", base_url=base, timeout_s=2, max_retries=0),
                            call_log=CallLog(tmp_path / "calls.jsonl"))
        t0 = time.perf_counter()
        with pytest.raises(LLMTimeoutError) as err:
            llm.call("mood", Mood, MESSAGES)
        elapsed = time.perf_counter() - t0
    assert 1.9 <= elapsed < 15, elapsed  # the limit, not the server's 60 s
    assert err.value.timeout_s == 2 and err.value.stage == "mood" and "timed out" in str(err.value)
    (row,) = read_call_log(tmp_path / "calls.jsonl")
    assert row["raw"] is None and not row["ok"] and row["error"]


def test_ollama_retries_a_failed_request_within_max_retries(tmp_path):
    with fake_server("ollama-flaky", tmp_path) as (url, requests):
        llm = StructuredLLM(make_chat_model("ollama:fake", base_url=url, timeout_s=10, max_retries=1))
        assert llm.call("mood", Mood, MESSAGES) == Mood(mood="sad", reason="sarcasm about the exam")
        assert len(requests_seen(requests)) == 2  # 503, then the retry
        assert requests_seen(requests)[1]["body"]["format"] == Mood.model_json_schema()  # auto -> native schema
    with fake_server("ollama-flaky", tmp_path) as (url, requests):
        llm = StructuredLLM(make_chat_model("ollama:fake", base_url=url, timeout_s=10, max_retries=0))
        with pytest.raises(LLMBackendError, match="503|model is loading"):
            llm.call("mood", Mood, MESSAGES)
        assert len(requests_seen(requests)) == 1


def test_structured_output_setting_is_checked(monkeypatch):
    with pytest.raises(ValueError, match=r"structured_output must be one of \['auto', 'json_schema', 'json_mode', "
                                         r"'function_calling'\] \(got 'grammar'\)"):
        make_chat_model("openai:x", base_url="http://127.0.0.1:9/v1", structured_output="grammar")
    monkeypatch.setenv("ROBOCHAR_LLM_STRUCTURED_OUTPUT", "function_calling")
    assert make_chat_model("openai:x", base_url="http://127.0.0.1:9/v1").structured_output == "function_calling"
    with pytest.raises(ValueError, match="timeout_s"):
        make_chat_model("ollama:x", timeout_s=0)
    assert json.loads(json.dumps(make_chat_model("ollama:x", timeout_s=7).client_kwargs)) == {"timeout": 7}


def test_ollama_transport_retries_wait_0_5_then_1_s_and_a_timeout_is_not_retried(monkeypatch):
    """The retries' bounds without a server: ``max_retries`` re-sends after 0.5 s, 1 s, ... then the transport error
    itself (StructuredLLM turns it into LLMBackendError); a timeout is never re-sent."""
    import httpx
    from langchain_ollama import ChatOllama

    sleeps: list[float] = []
    monkeypatch.setattr(time, "sleep", sleeps.append)
    sent: list[type] = []

    def failing(error: Exception):
        def _generate(self, messages, stop=None, run_manager=None, **kwargs):
            sent.append(type(error))
            raise error
        return _generate

    chat = make_chat_model("ollama:fake", base_url="http://127.0.0.1:9", timeout_s=5, max_retries=2)
    monkeypatch.setattr(ChatOllama, "_generate", failing(httpx.ConnectError("refused")))
    with pytest.raises(httpx.ConnectError, match="refused"):
        chat.invoke(MESSAGES)
    assert len(sent) == 3 and sleeps == [0.5, 1.0]
    sent.clear()
    sleeps.clear()
    monkeypatch.setattr(ChatOllama, "_generate", failing(httpx.ReadTimeout("slow")))
    with pytest.raises(httpx.ReadTimeout):
        chat.invoke(MESSAGES)
    assert len(sent) == 1 and sleeps == []
