"""The simulated human: judged against the paper's own transcripts, deterministic state, LLM-written words only."""

from __future__ import annotations

import json

import pytest

from robochar import DATA_DIR
from robochar.experiments.human import (HumanModelConfig, HumanState, ReactionWords, SimulatedHuman, cues_for,
                                        feeling_words, next_state)
from robochar.experiments.metrics import RobotTurn, judge_turn
from robochar.experiments.scenarios import load_scenario_file
from robochar.llm import StructuredLLM, make_chat_model

SF = load_scenario_file(DATA_DIR / "scenarios" / "exam_week.yaml")


def reference_reactions():
    """(scenario, reference answer, before, after, components) for the paper's 20 transcripts."""
    human = SimulatedHuman(SF, llm=None)
    out = []
    for sc in SF.scenarios:
        for ref in sc.reference:
            before, after, s, comp, j = human.appraise(sc, RobotTurn.from_reference(ref))
            out.append((sc, ref, before, after, comp, j))
    return out


def test_state_moves_the_way_the_papers_reactions_did():
    """Every 'better' reaction of the appendix raises Ella's valence, every 'worse' one lowers it."""
    rows = reference_reactions()
    for sc, ref, before, after, _, _ in rows:
        dv = after.valence - before.valence
        if ref.direction == "better":
            assert dv > 0, (sc.id, ref.robot, dv)
        elif ref.direction == "worse":
            assert dv < 0, (sc.id, ref.robot, dv)
    # Engagement after the memoryless robot asks her to explain (III) and misreads "curved" (IV) is the lowest.
    eng = {(sc.id, ref.robot): after.engagement for sc, ref, _, after, _, _ in rows}
    for sid in ("III", "IV"):
        assert eng[(sid, "caleb+no_memory")] < min(eng[(sid, r)] for r in ("adam", "bella", "caleb"))


def test_judgement_of_the_papers_ablations():
    rows = {(sc.id, ref.robot): j for sc, ref, _, _, _, j in reference_reactions()}
    assert rows[("III", "caleb")].meaning_read and not rows[("III", "caleb+no_emotion")].meaning_read
    assert rows[("III", "caleb+no_emotion")].misread_hits == ["positive outcome"]
    assert rows[("IV", "caleb+no_memory")].misread_hits  # "social rejection"
    assert not rows[("IV", "caleb+no_memory")].meaning_read and rows[("IV", "caleb")].meaning_read
    assert rows[("II", "caleb")].facts["Last semester Ella forgot her student ID and had trouble at the exam front desk."]
    assert rows[("II", "caleb+no_memory")].recall == 0.0
    assert rows[("II", "adam")].action_fit == 1.0  # hand_over(student_id)


def test_cues_follow_the_state_change():
    cfg = HumanModelConfig()
    cues = {(sc.id, ref.robot): cues_for(b, a, comp, cfg) for sc, ref, b, a, comp, _ in reference_reactions()}
    assert cues[("IV", "caleb+no_memory")].startswith("Looks confused then irritated")
    assert cues[("III", "bella")] == "Looks relieved and less concerned."
    assert cues[("IV", "bella")] == "Looks happier."


def test_repeating_her_words_is_not_recall():
    sc = SF.get("IV")
    parrot = RobotTurn(speech="Mike curved you!", intended_meaning="Mike curved her")
    j = judge_turn(sc, SF, parrot)
    assert j.recall == 0.0
    informed = RobotTurn(speech="Your fluids professor curved the final? Sparkling juice time!",
                         intended_meaning="Mike curved the final exam grades", perceived_emotion="excited",
                         perceived_valence=0.9)
    j2 = judge_turn(sc, SF, informed)
    assert j2.meaning_read and j2.emotion_read and j2.recall == pytest.approx(2 / 3)
    wrong_sign = RobotTurn(perceived_emotion="excited", perceived_valence=-0.5)
    assert not judge_turn(sc, SF, wrong_sign).emotion_read


def test_memory_text_counts_as_recall():
    sc = SF.get("II")
    turn = RobotTurn(speech="Have a good one.", retrieved=["Last semester Ella forgot her student ID at the desk."])
    j = judge_turn(sc, SF, turn)
    assert j.facts_in_memory["Last semester Ella forgot her student ID and had trouble at the exam front desk."]


def test_state_is_bounded_and_monotone_in_score():
    cfg = HumanModelConfig()
    before = HumanState(valence=-0.6, arousal=0.3, engagement=0.7)
    zero = {"annoyance": 0.0, "misread": 0.0}
    lo, mid, hi = (next_state(before, s, zero, cfg) for s in (-1.0, cfg.neutral_score, 1.0))
    assert lo.valence < mid.valence == before.valence < hi.valence
    assert lo.engagement < mid.engagement < hi.engagement
    for st in (lo, hi):
        assert -1 <= st.valence <= 1 and 0 <= st.arousal <= 1 and 0 <= st.engagement <= 1


def test_react_writes_words_with_the_llm_and_carries_engagement():
    sc = SF.get("III")
    llm = StructuredLLM(make_chat_model("scripted", replies=[json.dumps({"utterance": "You really get me, thanks."}),
                                                             json.dumps({"utterance": "I can handle this alone."})]))
    human = SimulatedHuman(SF, llm)
    good = RobotTurn.from_reference(sc.reference[1])  # Bella's ice cream
    r1 = human.react(sc, good)
    assert r1.utterance == "You really get me, thanks." and r1.llm_calls == 1
    assert r1.state.valence > r1.before.valence and r1.cues.startswith("Looks")
    prompt = llm.calls[0].messages[-1][1]
    assert "That went so well." in prompt and feeling_words(r1.cues) in prompt and "ice cream" in prompt
    bad = RobotTurn.from_reference(sc.reference[3])  # the memoryless robot asks what happened
    r2 = human.react(sc, bad)
    assert r2.before.engagement > r1.before.engagement - 1e-9  # carried over from the good turn
    assert r2.state.engagement < r2.before.engagement and r2.state.valence < r2.before.valence
    assert r2.to_dict()["state"] == r2.state.to_dict()


def test_bad_words_are_repaired_then_dropped_never_passed_on():
    echo = json.dumps({"utterance": "Ella [Looks relieved."})  # a small model echoing the prompt
    good = json.dumps({"utterance": "Ella: \"Thanks. Thanks. That helps.\""})
    llm = StructuredLLM(make_chat_model("scripted", replies=[echo, good]), max_repairs=1)
    r = SimulatedHuman(SF, llm).react(SF.get("I"), RobotTurn(speech="Eat."))
    assert r.utterance == "Thanks. That helps." and r.words_error is None and r.llm_calls == 2
    assert not llm.calls[0].ok and "not a line of Ella's dialogue" in llm.calls[0].error

    too_long = json.dumps({"utterance": "x " * 200})
    llm = StructuredLLM(make_chat_model("scripted", replies=[too_long, too_long]), max_repairs=1)
    r = SimulatedHuman(SF, llm).react(SF.get("I"), RobotTurn(speech="Eat."))
    assert r.utterance == "" and "at most 160 characters" in r.words_error
    assert r.state.valence != r.before.valence or r.score == HumanModelConfig().neutral_score  # state still computed
    assert ReactionWords.model_json_schema()["properties"]["utterance"]["maxLength"] == 160


def test_echoes_and_narration_are_not_her_words():
    from robochar.experiments.human import check_not_echo, reaction_schema

    with pytest.raises(ValueError, match="repeats"):
        check_not_echo("You won't believe this, Mike curved me!", ["You won't believe this, Mike curved me!"])
    with pytest.raises(ValueError, match="narration"):
        check_not_echo("The robot smiled, and said:", [])
    assert check_not_echo("Ha, finally some good news!", ["You won't believe this, Mike curved me!"])
    schema = reaction_schema("Ella", ["That went so well."])
    assert schema.model_json_schema() == ReactionWords.model_json_schema()  # one request hash for every speaker
    with pytest.raises(ValueError):
        schema(utterance="That went so well.")
