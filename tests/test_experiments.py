"""run_experiment: the run folder, ablation wiring, day boundaries, a user's own scenario file, and exact replay.

The robot's stages ask for dynamic schemas (enums of the scene's actions and memory ids), so these pipeline-logic
tests use :class:`SchemaChatModel`, a LangChain fake chat model that answers each structured request with valid JSON
built from the request's own schema. The real embedded model runs in tests/test_experiments_notebook.py.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from langchain_core.language_models.chat_models import BaseChatModel
from langchain_core.messages import AIMessage
from langchain_core.outputs import ChatResult
from langchain_core.runnables import RunnableLambda

from robochar import DATA_DIR
from robochar.llm.schema_example import schema_example
from robochar.experiments import RunConfig, canonical, load_run, run_differences, run_experiment
from robochar.experiments.running.run import parse_ablation
from robochar.experiments.running.runfolder import git_info, read_jsonl

#: What the fake says in the free-text fields (by JSON field name); other strings get a filler word.
TEXTS = {
    "intended_meaning": "She is stressed about her exam and needs comfort",
    "literal_meaning": "What she literally said",
    "thought": "I see she is stressed about the exam; food and tea will help.",
    "speech": "Your favourite jasmine tea is ready, and dinner too. You've got this.",
    "utterance": "Thanks, that helps a lot.",
}


class SchemaChatModel(BaseChatModel):
    """Fake chat model: the first valid value of every schema node (first enum value, first union option, numbers
    at the middle of their range), free text from :data:`TEXTS` cut to ``maxLength``."""

    texts: dict[str, str] = TEXTS

    @property
    def _llm_type(self) -> str:
        return "schema-fake"

    def _generate(self, messages, stop=None, run_manager=None, **kwargs) -> ChatResult:
        raise NotImplementedError("SchemaChatModel answers structured requests only")

    def with_structured_output(self, schema: dict[str, Any], *, method: str = "json_schema", include_raw: bool = False,
                               **kwargs: Any):
        reply = json.dumps(self.example(schema, schema))
        return RunnableLambda(lambda _messages: {"raw": AIMessage(content=reply,
                                                                   usage_metadata={"input_tokens": 10,
                                                                                   "output_tokens": len(reply) // 4,
                                                                                   "total_tokens": 10 + len(reply) // 4})})

    def text(self, node: dict[str, Any], name: str) -> str:
        text = self.texts.get(name, "ok")
        text = (text + " ok" * int(node.get("minLength", 0)))[: max(int(node.get("minLength", 0)), len(text))]
        return text[: int(node.get("maxLength", len(text)))]

    def example(self, node: dict[str, Any], root: dict[str, Any], name: str = "") -> Any:
        return schema_example(node, root, self.text, name, walk=self.example)


def fake_run(tmp: Path, **kw) -> Path:
    cfg = RunConfig(**{"robot": "caleb", "scenarios": ["I", "II"], "arm": False, "runs_dir": str(tmp),
                       "backend": "scripted", **kw})
    return run_experiment(cfg, chat=SchemaChatModel())


@pytest.fixture(scope="module")
def recorded(tmp_path_factory) -> Path:
    return fake_run(tmp_path_factory.mktemp("runs"), lead="llm")  # the scripted model writes the speech too


def test_run_folder_is_complete(recorded):
    files = {p.name for p in recorded.iterdir()}
    assert {"config.json", "seed", "git_sha", "trace.jsonl", "llm_calls.jsonl", "reflections.jsonl", "memory",
            "metrics.json", "DONE"} <= files
    run = load_run(recorded)
    cfg = run["config"]
    assert cfg["run_id"] == recorded.name == "exam_week-caleb-none-scripted-s0-I_II-lead_llm"
    assert cfg["seed"] == 0 and (recorded / "seed").read_text().strip() == "0"
    assert cfg["git"] == git_info() and (recorded / "git_sha").read_text().strip() == cfg["git"]["sha"]
    assert cfg["profile"]["name"] == "Caleb" and cfg["profile"]["traits"]["openness"] == "High"
    assert cfg["scenarios"] == ["I", "II"] and cfg["llm"]["backend"] == "schema-fake"
    assert [t["scenario_id"] for t in run["trace"]] == ["I", "II"]
    # Day 1 is reflected when Day 2 starts, Day 2 at the end.
    assert [r["day"] for r in run["reflections"]] == [1, 2]
    first = run["trace"][0]
    assert first["step"]["switches"] == {"memory": True, "emotion": True, "personality": True}
    assert first["percept"]["utterance"].startswith("It's just too much")
    assert -1 <= first["human"]["state"]["valence"] <= 1 and first["human"]["utterance"] == TEXTS["utterance"]
    assert first["human"]["utterance_provenance"] == "llm"
    assert set(first["human_structure_only"]) == {"before", "state", "score", "components"}
    assert set(first["judgement_structure_only"]) == set(first["judgement"])
    assert set(first["step"]["structure_only"]) == {"speech", "thought", "intended_meaning"}
    assert set(first["step"]["provenance"]) == {"speech", "thought", "intended_meaning", "action"}
    assert first["step"]["structure_only"]["speech"] != first["step"]["speech"]   # the LLM's line was used here
    # what she observed, and how each observation moved her
    assert first["human"]["components"]["action"]["observed"] and "effect" in first["human"]["components"]["liked"]
    stages = [c["stage"] for c in read_jsonl(recorded / "llm_calls.jsonl")]
    assert stages[:3] == ["appraisal", "action", "human_reaction"]
    m = run["metrics"]
    assert set(m["scenarios"]) == {"I", "II"} and m["robot"] == "caleb" and m["ablation"] == "none"
    assert m["summary"]["llm_calls_per_turn"] == 3  # appraisal, action + speech + thought, the human's words
    assert m["scenarios"]["I"]["internal"]["emotion_read"] == first["judgement"]["internal"]["emotion_read"]
    assert m["scenarios"]["I"]["ran"]["meaning_shown"] == first["judgement"]["outcome"]["meaning_shown"]


def _all_records(run_dir: Path, robot: str) -> list[dict]:
    from robochar.memory import MemoryStore

    store = MemoryStore(run_dir / "memory", robot=robot)
    return [r for kind in ("episodic", "semantic", "archived") for r in store.records(kind)]


def test_reaction_is_stored_as_the_robot_perceives_it(recorded):
    from robochar.perception import get_perception

    run = load_run(recorded)
    records = {r["id"]: r for r in _all_records(recorded, "caleb")}
    for row in run["trace"]:
        episode = records[row["step"]["episode_id"]]
        h = row["human"]
        assert h["utterance"] in episode["text"] and h["cues"] in episode["text"]
        seen = get_perception().analyse(h["utterance"], h["cues"]).valence
        assert episode["metadata"]["reaction_valence"] == pytest.approx(seen)


def test_her_hidden_state_and_the_judges_words_never_reach_the_robot(recorded):
    """After a run with reflection, no memory text or metadata holds her hidden state or the judge's verdicts."""
    run = load_run(recorded)
    records = _all_records(recorded, "caleb")
    assert any(r["metadata"].get("source") == "reflection" for r in records) or run["reflections"]
    # her valence after each answer and her score (her valence on arrival is the scenario's, not a reaction)
    hidden = {round(row["human"]["state"]["valence"], 4) for row in run["trace"]}
    hidden |= {round(row["human"]["score"], 4) for row in run["trace"]}
    verdicts = ["meaning_read", "emotion_read", "really meant", "what you needed", "judgement", "action_fit",
                "misread_hits", "helpful_hits", "annoying_hits", "facts_in_memory"]
    for r in records:
        numbers = {round(float(v), 4) for v in r["metadata"].values() if isinstance(v, float)}
        fields = json.loads(r["metadata"].get("fields_json") or "{}")
        numbers |= {round(float(v), 4) for v in fields.values() if isinstance(v, float)}
        assert not (numbers & hidden) - {0.0}, (r["id"], numbers & hidden)
        blob = (r["text"] + json.dumps(r["metadata"])).lower()
        assert not [v for v in verdicts if v in blob], r["id"]
    # the robot's own prompts never carry her state either
    for call in read_jsonl(recorded / "llm_calls.jsonl"):
        if call["stage"] in ("appraisal", "action"):
            text = json.dumps(call.get("messages"))
            assert not any(f"{v:+.4f}" in text or f"{v:.4f}" in text for v in hidden - {0.0})


def test_no_emotion_run_stores_no_cues_and_no_perceived_valence(tmp_path):
    run_dir = fake_run(tmp_path, ablation="no_emotion", scenarios=["I", "II"])
    run = load_run(run_dir)
    for r in _all_records(run_dir, "caleb"):
        if r["kind"] != "episodic" or not r["metadata"].get("fields_json"):
            continue
        fields = json.loads(r["metadata"]["fields_json"])
        if fields.get("speaker") != "Ella":
            continue
        assert fields["cues"] == "" and fields["human_emotion"] == "" and fields["reaction_valence"] is None
        assert not any(row["human"]["cues"] in r["text"] for row in run["trace"])
        assert not any(row["percept"]["cues"] in r["text"] for row in run["trace"])
    for call in read_jsonl(run_dir / "llm_calls.jsonl"):
        if call["stage"] in ("appraisal", "action"):
            assert not any(row["percept"]["cues"] in json.dumps(call.get("messages")) for row in run["trace"])
    assert all(row["step"]["perception"] is None and row["step"]["emotion"] is None for row in run["trace"])


def test_replay_reproduces_the_run_exactly(recorded, tmp_path):
    log = recorded / "llm_calls.jsonl"
    replayed = run_experiment(RunConfig(robot="caleb", scenarios=["I", "II"], arm=False, runs_dir=str(tmp_path),
                                        backend="replay", replay_log=str(log)))
    a, b = load_run(recorded), load_run(replayed)
    assert canonical(a["trace"]) == canonical(b["trace"])
    assert canonical(a["metrics"]["scenarios"]) == canonical(b["metrics"]["scenarios"])
    assert [r["result"] for r in a["reflections"]] == [r["result"] for r in b["reflections"]]


def test_no_memory_ablation_has_no_store(tmp_path):
    run_dir = fake_run(tmp_path, ablation="no_memory", scenarios=["IV"])
    run = load_run(run_dir)
    assert not (run_dir / "memory").exists()
    step = run["trace"][0]["step"]
    assert step["switches"]["memory"] is False and step["retrieved"] == [] and step["episode_id"] is None
    assert run["trace"][0]["judgement"]["internal"]["facts_retrieved"] is None  # n/a: no store, not "0 retrieved"
    assert run["reflections"][0]["result"] == [] and run["reflections"][0]["llm_calls"] == 0


def test_users_own_scenario_file_runs_without_code_change(tmp_path):
    run_dir = fake_run(tmp_path, scenario_file=str(DATA_DIR / "scenarios" / "lab_demo.yaml"), scenarios=[])
    run = load_run(run_dir)
    assert [t["scenario_id"] for t in run["trace"]] == ["rehearsal", "demo_day"]
    assert run["trace"][0]["percept"]["speaker"] == "Sam"
    retrieved = " ".join(r["text"] for r in run["trace"][0]["step"]["retrieved"])
    assert "demo crashed" in retrieved  # the inline seed memories were loaded
    assert (run_dir / "seed_memories.yaml").is_file()


def test_bad_settings_name_the_allowed_values(tmp_path):
    with pytest.raises(ValueError, match="allowed: none or any '\\+'-combination of no_memory, no_emotion"):
        parse_ablation("no_memory+no_feelings")
    assert parse_ablation("no_emotion+no_memory") == ("no_memory", "no_emotion")
    with pytest.raises(ValueError, match="allowed: I, II, III, IV"):
        fake_run(tmp_path, scenarios=["V"])
    with pytest.raises(ValueError, match="unknown personality 'zed'; available: Adam, Bella, Caleb"):
        fake_run(tmp_path, robot="zed")
    with pytest.raises(ValueError, match="unknown run settings \\['robt'\\]"):
        RunConfig.from_dict({"robt": "caleb"})
    with pytest.raises(FileNotFoundError, match="replay log"):
        run_experiment(RunConfig(backend="replay", replay_log=str(tmp_path / "none.jsonl"), runs_dir=str(tmp_path)))


def test_rerun_clears_a_broken_folder_but_refuses_a_foreign_one(tmp_path):
    target = tmp_path / "mine"
    target.mkdir()
    (target / "notes.txt").write_text("not a run")
    with pytest.raises(FileExistsError, match="not a run folder"):
        fake_run(tmp_path, scenarios=["I"], run_dir=str(target))
    assert (target / "notes.txt").is_file()  # nothing lost
    broken = tmp_path / "broken"
    broken.mkdir()
    (broken / "trace.jsonl").write_text("{}\n")
    run_dir = fake_run(tmp_path, scenarios=["I"], run_dir=str(broken))
    assert len(read_jsonl(run_dir / "trace.jsonl")) == 1


def test_arm_executes_every_chosen_action(tmp_path):
    run_dir = fake_run(tmp_path, scenarios=["III"], arm=True)
    row = load_run(run_dir)["trace"][0]
    assert row["arm"]["action"] == row["step"]["action"]["name"]
    assert isinstance(row["arm"]["success"], bool) and row["arm"]["duration_s"] > 0
    assert load_run(run_dir)["metrics"]["scenarios"]["III"]["arm_success"] == row["arm"]["success"]


def test_run_differences_allow_float_noise_only():
    """A recording from another CPU may differ in the last digits of a float, nothing else."""
    ours = [{"step": {"retrieved": [{"id": "a", "score": 4.215876142}], "speech": "Hi."}, "latency_s": 1.0}]
    theirs = [{"step": {"retrieved": [{"id": "a", "score": 4.215876279}], "speech": "Hi."}, "latency_s": 9.0}]
    assert run_differences(ours, theirs) == []
    assert run_differences(ours, theirs, tolerance=(0.0, 0.0)) == ["$[0].step.retrieved[0].score: 4.215876142 != "
                                                                   "4.215876279"]
    theirs[0]["step"]["retrieved"][0]["score"] = 4.23
    assert run_differences(ours, theirs) == ["$[0].step.retrieved[0].score: 4.215876142 != 4.23"]
    # a value stored at 4 decimals flips by one unit of its last place across a rounding boundary, not more
    assert run_differences([{"score": 3.5312}], [{"score": 3.5311}]) == []
    assert run_differences([{"score": 3.53}], [{"score": 3.5301}]) == []
    assert run_differences([{"score": 3.5312}], [{"score": 3.531}]) == ["$[0].score: 3.5312 != 3.531"]
    assert run_differences([{"score": 0.5}], [{"score": 0.4}]) == ["$[0].score: 0.5 != 0.4"]
    assert run_differences([{"score": 3.5312}], [{"score": 3.5311}], tolerance=(0.0, 0.0)) != []
    theirs[0]["step"]["retrieved"][0].update(score=4.215876142, id="b")
    assert run_differences(ours, theirs) == ["$[0].step.retrieved[0].id: 'a' != 'b'"]
    assert run_differences([1, (2, 3.0)], [1, (2, 3.0), 4]) == ["$: 2 items != 3"]
    assert run_differences({"n": 2}, {"n": 3}) == ["$.n: 2 != 3"]
    assert run_differences({"ok": True}, {"ok": 1}) == ["$.ok: True != 1"]
    with pytest.raises(ValueError, match="tolerance"):
        run_differences(ours, theirs, tolerance=(-1e-6, 0.0))


RECORDED = sorted(p.parent for p in (DATA_DIR / "recorded").glob("*/llm_calls.jsonl")
                  if (p.parent / "trace.jsonl").is_file())


def _replay_recorded(recorded: str, runs_dir: str) -> str:
    """Replay one recorded run into ``runs_dir`` (a top-level function, so a process pool can run it)."""
    recorded = Path(recorded)
    cfg = json.loads((recorded / "config.json").read_text())
    return str(run_experiment(RunConfig(robot=cfg["robot"], ablation=cfg["ablation"], seed=cfg["seed"],
                                        scenarios=cfg["scenarios"], arm=cfg["arm"], backend="replay",
                                        replay_log=str(recorded / "llm_calls.jsonl"), runs_dir=runs_dir)))


@pytest.mark.slow
@pytest.mark.skipif(not RECORDED, reason="no recorded sweep in data/recorded yet "
                                         "(python -m robochar.experiments --record-to data/recorded)")
def test_every_recorded_run_replays_exactly(tmp_path):
    """Every recorded embedded-model run replays to the identical trace (every stage, Ella and the arm included)
    and regenerates its metrics.json, reflections and Ella's reactions exactly."""
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    from robochar.experiments.sweep import auto_workers

    # spawn: a forked child of this process (onnxruntime, chromadb and llama.cpp threads running) can deadlock
    with ProcessPoolExecutor(max_workers=auto_workers(len(RECORDED)),
                             mp_context=multiprocessing.get_context("spawn")) as pool:
        replayed = list(pool.map(_replay_recorded, map(str, RECORDED), [str(tmp_path)] * len(RECORDED)))
    assert len(replayed) == len(RECORDED) >= 15
    for recorded, again in zip(RECORDED, map(Path, replayed)):
        assert again.name.startswith(recorded.name.replace("-local-", "-replay-"))
        # the recording may come from another CPU: floats within CROSS_MACHINE_TOLERANCE, everything else equal
        traces = [read_jsonl(d / "trace.jsonl") for d in (again, recorded)]
        metrics = [{k: v for k, v in json.loads((d / "metrics.json").read_text()).items()
                    if k not in ("run_id", "backend")} for d in (again, recorded)]  # the replay's own names
        reflections = [[(r["day"], r["result"], r["llm_calls"], [c["request_hash"] for c in r["calls"]])
                        for r in read_jsonl(d / "reflections.jsonl")] for d in (again, recorded)]
        for what, pair in (("trace", traces), ("metrics", metrics), ("reflections", reflections)):
            differences = run_differences(*pair)
            assert not differences, (recorded.name, what, differences)


def test_git_info_outside_a_checkout_is_unknown(tmp_path):
    assert git_info(tmp_path) == {"sha": "unknown", "dirty": None}
    info = git_info()
    assert info["sha"] == "unknown" or len(info["sha"]) == 40
    assert info["dirty"] in (True, False)
