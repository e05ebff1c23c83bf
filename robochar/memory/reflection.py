"""Daily reflection: the day's episodes become semantic memories (preferences, people, what comforted her).

Structure proposes, the LLM may only object (for a small model, SmolLM2-135M): candidate facts are extracted
deterministically from the episodes' words and typed fields (stated preferences and routines, every person named,
what comforted or annoyed her from her perceived reaction, topics such as "fluids final";
:mod:`robochar.memory.candidates`), each citing the episode ids it comes from (``sources``). Every candidate is KEPT unless the LLM gives a checkable reason to drop it, in at most
two calls:

1. ``memory_reflect_review``: drops, each with a reason from a closed set that code checks (``duplicate_of`` a live
   memory id whose text overlaps the candidate's; ``contradicted_by`` another episode of the day whose words name the
   candidate's object with the opposite polarity; ``not_about_the_person``: the candidate names none of the day's
   speakers); rewordings, kept only if they keep the candidate's subject and object words and its negation; at most one
   extra insight citing episode ids. A drop whose reason fails its check is ignored (the fact is kept) and noted in
   :attr:`ReflectionReport.ignored`. A reply still invalid after the bounded repairs (the call log keeps its raw
   text, the typed :class:`~robochar.llm.LLMOutputError` is caught here) objects to nothing: every candidate is kept
   and :attr:`ReflectionReport.llm_errors` says so.
2. ``memory_reflect_contradiction`` (only for pairs the structured fields leave undecided): is a new fact the same
   as, contradicting, or compatible with a similar stored one.

Then each fact is merged into a near-duplicate (cosine >= ``merge_cosine``, or same subject/relation/object),
supersedes a contradicted one (the old stays, ``superseded_by`` set, not retrieved by default), or is added.
"""

from __future__ import annotations

import json
import logging
import re
from dataclasses import dataclass, field
from typing import Annotated, Any, Literal

import numpy as np
from langchain_core.messages import HumanMessage, SystemMessage
from pydantic import BaseModel, Field

from robochar.util.clock import SimTime
from robochar.llm.errors import LLMOutputError
from robochar.memory.archive import sweep
from robochar.memory.candidates import BRACKETS, PERSON_RELATIONS, Candidate, extract_candidates, words
from robochar.memory.collection import MemoryCollection
from robochar.memory.facts import add_fact
from robochar.memory.lexical import tokens
from robochar.memory.records import decode_metadata
from robochar.prompts import render

logger = logging.getLogger(__name__)

MAX_CALLS = 2
_NEGATIONS = re.compile(r"\b(not|no|never|none|nothing|n't|dont|don't|didn't|doesn't|won't|can't|cannot|isn't|wasn't|"
                        r"aren't|hate[sd]?|dislike[sd]?|stop|anymore)\b|n't\b", re.IGNORECASE)
_POSITIVE = re.compile(r"\b(love[sd]?|like[sd]?|enjoy(s|ed)?|adore[sd]?|favou?rite|prefer(s|red)?|best|great|"
                       r"perfect|delicious|yum)\b", re.IGNORECASE)
#: a ``duplicate_of`` memory must contain at least this share of the candidate's content words (and all of its
#: subject and object words); "at least half" was chosen a priori, not fitted to the evaluation day logs
DUPLICATE_OVERLAP = 0.5

EpisodeId = Annotated[str, Field(max_length=48)]
DropReason = Literal["duplicate_of", "contradicted_by", "not_about_the_person"]


class CandidateDrop(BaseModel):
    """Drop candidate ``n`` for a reason code checks: ``ref`` is the memory id (duplicate_of) or episode id
    (contradicted_by); empty for not_about_the_person."""

    n: int = Field(ge=0, le=99)
    reason: DropReason
    ref: str = Field(default="", max_length=48)


class CandidateReword(BaseModel):
    """A clearer wording of kept candidate ``n`` (kept only if it keeps the candidate's subject and object words)."""

    n: int = Field(ge=0, le=99)
    text: str = Field(max_length=120)


class ReflectionReview(BaseModel):
    """Reply of call 1: drops with checkable reasons, rewordings, at most one extra insight with its evidence ids."""

    drop: list[CandidateDrop] = Field(default_factory=list, max_length=8)
    reword: list[CandidateReword] = Field(default_factory=list, max_length=4)
    insight: str = Field(default="", max_length=120)
    insight_evidence: list[EpisodeId] = Field(default_factory=list, max_length=3)


class PairJudgement(BaseModel):
    pair: int = Field(ge=1, le=20)
    verdict: Literal["same", "contradicts", "compatible"]


class ContradictionJudgements(BaseModel):
    """Reply of call 2: for each numbered pair (new fact, stored fact), the verdict."""

    pairs: list[PairJudgement] = Field(default_factory=list, max_length=8)


@dataclass
class ReflectionReport:
    """What one reflection did, for inspection (``MemoryStore.last_reflection``): the candidates, the drops that
    passed their check, the drops that were ignored and why, the rewordings applied and rejected."""

    day: int
    candidates: list[dict] = field(default_factory=list)
    dropped: list[dict] = field(default_factory=list)
    ignored: list[dict] = field(default_factory=list)
    reworded: list[dict] = field(default_factory=list)
    reword_rejected: list[dict] = field(default_factory=list)
    insight: str = ""
    stored: list[str] = field(default_factory=list)
    llm_errors: list[str] = field(default_factory=list)  # calls whose reply stayed invalid after the repairs




def _messages(template: str, **fields: Any) -> list:
    return [SystemMessage(content=render("memory_reflect_system")), HumanMessage(content=render(template, **fields))]


def _key_stems(c: Candidate) -> set[str]:
    """The stemmed content words of a candidate's subject and object (what a rewording or a duplicate must keep)."""
    return set(tokens(f"{c.subject} {words(c.obj)}"))


def _negated(text: str) -> bool:
    return bool(_NEGATIONS.search(text))


def _said(rec: dict) -> str:
    """What the person said in an episode (utterance and reaction words, without the robot's speech or cues)."""
    f = json.loads(rec["metadata"].get("fields_json") or "{}")
    return f"{f.get('utterance', '')} {BRACKETS.sub(' ', f.get('reaction') or '')}".replace('"', " ")


def check_drop(c: Candidate, drop: CandidateDrop, episodes: dict[str, dict], live: dict[str, dict],
               speakers: set[str]) -> str:
    """Why a drop fails its check ("" if it passes).

    - ``duplicate_of``: ``ref`` is a live (not superseded) semantic memory whose text has all the candidate's subject
      and object words and at least :data:`DUPLICATE_OVERLAP` of its content words.
    - ``contradicted_by``: ``ref`` is an episode of the day, not one the candidate was read from, whose words name the
      candidate's object and carry the opposite polarity (a negation for a positive or neutral fact, a liking word for
      a dislike).
    - ``not_about_the_person``: the candidate names none of the day's speakers (in its text, subject, object or people).
    """
    if drop.reason == "duplicate_of":
        rec = live.get(drop.ref)
        if rec is None:
            return f"no live memory with id {drop.ref!r}"
        have, mine = set(tokens(rec["text"])), set(tokens(c.text))
        if not _key_stems(c) <= have:
            return f"memory {drop.ref} does not name {sorted(_key_stems(c) - have)}"
        if len(mine & have) < DUPLICATE_OVERLAP * len(mine):
            return f"memory {drop.ref} shares {len(mine & have)} of {len(mine)} content words"
        return ""
    if drop.reason == "contradicted_by":
        rec = episodes.get(drop.ref)
        if rec is None:
            return f"no episode {drop.ref!r} on this day"
        if drop.ref in c.evidence:
            return f"episode {drop.ref} is where the candidate was read from"
        said = _said(rec)
        target = set(tokens(words(c.obj))) if c.obj else set(tokens(c.text)) - set(tokens(c.subject))
        if not target or not target <= set(tokens(said)):
            return f"episode {drop.ref} does not mention {sorted(target)}"
        opposite = _POSITIVE.search(said) if c.polarity < 0 else _NEGATIONS.search(said)
        return "" if opposite else f"episode {drop.ref} does not say the opposite"
    names = {s.lower() for s in speakers}
    mentioned = {w.lower() for w in re.findall(r"[A-Za-z]+", f"{c.text} {c.subject} {c.obj}")} | {
        p.lower() for p in c.people}
    return f"the candidate is about {sorted(names & mentioned)}" if names & mentioned else ""


def check_reword(c: Candidate, text: str) -> str:
    """Why a rewording is rejected ("" if kept): it must keep the subject and object words and the negation."""
    text = text.strip()
    if not text:
        return "empty"
    missing = _key_stems(c) - set(tokens(text))
    if missing:
        return f"drops {sorted(missing)}"
    if _negated(text) != _negated(c.text):
        return "changes the negation"
    return ""


def reflect(col: MemoryCollection, day: int, llm: Any, now: SimTime) -> ReflectionReport:
    """Reflect on the episodes of ``day`` (at most 2 LLM calls); returns the report, whose ``stored`` lists the new or
    merged semantic memory ids (``MemoryStore.reflect`` keeps it as ``last_reflection`` and returns those ids).

    Every candidate is kept unless the review call gives a drop reason that passes :func:`check_drop`; what was
    dropped, ignored and reworded is in the :class:`ReflectionReport`. Ends with :func:`robochar.memory.archive.sweep`
    (memories whose retention has fallen below the threshold are archived).

    Args:
        col: The robot's collections.
        day: Simulated day whose episodes are reflected on.
        llm: A :class:`robochar.llm.StructuredLLM` (anything with ``call(stage, schema, messages)``).
        now: Current simulated time (``valid_from`` of new memories).

    A reply still invalid after the bounded repairs objects to nothing: every candidate is kept, the error is in
    report's ``llm_errors`` and the raw replies in the call log.

    Raises:
        ValueError: ``day`` is not an integer >= 1.
    """
    if not isinstance(day, int) or isinstance(day, bool) or day < 1:
        raise ValueError(f"reflect: 'day' must be an integer >= 1, got {day!r}")
    col.flush()
    got = col.collection("episodic").get(where={"day": day}, include=["documents", "metadatas"])
    episodes = [{"id": i, "text": d, "metadata": decode_metadata(m)}
                for i, d, m in zip(got["ids"], got["documents"], got["metadatas"])]
    episodes.sort(key=lambda r: r["metadata"]["time_hours"])
    report = ReflectionReport(day)
    if not episodes:
        return report
    by_id = {r["id"]: r for r in episodes}
    speakers = {r["metadata"].get("speaker") for r in episodes if r["metadata"].get("speaker")}
    candidates, _ = extract_candidates(episodes, col)
    report.candidates = [{"n": n, "text": c.text, "relation": c.relation, "sources": c.evidence}
                         for n, c in enumerate(candidates, 1)]
    live = {r["id"]: r for r in col.records("semantic") if not r["metadata"].get("superseded_by")}
    shown = _related_memories(col, candidates, live)
    ep_lines = "\n".join(f"- [{r['id']}] {r['text'][:300]}" for r in episodes)
    mem_lines = "\n".join(f"- [{i}] {live[i]['text'][:140]}" for i in shown) or "(none)"
    cand_lines = "\n".join(f"{n}. {c.text} (from {', '.join(c.evidence)})" for n, c in enumerate(candidates, 1))
    try:
        rev = llm.call(stage="memory_reflect_review", schema=ReflectionReview,
                       messages=_messages("memory_reflect_review", day=day, episodes=ep_lines, memories=mem_lines,
                                          candidates=cand_lines or "(none)"))
    except LLMOutputError as err:  # an invalid objection is no objection: structure's candidates stand
        report.llm_errors.append(f"memory_reflect_review: {'; '.join(err.errors)}")
        logger.warning("day %d: review reply invalid after repairs; every candidate kept", day)
        rev = ReflectionReview()
    dropped: set[int] = set()
    for d in rev.drop:
        if not 1 <= d.n <= len(candidates):
            report.ignored.append({**d.model_dump(), "why": "no such candidate"})
            continue
        why = check_drop(candidates[d.n - 1], d, by_id, live, speakers)
        if why:
            report.ignored.append({**d.model_dump(), "text": candidates[d.n - 1].text, "why": why})
            logger.info("day %d: drop of %r ignored (%s: %s)", day, candidates[d.n - 1].text, d.reason, why)
        else:
            dropped.add(d.n)
            report.dropped.append({**d.model_dump(), "text": candidates[d.n - 1].text})
    for r in rev.reword:
        if not 1 <= r.n <= len(candidates) or r.n in dropped:
            continue
        c = candidates[r.n - 1]
        why = check_reword(c, r.text)
        if why:
            report.reword_rejected.append({"n": r.n, "text": r.text, "why": why})
        else:
            report.reworded.append({"n": r.n, "from": c.text, "text": r.text.strip()})
            c.text = r.text.strip()
    facts = [c for n, c in enumerate(candidates, 1) if n not in dropped]
    evidence = [e for e in rev.insight_evidence if e in by_id]  # invented ids are dropped
    if rev.insight.strip() and evidence:
        imp = max(by_id[e]["metadata"]["importance"] for e in evidence)
        speaker = episodes[0]["metadata"]["speaker"]
        facts.append(Candidate(rev.insight.strip(), subject=speaker, relation="fact", evidence=evidence,
                               importance=imp, people=[speaker]))
        report.insight = rev.insight.strip()
    report.stored = _integrate(col, facts, llm, now)
    sweep(col, now)  # end of day: archive what has faded (moved, not deleted)
    return report


def _related_memories(col: MemoryCollection, candidates: list[Candidate], live: dict[str, dict], k: int = 5) -> list[str]:
    """Ids of the live semantic memories nearest to the candidates (what a ``duplicate_of`` may point to)."""
    if not candidates or not live:
        return []
    vecs = col.embed([c.text for c in candidates])
    got = col.collection("semantic").get(ids=list(live), include=["embeddings"])
    mat = np.asarray(got["embeddings"], dtype=np.float32)
    best = (mat @ np.asarray(vecs, dtype=np.float32).T).max(axis=1)
    order = np.argsort(-best, kind="stable")[:k]
    return [got["ids"][i] for i in order]


def _integrate(col: MemoryCollection, facts: list[Candidate], llm: Any, now: SimTime) -> list[str]:
    """Merge, supersede or add each fact (at most one LLM call for the undecided pairs)."""
    cfg = col.config
    if not facts:
        return []
    vecs = col.embed([f.text for f in facts])
    live = col.records("semantic")
    live = [r for r in live if not r["metadata"].get("superseded_by")]
    live_vecs = (col.collection("semantic").get(ids=[r["id"] for r in live], include=["embeddings"])
                 if live else {"ids": [], "embeddings": []})
    emb_of = dict(zip(live_vecs["ids"], live_vecs["embeddings"]))
    decisions: list[tuple[str, dict | None]] = []  # ("add"|"merge"|"supersede"|"ask", stored record)
    also: dict[int, list[dict]] = {}  # fact index -> further stored records its "supersede" replaces
    asks: list[tuple[int, dict]] = []
    for n, (fact, v) in enumerate(zip(facts, vecs)):
        best, best_cos, decision = None, -1.0, ("add", None)
        for r in live:
            m = r["metadata"]
            cos = float(np.dot(v, np.asarray(emb_of[r["id"]], dtype=np.float32)))
            same_subject = m["subject"].lower() == fact.subject.lower()
            same_target = same_subject and bool(fact.obj) and m["object"].lower() == fact.obj.lower()
            if same_target:
                if m["polarity"] * fact.polarity < 0 or (m["relation"] == "person" and fact.relation in PERSON_RELATIONS):
                    decision = ("supersede", r)  # opposite polarity, or a known relation replaces "mentioned"
                    # she no longer likes coffee: every stored fact of the other sign about it goes, not only the
                    # first ("likes coffee" and "coffee comforts her" alike)
                    also[n] = [o for o in live if o is not r and o["metadata"]["subject"].lower() == fact.subject.lower()
                               and o["metadata"]["object"].lower() == fact.obj.lower()
                               and o["metadata"]["polarity"] * fact.polarity < 0]
                    break
                if m["relation"] == fact.relation or fact.relation == "person":
                    decision = ("merge", r)
                    break
                continue  # same target, different relation (likes vs comforted_by): compatible
            if cos >= cfg.merge_cosine:
                decision = ("merge", r)
                break
            free_text = not fact.obj or not m["object"]
            if same_subject and free_text and cos >= cfg.contradiction_cosine and cos > best_cos:
                best, best_cos = r, cos  # structure cannot decide: ask the LLM (call 3)
        if decision[0] == "add" and best is not None:
            decision = ("ask", best)
            asks.append((n, best))
        decisions.append(decision)
    if asks:
        asks = asks[:8]
        pair_lines = "\n".join(f"{k}. NEW: {facts[n].text} | STORED: {r['text']}" for k, (n, r) in enumerate(asks, 1))
        try:
            judged = llm.call(stage="memory_reflect_contradiction", schema=ContradictionJudgements,
                              messages=_messages("memory_reflect_contradiction", pairs=pair_lines))
            verdict = {j.pair: j.verdict for j in judged.pairs if 1 <= j.pair <= len(asks)}
        except LLMOutputError as err:  # undecided pairs stay compatible: the new fact is added beside the old
            report.llm_errors.append(f"memory_reflect_contradiction: {'; '.join(err.errors)}")
            verdict = {}
        for k, (n, r) in enumerate(asks, 1):
            v = verdict.get(k, "compatible")
            decisions[n] = ("merge", r) if v == "same" else ("supersede", r) if v == "contradicts" else ("add", None)
    out: list[str] = []
    for n, (fact, (action, rec)) in enumerate(zip(facts, decisions)):
        if action == "ask":
            action = "add"
        if action == "merge":
            out.append(merge_into(col, rec, fact, now))
            continue
        new_id = add_fact(col, fact.text, now, subject=fact.subject, relation=fact.relation, obj=fact.obj,
                          polarity=fact.polarity, evidence=fact.evidence, importance=fact.importance,
                          people=fact.people, objects=fact.objects, sources=fact.evidence)
        if action == "supersede":
            replaced = [rec] + [o for o in also.get(n, []) if not o["metadata"].get("superseded_by")]
            olds = [dict(o["metadata"], superseded_by=new_id, superseded_at=now.hours) for o in replaced]
            for o, m in zip(replaced, olds):
                o["metadata"] = m  # later facts of the day see it superseded
            col.update_metadata("semantic", [o["id"] for o in replaced], olds)
        out.append(new_id)
    return list(dict.fromkeys(out))


def merge_into(col: MemoryCollection, rec: dict, fact: Candidate, now: SimTime) -> str:
    """Merge a fact into a stored semantic memory: evidence union; strength up only when evidence is new."""
    m = dict(rec["metadata"])
    new_evidence = set(fact.evidence) - set(m["evidence"])
    m["evidence"] = sorted(set(m["evidence"]) | set(fact.evidence))
    m["sources"] = sorted(set(m.get("sources") or []) | set(fact.evidence))
    m["people"] = sorted(set(m["people"]) | set(fact.people))
    m["objects"] = sorted(set(m["objects"]) | set(fact.objects))
    m["importance"] = max(float(m["importance"]), float(fact.importance))
    if new_evidence:
        m["strength"] = float(m["strength"]) + col.config.strength_increment_days
    m["last_access_hours"] = max(float(m["last_access_hours"]), now.hours)
    col.update_metadata("semantic", [rec["id"]], [m])
    return rec["id"]
