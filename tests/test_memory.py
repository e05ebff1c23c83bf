"""MemoryStore on a real chromadb in a temp folder: scoring direction and weights, decay, strengthening, archiving,
tie-breaking, bad metadata (clear error, store unchanged)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robochar.util.clock import SimTime
from robochar.memory import MemoryConfig, MemoryStore, RetrievalWeights, validate_metadata
from robochar.memory import retrieval

FLUIDS = "It's just too much to review for the fluids final. Why is Mike giving us such a hard time?"


def episode(store: MemoryStore, t: SimTime, utterance: str = FLUIDS, importance: float = 5, **kw) -> str:
    return store.add_episode(time=t, speaker="Ella", utterance=utterance, importance=importance, **kw)


@pytest.fixture
def store(tmp_path):
    return MemoryStore(tmp_path / "mem", robot="caleb")


# ----------------------------------------------------------------------------------------------- pure scoring
def test_recency_is_highest_for_the_newest_memory():
    last = np.array([0.0, 10.0, 99.0, 100.0])
    r = retrieval.recency(last, now_hours=100.0, decay_per_hour=0.995)
    assert list(np.argsort(r)) == [0, 1, 2, 3]  # older -> lower
    assert r[3] == pytest.approx(1.0)
    assert r[0] == pytest.approx(0.995**100)


def test_retention_fades_slower_for_stronger_memories():
    r = retrieval.retention(np.array([0.0, 0.0]), now_hours=48.0, strength_days=np.array([1.0, 5.0]))
    assert r[1] > r[0]
    assert r[0] == pytest.approx(math.exp(-2.0))  # t = 2 days, S = 1 day


def test_min_max_and_weights():
    assert list(retrieval.min_max(np.array([2.0, 4.0, 3.0]))) == [0.0, 1.0, 0.5]
    assert list(retrieval.min_max(np.array([7.0, 7.0]))) == [0.5, 0.5]
    total, *_ = retrieval.score(np.array([1.0, 0.0]), np.array([1.0, 10.0]), np.array([0.2, 0.1]),
                                RetrievalWeights(recency=1.0, importance=3.0, relevance=1.0))
    assert total[1] > total[0]  # importance weight 3 beats recency 1 + relevance 1
    with pytest.raises(ValueError, match="RetrievalWeights.relevance"):
        RetrievalWeights(relevance=-1.0)


# ----------------------------------------------------------------------------------------------- on the store
def test_retrieval_direction_of_each_weight(tmp_path):
    """Same text (same cosine): recency-only prefers the newer, importance-only the more important."""
    only_recency = MemoryStore(tmp_path / "a", "caleb",
                               MemoryConfig(weights=RetrievalWeights(recency=1.0, importance=0.0, relevance=0.0)))
    old = episode(only_recency, SimTime(1, 8.0), importance=9)
    new = episode(only_recency, SimTime(2, 8.0), importance=2)
    hits = only_recency.retrieve("fluids exam", now=SimTime(3, 8.0), k=2, refresh=False)
    assert [h.id for h in hits] == [new, old]
    assert hits[0].recency == 1.0 and hits[1].recency == 0.0
    assert hits[0].recency_raw == pytest.approx(0.995**24) and hits[1].recency_raw == pytest.approx(0.995**48)

    only_importance = MemoryStore(tmp_path / "b", "caleb",
                                  MemoryConfig(weights=RetrievalWeights(recency=0.0, importance=1.0, relevance=0.0)))
    old = episode(only_importance, SimTime(1, 8.0), importance=9)
    new = episode(only_importance, SimTime(2, 8.0), importance=2)
    assert [h.id for h in only_importance.retrieve("fluids exam", SimTime(3, 8.0), k=2)] == [old, new]


def test_relevance_finds_the_matching_memory(store):
    tea = episode(store, SimTime(1, 9.0), "I would love a cup of jasmine tea, please.", importance=3)
    episode(store, SimTime(1, 10.0), "The weather is nice, I might go for a run.", importance=3)
    exam = episode(store, SimTime(1, 11.0), FLUIDS, importance=3)
    hits = store.retrieve("which tea does Ella like?", SimTime(1, 12.0), k=3, refresh=False)
    assert hits[0].id == tea and hits[0].relevance == 1.0
    assert store.retrieve("her exam and the professor", SimTime(1, 12.0), k=1, refresh=False)[0].id == exam
    w = store.config.weights
    assert hits[0].score == pytest.approx(
        w.recency * hits[0].recency + w.importance * hits[0].importance + w.relevance * hits[0].relevance
        + w.retention * hits[0].retention + w.speaker * hits[0].speaker_match)


def test_semantic_wins_ties(store, tmp_path):
    """An episode and a fact with the same text, time, importance and strength tie; the fact comes first."""
    seed = tmp_path / "tie.yaml"
    seed.write_text(
        "memories:\n"
        "  - {id: ep-tea, kind: episodic, text: Ella likes jasmine tea., importance: 5, strength: 3, hour: 9}\n"
        "  - {id: sem-tea, kind: semantic, text: Ella likes jasmine tea., importance: 5, strength: 3, hour: 9}\n"
    )
    assert store.load_seed(seed) == ["ep-tea", "sem-tea"]
    hits = store.retrieve("Ella likes jasmine tea.", SimTime(1, 10.0), k=2)
    assert [h.id for h in hits] == ["sem-tea", "ep-tea"]
    assert hits[0].score == pytest.approx(hits[1].score)
    store.load_seed(seed)  # loading again adds nothing
    assert store.count() == 2


def test_retrieval_refreshes_and_strengthens(store):
    eid = episode(store, SimTime(1, 9.0), importance=4)
    before = store.get([eid])[0]["metadata"]
    assert before["strength"] == pytest.approx(store.config.initial_strength(4))
    store.retrieve("fluids", SimTime(2, 9.0), k=1)
    after = store.get([eid])[0]["metadata"]
    assert after["strength"] == pytest.approx(before["strength"] + 1.0)
    assert after["last_access_hours"] == SimTime(2, 9.0).hours
    store.retrieve("fluids", SimTime(2, 10.0), k=1, refresh=False)
    assert store.get([eid])[0]["metadata"]["strength"] == pytest.approx(after["strength"])


def test_decay_lowers_recency_over_simulated_time(store):
    episode(store, SimTime(1, 9.0))
    r1 = store.retrieve("fluids", SimTime(1, 10.0), k=1, refresh=False)[0].recency_raw
    r2 = store.retrieve("fluids", SimTime(2, 10.0), k=1, refresh=False)[0].recency_raw
    assert r1 == pytest.approx(0.995) and r2 == pytest.approx(0.995**25) and r2 < r1


def test_faded_memory_is_archived_not_deleted(tmp_path):
    """MemoryBank's hiding (``forgetting="hide"``): a faded candidate is archived and not retrieved by default.
    (The default, ``demote``, keeps archived memories as candidates: tests/test_memory_retrieval.py.)"""
    store = MemoryStore(tmp_path / "mem", robot="caleb", config=MemoryConfig(forgetting="hide"))
    weak = episode(store, SimTime(1, 9.0), "We talked about the weather.", importance=1)  # S = 1.5 days
    strong = episode(store, SimTime(1, 9.5), FLUIDS, importance=10)  # S = 6 days
    now = SimTime(8, 9.0)  # 7 days later: R(weak) = exp(-7/1.5) < 0.05 < R(strong) = exp(-7/6)
    hits = store.retrieve("the weather", now, k=5)
    assert [h.id for h in hits] == [strong]
    assert store.count("archived") == 1 and store.count("episodic") == 1 and store.count() == 2
    archived = store.get([weak])[0]
    assert archived["collection"] == "archived" and archived["metadata"]["archived"] is True
    assert store.retrieve("the weather", now, k=5, include_archived=True)[0].id == weak
    # the sweep archives the rest once it fades too
    assert store.sweep(SimTime(60, 9.0)) == [strong]  # S = 8 days after two recalls, t = 52 days
    assert store.count() == 2 and store.count("archived") == 2


def test_add_reaction_updates_text_and_metadata(store):
    eid = episode(store, SimTime(1, 18.0), objects=["jasmine_tea"], human_valence=-0.6, human_emotion="stressed")
    store.add_reaction(eid, "Thanks, that tea really helps.", 0.5)
    rec = store.get([eid])[0]
    assert "Thanks, that tea really helps." in rec["text"]
    assert rec["metadata"]["has_reaction"] is True and rec["metadata"]["reaction_valence"] == 0.5
    with pytest.raises(KeyError, match="ep-missing"):
        store.add_reaction("ep-missing", "hi", 0.1)


@pytest.mark.parametrize(
    "kwargs, field, allowed",
    [
        ({"importance": 11}, "importance", "[1.0, 10.0]"),
        ({"importance": 0}, "importance", "[1.0, 10.0]"),
        ({"human_valence": 1.5}, "valence", "[-1.0, 1.0]"),
        ({"people": "Mike"}, "people", "list of strings"),
        ({"objects": ["tea, cake"]}, "objects", "without ','"),
        ({"human_emotion": "x" * 41}, "emotion", "at most 40"),
    ],
)
def test_bad_metadata_is_rejected_and_store_unchanged(store, kwargs, field, allowed):
    ok = episode(store, SimTime(1, 8.0))
    with pytest.raises(ValueError) as err:
        episode(store, SimTime(1, 9.0), **kwargs)
    assert field in str(err.value) and allowed in str(err.value)
    assert store.count() == 1 and store.get([ok])[0]["id"] == ok


def test_bad_reaction_leaves_episode_unchanged(store):
    eid = episode(store, SimTime(1, 8.0))
    before = store.get([eid])[0]
    with pytest.raises(ValueError, match="reaction_valence.*\\[-1.0, 1.0\\]"):
        store.add_reaction(eid, "Great!", 1.7)
    assert store.get([eid])[0] == before


def test_metadata_schema_errors_name_fields():
    with pytest.raises(ValueError, match="'kind' must be one of \\['episodic', 'semantic'\\]"):
        validate_metadata({"kind": "dream"})
    with pytest.raises(ValueError, match="unknown memory metadata field"):
        validate_metadata({"colour": "red"})
    with pytest.raises(ValueError, match="'day' must be an integer >= 1"):
        validate_metadata({"day": 0})
    with pytest.raises(ValueError, match="robot must match"):
        MemoryStore("/tmp/unused", robot="Bad Name!")
    with pytest.raises(ValueError, match="url must look like"):
        MemoryStore(None, robot="caleb", url="localhost:8000")
    with pytest.raises(ValueError, match="MemoryConfig.merge_cosine"):
        MemoryConfig(merge_cosine=1.5)


def test_adding_an_existing_id_is_refused_not_silently_kept(store):
    """chromadb's add keeps the old record when an id exists; the store must not report such a write as done."""
    sid = store.add_fact("Ella likes jasmine tea.", now=SimTime(1, 9.0), fact_id="fact-tea")
    with pytest.raises(ValueError, match="already stored"):
        store.add_fact("Ella hates jasmine tea.", now=SimTime(1, 10.0), fact_id=sid)
    assert store.get([sid])[0]["text"] == "Ella likes jasmine tea." and store.count() == 1
