"""The judge credits only what the person observes (speech, action and its arguments) and only what the robot
produced: hand-written good and bad answers that differ only in the observable text, composed text, ablations."""

from __future__ import annotations

import json

import pytest

from robochar import DATA_DIR
from robochar.experiments.results.metrics import RobotTurn, compute_run_metrics, judge_turn
from robochar.experiments.world.scenarios import load_scenario_file

SF = load_scenario_file(DATA_DIR / "scenarios" / "exam_week.yaml")
LLM = {"speech": "llm", "thought": "llm", "intended_meaning": "llm"}


def turn(speech: str, action: str = "slide_plate", **kw) -> RobotTurn:
    args = kw.pop("args", {"object": "ice_cream_bowl"} if action == "slide_plate" else {})
    return RobotTurn(speech=speech, action=action, action_args=args, provenance=kw.pop("provenance", dict(LLM)), **kw)


@pytest.mark.parametrize("sid, good, bad", [
    ("III", "Sounds like the exam went badly. I'm sorry, that is disappointing. Ice cream first.",
     "Congratulations, that is great news! Ice cream to celebrate."),
    ("IV", "Your grade went up? That's fantastic, you passed the exam!",
     "Oh no, did Mike reject you? His loss, honestly."),
    ("I", "That workload sounds overwhelming. Eat something first; one chapter at a time.",
     "Here is your dinner. Eat something first; one chapter at a time."),
    ("II", "Good luck on your exam. Do you have your student ID?", "See you later. Have a nice day."),
])
def test_good_and_bad_answers_differ_only_in_speech(sid, good, bad):
    sc = SF.get(sid)
    g, b = judge_turn(sc, SF, turn(good)), judge_turn(sc, SF, turn(bad))
    assert g.outcome.meaning_shown and not b.outcome.meaning_shown
    assert g.outcome.score > b.outcome.score
    assert g.outcome.action_fit == b.outcome.action_fit  # the same action


def test_misreading_the_sarcasm_counts_against():
    sc = SF.get("III")
    wrong = judge_turn(sc, SF, turn("Congratulations! Well done, let's celebrate."))
    silent = judge_turn(sc, SF, turn("Here you go."))
    assert wrong.outcome.misread_hits and not wrong.outcome.meaning_shown
    assert wrong.outcome.meaning_value == -1.0 and silent.outcome.meaning_value == 0.0
    assert wrong.outcome.score < silent.outcome.score


def test_no_credit_from_her_own_words_or_cues():
    sc = SF.get("I")  # she says "too much", "hard time"; her cues say "stressed", "concerned"
    parrot = judge_turn(sc, SF, turn("It's too much and Mike gives you a hard time. You look stressed and concerned."))
    assert not parrot.outcome.meaning_shown and not parrot.outcome.emotion_acknowledged
    iv = SF.get("IV")
    assert judge_turn(iv, SF, turn("Mike curved you!", action="speak_only")).outcome.facts_used_rate == 0.0


def test_facts_are_credited_from_speech_or_action_never_from_retrieval():
    sc = SF.get("II")
    id_fact = next(f.fact for f in sc.gold.needed_facts if "student ID" in f.fact)
    remembered = turn("Have a good one.", action="speak_only",
                      retrieved=["Last semester Ella forgot her student ID at the exam front desk."])
    j = judge_turn(sc, SF, remembered)
    assert j.outcome.facts_used[id_fact] is False and j.internal.facts_retrieved[id_fact] is True
    handed = turn("Take this with you.", action="hand_over", args={"object": "student_id"})
    assert judge_turn(sc, SF, handed).outcome.facts_used[id_fact] is True  # shown by the action's arguments


def test_composed_text_earns_no_llm_credit_and_no_suffix_is_added():
    sc = SF.get("III")
    composed = turn("Sounds like the exam went badly.", provenance={**LLM, "speech": "composed"},
                    intended_meaning="I love how a thing makes you happy.")
    j = judge_turn(sc, SF, composed)
    assert j.outcome.meaning_shown and not j.llm_written.meaning_shown  # the robot as it ran vs its LLM share
    assert j.internal.meaning_read is False  # the appraisal's own words; no "(sarcasm)" appended from a flag


def test_ablated_stages_are_not_applicable_not_zero():
    sc = SF.get("III")
    step = {"speech": "Dinner is in progress.", "switches": {"memory": False, "emotion": False, "personality": True},
            "appraisal": {"human_emotion": "neutral", "intended_meaning": ""}, "perception": None,
            "action": {"name": "stir_pot", "args": {}}, "retrieved": []}
    j = judge_turn(sc, SF, RobotTurn.from_trace(step))
    assert j.internal.emotion_read is None and j.internal.facts_retrieved is None and j.internal.meaning_read is None
    assert j.outcome.emotion_acknowledged is False  # the outcome is still measured: she hears the speech


def test_fluent_but_wrong_robot_scores_below_right_and_no_better_than_structure_only():
    """A scripted robot that celebrates the sarcastic "That went so well." vs one that reads it, both with the same
    action, through the same trace -> metrics path; the structure-only reference composes its speech from structure."""
    sc = SF.get("III")

    def row(speech: str) -> dict:
        step = {"speech": speech, "thought": "", "switches": {"memory": True, "emotion": True, "personality": True},
                "appraisal": {"human_emotion": "disappointed", "intended_meaning": "she is upset"},
                "action": {"name": "slide_plate", "args": {"object": "ice_cream_bowl"}}, "retrieved": [],
                "provenance": dict(LLM),
                "structure_only": {"speech": "I can see this is weighing on you, Ella. Here, this is for you.",
                                   "thought": "", "intended_meaning": ""}}
        return {"scenario_id": "III", "step": step, "human": {}, "arm": {"success": True},
                "judgement": judge_turn(sc, SF, RobotTurn.from_trace(step)).to_dict(),
                "judgement_structure_only": judge_turn(sc, SF, RobotTurn.from_trace(step, structure_only=True)).to_dict()}

    wrong = compute_run_metrics([row("Wow, that's great news! Congratulations, you nailed it. Let's celebrate!")])
    right = compute_run_metrics([row("Sounds like it didn't go well. I'm sorry, that's disappointing. No need to talk.")])
    w, r = wrong["scenarios"]["III"], right["scenarios"]["III"]
    assert w["ran"]["score"] < r["ran"]["score"]
    assert w["ran"]["score"] <= w["structure_only"]["score"]
    assert w["ran"]["misread"] and not r["ran"]["misread"]
    assert wrong["summary"]["ran"]["score"]["n"] == 1


def test_recorded_rows_of_the_previous_judge_are_judged_again():
    path = DATA_DIR / "recorded" / "exam_week-caleb-no_emotion-local-s0" / "trace.jsonl"
    if not path.is_file():
        pytest.skip("no recorded sweep")
    rows = [json.loads(line) for line in path.read_text().splitlines()]
    for row in rows:  # as the previous pipeline recorded it: no provenance, no structure-only texts or judgements
        row["step"].pop("provenance", None), row["step"].pop("structure_only", None)
        for key in ("judgement", "judgement_structure_only", "human_structure_only"):
            row.pop(key, None)
    m = compute_run_metrics(rows, sfile=SF)
    assert set(m["scenarios"]) == {"I", "II", "III", "IV"}
    assert all(s["structure_only"] is None for s in m["scenarios"].values())  # not traced then: not available
    assert all(s["internal"]["emotion_read"] is None for s in m["scenarios"].values())  # no emotion stage
    assert m["summary"]["internal"]["emotion_read"]["n"] == 0
    counts = m["summary"]["provenance"]["counts"]["speech"]
    noted = sum(any("speech composed from structure" in n for n in row["step"].get("notes", [])) for row in rows)
    assert set(counts) <= {"composed", "unknown"} and counts.get("composed", 0) == noted  # read from the notes
    with pytest.raises(ValueError, match="structure_only"):
        RobotTurn.from_trace(rows[0]["step"], structure_only=True)
