"""Candidate facts of daily reflection, read deterministically from a day's episodes (structure proposes).

:func:`extract_candidates` reads the episodes' words and typed fields: stated preferences and routines
(:mod:`robochar.memory.statements`), every person named (:func:`names_in`), what comforted or annoyed her from her
perceived reaction, topics such as "fluids final"; each :class:`Candidate` cites the episode ids it comes from.
:mod:`robochar.memory.reflection` then lets the LLM object to candidates and stores what is kept.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field

from robochar.memory.collection import MemoryCollection
from robochar.memory.lexical import tokens
from robochar.memory.records import words_of
from robochar.memory.statements import statements

_TOPIC = re.compile(r"\b([A-Za-z][A-Za-z-]{2,20})\s+(final|exam|midterm|test|quiz|course|class|interview|deadline)s?\b",
                    re.IGNORECASE)
_TOPIC_STOP = {"the", "my", "a", "an", "this", "that", "our", "your", "his", "her", "their", "next", "last", "big"}
_HELPED = re.compile(r"\b(helps?|helped|better|calm(s|er|ed)?|cheers? me|perfect|exactly what I needed)\b", re.IGNORECASE)
BRACKETS = re.compile(r"\[[^\]]*\]")
#: her own words of liking: with the object I used named in them, she likes it ("dark chocolate, it's my favourite")
_LIKING = re.compile(r"\b(I\s+(really\s+)?(love|like|adore)|my\s+favou?rite|favou?rite\s+of\s+mine)\b", re.IGNORECASE)
PERSON_RELATIONS = ("teacher", "friend", "family", "classmate", "colleague", "other")
#: words of school work (general English nouns of coursework): a person named in the same episode is read as a
#: teacher (sets or grades the work)
_SCHOOL = re.compile(r"\b(final|finals|exam|exams|midterm|course|class|lecture|professor|homework|assignment|grade[sd]?|"
                     r"grading|syllabus|semester|quiz)\b", re.IGNORECASE)
_CAP_WORD = re.compile(r"(?<![\w'])([A-Z][a-z]{1,20})(?:'s)?(?![\w'])")
#: a capitalised word right after these is a place, not a person ("moving to Berlin", "in Paris"; not "talked to Mike")
_PLACE_BEFORE = re.compile(r"\b(in|at|near|(mov\w*|go|going|gone|went|fly\w*|flew|travel\w*|trip|live[sd]?|living|"
                           r"back)\s+(to|from|in))\s+$", re.IGNORECASE)
#: capitalised words that are not names wherever they stand (pronouns, function words, interjections, days, months)
NOT_NAMES = frozenset(
    "i i'm i'll i've i'd im ok okay oh hey hi hello yes yeah no nope please thanks thank sorry wow well so and but or "
    "if then the a an this that these those there here it its what why how when where who which whose you your we our "
    "they their he she his her him them my me mine is are was were be do does did can could would should will shall "
    "may might must not just also maybe good great fine nice sure right wait look let lets god gosh ugh hmm mom mum "
    "dad mother father sister brother grandma grandpa auntie uncle doctor dr mr mrs ms prof professor coach sir madam "
    "monday tuesday wednesday thursday friday saturday sunday today tomorrow yesterday tonight morning evening night "
    "january february march april may june july august september october november december christmas easter "
    "english french german spanish italian chinese japanese".split()
)
#: words after a sentence-initial capitalised word that make it a person ("Priya is coming", "Tom said ...")
_PERSON_VERBS = frozenset(
    "is was has had said says told asks asked called texted wants wanted thinks thought came comes gave gives will "
    "keeps kept took takes made makes loves hates curved graded invited sent bought met brought wrote".split()
)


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


def names_in(said: str, exclude: set[str]) -> list[str]:
    """People named in what someone said: capitalised words that are not common words, days or months (:data:`NOT_NAMES`)
    nor in ``exclude`` (the speaker, the robot, the objects of the action). A capitalised word that starts a sentence
    counts only when a verb a person does follows it ("Priya is coming", "Tom said"), so "Thanks" or "Coffee" do not.
    """
    out: list[str] = []
    low_ex = {e.lower() for e in exclude}
    for sentence in re.findall(r"[^.!?…]+[.!?…]?", said):
        stripped = sentence.lstrip(" \"'(-")
        start = len(sentence) - len(stripped)
        for m in _CAP_WORD.finditer(sentence):
            w = m.group(1)
            low = w.lower()
            if low in NOT_NAMES or low.rstrip("s") in NOT_NAMES or low in low_ex or w in out:
                continue  # (rstrip: plural days, "Fridays")
            if _PLACE_BEFORE.search(sentence[:m.start()]):
                continue
            if m.start() == start:  # sentence-initial: a name only if a person's verb follows
                nxt = re.match(r"\s+([a-z']+)", sentence[m.start() + len(w):])
                if not nxt or nxt.group(1) not in _PERSON_VERBS:
                    continue
            out.append(w)
    return out


def extract_candidates(episodes: list[dict], col: MemoryCollection) -> tuple[list[Candidate], dict[str, dict]]:
    """Deterministic candidate facts from episodes (decoded records), each citing the episodes it comes from.

    Returns:
        (candidates deduplicated by subject/relation/object with evidence merged, ranked by importance; {person:
        {"topic", "evidence", "lines", "relation", ...}} for every person named who is not the speaker).
    """
    cfg = col.config
    speakers = {r["metadata"].get("speaker", "") for r in episodes} - {""}  # a speaker is no one "mentioned"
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
        reaction_words = BRACKETS.sub(" ", f.get("reaction") or "").replace('"', " ").strip()
        said = f"{f.get('utterance', '')} {reaction_words}"
        topic = _topic(said)
        common = dict(subject=who, evidence=[eid], importance=imp, people=[who], objects=objs)
        feeling = f.get("human_emotion") or ""  # the robot's perception of her emotion at that turn
        # what she said, in words: preferences, routines, people, concerns, events (robochar.memory.statements)
        said_after = statements(reaction_words, who)
        # what she says she likes instead ("Thanks, but I prefer coffee"): her liking, not of what I brought
        prefers_other = {st.obj for st in said_after if st.relation == "likes"} - {o.lower() for o in objs}
        for st in statements(f.get("utterance", ""), who) + said_after:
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
        if _LIKING.search(said):
            for o in objs:
                if set(tokens(words(o))) <= set(tokens(said)):
                    add(Candidate(f"{who} likes {words(o)}.", relation="likes", obj=o, polarity=1, **common))
        if rv is not None and rv >= cfg.reflection_like_valence and not prefers_other:
            for o in objs[:1]:  # what I gave her (the action's first object), not the cup it came in
                add(Candidate(f"{who} likes {words(o)}.", relation="likes", obj=o, polarity=1, **common))
        went_down = rv is not None and hv - rv >= cfg.reflection_comfort_gain  # her reaction worse than before
        if rv is not None and (rv <= cfg.reflection_dislike_valence or went_down) and objs:
            add(Candidate(f"{who} did not like the {words(objs[0])} I offered.", relation="dislikes", obj=objs[0],
                          polarity=-1, **common))
        if topic:
            feeling_txt = f" and feels {emotion} about it" if hv < 0 else ""
            add(Candidate(f"{who} has a {topic}{feeling_txt}.", relation="concern" if feeling_txt else "event",
                          obj=topic.replace(" ", "_"), polarity=0, **common))
        # every person named (her words, and the episode's people), with the relation the words show
        exclude = {*speakers, col.robot, "i", "me", *(w for o in objs for w in words(o).split())}
        named = [p for p in f.get("people") or [] if p.lower() not in {e.lower() for e in exclude}]
        named += [p for p in names_in(said, exclude) if p not in named]
        school = bool(_SCHOOL.search(said))
        for p in named:
            if p in resolved:
                continue
            ctx = people_ctx.setdefault(p, {"topic": "", "evidence": [], "lines": [], "speaker": who,
                                            "importance": imp, "relation": "other"})
            ctx["topic"] = ctx["topic"] or topic
            ctx["evidence"].append(eid)
            ctx["lines"].append(f.get("utterance", ""))
            ctx["importance"] = max(ctx["importance"], imp)
            if school:
                ctx["relation"] = "teacher"
    people_ctx = {p: c for p, c in people_ctx.items() if p not in resolved}
    for p, ctx in list(people_ctx.items())[: cfg.reflection_max_people]:
        add(person_fact(p, ctx["relation"], ctx))
    ranked = sorted(found.values(), key=lambda c: (-c.importance, -len(c.evidence), c.text))
    return ranked[: cfg.reflection_max_candidates], people_ctx


def person_fact(name: str, relation: str, ctx: dict) -> Candidate:
    """The semantic memory for a person's relation, e.g. "Mike teaches Ella's fluids course"."""
    who, topic = ctx["speaker"], ctx["topic"]
    subject_area = topic.split(" ")[0] if topic else ""
    if relation == "teacher":
        text = f"{name} teaches {who}'s {subject_area} course." if subject_area else f"{name} is {who}'s teacher."
    elif relation in PERSON_RELATIONS[1:5]:
        text = f"{name} is {who}'s {relation}."
    else:
        text = f"{name} is someone {who} mentioned" + (f" in connection with the {topic}." if topic else ".")
        relation = "person"
    return Candidate(text, subject=name, relation=relation, obj=who, polarity=0, evidence=sorted(set(ctx["evidence"])),
                     importance=ctx["importance"], people=[name, who], objects=[])
