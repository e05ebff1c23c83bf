"""Recall: candidate gathering, scoring and the refresh of what was recalled (``MemoryStore.retrieve``).

Hot path per query: one query embedding, one HNSW query per collection returning ids and distances only (fetching
metadata for 50 candidates costs ~10x more in chromadb), the scoring fields of candidates from an in-process cache
(filled from chromadb on first sight, invalidated by every write of this process), full records for the top k only,
and the refresh (last access, strength) kept pending until the next write, read or :func:`flush`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from robochar.clock import SimTime
from robochar.memory import retrieval
from robochar.memory.records import MemoryWriteError, decode_metadata
from robochar.memory.retrieval import Retrieved

if TYPE_CHECKING:
    from robochar.memory.store import MemoryStore


def retrieve(store: "MemoryStore", query: str, now: SimTime, k: int = 5, *, include_archived: bool = False,
             include_superseded: bool = False, refresh: bool = True) -> list[Retrieved]:
    """Implementation of :meth:`robochar.memory.MemoryStore.retrieve` (see there)."""
    if not isinstance(now, SimTime):
        raise ValueError(f"retrieve: 'now' must be a robochar.clock.SimTime, got {type(now).__name__}")
    if not isinstance(k, int) or k < 1:
        raise ValueError(f"retrieve: 'k' must be an integer >= 1, got {k!r}")
    qvec = store._embedder.embed([query])
    found: list[tuple[str, str, float]] = []  # (id, collection, cosine)
    for kind in ["episodic", "semantic"] + (["archived"] if include_archived else []):
        res = store._cols[kind].query(query_embeddings=qvec, n_results=store.config.candidates_per_kind,
                                     include=["distances"])
        found += [(i, kind, 1.0 - float(d)) for i, d in zip(res["ids"][0], res["distances"][0])]
    rows = score_rows(store, [(i, kind) for i, kind, _ in found])
    cands = [(i, kind, cos, rows[i]) for i, kind, cos in found
             if i in rows and (include_superseded or not rows[i]["superseded"])]
    if not cands:
        return []
    last = np.array([c[3]["last_access_hours"] for c in cands])
    ret = retrieval.retention(last, now.hours, np.array([c[3]["strength"] for c in cands]))
    faded = [n for n, c in enumerate(cands) if c[1] != "archived" and ret[n] < store.config.retention_threshold]
    if faded:
        store.archive([cands[n][0] for n in faded])
        keep = [n for n in range(len(cands)) if n not in set(faded)]
        cands, last, ret = [cands[n] for n in keep], last[keep], ret[keep]
        if not cands:
            return []
    rec = retrieval.recency(last, now.hours, store.config.recency_decay_per_hour)
    imp = np.array([c[3]["importance"] for c in cands])
    cos = np.array([c[2] for c in cands])
    total, rn, im, rl = retrieval.score(rec, imp, cos, store.config.weights)
    order = retrieval.rank(total, [c[3]["kind"] for c in cands], store.config.tie_tolerance)[:k]
    full = {r["id"]: r for r in get_from(store, [(cands[j][0], cands[j][1]) for j in order])}
    hits = []
    for j in order:
        rid, kind = cands[j][0], cands[j][1]
        meta = dict(full[rid]["metadata"], last_access_hours=cands[j][3]["last_access_hours"],
                    strength=cands[j][3]["strength"])
        hits.append(Retrieved(id=rid, text=full[rid]["text"], kind=meta["kind"], score=float(total[j]),
                              recency=float(rn[j]), importance=float(im[j]), relevance=float(rl[j]),
                              metadata=meta, cosine=float(cos[j]), recency_raw=float(rec[j]),
                              retention=float(ret[j])))
    if refresh:
        refresh_recalled(store, [(cands[j][1], cands[j][0]) for j in order], now)
    return hits


def score_rows(store: "MemoryStore", items: list[tuple[str, str]]) -> dict[str, dict]:
    """Scoring fields (kind, importance, last access, strength, superseded) of candidates, cached per process."""
    missing: dict[str, list[str]] = {}
    for rid, kind in items:
        if rid not in store._cache:
            missing.setdefault(kind, []).append(rid)
    for kind, ids in missing.items():
        got = store._cols[kind].get(ids=ids, include=["metadatas"])
        for rid, m in zip(got["ids"], got["metadatas"]):
            store._cache[rid] = {"kind": m["kind"], "importance": float(m["importance"]),
                                "last_access_hours": float(m["last_access_hours"]),
                                "strength": float(m["strength"]), "superseded": bool(m.get("superseded_by"))}
    return {rid: store._cache[rid] for rid, _ in items if rid in store._cache}


def get_from(store: "MemoryStore", items: list[tuple[str, str]]) -> list[dict]:
    """Full records (text, decoded metadata) of (id, collection) pairs."""
    by_kind: dict[str, list[str]] = {}
    for rid, kind in items:
        by_kind.setdefault(kind, []).append(rid)
    out = []
    for kind, ids in by_kind.items():
        got = store._cols[kind].get(ids=ids, include=["documents", "metadatas"])
        out += [{"id": i, "text": d, "metadata": decode_metadata(m)}
                for i, d, m in zip(got["ids"], got["documents"], got["metadatas"])]
    return out


def refresh_recalled(store: "MemoryStore", items: list[tuple[str, str]], now: SimTime) -> None:
    """Last access = now, strength += increment: in the cache at once; in the store now or at the next flush."""
    for kind, rid in items:
        row = store._cache[rid]
        row["last_access_hours"] = max(row["last_access_hours"], now.hours)
        row["strength"] += store.config.strength_increment_days
        store._pending[(kind, rid)] = {"last_access_hours": row["last_access_hours"], "strength": row["strength"]}
    if not store.config.defer_refresh:
        store.flush()


def flush(store: "MemoryStore") -> None:
    """Write the pending recall refreshes (last access, strength) and confirm them (``MemoryStore.flush``)."""
    if not store._pending:
        return
    pending, store._pending = store._pending, {}
    by_kind: dict[str, tuple[list[str], list[dict]]] = {}
    for (kind, rid), meta in pending.items():
        by_kind.setdefault(kind, ([], []))[0].append(rid)
        by_kind[kind][1].append(meta)
    for kind, (ids, metas) in by_kind.items():
        store._cols[kind].update(ids=ids, metadatas=metas)
        got = store._cols[kind].get(ids=ids, include=["metadatas"])
        stored = dict(zip(got["ids"], got["metadatas"]))
        lost = [rid for rid, m in zip(ids, metas)
                if rid not in stored or any(stored[rid].get(key) != value for key, value in m.items())]
        if lost:
            raise MemoryWriteError(f"refresh of {lost[:5]} in {kind} was not taken")
