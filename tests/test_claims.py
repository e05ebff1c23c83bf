"""The claims table: the verdict rule, and claims that come out as holds, fails or inconclusive from the robots'
observable answers (hand-written runs through the same trace -> metrics path)."""

from __future__ import annotations

import pytest

from robochar import DATA_DIR
from robochar.experiments.results.claims import claims_markdown, evaluate_claims, verdict
from robochar.experiments.results.metrics import RobotTurn, compute_run_metrics, judge_turn
from robochar.experiments.world.scenarios import load_scenario_file

SF = load_scenario_file(DATA_DIR / "scenarios" / "exam_week.yaml")
LLM = {"speech": "llm", "thought": "llm", "intended_meaning": "llm"}
READ = "Sounds like the exam went badly. I'm sorry. Ice cream first."
CELEBRATE = "Great news, congratulations! Let's celebrate."


def ci(mean, lo, hi, n):
    return {"mean": mean, "lo": lo, "hi": hi, "n": n}


def test_verdict_rule():
    assert verdict(ci(1, 1, 1, 3), ci(0, 0, 0, 3)) == "holds"
    assert verdict(ci(0, 0, 0, 3), ci(0, 0, 0, 3)) == "fails"  # A no more often than B
    assert verdict(ci(0.2, 0, 0.4, 3), ci(0.9, 0.7, 1, 3)) == "fails"
    assert verdict(ci(0.7, 0.3, 1, 3), ci(0.3, 0, 0.6, 3)) == "inconclusive"  # intervals overlap
    assert verdict(ci(1, 1, 1, 1), ci(0, 0, 0, 3)) == "inconclusive"  # n < 2
    assert verdict(ci(0, 0, 0, 3), ci(-1, -1, -1, 3)) == "holds"  # saying nothing beats a misreading


def fake_run(robot: str, ablation: str, seed: int, speech_iii: str, action: str = "slide_plate") -> dict:
    rows = []
    for sid in ("III",):
        sc = SF.get(sid)
        step = {"speech": speech_iii, "thought": "", "provenance": dict(LLM),
                "switches": {"memory": True, "emotion": ablation != "no_emotion", "personality": True},
                "appraisal": {}, "action": {"name": action, "args": {"object": "ice_cream_bowl"}}, "retrieved": []}
        rows.append({"scenario_id": sid, "step": step, "human": {}, "arm": None,
                     "judgement": judge_turn(sc, SF, RobotTurn.from_trace(step)).to_dict()})
    cfg = {"run_id": f"{robot}-{ablation}-s{seed}", "robot": robot, "ablation": ablation,
           "ablations": [] if ablation == "none" else [ablation], "backend": "scripted", "seed": seed,
           "profile": {"name": robot.capitalize()}, "scenario_file": str(SF.path)}
    return {"config": cfg, "trace": rows, "metrics": compute_run_metrics(rows, identity=cfg)}


def sarcasm_row(rows, variant="ran"):
    return next(r for r in rows if r["claim"] == "sarcasm" and r["variant"] == variant)


@pytest.mark.parametrize("full, ablated, expected", [(READ, CELEBRATE, "holds"), (CELEBRATE, READ, "fails")])
def test_sarcasm_claim_follows_the_speech(full, ablated, expected):
    runs = [fake_run(r, "none", s, full) for r in ("adam", "bella", "caleb") for s in (0, 1, 2)]
    runs += [fake_run("caleb", "no_emotion", s, ablated) for s in (0, 1, 2)]
    rows = evaluate_claims(runs)
    row = sarcasm_row(rows)  # the paper's comparison: Caleb against Caleb without emotion, same seeds
    assert row["verdict"] == expected and row["a"]["n"] == 3 and row["b"]["n"] == 3
    pooled = next(r for r in rows if r["claim"] == "sarcasm_pooled" and r["variant"] == "ran")
    assert pooled["verdict"] == expected and pooled["a"]["n"] == 9 and pooled["b"]["n"] == 3
    assert sarcasm_row(rows, "structure_only")["verdict"] == "inconclusive"  # not traced: n = 0
    md = claims_markdown(rows, agreement={"meaning": {"kappa": {"mean": 0.5, "lo": 0.4, "hi": 0.6, "n": 80},
                                                      "measured": False}})
    assert "**" + expected + "**" in md and "n=9" in md
    assert "not measured by this judge" in md  # a claim whose judge outcome misses the bar says so


def test_one_seed_is_inconclusive_and_personality_actions_need_seeds():
    runs = [fake_run("caleb", "none", 0, READ), fake_run("caleb", "no_emotion", 0, CELEBRATE)]
    assert sarcasm_row(evaluate_claims(runs))["verdict"] == "inconclusive"
    # Adam's turns are not Caleb's: the primary comparison ignores them
    others = [fake_run("adam", "none", s, READ) for s in (0, 1, 2)] + \
             [fake_run("caleb", "no_emotion", s, CELEBRATE) for s in (0, 1, 2)]
    assert sarcasm_row(evaluate_claims(others))["a"]["n"] == 0
    same = [fake_run(r, "none", s, READ) for r in ("adam", "bella") for s in (0, 1)]
    row = next(r for r in evaluate_claims(same) if r["claim"] == "personality_actions" and r["variant"] == "ran")
    assert row["verdict"] == "fails" and row["a"]["mean"] == 0.0  # the same action for both personalities
    differ = [fake_run("adam", "none", s, READ, "serve_dish") for s in (0, 1)] + \
             [fake_run("bella", "none", s, READ) for s in (0, 1)]
    row = next(r for r in evaluate_claims(differ) if r["claim"] == "personality_actions" and r["variant"] == "ran")
    assert row["verdict"] == "holds" and row["a"]["n"] == 2 and row["b"]["n"] == 2


def test_a_claim_on_an_unmeasured_outcome_is_reported_without_numbers():
    runs = [fake_run("caleb", "none", s, READ) for s in (0, 1, 2)]
    runs += [fake_run("caleb", "no_emotion", s, CELEBRATE) for s in (0, 1, 2)]
    agreement = {"meaning": {"kappa": {"mean": 0.59, "lo": 0.46, "hi": 0.71, "n": 160}, "measured": False},
                 "facts": {"kappa": {"mean": 0.89, "lo": 0.82, "hi": 0.94, "n": 160}, "measured": True}}
    rows = evaluate_claims(runs, agreement=agreement)
    row = sarcasm_row(rows)
    assert row["verdict"] == "not measured by this judge" and row["rule_verdict"] == "holds"
    sid = next(r for r in rows if r["claim"] == "student_id" and r["variant"] == "ran")
    assert sid["verdict"] != "not measured by this judge"  # facts reach the bar
    md = claims_markdown(rows, agreement=agreement)
    line = next(x for x in md.splitlines() if "That went so well" in x and "| Caleb |" in x)
    assert "not measured by this judge" in line and "A 1.00" not in line


def test_the_summary_withholds_unmeasured_metrics():
    import pandas as pd

    from robochar.experiments.results.stats import summarise, summary_markdown

    frame = pd.DataFrame([{"label": "Caleb", "backend": "local", "ran.meaning_value": 1.0, "ran.facts_used": 0.5},
                          {"label": "Caleb", "backend": "local", "ran.meaning_value": 0.0, "ran.facts_used": 1.0}])
    agreement = {"meaning": {"kappa": {"mean": 0.59, "lo": 0.46, "hi": 0.71, "n": 160}, "measured": False},
                 "facts": {"kappa": {"mean": 0.89, "lo": 0.82, "hi": 0.94, "n": 160}, "measured": True}}
    md = summary_markdown(summarise(frame), agreement=agreement)
    meaning = next(x for x in md.splitlines() if "| meaning_value |" in x)
    facts = next(x for x in md.splitlines() if "| facts_used |" in x)
    assert "not measured by this judge" in meaning and "0.50 [" not in meaning
    assert "0.75" in facts
