"""The exam week with memory, on a real chromadb: after its simulated days (reflection and end-of-day sweeps each
night), the seed memories - which no longer set their strength by hand - are still retrieved for the scenario
queries: last semester's student ID in Scenario II (Day 2 morning) and Mike the professor in Scenario IV (Day 10)."""

from __future__ import annotations

import json

import yaml

from robochar import DATA_DIR
from robochar.util.clock import SimTime
from robochar.llm import StructuredLLM, make_chat_model
from robochar.memory import MemoryConfig, MemoryStore

SEED = DATA_DIR / "memories" / "exam_week_seed.yaml"
KEEP_ALL = json.dumps({"drop": [], "insight": "", "insight_evidence": []})
# the Character's retrieval queries for the two scenarios (percept, perceived emotion, part of day, last turn's gist)
Q2 = ('Ella: [Looks nervous and anxious.] "OK, I guess it\'s time to go… I\'ll be back by dinner time." Ella seems '
      "anxious. Morning in the kitchen. Last time: Ella is overwhelmed by the fluids final exam tomorrow.")
Q4 = ('Ella: [Ella returns home and yells with excitement.] "You won\'t believe this, Mike curved me!" Ella seems '
      "excited. Afternoon in the kitchen.")


def _day(store: MemoryStore, day: int, turns: list[tuple[float, str, str, list[str]]], people_reply: str | None,
         importance: float = 6):
    for hour, utterance, action, objects in turns:
        store.add_episode(time=SimTime(day, hour), speaker="Ella", utterance=utterance, action=action,
                          importance=importance, objects=objects, people=["Mike"] if "Mike" in utterance else [])
    replies = [KEEP_ALL] + ([people_reply] if people_reply else []) + [json.dumps({"pairs": []})] * 2
    store.reflect(day, StructuredLLM(make_chat_model("scripted", replies=replies), max_repairs=0),
                  now=SimTime(day, 23.0))


def test_seeds_set_no_strength_by_hand():
    doc = yaml.safe_load(SEED.read_text(encoding="utf-8"))
    assert all("strength" not in m for m in doc["memories"])


def test_exam_week_memories_survive_to_scenarios_ii_and_iv(tmp_path):
    store = MemoryStore(tmp_path / "mem", robot="caleb", config=MemoryConfig())
    store.load_seed(SEED)
    _day(store, 1, [(18.5, "It's just too much to review for the fluids final. Why is Mike giving us such a hard "
                           "time?", "brew_drink(drink=jasmine_tea)", ["jasmine_tea"])], json.dumps({"Mike": "teacher"}))
    ii = [h.id for h in store.retrieve(Q2, SimTime(2, 8.0), k=5)]
    assert "seed-student-id-last-semester" in ii[:3], ii
    _day(store, 2, [(16.0, "That went so well.", "brew_drink(drink=jasmine_tea)", ["jasmine_tea"]),
                    (19.0, "Just cook the steak, I need something to go right today.", "cook(dish=steak)",
                     ["steak"])], None)
    for day in range(3, 10):  # ordinary days in between: small talk, nothing about Mike or the ID
        _day(store, day, [(8.0, f"Morning. Day {day} of the break, I'll sleep in.", "wave()", []),
                          (19.0, "What's for dinner tonight?", "cook(dish=pasta)", ["pasta"])], None, importance=1)
    assert store.count("archived") > 0  # the sweeps did archive faded memories
    iv = store.retrieve(Q4, SimTime(10, 16.0), k=5)
    texts = " ".join(h.text for h in iv)
    assert "Mike" in texts and ("teaches" in texts or "fluids" in texts), [h.text for h in iv]
    # last semester's ID is still found for an exam-morning query after the week, though its retention is low
    late = store.retrieve(Q2, SimTime(10, 8.0), k=5, refresh=False)
    assert "seed-student-id-last-semester" in [h.id for h in late]
