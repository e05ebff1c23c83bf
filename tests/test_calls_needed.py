"""``calls="needed"`` (issue 38 item 6): with the structure leading, a turn skips the LLM calls whose answer the
structure already fixes (the appraisal; the action call when one action is offered), and the month's person is not
asked for her words on a turn she makes a remark. ``calls="all"`` (the default) asks as before, and so does a robot the
LLM leads. Scripted LLM, the real grounder and embedder, the real person; no embedded model."""

from __future__ import annotations

import json
from types import SimpleNamespace

import numpy as np
import pytest
from test_character import action_reply, appraisal_reply, percept, scripted
from test_grounding import birthday_percept, reply

from robochar.character import CALLS, Character, CharacterConfig
from robochar.experiments.adaptation import AdaptationConfig, random_action
from robochar.experiments.judging.adaptation_metrics import call_costs, cost_line
from robochar.experiments.world.adaptation_person import (AdaptationPerson, day_scenario_file, load_person,
                                                          load_templates)
from robochar.experiments.world.human import Observation
from robochar.experiments.world.scenarios import load_scenario_file
from robochar.llm import StructuredLLM, make_chat_model
from robochar.personality import load_personality
from robochar.trace import ACTION_PROVENANCES, PROVENANCES, StepTrace

COCOA = "Could you make me a cocoa?"


@pytest.fixture(autouse=True)
def no_lead_in_the_environment(monkeypatch):
    monkeypatch.delenv("ROBOCHAR_LEAD", raising=False)


@pytest.fixture(scope="module")
def birthday():
    return load_scenario_file("data/scenarios/birthday.yaml")


def stages(llm) -> list[str]:
    return [c.stage for c in llm.calls]


def robot(birthday, perception, llm, calls: str, lead: str = "structure") -> Character:
    return Character(load_personality("Caleb"), llm, config=CharacterConfig(memory=False, lead=lead, calls=calls),
                     action_space=birthday.action_space(), perception=perception, seed=0)


def test_the_default_is_all_and_a_bad_value_is_refused_naming_the_field():
    assert CharacterConfig().calls == "all" and CALLS == ("all", "needed")
    assert AdaptationConfig().calls == "all" and "calls" not in AdaptationConfig().run_id()
    with pytest.raises(ValueError, match=r"CharacterConfig: field 'calls' must be one of all, needed; got 'some'"):
        CharacterConfig(calls="some")
    with pytest.raises(ValueError, match=r"AdaptationConfig: field 'calls' must be one of all, needed; got 'x'"):
        AdaptationConfig(calls="x")
    assert AdaptationConfig(calls="needed").run_id().endswith("-calls_needed")


def test_needed_with_one_offer_asks_nothing_and_still_acts_speaks_and_thinks(birthday, perception):
    llm = scripted(appraisal_reply("neutral"), reply("brew_drink", drink="cocoa"), max_repairs=0)  # if asked
    t = robot(birthday, perception, llm, "needed").step(birthday_percept(birthday, COCOA))
    assert stages(llm) == [] and t.llm_calls == []
    assert [c[0] for c in t.action_candidates] == ["brew_drink"]
    assert t.action.name == "brew_drink" and t.action.args == {"drink": "cocoa"}  # grounding's arguments
    assert t.grounding["followed_request"] is True
    assert t.speech and t.thought and t.lead == "structure"
    assert t.provenance == {"speech": "composed", "thought": "composed", "intended_meaning": "fallback",
                            "action": "first_offer"}
    assert set(t.provenance.values()) <= set(PROVENANCES) | set(ACTION_PROVENANCES)
    assert t.thought == t.structure_only["thought"] and t.speech == t.structure_only["speech"]
    assert t.appraisal.source == "fallback" and t.appraisal.intended_meaning
    notes = " | ".join(t.notes)
    assert "appraisal LLM call skipped (calls=needed)" in notes
    assert "action LLM call skipped (calls=needed): brew_drink is the only action offered" in notes
    assert "invalid" not in notes and "thought composed from structure" not in notes
    again = StepTrace.from_dict(json.loads(json.dumps(t.to_dict())))
    assert again.to_dict() == t.to_dict()


def test_needed_with_several_offers_asks_the_action_only(perception, bella):
    llm = scripted(action_reply(speech=""))
    ch = Character(bella, llm, config=CharacterConfig(memory=False, lead="structure", calls="needed"),
                   perception=perception, seed=1)
    t = ch.step(percept())
    assert len(t.action_candidates) > 1 and stages(llm) == ["action"]
    assert t.action.name == "slide_plate" and t.provenance["action"] in ("llm", "first_offer")
    assert t.provenance["thought"] == "llm" and t.provenance["speech"] == "composed"
    assert any("appraisal LLM call skipped" in n for n in t.notes)
    assert not any("action LLM call skipped" in n for n in t.notes)
    # the action call is shown the structure's appraisal (perception's reading), as when the appraisal falls back
    assert t.appraisal.source == "fallback" and t.appraisal.summary() in llm.calls[0].messages[-1][1]


@pytest.mark.parametrize("layout", ["separate", "continuation"])
def test_needed_in_the_older_layouts_sends_the_action_prompt_a_fallen_back_appraisal_sends(bella, perception, layout):
    llm = scripted(action_reply(speech=""))
    cfg = CharacterConfig(memory=False, lead="structure", calls="needed", action_prompt=layout)
    t = Character(bella, llm, config=cfg, perception=perception, seed=1).step(percept())
    assert stages(llm) == ["action"] and t.action.name == "slide_plate"
    roles = [role for role, _ in llm.calls[0].messages]
    assert roles == ["system", "human"]  # no appraisal exchange to continue: the separate layout


def test_all_asks_as_before(birthday, perception):
    llm = scripted(appraisal_reply("neutral"), reply("brew_drink", drink="cocoa"), max_repairs=0)
    t = robot(birthday, perception, llm, "all").step(birthday_percept(birthday, COCOA))
    assert stages(llm) == ["appraisal", "action"] and t.appraisal.source == "llm"
    assert t.action.name == "brew_drink" and t.provenance["action"] == "first_offer"
    assert not any("skipped" in n for n in t.notes)
    # the same turn of a robot built without the setting is the same turn
    same = scripted(appraisal_reply("neutral"), reply("brew_drink", drink="cocoa"), max_repairs=0)
    ch = Character(load_personality("Caleb"), same, config=CharacterConfig(memory=False, lead="structure"),
                   action_space=birthday.action_space(), perception=perception, seed=0)
    u = ch.step(birthday_percept(birthday, COCOA)).to_dict()
    drop = ("llm_calls", "timing")
    assert {k: v for k, v in u.items() if k not in drop} == {k: v for k, v in t.to_dict().items() if k not in drop}


def test_an_llm_that_leads_is_asked_everything_with_needed(birthday, perception):
    answer = {"thought": "She asked for cocoa.", "speech": "Cocoa coming up.",
              "action": {"name": "brew_drink", "drink": "cocoa"}}
    llm = scripted(appraisal_reply("neutral"), json.dumps(answer), max_repairs=0)
    t = robot(birthday, perception, llm, "needed", lead="llm").step(birthday_percept(birthday, COCOA))
    assert stages(llm) == ["appraisal", "action"] and t.lead == "llm" and t.appraisal.source == "llm"
    assert t.provenance["speech"] == "llm" and not any("skipped" in n for n in t.notes)


def test_needed_with_memory_on_a_real_store(birthday, perception, tmp_path):
    from robochar.memory import MemoryStore

    store = MemoryStore(tmp_path / "mem", robot="caleb")
    llm = scripted(appraisal_reply("neutral"), reply("brew_drink", drink="cocoa"))  # if asked
    ch = Character(load_personality("Caleb"), llm, memory=store,
                   config=CharacterConfig(lead="structure", calls="needed"), action_space=birthday.action_space(),
                   perception=perception, seed=0)
    t = ch.step(birthday_percept(birthday, COCOA))
    assert stages(llm) == [] and t.episode_id is not None and t.action.name == "brew_drink"
    ch.observe_reaction(t, "Thanks, lovely.", "Smiles.")
    store.close()


# ------------------------------------------------------------------------------------------------ her words
def words_llm(n: int) -> StructuredLLM:
    replies = [json.dumps({"utterance": "Oh, thank you, that is kind."}) for _ in range(n)]
    return StructuredLLM(make_chat_model("scripted", replies=replies), max_repairs=0)


def her_month(calls: str, speeches: list[str], seed: int = 0, turns: int = 40):
    """Her reactions to ``turns`` synthetic turns (the same actions, each robot's own ``speeches``) and her LLM."""
    templates = load_templates()
    person = load_person("mara", templates[0])
    day = day_scenario_file(person, *templates, day=1, n=4, seed=seed)
    llm = words_llm(turns)
    human = AdaptationPerson(day, llm, seed=seed, remarks_share=person.remarks, calls=calls)
    rng, space, out = np.random.default_rng(5), day.sfile.action_space(), []
    for i in range(turns):
        sc = day.sfile.scenarios[i % len(day.sfile.scenarios)]
        action = random_action(space, day.sfile.percept(sc).scene_objects, rng)
        if i % 3 == 0:  # plenty of drinks, so that there are remarks to make
            action = {"name": "brew_drink", "args": {"drink": ["coffee", "jasmine_tea", "cocoa"][i % 9 // 3]}}
        obs = Observation(speech=speeches[i % len(speeches)], action=action["name"], args=action["args"])
        out.append(human.react(sc, obs))
    return out, llm


def test_with_needed_a_remark_turn_asks_no_words_and_the_draws_stay_the_same():
    needed, llm_needed = her_month("needed", ["Here you go."])
    every, llm_all = her_month("all", ["Here you go."])
    remarks = [r.remark for r in needed]
    assert any(remarks) and not all(remarks)
    # the same remarks on the same turns with either setting: the draws did not move
    assert remarks == [r.remark for r in every]
    assert [r.cues for r in needed] == [r.cues for r in every]
    assert [r.state.to_dict() for r in needed] == [r.state.to_dict() for r in every]
    # with needed: no human_reaction call on a remark turn, one on every other; with all: one every turn
    assert [r.llm_calls for r in needed] == [0 if r.remark else 1 for r in needed]
    assert len(llm_needed.calls) == sum(not r for r in remarks) and len(llm_all.calls) == len(every)
    for r in needed:
        d = r.to_dict()
        if r.remark:
            assert r.utterance_provenance == "composed" and r.utterance.endswith(r.remark)
            assert "calls=needed" in d["words_skipped"] and r.words_error is None
        else:
            assert r.utterance_provenance == "llm" and "words_skipped" not in d
    assert all("words_skipped" not in r.to_dict() for r in every)
    # two robots of the same seed (the same actions, other words): her remarks fall on the same turns
    other, _ = her_month("needed", ["Enjoy!", "There you are, Mara.", "I made this for you."])
    assert [r.remark for r in other] == remarks


def test_the_person_refuses_a_bad_calls_value():
    templates = load_templates()
    day = day_scenario_file(load_person("mara", templates[0]), *templates, day=1, n=3, seed=0)
    with pytest.raises(ValueError, match="AdaptationPerson: field 'calls' must be one of all, needed"):
        AdaptationPerson(day, None, calls="few")


# ------------------------------------------------------------------------------------------------ the month
def test_call_costs_count_calls_and_seconds_per_day_by_stage():
    calls = [SimpleNamespace(stage=s, latency_s=t) for s, t in
             (("action", 2.0), ("action", 1.0), ("human_reaction", 0.5), ("memory_reflect_review", 4.0))]
    cost = call_costs(calls, 2)
    assert cost["llm_calls_per_day"] == 2.0 and cost["llm_seconds_per_day"] == 3.75
    assert cost["llm_calls_per_day_by_stage"] == {"action": 1.0, "human_reaction": 0.5, "memory_reflect_review": 0.5}
    assert cost["llm_seconds_per_day_by_stage"]["action"] == 1.5
    assert "2.0 LLM calls/day (action 1.0," in cost_line({"calls": "needed", **cost})


def test_a_needed_month_records_it_and_asks_fewer_calls(tmp_path):
    """Two days on the structure backend (its robot's LLM answers the first valid value of each schema; her words
    are composed there): with needed no appraisal call is made, and the run says so."""
    from robochar.experiments.adaptation import main

    base = ["--days", "2", "--situations-per-day", "2", "--backend", "structure", "--no-arm", "--people", "mara",
            "--robots", "full", "--seeds", "0", "--runs-dir", str(tmp_path)]
    assert main(base + ["--calls", "needed"]) == 0 and main(base) == 0
    needed = tmp_path / "adaptation-mara-full-structure-s0-d2-calls_needed"
    every = tmp_path / "adaptation-mara-full-structure-s0-d2"
    cfg = json.loads((needed / "config.json").read_text())
    assert cfg["calls"] == "needed" and json.loads((every / "config.json").read_text())["calls"] == "all"
    cost_n = json.loads((needed / "metrics.json").read_text())["cost"]
    cost_a = json.loads((every / "metrics.json").read_text())["cost"]
    assert cost_n["calls"] == "needed" and "appraisal" not in cost_n["llm_calls_per_day_by_stage"]
    assert cost_a["llm_calls_per_day_by_stage"]["appraisal"] == 2.0
    assert cost_n["llm_calls_per_day"] < cost_a["llm_calls_per_day"]
    rows = [json.loads(line) for line in (needed / "trace.jsonl").read_text().splitlines()]
    assert all(any("appraisal LLM call skipped" in n for n in r["step"]["notes"]) for r in rows)
