"""Reflection keeps what structure proposes: the review call may only drop a candidate with a reason code checks.

Real chromadb in a temp dir, the scripted chat model through StructuredLLM. The reply of the review call is written
from the prompt the reflection sent (so a test can name a candidate by its number), then parsed and validated by
StructuredLLM like any reply.
"""

from __future__ import annotations

import json
import re

import pytest
from langchain_core.messages import HumanMessage

from robochar import DATA_DIR
from robochar.util.clock import SimTime

from robochar.llm import LLMOutputError, StructuredLLM, make_chat_model
from robochar.memory import MemoryStore
from robochar.memory.candidates import names_in
from robochar.memory.reflection import MAX_CALLS, ReflectionReview

SEED = DATA_DIR / "memories" / "exam_week_seed.yaml"
MIKE = "Mike teaches Ella's fluids course."
COMFORT = "Jasmine tea comforts Ella when Ella feels stressed."
FINAL = "Ella has a fluids final and feels stressed about it."


@pytest.fixture
def store(tmp_path):
    return MemoryStore(tmp_path / "mem", robot="caleb")


def dinner(store: MemoryStore) -> str:
    """Day 1 dinner as Character stores it: ``people`` holds only the speaker, Mike is only in her words."""
    eid = store.add_episode(
        time=SimTime(1, 18.5), speaker="Ella", cues="looks concerned and stressed",
        utterance="It's just too much to review for the fluids final. Why is Mike giving us such a hard time?",
        human_emotion="stressed", human_valence=-0.6, appraisal_summary="Ella is overwhelmed by the fluids final.",
        robot_emotion="concerned", action="brew_drink(drink=jasmine_tea)", speech="Fluids is tough. Tea first.",
        importance=7, people=["Ella"], objects=["jasmine_tea"])
    store.add_reaction(eid, '[smiles a little] "Thanks, this helps a bit."', 0.1)
    return eid


class FromPrompt:
    """A reflection LLM whose review reply is built from the prompt: ``reply(numbers)`` gets {candidate text: n}."""

    def __init__(self, reply, max_repairs: int = 0) -> None:
        self.reply, self.max_repairs, self.calls = reply, max_repairs, []

    def call(self, stage, schema, messages):
        numbers = {m.group(2): int(m.group(1)) for m in re.finditer(r"^(\d+)\. (.+?) \(from ", messages[-1].content,
                                                                    re.MULTILINE)}
        text = self.reply(numbers) if stage == "memory_reflect_review" else json.dumps({"pairs": []})
        replies = text if isinstance(text, list) else [text]
        llm = StructuredLLM(make_chat_model("scripted", replies=replies), max_repairs=self.max_repairs)
        try:
            return llm.call(stage=stage, schema=schema, messages=messages)
        finally:
            self.calls += llm.calls


def review(drop=(), reword=()) -> str:
    return json.dumps({"drop": list(drop), "reword": list(reword), "insight": "", "insight_evidence": []})


def test_mike_named_in_her_words_becomes_a_person_fact_citing_the_episode(store):
    eid = dinner(store)
    llm = FromPrompt(lambda n: review())
    ids = store.reflect(1, llm, now=SimTime(1, 23.0))
    recs = {r["text"]: r for r in store.get(ids)}
    assert MIKE in recs, list(recs)
    mike = recs[MIKE]["metadata"]
    assert mike["subject"] == "Mike" and mike["relation"] == "teacher" and mike["object"] == "Ella"
    assert mike["sources"] == [eid] == mike["evidence"]
    assert {COMFORT, FINAL} <= set(recs)
    assert all(r["metadata"]["sources"] == [eid] for r in recs.values())
    assert len(llm.calls) <= MAX_CALLS
    # the same name without school words around it is only "someone Ella mentioned"
    other = store.add_episode(time=SimTime(2, 9.0), speaker="Ella", utterance="I ran into Sam this morning, so weird.",
                              importance=4, people=["Ella"])
    ids2 = store.reflect(2, FromPrompt(lambda n: review()), now=SimTime(2, 23.0))
    sam = [r for r in store.get(ids2) if r["metadata"]["subject"] == "Sam"]
    assert [r["text"] for r in sam] == ["Sam is someone Ella mentioned."] and sam[0]["metadata"]["sources"] == [other]


def test_names_are_read_from_capitalised_words_that_are_not_common_words():
    said = "Thanks! On Fridays Tom and I meet. Priya is coming by. We fly to Berlin in May, Caleb. I talked to Sam."
    assert names_in(said, exclude={"Ella", "caleb"}) == ["Tom", "Priya", "Sam"]
    assert names_in("You won't believe this, Mike curved me!", exclude={"Ella"}) == ["Mike"]


def test_drops_whose_reason_fails_the_check_are_ignored_and_the_facts_kept(store):
    eid = dinner(store)
    bad = lambda n: review(drop=[  # noqa: E731
        {"n": n[COMFORT], "reason": "duplicate_of", "ref": "sem-does-not-exist"},  # no such memory
        {"n": n[FINAL], "reason": "contradicted_by", "ref": eid},  # the very episode it was read from
        {"n": n[MIKE], "reason": "not_about_the_person", "ref": ""},  # it names Ella
        {"n": 42, "reason": "not_about_the_person", "ref": ""},  # no such candidate
    ])
    ids = store.reflect(1, FromPrompt(bad), now=SimTime(1, 23.0))
    assert {MIKE, COMFORT, FINAL} <= {r["text"] for r in store.get(ids)}
    report = store.last_reflection
    assert report.dropped == [] and len(report.ignored) == 4
    why = {i.get("text", ""): i["why"] for i in report.ignored}
    assert "no live memory" in why[COMFORT] and "read from" in why[FINAL] and "ella" in why[MIKE]


def test_a_valid_duplicate_of_drops_the_candidate(store):
    store.load_seed(SEED)
    dinner(store)
    seed_tea = "seed-ella-likes-jasmine-tea"  # "Ella's favourite tea is jasmine tea; a warm cup calms her ..."
    n_before = store.count("semantic")
    llm = FromPrompt(lambda n: review(drop=[{"n": n[COMFORT], "reason": "duplicate_of", "ref": seed_tea},
                                            {"n": n[MIKE], "reason": "duplicate_of", "ref": seed_tea}]))
    ids = store.reflect(1, llm, now=SimTime(1, 23.0))
    texts = {r["text"] for r in store.get(ids)}
    assert COMFORT not in texts and seed_tea not in ids
    assert MIKE in texts  # the seed does not name Mike: that drop fails its check
    report = store.last_reflection
    assert [d["text"] for d in report.dropped] == [COMFORT]
    assert [i["text"] for i in report.ignored] == [MIKE]
    assert store.count("semantic") == n_before + len(ids)


def test_a_valid_contradiction_drops_and_rewording_must_keep_names_and_objects(store):
    liked = store.add_episode(time=SimTime(3, 13.0), speaker="Ella", utterance="I love jasmine tea.", importance=4,
                              people=["Ella"], objects=["jasmine_tea"])
    later = store.add_episode(time=SimTime(3, 20.0), speaker="Ella", utterance="No jasmine tea tonight, please.",
                              importance=4, people=["Ella"])
    assert liked != later
    routine = store.add_episode(time=SimTime(3, 21.0), speaker="Ella", utterance="I usually read before bed.",
                                importance=4, people=["Ella"])
    loves = "Ella loves jasmine tea."
    reads = "Ella usually reads before bed."
    llm = FromPrompt(lambda n: review(
        drop=[{"n": n[loves], "reason": "contradicted_by", "ref": later}],
        reword=[{"n": n[reads], "text": "Before bed, Ella usually reads."}]))  # keeps every subject/object word
    ids = store.reflect(3, llm, now=SimTime(3, 23.0))
    recs = {r["text"]: r for r in store.get(ids)}
    assert loves not in recs
    assert "Before bed, Ella usually reads." in recs
    assert recs["Before bed, Ella usually reads."]["metadata"]["sources"] == [routine]
    # a rewording that loses the object (or flips the negation) is rejected: the structure's text is kept
    store2 = MemoryStore(store.path.parent / "mem2", robot="caleb")
    store2.add_episode(time=SimTime(3, 21.0), speaker="Ella", utterance="I usually read before bed.", importance=4,
                       people=["Ella"])
    llm2 = FromPrompt(lambda n: review(reword=[{"n": n[reads], "text": "Ella likes evenings."}]))
    ids2 = store2.reflect(3, llm2, now=SimTime(3, 23.0))
    assert reads in {r["text"] for r in store2.get(ids2)}
    assert store2.last_reflection.reword_rejected[0]["text"] == "Ella likes evenings."


def test_a_reply_still_invalid_after_repairs_objects_to_nothing(store, tmp_path):
    """The typed error is raised by the LLM layer (raw replies logged) and caught by the reflection: an invalid
    objection is no objection, so every candidate stands and the report says why; the run goes on."""
    store.load_seed(SEED)
    dinner(store)
    old_style = json.dumps({"drop": [1, 2], "insight": "x", "insight_evidence": []})  # numbers without a reason
    llm = FromPrompt(lambda n: [old_style, old_style], max_repairs=1)
    with pytest.raises(LLMOutputError):  # what the LLM layer does with this reply
        FromPrompt(lambda n: [old_style, old_style], max_repairs=1).call(
            stage="memory_reflect_review", schema=ReflectionReview, messages=[HumanMessage(content="x")])
    ids = store.reflect(1, llm, now=SimTime(1, 23.0))
    report = store.last_reflection
    assert [c.ok for c in llm.calls] == [False, False] and all(c.raw for c in llm.calls)  # the raw text is logged
    assert report.llm_errors and report.llm_errors[0].startswith("memory_reflect_review")
    assert report.candidates and report.dropped == []
    assert len(ids) >= 1  # the structure's candidates were stored
