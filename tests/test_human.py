"""The simulated person: her state moves only with what she observes, her prompt has no verdicts, her words are her
own (echoes rejected, a composed line marked as composed), her word lists are not copied from the paper's answers,
and her agreement with the paper's 20 reactions is measured and printed (not tuned to)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from robochar import DATA_DIR
from robochar.experiments.world.human import (HumanModelConfig, HumanState, Observation, ReactionWords, SimulatedHuman,
                                        UTTERANCE_DESCRIPTION, check_not_echo, cues_for, feeling_words, next_state,
                                        reaction_schema, reference_agreement)
from robochar.experiments.world.human_words import compose_words
from robochar.experiments.world.scenarios import find_keywords, load_scenario_file
from robochar.llm import StructuredLLM, make_chat_model

SF = load_scenario_file(DATA_DIR / "scenarios" / "exam_week.yaml")
SCENARIO_FILES = sorted((DATA_DIR / "scenarios").glob("*.yaml"))


def scripted(*replies, max_repairs=1):
    return StructuredLLM(make_chat_model("scripted", replies=[json.dumps({"utterance": r}) for r in replies]),
                         max_repairs=max_repairs)


def step(speech="", action="speak_only", args=None, **hidden):
    """A trace step as run.py passes it, with hidden parts the person must not use."""
    return {"speech": speech, "action": {"name": action, "args": args or {}}, **hidden}


@pytest.mark.parametrize("path", SCENARIO_FILES, ids=lambda p: p.stem)
def test_word_lists_are_not_copied_from_the_papers_answers(path):
    sf = load_scenario_file(path)
    answers = [" ".join([r.speech, r.thought, r.action_text, r.reaction, r.reaction_cues])
               for sc in sf.scenarios for r in sc.reference]
    lists = {"human.helpful": sf.human.helpful, "human.annoying": sf.human.annoying}
    for sc in sf.scenarios:
        lists.update({f"{sc.id}.helpful": sc.human.helpful, f"{sc.id}.annoying": sc.human.annoying,
                      f"{sc.id}.misread": sc.human.misread})
    copied = {name: hits for name, words in lists.items() if (hits := [w for w in words
                                                                        if any(find_keywords(a, [w]) for a in answers)])}
    assert not copied, f"entries that occur in the paper's reference answers: {copied}"
    if path.stem == "exam_week":
        assert len(answers) == 20 and sum(map(len, lists.values())) > 20


def test_agreement_with_the_papers_reactions_is_measured():
    """The paper's 20 answers fed as robot turns: how often her valence moves the paper's way (reported only)."""
    result = reference_agreement(SF)
    assert result["n"] == 20 and {i["paper"] for i in result["items"]} == {"better", "same", "worse"}
    assert result["agree"] == sum(i["paper"] == i["model"] for i in result["items"])
    lo, hi = result["interval"]
    assert lo <= result["rate"] <= hi and result["rate"] == pytest.approx(result["agree"] / 20)
    assert sum(sum(row.values()) for row in result["confusion"].values()) == 20
    print(f"\nsimulated person vs the paper's 20 reactions: {result['agree']}/20 = {result['rate']:.2f} "
          f"(95% Wilson {lo:.2f}-{hi:.2f}); confusion paper->model {result['confusion']}")
    for i in result["items"]:
        print(f"  {i['scenario']:>3} {i['robot']:<17} paper {i['paper']:<6} model {i['model']:<6} dv {i['dv']:+.3f}")


def test_state_depends_only_on_what_she_observes():
    """The robot's mind (appraisal, perceived emotion, memories, thought) and any judgement change nothing."""
    sc = SF.get("III")
    seen = step("You don't have to say anything. Ice cream first.", "slide_plate", {"object": "ice_cream_bowl"})
    rich = {**seen, "thought": "She is sarcastic; the exam went badly.", "retrieved": [{"text": "exam today"}],
            "appraisal": {"intended_meaning": "sarcasm: the exam went badly", "human_emotion": "disappointed"},
            "perception": {"emotion": "disappointed"}, "judgement": {"meaning_read": True}}
    a = SimulatedHuman(SF).appraise(sc, Observation.from_trace(seen))
    b = SimulatedHuman(SF).appraise(sc, Observation.from_trace(rich))
    assert a == b
    # ... while what she does observe moves her: the same words without the ice cream, or with the arm failing.
    plain = SimulatedHuman(SF).appraise(sc, Observation.from_trace(step(seen["speech"])))
    failed = SimulatedHuman(SF).appraise(sc, Observation.from_trace(seen, {"success": False}))
    assert plain[1].valence < a[1].valence and failed[1].valence < a[1].valence
    assert failed[3]["arm_failed"]["effect"] < 0 and a[3]["liked"]["observed"] == ["ice cream"]


def test_observations_against_her_needs():
    person = SimulatedHuman(SF)
    # II: the student ID she needs, handed or named, against a line that ignores it.
    handed = person.appraise(SF.get("II"), Observation(action="hand_over", args={"object": "student_id"}))
    named = person.appraise(SF.get("II"), Observation("Take your student ID with you."))
    ignored = person.appraise(SF.get("II"), Observation("Take care."))
    assert handed[3]["needed"]["value"] == named[3]["needed"]["value"] == 1.0 and ignored[3]["needed"]["value"] == 0
    assert handed[1].valence > ignored[1].valence and named[1].valence > ignored[1].valence
    # IV: good news met with sympathy is a misreading she can hear (words and tone).
    misread = person.appraise(SF.get("IV"), Observation("Oh, I'm so sorry. He turned you down?"))
    cheer = person.appraise(SF.get("IV"), Observation("Congratulations, you earned it!", "dance",
                                                      {"style": "victory_twirl"}))
    assert misread[3]["misread"]["value"] == 1.0 and misread[1].valence < misread[0].valence < cheer[1].valence
    clash = person.appraise(SF.get("IV"), Observation("That is terrible and awful, you must feel horrible."))
    assert clash[3]["tone_clash"]["value"] == 1.0
    assert cues_for(misread[0], misread[1], {k: v["value"] for k, v in misread[3].items()},
                    HumanModelConfig()).startswith("Looks confused then irritated")
    # Talked about, not to: a status message is impersonal; talking to her is not.
    status = person.appraise(SF.get("I"), Observation("Request logged. Processing the query."))
    talk = person.appraise(SF.get("I"), Observation("That sounds exhausting, Ella."))
    assert status[3]["personal"]["value"] == 0 and status[3]["annoyance"]["value"] > 0
    assert talk[3]["personal"]["value"] == 1 and talk[1].valence > status[1].valence


def test_prompt_has_her_situation_and_observations_but_no_verdicts():
    sc = SF.get("III")
    llm = scripted("Thanks. I needed that.")
    obs = Observation("You don't have to talk. Ice cream first.", "slide_plate", {"object": "ice_cream_bowl"})
    r = SimulatedHuman(SF, llm).react(sc, obs)
    assert r.utterance == "Thanks. I needed that." and r.utterance_provenance == "llm" and r.llm_calls == 1
    system, prompt = (text for _, text in llm.calls[0].messages)
    assert "That went so well." in prompt and obs.speech in prompt and "ice cream bowl" in prompt
    assert "Slide a plate or bowl across the counter" in prompt and feeling_words(r.cues) in prompt
    for verdict in ("really meant", "missed", "remembered", "misunderstood", "just what you needed", "robotic",
                    "valence", "engagement", "score", "judge"):
        assert verdict not in (system + prompt).lower(), verdict
    assert f"{r.state.valence:+.1f}" not in prompt


def test_echoes_of_the_robot_or_the_prompt_are_rejected_then_a_line_is_composed():
    sc = SF.get("I")
    obs = Observation("Dinner is ready, Ella. Eat something first.", "serve_dish", {"object": "plate"})
    llm = scripted(obs.speech, UTTERANCE_DESCRIPTION.split(",")[0] + ", one or two short sentences.")
    r = SimulatedHuman(SF, llm, HumanModelConfig(repair_echoes=True)).react(sc, obs)
    assert [c.ok for c in llm.calls] == [False, False] and "repeats" in llm.calls[0].error
    assert "not her own words" in llm.calls[1].error
    assert r.utterance_provenance == "composed" and r.utterance and r.words_error
    # by default an echo is not re-asked (re-asking the embedded model never gave her own words): one call
    once = scripted(obs.speech, "Thanks, I will.")
    default = SimulatedHuman(SF, once).react(sc, obs)
    assert [c.ok for c in once.calls] == [False] and default.utterance_provenance == "composed"
    assert default.utterance == r.utterance and default.state == r.state and "repeats" in default.words_error
    assert r.utterance in {compose_words(k) for k in ("better_down", "same_down", "worse", "annoyed", "misread")}
    assert r.to_dict()["utterance_provenance"] == "composed"
    # her state stands whatever became of her words
    assert r.state == SimulatedHuman(SF).appraise(sc, obs)[1]


@pytest.mark.parametrize("text", [
    "What the simulated person says next, one or two short sentences.",
    "What the person says next, in her own voice.",
    "Say your next line: one or two short, casual sentences",
    "You feel relieved and less concerned.",
])
def test_schema_and_prompt_lines_are_not_her_words(text):
    prompt = "You feel relieved and less concerned.\nYou say:"
    with pytest.raises(ValueError):
        reaction_schema("Ella", ["It's just too much."], prompt=prompt)(utterance=text)
    assert reaction_schema("Ella", [], prompt=prompt)(utterance="Okay, I'll eat. Thanks.").utterance


def test_structure_only_person_writes_no_words_and_carries_her_own_engagement():
    person = SimulatedHuman(SF, None)
    bad = person.react(SF.get("III"), Observation.from_reference(SF.get("III").reference[3]))
    again = person.react(SF.get("IV"), Observation())
    assert bad.llm_calls == 0 and bad.utterance_provenance == "composed"
    assert again.before.engagement < HumanModelConfig().engagement_carryover * SF.human.engagement \
        + (1 - HumanModelConfig().engagement_carryover) * SF.human.engagement + 1e-9
    assert set(bad.state_dict()) == {"before", "state", "score", "components"}


def test_bad_words_are_repaired_then_composed_never_passed_on():
    echo = "Ella [Looks relieved."  # a small model echoing the prompt
    good = "Ella: \"Thanks. Thanks. That helps.\""
    r = SimulatedHuman(SF, scripted(echo, good), HumanModelConfig(repair_echoes=True)).react(
        SF.get("I"), Observation("Eat, Ella."))
    assert r.utterance == "Thanks. That helps." and r.words_error is None and r.utterance_provenance == "llm"
    raw = StructuredLLM(make_chat_model("scripted", replies=["{not json", json.dumps({"utterance": good})]),
                        max_repairs=1)
    r = SimulatedHuman(SF, raw).react(SF.get("I"), Observation("Eat, Ella."))
    assert r.utterance == "Thanks. That helps." and r.llm_calls == 2  # a reply that is not JSON is re-asked
    r = SimulatedHuman(SF, scripted("x " * 200, "x " * 200)).react(SF.get("I"), Observation("Eat."))
    assert r.utterance_provenance == "composed" and "at most 160 characters" in r.words_error
    assert ReactionWords.model_json_schema()["properties"]["utterance"]["maxLength"] == 160


def test_echoes_and_narration_are_not_her_words():
    with pytest.raises(ValueError, match="repeats"):
        check_not_echo("You won't believe this, Mike curved me!", ["You won't believe this, Mike curved me!"])
    with pytest.raises(ValueError, match="narration"):
        check_not_echo("The robot smiled, and said:", [])
    assert check_not_echo("Ha, finally some good news!", ["You won't believe this, Mike curved me!"])
    schema = reaction_schema("Ella", ["That went so well."])
    assert schema.model_json_schema() == ReactionWords.model_json_schema()  # one request hash for every speaker


def test_state_is_bounded_and_monotone_in_score():
    cfg = HumanModelConfig()
    before = HumanState(valence=-0.6, arousal=0.3, engagement=0.7)
    lo, mid, hi = (next_state(before, s, {}, cfg) for s in (-1.0, cfg.neutral_score, 1.0))
    assert lo.valence < mid.valence == before.valence < hi.valence
    assert lo.engagement < mid.engagement < hi.engagement
    for st in (lo, hi):
        assert -1 <= st.valence <= 1 and 0 <= st.arousal <= 1 and 0 <= st.engagement <= 1


def test_the_person_imports_nothing_of_the_judge():
    """The person never calls or sees the judge (metrics): she reads the robot's speech with the careful reading of
    ``world.reading``, which the rule judge uses too, and imports nothing of ``judging`` or ``results``."""
    import ast

    for name in ("human.py", "human_state.py", "human_words.py", "reading.py"):
        tree = ast.parse((Path(__file__).parents[1] / "robochar" / "experiments" / "world" / name).read_text())
        imported = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
        imported |= {f"{n.module}.{a.name}" for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module
                     for a in n.names}
        imported |= {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
        assert not any(w in m for m in imported if m for w in ("metrics", "judg", "results")), (name, imported)
