"""One full turn on the real embedded model (SmolLM2-135M via llama-cpp-python) with a real memory store."""

import json

import pytest

from robochar.character import Character, CharacterConfig
from robochar.util.clock import SimTime
from robochar.llm import StructuredLLM, make_chat_model
from robochar.memory import MemoryStore
from robochar.percept import Percept
from robochar.personality import load_personality
from robochar.trace import StepTrace

SCENE = ["teapot", "cup", "jasmine_tea", "plate", "ice_cream_bowl", "cabinet", "steak", "snack_box", "door"]


@pytest.mark.embedded
@pytest.mark.slow
def test_full_turn_on_the_embedded_model(tmp_path):
    store = MemoryStore(tmp_path / "memory", robot="caleb")
    llm = StructuredLLM(make_chat_model("local"))
    ch = Character(load_personality("Caleb"), llm, memory=store, config=CharacterConfig(), seed=0)
    p = Percept("Ella", "That went so well.", "Looks concerned and speaks in a dry and flat voice.",
                time=SimTime(2, 15.0), scene_objects=SCENE)
    trace = ch.step(p)
    # budget: two stages, first attempts only unless a repair was needed
    assert [c["stage"] for c in trace.llm_calls if c["attempt"] == 0] == ["appraisal", "action"]
    assert all(c["completion_tokens"] > 0 and c["prompt_tokens"] > 0 for c in trace.llm_calls)
    # perception did the heavy lifting: sarcasm read deterministically, the LLM chose among its candidates
    assert trace.perception.sarcasm and trace.appraisal.human_valence < 0
    assert trace.appraisal.human_emotion in dict(trace.perception.top(3))
    # whatever the model said, what reaches the arm is valid for the scene
    assert trace.action.name in ch.action_space.available(SCENE)
    ch.action_space.validate(trace.action.name, trace.action.args, SCENE)
    assert trace.emotion is not None and trace.mood_after is not None
    assert trace.episode_id and store.count("episodic") == 1
    assert StepTrace.from_dict(json.loads(json.dumps(trace.to_dict()))).to_dict() == trace.to_dict()
