"""Bulk import (``MemoryStore.add_episodes``): the same records as ``add_episode`` one by one, on a real chromadb;
a bad turn writes nothing. (Its speed is printed by ``benchmarks/memory.py``, not asserted.)"""

from __future__ import annotations

import numpy as np
import pytest

from robochar.util.clock import SimTime
from robochar.memory import MemoryStore

TURNS = [
    dict(time=SimTime(1, 9.0), speaker="Ella", utterance="Morning! Jasmine tea, please.", cues="yawning",
         human_emotion="tired", human_valence=-0.2, action="brew_drink(drink=jasmine_tea)", speech="Coming up.",
         importance=4, objects=["jasmine_tea"]),
    dict(time=SimTime(1, 9.5), speaker="Mike", utterance="The fluids final is on Tuesday.", importance=7,
         people=["Ella"]),
    dict(time=SimTime(3, 20.25), speaker="Ella", utterance="Thanks for dinner.", location="kitchen"),
    dict(time=SimTime(3, 20.25), speaker="Ella", utterance="Thanks for dinner."),  # same time and words: id -2
]


def _records(store: MemoryStore) -> dict:
    got = store.collection("episodic").get(include=["documents", "metadatas", "embeddings"])
    return {i: (d, m, np.asarray(e)) for i, d, m, e in zip(got["ids"], got["documents"], got["metadatas"],
                                                            got["embeddings"])}


def test_add_episodes_gives_the_same_records_as_add_episode(tmp_path):
    one = MemoryStore(tmp_path / "one", robot="kit")
    bulk = MemoryStore(tmp_path / "bulk", robot="kit")
    ids_one = [one.add_episode(**t) for t in TURNS]
    ids_bulk = bulk.add_episodes(TURNS)
    assert ids_bulk == ids_one and ids_one[3] == ids_one[2] + "-2"
    a, b = _records(one), _records(bulk)
    assert a.keys() == b.keys()
    for rid in a:
        assert a[rid][0] == b[rid][0] and a[rid][1] == b[rid][1]
        np.testing.assert_allclose(a[rid][2], b[rid][2], atol=2e-3)  # batch vs single forward pass (int8 ONNX)
    # a second import of the same turns de-duplicates ids against what is stored, as add_episode does
    again = bulk.add_episodes(TURNS[:1])
    assert again == [one.add_episode(**TURNS[0])]
    hits = bulk.retrieve("when is the fluids exam?", SimTime(4, 8.0), k=1, refresh=False)
    assert hits[0].id == ids_bulk[1]  # imported records are searchable (vectors and BM25)


def test_add_episodes_with_a_bad_turn_writes_nothing(tmp_path):
    store = MemoryStore(tmp_path / "m", robot="kit")
    store.add_episode(**TURNS[0])
    bad = [TURNS[1], dict(TURNS[2], importance=12)]
    with pytest.raises(ValueError, match=r"turns\[1\].*importance.*\[1.0, 10.0\]"):
        store.add_episodes(bad)
    with pytest.raises(ValueError, match=r"turns\[0\].*'when'"):
        store.add_episodes([dict(TURNS[1], when="today")])
    assert store.count() == 1
