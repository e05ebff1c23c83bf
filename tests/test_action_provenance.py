"""Where the action came from (``StepTrace.provenance["action"]``), with a scripted LLM: the LLM's own choice among
the offered actions, the ranker's first offer, an invalid action that was repaired, and the fallbacks."""

import json

import pytest

from robochar.character import Character, CharacterConfig
from robochar.lab.view import turn_view
from robochar.trace import ACTION_PROVENANCES, PROVENANCES, StepTrace
from test_character import appraisal_reply, percept, scripted


THOUGHT = "I detect frustration in her flat tone."


def reply(name, thought=THOUGHT, **args) -> str:
    """An action reply of the structure lead (the scripted backend's default): no speech."""
    return json.dumps({"thought": thought, "action": {"name": name, **args}})


def run(bella, perception, *action_replies, max_repairs=0):
    ch = Character(bella, scripted(appraisal_reply(), *action_replies, max_repairs=max_repairs),
                   config=CharacterConfig(memory=False), perception=perception, seed=3)
    return ch.step(percept())


def valid_args(space, name, scene) -> dict:
    """The first allowed value of each of the action's arguments."""
    return {arg: space.allowed_values(a.type, scene)[0] for arg, a in space.actions[name].arguments.items()}


@pytest.fixture(scope="module")
def offers(bella, perception):
    """The actions the ranker offers on this turn, best first (the same seed and replies rank the same way)."""
    trace = run(bella, perception, reply("speak_only"))
    return [name for name, _ in trace.action_candidates]


def test_the_rankers_first_offer_and_the_llms_own_choice(bella, perception, offers):
    from robochar.actions import load_action_space

    space, scene = load_action_space(), percept().scene_objects
    first, other = offers[0], offers[1]
    t = run(bella, perception, reply(first, **valid_args(space, first, scene)))
    assert [n for n, _ in t.action_candidates] == offers and t.action.name == first
    assert t.provenance["action"] == "first_offer"
    t = run(bella, perception, reply(other, **valid_args(space, other, scene)))
    assert t.action.name == other and t.provenance["action"] == "llm"
    assert t.provenance["thought"] == "llm" and t.provenance["speech"] == "composed"  # texts keep their own


def test_an_invalid_action_that_is_repaired(bella, perception):
    # "brew drink" is not an action name and "jasmine tea" not a value: the reply fails the schema, is salvaged
    # from the raw text and ActionSpace.repair makes it brew_drink(drink=jasmine_tea)
    t = run(bella, perception, reply("brew drink", drink="jasmine tea"))
    assert t.action.name == "brew_drink" and t.action.repaired
    assert t.provenance["action"] == "repaired"


def test_fallbacks_unrepairable_or_salvaged_as_it_was(bella, perception, offers):
    # nothing close to an action: speak_only with the reason
    t = run(bella, perception, reply("juggle_knives"))
    assert t.action.name == "speak_only" and t.action.fallback_reason
    assert t.provenance["action"] == "fallback"
    # not JSON at all
    t = run(bella, perception, "I will dance forever")
    assert t.action.name == "speak_only" and t.provenance["action"] == "fallback"
    # a valid offered action in a reply that stayed invalid (its thought is too short): salvaged as it was
    t = run(bella, perception, reply("speak_only", thought="ok"))
    assert "speak_only" in offers and not t.action.fallback_reason and not t.action.repaired
    assert t.provenance["action"] == "fallback" and t.provenance["thought"] == "fallback"


def test_the_action_provenance_is_serialised_and_shown(bella, perception):
    t = run(bella, perception, reply("brew drink", drink="jasmine tea"))
    d = json.loads(json.dumps(t.to_dict()))
    assert d["provenance"]["action"] == "repaired"
    assert StepTrace.from_dict(d).provenance == t.provenance
    assert set(ACTION_PROVENANCES) >= {"llm", "first_offer", "repaired", "fallback"} and "copied" in PROVENANCES
    view = turn_view(0, d)
    assert view.action_provenance == "repaired" and "[repaired]" in dict(view.lines())["action"]
    assert set(view.provenance) == {"speech", "thought", "intended_meaning"}   # the texts only, as before
    old = {k: v for k, v in d.items() if k != "provenance"}                     # a recording made before it
    assert turn_view(0, old).action_provenance == "none"
