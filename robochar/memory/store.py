"""MemoryStore: the robot's episodic and semantic memory in chromadb.

Three collections per robot: ``robochar_<robot>_episodic``, ``robochar_<robot>_semantic`` and
``robochar_<robot>_archived`` (faded memories moved out of the hot path; never deleted, not retrieved by default). Each
is created with :class:`robochar.embeddings.MiniLMEmbeddingFunction` (registered, so the folder reopens with it) in
cosine space; vectors are computed here in batches and passed explicitly. ``PersistentClient(path)`` by default, the
same code on ``HttpClient`` when ``url`` is given.

Every write is confirmed by reading the ids back; a write the store did not take raises :class:`MemoryWriteError`.
Metadata is validated before the write (:func:`robochar.memory.records.validate_metadata`), so bad input raises
``ValueError`` and leaves the store unchanged.
"""

from __future__ import annotations

import atexit
import json
import re
import warnings
from collections.abc import Sequence
from pathlib import Path
from typing import Any
from urllib.parse import urlparse

import numpy as np

from robochar.clock import SimTime
from robochar.embeddings import MiniLMEmbeddingFunction, get_embedder
from robochar.memory.config import MemoryConfig
from robochar.memory.episodes import add_episodes, prepare_episode
from robochar.memory.lexical import LexicalIndex, index_records
from robochar.memory.lexical import build as build_lexical
from robochar.memory.records import (
    Episode,
    MemoryWriteError,
    decode_metadata,
    encode_for_update,
    short_hash,
    validate_metadata,
)
from robochar.memory.retrieval import Retrieved

KIND_COLLECTIONS = ("episodic", "semantic", "archived")
_ROBOT_NAME = re.compile(r"^[a-z0-9][a-z0-9_-]{0,62}$")


class MemoryStore:
    """Episodic + semantic memory of one robot.

    Args:
        path: Folder for the persistent chromadb (created if missing); ignored when ``url`` is given.
        robot: Robot name, e.g. ``"caleb"`` (lower-cased; letters, digits, ``_`` and ``-``).
        config: Retrieval, decay and reflection settings.
        url: ``http://host:port`` of a chroma server; then ``chromadb.HttpClient`` is used instead.
    """

    def __init__(self, path: str | Path | None, robot: str = "robot", config: MemoryConfig | None = None,
                 url: str | None = None) -> None:
        import chromadb

        robot = str(robot).strip().lower()
        if not _ROBOT_NAME.match(robot):
            raise ValueError(f"MemoryStore: robot must match {_ROBOT_NAME.pattern} (e.g. 'caleb'), got {robot!r}")
        self.robot = robot
        self.config = config or MemoryConfig()
        if not isinstance(self.config, MemoryConfig):
            raise ValueError(f"MemoryStore: config must be a MemoryConfig, got {type(self.config).__name__}")
        self.url = url
        if url:
            parsed = urlparse(url)
            if parsed.scheme not in ("http", "https") or not parsed.hostname:
                raise ValueError(f"MemoryStore: url must look like http://host:port, got {url!r}")
            self.path = None
            self._client = chromadb.HttpClient(host=parsed.hostname, port=parsed.port or 8000,
                                               ssl=parsed.scheme == "https")
        else:
            if path is None:
                raise ValueError("MemoryStore: give a folder path (or a url for a chroma server)")
            self.path = Path(path)
            self.path.mkdir(parents=True, exist_ok=True)
            self._client = chromadb.PersistentClient(path=str(self.path))
        self._embedder = get_embedder()
        self.last_reflection = None  # the ReflectionReport of the latest reflect() (robochar.memory.reflection)
        ef = MiniLMEmbeddingFunction()
        hnsw = {"space": "cosine", "ef_construction": self.config.hnsw_ef_construction,
                "ef_search": self.config.hnsw_ef_search, "max_neighbors": self.config.hnsw_max_neighbors}
        self._cols = {
            kind: self._client.get_or_create_collection(
                f"robochar_{robot}_{kind}", embedding_function=ef, configuration={"hnsw": hnsw}
            )
            for kind in KIND_COLLECTIONS
        }
        self._cache: dict[str, dict] = {}  # id -> scoring fields (see recall.score_rows)
        self._lex: LexicalIndex | None = None  # BM25 beside the collections, built on first use (lexical_index)
        self._pending: dict[tuple[str, str], dict] = {}  # (collection, id) -> refreshed fields not yet written
        atexit.register(self._flush_at_exit)
        from robochar.memory.archive import reconcile

        reconcile(self)

    # ------------------------------------------------------------------------------------------------ low level
    def collection(self, kind: str):
        """The chromadb collection of ``kind`` (episodic | semantic | archived)."""
        if kind not in self._cols:
            raise ValueError(f"kind must be one of {list(KIND_COLLECTIONS)}, got {kind!r}")
        return self._cols[kind]

    def _confirm(self, kind: str, ids: Sequence[str], what: str) -> None:
        got = set(self._cols[kind].get(ids=list(ids), include=[])["ids"])
        missing = [i for i in ids if i not in got]
        if missing:
            raise MemoryWriteError(f"{what}: the {kind} collection did not take {len(missing)} record(s): {missing[:5]}")

    def lexical_index(self) -> LexicalIndex:
        """The BM25 index of every record (live and archived); built from chromadb on first use, then kept in step
        with every write, delete and archive move of this store (:mod:`robochar.memory.lexical`)."""
        if self._lex is None:
            self._lex = build_lexical(self)
        return self._lex

    def _index(self, kind: str, ids: Sequence[str], texts: Sequence[str], encoded: Sequence[dict]) -> None:
        """Keep the BM25 index in step with a confirmed write (nothing to do before the index is first built)."""
        if self._lex is not None:
            index_records(self._lex, kind, ids, texts, encoded)

    def _write(self, kind: str, ids: list[str], texts: list[str], metas: list[dict], embeddings: np.ndarray | None = None,
               *, update: bool = False) -> None:
        """Validate, embed and add (or update) records, then confirm them. Validation happens before any write."""
        encoded = [validate_metadata(m) for m in metas]
        vectors = self._embedder.embed(texts) if embeddings is None else np.asarray(embeddings, dtype=np.float32)
        self.flush()
        self._invalidate(ids)
        col = self._cols[kind]
        if update:
            col.update(ids=ids, documents=texts, metadatas=encoded, embeddings=vectors)
        else:
            taken = col.get(ids=list(ids), include=[])["ids"]
            if taken:  # chromadb's add keeps the old record silently: refuse instead of "confirming" it
                raise ValueError(f"ids already stored in {kind}: {taken[:5]}")
            col.add(ids=ids, documents=texts, metadatas=encoded, embeddings=vectors)
        self._confirm(kind, ids, "update" if update else "add")
        self._index(kind, ids, texts, encoded)

    def add_many(self, kind: str, ids: Sequence[str], texts: Sequence[str], metadatas: Sequence[dict],
                 embeddings: np.ndarray | None = None) -> int:
        """Bulk add (imports, benchmarks): every record validated first, then written in chunks, each confirmed.

        Args:
            kind: ``episodic`` or ``semantic``.
            ids, texts, metadatas: One entry per record (metadata as for :func:`validate_metadata`).
            embeddings: (n, 384) vectors, or ``None`` to embed ``texts``.

        Returns:
            The number of records written.
        """
        if kind not in ("episodic", "semantic"):
            raise ValueError(f"add_many: kind must be 'episodic' or 'semantic', got {kind!r}")
        if not (len(ids) == len(texts) == len(metadatas)):
            raise ValueError("add_many: ids, texts and metadatas must have the same length")
        for m in metadatas:
            validate_metadata(m)
        chunk = min(5000, int(self._client.get_max_batch_size()))
        for start in range(0, len(ids), chunk):
            sl = slice(start, start + chunk)
            self._write(kind, list(ids[sl]), list(texts[sl]), list(metadatas[sl]),
                        None if embeddings is None else embeddings[sl])
        return len(ids)

    def _update_metadata(self, kind: str, ids: list[str], metas: list[dict]) -> None:
        encoded = [encode_for_update(m) for m in metas]
        self.flush()
        self._invalidate(ids)
        self._cols[kind].update(ids=ids, metadatas=encoded)
        got = self._cols[kind].get(ids=ids, include=["metadatas"])
        stored = dict(zip(got["ids"], got["metadatas"]))
        for i, m in zip(ids, encoded):
            if i not in stored or any(stored[i].get(key) != value for key, value in m.items()):
                raise MemoryWriteError(f"metadata update of {i!r} in {kind} was not taken")

    def _exists(self, rid: str) -> bool:
        return any(self._cols[k].get(ids=[rid], include=[])["ids"] for k in KIND_COLLECTIONS)

    def _unique_id(self, kind: str, base: str) -> str:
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
        """Number of records.

        Args:
            kind: ``None`` for everything stored (live + archived), or ``episodic`` / ``semantic`` (live records of
                that kind, superseded semantic memories included) / ``archived``.
        """
        if kind is None:
            return sum(col.count() for col in self._cols.values())
        return self.collection(kind).count()

    # ------------------------------------------------------------------------------------------------ writes
    def add_episode(self, time: SimTime, speaker: str, utterance: str, cues: str = "", human_emotion: str = "",
                    human_valence: float = 0.0, appraisal_summary: str = "", robot_emotion: str = "",
                    action: Any = "", speech: str = "", importance: float = 5.0, people: Sequence[str] = (),
                    objects: Sequence[str] = (), location: str = "") -> str:
        """Store one interaction turn as an episodic memory.

        Args:
            time: Simulated time of the turn.
            speaker: Who spoke (e.g. "Ella").
            utterance: What they said.
            cues: Non-verbal cues ("looks concerned and stressed").
            human_emotion: Perceived emotion label of the human; stored as the record's ``emotion``.
            human_valence: Its valence in [-1, 1]; stored as the record's ``valence``.
            appraisal_summary: The robot's appraisal in one or two sentences.
            robot_emotion: The robot's emotion label.
            action: The robot's action, a string or an object with ``name`` and ``args``.
            speech: What the robot said.
            importance: 1-10, from the appraisal (no LLM call here).
            people: People mentioned (the speaker is added).
            objects: Objects involved (e.g. ["jasmine_tea"]).
            location: Where it happened.

        Returns:
            The episode id (deterministic from time and content).

        Raises:
            ValueError: A field out of range (names the field); nothing is written.
            MemoryWriteError: The store did not take the write.
        """
        ep, meta, base = prepare_episode(
            self, time=time, speaker=speaker, utterance=utterance, cues=cues, human_emotion=human_emotion,
            human_valence=human_valence, appraisal_summary=appraisal_summary, robot_emotion=robot_emotion,
            action=action, speech=speech, importance=importance, people=people, objects=objects, location=location)
        eid = self._unique_id("episodic", base)
        self._write("episodic", [eid], [ep.text(str(time))], [meta], self._embedder.embed([self._embed_text(ep)]))
        return eid

    def _embed_text(self, ep: Episode) -> str:
        """What is embedded for an episode (``MemoryConfig.embed_speaker``)."""
        return f"{ep.speaker}: {ep.embedding_text()}" if self.config.embed_speaker else ep.embedding_text()

    def add_episodes(self, turns: Sequence[dict]) -> list[str]:
        """Bulk import of turns: the same records as :meth:`add_episode` one by one, batched; see
        :func:`robochar.memory.episodes.add_episodes`."""
        return add_episodes(self, turns)

    def add_reaction(self, episode_id: str, reaction_text: str, valence: float | None = None) -> None:
        """Record the human's reaction to a turn in that turn's episode (text re-embedded, metadata updated).

        ``reaction_text`` is what the robot perceived (her words, and her cues if it saw them); ``valence`` is the
        robot's perception of it in [-1, 1], or ``None`` when it has none (reflection then works from the words).

        Raises:
            KeyError: No episode with that id.
            ValueError: ``valence`` outside [-1, 1] or empty text; the episode is unchanged.
        """
        if not isinstance(reaction_text, str) or not reaction_text.strip():
            raise ValueError(f"add_reaction: 'reaction_text' must be a non-empty string, got {reaction_text!r}")
        for kind in ("episodic", "archived"):
            got = self._cols[kind].get(ids=[episode_id], include=["metadatas"])
            if got["ids"]:
                break
        else:
            raise KeyError(f"add_reaction: no episode with id {episode_id!r}")
        meta = decode_metadata(got["metadatas"][0])
        if meta.get("kind") != "episodic":
            raise KeyError(f"add_reaction: {episode_id!r} is a {meta.get('kind')} memory, not an episode")
        ep = Episode(**json.loads(meta["fields_json"]))
        ep.reaction, ep.reaction_valence = reaction_text.strip(), None if valence is None else float(valence)
        meta.update(has_reaction=True, fields_json=json.dumps(ep.to_dict()))
        if valence is not None:
            meta["reaction_valence"] = float(valence)
        when = str(SimTime(day=int(meta["day"]), hour=float(meta["hour"])))
        self._write(kind, [episode_id], [ep.text(when)], [meta], self._embedder.embed([self._embed_text(ep)]),
                    update=True)

    def add_fact(self, text: str, now: SimTime, *, subject: str = "", relation: str = "fact", obj: str = "",
                 polarity: int = 0, evidence: Sequence[str] = (), importance: float = 5.0, people: Sequence[str] = (),
                 objects: Sequence[str] = (), strength: float | None = None, source: str = "reflection",
                 fact_id: str | None = None, valence: float = 0.0, emotion: str = "",
                 sources: Sequence[str] = ()) -> str:
        """Store a semantic memory as is (no merge or contradiction check; see ``reflect``/``remember_fact``).

        Returns:
            The new id (``fact_id`` if given, else ``sem-<hash>``).
        """
        if not isinstance(text, str) or not text.strip():
            raise ValueError(f"add_fact: 'text' must be a non-empty string, got {text!r}")
        meta = {"kind": "semantic", "source": source, "day": now.day, "hour": float(now.hour),
                "time_hours": now.hours, "importance": importance, "valence": valence, "emotion": emotion,
                "subject": subject, "relation": relation, "object": obj, "polarity": polarity,
                "people": list(people), "objects": list(objects), "evidence": list(evidence),
                "sources": list(sources),
                "strength": self.config.semantic_initial_strength_days if strength is None else strength,
                "last_access_hours": now.hours, "valid_from": now.hours}
        validate_metadata(meta)
        sid = fact_id or self._unique_id("semantic", f"sem-{short_hash(self.robot, subject, relation, obj, text)}")
        self._write("semantic", [sid], [text.strip()], [meta])
        return sid

    # ------------------------------------------------------------------------------------------------ retrieval
    def retrieve(self, query: str, now: SimTime, k: int = 5, *, include_archived: bool = False,
                 include_superseded: bool = False, refresh: bool = True) -> list[Retrieved]:
        """Top-k memories for a query by recency x importance x relevance (see ``robochar.memory.retrieval``).

        Candidates are the nearest ``config.candidates_per_kind`` records of each collection by embedding (ids and
        distances only); their scoring fields come from an in-process cache filled on first sight, and superseded
        facts are dropped in Python (no metadata filter on the hot path). A candidate whose retention has fallen
        below ``config.retention_threshold`` is archived and dropped. The returned memories are refreshed
        (last access = now) and strengthened (S += ``config.strength_increment_days``) unless ``refresh=False``;
        with ``config.defer_refresh`` that write waits for the next write or read of the store, or :meth:`flush`
        (the cache has the new values at once, so later retrievals score with them).

        Args:
            query: What to remember about (e.g. the human's utterance with its cues).
            now: Current simulated time.
            k: How many to return.
            include_archived: Also search the archive.
            include_superseded: Also return superseded semantic memories.
            refresh: Update last access and strength of the returned memories.

        Returns:
            Up to ``k`` :class:`Retrieved`, best first; ``metadata`` is as it was before this retrieval's refresh.
        """
        from robochar.memory.recall import retrieve

        return retrieve(self, query, now, k, include_archived=include_archived,
                        include_superseded=include_superseded, refresh=refresh)

    def _invalidate(self, ids: Sequence[str]) -> None:
        for rid in ids:
            self._cache.pop(rid, None)
    def flush(self) -> None:
        """Write the pending recall refreshes (last access, strength) and confirm them.

        Called by every other read and write of the store, by :meth:`close` and at interpreter exit; call it
        yourself before reading the collections with another client.
        """
        from robochar.memory.recall import flush

        flush(self)

    def _flush_at_exit(self) -> None:
        try:
            self.flush()
        except Exception as err:  # the folder may be gone (a temp dir); never fail interpreter shutdown
            warnings.warn(f"MemoryStore({self.robot!r}): pending refreshes not written at exit: {err}", stacklevel=1)

    def close(self) -> None:
        """Flush pending refreshes (the store stays usable)."""
        self.flush()

    # ------------------------------------------------------------------------------------------------ archive
    def _delete(self, kind: str, ids: Sequence[str]) -> None:
        """Delete records and confirm they are gone."""
        self.flush()
        self._invalidate(ids)
        self._cols[kind].delete(ids=list(ids))
        left = self._cols[kind].get(ids=list(ids), include=[])["ids"]
        if left:
            raise MemoryWriteError(f"delete from {kind} was not taken for {left[:5]}")
        if self._lex is not None:
            self._lex.remove(ids, kind)

    def archive(self, ids: Sequence[str]) -> list[str]:
        """Move live records to the archive collection (metadata ``archived=True``); returns the ids moved."""
        from robochar.memory.archive import archive

        return archive(self, ids)

    def sweep(self, now: SimTime) -> list[str]:
        """Archive every live memory whose retention is below the threshold (a full scan; end of day, not per turn)."""
        from robochar.memory.archive import sweep

        return sweep(self, now)

    # ------------------------------------------------------------------------------------------------ higher level
    def reflect(self, day: int, llm: Any, now: SimTime) -> list[str]:
        """Turn the episodes of ``day`` into semantic memories (<= 2 LLM calls); see :mod:`robochar.memory.reflection`."""
        from robochar.memory.reflection import reflect

        return reflect(self, day, llm, now)

    def describe(self, about: str = "Ella", now: SimTime | None = None) -> str:
        """What the robot remembers about someone; see :func:`robochar.memory.inspection.describe`."""
        from robochar.memory.inspection import describe

        return describe(self, about, now)

    def forget(self, id_or_query: str, now: SimTime | None = None) -> list[dict]:
        """Remove a memory by id, or the top match of a query; see :func:`robochar.memory.inspection.forget`."""
        from robochar.memory.inspection import forget

        return forget(self, id_or_query, now)

    def load_seed(self, path: str | Path) -> list[str]:
        """Load seed memories from YAML; see :func:`robochar.memory.inspection.load_seed`."""
        from robochar.memory.inspection import load_seed

        return load_seed(self, path)
