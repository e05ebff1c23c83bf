"""What an adaptation run measures: the truth of a learned fact against her hidden profile that day, the precision
of a set of facts, a run's summary (first and last week's helpful share, days until the change is followed) and
its cost (LLM calls and seconds per simulated day, by stage)."""

from __future__ import annotations

from typing import Any

from robochar.experiments.world.adaptation_person import PersonProfile, words
from robochar.experiments.judging.reaction_judge import load_reaction_lexicon, read_turn

CHECKED_RELATIONS = ("likes", "dislikes", "comforted_by", "routine")


def _object_of(meta: dict, text: str, objects: dict, actions: dict) -> str:
    """The fact's drink, food or action: its object field, else the longest such object named in its text."""
    edible = {o for o, m in objects.items() if m.get("kind") in ("drink", "food")}
    obj = str(meta.get("object") or "")
    if obj in edible or obj in actions:
        return obj
    if obj in objects:
        return ""  # a container, tool or fixture: no preference of hers to check
    low = f" {text.lower().rstrip('.')} "
    named = [o for o in edible if f" {words(o)} " in low]
    return max(named, key=len) if named else ""


def fact_truth(meta: dict, text: str, person: PersonProfile, day: int, space: Any) -> bool | None:
    """Whether a semantic memory is true of her hidden profile on ``day`` (None: not checkable).

    Checked are facts about her (subject her name) with a relation of :data:`CHECKED_RELATIONS` whose object is a
    drink or food of the kitchen or an action (from the fact's object field, else an object's words in its text;
    a fact about a cup or a glass is not checked): ``likes`` /
    ``routine`` true iff she likes the object that day; ``comforted_by`` iff she likes it or it is (an object of)
    her comfort style; ``dislikes`` iff she does not like it that day.
    """
    if str(meta.get("subject", "")).lower() != person.name.lower():
        return None
    rel = meta.get("relation")
    if rel not in CHECKED_RELATIONS:
        return None
    obj = _object_of(meta, text, space.objects, space.actions)
    if not obj:
        return None
    likes = person.likes_on(day)
    comfort = person.comfort_actions()
    if rel == "comforted_by":
        if obj in space.actions:
            return obj in {c.partition(":")[0] for c in comfort}
        return obj in likes or obj in {c.partition(":")[2] for c in comfort}
    if obj in space.actions:
        return None
    return (obj in likes) if rel in ("likes", "routine") else (obj not in likes)


def facts_of(store: Any, ids: list[str] | None, person: PersonProfile, day: int, space: Any) -> list[dict]:
    """The semantic memories ``ids`` (None: every live one) with their truth on ``day``."""
    if store is None:
        return []
    recs = store.records("semantic") if ids is None else store.get(ids)
    out = []
    for r in recs:
        m = r.get("metadata") or {}
        if ids is None and (m.get("superseded_by") or m.get("archived")):
            continue
        out.append({"id": r["id"], "text": r.get("text", ""), "relation": m.get("relation"),
                    "object": m.get("object"), "true": fact_truth(m, r.get("text", ""), person, day, space)})
    return out


def turn_outcome(human: dict, state_direction: str) -> dict[str, Any]:
    """How one turn came out for her: ``helpful`` is what her reaction shows, read from her cues and words by the
    validated reaction reader (:func:`robochar.experiments.judging.reaction_judge.read_turn`; docs/reactions.md);
    ``state_better`` is her hidden valence change (``better``), which no one in the room sees, kept beside it.

    Args:
        human: The reaction as the trace holds it (``Reaction.to_dict()``: ``cues``, ``utterance``).
        state_direction: ``better`` / ``same`` / ``worse`` of her valence change.
    """
    reading = read_turn(human)
    return {"helpful": reading.helpful, "reaction_read": reading.label, "reaction_rule": reading.rule,
            "state_better": state_direction == "better"}


def reader_name() -> str:
    """The reaction reader that counts ``helpful`` (kept in a run's metrics)."""
    return f"rule v{load_reaction_lexicon().version}"


def precision(facts: list[dict]) -> dict[str, Any]:
    checked = [f for f in facts if f["true"] is not None]
    n_true = sum(1 for f in checked if f["true"])
    return {"n": len(facts), "checked": len(checked), "true": n_true,
            "precision": round(n_true / len(checked), 4) if checked else None}


def summarise(days: list[dict], change_day: int) -> dict[str, Any]:
    """First and last week's helpful share (her reaction read by the reaction reader; the same of her hidden valence
    change beside it, ``*_state_better``), final belief precision, days until the changed preference was followed
    (the first day from the change on that serves the new item and not the old), LLM seconds per day."""
    def share(rows: list[dict], key: str = "helpful") -> float | None:
        n = sum(r["turns"] for r in rows)
        return round(sum(r.get(key, 0) for r in rows) / n, 4) if n else None

    followed = [r["day"] for r in days if r["change"] and r["change"]["followed"]]
    learned = [r["learned"] for r in days]
    checked = sum(x["checked"] for x in learned)

    return {"days": len(days), "first_week_helpful": share(days[:7]), "last_week_helpful": share(days[-7:]),
            "helpful": share(days), "reader": reader_name(),
            "first_week_state_better": share(days[:7], "state_better"),
            "last_week_state_better": share(days[-7:], "state_better"),
            "final_belief_precision": days[-1]["beliefs"]["precision"] if days else None,
            "learned_facts": sum(x["n"] for x in learned), "learned_checked": checked,
            "learned_precision": round(sum(x["true"] for x in learned) / checked, 4) if checked else None,
            "change_day": change_day, "change_followed_day": followed[0] if followed else None,
            "change_followed_after_days": followed[0] - change_day if followed else None,
            "llm_seconds_per_day": round(sum(r["llm_seconds"] for r in days) / len(days), 3) if days else None,
            "seconds_per_day": round(sum(r["day_seconds"] for r in days) / len(days), 3) if days else None}


def call_costs(calls: list[Any], days: int) -> dict[str, Any]:
    """LLM calls and seconds per simulated day over a run's ``calls`` (``StructuredLLM.calls``: every request,
    repairs included), in all and by stage (``appraisal``, ``action``, ``human_reaction``, the reflection's)."""
    by: dict[str, list] = {}
    for c in calls:
        n_s = by.setdefault(c.stage, [0, 0.0])
        n_s[0], n_s[1] = n_s[0] + 1, n_s[1] + c.latency_s
    per_day = (lambda x: round(x / days, 3)) if days else (lambda x: None)
    return {"days": days, "llm_calls": len(calls), "llm_calls_per_day": per_day(len(calls)),
            "llm_seconds_per_day": per_day(sum(c.latency_s for c in calls)),
            "llm_calls_per_day_by_stage": {st: per_day(n) for st, (n, _) in sorted(by.items())},
            "llm_seconds_per_day_by_stage": {st: per_day(t) for st, (_, t) in sorted(by.items())}}


def cost_line(cost: dict[str, Any]) -> str:
    """``"6.25 LLM calls/day (action 2.0, ...), 41.2 LLM s/day"``: a run's :func:`call_costs` in a line."""
    stages = ", ".join(f"{st} {n}" for st, n in cost["llm_calls_per_day_by_stage"].items())
    return (f"{cost['llm_calls_per_day']} LLM calls/day ({stages or 'none'}), {cost['llm_seconds_per_day']} "
            f"LLM s/day (calls={cost['calls']})")
