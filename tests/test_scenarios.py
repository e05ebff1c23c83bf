"""Scenario files: the paper's exam week and a user's own file load; every kind of bad file is a clear error."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest
import yaml

from robochar import DATA_DIR
from robochar.experiments.world.scenarios import ScenarioFileError, find_keywords, load_scenario_file

EXAM_WEEK = DATA_DIR / "scenarios" / "exam_week.yaml"
LAB_DEMO = DATA_DIR / "scenarios" / "lab_demo.yaml"
RAW = yaml.safe_load(EXAM_WEEK.read_text(encoding="utf-8"))


def write(tmp_path: Path, data: dict, name: str = "bad.yaml") -> Path:
    path = tmp_path / name
    data = copy.deepcopy(data)
    if isinstance(data.get("seed_memories"), str):  # keep the relative reference valid from the temp folder
        data["seed_memories"] = str((EXAM_WEEK.parent / data["seed_memories"]).resolve())
    path.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True), encoding="utf-8")
    return path


def test_exam_week_has_the_papers_four_scenarios_verbatim():
    sf = load_scenario_file(EXAM_WEEK)
    assert sf.ids == ["I", "II", "III", "IV"]
    words = {s.id: (s.utterance, s.cues) for s in sf.scenarios}
    # The paper's words with its typographic apostrophes normalised to ASCII, the ellipsis kept.
    assert words["I"] == ("It's just too much to review for the fluids final. Why is Mike giving us such a hard time?",
                          "Looks concerned and stressed.")
    assert words["II"] == ("OK, I guess it's time to go\u2026 I'll be back by dinner time.", "Looks nervous and anxious.")
    assert words["III"] == ("That went so well.", "Looks concerned and speaks in a dry and flat voice.")
    assert words["IV"] == ("You won't believe this, Mike curved me!", "Ella returns home and yells with excitement.")
    times = [(s.time.day, s.time.hour) for s in sf.scenarios]
    assert times == [(1, 18.5), (2, 8.0), (2, 16.0), (10, 16.0)]
    assert sf.get("III").gold.intended_meaning.startswith("Sarcasm")
    assert "curved the grades" in sf.get("IV").gold.intended_meaning
    assert sf.seed_memory_path() == (DATA_DIR / "memories" / "exam_week_seed.yaml").resolve()
    assert all(len(s.reference) == 5 for s in sf.scenarios)  # the paper's five robots


def test_percept_is_built_from_the_file():
    sf = load_scenario_file(EXAM_WEEK)
    p = sf.percept(sf.get("II"))
    assert (p.speaker, p.location, p.time.day, p.time.hour) == ("Ella", "kitchen", 2, 8.0)
    assert "student_id" in p.scene_objects and "door" in p.scene_objects


def test_users_own_file_with_inline_memories_loads():
    sf = load_scenario_file(LAB_DEMO)
    assert sf.human.name == "Sam" and sf.ids == ["rehearsal", "demo_day"]
    assert isinstance(sf.seed_memories, list) and sf.seed_memories[0].text.startswith("Sam's robot demo")
    assert sf.seed_memory_path() is None


def test_curly_quotes_are_normalised(tmp_path):
    data = copy.deepcopy(RAW)
    data["scenarios"][0]["utterance"] = "It\u2019s \u201creally\u201d too much"
    sf = load_scenario_file(write(tmp_path, data))
    assert sf.scenarios[0].utterance == "It's \"really\" too much"


@pytest.mark.parametrize("mutate, scenario, field, detail", [
    (lambda d: d["scenarios"][2]["gold"].pop("intended_meaning"), "'III'", "gold.intended_meaning", "missing"),
    (lambda d: d["scenarios"][1].pop("utterance"), "'II'", "utterance", "missing"),
    (lambda d: d["scenarios"][0].__setitem__("scene_objects", ["teapot", "spoon"]), "'I'", "scene_objects",
     "unknown object 'spoon'"),
    (lambda d: d["scenarios"][3]["human"].__setitem__("helpful_actions", ["juggle"]), "'IV'",
     "human.helpful_actions", "unknown action 'juggle'"),
    (lambda d: d["scenarios"][3]["human"].__setitem__("helpful_actions", ["pour:lemonade"]), "'IV'",
     "human.helpful_actions", "unknown object 'lemonade'"),
    (lambda d: d["scenarios"][0]["gold"].__setitem__("valence", 3), "'I'", "gold.valence", "less than or equal"),
    (lambda d: d["scenarios"][1]["time"].__setitem__("hour", 25), "'II'", "time.hour", "less than 24"),
    (lambda d: d["scenarios"][2]["gold"].__setitem__("intended_meanin", "x"), "'III'", "gold.intended_meanin",
     "unknown field"),
    (lambda d: d["scenarios"][2]["reference"][0]["action"].__setitem__("name", "fly"), "'III'",
     "reference[0].action.name", "unknown action 'fly'"),
])
def test_bad_scenario_names_file_scenario_and_field(tmp_path, mutate, scenario, field, detail):
    data = copy.deepcopy(RAW)
    mutate(data)
    path = write(tmp_path, data)
    with pytest.raises(ScenarioFileError) as err:
        load_scenario_file(path)
    msg = str(err.value)
    assert str(path) in msg and f"scenario {scenario}" in msg and f"field '{field}'" in msg and detail in msg, msg


def test_unknown_object_lists_the_allowed_ones(tmp_path):
    data = copy.deepcopy(RAW)
    data["scene_objects"] = ["teapot", "toaster"]
    with pytest.raises(ScenarioFileError, match=r"field 'scene_objects': unknown object 'toaster'.*allowed: cabinet"):
        load_scenario_file(write(tmp_path, data))


@pytest.mark.parametrize("mutate, detail", [
    (lambda d: d.pop("background"), "field 'background': missing required field"),
    (lambda d: d.pop("human"), "field 'human': missing required field"),
    (lambda d: d["human"].pop("name"), "field 'human.name': missing required field"),
    (lambda d: d.__setitem__("version", 7), "unsupported version 7; allowed: 1"),
    (lambda d: d["scenarios"][1].__setitem__("id", "I"), "duplicate scenario id 'I'"),
    (lambda d: d["scenarios"][3]["time"].__setitem__("day", 1), "scenario 'IV': time Day 1 16:00 is not after"),
    (lambda d: d.__setitem__("seed_memories", "no/such/seed.yaml"), "field 'seed_memories': file"),
    (lambda d: d.__setitem__("scenarios", []), "field 'scenarios'"),
])
def test_bad_file_level_fields(tmp_path, mutate, detail):
    data = copy.deepcopy(RAW)
    mutate(data)
    with pytest.raises(ScenarioFileError) as err:
        load_scenario_file(write(tmp_path, data))
    assert detail in str(err.value), str(err.value)


def test_unreadable_files(tmp_path):
    with pytest.raises(ScenarioFileError, match="not found"):
        load_scenario_file(tmp_path / "missing.yaml")
    broken = tmp_path / "broken.yaml"
    broken.write_text("scenarios: [unclosed\n", encoding="utf-8")
    with pytest.raises(ScenarioFileError, match="not valid YAML"):
        load_scenario_file(broken)
    listy = tmp_path / "list.yaml"
    listy.write_text("- a\n- b\n", encoding="utf-8")
    with pytest.raises(ScenarioFileError, match="top level must be a mapping"):
        load_scenario_file(listy)


def test_select_rejects_unknown_ids():
    sf = load_scenario_file(EXAM_WEEK)
    assert [s.id for s in sf.select(["III", "I"])] == ["I", "III"]  # file order: one clock
    with pytest.raises(ValueError, match="allowed: I, II, III, IV"):
        sf.select(["V"])


def test_keywords_are_word_bounded_with_wildcards():
    assert find_keywords("Got your student ID?", ["id", "student id"]) == ["id", "student id"]
    assert find_keywords("I did it, an idea", ["id"]) == []
    assert find_keywords("She is stressed and overwhelmed", ["stress*", "overwhelm*", "calm"]) == ["stress*",
                                                                                                  "overwhelm*"]
    assert find_keywords("your favourite tea", ["favo*rite"]) == ["favo*rite"]


BIRTHDAY = DATA_DIR / "scenarios" / "birthday.yaml"
BIRTHDAY_RAW = yaml.safe_load(BIRTHDAY.read_text(encoding="utf-8"))


def test_a_story_declares_its_own_objects_and_argument_values():
    from robochar.actions.objects import StoryObject

    sf = load_scenario_file(BIRTHDAY)
    assert sf.human.name == "Noah" and sf.ids == ["morning", "party"]
    cake = sf.objects["birthday_cake"]
    assert isinstance(cake, StoryObject) and (cake.kind, cake.shape, cake.size) == ("food", "cylinder", [0.09, 0.06])
    assert sf.argument_values["drink"] == ["cocoa", "lemonade"]
    space = sf.action_space()
    scene = sf.all_scene_objects()
    assert space.allowed_values("drink", scene) == ["cocoa", "lemonade"]  # no teapot or jasmine tea in this kitchen
    assert space.allowed_values("cup_or_glass", scene) == ["cup", "glass", "mug"]
    assert "party_tray" in space.allowed_values("placement_target", scene)
    assert "hamper" in scene and "hamper" not in space.allowed_values("graspable", scene)
    with pytest.raises(ValueError, match=r"'hamper' cannot be grasped \(0.180 m wide"):
        space.validate("hand_over", {"object": "hamper"}, scene)
    # the story's objects exist for this story only
    from robochar.actions import load_action_space

    assert "birthday_cake" not in load_action_space().objects
    assert "birthday_cake" not in load_scenario_file(EXAM_WEEK).action_space().objects


def test_the_package_holds_no_story_facts_the_exam_week_file_does():
    from robochar.actions import load_action_space

    builtin = load_action_space().objects
    assert not [n for n, o in builtin.items() if "Ella" in o["description"]]
    exam = load_scenario_file(EXAM_WEEK).action_space().objects
    assert exam["jasmine_tea"]["description"] == "tin of jasmine tea, Ella's favourite"
    assert exam["jasmine_tea"]["vessel"] == "teapot"  # only the description changes


@pytest.mark.parametrize("mutate, detail", [
    (lambda d: d["objects"]["gift_box"].__setitem__("colur", [1, 0, 0]),
     "object 'gift_box': field 'colur': unknown field; allowed: kind, graspable, shape, size, colour"),
    (lambda d: d["objects"]["gift_box"].__setitem__("kind", "toy"), "object 'gift_box': field 'kind':"),
    (lambda d: d["objects"]["gift_box"].__setitem__("shape", "pyramid"),
     "object 'gift_box': field 'shape': unknown shape 'pyramid'; allowed: box, cylinder, sphere"),
    (lambda d: d["objects"]["gift_box"].__setitem__("size", [0.1, 0.07]),
     "object 'gift_box': field 'size': a box needs size [x, y, z]"),
    (lambda d: d["objects"]["gift_box"].__setitem__("size", [0.3, 0.25, 0.1]),
     "object 'gift_box': field 'graspable': the gripper cannot take it: 0.250 m wide at its narrowest"),
    (lambda d: d["objects"]["gift_box"].__setitem__("mass", 2.5),
     "object 'gift_box': field 'graspable': the gripper cannot take it: 2.50 kg is heavier than"),
    (lambda d: d["objects"]["gift_box"].__setitem__("colour", [2, 0, 0]), "object 'gift_box': field 'colour':"),
    (lambda d: d["objects"]["gift_box"].pop("description"),
     "object 'gift_box': field 'description': missing required field"),
    (lambda d: d["objects"]["mug"].__setitem__("size", [0.1, 0.1]), "object 'mug': field 'size': shape 'cup' is"),
    (lambda d: d["objects"].__setitem__("cup", {"kind": "container"}),
     "object 'cup' is built in; field(s) ['kind'] cannot be set on it; allowed: description"),
    (lambda d: d["objects"]["cocoa"].__setitem__("vessel", "hamper"),
     "object 'cocoa': vessel 'hamper' is not a graspable object"),
    (lambda d: d["argument_values"].__setitem__("drink", ["gift_box"]),
     "field 'argument_values': drink[0]: 'gift_box' is not an object with {'kind': 'drink'}"),
    (lambda d: d["argument_values"].__setitem__("dance_style", ["tango"]),
     "argument type 'dance_style' cannot be extended; allowed: ['cup_or_glass', 'drink', 'placement_target'"),
    (lambda d: d["scene_objects"].append("spoon"), "field 'scene_objects': unknown object 'spoon'"),
])
def test_bad_story_objects_name_file_object_and_field(tmp_path, mutate, detail):
    data = copy.deepcopy(BIRTHDAY_RAW)
    mutate(data)
    path = write(tmp_path, data)
    with pytest.raises(ScenarioFileError) as err:
        load_scenario_file(path)
    assert str(path) in str(err.value) and detail in str(err.value), str(err.value)
