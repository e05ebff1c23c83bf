"""Recall: candidate gathering, scoring and the refresh of what was recalled (``MemoryStore.retrieve``).

Hot path per query: one query embedding, one HNSW query per collection returning ids and distances only (fetching
metadata for 50 candidates costs ~10x more in chromadb), the BM25 index beside the collections
(:mod:`robochar.memory.lexical`), the stored vectors of lexical-only candidates, the scoring fields of candidates from
an in-process cache (filled from chromadb on first sight, invalidated by every write of this process), full records
for the top k only, and the refresh (last access, strength) kept pending until the next write, read or flush
(:meth:`robochar.memory.collection.MemoryCollection.flush`).
"""

from __future__ import annotations

import numpy as np

from robochar.util.clock import SimTime
from robochar.memory import retrieval
from robochar.memory.archive import archive
from robochar.memory.collection import MemoryCollection
from robochar.memory.query import parse_query
from robochar.memory.records import decode_metadata
from robochar.memory.retrieval import Retrieved


def retrieve(col: MemoryCollection, query: str, now: SimTime, k: int = 5, *, include_archived: bool = False,
             include_superseded: bool = False, refresh: bool = True) -> list[Retrieved]:
    """Implementation of :meth:`robochar.memory.MemoryStore.retrieve` (see there)."""
    if not isinstance(now, SimTime):
        raise ValueError(f"retrieve: 'now' must be a robochar.util.clock.SimTime, got {type(now).__name__}")
    if not isinstance(k, int) or k < 1:
        raise ValueError(f"retrieve: 'k' must be an integer >= 1, got {k!r}")
    if not isinstance(query, str) or not query.strip():
        raise ValueError(f"retrieve: 'query' must be a non-empty string, got {query!r}")
    cfg = col.config
    demote = cfg.forgetting == "demote"
    kinds = ["episodic", "semantic"] + (["archived"] if demote or include_archived else [])
    index = col.lexical_index()
    qvec = col.embed([query])
    cosine: dict[str, float] = {}
    where: dict[str, str] = {}  # id -> collection
    if cfg.fusion != "bm25":
        for kind in kinds:
            res = col.collection(kind).query(query_embeddings=qvec, n_results=cfg.candidates_per_kind,
                                             include=["distances"])
            for i, d in zip(res["ids"][0], res["distances"][0]):
                cosine[i], where[i] = 1.0 - float(d), kind
    lexical = {}
    if cfg.fusion != "cosine":
        for i, kind, s in index.search(query, cfg.lexical_candidates, kinds):
            lexical[i], where[i] = s, kind
    rows = score_rows(col, list(where.items()))
    ids = [i for i in where if i in rows and (include_superseded or not rows[i]["superseded"])]
    if not ids:
        return []
    missing = [i for i in ids if i not in cosine]
    if missing:  # lexical-only candidates: their exact cosine from the stored vectors
        cosine.update(cosines(col, [(i, where[i]) for i in missing], qvec[0]))
    last = np.array([rows[i]["last_access_hours"] for i in ids])
    ret = retrieval.retention(last, now.hours, np.array([rows[i]["strength"] for i in ids]))
    if not demote:  # MemoryBank as published: a faded live memory is archived and no longer found
        faded = [n for n, i in enumerate(ids) if where[i] != "archived" and ret[n] < cfg.retention_threshold]
        if faded:
            archive(col, [ids[n] for n in faded])
            keep = [n for n in range(len(ids)) if n not in set(faded)]
            ids, last, ret = [ids[n] for n in keep], last[keep], ret[keep]
            if not ids:
                return []
    cos = np.array([cosine.get(i, 0.0) for i in ids])
    lex = np.array([lexical.get(i, 0.0) for i in ids])
    rel = retrieval.fuse(cos, lex, cfg.fusion, cfg.rrf_k, cfg.lexical_weight)
    hints = parse_query(query, now, index.names, cfg.day1_date)
    speaker = retrieval.speaker_match([rows[i] for i in ids], hints.names)
    in_window = retrieval.in_window(np.array([rows[i]["time_hours"] for i in ids]), hints.window)
    rec = retrieval.recency(last, now.hours, cfg.recency_decay_per_hour)
    imp = np.array([rows[i]["importance"] for i in ids])
    total, rn, im, rl = retrieval.score(rec, imp, rel, cfg.weights)
    w = cfg.weights
    total = total + w.retention * ret + w.speaker * speaker + w.date * in_window
    days = np.floor(np.array([rows[i]["time_hours"] for i in ids]) / retrieval.HOURS_PER_DAY)
    if cfg.day_context > 0:  # a day (a session) with a strong match lifts its other memories
        total = total + cfg.day_context * retrieval.day_context(days, rl)
    order = retrieval.rank(total, [rows[i]["kind"] for i in ids], cfg.tie_tolerance)
    order = retrieval.diversify(total, days, order, k, cfg.day_diversity)
    full = {r["id"]: r for r in get_from(col, [(ids[j], where[ids[j]]) for j in order])}
    hits = []
    for j in order:
        rid = ids[j]
        meta = dict(full[rid]["metadata"], last_access_hours=rows[rid]["last_access_hours"],
                    strength=rows[rid]["strength"])
        hits.append(Retrieved(id=rid, text=full[rid]["text"], kind=meta["kind"], score=float(total[j]),
                              recency=float(rn[j]), importance=float(im[j]), relevance=float(rl[j]),
                              metadata=meta, cosine=float(cos[j]), recency_raw=float(rec[j]),
                              retention=float(ret[j]), lexical=float(lex[j]), speaker_match=float(speaker[j]),
                              in_window=bool(in_window[j])))
    if refresh:
        refresh_recalled(col, [(where[ids[j]], ids[j]) for j in order], now)
    return hits


def cosines(col: MemoryCollection, items: list[tuple[str, str]], qvec: np.ndarray) -> dict[str, float]:
    """Cosine of the query and stored vectors of (id, collection) pairs (vectors are unit norm)."""
    out: dict[str, float] = {}
    by_kind: dict[str, list[str]] = {}
    for rid, kind in items:
        by_kind.setdefault(kind, []).append(rid)
    for kind, ids in by_kind.items():
        got = col.collection(kind).get(ids=ids, include=["embeddings"])
        if len(got["ids"]):
            vecs = np.asarray(got["embeddings"], dtype=np.float32)  # (n, 384)
            out.update(zip(got["ids"], (vecs @ qvec).astype(float).tolist()))
    return out


def score_rows(col: MemoryCollection, items: list[tuple[str, str]]) -> dict[str, dict]:
    """Scoring fields (kind, importance, last access, strength, superseded) of candidates, cached per process."""
    missing: dict[str, list[str]] = {}
    for rid, kind in items:
        if rid not in col.scoring:
            missing.setdefault(kind, []).append(rid)
    for kind, ids in missing.items():
        got = col.collection(kind).get(ids=ids, include=["metadatas"])
        for rid, m in zip(got["ids"], got["metadatas"]):
            col.scoring[rid] = {"kind": m["kind"], "importance": float(m["importance"]),
                                "last_access_hours": float(m["last_access_hours"]),
                                "strength": float(m["strength"]), "superseded": bool(m.get("superseded_by")),
                                "time_hours": float(m.get("time_hours", 0.0)),
                                "speaker": m.get("speaker", "") or m.get("subject", ""),
                                "people": decode_metadata(m)["people"]}
    return {rid: col.scoring[rid] for rid, _ in items if rid in col.scoring}


def get_from(col: MemoryCollection, items: list[tuple[str, str]]) -> list[dict]:
    """Full records (text, decoded metadata) of (id, collection) pairs."""
    by_kind: dict[str, list[str]] = {}
    for rid, kind in items:
        by_kind.setdefault(kind, []).append(rid)
    out = []
    for kind, ids in by_kind.items():
        got = col.collection(kind).get(ids=ids, include=["documents", "metadatas"])
        out += [{"id": i, "text": d, "metadata": decode_metadata(m)}
                for i, d, m in zip(got["ids"], got["documents"], got["metadatas"])]
    return out


def refresh_recalled(col: MemoryCollection, items: list[tuple[str, str]], now: SimTime) -> None:
    """Last access = now, strength += increment: in the cache at once; in the store now or at the next flush."""
    for kind, rid in items:
        row = col.scoring[rid]
        row["last_access_hours"] = max(row["last_access_hours"], now.hours)
        row["strength"] += col.config.strength_increment_days
        col.defer_refresh(kind, rid, {"last_access_hours": row["last_access_hours"], "strength": row["strength"]})
    if not col.config.defer_refresh:
        col.flush()
