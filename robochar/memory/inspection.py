"""Inspection and user control: what the robot remembers about someone, forgetting on request, seed memories.

``describe`` is deterministic text from the store (semantic memories first, then the most salient episodes);
``forget`` deletes by id, or the top match of a query above ``forget_min_cosine``, and also drops facts whose only
evidence was a forgotten episode; ``load_seed`` loads memories the robot has before Day 1 (``data/memories/*.yaml``).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from robochar.util import yamlio
from robochar.util.clock import SimTime
from robochar.memory.collection import KIND_COLLECTIONS, MemoryCollection
from robochar.memory.records import KINDS, RELATIONS, MemoryWriteError, decode_metadata, short_hash, validate_metadata

SEED_KEYS = {"id", "kind", "text", "day", "hour", "importance", "valence", "emotion", "people", "objects", "strength",
             "subject", "relation", "object", "polarity", "speaker"}


def _mentions(rec: dict, about: str) -> bool:
    m, low = rec["metadata"], about.lower()
    return (m.get("subject", "").lower() == low or m.get("object", "").lower() == low
            or low in (p.lower() for p in m.get("people", [])))


def _episode_line(rec: dict) -> str:
    m = rec["metadata"]
    when = str(SimTime(day=int(m["day"]), hour=float(m["hour"])))
    if not m.get("fields_json"):
        return f"{when}: {rec['text']}"
    f = json.loads(m["fields_json"])
    line = f"{when}: {f['speaker']} said \"{f['utterance']}\""
    if f.get("human_emotion"):
        line += f" ({f['human_emotion']})"
    if f.get("action"):
        line += f"; I did {f['action']}"
    if f.get("reaction"):
        said = f["reaction"] if '"' in f["reaction"] else f'"{f["reaction"]}"'
        line += f"; {f['speaker']} reacted {said}"
    return line + "."


def describe(col: MemoryCollection, about: str = "Ella", now: SimTime | None = None) -> str:
    """Answer "what do you remember about <about>?" from the store.

    Args:
        col: The robot's collections.
        about: A person's name.
        now: Unused for ranking today (kept so an LLM summary can use the clock later); ``None`` is fine.

    Returns:
        Text: the valid semantic memories that mention ``about`` (strongest and most important first), then the most
        important episodes that mention them, each with its id.
    """
    if not isinstance(about, str) or not about.strip():
        raise ValueError(f"describe: 'about' must be a non-empty name, got {about!r}")
    about = about.strip()
    cfg = col.config
    col.flush()
    facts = [r for r in col.records("semantic") if _mentions(r, about) and not r["metadata"].get("superseded_by")]
    facts.sort(key=lambda r: (-float(r["metadata"]["importance"]) * float(r["metadata"]["strength"]), r["id"]))
    variants = sorted({about, about.capitalize(), about.lower()})
    where_doc = {"$or": [{"$contains": v} for v in variants]} if len(variants) > 1 else {"$contains": about}
    got = col.collection("episodic").get(where_document=where_doc, include=["documents", "metadatas"])
    eps = [{"id": i, "text": d, "metadata": decode_metadata(m)} for i, d, m in
           zip(got["ids"], got["documents"], got["metadatas"])]
    eps = [r for r in eps if _mentions(r, about)]
    eps.sort(key=lambda r: (-float(r["metadata"]["importance"]), -float(r["metadata"]["time_hours"])))
    if not facts and not eps:
        return f"I don't remember anything about {about}."
    lines = [f"What I remember about {about}:"]
    if facts:
        lines.append("What I know:")
        lines += [f"- {r['text']} [{r['id']}]" for r in facts[: cfg.describe_max_semantic]]
    if eps:
        lines.append("Moments I remember:")
        lines += [f"- {_episode_line(r)} [{r['id']}]" for r in eps[: cfg.describe_max_episodes]]
    return "\n".join(lines)


def forget(col: MemoryCollection, id_or_query: str, now: SimTime | None = None) -> list[dict]:
    """Remove what the user asks to forget.

    Args:
        col: The robot's collections.
        id_or_query: A record id (any collection), or a description ("the student ID incident"): then the top match
            by cosine, if at least ``config.forget_min_cosine``, is removed.
        now: Simulated time for the query's scoring (default Day 1 00:00; recency does not matter for the top match
            by cosine).

    Returns:
        The removed records (id, text, kind, collection, metadata); facts whose only evidence was a removed episode
        are removed too and listed after it. Empty if nothing matched.
    """
    if not isinstance(id_or_query, str) or not id_or_query.strip():
        raise ValueError(f"forget: give a memory id or a description, got {id_or_query!r}")
    col.flush()
    target = col.get([id_or_query.strip()])
    if not target:
        qvec = col.embed([id_or_query])
        best = None
        for kind in KIND_COLLECTIONS:
            chroma = col.collection(kind)
            if chroma.count() == 0:
                continue
            res = chroma.query(query_embeddings=qvec, n_results=1, include=["distances"])
            if res["ids"][0]:
                cos = 1.0 - float(res["distances"][0][0])
                if best is None or cos > best[1]:
                    best = (res["ids"][0][0], cos)
        if best is None or best[1] < col.config.forget_min_cosine:
            return []
        target = col.get([best[0]])
    removed = list(target)
    for rec in target:
        col.delete(rec["collection"], [rec["id"]])
    # facts that cited a forgotten episode lose that evidence; a reflected fact with no evidence left goes too
    gone = {r["id"] for r in target}
    for kind in ("semantic", "archived"):
        for fact in col.records(kind):
            ev = fact["metadata"].get("evidence", [])
            if fact["id"] in gone or not gone & set(ev):
                continue
            left = [e for e in ev if e not in gone]
            if not left and fact["metadata"].get("source") == "reflection":
                col.delete(kind, [fact["id"]])
                removed.append(fact)
                gone.add(fact["id"])
            else:
                col.update_metadata(kind, [fact["id"]], [dict(fact["metadata"], evidence=left)])
    if col.get(sorted(gone)):
        raise MemoryWriteError(f"forget: the store still holds {sorted(gone)}")
    return removed


def load_seed(col: MemoryCollection, path: str | Path) -> list[str]:
    """Load seed memories from a YAML file (see ``data/memories/exam_week_seed.yaml`` for the format).

    Each entry needs ``text``; ``kind`` defaults to ``semantic`` and ``id`` to ``seed-<hash of kind and text>``.
    Records already in the store (same id) are left as they are, so loading twice adds nothing.

    Returns:
        The ids of the file's memories, in file order.

    Raises:
        ValueError: A bad entry (names the entry, the field and the allowed keys or values); nothing is written.
    """
    path = Path(path)
    doc = yamlio.safe_load(path.read_text(encoding="utf-8")) or {}
    entries = doc.get("memories") if isinstance(doc, dict) else None
    if not isinstance(entries, list):
        raise ValueError(f"{path}: expected a mapping with a 'memories' list")
    prepared: list[tuple[str, str, str, dict[str, Any]]] = []
    for n, e in enumerate(entries):
        where = f"{path.name}: memories[{n}]"
        if not isinstance(e, dict):
            raise ValueError(f"{where} must be a mapping")
        unknown = set(e) - SEED_KEYS
        if unknown:
            raise ValueError(f"{where}: unknown key(s) {sorted(unknown)}; allowed: {sorted(SEED_KEYS)}")
        e = dict(e)
        if not isinstance(e.get("text"), str) or not e["text"].strip():
            raise ValueError(f"{where}: 'text' must be a non-empty string")
        e.setdefault("kind", "semantic")  # a bare text is a fact the robot knows
        e.setdefault("id", f"seed-{short_hash(e['kind'], e['text'])}")
        for key in ("id", "kind"):
            if not isinstance(e.get(key), str) or not e[key].strip():
                raise ValueError(f"{where}: '{key}' must be a non-empty string")
        if e["kind"] not in KINDS:
            raise ValueError(f"{where}: 'kind' must be one of {list(KINDS)}, got {e['kind']!r}")
        if e["kind"] == "semantic" and e.get("relation", "fact") not in RELATIONS:
            raise ValueError(f"{where}: 'relation' must be one of {list(RELATIONS)}, got {e['relation']!r}")
        t = SimTime(day=int(e.get("day", 1)), hour=float(e.get("hour", 0.0)))
        importance = e.get("importance", 5)
        meta = {"kind": e["kind"], "source": "seed", "day": t.day, "hour": float(t.hour), "time_hours": t.hours,
                "importance": importance, "valence": e.get("valence", 0.0), "emotion": e.get("emotion", ""),
                "people": list(e.get("people", [])), "objects": list(e.get("objects", [])),
                "speaker": e.get("speaker", ""), "subject": e.get("subject", ""),
                "relation": e.get("relation", "fact" if e["kind"] == "semantic" else ""),
                "object": e.get("object", ""), "polarity": e.get("polarity", 0),
                "strength": e.get("strength", col.config.semantic_initial_strength_days if e["kind"] == "semantic"
                                  else col.config.initial_strength(importance)
                                  if isinstance(importance, (int, float)) else 1.0),
                "last_access_hours": t.hours, "valid_from": t.hours}
        try:
            validate_metadata(meta)
        except ValueError as err:
            raise ValueError(f"{where} ({e['id']}): {err}") from None
        prepared.append((e["id"].strip(), e["kind"], e["text"].strip(), meta))
    ids = [p[0] for p in prepared]
    if len(set(ids)) != len(ids):
        raise ValueError(f"{path}: duplicate ids {sorted({i for i in ids if ids.count(i) > 1})}")
    existing = {r["id"] for r in col.get(ids)}
    for kind in KINDS:
        todo = [p for p in prepared if p[1] == kind and p[0] not in existing]
        if todo:
            col.write(kind, [p[0] for p in todo], [p[2] for p in todo], [p[3] for p in todo])
    return ids
