"""Forgetting without loss: faded memories move to the archive collection (never deleted, not retrieved by default).

A move writes the archive copy, confirms it, then deletes the live record; :func:`reconcile` (run when a store opens)
finishes a move that a crash interrupted.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from robochar.util.clock import SimTime
from robochar.memory import retrieval
from robochar.memory.collection import MemoryCollection
from robochar.memory.records import decode_metadata, validate_metadata


def archive(col: MemoryCollection, ids: Sequence[str]) -> list[str]:
    """Move live records to the archive collection (metadata ``archived=True``); returns the ids moved."""
    col.flush()
    moved = []
    for kind in ("episodic", "semantic"):
        got = col.collection(kind).get(ids=list(ids), include=["documents", "metadatas", "embeddings"])
        if not got["ids"]:
            continue
        metas = [dict(decode_metadata(m), archived=True) for m in got["metadatas"]]
        col.collection("archived").upsert(ids=got["ids"], documents=got["documents"],
                                          metadatas=[validate_metadata(m) for m in metas],
                                          embeddings=np.asarray(got["embeddings"], dtype=np.float32))
        col.confirm("archived", got["ids"], "archive")
        col.index("archived", got["ids"], got["documents"], [validate_metadata(m) for m in metas])
        col.delete(kind, got["ids"])  # only after the archive copy is confirmed
        moved.extend(got["ids"])
    return moved


def sweep(col: MemoryCollection, now: SimTime) -> list[str]:
    """Archive every live memory whose retention is below the threshold (a full scan; end of day, not per turn)."""
    faded = []
    col.flush()
    for kind in ("episodic", "semantic"):
        got = col.collection(kind).get(include=["metadatas"])
        if not got["ids"]:
            continue
        last = np.array([m["last_access_hours"] for m in got["metadatas"]])
        strength = np.array([m["strength"] for m in got["metadatas"]])
        r = retrieval.retention(last, now.hours, strength)
        faded.extend(i for i, x in zip(got["ids"], r) if x < col.config.retention_threshold)
    return archive(col, faded) if faded else []


def reconcile(col: MemoryCollection) -> None:
    """Finish a move interrupted by a crash: a record both archived and live is deleted from the live side."""
    archived = col.collection("archived").get(include=[])["ids"]
    if archived:
        for kind in ("episodic", "semantic"):
            dup = col.collection(kind).get(ids=archived, include=[])["ids"]
            if dup:
                col.delete(kind, dup)
