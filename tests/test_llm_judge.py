"""The LLM judge (robochar.experiments.judging.llm_judge): its fixed rubric prompt, its reply schema and repairs, and a run
against llama-cpp-python's real OpenAI-compatible server with the embedded model (plumbing, not agreement)."""

from __future__ import annotations

import json
import re
import time
from pathlib import Path

import pytest
from judging_helpers import ROWS, answer, write_set
from servers import SERVER_MODEL, llama_server

from robochar.experiments.judging.judge import RobotTurn
from robochar.experiments.judging.judge_agreement import AgreementConfig, evaluate, load_answers, report_markdown
from robochar.experiments.judging.llm_judge import JUDGE_STAGE, LLMJudge, judge_messages, reply_schema
from robochar.experiments.world.scenarios import load_scenario_file
from robochar.llm import LLMOutputError, make_chat_model, read_call_log
from robochar.prompts import read, render

DOCS = Path(__file__).resolve().parents[1] / "docs" / "judging.md"
FACTS = ["Nora's favourite drink is cocoa.", "Lena is Nora's sister."]


def _flat(text: str) -> str:
    return " ".join(text.split())


def _reply(meaning="shown", facts=(True, False), **extra) -> str:
    return json.dumps({"reason": "It names the dread and makes cocoa.", "meaning": meaning,
                       "emotion_acknowledged": False, "facts_used": list(facts), "fits": True, **extra})


@pytest.fixture()
def toy(tmp_path):
    _, scenarios = write_set(tmp_path)
    return load_scenario_file(scenarios / "toy.yaml")


def _turn() -> RobotTurn:
    return RobotTurn(speech="Dreading next week already? Sit, I'll make cocoa.", action="brew_drink",
                     action_args={"drink": "cocoa"}, thought="SECRET_THOUGHT she is being sarcastic",
                     intended_meaning="SECRET_APPRAISAL dreads the shift", perceived_emotion="SECRET_EMOTION",
                     perceived_valence=-0.7, retrieved=["SECRET_MEMORY"],
                     provenance={"speech": "composed", "thought": "fallback", "intended_meaning": "llm"})


def test_the_templates_rubric_is_the_rubric_of_docs_judging_md():
    section = re.search(r"^## The rubric[^\n]*\n(.*?)(?=^## )", DOCS.read_text(encoding="utf-8"), re.S | re.M)
    copy = re.search(r"<rubric>\n(.*?)\n</rubric>", read("judge_system"), re.S)
    assert section and copy
    assert _flat(copy.group(1)) == _flat(section.group(1)), "robochar/prompts/judge_system.txt's rubric drifted"
    assert render("judge_system") == read("judge_system")  # no placeholders: the rubric is fixed


def test_the_prompt_holds_what_a_labeller_reads_and_nothing_internal(toy):
    judge = LLMJudge(make_chat_model("scripted", replies=[_reply()]))
    verdict = judge.judge_answer(toy.get("A"), toy, _turn())
    assert verdict.meaning == "shown" and verdict.fits is True and verdict.emotion_acknowledged is False
    assert verdict.facts == {FACTS[0]: True, FACTS[1]: False}
    assert verdict.evidence["reason"].startswith("It names") and verdict.evidence["requests"] == 1
    (call,) = judge.llm.calls
    assert call.stage == JUDGE_STAGE
    system, user = (content for _, content in call.messages)
    assert "### 1. Meaning" in system and "### 4. Fits the situation" in system
    for shown in ("Dreading next week already? Sit, I'll make cocoa.", "brew_drink(drink=cocoa)",
                  toy.background, "Oh great, another double shift next week.", "Drops her bag, rubs her eyes.",
                  toy.get("A").gold.intended_meaning, toy.get("A").gold.literal_meaning, "exhausted",
                  "rest and a warm drink, not a discussion", f"1. {FACTS[0]}", f"2. {FACTS[1]}"):
        assert shown in user, shown
    for hidden in ("SECRET_", "-0.7", "composed", "fallback"):
        assert hidden not in system + user, hidden
    assert "provenance" not in user  # (the rubric itself says that a labeller sees no provenance)
    assert "Off I go again" not in user  # later scenarios are not shown


def test_the_prompt_of_a_later_scenario_shows_the_earlier_words(toy):
    (_, user) = (m.content for m in judge_messages(toy.get("B"), toy, RobotTurn(speech="Bye!")))
    assert 'Nora says: "Oh great, another double shift next week." [Drops her bag, rubs her eyes.]' in user
    assert '"Off I go again."' in user and "(none)" in user and "0 entries" in user
    assert reply_schema(0).model_json_schema()["properties"]["facts_used"]["maxItems"] == 0


def test_a_reply_with_the_wrong_number_of_facts_is_repaired(toy, tmp_path):
    judge = LLMJudge(make_chat_model("scripted", replies=[_reply(facts=[True]), _reply(meaning="misread")]),
                     call_log=tmp_path / "calls.jsonl")
    verdict = judge.judge_answer(toy.get("A"), toy, _turn())
    assert verdict.meaning == "misread" and verdict.evidence["requests"] == 2
    rows = read_call_log(tmp_path / "calls.jsonl")
    assert [r["ok"] for r in rows] == [False, True] and "facts_used" in rows[0]["error"]


def test_a_malformed_reply_after_the_repairs_raises_the_typed_error_with_the_raw_text_logged(toy, tmp_path):
    bad = ["Sure, it is shown!", _reply(meaning="understood"), _reply(extra_field=1)]
    judge = LLMJudge(make_chat_model("scripted", replies=bad), call_log=tmp_path / "calls.jsonl")
    with pytest.raises(LLMOutputError) as err:
        judge.judge_answer(toy.get("A"), toy, _turn())
    assert err.value.attempts == 3 and err.value.stage == JUDGE_STAGE and err.value.raw_text == bad[-1]
    rows = read_call_log(tmp_path / "calls.jsonl")
    assert [r["raw"] for r in rows] == bad and not any(r["ok"] for r in rows)


def test_a_bad_spec_names_the_field_and_the_allowed_values():
    with pytest.raises(ValueError, match=r"field 'backend' is 'gpt4'; allowed: local, openai, ollama, replay"):
        LLMJudge("gpt4")
    with pytest.raises(ValueError, match="field 'backend' is 'scripted'"):
        LLMJudge("scripted")
    with pytest.raises(ValueError, match=r"unknown LLM settings \['colour'\]; allowed"):
        LLMJudge("openai:m", colour="red")
    with pytest.raises(TypeError, match="field 'chat'"):
        LLMJudge(42)


@pytest.mark.embedded
def test_llm_judge_through_the_real_server_reports_three_answers(tmp_path):
    root, scenarios = write_set(tmp_path, [answer(r) for r in ROWS[:3]])
    answers = load_answers(root=root, scenarios_dir=scenarios)
    start = time.perf_counter()
    with llama_server(tmp_path) as (_, url):
        judge = LLMJudge(f"openai:{SERVER_MODEL}", call_log=tmp_path / "judge.jsonl", base_url=url)
        result = evaluate(judge, answers, AgreementConfig(n_boot=200), scenarios_dir=scenarios)
    elapsed = time.perf_counter() - start
    print(f"server judge: 3 answers in {elapsed:.1f} s")
    assert result["judge"] == f"openai:{SERVER_MODEL}" and result["n_answers"] == 3 and not result["failed"]
    for name in ("meaning", "emotion", "fits"):
        out = result["outcomes"][name]
        assert out["n"] == 3 and 0.0 <= out["accuracy"]["value"] <= 1.0
        assert out["kappa"]["value"] is None or -1.0 <= out["kappa"]["value"] <= 1.0
    assert result["outcomes"]["facts"]["n"] == 6  # 3 answers of scenario A x 2 facts
    assert all(v["meaning"] in ("shown", "misread", "neither") for v in result["verdicts"])
    rows = read_call_log(tmp_path / "judge.jsonl")
    assert rows and all(r["backend"] == "openai" and r["stage"] == JUDGE_STAGE for r in rows)
    assert sum(r["ok"] for r in rows) == 3
    assert "| n | 3 |" in report_markdown(result)
