"""The action space: loading, scene-aware validation and repair, the LLM reply schema, motion parameters."""

import pytest
from pydantic import ValidationError

from robochar.actions import ActionSpace, ActionValidationError, MotionConfig, load_action_space, motion_params
from robochar.emotion import PAD, EmotionState
from robochar.llm import schema_token_budget
from robochar.actions.motion import MotionParams

FULL = ["teapot", "kettle", "cup", "glass", "jasmine_tea", "sparkling_juice", "vase", "flower", "plate", "steak", "pot",
        "spatula", "ice_cream_bowl", "snack_box", "energy_bar", "student_id", "cabinet", "door"]
MID = {t: 0.5 for t in ("openness", "conscientiousness", "extraversion", "agreeableness", "neuroticism")}


@pytest.fixture(scope="module")
def space():
    return load_action_space()


def test_covers_every_appendix_action(space):
    paper = " | ".join(p for a in space.actions.values() for p in a.paper)
    for text in ["Adam I", "Adam II", "Adam III", "Adam IV", "Bella I", "Bella II", "Bella III", "Bella IV",
                 "Caleb I", "Caleb II", "Caleb III", "Caleb IV", "memoryless I", "memoryless II", "memoryless III",
                 "memoryless IV", "emotionless I", "emotionless II", "emotionless III", "emotionless IV"]:
        assert text in paper, text
    assert all(a.intents for a in space.actions.values())


def test_requirements_restrict_available_actions(space):
    assert set(space.available(FULL)) == set(space.actions)
    bare = space.available(["cup"])
    assert "speak_only" in bare and "offer_flower" not in bare and "brew_drink" not in bare
    assert "hand_over" in bare                 # cup is graspable
    assert "hand_over" not in space.available(["door"])   # nothing graspable
    assert space.allowed_values("drink", ["jasmine_tea", "teapot"]) == ["jasmine_tea"]
    assert space.allowed_values("drink", ["jasmine_tea"]) == []  # it is brewed in the teapot, which is not there
    assert space.allowed_values("dance_style", []) == ["sway_and_twirl", "victory_twirl", "happy_wiggle"]


def test_validate_fills_defaults_and_names_the_field(space):
    c = space.validate("brew_drink", {}, FULL)
    assert c.name == "brew_drink" and c.args == {"drink": "jasmine_tea"}
    with pytest.raises(ActionValidationError, match="action: 'juggle'.*allowed") as err:
        space.validate("juggle", {}, FULL)
    assert "speak_only" in err.value.allowed
    with pytest.raises(ActionValidationError, match="args.object") as err:
        space.validate("hand_over", {"object": "ice_cream_bowl"}, ["cup", "student_id"])
    assert err.value.allowed == ["cup", "student_id"]
    with pytest.raises(ActionValidationError, match="requires"):
        space.validate("offer_flower", {}, ["cup"])
    with pytest.raises(ActionValidationError, match="args"):
        space.validate("wave", {"speed": 3}, FULL)


def test_repair_fixes_near_misses_and_gives_up_otherwise(space):
    c = space.repair("brew drink", {"drink": "jasmine tea"}, FULL)
    assert c.name == "brew_drink" and c.args == {"drink": "jasmine_tea"} and c.repaired and c.notes
    d = space.repair("dance", {"style": "moonwalk", "forever": True}, FULL)
    assert d.args == {"style": "sway_and_twirl"} and any("forever" in n for n in d.notes)
    assert space.repair("juggle_knives", {}, FULL) is None
    assert space.repair("hand_over", {"object": "chainsaw"}, ["cup", "plate"]) is None  # no default, two options


def test_reply_schema_is_closed_and_bounded(space):
    names = ["slide_plate", "dance", "speak_only"]
    scene = ["plate", "ice_cream_bowl"]
    schema = space.reply_schema(names, scene)
    schema_token_budget(schema.model_json_schema())  # raises if any string/array is unbounded
    thought, speech = "I see that she is sad today.", "Some ice cream?"
    ok = schema.model_validate({"thought": thought, "action": {"name": "slide_plate", "object": "ice_cream_bowl"},
                                "speech": speech})
    assert ok.action.name == "slide_plate"
    for bad in ({"name": "slide_plate", "object": "energy_bar"},   # not in the scene
                {"name": "brew_drink", "drink": "jasmine_tea"},    # not offered
                {"name": "dance", "style": "moonwalk"}):
        with pytest.raises(ValidationError):
            schema.model_validate({"thought": thought, "action": bad, "speech": speech})
    with pytest.raises(ValidationError):
        schema.model_validate({"thought": "t" * 1000, "action": {"name": "speak_only"}, "speech": speech})
    with pytest.raises(ValidationError):   # "dance" as the whole speech: too short to be speech
        schema.model_validate({"thought": thought, "action": {"name": "speak_only"}, "speech": "dance"})


def test_reply_schema_without_speech_sets_volunteered_speech_aside(space):
    schema = space.reply_schema(["slide_plate", "speak_only"], ["plate"], speech=False)
    assert "speech" not in schema.model_json_schema()["properties"]  # not asked for
    thought = "I see that she is sad today."
    reply = schema.model_validate({"thought": thought, "action": {"name": "speak_only"}, "speech": "Here you go."})
    assert "speech" not in reply.model_dump()  # a capable model's extra line is not an error, and not used
    with pytest.raises(ValidationError):   # anything else extra still is
        schema.model_validate({"thought": thought, "action": {"name": "speak_only"}, "mood": "sad"})


def test_bad_action_space_file_is_rejected():
    data = {"objects": {"cup": {"kind": "container", "graspable": True}}, "argument_types": {},
            "actions": {"speak_only": {"description": "d"}, "x": {"description": "d", "arguments": {"a": {"type": "nope"}}}}}
    with pytest.raises(ValueError, match="unknown type 'nope'"):
        ActionSpace(data)
    with pytest.raises(ValueError, match="speak_only"):
        ActionSpace({"objects": {}, "argument_types": {}, "actions": {"wave": {"description": "d"}}})


@pytest.mark.parametrize("trait,field,sign", [
    ("extraversion", "amplitude", +1), ("extraversion", "speed", +1), ("neuroticism", "hesitation", +1),
])
def test_motion_direction_by_trait(trait, field, sign):
    low = getattr(motion_params({**MID, trait: 0.0}), field)
    high = getattr(motion_params({**MID, trait: 1.0}), field)
    assert (high - low) * sign > 0


def test_motion_direction_by_mood_and_range():
    calm, aroused = motion_params(MID, PAD(0, -0.8, 0)), motion_params(MID, PAD(0, 0.8, 0))
    assert aroused.amplitude > calm.amplitude and aroused.speed > calm.speed
    assert motion_params(MID, PAD(0, 0, -0.8)).hesitation > motion_params(MID, PAD(0, 0, 0.8)).hesitation
    fear = EmotionState("fear", 1.0)
    assert motion_params(MID, None, fear).hesitation > motion_params(MID, None, None).hesitation
    extreme = motion_params({t: 1.0 for t in MID}, PAD(1, 1, -1), EmotionState("joy", 1.0),
                            MotionConfig(amp_extraversion=5.0, hes_low_dominance=9.0))
    assert isinstance(extreme, MotionParams) and extreme.amplitude == 2.0 and extreme.hesitation == 2.0
