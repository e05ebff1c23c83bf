"""Grounding (robochar.actions.grounding): a request in the person's words and this turn's memories put an action with its
arguments first among the offers; a memory that speaks against what is asked vetoes it. Scripted LLM, real chromadb
in tmp dirs, the real embedder."""

import glob
import json
from types import SimpleNamespace

import pytest
import yaml

from robochar.actions import load_action_space, rank_actions, intent_desires
from robochar.character import Character, CharacterConfig
from robochar.experiments.world.scenarios import load_scenario_file
from robochar.actions.grounding import Grounder, GroundingConfig, ground
from robochar.personality import load_personality
from robochar.trace import StepTrace
from test_character import appraisal_reply, scripted

SCENARIO_FILES = sorted(glob.glob("data/scenarios/*.yaml"))


@pytest.fixture(scope="module")
def birthday():
    return load_scenario_file("data/scenarios/birthday.yaml")


@pytest.fixture(scope="module")
def exam():
    return load_scenario_file("data/scenarios/exam_week.yaml")


def reply(name, **args) -> str:
    """An action reply of the structure lead (the scripted backend's default: the speech is the generator's)."""
    return json.dumps({"thought": "He asked me for something, so I will do it.", "action": {"name": name, **args}})


def birthday_percept(sfile, utterance, hour=8.5):
    p = sfile.percept(sfile.scenarios[0])
    p.utterance, p.cues = utterance, "Looks at the robot."
    p.time = type(p.time)(1, hour)
    return p


def store_with(tmp_path, memories, name="mem"):
    from robochar.memory import MemoryStore

    store = MemoryStore(tmp_path / name, robot="test")
    seed = tmp_path / f"{name}.yaml"
    seed.write_text(yaml.safe_dump({"memories": memories}), encoding="utf-8")
    store.load_seed(seed)
    return store


# ---------------------------------------------------------------------------------------------------- requests
def test_requests_of_the_shipped_stories_are_read_as_their_gold_says():
    """Every utterance of data/scenarios/*.yaml (and every reaction of their reference blocks) without a gold request
    is no request; each with one (``gold.request``) is read with that action and object."""
    seen = asked = 0
    for path in SCENARIO_FILES:
        sfile = load_scenario_file(path)
        grounder = Grounder(sfile.action_space())
        for sc in sfile.scenarios:
            scene = list(sc.scene_objects or sfile.scene_objects)
            for text in [r.reaction for r in (sc.reference or [])] + ([sc.utterance] if not sc.gold.request else []):
                assert grounder.read_request(text, scene) is None, (path, sc.id, text)
                seen += 1
            if sc.gold.request:
                got = grounder.read_request(sc.utterance, scene)
                assert got is not None, (path, sc.id)
                # the gold's action (and object), or an action that answers the request as the gold's helpful ones
                specs = [sc.gold.request] + (list(sc.human.helpful_actions) if ":" not in sc.gold.request else [])
                assert any(got["action"] == n and (not o or o in got["args"].values())
                           for n, _, o in (spec.partition(":") for spec in specs)), (path, sc.id, got)
                asked += 1
    assert seen >= 28 and asked >= 4
    for text in ("Why is Mike giving us such a hard time?", "You won't believe this, Mike curved me!",
                 "Can you believe this?", "Rivera wants a second demo for the sponsors!"):
        assert Grounder(load_action_space()).read_request(text, ["cup", "glass", "sparkling_juice"]) is None


@pytest.mark.parametrize("utterance, action, args", [
    ("Could you make me a cocoa?", "brew_drink", {"drink": "cocoa"}),
    ("Pour me a lemonade, please.", "pour", {"drink": "lemonade", "container": "glass"}),
    ("I'd like a hot chocolate.", "brew_drink", {"drink": "cocoa"}),   # the embedder: hot chocolate ~ cocoa
    ("Hey, could you hand me the gift box?", "hand_over", {"object": "gift_box"}),
    ("Can you dance for me?", "dance", {"style": "sway_and_twirl"}),
    ("Open the cabinet please", "open_cabinet", {}),
    ("I want some cake!", "serve_dish", {"object": "birthday_cake"}),
])
def test_requests_are_read_against_the_story_objects_and_actions(birthday, utterance, action, args):
    got = Grounder(birthday.action_space()).read_request(utterance, birthday.scene_objects)
    assert got is not None and (got["action"], got["args"]) == (action, args), got


def test_a_request_is_offered_first_and_followed(birthday, perception):
    space = birthday.action_space()
    llm = scripted(appraisal_reply(), reply("brew_drink", drink="cocoa"), max_repairs=0)
    ch = Character(load_personality("Caleb"), llm, config=CharacterConfig(memory=False), action_space=space,
                   perception=perception, seed=0)
    t = ch.step(birthday_percept(birthday, "Could you make me a cocoa?"))
    assert t.action_candidates[0][0] == "brew_drink"
    assert t.action.name == "brew_drink" and t.action.args == {"drink": "cocoa"}
    assert t.provenance["action"] == "first_offer"
    g = t.grounding
    assert g["request"]["action"] == "brew_drink" and g["request"]["args"] == {"drink": "cocoa"}
    assert "make me a cocoa" in g["request"]["text"] and g["first"]["source"] == "request"
    assert g["followed_request"] is True and g["followed_memory"] is None and g["proposals"] == []
    # the offer is shown with its arguments; by default a request is offered alone (the structure honours it)
    prompt = llm.calls[-1].messages[-1][1]
    assert "- brew_drink(drink=cocoa):" in prompt
    assert [c[0] for c in t.action_candidates] == ["brew_drink"]
    decline = CharacterConfig(memory=False, grounding_config=GroundingConfig(request_offer="or_decline"))
    llm = scripted(appraisal_reply(), reply("speak_only"), max_repairs=0)
    ch = Character(load_personality("Caleb"), llm, config=decline, action_space=space, perception=perception, seed=0)
    declined = ch.step(birthday_percept(birthday, "Could you make me a cocoa?"))
    assert [c[0] for c in declined.action_candidates] == ["brew_drink", "speak_only"]
    assert declined.action.name == "speak_only" and declined.grounding["followed_request"] is False
    again = StepTrace.from_dict(json.loads(json.dumps(t.to_dict())))
    assert again.grounding == g and again.to_dict() == t.to_dict()
    # request_offer="first": offered first among the ranker's, every one kept
    first = CharacterConfig(memory=False, grounding_config=GroundingConfig(request_offer="first"))
    llm = scripted(appraisal_reply(), reply("brew_drink", drink="cocoa"), max_repairs=0)
    ch = Character(load_personality("Caleb"), llm, config=first, action_space=space, perception=perception, seed=0)
    t = ch.step(birthday_percept(birthday, "Could you make me a cocoa?"))
    assert t.action_candidates[0][0] == "brew_drink" and len(t.action_candidates) >= 5
    with pytest.raises(ValueError, match="request_offer must be one of"):
        GroundingConfig(request_offer="always")


def test_the_proposed_arguments_are_used_when_the_llm_names_the_offer_with_others(birthday, perception):
    llm = scripted(appraisal_reply(), reply("brew_drink", drink="lemonade"), max_repairs=0)
    ch = Character(load_personality("Caleb"), llm, config=CharacterConfig(memory=False),
                   action_space=birthday.action_space(), perception=perception, seed=0)
    t = ch.step(birthday_percept(birthday, "Could you make me a cocoa?"))
    assert t.action.args == {"drink": "cocoa"} and t.grounding["followed_request"] is True
    assert any("used the proposed arguments" in n for n in t.notes + t.grounding["notes"])


def test_grounding_off_gives_the_rankers_offers_and_no_record(birthday, perception):
    import numpy as np

    space = birthday.action_space()
    ch = Character(load_personality("Caleb"), scripted(appraisal_reply(), reply("speak_only"), max_repairs=0),
                   config=CharacterConfig(memory=False, grounding=False), action_space=space, perception=perception,
                   seed=0)
    t = ch.step(birthday_percept(birthday, "Could you make me a cocoa?"))
    assert t.grounding is None and "grounding" not in t.to_dict()
    desires = intent_desires(t.appraisal, t.emotion, ch.traits, ch.config.ranking)
    assert t.action_candidates == rank_actions(space, t.percept.scene_objects, desires, np.random.default_rng(0))


# ---------------------------------------------------------------------------------------------------- memory
def test_a_memory_vetoes_the_request_and_the_alternative_says_why(birthday, perception, tmp_path):
    store = store_with(tmp_path, [
        {"id": "noah-no-lemonade", "kind": "semantic", "text": "Noah does not drink lemonade anymore.",
         "subject": "Noah", "relation": "fact", "people": ["Noah"], "importance": 6}])
    llm = scripted(appraisal_reply(), reply("pour", drink="cocoa", container="glass"), max_repairs=0)
    ch = Character(load_personality("Caleb"), llm, memory=store, action_space=birthday.action_space(),
                   perception=perception, seed=0)
    t = ch.step(birthday_percept(birthday, "Pour me a lemonade"))
    g = t.grounding
    assert "noah-no-lemonade" in [r.id for r in t.retrieved]
    assert g["request"]["args"]["drink"] == "lemonade" and g["request"]["vetoed_by"] == "noah-no-lemonade"
    assert {"object": "lemonade", "memory_id": "noah-no-lemonade"}.items() <= g["vetoes"][0].items()
    assert g["first"]["action"] == "pour" and g["first"]["args"]["drink"] == "cocoa"   # another drink
    assert "lemonade" in g["first"]["why"] and "lemonade" in g["request"]["reason"]
    assert t.action.args["drink"] == "cocoa" and g["followed_request"] is True
    assert "pour(drink=cocoa, container=glass)" in llm.calls[-1].messages[-1][1]


def test_a_rule_with_a_time_vetoes_only_when_it_holds():
    space = load_action_space().extended({"jasmine_tea": {"description": "tin of black tea, it has caffeine"}})
    g = Grounder(space)
    hit = SimpleNamespace(id="rule", text="Noah has no caffeine after 6 pm.", kind="semantic", metadata={},
                          score=1.0, relevance=1.0)
    scene = ["teapot", "cup", "glass", "jasmine_tea", "sparkling_juice"]
    assert [v["object"] for v in g.memory_vetoes(hit, scene, 19.0)] == ["jasmine_tea"]
    assert g.memory_vetoes(hit, scene, 8.0) == []
    liked = SimpleNamespace(id="likes", text="Noah's favourite drink is sparkling juice.", kind="semantic",
                            metadata={"relation": "likes", "object": "sparkling_juice"}, score=1.0, relevance=1.0)
    assert g.memory_vetoes(liked, scene, 19.0) == []


def exam_character(exam, perception, memory, replies):
    return Character(load_personality("Caleb"), scripted(*replies, max_repairs=0), memory=memory,
                     config=CharacterConfig(memory=memory is not None), action_space=exam.action_space(),
                     perception=perception, seed=0)


def test_exam_week_scenario_ii_offers_the_student_id_it_remembers(exam, perception, tmp_path):
    from robochar.memory import MemoryStore

    store = MemoryStore(tmp_path / "mem", robot="caleb")
    store.load_seed("data/memories/exam_week_seed.yaml")
    ii = next(s for s in exam.scenarios if s.id == "II")
    ch = exam_character(exam, perception, store, [appraisal_reply(emotion="nervous"),
                                                  reply("hand_over", object="student_id")])
    t = ch.step(exam.percept(ii))
    g = t.grounding
    assert "seed-student-id-last-semester" in [r.id for r in t.retrieved]
    assert g["request"] is None
    assert g["first"] == {"action": "hand_over", "args": {"object": "student_id"}, "source": "memory",
                          "memory_id": "seed-student-id-last-semester", "why": g["first"]["why"], "agreed": True}
    assert t.action_candidates[0][0] == "hand_over"
    assert t.action.args == {"object": "student_id"} and g["followed_memory"] is True
    prompt = ch.llm.calls[-1].messages[-1][1]
    assert "- hand_over(object=student_id):" in prompt and "[you remember: " in prompt


def test_a_robot_without_memory_gets_no_memory_proposals(exam, perception):
    ii = next(s for s in exam.scenarios if s.id == "II")
    ch = exam_character(exam, perception, None, [appraisal_reply(emotion="nervous"), reply("speak_only")])
    t = ch.step(exam.percept(ii))
    assert t.retrieved == [] and t.grounding["proposals"] == [] and t.grounding["vetoes"] == []
    assert t.grounding["first"] is None and t.grounding["followed_memory"] is None
    assert "[you remember:" not in ch.llm.calls[-1].messages[-1][1]
    # only what was retrieved this turn counts: no hits, no proposals
    g = Grounder(exam.action_space())
    assert g.read_memories([], exam.scene_objects, 8.0, {}) == ([], [])


def test_what_a_memory_speaks_against_is_never_given_and_its_named_substitute_is_offered(birthday, perception,
                                                                                       tmp_path):
    store = store_with(tmp_path, [
        {"id": "noah-lemonade", "kind": "semantic", "subject": "Noah", "relation": "dislikes", "object": "lemonade",
         "objects": ["lemonade"], "people": ["Noah"], "importance": 7,
         "text": "Lemonade gives Noah a stomach ache, so he drinks cocoa instead."}])
    # asked for lemonade: the alternative is what the vetoing memory itself names
    llm = scripted(appraisal_reply(), reply("pour", drink="lemonade", container="glass"), max_repairs=0)
    ch = Character(load_personality("Caleb"), llm, memory=store, action_space=birthday.action_space(),
                   perception=perception, seed=0)
    t = ch.step(birthday_percept(birthday, "Could I have a glass of lemonade?"))
    g = t.grounding
    assert g["request"]["vetoed_by"] == "noah-lemonade"
    assert g["first"]["args"]["drink"] == "cocoa"
    # the LLM named the vetoed drink anyway: the first offer replaces it, and a note says which memory spoke
    assert "lemonade" not in t.action.args.values()
    assert any("noah-lemonade" in n for n in g["notes"]), g["notes"]


def test_taking_leave_offers_the_remembered_item_alone(exam):
    from robochar.actions.offers import combine

    grounder = Grounder(exam.action_space())
    scene = list(exam.scene_objects)
    hit = SimpleNamespace(id="id-forgot", kind="episodic", score=1.0, relevance=1.0,
                          text="Last semester Ella forgot her student ID and could not get into the exam.",
                          metadata={"objects": ["student_id"], "source": "seed"})
    g = ground(grounder, "Right, off to the exam.", [hit], scene, 8.0, {}, act="farewell")
    assert g.first["args"] == {"object": "student_id"} and g.first.get("agreed")
    offered = combine([["slide_plate", 1.0], ["speak_only", 0.1]], g, 5, "speak_only", GroundingConfig())
    assert [o[0] for o in offered] == [g.first["action"]]
    # what a person takes along is proposed only as they leave: coming home, the ID is no offer
    g = ground(grounder, "That went so well.", [hit], scene, 8.0, {}, act="statement")
    assert g.first is None and g.proposals == []


def test_what_someone_else_likes_is_no_offer_to_the_speaker(exam):
    grounder = Grounder(exam.action_space())
    scene = list(exam.scene_objects)
    hit = SimpleNamespace(id="mike-likes-juice", kind="semantic", score=1.0, relevance=1.0,
                          text="Mike loves sparkling juice.",
                          metadata={"relation": "likes", "subject": "Mike", "object": "sparkling_juice",
                                    "objects": ["sparkling_juice"]})
    assert grounder.memory_objects(hit, scene, "Ella") == []
    assert grounder.memory_objects(hit, scene, "Mike") == ["sparkling_juice"]


def test_a_remembered_dislike_of_a_container_does_not_refuse_the_drink_asked_for(birthday, perception, tmp_path):
    """Reflection may store "Noah did not like the glass I offered." (he disliked what came in it); the glass that
    ``pour`` binds does not make the robot refuse the lemonade he asks for (it did, on the embedded model)."""
    store = store_with(tmp_path, [
        {"id": "noah-glass", "kind": "semantic", "subject": "Noah", "relation": "dislikes", "object": "glass",
         "objects": ["glass"], "people": ["Noah"], "importance": 7, "text": "Noah did not like the glass I offered."}])
    llm = scripted(appraisal_reply(), reply("pour", drink="lemonade", container="glass"), max_repairs=0)
    ch = Character(load_personality("Caleb"), llm, memory=store, action_space=birthday.action_space(),
                   perception=perception, seed=0)
    t = ch.step(birthday_percept(birthday, "Pour me a lemonade, please."))
    g = t.grounding
    assert g["request"]["args"] == {"drink": "lemonade", "container": "glass"}
    assert "vetoed_by" not in g["request"]
    assert g["first"]["source"] == "request" and g["first"]["args"]["drink"] == "lemonade"
    assert t.action.name == "pour" and t.action.args["drink"] == "lemonade"
