"""The character pipeline with a scripted LLM: budget, trace round trip, ablations, validation and fallback,
mood dynamics across turns, determinism, and memory with a real chromadb store."""

import json

import pytest

from robochar.character import Character, CharacterConfig
from robochar.util.clock import SimTime
from robochar.llm import StructuredLLM, make_chat_model
from robochar.percept import Percept
from robochar.personality import load_personality
from robochar.trace import StepTrace

#: These tests exercise the LLM-written path with a scripted model (tests/test_lead.py and tests/test_voice.py test
#: the structure lead).
pytestmark = pytest.mark.usefixtures("llm_leads")

SCENE = ["teapot", "cup", "jasmine_tea", "plate", "ice_cream_bowl", "cabinet", "steak", "door", "vase", "flower",
         "glass", "sparkling_juice", "energy_bar", "student_id", "snack_box", "pot", "spatula"]
CUE_III = "Looks concerned and speaks in a dry and flat voice."


def appraisal_reply(emotion="disappointed", memory_ids=(), literal=False, **kw):
    d = {"literal_meaning": "The exam went well.", "intended_meaning": "The exam went badly.",
         "human_emotion": emotion, "relevance_to_goals": "low", "relevance_to_human": "high",
         "goal_congruence": "negative", "certainty": "medium", "agency": "circumstance", "coping_potential": "medium",
         "controllability": "low", "urgency": "medium", "norm_compatibility": "neutral"}
    if literal:  # the emotionless robot's schema: no human_emotion (perception's closed choice)
        d.pop("human_emotion")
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
    ch.observe_reaction(trace, "You really get me, thanks.", "Looks appreciated.")
    assert ch.end_of_day(2, SimTime(2, 23.0)) == []


def test_emotion_off_has_no_perception_or_affect_and_the_same_prompts(bella, perception):
    no_emotion = scripted(appraisal_reply(literal=True), action_reply("speak_only", "I'm right here, Ella."))
    ch = Character(bella, no_emotion, config=CharacterConfig(memory=False, emotion=False),
                   perception=UntouchablePerception())
    trace = ch.step(percept())
    assert trace.perception is None and trace.emotion is None and trace.mood_before is None and ch.mood is None
    assert trace.appraisal.human_emotion is None and not trace.appraisal.sarcasm and trace.appraisal.human_valence == 0
    assert trace.appraisal.intended_meaning == "The exam went badly."   # the LLM still reads the meaning (words only)
    for call in no_emotion.calls:
        prompt = " ".join(text for _, text in call.messages)
        assert CUE_III not in prompt and "SARCASM" not in prompt and "Your emotion" not in prompt
        assert "Your mood" not in prompt and "what you feel" not in prompt
    assert "human_emotion" not in json.dumps(no_emotion.calls[0].parsed)
    assert trace.action.name == "speak_only" and trace.provenance["speech"] == "llm"
    # The full robot on the same turn: the same system prompts and the same prompt lines apart from the emotion
    # stage's own (cues, perception, mood, emotion).
    full = scripted(appraisal_reply(), action_reply("speak_only", "I'm right here, Ella."))
    Character(bella, full, config=CharacterConfig(memory=False), perception=perception).step(percept())
    for a, b in zip(no_emotion.calls, full.calls):
        # the system prompt (profile and both calls' instructions) lacks only the emotion stage's own instructions
        sys_a, sys_b = set(a.messages[0][1].splitlines()), set(b.messages[0][1].splitlines())
        assert sys_b - sys_a and all("human_emotion" in line or "what you feel" in line for line in sys_b - sys_a)
        assert all(line.startswith("- thought:") and "what you detect" in line for line in sys_a - sys_b)
        extra = set(a.messages[1][1].splitlines()) - set(b.messages[1][1].splitlines())
        actions = set(ch.action_space.actions)
        assert all(line.startswith(("Ella:", "Your appraisal:")) or "what you detect" in line
                   or (line.startswith("- ") and line[2:].split(":")[0] in actions) for line in extra), extra


def test_emotion_off_ranks_with_the_same_formula_minus_affect(bella):
    from robochar.actions import RankConfig, intent_desires
    from robochar.appraisal import fallback_appraisal

    appraisal = fallback_appraisal("That went so well.", None, "test")
    traits = load_personality("Caleb").traits.as_unit()
    desires = intent_desires(appraisal, None, traits)
    cfg = RankConfig()
    assert desires["playful"] == pytest.approx(0.5 * (traits["openness"] + traits["extraversion"]) * 0.3
                                               * (1 - 0.5 * traits["agreeableness"]))
    assert desires["comfort"] == 0 and desires["celebrate"] == 0 and desires["nourish"] == cfg.meal_nourish
    assert desires["remind"] == pytest.approx(traits["conscientiousness"] * (0.3 + appraisal.urgency))
    assert not hasattr(cfg, "literal_desires")


def test_no_literal_prompts_or_procedural_persona():
    from robochar.prompts import template_names

    assert not [n for n in template_names() if "literal" in n]
    for name in template_names():
        from robochar.prompts import read
        assert "procedural" not in read(name).lower() and "no emotions" not in read(name).lower(), name


def test_personality_files_carry_no_story_facts_and_no_lines_of_the_papers_answers():
    import re

    from robochar import DATA_DIR
    from robochar.experiments.world.scenarios import load_scenario_file

    story_terms = ["ella", "mike", "fluids", "exam", "semester", "student id", "front desk", "jasmine", "ice cream",
                   "sparkling", "steak", "energy bar", "flower", "favourite", "favorite", "curve", "dinner"]
    words = lambda t: re.findall(r"[a-z']+", t.lower())  # noqa: E731
    grams = lambda t, n=4: {tuple(words(t)[i:i + n]) for i in range(len(words(t)) - n + 1)}  # noqa: E731
    answers = set()
    for path in (DATA_DIR / "scenarios").glob("*.yaml"):
        for sc in load_scenario_file(path).scenarios:
            for r in sc.reference:
                answers |= grams(f"{r.speech} {r.thought} {r.action_text}")
    for path in (DATA_DIR / "personalities").glob("*.yaml"):
        text = " ".join(line.split("#")[0] for line in path.read_text().splitlines())
        found = [t for t in story_terms if re.search(rf"\b{t}", text.lower())]
        assert not found, (path.name, found)
        shared = grams(text) & answers
        assert not shared, (path.name, sorted(" ".join(g) for g in shared))


def test_personality_off_uses_the_neutral_profile(bella, perception):
    ch = Character(bella, scripted(appraisal_reply(), action_reply()), config=CharacterConfig(memory=False,
                   personality=False), perception=perception)
    assert set(ch.traits.values()) == {0.5} and ch.profile.name == "Bella"
    assert ch.baseline.as_array().tolist() == [0.0, 0.0, 0.0]
    trace = ch.step(percept())
    assert "agreeableness High" not in " ".join(t for _, t in ch.llm.calls[0].messages)
    assert trace.switches == {"memory": False, "emotion": True, "personality": False}


def test_all_ablations_combined(bella):
    ch = Character(bella, scripted(appraisal_reply(literal=True), action_reply("speak_only")), memory=UntouchableStore(),
                   config=CharacterConfig(memory=False, emotion=False, personality=False),
                   perception=UntouchablePerception())
    trace = ch.step(percept())
    assert trace.action.name == "speak_only" and trace.emotion is None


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


def test_every_text_carries_its_provenance_and_the_structure_only_texts(bella, perception):
    # LLM texts that pass the guard
    ch = Character(bella, scripted(appraisal_reply(), action_reply()), config=CharacterConfig(memory=False),
                   perception=perception, seed=3)
    t = ch.step(percept())
    # slide_plate is offered, but not first (the ranker's first offer here is hand_over)
    assert t.action_candidates[0][0] != "slide_plate"
    assert t.provenance == {"speech": "llm", "thought": "llm", "intended_meaning": "llm", "action": "llm"}
    assert t.speech == "For emergency mood repairs." and t.appraisal.intended_meaning == "The exam went badly."
    so = t.to_dict()["structure_only"]
    assert set(so) == {"speech", "thought", "intended_meaning"} and all(so.values())
    assert "ice cream" in so["speech"] and "Ella" in so["speech"]       # same action and arguments
    assert "The exam went badly" not in so["thought"] and "frustration" not in so["thought"]  # no LLM words
    assert so["intended_meaning"].startswith("sarcasm")
    # the structure lead (a small model): the LLM is not asked for speech, and an echoed instruction in its thought
    # is replaced by the structure-only text and marked composed
    echo = json.dumps({"thought": "I will speak to Ella, in my speaking style.", "action": {"name": "speak_only"}})
    ch = Character(bella, scripted(appraisal_reply(intended_meaning="what the person really means, using the tone"),
                                   echo), config=CharacterConfig(memory=False, lead="structure"),
                   perception=perception, seed=3)
    t = ch.step(percept())
    assert t.provenance == {"speech": "composed", "thought": "composed", "intended_meaning": "composed",
                            "action": "llm"}
    assert t.speech == t.structure_only["speech"] and t.thought == t.structure_only["thought"]
    assert "speech" not in next(c for c in ch.llm.calls if c.stage == "action").messages[0][1]
    assert t.appraisal.intended_meaning == t.structure_only["intended_meaning"]
    # LLM error paths are "fallback"
    ch = Character(bella, scripted('{"nonsense": 1}', "not json", max_repairs=0),
                   config=CharacterConfig(memory=False), perception=perception)
    t = ch.step(percept())
    assert t.provenance == {"speech": "fallback", "thought": "fallback", "intended_meaning": "fallback",
                            "action": "fallback"}
    again = StepTrace.from_dict(json.loads(json.dumps(t.to_dict())))
    assert again.provenance == t.provenance and again.structure_only == t.structure_only


def test_structure_only_texts_do_not_shift_the_robots_randomness(bella, perception):
    def candidates(reply):
        ch = Character(bella, scripted(appraisal_reply(), reply, appraisal_reply(), action_reply()),
                       config=CharacterConfig(memory=False), perception=perception, seed=5)
        ch.step(percept())
        return ch.step(percept(t=SimTime(2, 18.0))).action_candidates
    echo = json.dumps({"thought": "Reply with your thought", "action": {"name": "speak_only"}, "speech": "Reply with"})
    assert candidates(action_reply()) == candidates(echo)


def test_a_composed_thought_is_cut_at_a_word_boundary(bella, perception):
    echo = json.dumps({"thought": "Reply with your thought process here.", "action": {"name": "speak_only"}})

    def thought(limit):
        ch = Character(bella, scripted(appraisal_reply(), echo), perception=perception,
                       config=CharacterConfig(memory=False, max_thought_chars=limit, lead="structure"))
        t = ch.step(percept())
        assert t.provenance["thought"] == "composed"
        return t.thought

    full = thought(1000)
    assert len(full) > 100
    for limit in (41, 57, 64, 90):
        cut = thought(limit)
        assert len(cut) <= limit and full.startswith(cut) and not full[len(cut)].isalnum(), (limit, cut)


def test_the_robot_perceives_the_reaction_itself(bella, perception, tmp_path):
    import inspect

    from robochar.memory import MemoryStore

    assert list(inspect.signature(Character.observe_reaction).parameters) == ["self", "trace", "utterance", "cues"]
    store = MemoryStore(tmp_path / "mem", robot="bella")
    ch = Character(bella, scripted(appraisal_reply(), action_reply()), memory=store, perception=perception)
    t = ch.step(percept())
    ch.observe_reaction(t, "You really get me, thanks.", "Looks appreciated and less concerned.")
    rec = store.get([t.episode_id])[0]
    fields = json.loads(rec["metadata"]["fields_json"])
    seen = perception.analyse("You really get me, thanks.", "Looks appreciated and less concerned.").valence
    assert rec["metadata"]["reaction_valence"] == pytest.approx(seen) and fields["reaction_valence"] == pytest.approx(seen)
    assert "Looks appreciated" in rec["text"]
    # without emotion: her words only; no cues, no perceived valence anywhere in the episode
    store2 = MemoryStore(tmp_path / "mem2", robot="bella")
    ch2 = Character(bella, scripted(appraisal_reply(literal=True), action_reply("speak_only")), memory=store2,
                    config=CharacterConfig(emotion=False), perception=UntouchablePerception())
    t2 = ch2.step(percept())
    ch2.observe_reaction(t2, "You really get me, thanks.", "Looks appreciated and less concerned.")
    rec2 = store2.get([t2.episode_id])[0]
    fields2 = json.loads(rec2["metadata"]["fields_json"])
    assert fields2["reaction_valence"] is None and fields2["cues"] == "" and fields2["human_emotion"] == ""
    assert "Looks appreciated" not in json.dumps(rec2) and CUE_III not in json.dumps(rec2)
    assert "You really get me" in rec2["text"] and rec2["metadata"]["has_reaction"] is True


def test_action_prompt_layouts_separate_and_continuation(bella, perception):
    """The separate layout repeats the event in a request of its own; the continuation sends the appraisal exchange
    unchanged (so a prefix cache holds it) and only the action's instructions after it; a fallen-back appraisal
    sends the separate layout; an unknown layout is refused with the allowed values."""
    runs = {}
    for layout in ("separate", "continuation"):
        llm = scripted(appraisal_reply(), action_reply())
        ch = Character(bella, llm, config=CharacterConfig(memory=False, action_prompt=layout), perception=perception,
                       seed=1)
        trace = ch.step(percept())
        runs[layout] = (llm.calls, trace)
    sep_calls, sep_trace = runs["separate"]
    cont_calls, cont_trace = runs["continuation"]
    appraisal_messages = cont_calls[0].messages
    action_messages = cont_calls[1].messages
    assert [role for role, _ in action_messages] == ["system", "human", "ai", "human"]
    assert action_messages[:2] == appraisal_messages and action_messages[2][1] == cont_calls[0].raw
    assert "That went so well." not in action_messages[3][1]  # the event is not repeated
    assert "Actions you can take now" in action_messages[3][1]
    assert [role for role, _ in sep_calls[1].messages] == ["system", "human"]
    assert "That went so well." in sep_calls[1].messages[1][1]
    assert sep_calls[1].messages[0][1] != sep_calls[0].messages[0][1]
    assert cont_trace.action.name == sep_trace.action.name == "slide_plate"

    fallback = scripted('{"nonsense": 1}', action_reply(), max_repairs=0)
    ch = Character(bella, fallback, config=CharacterConfig(memory=False, action_prompt="continuation"),
                   perception=perception)
    ch.step(percept())
    assert [role for role, _ in fallback.calls[-1].messages] == ["system", "human"]
    with pytest.raises(ValueError, match="action_prompt.*separate, continuation"):
        CharacterConfig(action_prompt="chat")


def test_shared_layout_both_calls_share_the_prompt_up_to_their_request(bella, perception, tmp_path):
    """The default layout: the appraisal and the action call have the same system prompt and the same context (the
    memories oldest first, the event, perception, mood); each adds only its request at the end. Turn after turn the
    system prompt is the same, and a memory retrieved again keeps its place (so a prefix cache holds it)."""
    from robochar.memory import MemoryStore

    assert CharacterConfig().action_prompt == "shared"
    store = MemoryStore(tmp_path / "mem", robot="bella")
    store.add_episode(time=SimTime(1, 9.0), speaker="Ella", utterance="I love jasmine tea after an exam.",
                      importance=8)
    store.add_episode(time=SimTime(1, 20.0), speaker="Ella", utterance="My exam went badly, I need ice cream.",
                      importance=8)
    llm = scripted(appraisal_reply(), action_reply(), appraisal_reply(), action_reply())
    ch = Character(bella, llm, memory=store, perception=perception, seed=2)
    ch.step(percept(t=SimTime(2, 15.0)))
    second = ch.step(percept(t=SimTime(3, 15.0)))
    appraisal1, action1, appraisal2, action2 = llm.calls
    for appraisal, action in ((appraisal1, action1), (appraisal2, action2)):
        assert [r for r, _ in appraisal.messages] == [r for r, _ in action.messages] == ["system", "human"]
        assert appraisal.messages[0] == action.messages[0]
        a_human, b_human = appraisal.messages[1][1], action.messages[1][1]
        shared = a_human[: a_human.index("The person's emotion is one of")]
        assert b_human.startswith(shared) and "What happened:" in shared and "What you remember:" in shared
        assert "Actions you can take now" in b_human[len(shared):] and "Your appraisal:" in b_human[len(shared):]
        assert "Appraise the event now." not in b_human
    assert appraisal1.messages[0] == appraisal2.messages[0]  # one system prompt for the whole run
    # memories in the prompt in the order they were stored, whatever their retrieval scores
    memory_block = appraisal2.messages[1][1].split("What happened:")[0]
    positions = [memory_block.find(text) for text in ("jasmine tea after an exam", "exam went badly")]
    assert -1 not in positions and positions == sorted(positions)
    prompt_order = sorted(second.retrieved, key=lambda r: memory_block.find(f"[{r.id}]"))
    assert [r.id for r in prompt_order] != [r.id for r in second.retrieved]  # the trace keeps the score order
    with pytest.raises(ValueError, match="shared layout is built by robochar.prompts.turn"):
        from robochar.prompts.action import ActionPromptParts, action_messages

        action_messages("shared", ActionPromptParts(*[""] * 10))
