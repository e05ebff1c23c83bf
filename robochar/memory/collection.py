"""The bottom layer of the memory: one robot's chromadb collections and the BM25 index beside them.

:class:`MemoryCollection` holds the three collections of a robot (``robochar_<robot>_episodic``, ``_semantic`` and
``_archived``), created with :class:`robochar.embeddings.MiniLMEmbeddingFunction` (registered, so the folder reopens
with it) in cosine space. It takes records in and gives them out, embeds texts in batches, confirms every write by
reading it back (a write the store did not take raises :class:`~robochar.memory.records.MemoryWriteError`), validates
metadata before any write (bad input raises ``ValueError`` and leaves the collections unchanged), and keeps the
lexical index (:mod:`robochar.memory.lexical`) and the recall cache in step with every write, delete and update.

The operations (:mod:`~robochar.memory.episodes`, :mod:`~robochar.memory.facts`, :mod:`~robochar.memory.recall`,
:mod:`~robochar.memory.archive`, :mod:`~robochar.memory.inspection`, :mod:`~robochar.memory.reflection`) work on a
``MemoryCollection``; :class:`robochar.memory.MemoryStore` is the facade over them.
"""

from __future__ import annotations

import atexit
import warnings
from collections.abc import Sequence
from typing import Any

import numpy as np

from robochar.embeddings import MiniLMEmbeddingFunction, get_embedder
from robochar.memory.config import MemoryConfig
from robochar.memory.lexical import LexicalIndex, build, index_records
from robochar.memory.records import (
    Episode,
    MemoryWriteError,
    decode_metadata,
    encode_for_update,
    validate_metadata,
)

KIND_COLLECTIONS = ("episodic", "semantic", "archived")


class MemoryCollection:
    """The chromadb collections of one robot, with confirmed writes and the lexical index.

    Args:
        client: A ``chromadb.PersistentClient`` or ``chromadb.HttpClient``.
        robot: Robot name (already checked by the store), e.g. ``"caleb"``.
        config: Retrieval, decay and reflection settings (the HNSW settings are used here).

    Attributes:
        robot: The robot's name.
        config: The settings; the store replaces it when its ``config`` is set.
        embedder: The sentence embedder (:func:`robochar.embeddings.get_embedder`).
        scoring: id -> scoring fields of records seen by recall (filled by
            :func:`robochar.memory.recall.score_rows`); every write of this object drops the ids it touches.
    """

    def __init__(self, client: Any, robot: str, config: MemoryConfig) -> None:
        self.client = client
        self.robot = robot
        self.config = config
        self.embedder = get_embedder()
        ef = MiniLMEmbeddingFunction()
        hnsw = {"space": "cosine", "ef_construction": config.hnsw_ef_construction,
                "ef_search": config.hnsw_ef_search, "max_neighbors": config.hnsw_max_neighbors}
        self._cols = {
            kind: client.get_or_create_collection(
                f"robochar_{robot}_{kind}", embedding_function=ef, configuration={"hnsw": hnsw}
            )
            for kind in KIND_COLLECTIONS
        }
        self.scoring: dict[str, dict] = {}
        self._lex: LexicalIndex | None = None  # built on first use (lexical_index)
        self._pending: dict[tuple[str, str], dict] = {}  # (collection, id) -> refreshed fields not yet written
        atexit.register(self._flush_at_exit)

    # ------------------------------------------------------------------------------------------------ reading
    def collection(self, kind: str):
        """The chromadb collection of ``kind`` (episodic | semantic | archived)."""
        if kind not in self._cols:
            raise ValueError(f"kind must be one of {list(KIND_COLLECTIONS)}, got {kind!r}")
        return self._cols[kind]

    def embed(self, texts: Sequence[str]) -> np.ndarray:
        """(n, 384) unit vectors of the texts."""
        return self.embedder.embed(texts)

    def embed_text(self, ep: Episode) -> str:
        """What is embedded for an episode (``MemoryConfig.embed_speaker``)."""
        return f"{ep.speaker}: {ep.embedding_text()}" if self.config.embed_speaker else ep.embedding_text()

    def lexical_index(self) -> LexicalIndex:
        """The BM25 index of every record (live and archived); built from chromadb on first use, then kept in step
        with every write, delete and archive move made through this object."""
        if self._lex is None:
            self._lex = build(self._cols)
        return self._lex

    def exists(self, rid: str) -> bool:
        """Whether any collection holds ``rid``."""
        return any(self._cols[k].get(ids=[rid], include=[])["ids"] for k in KIND_COLLECTIONS)

    def taken(self, kinds: Sequence[str], ids: Sequence[str]) -> set[str]:
        """Those of ``ids`` that the collections ``kinds`` hold."""
        out: set[str] = set()
        for kind in kinds:
            out |= set(self._cols[kind].get(ids=list(ids), include=[])["ids"]) if ids else set()
        return out

    def unique_id(self, kind: str, base: str) -> str:
        """``base``, or ``base-2``, ``base-3``, ... : the first id neither ``kind`` nor the archive holds."""
        candidate, n = base, 1
        while any(self._cols[k].get(ids=[candidate], include=[])["ids"] for k in (kind, "archived")):
            n += 1
            candidate = f"{base}-{n}"
        return candidate

    def get(self, ids: Sequence[str]) -> list[dict]:
        """Records by id from any collection: dicts with id, text, kind, collection, metadata (decoded)."""
        self.flush()
        out = []
        for kind in KIND_COLLECTIONS:
            got = self._cols[kind].get(ids=list(ids), include=["documents", "metadatas"])
            for i, doc, meta in zip(got["ids"], got["documents"], got["metadatas"]):
                m = decode_metadata(meta)
                out.append({"id": i, "text": doc, "kind": m.get("kind", kind), "collection": kind, "metadata": m})
        order = {i: n for n, i in enumerate(ids)}
        return sorted(out, key=lambda r: order.get(r["id"], len(order)))

    def records(self, kind: str) -> list[dict]:
        """Every record of one collection (for inspection; reads the whole collection)."""
        self.flush()
        got = self._cols[kind].get(include=["documents", "metadatas"])
        return [{"id": i, "text": d, "kind": decode_metadata(m).get("kind", kind), "collection": kind,
                 "metadata": decode_metadata(m)} for i, d, m in zip(got["ids"], got["documents"], got["metadatas"])]

    def count(self, kind: str | None = None) -> int:
        """Number of records: everything stored for ``None``, else the records of that collection."""
        if kind is None:
            return sum(col.count() for col in self._cols.values())
        return self.collection(kind).count()

    # ------------------------------------------------------------------------------------------------ writing
    def confirm(self, kind: str, ids: Sequence[str], what: str) -> None:
        """Raise :class:`MemoryWriteError` unless the ``kind`` collection holds every one of ``ids``."""
        got = set(self._cols[kind].get(ids=list(ids), include=[])["ids"])
        missing = [i for i in ids if i not in got]
        if missing:
            raise MemoryWriteError(f"{what}: the {kind} collection did not take {len(missing)} record(s): {missing[:5]}")

    def index(self, kind: str, ids: Sequence[str], texts: Sequence[str], encoded: Sequence[dict]) -> None:
        """Keep the BM25 index in step with a confirmed write (nothing to do before the index is first built)."""
        if self._lex is not None:
            index_records(self._lex, kind, ids, texts, encoded)

    def invalidate(self, ids: Sequence[str]) -> None:
        """Drop the recall cache's rows of ``ids`` (their stored fields are about to change)."""
        for rid in ids:
            self.scoring.pop(rid, None)

    def write(self, kind: str, ids: list[str], texts: list[str], metas: list[dict],
              embeddings: np.ndarray | None = None, *, update: bool = False) -> None:
        """Validate, embed and add (or update) records, then confirm them. Validation happens before any write.

        Raises:
            ValueError: Bad metadata, or (add) an id already stored; nothing is written.
            MemoryWriteError: The collection did not take the write.
        """
        encoded = [validate_metadata(m) for m in metas]
        vectors = self.embedder.embed(texts) if embeddings is None else np.asarray(embeddings, dtype=np.float32)
        self.flush()
        self.invalidate(ids)
        col = self._cols[kind]
        if update:
            col.update(ids=ids, documents=texts, metadatas=encoded, embeddings=vectors)
        else:
            taken = col.get(ids=list(ids), include=[])["ids"]
            if taken:  # chromadb's add keeps the old record silently: refuse instead of "confirming" it
                raise ValueError(f"ids already stored in {kind}: {taken[:5]}")
            col.add(ids=ids, documents=texts, metadatas=encoded, embeddings=vectors)
        self.confirm(kind, ids, "update" if update else "add")
        self.index(kind, ids, texts, encoded)

    def add_many(self, kind: str, ids: Sequence[str], texts: Sequence[str], metadatas: Sequence[dict],
                 embeddings: np.ndarray | None = None) -> int:
        """Bulk add: every record validated first, then written in chunks, each confirmed; returns how many."""
        if kind not in ("episodic", "semantic"):
            raise ValueError(f"add_many: kind must be 'episodic' or 'semantic', got {kind!r}")
        if not (len(ids) == len(texts) == len(metadatas)):
            raise ValueError("add_many: ids, texts and metadatas must have the same length")
        for m in metadatas:
            validate_metadata(m)
        chunk = min(5000, int(self.client.get_max_batch_size()))
        for start in range(0, len(ids), chunk):
            sl = slice(start, start + chunk)
            self.write(kind, list(ids[sl]), list(texts[sl]), list(metadatas[sl]),
                       None if embeddings is None else embeddings[sl])
        return len(ids)

    def update_metadata(self, kind: str, ids: list[str], metas: list[dict]) -> None:
        """Replace the metadata of stored records (decoded metadata in, validated) and confirm every value."""
        encoded = [encode_for_update(m) for m in metas]
        self.flush()
        self.invalidate(ids)
        self._cols[kind].update(ids=ids, metadatas=encoded)
        got = self._cols[kind].get(ids=ids, include=["metadatas"])
        stored = dict(zip(got["ids"], got["metadatas"]))
        for i, m in zip(ids, encoded):
            if i not in stored or any(stored[i].get(key) != value for key, value in m.items()):
                raise MemoryWriteError(f"metadata update of {i!r} in {kind} was not taken")

    def delete(self, kind: str, ids: Sequence[str]) -> None:
        """Delete records and confirm they are gone (also from the lexical index)."""
        self.flush()
        self.invalidate(ids)
        self._cols[kind].delete(ids=list(ids))
        left = self._cols[kind].get(ids=list(ids), include=[])["ids"]
        if left:
            raise MemoryWriteError(f"delete from {kind} was not taken for {left[:5]}")
        if self._lex is not None:
            self._lex.remove(ids, kind)

    # ------------------------------------------------------------------------------------------------ refreshes
    def defer_refresh(self, kind: str, rid: str, fields: dict) -> None:
        """Keep a recalled record's new fields (last access, strength) until the next :meth:`flush`."""
        self._pending[(kind, rid)] = fields

    def flush(self) -> None:
        """Write the pending recall refreshes and confirm them.

        Called by every other read and write of this object, at interpreter exit, and by the store's ``flush`` and
        ``close``.
        """
        if not self._pending:
            return
        pending, self._pending = self._pending, {}
        by_kind: dict[str, tuple[list[str], list[dict]]] = {}
        for (kind, rid), meta in pending.items():
            by_kind.setdefault(kind, ([], []))[0].append(rid)
            by_kind[kind][1].append(meta)
        for kind, (ids, metas) in by_kind.items():
            self._cols[kind].update(ids=ids, metadatas=metas)
            got = self._cols[kind].get(ids=ids, include=["metadatas"])
            stored = dict(zip(got["ids"], got["metadatas"]))
            lost = [rid for rid, m in zip(ids, metas)
                    if rid not in stored or any(stored[rid].get(key) != value for key, value in m.items())]
            if lost:
                raise MemoryWriteError(f"refresh of {lost[:5]} in {kind} was not taken")

    def _flush_at_exit(self) -> None:
        try:
            self.flush()
        except Exception as err:  # the folder may be gone (a temp dir); never fail interpreter shutdown
            warnings.warn(f"MemoryStore({self.robot!r}): pending refreshes not written at exit: {err}", stacklevel=1)
