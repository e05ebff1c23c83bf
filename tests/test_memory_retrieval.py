"""Retrieval for conversations (issue 10), on a real chromadb in a temp folder: lexical + semantic evidence fused,
speaker and date in the query, the BM25 index kept consistent with the collections, forgetting that demotes."""

from __future__ import annotations

import os
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from robochar.util.clock import SimTime
from robochar.memory import MemoryConfig, MemoryStore, RetrievalWeights
from robochar.memory import retrieval
from robochar.memory.lexical import LexicalIndex, build, tokens
from robochar.memory.query import parse_query


@pytest.fixture
def store(tmp_path):
    return MemoryStore(tmp_path / "mem", robot="kit")


def say(store, t, who, text, importance=5):
    return store.add_episode(time=t, speaker=who, utterance=text, importance=importance)


# ------------------------------------------------------------------------------------------- query hints
def test_parse_query_finds_known_speakers_and_relative_dates():
    now = SimTime(20, 10.0)
    h = parse_query("What did Sam say about the demo last week?", now, known_names={"Sam", "Ella", "Mike"})
    assert h.names == ["Sam"] and h.date_phrase == "last week"
    assert h.window == (now.hours - 14 * 24, now.hours - 3 * 24)
    assert parse_query("what did sam's sister say", now, {"Sam"}).names == ["Sam"]
    assert parse_query("Samuel called", now, {"Sam"}).names == []  # whole words only
    assert parse_query("and yesterday?", now).window == (SimTime(19, 0.0).hours, SimTime(20, 0.0).hours)
    assert parse_query("three days ago", now).window == (SimTime(17, 0.0).hours, SimTime(18, 0.0).hours)
    assert parse_query("last week", SimTime(2, 9.0)).window == (0.0, 0.0)  # clipped at Day 1
    assert parse_query("the tea", now).window is None


def test_parse_query_absolute_dates_need_the_calendar_of_day_1():
    now = SimTime(40, 12.0)  # Day 1 = 2023-05-08 -> Day 40 = 2023-06-16 (a Friday)
    assert parse_query("on 25 May, 2023", now).window is None  # no calendar: ignored
    h = parse_query("What happened on 25 May, 2023?", now, day1_date="2023-05-08")
    assert h.window == (17 * 24.0, 18 * 24.0)
    assert parse_query("May 25", now, day1_date="2023-05-08").window == (17 * 24.0, 18 * 24.0)
    june = parse_query("what did she do in June 2023", now, day1_date="2023-05-08").window
    assert june == (24 * 24.0, 54 * 24.0)
    assert parse_query("last Monday", now, day1_date="2023-05-08").window == (SimTime(36).hours, SimTime(37).hours)
    with pytest.raises(ValueError, match="day1_date must be an ISO date"):
        MemoryConfig(day1_date="8 May 2023")


# ------------------------------------------------------------------------------------------- pure scoring
def test_rrf_fusion_rewards_agreement_and_lexical_only_matches():
    cos = np.array([0.9, 0.8, 0.1])
    lex = np.array([0.0, 5.0, 7.0])
    rel = retrieval.fuse(cos, lex, "rrf", rrf_k=60)
    assert rel[1] > rel[0]  # second by cosine and second by BM25 beats first by cosine with no word in common
    assert rel[2] > 1 / (60 + 3)  # the best BM25 match gets its lexical share
    assert list(retrieval.fuse(cos, lex, "cosine")) == list(cos)
    with pytest.raises(ValueError, match="fusion must be one of"):
        retrieval.fuse(cos, lex, "max")


def test_bm25_prefers_rare_words_and_stems():
    idx = LexicalIndex()
    idx.add("a", "episodic", "I painted a sunrise over the lake")
    idx.add("b", "episodic", "the lake was cold and the lake was grey")
    idx.add("c", "episodic", "we went to the museum")
    assert [r[0] for r in idx.search("when did she paint the sunrise", 3, ["episodic"])][0] == "a"
    assert tokens("Painting kids") == ["paint", "kid"]
    assert idx.search("museum", 3, ["semantic"]) == []  # other collections are not searched
    idx.remove(["c"], "semantic")
    assert "c" in idx  # removal is per collection
    idx.remove(["c"], "episodic")
    assert "c" not in idx and idx.search("museum", 3, ["episodic"]) == []


# ------------------------------------------------------------------------------------------- on the store
def test_lexical_index_stays_consistent_with_the_collections(store, tmp_path):
    ids = [say(store, SimTime(1, 8.0 + n), "Ella", f"note number {n} about the violin lesson") for n in range(5)]
    store.lexical_index()  # built now; kept in step below
    late = say(store, SimTime(2, 9.0), "Sam", "The demo crashed at rehearsal")
    store.add_fact("Ella plays the violin.", SimTime(2, 10.0), subject="Ella", relation="fact")
    store.archive(ids[:2])
    store.forget(ids[4])
    store.add_reaction(late, "Ugh, the cable again.", None)
    incremental = store.lexical_index()
    rebuilt = build({k: store.collection(k) for k in ("episodic", "semantic", "archived")})
    assert {r: incremental.collection_of(r) for r in incremental._docs} == {r: rebuilt.collection_of(r)
                                                                           for r in rebuilt._docs}
    assert incremental._postings == rebuilt._postings
    assert incremental.collection_of(ids[0]) == "archived" and ids[4] not in incremental
    reopened = MemoryStore(tmp_path / "mem", robot="kit").lexical_index()  # a new store rebuilds from chromadb
    assert reopened._postings == incremental._postings and {"Ella", "Sam"} <= reopened.names
    assert incremental.search("cable", 1, ["episodic"])[0][0] == late  # the reaction's words are indexed


def test_speaker_in_the_query_prefers_their_memories(store):
    sam = say(store, SimTime(3, 10.0), "Sam", "The demo went fine, I think the visitors liked the robot.")
    ella = say(store, SimTime(3, 11.0), "Ella", "The demo went fine, I think the visitors liked the robot.")
    q = "What did Sam say about the demo?"
    hits = store.retrieve(q, SimTime(4, 9.0), k=2, refresh=False)
    assert [h.id for h in hits] == [sam, ella]  # Sam's, though Ella's is an hour newer
    assert hits[0].speaker_match == 1.0 and hits[1].speaker_match == 0.0
    lead, w_speaker = hits[0].score - hits[1].score, store.config.weights.speaker
    store.config = replace(store.config, weights=replace(store.config.weights, speaker=0.0))
    again = {h.id: h.score for h in store.retrieve(q, SimTime(4, 9.0), k=2, refresh=False)}
    assert again[sam] - again[ella] == pytest.approx(lead - w_speaker)  # exactly the speaker term


def test_date_in_the_query_prefers_memories_in_that_window(store):
    now = SimTime(20, 12.0)
    old = say(store, SimTime(2, 10.0), "Sam", "The robot demo crashed at rehearsal again.")
    last_week = say(store, SimTime(12, 10.0), "Sam", "The robot demo crashed at rehearsal again.")
    recent = say(store, SimTime(19, 10.0), "Sam", "The robot demo crashed at rehearsal again.")
    hits = store.retrieve("what did Sam say about the demo last week", now, k=3, refresh=False)
    assert hits[0].id == last_week and hits[0].in_window
    assert {h.id for h in hits} == {old, last_week, recent}  # a preference, not a filter


def test_lexical_evidence_finds_a_rare_name_the_embedding_misses(store):
    target = say(store, SimTime(1, 9.0), "Ella", "Kettlewell called about the parcel.")
    for n in range(30):
        say(store, SimTime(1, 10.0 + n * 0.3), "Ella", f"Someone phoned about a delivery, call number {n}.")
    q = "What did Kettlewell want?"
    cosine_only = replace(store.config, fusion="cosine")
    fused = store.retrieve(q, SimTime(2, 9.0), k=1, refresh=False)
    assert fused[0].id == target and fused[0].lexical > 0
    store.config = cosine_only
    assert target in [h.id for h in store.retrieve(q, SimTime(2, 9.0), k=31, refresh=False)]


def test_forgetting_demotes_and_hiding_is_a_config(tmp_path):
    """A memory that clearly answers is found months later, even archived; MemoryBank's hiding loses it."""
    demote = MemoryStore(tmp_path / "a", robot="kit")
    hide = MemoryStore(tmp_path / "b", robot="kit", config=MemoryConfig(forgetting="hide"))
    for s in (demote, hide):
        s.add_episode(time=SimTime(1, 9.0), speaker="Ella", utterance="My grandmother lives in Lisbon.", importance=3)
        for n in range(10):
            s.add_episode(time=SimTime(60, 8.0 + n), speaker="Ella", utterance=f"Chores list item {n}: laundry.",
                          importance=3)
    now = SimTime(61, 9.0)
    assert demote.sweep(now) and hide.sweep(now)  # the Day-1 memory has faded: both move it to the archive
    q = "Where does Ella's grandmother live?"
    found = demote.retrieve(q, now, k=3, refresh=False)
    assert "Lisbon" in found[0].text and found[0].retention < 0.05
    assert found[0].metadata["archived"] is True
    assert all("Lisbon" not in h.text for h in hide.retrieve(q, now, k=3, refresh=False))
    assert "Lisbon" in hide.retrieve(q, now, k=3, refresh=False, include_archived=True)[0].text
    # retention still lowers the score: two equally relevant memories, the faded one ranks second
    d2 = MemoryStore(tmp_path / "c", robot="kit")
    d2.add_episode(time=SimTime(1, 9.0), speaker="Ella", utterance="The spare key is under the blue pot.")
    d2.add_episode(time=SimTime(30, 9.0), speaker="Ella", utterance="The spare key is under the blue pot.")
    hits = d2.retrieve("where is the spare key", SimTime(31, 9.0), k=2, refresh=False)
    assert hits[0].metadata["day"] == 30 and hits[0].retention > hits[1].retention
    with pytest.raises(ValueError, match="forgetting must be one of"):
        MemoryConfig(forgetting="delete")


def test_score_is_the_documented_sum(store):
    say(store, SimTime(1, 9.0), "Ella", "I would love a cup of jasmine tea, please.", importance=3)
    say(store, SimTime(1, 10.0), "Ella", "The weather is nice, I might go for a run.", importance=6)
    w = RetrievalWeights()
    for h in store.retrieve("which tea does Ella like?", SimTime(2, 12.0), k=2, refresh=False):
        want = (w.recency * h.recency + w.importance * h.importance + w.relevance * h.relevance
                + w.retention * h.retention + w.speaker * h.speaker_match + w.date * float(h.in_window))
        assert h.score == pytest.approx(want)


# ------------------------------------------------------------------------------------------- day coverage (opt-in)
def test_diversify_trades_a_near_tie_on_the_same_day_for_another_day():
    scores = np.array([3.0, 2.9, 2.5, 1.0])
    days = np.array([1, 1, 2, 3])
    order = retrieval.rank(scores, ["episodic"] * 4, 1e-9)
    assert retrieval.diversify(scores, days, order, 2, 0.0) == [0, 1]  # off: the top k by score
    assert retrieval.diversify(scores, days, order, 2, 0.5) == [0, 2]  # 2.9 - 0.5 < 2.5: the other day
    assert retrieval.diversify(scores, days, order, 2, 0.3) == [0, 1]  # 2.9 - 0.3 > 2.5: still the same day
    assert retrieval.diversify(scores, days, order, 10, 5.0) == [0, 2, 3, 1]  # every candidate, each day once first


def test_day_context_is_each_days_best_relevance():
    ctx = retrieval.day_context(np.array([1, 1, 2]), np.array([0.9, 0.1, 0.4]))
    assert ctx.tolist() == [0.9, 0.9, 0.4]


def test_day_diversity_spreads_retrieval_over_days_and_is_off_by_default(store):
    for n in range(4):  # day 2: four near-copies of the best match
        say(store, SimTime(2, 9.0 + n), "Sam", f"The robot demo rehearsal went badly, take {n}.")
    other = say(store, SimTime(1, 9.0), "Sam", "At the robot demo the visitors laughed at my joke.")
    q, now = "How did the robot demo rehearsal go?", SimTime(6, 9.0)
    default = store.retrieve(q, now, k=3, refresh=False)
    assert other not in [h.id for h in default] and {h.metadata["day"] for h in default} == {2}
    store.config = replace(store.config, day_diversity=3.0)
    spread = store.retrieve(q, now, k=3, refresh=False)
    assert other in [h.id for h in spread] and {h.metadata["day"] for h in spread} == {1, 2}
    with pytest.raises(ValueError, match=r"MemoryConfig.day_diversity must be >= 0"):
        MemoryConfig(day_diversity=-1.0)


# ------------------------------------------------------------------------------------------- determinism
_FUSION_SCRIPT = """
import numpy as np
from robochar.memory import retrieval
from robochar.memory.lexical import LexicalIndex
words = ("violin lesson demo rehearsal cable museum painting kids tea exam fluids final sister coffee morning run "
         "project deadline garden rain train ticket concert piano").split()
index = LexicalIndex()
for n in range(60):
    index.add(f"m{n:02d}", "episodic", " ".join(words[(n * k + k * k) % len(words)] for k in range(1, 4 + n % 9)))
hits = index.search("violin demo cable museum tea exam fluids sister coffee project garden piano rain", 40,
                    ["episodic"])
lex = np.array([h[2] for h in hits])
cos = np.linspace(0.1, 0.9, len(hits))
for method in ("rrf", "weighted", "bm25"):
    rel = retrieval.fuse(cos, lex, method)
    print(method, " ".join(f"{h[0]}:{float(x).hex()}" for h, x in zip(hits, rel)))
"""

_RETRIEVE_SCRIPT = """
import tempfile
from robochar.util.clock import SimTime
from robochar.memory import MemoryStore
words = ("violin lesson demo rehearsal cable museum painting kids tea exam fluids final sister coffee morning run "
         "project deadline garden rain train ticket concert piano").split()
with tempfile.TemporaryDirectory() as d:
    store = MemoryStore(d, robot="kit")
    store.add_episodes([{"time": SimTime(1 + n // 8, 8.0 + n % 8), "speaker": ("Ella", "Sam", "Mike")[n % 3],
                         "utterance": " ".join(words[(n * k + k * k) % len(words)] for k in range(1, 4 + n % 9)),
                         "importance": 1 + n % 10} for n in range(40)])
    hits = store.retrieve("What did Sam say about the violin demo, the cable and the museum tea?", SimTime(6, 9.0),
                          k=10)
    print(" ".join(f"{h.id}:{h.score.hex()}:{h.relevance.hex()}:{h.lexical.hex()}" for h in hits))
"""


def _under_two_hash_seeds(script: str) -> list[str]:
    root = Path(__file__).resolve().parents[1]
    out = []
    for seed in ("1", "2"):
        env = {**os.environ, "PYTHONHASHSEED": seed, "PYTHONPATH": str(root)}
        done = subprocess.run([sys.executable, "-c", script], env=env, cwd=root, capture_output=True, text=True,
                              timeout=300, check=True)
        out.append(done.stdout)
    return out


def test_fused_scores_do_not_depend_on_the_string_hash_seed():
    """BM25 sums one term's share after another: the order of the query's terms must not follow the hash seed
    (it did with ``for term in set(...)``, so the last bits of the scores changed from process to process)."""
    out = _under_two_hash_seeds(_FUSION_SCRIPT)
    assert out[0].count(":0x") >= 60 and out[0] == out[1]


def test_retrieval_scores_do_not_depend_on_the_string_hash_seed():
    """The same through the store: ids, scores, relevance and BM25 of a retrieval are bit-identical."""
    out = _under_two_hash_seeds(_RETRIEVE_SCRIPT)
    assert out[0].count(":0x") == 30 and out[0] == out[1]
