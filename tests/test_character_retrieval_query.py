"""The memory query carries the situation: Scenario II's bare goodbye must bring up last semester's student ID."""

from pathlib import Path
from types import SimpleNamespace

import pytest

from robochar import DATA_DIR
from robochar.character import Character, part_of_day
from robochar.util.clock import SimTime
from robochar.llm import StructuredLLM, make_chat_model
from robochar.memory import MemoryStore
from robochar.percept import Percept
from robochar.personality import load_personality

SEED = DATA_DIR / "memories" / "exam_week_seed.yaml"
GOODBYE = 'Ella: [Looks nervous and anxious.] "OK, I guess it\'s time to go… I\'ll be back by dinner time."'


@pytest.mark.parametrize("hour,name", [(3, "night"), (8, "morning"), (15, "afternoon"), (18.5, "evening"), (23, "night")])
def test_part_of_day(hour, name):
    assert part_of_day(hour) == name


def _store(tmp_path: Path) -> MemoryStore:
    store = MemoryStore(tmp_path / "mem", robot="query-test")
    store.load_seed(SEED)
    store.add_episode(time=SimTime(1, 18.5), speaker="Ella",
                      utterance="It's just too much to review for the fluids final. Why is Mike giving us such a hard time?",
                      cues="Looks concerned and stressed.", human_emotion="stressed", human_valence=-0.6,
                      appraisal_summary="Ella is overwhelmed by the fluids final exam tomorrow.", robot_emotion="concern",
                      action="brew_drink", speech="Fluids is tough. Tea first.", importance=7, people=["Ella", "Mike"],
                      objects=["jasmine_tea"])
    return store


def test_situational_query_ranks_the_student_id_higher(tmp_path):
    """The Character's query (part of day, perceived emotion, last turn's gist) brings up the ID memory."""
    store = _store(tmp_path)
    character = Character(load_personality("Adam"), StructuredLLM(make_chat_model("scripted", replies=["{}"])),
                          memory=store, seed=0)
    character._last_meaning["Ella"] = "Ella is overwhelmed by the fluids final exam tomorrow."
    percept = Percept(speaker="Ella", utterance="OK, I guess it's time to go… I'll be back by dinner time.",
                      cues="Looks nervous and anxious.", time=SimTime(2, 8.0))
    query = character._retrieval_query(percept, SimpleNamespace(emotion="anxious"))
    assert "Morning in the kitchen." in query and "fluids final" in query
    now = SimTime(2, 8.0)
    bare = [h.id for h in store.retrieve(percept.describe(), now=now, k=8, refresh=False)]
    situated = [h.id for h in store.retrieve(query, now=now, k=8, refresh=False)]
    target = "seed-student-id-last-semester"
    assert target in situated[:3], situated
    assert target not in bare or situated.index(target) <= bare.index(target)
