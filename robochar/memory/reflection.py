"""Daily reflection: the day's episodes become semantic memories (preferences, people, what comforted her).

Structured for a small model (SmolLM2-135M): candidate facts are extracted deterministically from the episodes'
typed fields (reactions and their valence, objects, people, topics such as "fluids final", stated likes); the LLM
only filters and fills closed choices, in at most three calls:

1. ``memory_reflect_select``: which numbered candidates are wrong or trivial (dropped), plus at most one extra insight
   of <= 120 characters citing episode ids (ids that do not exist are dropped; an insight without evidence is dropped).
2. ``memory_reflect_people`` (only if someone besides the speaker was mentioned): each person's relation to the
   speaker, from a closed list (teacher, friend, family, classmate, colleague, other); the schema has one key per
   name, so the model cannot invent or blank a name.
3. ``memory_reflect_contradiction`` (only for pairs the structured fields leave undecided): is a new fact the same
   as, contradicting, or compatible with a similar stored one.

Then each fact is merged into a near-duplicate (cosine >= ``merge_cosine``, or same subject/relation/object),
supersedes a contradicted one (the old stays, ``superseded_by`` set, not retrieved by default), or is added.
"""

from __future__ import annotations

import json
import logging
import re
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Annotated, Any, Literal

import numpy as np
from langchain_core.messages import HumanMessage, SystemMessage
from pydantic import BaseModel, Field, create_model

from robochar.clock import SimTime
from robochar.llm.errors import LLMOutputError
from robochar.memory.records import decode_metadata, words_of
from robochar.memory.statements import statements
from robochar.prompts import render

logger = logging.getLogger(__name__)

if TYPE_CHECKING:
    from robochar.memory.store import MemoryStore

MAX_CALLS = 3
_TOPIC = re.compile(r"\b([A-Za-z][A-Za-z-]{2,20})\s+(final|exam|midterm|test|quiz|course|class|interview|deadline)s?\b",
                    re.IGNORECASE)
_TOPIC_STOP = {"the", "my", "a", "an", "this", "that", "our", "your", "his", "her", "their", "next", "last", "big"}
_HELPED = re.compile(r"\b(helps?|helped|better|calm(s|er|ed)?|cheers? me|perfect|exactly what I needed)\b", re.IGNORECASE)
_BRACKETS = re.compile(r"\[[^\]]*\]")
PERSON_RELATIONS = ("teacher", "friend", "family", "classmate", "colleague", "other")

EpisodeId = Annotated[str, Field(max_length=48)]


class ReflectionSelection(BaseModel):
    """Reply of call 1: candidate numbers to drop, and at most one extra insight with its evidence ids."""

    drop: list[Annotated[int, Field(ge=1, le=99)]] = Field(default_factory=list, max_length=12)
    insight: str = Field(default="", max_length=120)
    insight_evidence: list[EpisodeId] = Field(default_factory=list, max_length=3)


def people_schema(names: list[str]) -> type[BaseModel]:
    """Reply of call 2: one required key per person asked, each a closed choice of relation.

    The keys are the names themselves, so constrained decoding writes every name exactly and a small model only has
    to choose the relation (a free ``name`` field let SmolLM2-135M answer ``""``).
    """
    relation = Literal[PERSON_RELATIONS]  # type: ignore[valid-type]
    fields = {f"person_{i}": (relation, Field(alias=name)) for i, name in enumerate(names)}
    return create_model("PeopleRelations", **fields)  # type: ignore[call-overload]


class PairJudgement(BaseModel):
    pair: int = Field(ge=1, le=20)
    verdict: Literal["same", "contradicts", "compatible"]


class ContradictionJudgements(BaseModel):
    """Reply of call 3: for each numbered pair (new fact, stored fact), the verdict."""

    pairs: list[PairJudgement] = Field(default_factory=list, max_length=8)


@dataclass
class Candidate:
    """A candidate semantic memory with its structured fields and evidence."""

    text: str
    subject: str
    relation: str
    obj: str = ""
    polarity: int = 0
    evidence: list[str] = field(default_factory=list)
    importance: float = 5.0
    people: list[str] = field(default_factory=list)
    objects: list[str] = field(default_factory=list)

    @property
    def key(self) -> tuple[str, str, str]:
        return (self.subject.lower(), self.relation, self.obj.lower())


words = words_of


def _topic(text: str) -> str:
    for m in _TOPIC.finditer(text):
        if m.group(1).lower() not in _TOPIC_STOP:
            return f"{m.group(1).lower()} {m.group(2).lower()}"
    return ""


def comfort(obj: str, who: str, feeling: str, common: dict) -> Candidate:
    """ "Jasmine tea comforts Ella when Ella feels stressed." (the feeling as the robot perceived it, if negative)."""
    negative = feeling and feeling.lower() not in ("neutral", "happy", "joy", "excited", "relaxed", "calm")
    when = f" when {who} feels {feeling}" if negative else ""
    return Candidate(f"{words(obj).capitalize()} comforts {who}{when}.", relation="comforted_by", obj=obj, polarity=1,
                     **common)


def extract_candidates(episodes: list[dict], store: "MemoryStore") -> tuple[list[Candidate], dict[str, dict]]:
    """Deterministic candidate facts from episodes (decoded records), and person -> context for call 2.

    Returns:
        (candidates deduplicated by subject/relation/object with evidence merged, {person: {"topic", "evidence",
        "lines"}}).
    """
    cfg = store.config
    found: dict[tuple[str, str, str], Candidate] = {}
    people_ctx: dict[str, dict] = {}
    resolved: set[str] = set()  # people whose relation the words already state (no LLM call for them)

    def add(c: Candidate) -> None:
        if c.key in found:
            old = found[c.key]
            old.evidence = sorted(set(old.evidence) | set(c.evidence))
            old.importance = max(old.importance, c.importance)
        else:
            found[c.key] = c

    for rec in episodes:
        m, eid = rec["metadata"], rec["id"]
        if not m.get("fields_json"):
            continue
        f = json.loads(m["fields_json"])
        who, imp = f["speaker"], float(m["importance"])
        emotion = f.get("human_emotion") or "upset"
        objs, act = list(f.get("objects") or []), words(f.get("action") or "")
        reaction_words = _BRACKETS.sub(" ", f.get("reaction") or "").replace('"', " ").strip()
        said = f"{f.get('utterance', '')} {reaction_words}"
        topic = _topic(said)
        common = dict(subject=who, evidence=[eid], importance=imp, people=[who], objects=objs)
        feeling = f.get("human_emotion") or ""  # the robot's perception of her emotion at that turn
        # what she said, in words: preferences, routines, people, concerns, events (robochar.memory.statements)
        for st in statements(f.get("utterance", ""), who) + statements(reaction_words, who):
            add(Candidate(st.text, subject=st.subject, relation=st.relation, obj=st.obj, polarity=st.polarity,
                          evidence=[eid], importance=imp, people=list(st.people or (who,)), objects=objs))
            if st.relation in PERSON_RELATIONS[:5] or st.relation == "person":
                resolved.add(st.subject)
        # what she said after what I did: an object I brought that she says helped
        if objs and reaction_words and _HELPED.search(reaction_words):
            add(comfort(objs[0], who, feeling, common))
        rv = f.get("reaction_valence") if f.get("reaction") else None  # perceived from her reaction; None: unknown
        hv = f.get("human_valence", 0.0)
        if rv is not None and hv < 0 and rv - hv >= cfg.reflection_comfort_gain:
            if objs:
                add(comfort(objs[0], who, feeling, common))
            elif act:
                add(Candidate(f"When {who} feels {emotion}, it helps when I {act}.", relation="comforted_by",
                              obj=f.get("action", ""), polarity=1, **common))
        if rv is not None and rv >= cfg.reflection_like_valence:
            for o in objs:
                add(Candidate(f"{who} likes {words(o)}.", relation="likes", obj=o, polarity=1, **common))
        if rv is not None and rv <= cfg.reflection_dislike_valence and objs:
            add(Candidate(f"{who} did not like the {words(objs[0])} I offered.", relation="dislikes", obj=objs[0],
                          polarity=-1, **common))
        if topic:
            feeling_txt = f" and feels {emotion} about it" if hv < 0 else ""
            add(Candidate(f"{who} has a {topic}{feeling_txt}.", relation="concern" if feeling_txt else "event",
                          obj=topic.replace(" ", "_"), polarity=0, **common))
        for p in f.get("people") or []:
            if p != who and p not in resolved and p.lower() not in (store.robot, "i", "me"):
                ctx = people_ctx.setdefault(p, {"topic": "", "evidence": [], "lines": [], "speaker": who,
                                                "importance": imp})
                ctx["topic"] = ctx["topic"] or topic
                ctx["evidence"].append(eid)
                ctx["lines"].append(f.get("utterance", ""))
                ctx["importance"] = max(ctx["importance"], imp)
    ranked = sorted(found.values(), key=lambda c: (-c.importance, -len(c.evidence), c.text))
    people_ctx = {p: c for p, c in people_ctx.items() if p not in resolved}
    return ranked[: cfg.reflection_max_candidates], dict(list(people_ctx.items())[: cfg.reflection_max_people])


def person_fact(name: str, relation: str, ctx: dict) -> Candidate:
    """The semantic memory for a person's relation, e.g. "Mike teaches Ella's fluids course"."""
    who, topic = ctx["speaker"], ctx["topic"]
    subject_area = topic.split(" ")[0] if topic else ""
    if relation == "teacher":
        text = f"{name} teaches {who}'s {subject_area} course." if subject_area else f"{name} is {who}'s teacher."
    elif relation in PERSON_RELATIONS[1:5]:
        text = f"{name} is {who}'s {relation}."
    else:
        text = f"{who} talked about {name}" + (f" in connection with the {topic}." if topic else ".")
        relation = "person"
    return Candidate(text, subject=name, relation=relation, obj=who, polarity=0, evidence=sorted(set(ctx["evidence"])),
                     importance=ctx["importance"], people=[name, who], objects=[])


def _messages(template: str, **fields: Any) -> list:
    return [SystemMessage(content=render("memory_reflect_system")), HumanMessage(content=render(template, **fields))]


def reflect(store: "MemoryStore", day: int, llm: Any, now: SimTime) -> list[str]:
    """Reflect on the episodes of ``day``; returns the new or merged semantic memory ids (at most 3 LLM calls).

    Ends with :meth:`MemoryStore.sweep` (memories whose retention has fallen below the threshold are archived).

    Args:
        store: The memory store.
        day: Simulated day whose episodes are reflected on.
        llm: A :class:`robochar.llm.StructuredLLM` (anything with ``call(stage, schema, messages)``).
        now: Current simulated time (``valid_from`` of new memories).
    """
    if not isinstance(day, int) or isinstance(day, bool) or day < 1:
        raise ValueError(f"reflect: 'day' must be an integer >= 1, got {day!r}")
    store.flush()
    got = store.collection("episodic").get(where={"day": day}, include=["documents", "metadatas"])
    episodes = [{"id": i, "text": d, "metadata": decode_metadata(m)}
                for i, d, m in zip(got["ids"], got["documents"], got["metadatas"])]
    episodes.sort(key=lambda r: r["metadata"]["time_hours"])
    if not episodes:
        return []
    known_ids = {r["id"] for r in episodes}
    candidates, people = extract_candidates(episodes, store)
    ep_lines = "\n".join(f"- [{r['id']}] {r['text'][:300]}" for r in episodes)
    cand_lines = "\n".join(f"{n}. {c.text}" for n, c in enumerate(candidates, 1)) or "(none)"
    try:
        sel = llm.call(stage="memory_reflect_select", schema=ReflectionSelection,
                       messages=_messages("memory_reflect_select", day=day, episodes=ep_lines, candidates=cand_lines))
    except LLMOutputError as err:  # the failed attempts are in the call log; the day's facts are still kept
        logger.warning("day %d: no valid reflection selection (%s); every candidate kept, no insight", day, err)
        sel = ReflectionSelection()
    dropped = {n for n in sel.drop if 1 <= n <= len(candidates)}
    facts = [c for n, c in enumerate(candidates, 1) if n not in dropped]
    evidence = [e for e in sel.insight_evidence if e in known_ids]  # invented ids are dropped
    if sel.insight.strip() and evidence:
        imp = max(r["metadata"]["importance"] for r in episodes if r["id"] in evidence)
        speaker = episodes[0]["metadata"]["speaker"]
        facts.append(Candidate(sel.insight.strip(), subject=speaker, relation="fact", evidence=evidence,
                               importance=imp, people=[speaker]))
    if people:
        ctx_lines = "\n".join(f"- {p}: mentioned by {c['speaker']} in: " + " | ".join(f'"{t}"' for t in c["lines"][:3])
                              for p, c in people.items())
        names = list(people)
        rel = llm.call(stage="memory_reflect_people", schema=people_schema(names),
                       messages=_messages("memory_reflect_people", people=ctx_lines, names=", ".join(names)))
        answered = rel.model_dump(by_alias=True)  # {name: relation}; only the names asked can be keys
        facts.extend(person_fact(p, answered.get(p, "other"), ctx) for p, ctx in people.items())
    ids = _integrate(store, facts, llm, now)
    store.sweep(now)  # end of day: archive what has faded (moved, not deleted)
    return ids


def _integrate(store: "MemoryStore", facts: list[Candidate], llm: Any, now: SimTime) -> list[str]:
    """Merge, supersede or add each fact (at most one LLM call for the undecided pairs)."""
    cfg = store.config
    if not facts:
        return []
    vecs = store._embedder.embed([f.text for f in facts])
    live = store.records("semantic")
    live = [r for r in live if not r["metadata"].get("superseded_by")]
    live_vecs = (store.collection("semantic").get(ids=[r["id"] for r in live], include=["embeddings"])
                 if live else {"ids": [], "embeddings": []})
    emb_of = dict(zip(live_vecs["ids"], live_vecs["embeddings"]))
    decisions: list[tuple[str, dict | None]] = []  # ("add"|"merge"|"supersede"|"ask", stored record)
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
        judged = llm.call(stage="memory_reflect_contradiction", schema=ContradictionJudgements,
                          messages=_messages("memory_reflect_contradiction", pairs=pair_lines))
        verdict = {j.pair: j.verdict for j in judged.pairs if 1 <= j.pair <= len(asks)}
        for k, (n, r) in enumerate(asks, 1):
            v = verdict.get(k, "compatible")
            decisions[n] = ("merge", r) if v == "same" else ("supersede", r) if v == "contradicts" else ("add", None)
    out: list[str] = []
    for fact, (action, rec) in zip(facts, decisions):
        if action == "ask":
            action = "add"
        if action == "merge":
            out.append(merge_into(store, rec, fact, now))
            continue
        new_id = store.add_fact(fact.text, now, subject=fact.subject, relation=fact.relation, obj=fact.obj,
                                polarity=fact.polarity, evidence=fact.evidence, importance=fact.importance,
                                people=fact.people, objects=fact.objects)
        if action == "supersede":
            old = dict(rec["metadata"], superseded_by=new_id, superseded_at=now.hours)
            store._update_metadata("semantic", [rec["id"]], [old])
        out.append(new_id)
    return list(dict.fromkeys(out))


def merge_into(store: "MemoryStore", rec: dict, fact: Candidate, now: SimTime) -> str:
    """Merge a fact into a stored semantic memory: evidence union; strength up only when evidence is new."""
    m = dict(rec["metadata"])
    new_evidence = set(fact.evidence) - set(m["evidence"])
    m["evidence"] = sorted(set(m["evidence"]) | set(fact.evidence))
    m["people"] = sorted(set(m["people"]) | set(fact.people))
    m["objects"] = sorted(set(m["objects"]) | set(fact.objects))
    m["importance"] = max(float(m["importance"]), float(fact.importance))
    if new_evidence:
        m["strength"] = float(m["strength"]) + store.config.strength_increment_days
    m["last_access_hours"] = max(float(m["last_access_hours"]), now.hours)
    store._update_metadata("semantic", [rec["id"]], [m])
    return rec["id"]
