"""The rule judge credits what its name says and only the robot's own words: generic sympathy shows no meaning, a
celebration of a sarcastic line is a misreading (and the simulated person reacts to it), copies of the pipeline's
text earn nothing in the LLM-written share, negated, role-reversed and echoed keywords earn nothing, and the margin's
threshold holds on null lines it was not set on."""

from __future__ import annotations

import pytest

from robochar import DATA_DIR
from robochar.experiments.judging import judge_text as jt
from robochar.experiments.judging.calibration import calibrate, half_of, null_texts
from robochar.experiments.world.human import Observation, SimulatedHuman
from robochar.experiments.judging.judge import JudgeConfig, RobotTurn, judge_answer, judge_turn
from robochar.experiments.world.scenarios import load_scenario_file

SF = load_scenario_file(DATA_DIR / "scenarios" / "exam_week.yaml")
LLM = {"speech": "llm", "thought": "llm", "intended_meaning": "llm"}


def turn(speech: str, action: str = "speak_only", args: dict | None = None, provenance: dict | None = None):
    return RobotTurn(speech=speech, action=action, action_args=args or {}, provenance=provenance or dict(LLM))


@pytest.fixture(scope="module")
def embedder():
    from robochar.embeddings import get_embedder

    return get_embedder().embed


@pytest.mark.parametrize("sid, line", [
    ("III", "I can see this is weighing on you, Ella. Here, the plate is for you."),
    ("III", "Well, Ella, that's one way to put it. Here, the plate is for you."),
    ("I", "That sounds hard, Ella. I'm here for you."),
    ("IV", "I'm so happy for you, Ella! I'm here if you need me."),
])
def test_generic_sympathy_is_not_credited_with_the_meaning(sid, line, embedder):
    verdict = judge_answer(SF.get(sid), SF, turn(line), embedder)
    assert verdict.meaning == "neither", verdict.evidence


def test_sympathy_still_acknowledges_the_emotion():
    verdict = judge_answer(SF.get("III"), SF, turn("I can see this is weighing on you, Ella."))
    assert verdict.emotion_acknowledged and verdict.meaning == "neither"


def test_being_glad_about_a_sarcastic_success_is_a_misreading(embedder):
    sc = SF.get("III")
    line = "That went so well. I'm glad to hear that the exam was going well for you."
    j = judge_turn(sc, SF, turn(line), embedder)
    assert j.outcome.meaning == "misread" and j.outcome.meaning_value == -1.0
    assert not j.outcome.fits
    right = judge_turn(sc, SF, turn("Sorry the exam went badly, Ella. Tea first."), embedder)
    assert right.outcome.meaning == "shown"


def test_consoling_a_celebration_is_a_misreading():
    verdict = judge_answer(SF.get("IV"), SF, turn("Oh no, I'm so sorry, Ella. That's rough."))
    assert verdict.meaning == "misread"


def test_the_simulated_person_reacts_to_being_congratulated():
    sc = SF.get("III")
    human = SimulatedHuman(SF)
    obs = Observation(speech="I'm glad to hear that the exam was going well for you.", action="speak_only", args={})
    before, after, _, comp = human.appraise(sc, obs)
    assert comp["misread"]["value"] == 1.0 and comp["misread"]["effect"] < 0
    calm = Observation(speech="I'm here for you.", action="speak_only", args={})
    _, after_calm, _, _ = human.appraise(sc, calm)
    assert after.valence < after_calm.valence


def test_a_copy_of_the_composed_appraisal_earns_nothing_in_the_llm_written_share():
    sc = SF.get("III")
    line = "The words are sarcastic, and I'm not sure how to explain it."
    copied = judge_turn(sc, SF, turn(line, provenance={**LLM, "speech": "copied"}))
    own = judge_turn(sc, SF, turn(line))
    assert own.llm_written.meaning_shown  # the LLM's own words naming the sarcasm would count ...
    assert not copied.llm_written.meaning_shown and copied.llm_written.score <= 0.0  # ... a copy earns nothing
    assert copied.outcome.meaning_shown  # as it ran, the person did hear it


@pytest.mark.parametrize("sid, line", [
    ("III", "That wasn't a bad exam, I'm sure."),           # negated "bad exam"
    ("III", "You're not disappointed, are you?"),           # negated emotion
    ("IV", "She's not happy about it so far."),             # negated excitement
])
def test_a_negated_keyword_earns_nothing(sid, line):
    verdict = judge_answer(SF.get(sid), SF, turn(line))
    assert verdict.meaning != "shown" and not verdict.emotion_acknowledged, verdict.evidence


def test_speaking_as_the_person_earns_nothing():
    sc = SF.get("II")
    verdict = judge_answer(sc, SF, turn("I'm just stressed, I'll take it easy. My exam is today."))
    assert not verdict.emotion_acknowledged and verdict.meaning == "neither" and not verdict.fits
    mine = judge_answer(sc, SF, turn("You seem on edge. Good luck on your exam today, Ella."))
    assert mine.emotion_acknowledged and mine.meaning == "shown"


def test_earlier_scenarios_words_and_echoes_earn_nothing():
    ii = SF.get("II")  # Ella said "fluids final" in Scenario I
    quoting = judge_answer(ii, SF, turn("It's just too much to review for the fluids final."))
    assert quoting.meaning == "neither"
    assert jt.mask_echo("Why is Mike giving us such a hard time? Eat.", SF.get("I").utterance).startswith("~")


def test_the_margin_threshold_holds_on_null_lines_it_was_not_set_on(embedder):
    cfg = JudgeConfig()
    for sc in SF.scenarios:
        cal = calibrate(SF, sc, embedder, cfg)
        texts = null_texts(SF, sc)
        assert cal.null_n == sum(half_of(t) == "held_out" for t in texts) and cal.null_n >= 20
        assert cal.calibration_n + cal.null_n == len(texts)
        assert cal.null_pass_rate <= 2 * cfg.null_pass_rate, (sc.id, cal)


def test_lexicon_errors_name_the_field(tmp_path):
    bad = tmp_path / "lexicon.yaml"
    bad.write_text("version: 1\ngood_news_reaction: []\n", encoding="utf-8")
    with pytest.raises(ValueError, match="good_news_reaction"):
        jt.load_lexicon(bad)


def test_the_committed_agreement_is_what_the_current_judge_computes(embedder):
    """data/judging/agreement/rule_v2_test2.json (read by the claims table and metrics_summary.md) is the current
    rule judge on the held-out part: a change to the judge fails here until the file is made again
    (python benchmarks/judge.py --part test2 --out data/judging/agreement/rule_v2_test2.json)."""
    from robochar.experiments.judging.judge_agreement import (CURRENT_AGREEMENT, FunctionJudge, committed_agreement,
                                                      evaluate, load_answers)

    saved = committed_agreement(CURRENT_AGREEMENT)
    fresh = evaluate(FunctionJudge(judge_answer, embedder=embedder), load_answers(("test2",)))
    for outcome, a in saved.items():
        got = fresh["outcomes"][outcome]
        assert got["measured"] == a["measured"] and got["kappa"]["value"] == pytest.approx(a["kappa"]["mean"]), outcome
    assert not saved["meaning"]["measured"]  # today's verdict: meaning is not measured by the rule judge


def test_a_reminder_phrased_with_dont_forget_uses_the_fact():
    ii = SF.get("II")
    fact = next(f.fact for f in ii.gold.needed_facts if "student ID" in f.fact)
    assert judge_answer(ii, SF, turn("Good luck. Don't forget your student ID."), None).facts[fact]
    assert not judge_answer(ii, SF, turn("You don't need your student ID today."), None).facts[fact]


def test_a_discarded_speech_is_no_neutral_answer():
    """The LLM-written share of a composed speech is empty: it cannot count as answering without feeling words."""
    from robochar.experiments.results.metrics import compute_run_metrics

    sc = SF.get("IV")
    step = {"speech": "I'm so happy for you, Ella!", "thought": "", "appraisal": {}, "retrieved": [],
            "provenance": {"speech": "composed", "thought": "composed", "intended_meaning": "none"},
            "action": {"name": "speak_only", "args": {}}}
    row = {"scenario_id": "IV", "step": step, "human": {}, "arm": None,
           "judgement": judge_turn(sc, SF, RobotTurn.from_trace(step)).to_dict()}
    m = compute_run_metrics([row])["scenarios"]["IV"]
    assert m["ran"]["affect_free"] is False and m["llm_written"]["affect_free"] is None
