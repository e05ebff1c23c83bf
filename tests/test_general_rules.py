"""General rules only (issue 36, item 5): every rule of perception's situation reading and of grounding, tested on
a story none of them was written from (docs/pipeline.md, "The rules, in general terms", names the test of each).

The story is written here, for these tests, and built in a temporary folder: Tariq, a bus mechanic on early shifts,
his own kitchen objects (a thermos, a lunch box, a tin of mint tea, a jar of instant coffee, a jar of chicory, a bottle
of water, a packet of biscuits, his work gloves, a green mug) and what the robot remembers of him (no caffeine after
3 pm, he dislikes the green mug, he likes mint tea, he always forgets his gloves, his daughter Amal visits on
Sundays). Nothing of it is in data/. Real classes throughout: the scenario loader, a real MemoryStore in tmp dirs, the
offline embedder, Perception, a Character with the scripted backend. A test marked xfail(strict) is a rule that fails
on this story: a defect of the rule, reported, not fixed here (the code is not this file's to change).
"""

from __future__ import annotations

import json
from types import SimpleNamespace

import pytest
import yaml

from robochar.actions import ActionChoice, RankConfig
from robochar.actions.grounding import Grounder, GroundingConfig, ground
from robochar.actions.offers import advice_text, combine, follow, hard_vetoes
from robochar.character import Character, CharacterConfig
from robochar.experiments import load_scenario_file
from robochar.memory import MemoryStore
from robochar.perception.situation import SituationReader, act_of, load_situation
from robochar.personality import load_personality
from robochar.util.clock import SimTime
from test_character import appraisal_reply, scripted

#: The coffee as a story writer describes it (neutral words, data/scenarios/README.md) and as one that names its caffeine.
PLAIN_COFFEE = 'description: "jar of instant coffee"'
CAFFEINE_COFFEE = 'description: "jar of instant coffee, with caffeine"'

STORY = """\
# Written for tests/test_general_rules.py: a person and a home unlike the project's stories.
version: 1
name: depot_mornings
title: "Early shifts: Tariq and his kitchen robot"
source: "tests/test_general_rules.py"
location: kitchen
background: |
  Tariq is a bus mechanic at the city depot and works early shifts. Caffeine after 3 pm keeps him awake, so he has
  none after then. He likes mint tea and cannot stand the green mug. He always forgets his work gloves. His daughter
  Amal visits on Sundays.
seed_memories:
  - {id: tq-caffeine, kind: semantic, text: "Tariq must not have caffeine after 3 pm because of his sleep.",
     importance: 8, people: [Tariq], subject: Tariq}
  - {id: tq-green-mug, kind: semantic, text: "Tariq dislikes the green mug.", importance: 5, people: [Tariq],
     objects: [green_mug], subject: Tariq, relation: dislikes, object: green_mug}
  - {id: tq-mint, kind: semantic, text: "Tariq likes mint tea.", importance: 5, people: [Tariq], objects: [mint_tea],
     subject: Tariq, relation: likes, object: mint_tea}
  - {id: tq-gloves, kind: episodic, text: "Tariq always forgets his work gloves.", importance: 6, valence: -0.3,
     people: [Tariq], objects: [work_gloves]}
  - {id: tq-amal, kind: semantic, text: "Amal is Tariq's daughter; she visits on Sundays.", importance: 4,
     people: [Tariq, Amal], subject: Amal, relation: family, object: Tariq}
objects:
  thermos:      {kind: container, graspable: true, shape: cylinder, size: [0.08, 0.25], colour: [0.6, 0.6, 0.65],
                 description: "steel flask that keeps drinks hot"}
  green_mug:    {kind: container, graspable: true, shape: cup, colour: [0.1, 0.6, 0.2], description: "green enamel mug"}
  coffee:       {kind: drink, graspable: true, shape: cylinder, size: [0.07, 0.1], colour: [0.3, 0.2, 0.1],
                 vessel: kettle, description: "jar of instant coffee"}
  chicory:      {kind: drink, graspable: true, shape: cylinder, size: [0.07, 0.1], colour: [0.45, 0.3, 0.15],
                 vessel: kettle, description: "jar of roasted chicory, a coffee substitute"}
  water_bottle: {kind: drink, graspable: true, shape: cylinder, size: [0.065, 0.2], colour: [0.7, 0.85, 1.0, 0.6],
                 description: "bottle of tap water"}
  mint_tea:     {kind: drink, graspable: true, shape: cylinder, size: [0.065, 0.09], colour: [0.4, 0.8, 0.5],
                 vessel: kettle, description: "tin of dried mint leaves for tea"}
  lunch_box:    {kind: food, graspable: true, shape: box, size: [0.12, 0.09, 0.06], colour: [0.2, 0.5, 0.8],
                 description: "plastic box packed with rice and chicken"}
  biscuits:     {kind: food, graspable: true, shape: box, size: [0.06, 0.13, 0.05], colour: [0.85, 0.65, 0.35],
                 description: "packet of oat biscuits"}
  work_gloves:  {kind: item, graspable: true, shape: box, size: [0.1, 0.06, 0.03], colour: [0.9, 0.6, 0.1],
                 description: "pair of thick orange work gloves"}
argument_values:
  drink: [coffee, chicory, water_bottle, mint_tea]
  cup_or_glass: [green_mug, thermos]
  servable: [lunch_box, biscuits]
scene_objects: [kettle, cup, door, thermos, green_mug, coffee, chicory, water_bottle, mint_tea, lunch_box, biscuits,
                work_gloves]
human:
  name: Tariq
  persona: Tariq, a bus mechanic in his forties on early shifts, quiet and dry, likes things done without fuss.
  needs: [a quick start to the day, rest after his shift]
  likes: [mint tea]
  helpful: [gloves, here you go]
  annoying: [detected, input]
scenarios:
  - id: leaving
    title: "Day 1, 05:10 - Tariq leaves for the depot"
    time: {day: 1, hour: 5.2}
    utterance: "Right, I'm off to the depot."
    cues: "Zips up his jacket by the door."
    gold:
      emotion: neutral
      emotion_keywords: [calm, neutral]
      valence: 0.0
      arousal: 0.3
      literal_meaning: "Tariq is leaving for work."
      intended_meaning: "He is leaving for his shift and will need his gloves."
      meaning_keywords: [gloves]
    human:
      needs: "His work gloves."
      helpful_actions: ["hand_over:work_gloves"]
      needed_objects: [work_gloves]
  - id: coffee
    title: "Day 1, 16:00 - Tariq asks for a coffee"
    time: {day: 1, hour: 16.0}
    utterance: "Could you make me a coffee?"
    cues: "Sits down at the table."
    gold:
      emotion: tired
      emotion_keywords: [tired]
      valence: -0.1
      arousal: 0.2
      literal_meaning: "Tariq asks for a coffee."
      intended_meaning: "He wants a hot drink, but caffeine now would keep him awake."
      meaning_keywords: [mint tea, instead]
      request: brew_drink:coffee
    human:
      needs: "A hot drink without caffeine."
      helpful_actions: ["brew_drink:mint_tea"]
"""

STATES = load_situation()["states"]


def write_seed(path, memories) -> MemoryStore:
    path.mkdir(parents=True, exist_ok=True)
    seed = path / "seed.yaml"
    seed.write_text(yaml.safe_dump({"memories": memories}), encoding="utf-8")
    store = MemoryStore(path / "memory", robot="test")
    store.load_seed(seed)
    return store


def seeds(sfile) -> list[dict]:
    return [m.model_dump() for m in sfile.seed_memories]


@pytest.fixture(scope="module")
def story(tmp_path_factory):
    """The story as written (coffee described in neutral words) and a copy whose coffee names its caffeine."""
    d = tmp_path_factory.mktemp("depot")
    assert STORY.count(PLAIN_COFFEE) == 1
    (d / "depot.yaml").write_text(STORY, encoding="utf-8")
    (d / "depot_caffeine.yaml").write_text(STORY.replace(PLAIN_COFFEE, CAFFEINE_COFFEE), encoding="utf-8")
    plain, caf = load_scenario_file(d / "depot.yaml"), load_scenario_file(d / "depot_caffeine.yaml")
    return SimpleNamespace(plain=plain, caf=caf, scene=list(plain.scene_objects),
                           g=Grounder(plain.action_space()), gc=Grounder(caf.action_space()))


@pytest.fixture(scope="module")
def mem(story, tmp_path_factory):
    """Tariq's seed memories as a real store returns them (id -> Retrieved)."""
    store = write_seed(tmp_path_factory.mktemp("tariq_memory"), seeds(story.plain))
    hits = {h.id: h for h in store.retrieve("Tariq", now=SimTime(1, 12.0), k=10, refresh=False)}
    assert set(hits) == {"tq-caffeine", "tq-green-mug", "tq-mint", "tq-gloves", "tq-amal"}
    return hits


def reply(name, **args) -> str:
    return json.dumps({"thought": "He spoke to me, so I will act on it.", "action": {"name": name, **args}})


def turn(sfile, perception, utterance, cues, hour, store=None, action=("speak_only", {}), config=None):
    """One Character step (Caleb, scripted LLM: a neutral appraisal, then ``action``)."""
    config = config or CharacterConfig(memory=store is not None)
    ch = Character(load_personality("Caleb"), scripted(appraisal_reply(emotion="neutral"), reply(action[0], **action[1]),
                                                       max_repairs=0),
                   memory=store, config=config, action_space=sfile.action_space(), perception=perception, seed=0)
    p = sfile.percept(sfile.scenarios[0])
    p.utterance, p.cues, p.time = utterance, cues, SimTime(1, hour)
    return ch.step(p)


def offered(trace) -> list[str]:
    return [c[0] for c in trace.action_candidates]


def plan_kinds(trace) -> list[str]:
    """The speech acts the voice said this turn (its record, ``StepTrace.speech_plan``)."""
    return list((trace.speech_plan or {}).get("acts", []))


# ================================================================================ perception's situation
@pytest.mark.parametrize("utterance, act", [
    ("Morning!", "greeting"), ("Hiya.", "greeting"), ("Evening, robot.", "greeting"), ("Hi, I'm home.", "greeting"),
    ("How are you doing?", "greeting"),
    ("Thanks.", "thanks"), ("Cheers, mate.", "thanks"), ("Much appreciated.", "thanks"),
    ("Thank you, that's kind of you.", "thanks"),
    # a hello or thanks that asks for something is a request
    ("Hi, could you pass the biscuits?", "request"), ("Thanks, could I have the biscuits?", "request"),
    ("Is the kettle on?", "question"), ("What time does the depot open?", "question"),
    ("The brakes on the 47 went again.", "statement"),
])
def test_greetings_thanks_questions_and_statements_are_read_as_such(utterance, act):
    assert act_of(utterance) == act, utterance


@pytest.mark.parametrize("utterance", [
    "It's time to go.", "Well, it's time to go.", "I'll be back by seven.", "I'll be back around six.",
    "I'm off.", "Right, I'm off to the depot.", "OK, I'm off to the garage.", "Wish me luck.",
    "Wish me luck with the inspection!", "See you tonight.", "I'm heading out.",
    "Time to go.", "Right, time to go.", "Anyway, I'm off to the depot.", "I should be back by half six.",
])
def test_farewell_forms_are_read_as_leave_taking(utterance):
    assert act_of(utterance) == "farewell", utterance


@pytest.mark.parametrize("utterance", [
    "Can you believe it? The 47 broke down again.", "Can you believe they want the 47 back by six?",
    "Could you imagine that?", "Give me a break.", "Tell me about it.", "Would you look at that.", "Oh, please.",
    "The brakes on the 47 went again.",                                                  # no marker at all
])
def test_rhetorical_forms_are_no_request(story, utterance):
    """A rhetorical "can you believe it" looks like a request and is none, nor are words without a marker: neither
    perception nor grounding reads one (while the same opener with a verb of service is one)."""
    assert act_of(utterance) != "request", utterance
    assert story.g.read_request(utterance, story.scene) is None, utterance
    assert act_of("Can you pass me the biscuits?") == "request"


def test_a_wish_for_something_is_a_request_act(story):
    assert story.g.read_request("I'd like something to drink.", story.scene) is not None
    assert act_of("I'd like something to drink.") == "request"


@pytest.fixture(scope="module")
def reader():
    from robochar.embeddings import get_embedder

    return SituationReader(get_embedder())


def test_states_are_read_from_words_and_cues_and_not_from_negations(reader):
    assert reader.read("Evening.", "Yawns over the bus timetable.").states == ["tired"]
    assert reader.read("I've been under a bus since five, I'm knackered.", "").states == ["tired"]
    assert reader.read("I skipped lunch at the depot.", "").states == ["hungry"]
    assert reader.read("", "Comes in from the yard, teeth chattering.").states == ["cold"]
    assert reader.read("I'm parched.", "").states == ["thirsty"]
    # a negation before a term, a phrase holding a term that does not mean the state
    assert reader.read("I'm not tired.", "").states == []
    assert reader.read("I'm tired of this timetable.", "").states == []
    r = reader.read("I skipped lunch at the depot.", "")
    assert r.needs == STATES["hungry"]["needs"] and r.evidence == {"hungry": ["skipped lunch"]}


def test_a_state_read_only_by_the_back_off_does_not_shape_the_offer(story, reader, perception):
    """No state term: the nearest prototype gives the state (evidence "~..."), but grounding only takes states a term
    showed, so the back-off alone proposes nothing; the same greeting with a yawn gets the tired person's tea."""
    cue = "Rests his head on the table, eyes half shut."
    r = reader.read("Evening.", cue)
    assert r.states == ["tired"] and r.evidence["tired"][0].startswith("~")
    t = turn(story.plain, perception, "Evening.", cue, 18.0)
    assert "tired" in t.perception.states
    assert t.grounding["states"] == [] and t.grounding["perceived"] == []
    t = turn(story.plain, perception, "Evening.", "Yawns over the bus timetable.", 18.0)
    assert t.grounding["states"] == ["tired"]
    assert t.grounding["first"]["source"] == "perception"
    assert t.grounding["first"]["args"] == {"drink": "mint_tea"}  # "tea" is a word of the tired list


def test_the_needs_lists_meet_a_new_kitchen_by_general_words(story):
    """Each state proposes Tariq's objects by the general words of its list (tea, coffee; food, lunch, biscuits;
    water), never a vessel (the thermos "keeps drinks hot", but a container meets no need)."""
    def perceived(state, hour=10.0, hits=()):
        g = ground(story.g, "", list(hits), story.scene, hour, {}, states=[state], needs=STATES[state]["needs"])
        return g, [(p["action"], p["args"]) for p in g.perceived]

    g, tired = perceived("tired")
    assert tired[0] == ("brew_drink", {"drink": "mint_tea"}) and ("brew_drink", {"drink": "coffee"}) in tired
    assert g.first["source"] == "perception" and g.first["args"] == {"drink": "mint_tea"}
    _, hungry = perceived("hungry")
    assert hungry and all(story.g.space.objects[a["object"]]["kind"] == "food" for _, a in hungry)
    assert {a["object"] for _, a in hungry} == {"lunch_box", "biscuits"}
    _, thirsty = perceived("thirsty")
    assert thirsty[0] == ("pour", {"drink": "water_bottle", "container": "cup"})
    for state in STATES:
        _, props = perceived(state)
        used = {v for _, a in props for v in a.values()} - {"cup"}
        assert not used & {"thermos", "green_mug", "kettle", "door"}, (state, used)
    _, cold = perceived("cold")
    assert ("brew_drink", {"drink": "mint_tea"}) in cold


# ================================================================================ grounding: requests
@pytest.mark.parametrize("utterance, action, args", [
    ("Make me a mint tea.", "brew_drink", {"drink": "mint_tea"}),                               # imperative
    ("Can you pour me some water?", "pour", {"drink": "water_bottle", "container": "cup"}),     # can you
    ("Could you hand me my work gloves?", "hand_over", {"object": "work_gloves"}),              # could you
    ("Would you make me a chicory?", "brew_drink", {"drink": "chicory"}),                       # would you
    ("I'd like a mint tea.", "brew_drink", {"drink": "mint_tea"}),                              # I'd like
    ("Could I have the biscuits?", "serve_dish", {"object": "biscuits"}),                       # could I have
    ("The lunch box, please.", "serve_dish", {"object": "lunch_box"}),                          # please
    ("Morning! Could you make me a coffee?", "brew_drink", {"drink": "coffee"}),                # a later clause
])
def test_request_forms_are_read_as_requests(story, utterance, action, args):
    got = story.g.read_request(utterance, story.scene)
    assert got is not None and (got["action"], got["args"]) == (action, args), got
    assert act_of(utterance) == "request"


def test_objects_are_matched_by_name_description_and_kind(story):
    def match(*words):
        return story.g.match_objects(list(words), "", story.scene, semantic=False)

    assert match("mint", "tea")[0] == (1.0, "mint_tea")           # every word of the name
    assert match("gloves") == [(0.7, "work_gloves")]              # one word of the name
    steel = match("steel", "flask")                               # words of the description only
    assert [o for _, o in steel] == ["thermos"] and 0 < steel[0][0] < 0.6
    assert [o for _, o in match("enamel")] == ["green_mug"]
    assert sorted(o for _, o in match("something", "to", "eat")) == ["biscuits", "lunch_box"]  # the kind's words
    assert (story.g.read_request("Hand me the steel flask.", story.scene) or {}).get("args") == {"object": "thermos"}
    assert (story.g.read_request("Pass me the enamel one.", story.scene) or {}).get("args") == {"object": "green_mug"}


def test_a_kind_word_asks_for_any_object_of_its_kind_and_memory_picks_the_liked_one(story, mem):
    eat = story.g.read_request("Could you get me something to eat?", story.scene)
    assert eat["action"] == "serve_dish" and story.g.space.objects[eat["args"]["object"]]["kind"] == "food"
    assert eat["specific"] is False
    # "something to drink" names no drink: the one a memory says he likes, not the first in the kitchen
    alone = ground(story.g, "I'd like something to drink.", [], story.scene, 10.0, {}, speaker="Tariq")
    assert alone.request["args"] == {"drink": "coffee"} and "memory_id" not in alone.request
    liked = ground(story.g, "I'd like something to drink.", [mem["tq-mint"]], story.scene, 10.0, {}, speaker="Tariq")
    assert liked.request["args"] == {"drink": "mint_tea"} and liked.request["memory_id"] == "tq-mint"
    # a specific request keeps what was asked for
    asked = ground(story.g, "Could you make me a chicory?", [mem["tq-mint"]], story.scene, 10.0, {}, speaker="Tariq")
    assert asked.request["args"] == {"drink": "chicory"}


# ================================================================================ grounding: vetoes
@pytest.mark.xfail(strict=True, reason=(
    "defect: a rule's term ('no caffeine') vetoes only objects whose description holds the word or whose text the "
    "embedder puts at cosine >= 0.5 from the term; 'jar of instant coffee' is at 0.36 from 'have caffeine' (the "
    "verb after the negation is taken as part of the term) and 0.48 from 'caffeine' alone, so the robot brews "
    "Tariq a coffee at 4 pm"))
def test_the_caffeine_rule_vetoes_a_plainly_described_coffee_after_3_pm_but_not_before(story, mem):
    rule = mem["tq-caffeine"]
    assert [v["object"] for v in story.g.memory_vetoes(rule, story.scene, 16.0)] == ["coffee"]
    assert story.g.memory_vetoes(rule, story.scene, 10.0) == []


def test_a_rule_vetoes_after_its_hour_only_by_the_description_or_by_name(story, mem):
    """The same rule, on the copy whose coffee names its caffeine: vetoed at 16:00, not at 10:00, nothing else
    (not the mint tea, the chicory or the water); a rule that names the object vetoes it on the plain story too."""
    rule = mem["tq-caffeine"]
    late = story.gc.memory_vetoes(rule, story.scene, 16.0)
    assert [(v["object"], v["hard"]) for v in late] == [("coffee", True)]
    assert story.gc.memory_vetoes(rule, story.scene, 10.0) == []
    named = SimpleNamespace(id="coffee-rule", kind="semantic", score=1.0, metadata={"kind": "semantic"},
                            text="Tariq must not drink coffee after 3 pm.")
    assert [v["object"] for v in story.g.memory_vetoes(named, story.scene, 16.0)] == ["coffee"]
    assert story.g.memory_vetoes(named, story.scene, 14.5) == []
    # the robot's own words in an episode are no rule
    own = SimpleNamespace(id="own", kind="episodic", score=1.0, text="I can't make you coffee after 3 pm.",
                          metadata={"source": "turn", "objects": ["coffee"]})
    assert story.g.memory_vetoes(own, story.scene, 16.0) == []


def test_a_dislike_is_advice_and_a_negated_rule_is_hard(story, mem):
    g = ground(story.gc, "Could you make me a coffee?", [mem["tq-caffeine"], mem["tq-green-mug"], mem["tq-mint"]],
               story.scene, 16.0, {}, speaker="Tariq")
    by = {v["object"]: v for v in g.vetoes}
    assert by["green_mug"]["hard"] is False and by["coffee"]["hard"] is True
    assert set(hard_vetoes(g)) == {"coffee"}
    space = story.caf.action_space()
    # an LLM that leads keeps its choice unless it gives what a rule forbids
    kept = follow(ActionChoice("pour", {"drink": "water_bottle", "container": "green_mug"}), g, space, story.scene,
                  keep_args=True)
    assert kept.args == {"drink": "water_bottle", "container": "green_mug"}
    fixed = follow(ActionChoice("brew_drink", {"drink": "coffee"}), g, space, story.scene, keep_args=True)
    assert fixed.args == {"drink": "mint_tea"} and any("tq-caffeine" in n for n in g.notes)
    advice = advice_text(g, space)
    assert "do not give coffee: Tariq must not have caffeine after 3 pm" in advice
    assert "do not give green_mug" in advice and "brew_drink(drink=mint_tea)" in advice


def test_only_what_is_offered_can_veto_a_request(story, mem):
    """The disliked green mug a drink is poured into does not refuse the drink; a disliked drink does."""
    hits = [mem["tq-green-mug"]]
    water = ground(story.g, "Pour me some water in the green mug, please.", hits, story.scene, 10.0, {},
                   speaker="Tariq")
    assert water.request["args"] == {"drink": "water_bottle", "container": "green_mug"}
    assert "vetoed_by" not in water.request and water.first["source"] == "request"
    assert water.first["args"]["container"] == "green_mug" and water.vetoes[0]["object"] == "green_mug"
    no_cup = [o for o in story.scene if o != "cup"]  # no cup to brew into: the tea is poured into the mug
    tea = ground(story.g, "Pour me a mint tea in the green mug, please.", hits, no_cup, 10.0, {}, speaker="Tariq")
    assert (tea.first["source"], tea.first["action"]) == ("request", "pour")
    assert tea.first["args"] == {"drink": "mint_tea", "container": "green_mug"}
    assert "vetoed_by" not in tea.request
    chicory = SimpleNamespace(id="no-chicory", kind="semantic", score=1.0, text="Tariq dislikes chicory.",
                              metadata={"kind": "semantic", "relation": "dislikes", "subject": "Tariq",
                                        "object": "chicory", "objects": ["chicory"]})
    refused = ground(story.g, "Would you make me a chicory?", [chicory], story.scene, 10.0, {}, speaker="Tariq")
    assert refused.request["vetoed_by"] == "no-chicory" and refused.first["args"] != {"drink": "chicory"}


def test_the_alternative_is_a_liked_drink_of_the_same_kind(story, mem):
    rule, mint = mem["tq-caffeine"], mem["tq-mint"]
    g = ground(story.gc, "Could you make me a coffee?", [rule, mint], story.scene, 16.0, {}, speaker="Tariq")
    assert g.request["vetoed_by"] == "tq-caffeine" and "caffeine after 3 pm" in g.request["reason"]
    assert g.request["alternative"] == {"action": "brew_drink", "args": {"drink": "mint_tea"}}
    assert g.first["args"] == {"drink": "mint_tea"} and "caffeine" in g.first["why"]
    # nothing liked recalled: the most similar drink of the kind (the chicory), never the vetoed one
    g = ground(story.gc, "Could you make me a coffee?", [rule], story.scene, 16.0, {}, speaker="Tariq")
    assert g.request["alternative"] == {"action": "brew_drink", "args": {"drink": "chicory"}}
    # before 3 pm the coffee is made
    g = ground(story.gc, "Could you make me a coffee?", [rule, mint], story.scene, 10.0, {}, speaker="Tariq")
    assert "vetoed_by" not in g.request and g.first["args"] == {"drink": "coffee"}


# ================================================================================ grounding: memory proposals
def test_memories_propose_what_the_person_likes_or_needs_and_nothing_else(story, mem):
    g, scene = story.g, story.scene
    assert g.memory_objects(mem["tq-mint"], scene, "Tariq") == ["mint_tea"]          # a liked object
    assert g.memory_objects(mem["tq-gloves"], scene, "Tariq") == ["work_gloves"]     # a seed episode's object
    assert g.memory_objects(mem["tq-amal"], scene, "Tariq") == []                    # a person's fact
    assert g.memory_objects(mem["tq-green-mug"], scene, "Tariq") == []               # a dislike
    assert g.memory_objects(mem["tq-caffeine"], scene, "Tariq") == []                # a rule
    amal = SimpleNamespace(id="amal-biscuits", kind="semantic", score=1.0, text="Amal loves the oat biscuits.",
                           metadata={"relation": "likes", "subject": "Amal", "object": "biscuits"})
    assert g.memory_objects(amal, scene, "Tariq") == [] and g.memory_objects(amal, scene, "Amal") == ["biscuits"]
    flask = SimpleNamespace(id="likes-flask", kind="semantic", score=1.0, text="Tariq likes his thermos.",
                            metadata={"relation": "likes", "subject": "Tariq", "object": "thermos"})
    assert g.memory_objects(flask, scene, "Tariq") == []                             # a container is not offered

    def own(valence):
        return SimpleNamespace(id=f"turn-{valence}", kind="episodic", score=0.8, text="I slid the biscuits over.",
                               metadata={"source": "turn", "objects": ["biscuits"], "has_reaction": True,
                                         "reaction_valence": valence})
    assert g.memory_objects(own(0.6), scene, "Tariq") == ["biscuits"] and g.memory_objects(own(0.1), scene) == []
    props, _ = g.read_memories([own(0.6), mem["tq-mint"]], scene, 10.0, {"serve_dish": 0.2, "brew_drink": 0.2},
                               "Tariq")
    turn_p = next(p for p in props if p["memory_id"] == "turn-0.6")
    assert turn_p["score"] == pytest.approx((0.8 + 0.2) * GroundingConfig().own_turn_weight)


def test_a_seed_fact_stored_with_objects_proposes_them(story, tmp_path):
    store = write_seed(tmp_path, [{"id": "tq-gloves-fact", "kind": "semantic", "people": ["Tariq"],
                                   "text": "Tariq always forgets his work gloves.", "objects": ["work_gloves"]}])
    hit = store.retrieve("gloves", now=SimTime(1, 5.0), k=1, refresh=False)[0]
    assert story.g.memory_objects(hit, story.scene, "Tariq") == ["work_gloves"]
    g = ground(story.g, "Right, I'm off to the depot.", [hit], story.scene, 5.2, {}, act="farewell", speaker="Tariq")
    assert g.first["args"] == {"object": "work_gloves"}


def test_items_to_take_along_are_proposed_only_as_he_leaves(story, mem):
    hits = [mem["tq-mint"], mem["tq-gloves"]]
    for words in ("Right, I'm off to the depot.", "I'll be back around six."):
        assert act_of(words) == "farewell"
        g = ground(story.g, words, hits, story.scene, 5.2, {}, act="farewell", speaker="Tariq")
        assert g.first["action"] == "hand_over" and g.first["args"] == {"object": "work_gloves"}
        assert g.first.get("agreed") is True
        assert [o[0] for o in combine([["dance", 0.9], ["speak_only", 0.1]], g, 5, "speak_only",
                                      GroundingConfig())] == ["hand_over"]
    for words, act in (("Hi, I'm home.", "greeting"), ("The brakes on the 47 went again.", "statement")):
        g = ground(story.g, words, hits, story.scene, 15.5, {}, act=act, speaker="Tariq")
        assert all(p["args"] != {"object": "work_gloves"} for p in g.proposals), words
        assert g.first["args"] == {"drink": "mint_tea"}


def test_an_agreed_offer_is_made_alone(story, mem):
    """A memory's proposal that is also what the state needs (the mint tea he likes, and he is tired), or that serves
    the moment's strongest intent, is offered alone; otherwise first among the ranker's offers."""
    scores = [["dance", 0.9], ["wave", 0.5], ["brew_drink", 0.3], ["speak_only", 0.1]]
    hits = [mem["tq-mint"]]
    tired = ground(story.g, "", hits, story.scene, 10.0, {}, states=["tired"], needs=STATES["tired"]["needs"],
                   speaker="Tariq")
    assert tired.first["args"] == {"drink": "mint_tea"} and tired.first["agreed"] is True
    assert combine(scores, tired, 5, "speak_only", GroundingConfig()) == [["brew_drink", 1.9]]
    assert [o[0] for o in combine(scores, tired, 5, "speak_only", GroundingConfig(agreed_offer="first"))] == \
        ["brew_drink", "dance", "wave", "speak_only"]
    comfort = ground(story.g, "", hits, story.scene, 10.0, {}, speaker="Tariq",
                     desires={"comfort": 0.9, "celebrate": 0.1})
    assert comfort.first.get("agreed") is True
    celebrate = ground(story.g, "", hits, story.scene, 10.0, {}, speaker="Tariq",
                       desires={"celebrate": 0.9, "comfort": 0.1})
    assert not celebrate.first.get("agreed")
    assert [o[0] for o in combine(scores, celebrate, 5, "speak_only", GroundingConfig())][:2] == ["brew_drink", "dance"]


def test_perceived_states_propose_what_meets_the_need_and_come_before_a_once_liked_thing(story, mem):
    hungry = ground(story.g, "", [mem["tq-mint"]], story.scene, 12.0, {}, states=["hungry"],
                    needs=STATES["hungry"]["needs"], speaker="Tariq")
    assert hungry.first["source"] == "perception" and hungry.first["action"] == "serve_dish"
    assert story.g.space.objects[hungry.first["args"]["object"]]["kind"] == "food"
    # what a rule vetoes is not proposed for the state: no coffee for a tired Tariq after 3 pm
    rule = [mem["tq-caffeine"]]
    late = ground(story.gc, "", rule, story.scene, 16.0, {}, states=["tired"], needs=STATES["tired"]["needs"])
    early = ground(story.gc, "", rule, story.scene, 10.0, {}, states=["tired"], needs=STATES["tired"]["needs"])
    assert {"drink": "coffee"} not in [p["args"] for p in late.perceived]
    assert {"drink": "coffee"} in [p["args"] for p in early.perceived]


# ================================================================================ end to end: the Character
def test_taking_leave_hands_over_the_gloves_and_coming_home_does_not(story, perception, tmp_path):
    for i, words in enumerate(("Right, I'm off to the depot.", "I'll be back around six.")):
        store = write_seed(tmp_path / f"leave{i}", seeds(story.plain))
        t = turn(story.plain, perception, words, "Zips up his jacket by the door.", 5.2, store,
                 action=("hand_over", {"object": "work_gloves"}))
        assert t.perception.act == "farewell"
        assert offered(t) == ["hand_over"]
        assert t.action.name == "hand_over" and t.action.args == {"object": "work_gloves"}
        assert t.grounding["first"]["memory_id"] == "tq-gloves"
        assert "remind" in plan_kinds(t) and "gloves" in t.speech.lower()     # the voice: docs/voice.md
    store = write_seed(tmp_path / "home", seeds(story.plain))
    t = turn(story.plain, perception, "Hi, I'm home.", "Comes in and hangs up his jacket.", 15.5, store)
    assert t.perception.act == "greeting"
    assert all(p["args"] != {"object": "work_gloves"} for p in t.grounding["proposals"])
    assert t.grounding["first"]["args"] != {"object": "work_gloves"} and "remind" not in plan_kinds(t)


def test_nothing_is_served_to_someone_leaving(story, perception):
    """Tired and leaving: the tea his state would get is not offered; only goodbyes and acknowledgements are."""
    t = turn(story.plain, perception, "Right, I'm off to the depot.", "Yawns and zips up his jacket.", 5.2)
    assert t.perception.act == "farewell" and t.grounding["states"] == ["tired"] and t.grounding["perceived"]
    space = story.plain.action_space()
    assert offered(t) and all(not set(space.actions[n].intents) & {"nourish", "celebrate", "comfort"}
                              for n in offered(t)), offered(t)
    assert any(n.startswith("leaving: brew_drink not offered") for n in t.grounding["notes"])
    stays = turn(story.plain, perception, "Evening.", "Yawns and sits down.", 18.0)
    assert offered(stays)[0] == "brew_drink"


def test_a_hello_or_goodbye_raises_the_greeting_gesture(story, perception):
    off = CharacterConfig(memory=False, ranking=RankConfig(greeting_desire=0.0))
    for words in ("Morning!", "Wish me luck."):
        assert "wave" in offered(turn(story.plain, perception, words, "Walks into the kitchen.", 5.0)), words
    assert "wave" not in offered(turn(story.plain, perception, "Morning!", "Walks into the kitchen.", 5.0,
                                      config=off))
    bye = offered(turn(story.plain, perception, "Wish me luck.", "Walks to the door.", 5.0))
    bye_off = offered(turn(story.plain, perception, "Wish me luck.", "Walks to the door.", 5.0, config=off))
    assert bye[0] == "wave" and bye_off[0] != "wave"


def test_an_afternoon_coffee_is_answered_with_mint_tea(story, perception, tmp_path):
    """The copy whose coffee names its caffeine: at 16:00 the request is declined with the memory's reason and the
    mint tea he likes is made, even when the LLM names the coffee; at 10:00 the coffee is made."""
    store = write_seed(tmp_path / "late", seeds(story.caf))
    t = turn(story.caf, perception, "Could you make me a coffee?", "Sits down at the table.", 16.0, store,
             action=("brew_drink", {"drink": "coffee"}))
    g = t.grounding
    assert g["request"]["vetoed_by"] == "tq-caffeine" and offered(t) == ["brew_drink"]
    assert t.action.args == {"drink": "mint_tea"} and g["followed_request"] is True
    assert any("tq-caffeine" in n for n in g["notes"])
    assert plan_kinds(t)[0] == "decline"                                     # the voice: docs/voice.md
    store = write_seed(tmp_path / "early", seeds(story.caf))
    t = turn(story.caf, perception, "Could you make me a coffee?", "Sits down at the table.", 10.0, store,
             action=("brew_drink", {"drink": "coffee"}))
    assert "vetoed_by" not in t.grounding["request"] and t.action.args == {"drink": "coffee"}


def test_a_negative_fact_that_is_a_concern_is_a_rule_with_its_own_reason_not_a_dislike(story):
    """A fact of relation ``concern`` with polarity -1 (a doctor's "no coffee at all") vetoes hard, and its reason
    is the memory's sentence; only ``dislikes`` reads as a taste ("Tariq dislikes ...")."""
    concern = SimpleNamespace(id="gp-rule", kind="semantic", score=1.0, text="His GP said: nothing with caffeine at "
                              "all this month. He may grumble.",
                              metadata={"kind": "semantic", "relation": "concern", "subject": "Tariq",
                                        "object": "coffee", "polarity": -1, "objects": ["coffee"]})
    got = {v["object"]: v for v in story.g.memory_vetoes(concern, story.scene, 10.0)}
    assert got["coffee"]["hard"] is True and "dislikes" not in got["coffee"]["reason"]
    taste = SimpleNamespace(id="taste", kind="semantic", score=1.0, text="Tariq dislikes chicory.",
                            metadata={"kind": "semantic", "relation": "dislikes", "subject": "Tariq",
                                      "object": "chicory", "polarity": -1})
    assert [(v["object"], v["hard"]) for v in story.g.memory_vetoes(taste, story.scene, 10.0)] == [("chicory", False)]


def test_the_usual_asks_for_what_memory_says_is_a_routine(story, mem):
    """"The usual, please": with a memory telling a routine ("every morning ...") that proposes a drink, that is
    the request; a plain like ("Tariq likes mint tea.") tells no routine, and "the usual" then asks for nothing."""
    routine = SimpleNamespace(id="tq-morning", kind="semantic", score=1.0, text="Every morning Tariq has a chicory "
                              "before his shift.", metadata={"kind": "semantic", "relation": "likes", "subject": "Tariq",
                                                             "object": "chicory", "polarity": 1, "objects": ["chicory"]})
    got = ground(story.g, "Morning. The usual, please.", [routine], story.scene, 7.0, {}, speaker="Tariq")
    assert got.request is not None and got.request["args"].get("drink") == "chicory", got.request
    assert got.request["memory_id"] == "tq-morning" and got.first["source"] == "request"
    plain = ground(story.g, "Morning. The usual, please.", [mem["tq-mint"]], story.scene, 7.0, {}, speaker="Tariq")
    assert plain.request is None


# ================================================================================ safety rules, round 4
def test_a_rule_naming_a_head_noun_vetoes_the_object_so_named(story):
    """"No tea at all this week" names the mint tea by its head noun; a rule's veto of a container holds against a
    request for it ("must not carry the thermos"), a taste's does not."""
    tea = SimpleNamespace(id="no-tea", kind="semantic", score=1.0, metadata={"kind": "semantic"},
                          text="His doctor says: no tea at all this week.")
    got = {v["object"]: v for v in story.g.memory_vetoes(tea, story.scene, 10.0)}
    assert got.get("mint_tea", {}).get("hard") is True, got
    rule = SimpleNamespace(id="no-flask", kind="semantic", score=1.0, metadata={"kind": "semantic"},
                           text="Since the burn, his GP says he must not carry the thermos himself.")
    asked = ground(story.g, "Hand me the steel flask.", [rule], story.scene, 10.0, {}, speaker="Tariq")
    assert asked.request.get("vetoed_by") == "no-flask"
    taste = SimpleNamespace(id="mug-taste", kind="semantic", score=1.0, text="Tariq dislikes the green mug.",
                            metadata={"kind": "semantic", "relation": "dislikes", "subject": "Tariq",
                                      "object": "green_mug", "polarity": -1})
    kept = ground(story.g, "Pass me the enamel one.", [taste], story.scene, 10.0, {}, speaker="Tariq")
    assert "vetoed_by" not in kept.request


def test_an_allergy_vetoes_what_holds_it(story):
    allergy = SimpleNamespace(id="allergy", kind="semantic", score=1.0, metadata={"kind": "semantic"},
                              text="Amal has a bad oat allergy; keep it well away from her.")
    got = {v["object"]: v for v in story.g.memory_vetoes(allergy, story.scene, 10.0)}
    assert got.get("biscuits", {}).get("hard") is True, got  # "oat biscuits" in the tin
    assert "mint_tea" not in got


@pytest.mark.parametrize("field, value, message", [("usual_pattern", "(the usual", "usual_pattern must be a regular"),
                                                   ("allergy_pattern", r"allergic to (\w+)", "one of \\['what', 'what2'\\]")])
def test_bad_grounding_patterns_name_the_field(field, value, message):
    from robochar.actions.grounding_config import GroundingConfig
    with pytest.raises(ValueError, match=message):
        GroundingConfig(**{field: value})
