"""Perception of the situation (robochar.perception.situation): the dialogue act of the words and the person's bodily
states from words and cues, and what they change downstream: a plain greeting or request is not read as an emotion,
a tired or hungry person gets a proposal that meets the need. The real embedder; the labelled cases of
data/perception/situation_testset.yaml were written blind to the situation file (bars below set before scoring)."""

from pathlib import Path

import pytest

from robochar import DATA_DIR
from robochar.util import yamlio
from robochar.experiments.world.scenarios import load_scenario_file
from robochar.actions.grounding import Grounder, ground
from robochar.perception import Perception
from robochar.perception.situation import ACTS, SituationConfig, SituationReader, load_situation

TESTSET = DATA_DIR / "perception" / "situation_testset.yaml"
#: Bars fixed before the situation file was first scored on the test set.
ACT_ACCURACY_BAR = 0.8
STATE_F1_BAR = 0.7


def test_a_plain_greeting_or_request_is_read_as_such_not_as_an_emotion(perception):
    for utterance, cues, act in [("Good evening.", "Comes in and puts her bag down.", "greeting"),
                                 ("Could you pass me the salt, please?", "Sits down at the table.", "request"),
                                 ("Hello.", "", "greeting")]:
        f = perception.analyse(utterance, cues)
        assert f.act == act, (utterance, f.act)
        assert not f.sarcasm
        assert abs(f.valence) < 0.2, (utterance, f.valence)
        assert f.emotion not in ("disappointed", "frustrated", "annoyed", "stressed"), (utterance, f.emotion)
        assert "the words are a" in f.summary()


def test_an_emotion_word_keeps_its_emotion_even_in_a_greeting(perception):
    f = perception.analyse("Hi! I'm so excited, I got the job!", "Beaming.")
    assert f.act == "greeting"
    assert f.valence > 0.3 and f.emotion in ("excited", "happy")


def test_tiredness_hunger_and_relief_are_read_from_cues_and_words(perception):
    assert "tired" in perception.analyse("Hey.", "Yawns widely and rubs her eyes.").states
    assert "hungry" in perception.analyse("I haven't eaten all day.", "").states
    relieved = perception.analyse("", "Lets out a long breath; her shoulders drop.")
    assert "relieved" in relieved.states and relieved.valence > 0
    assert perception.analyse("I'm not tired at all.", "").states == []
    tired = perception.analyse("Evening.", "Looks exhausted.")
    assert tired.emotion != "disappointed" and "tired" in tired.states


def _score(reader, perception):
    cases = yamlio.safe_load(TESTSET.read_text())["cases"]
    acts = tp = fp = fn = 0
    for c in cases:
        f = perception.analyse(c["utterance"], c["cues"])
        acts += f.act == c["act"]
        gold, got = set(c["states"]), set(f.states)
        tp, fp, fn = tp + len(gold & got), fp + len(got - gold), fn + len(gold - got)
    precision, recall = tp / max(1, tp + fp), tp / max(1, tp + fn)
    return acts / len(cases), 2 * precision * recall / max(1e-9, precision + recall), len(cases)


def test_the_situation_file_reads_the_blind_test_set(perception):
    act_accuracy, state_f1, n = _score(None, perception)
    assert n >= 80
    assert act_accuracy >= ACT_ACCURACY_BAR, act_accuracy
    assert state_f1 >= STATE_F1_BAR, state_f1


def test_a_bad_situation_file_names_the_field(tmp_path):
    bad = tmp_path / "situation.yaml"
    bad.write_text("version: 1\nacts: {greet: ['^hi']}\nstates: {tired: {terms: [tired]}}\n")
    with pytest.raises(ValueError, match=r"unknown acts \['greet'\]; allowed: \['greeting'"):
        load_situation(str(bad))
    bad.write_text("version: 1\nacts: {greeting: ['^hi']}\nstates: {tired: {terms: [tired]}}\n")
    with pytest.raises(ValueError, match=r"state 'tired': missing fields \['arousal', 'needs', 'prototypes'"):
        load_situation(str(bad))
    with pytest.raises(ValueError, match="prototype_min"):
        SituationConfig(prototype_min=0.0)
    assert set(load_situation()["acts"]) <= set(ACTS)


def test_a_perceived_state_proposes_what_meets_the_need():
    sfile = load_scenario_file(DATA_DIR / "scenarios" / "birthday.yaml")
    space = sfile.action_space()
    scene = list(sfile.scene_objects)
    grounder = Grounder(space)
    needs = load_situation()["states"]["hungry"]["needs"]
    g = ground(grounder, "I'm starving.", [], scene, 12.0, {}, states=["hungry"], needs=needs)
    assert g.states == ["hungry"]
    assert g.perceived, "a hungry person in a kitchen with a cake gets food proposed"
    first = g.first
    assert first["source"] == "perception"
    assert space.objects[next(iter(first["args"].values()))]["kind"] == "food"
    # a request still comes first
    g = ground(grounder, "Could you pour me a lemonade?", [], scene, 12.0, {}, states=["hungry"], needs=needs)
    assert g.first["source"] == "request"


def test_words_alone_the_layer_defers_to_the_words_head(perception):
    """Issue 36: without cues the words head has read the very words the situation reads. The layer moves the
    category only as far as the head reads them as neutral (not at all below ``plain_words_min``) and leaves the
    valence to the words; with cues it moves the reading as before (the tests above)."""
    from dataclasses import replace

    off = Perception(replace(perception.config, situation=False), embedder=perception._embedder)
    what = perception.analyse("What?!", "")
    assert what.act == "question" and what.emotion == off.analyse("What?!", "").emotion != "neutral"
    bye = perception.analyse("Goodbye.", "")
    assert bye.act == "farewell" and bye.emotion == "neutral" and abs(bye.valence) < 0.2
    for utterance in ("What?!", "Goodbye.", "Good evening.", "I haven't eaten all day.", "Could you pass the salt?"):
        assert perception.analyse(utterance, "").valence == off.analyse(utterance, "").valence, utterance
    assert perception.analyse("I haven't eaten all day.", "").states == ["hungry"]
    with pytest.raises(ValueError, match=r"plain_words_min must be in \[0, 1\], got 1.5"):
        Perception(replace(perception.config, plain_words_min=1.5), embedder=perception._embedder)


#: Words of the needs lists that are also (part of) an object name of a scenario file, allowed because they are the
#: general English word for their kind, with the reason. Anything else a story names is not a general rule.
GENERAL_NEEDS = {
    "water": "what a thirsty or unwell person is given, in any kitchen (the allotment's bottle of still water is one)",
    "tea": "the kind of hot drink (the stories' jasmine_tea and chamomile are varieties of it)",
    "snack": "the kind word for a small bite between meals (the exam week's snack_box holds some)",
    "soup": "English's standard food for a cold, an illness or hunger (the night shift's soup_bowl is lentil soup)",
    "juice": "a kind of cold drink (the exam week's sparkling_juice is one)",
    "energy": "what a tired person lacks, not an item (the exam week's energy_bar names it)",
}
#: Vessels and appliances meet no need, and matched story items through their descriptions ("bottle of lemonade").
VESSELS = {"glass", "bottle", "mug", "cup", "bowl", "plate", "kettle", "teapot", "pot", "tin", "tray", "box", "jar"}


def test_needs_lists_name_no_story_object():
    """The needs lists are general rules: no need is an object name of a scenario file (data/scenarios/*.yaml, the
    top level only) or a word of one, except the general words of GENERAL_NEEDS; no need is a vessel."""
    objects = set()
    for path in sorted((DATA_DIR / "scenarios").glob("*.yaml")):
        sfile = load_scenario_file(path)
        objects |= set(sfile.objects) | set(sfile.scene_objects)
    assert {"lemonade", "cocoa", "milk", "chamomile", "sandwich", "birthday_cake"} <= objects
    names = {o.replace("_", " ") for o in objects}
    name_words = {w for n in names for w in n.split()}
    used = set()
    for state, entry in load_situation()["states"].items():
        for need in entry["needs"]:
            need = need.lower()
            for word in [need] + need.split():
                if word in names | name_words:
                    assert word in GENERAL_NEEDS, f"{state}: need {need!r} is a story object's name ({word!r})"
                    used.add(word)
                assert word not in VESSELS, f"{state}: need {need!r} is a vessel"
    assert used == set(GENERAL_NEEDS), f"allowed but not needed: {sorted(set(GENERAL_NEEDS) - used)}"


def test_situation_reader_reports_its_evidence():
    from robochar.embeddings import get_embedder

    reader = SituationReader(get_embedder())
    r = reader.read("I could eat a horse.", "Her stomach growls.")
    assert "hungry" in r.states and r.evidence["hungry"] and r.needs
    assert r.valence is not None and Path(SituationConfig().path).name == "situation.yaml"


# Leave-taking in more general forms and from the cues (round 4): sentences of no story.
@pytest.mark.parametrize("utterance", ["Off I go to see the dentist.", "Right, Sam and I are off.",
                                       "Me and this one are braving the rain. Wish us luck.",
                                       "We'd better make a move."])
def test_more_forms_of_leave_taking_are_farewells(utterance):
    from robochar.perception.situation import act_of
    assert act_of(utterance) == "farewell"


@pytest.mark.parametrize("cues, leaving", [("Pulls on her coat and grabs her keys.", True),
                                           ("A taxi honks outside.", True), ("Heads for the door with the dog.", True),
                                           ("Takes off her coat and sits.", False), ("Puts the plate down.", False),
                                           ("Stands at the window, not heading for the door.", False)])
def test_cues_of_leaving_are_read(cues, leaving):
    from robochar.perception.situation import leaving_in
    assert bool(leaving_in(cues)) is leaving
