"""The lead switch (issue 37 item 1): ``CharacterConfig.lead``, ``ROBOCHAR_LEAD``, the run, the sweep and adaptation
CLIs, the lab bench and the notebooks' parameters cells; the trace and the run's config record which lead ran.

Pipeline turns use the scripted backend (a Character) or :class:`test_experiments.SchemaChatModel` (a whole run, as
tests/test_sweep.py does); no embedded model, no arm.
"""

from __future__ import annotations

import json
from pathlib import Path

import jupytext
import pytest
from test_character import appraisal_reply, percept, scripted
from test_experiments import SchemaChatModel

from robochar import PROJECT_ROOT
from robochar.character import LEADS, Character, CharacterConfig
from robochar.experiments import RunConfig, SweepConfig, canonical, grid, load_run, run_experiment
from robochar.experiments.__main__ import LEADS as CLI_LEADS
from robochar.experiments.__main__ import main as sweep_main
from robochar.experiments.adaptation import AdaptationConfig
from robochar.experiments.adaptation import main as adaptation_main
from robochar.experiments.running.run import recorded_lead
from robochar.experiments.sweep import notebook_parameters
from robochar.lab import LabConfig, LabSession

ALLOWED = "must be one of llm, structure, auto; got 'boss'"
THOUGHT = "I detect frustration in her flat tone."


@pytest.fixture(autouse=True)
def no_lead_in_the_environment(monkeypatch):
    monkeypatch.delenv("ROBOCHAR_LEAD", raising=False)


def action_reply(lead: str) -> str:
    """The action reply of a turn: the LLM is asked for speech only when it leads."""
    reply = {"thought": THOUGHT, "action": {"name": "slide_plate", "object": "ice_cream_bowl"}}
    if lead == "llm":
        reply["speech"] = "For emergency mood repairs."
    return json.dumps(reply)


def character(bella, lead_asked: str = "auto", lead_replies: str = "llm") -> Character:
    llm = scripted(appraisal_reply(), action_reply(lead_replies))
    return Character(bella, llm, config=CharacterConfig(memory=False, lead=lead_asked), seed=1)


def fake_run(tmp: Path, **kw) -> Path:
    """A quick run (one scenario, no memory, no arm, no embedder) answered from each request's schema."""
    cfg = RunConfig(**{"robot": "caleb", "ablation": "no_memory", "scenarios": ["I"], "arm": False,
                       "judge_embeddings": False, "runs_dir": str(tmp), "backend": "scripted", **kw})
    return run_experiment(cfg, chat=SchemaChatModel())


# ------------------------------------------------------------------------------------------------ the character
def test_robochar_lead_makes_a_scripted_character_llm_led_and_the_trace_says_so(bella, monkeypatch):
    assert character(bella).lead == "structure"  # auto on the scripted backend, no ROBOCHAR_LEAD
    monkeypatch.setenv("ROBOCHAR_LEAD", "llm")
    ch = character(bella)
    assert ch.lead == "llm"
    trace = ch.step(percept())
    assert trace.lead == "llm" and trace.to_dict()["lead"] == "llm"
    assert trace.speech == "For emergency mood repairs." and trace.provenance["speech"] == "llm"


def test_an_explicit_lead_overrides_robochar_lead(bella, monkeypatch):
    monkeypatch.setenv("ROBOCHAR_LEAD", "llm")
    ch = character(bella, lead_asked="structure", lead_replies="structure")
    assert ch.lead == "structure"
    trace = ch.step(percept())
    assert trace.lead == "structure" and trace.to_dict()["lead"] == "structure"
    assert trace.provenance["speech"] == "composed"  # the speech generator's line; the LLM was not asked


def test_the_cli_values_are_the_characters():
    assert set(CLI_LEADS) == set(LEADS) == {"llm", "structure", "auto"}


# ------------------------------------------------------------------------------------------------ the run
def test_a_bad_lead_is_refused_naming_the_field_and_the_values():
    with pytest.raises(ValueError, match=f"RunConfig: field 'lead' {ALLOWED}"):
        RunConfig(lead="boss")
    with pytest.raises(ValueError, match=f"RunConfig: field 'lead' {ALLOWED}"):
        RunConfig.from_dict({"robot": "adam", "lead": "boss"})
    with pytest.raises(ValueError, match=f"SweepConfig: field 'lead' {ALLOWED}"):
        SweepConfig(lead="boss")
    with pytest.raises(ValueError, match=f"LabConfig: field 'lead' {ALLOWED}"):
        LabConfig(lead="boss")
    with pytest.raises(ValueError, match=f"AdaptationConfig: field 'lead' {ALLOWED}"):
        AdaptationConfig(lead="boss")


def test_the_run_id_names_a_lead_other_than_auto():
    base = dict(robot="adam", backend="openai", model="gpt-4o-mini", scenarios=["I"])
    assert RunConfig(**base).run_id() == "exam_week-adam-none-openai_gpt-4o-mini-s0-I"  # unchanged
    assert RunConfig(**base, lead="llm").run_id() == "exam_week-adam-none-openai_gpt-4o-mini-s0-I-lead_llm"
    assert RunConfig(robot="caleb", lead="structure").run_id() == "exam_week-caleb-none-local-s0-lead_structure"
    # a replay of a run with a lead looks for that run's recording
    replay = RunConfig(robot="caleb", backend="replay", lead="llm")
    assert replay.resolved_replay_log().parent.name == "exam_week-caleb-none-local-s0-lead_llm"
    adaptation = AdaptationConfig(days=3)
    assert adaptation.run_id() == "adaptation-mara-full-local-s0-d3"
    assert AdaptationConfig(days=3, lead="llm").run_id() == "adaptation-mara-full-local-s0-d3-lead_llm"


def test_the_run_records_the_lead_that_ran_and_the_one_asked_for(tmp_path, monkeypatch):
    auto = load_run(fake_run(tmp_path / "auto"))
    assert auto["dir"].name == "exam_week-caleb-no_memory-scripted-s0-I"
    assert (auto["config"]["lead"], auto["config"]["lead_requested"], auto["config"]["lead_from"]) == \
        ("structure", "auto", "backend")
    assert [t["step"]["lead"] for t in auto["trace"]] == ["structure"]
    monkeypatch.setenv("ROBOCHAR_LEAD", "llm")
    env = load_run(fake_run(tmp_path / "env"))
    assert env["dir"].name == auto["dir"].name  # auto: no suffix, whatever ROBOCHAR_LEAD says
    assert (env["config"]["lead"], env["config"]["lead_requested"], env["config"]["lead_from"]) == \
        ("llm", "auto", "ROBOCHAR_LEAD")
    assert [t["step"]["lead"] for t in env["trace"]] == ["llm"]
    explicit = load_run(fake_run(tmp_path / "explicit", lead="structure"))
    assert explicit["dir"].name == "exam_week-caleb-no_memory-scripted-s0-I-lead_structure"
    assert (explicit["config"]["lead"], explicit["config"]["lead_requested"]) == ("structure", "structure")
    assert [t["step"]["lead"] for t in explicit["trace"]] == ["structure"]


def test_a_replay_takes_the_recorded_runs_lead(tmp_path):
    recorded = fake_run(tmp_path / "recorded", lead="llm")
    assert recorded.name.endswith("-lead_llm") and recorded_lead(recorded / "llm_calls.jsonl") == "llm"
    replayed = run_experiment(RunConfig(robot="caleb", ablation="no_memory", scenarios=["I"], arm=False,
                                        judge_embeddings=False, runs_dir=str(tmp_path / "runs"), backend="replay",
                                        replay_log=str(recorded / "llm_calls.jsonl")))
    a, b = load_run(recorded), load_run(replayed)
    assert (b["config"]["lead"], b["config"]["lead_requested"], b["config"]["lead_from"]) == \
        ("llm", "auto", "recorded run")
    assert canonical(a["trace"]) == canonical(b["trace"])  # the same prompts: every reply found, the same turns
    # a recording that names no lead (made before it was recorded): auto resolves for the replay backend
    old = tmp_path / "old"
    old.mkdir()
    (old / "config.json").write_text(json.dumps({"robot": "caleb"}))
    assert recorded_lead(old / "llm_calls.jsonl") is None and recorded_lead(tmp_path / "none" / "x.jsonl") is None


# ------------------------------------------------------------------------------------------------ the sweep CLI
def test_the_sweep_cli_passes_the_lead_to_every_run_and_shows_it(tmp_path, capsys):
    cfg = SweepConfig(robots=["adam", "bella"], seeds=[0], backends=["local", "replay"], runs_dir=str(tmp_path),
                      lead="llm")
    runs = grid(cfg)
    assert {r.lead for r in runs} == {"llm"} and all(r.run_dir.endswith("-lead_llm") for r in runs)
    assert notebook_parameters(runs[0])["lead"] == "llm"
    assert sweep_main(["--robots", "adam", "--seeds", "0", "--runs-dir", str(tmp_path), "--lead", "structure",
                       "--dry-run"]) == 0
    out = capsys.readouterr().out
    assert "lead structure" in out and "exam_week-adam-none-local-s0-lead_structure  (lead structure)" in out
    assert sweep_main(["--robots", "adam", "--seeds", "0", "--runs-dir", str(tmp_path), "--dry-run"]) == 0
    assert "exam_week-adam-none-local-s0  (lead structure)" in capsys.readouterr().out  # auto on the local backend


def test_the_sweep_cli_refuses_a_bad_lead(tmp_path, capsys, monkeypatch):
    with pytest.raises(SystemExit) as exit_:
        sweep_main(["--lead", "boss", "--dry-run", "--runs-dir", str(tmp_path)])
    assert exit_.value.code == 2
    err = capsys.readouterr().err
    assert "--lead: invalid choice: 'boss'" in err and "'llm', 'structure', 'auto'" in err
    monkeypatch.setenv("ROBOCHAR_LEAD", "boss")
    assert sweep_main(["--dry-run", "--runs-dir", str(tmp_path)]) == 2
    assert "ROBOCHAR_LEAD must be one of llm, structure, auto; got 'boss'" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exit_:
        adaptation_main(["--lead", "boss"])
    assert exit_.value.code == 2 and "--lead: invalid choice: 'boss'" in capsys.readouterr().err


# ------------------------------------------------------------------------------------------------ the lab bench
def test_the_lab_session_runs_and_shows_its_lead(tmp_path, monkeypatch):
    monkeypatch.setenv("ROBOCHAR_LEAD", "llm")
    s = LabSession(LabConfig(robot="bella", backend="scripted", arm=False, meshcat=False, ablation="no_memory",
                             runs_dir=str(tmp_path), run_id="lab-lead", seed=1, lead="structure",
                             scripted_replies=[appraisal_reply(), action_reply("structure")]))
    assert s.lead == "structure" and s.character.lead == "structure"
    config = json.loads((tmp_path / "lab-lead" / "config.json").read_text())
    assert (config["lead"], config["lead_requested"]) == ("structure", "structure")
    view = s.turn("That went so well.", "Looks concerned and speaks in a dry and flat voice.")
    assert view.lead == "structure" and dict(view.lines())["lead"].startswith("structure")
    assert view.provenance["speech"] == "composed"
    from robochar.lab.report import session_metrics

    assert session_metrics(s)["lead"] == "structure"
    s.close()
    auto = LabSession(LabConfig(robot="bella", backend="scripted", arm=False, meshcat=False, ablation="no_memory",
                                runs_dir=str(tmp_path), run_id="lab-auto", scripted_replies=["{}"]))
    assert auto.lead == "llm"  # auto: ROBOCHAR_LEAD
    auto.close()


# ------------------------------------------------------------------------------------------------ the notebooks
@pytest.mark.parametrize("name, call", [("02_interaction", "RunConfig("), ("05_talk_to_a_robot", "LabConfig(")])
def test_the_notebooks_parameters_cell_has_the_lead_and_passes_it(name, call):
    nb = jupytext.read(PROJECT_ROOT / "notebooks" / f"{name}.py")
    (params,) = [c.source for c in nb.cells if "parameters" in c.metadata.get("tags", [])]
    assert 'lead = "auto"' in params
    (built,) = [c.source for c in nb.cells if call in c.source]
    assert "lead=lead" in built
