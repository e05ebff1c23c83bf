"""The character pipeline with a scripted LLM: budget, trace round trip, ablations, validation and fallback,
mood dynamics across turns, determinism, and memory with a real chromadb store."""

import json

import pytest

from robochar.character import Character, CharacterConfig
from robochar.clock import SimTime
from robochar.llm import StructuredLLM, make_chat_model
from robochar.percept import Percept
from robochar.perception import Perception
from robochar.personality import load_personality
from robochar.trace import StepTrace

SCENE = ["teapot", "cup", "jasmine_tea", "plate", "ice_cream_bowl", "cabinet", "steak", "door", "vase", "flower",
         "glass", "sparkling_juice", "energy_bar", "student_id", "snack_box", "pot", "spatula"]
CUE_III = "Looks concerned and speaks in a dry and flat voice."


def appraisal_reply(emotion="disappointed", memory_ids=(), literal=False, **kw):
    d = {"literal_meaning": "The exam went well.", "intended_meaning": "The exam went badly.",
         "human_emotion": emotion, "relevance_to_goals": "low", "relevance_to_human": "high",
         "goal_congruence": "negative", "certainty": "medium", "agency": "circumstance", "coping_potential": "medium",
         "controllability": "low", "urgency": "medium", "norm_compatibility": "neutral"}
    if literal:
        d.pop("intended_meaning"), d.pop("human_emotion")
        d["goal_congruence"] = "positive"
    if memory_ids:
        d["memory_ids_used"] = list(memory_ids)
    d.update(kw)
    return json.dumps(d)


def action_reply(name="slide_plate", speech="For emergency mood repairs.", **args):
    if name == "slide_plate" and not args:
        args = {"object": "ice_cream_bowl"}
    return json.dumps({"thought": "I detect frustration in her flat tone.", "action": {"name": name, **args},
                       "speech": speech})


def scripted(*replies, max_repairs=2):
    return StructuredLLM(make_chat_model("scripted", replies=list(replies)), max_repairs=max_repairs)


@pytest.fixture(scope="module")
def perception():
    return Perception()


@pytest.fixture(scope="module")
def bella():
    return load_personality("Bella")


def percept(utterance="That went so well.", cues=CUE_III, t=SimTime(2, 15.0), scene=SCENE, speaker="Ella"):
    return Percept(speaker, utterance, cues, time=t, scene_objects=list(scene))


class UntouchableStore:
    """A memory store that fails the test on any access."""

    def __getattr__(self, name):
        raise AssertionError(f"memory store touched: {name}")


class UntouchablePerception:
    def __getattr__(self, name):
        raise AssertionError(f"perception used: {name}")


def test_one_turn_two_calls_and_json_round_trip(bella, perception):
    llm = scripted(appraisal_reply(), action_reply())
    ch = Character(bella, llm, config=CharacterConfig(memory=False), perception=perception, seed=1)
    trace = ch.step(percept())
    assert [c["stage"] for c in trace.llm_calls] == ["appraisal", "action"]
    assert trace.action.name == "slide_plate" and trace.action.args == {"object": "ice_cream_bowl"}
    assert trace.perception.sarcasm and trace.appraisal.sarcasm
    assert trace.appraisal.human_emotion == "disappointed"
    # goal congruence blends the perception prior (valence) with the LLM's "negative" (-0.5)
    w = ch.config.appraisal.prior_weight
    assert trace.appraisal.goal_congruence == pytest.approx(w * trace.perception.valence + (1 - w) * -0.5, abs=1e-3)
    assert trace.emotion.name in {"concern", "distress"} and trace.emotion.why
    assert trace.mood_after.pleasure < trace.mood_before.pleasure
    assert trace.thought and trace.speech and trace.timing["llm_s"] <= trace.timing["total_s"]
    again = StepTrace.from_dict(json.loads(json.dumps(trace.to_dict())))
    assert again.to_dict() == trace.to_dict()
    # the human's emotion was offered as a closed choice of perception's top candidates
    appraisal_prompt = llm.calls[0].messages[-1][1]
    assert "SARCASM" in appraisal_prompt and CUE_III in appraisal_prompt


def test_memory_off_never_touches_the_store(bella, perception):
    ch = Character(bella, scripted(appraisal_reply(), action_reply()), memory=UntouchableStore(),
                   config=CharacterConfig(memory=False), perception=perception)
    trace = ch.step(percept())
    assert trace.retrieved == [] and trace.episode_id is None
    ch.observe_reaction(trace, "You really get me, thanks.", "Looks appreciated.", 0.7)
    assert ch.end_of_day(2, SimTime(2, 23.0)) == []


def test_emotion_off_is_literal_without_perception_or_affect(bella):
    llm = scripted(appraisal_reply(literal=True),
                   action_reply("fetch", "Positive outcome detected. Dinner preparation is in progress.",
                                object="steak"))
    ch = Character(bella, llm, config=CharacterConfig(memory=False, emotion=False), perception=UntouchablePerception())
    trace = ch.step(percept())
    assert trace.perception is None and trace.emotion is None and trace.mood_before is None and ch.mood is None
    assert trace.appraisal.human_emotion is None and not trace.appraisal.sarcasm
    assert trace.appraisal.intended_meaning == trace.appraisal.literal_meaning
    assert trace.appraisal.goal_congruence > 0           # "Positive outcome detected"
    for call in llm.calls:
        prompt = " ".join(text for _, text in call.messages)
        assert CUE_III not in prompt and "SARCASM" not in prompt
    assert "human_emotion" not in json.dumps(llm.calls[0].parsed)
    assert trace.action.name == "fetch"
    ranked = [n for n, _ in trace.action_candidates]
    assert "dance" not in ranked[:3] and "offer_flower" not in ranked[:3]  # task focus


def test_personality_off_uses_the_neutral_profile(bella, perception):
    ch = Character(bella, scripted(appraisal_reply(), action_reply()), config=CharacterConfig(memory=False,
                   personality=False), perception=perception)
    assert set(ch.traits.values()) == {0.5} and ch.profile.name == "Bella"
    assert ch.baseline.as_array().tolist() == [0.0, 0.0, 0.0]
    trace = ch.step(percept())
    assert "agreeableness High" not in " ".join(t for _, t in ch.llm.calls[0].messages)
    assert trace.switches == {"memory": False, "emotion": True, "personality": False}


def test_all_ablations_combined(bella):
    ch = Character(bella, scripted(appraisal_reply(literal=True), action_reply("stir_pot")), memory=UntouchableStore(),
                   config=CharacterConfig(memory=False, emotion=False, personality=False),
                   perception=UntouchablePerception())
    trace = ch.step(percept())
    assert trace.action.name == "stir_pot" and trace.emotion is None


def test_invalid_action_is_repaired_or_falls_back_and_never_reaches_the_arm(bella, perception):
    # an action that is not offered, in every attempt -> salvaged -> repaired to a close name
    bad = json.dumps({"thought": "t", "action": {"name": "brew drink", "drink": "jasmine tea"}, "speech": "Tea first."})
    ch = Character(bella, scripted(appraisal_reply(), bad, max_repairs=0), config=CharacterConfig(memory=False),
                   perception=perception)
    trace = ch.step(percept())
    assert trace.action.name == "brew_drink" and trace.action.args == {"drink": "jasmine_tea"} and trace.action.repaired
    assert trace.speech == "Tea first." and any("repaired" in n for n in trace.notes)
    # unknown action -> speak_only with the reason
    junk = json.dumps({"thought": "t", "action": {"name": "juggle_knives"}, "speech": "Watch this!"})
    ch2 = Character(bella, scripted(appraisal_reply(), junk, junk, max_repairs=1),
                    config=CharacterConfig(memory=False), perception=perception)
    t2 = ch2.step(percept())
    assert t2.action.name == "speak_only" and "juggle_knives" in t2.action.fallback_reason
    assert len(t2.llm_calls) == 3 and [c["ok"] for c in t2.llm_calls] == [True, False, False]
    # an object that is not in the scene
    missing = action_reply("slide_plate", object="ice_cream_bowl")
    ch3 = Character(bella, scripted(appraisal_reply(), missing, max_repairs=0), config=CharacterConfig(memory=False),
                    perception=perception)
    t3 = ch3.step(percept(scene=["plate", "cup"]))
    assert t3.action.name in {"slide_plate", "speak_only"}
    assert t3.action.args.get("object", "plate") == "plate"
    # not JSON at all
    ch4 = Character(bella, scripted(appraisal_reply(), "I will dance forever", max_repairs=0),
                    config=CharacterConfig(memory=False), perception=perception)
    t4 = ch4.step(percept())
    # the raw reply never becomes content: the speech is composed from structure, and the trace says so
    assert t4.action.name == "speak_only" and t4.action.fallback_reason
    assert "dance forever" not in t4.speech and any(n.startswith("speech composed") for n in t4.notes)


def test_invalid_appraisal_falls_back_to_perception(bella, perception):
    ch = Character(bella, scripted('{"nonsense": 1}', action_reply(), max_repairs=0),
                   config=CharacterConfig(memory=False), perception=perception)
    trace = ch.step(percept())
    assert trace.appraisal.source == "fallback" and trace.appraisal.sarcasm
    assert trace.appraisal.goal_congruence < 0 and any("fallback" in n for n in trace.notes)
    assert trace.action.name == "slide_plate"


def test_mood_decays_between_turns_on_the_simulated_clock(bella, perception):
    ch = Character(bella, scripted(appraisal_reply(), action_reply(), appraisal_reply(), action_reply()),
                   config=CharacterConfig(memory=False), perception=perception)
    first = ch.step(percept(t=SimTime(2, 8.0)))
    second = ch.step(percept(t=SimTime(2, 20.0)))   # 12 h = two half-lives later
    base = ch.baseline.as_array()
    gap_after_first = abs(first.mood_after.as_array() - base)
    gap_before_second = abs(second.mood_before.as_array() - base)
    assert gap_before_second == pytest.approx(gap_after_first / 4, abs=1e-4)


def test_same_seed_same_replies_identical_traces(bella, perception):
    def run(seed):
        ch = Character(bella, scripted(appraisal_reply(), action_reply(), appraisal_reply(emotion="stressed"),
                                       action_reply("brew_drink", drink="jasmine_tea")),
                       config=CharacterConfig(memory=False), perception=perception, seed=seed)
        return [ch.step(percept(t=SimTime(2, 15.0))).to_dict(include_timing=False),
                ch.step(percept("It's just too much.", "Looks concerned and stressed.", SimTime(2, 18.0)))
                .to_dict(include_timing=False)]
    assert run(7) == run(7)
    assert run(7)[0]["action_candidates"] != run(8)[0]["action_candidates"]


def test_memory_on_stores_retrieves_and_reacts(bella, perception, tmp_path):
    from robochar.memory import MemoryStore

    store = MemoryStore(tmp_path / "mem", robot="bella")
    ch = Character(bella, scripted(appraisal_reply(), action_reply()), memory=store, perception=perception)
    t1 = ch.step(percept(t=SimTime(2, 15.0)))
    assert t1.episode_id and store.count("episodic") == 1
    ch.observe_reaction(t1, "You really get me, thanks.", "Looks appreciated and less concerned.")
    got = store.get([t1.episode_id])[0]
    assert "You really get me" in json.dumps(got)
    # next turn: the episode is retrieved, offered by id, and the appraisal may only cite retrieved ids
    llm2 = scripted(appraisal_reply(emotion="excited", memory_ids=[t1.episode_id], goal_congruence="very_positive"),
                    action_reply("pour", drink="sparkling_juice", container="glass"))
    ch2 = Character(bella, llm2, memory=store, perception=perception)
    t2 = ch2.step(percept("You won't believe this, Mike curved me!", "Ella returns home and yells with excitement.",
                          SimTime(5, 17.0)))
    assert t1.episode_id in [r.id for r in t2.retrieved] and t2.appraisal.memory_ids == [t1.episode_id]
    assert t1.episode_id in llm2.calls[0].messages[-1][1]
    assert "relief" in t2.emotion.candidates or "satisfaction" in t2.emotion.candidates
    # a made-up memory id is rejected by the schema
    llm3 = scripted(appraisal_reply(memory_ids=["ep-made-up"]), action_reply(), max_repairs=0)
    t3 = Character(bella, llm3, memory=store, perception=perception).step(percept(t=SimTime(5, 18.0)))
    assert t3.appraisal.source == "fallback" and t3.appraisal.memory_ids == []


def test_switches_report_what_ran_and_state_dict(bella, perception):
    ch = Character(bella, scripted(appraisal_reply(), action_reply()), memory=None, perception=perception)
    trace = ch.step(percept())
    assert trace.switches["memory"] is False and trace.episode_id is None   # no store given: memory is off
    state = ch.state_dict()
    assert state["steps"] == 1 and state["mood"] == trace.mood_after.to_dict()
    assert state["config"]["memory"] is True
