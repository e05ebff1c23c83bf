"""MemoryStore: the robot's episodic and semantic memory in chromadb, the facade over the memory's layers.

Three collections per robot: ``robochar_<robot>_episodic``, ``robochar_<robot>_semantic`` and
``robochar_<robot>_archived`` (faded memories moved out of the hot path; never deleted, not retrieved by default).
``PersistentClient(path)`` by default, the same code on ``HttpClient`` when ``url`` is given.

Layers, each importing only those below it:

- :mod:`robochar.memory.records` (schema, validation, :class:`MemoryWriteError`), :mod:`~robochar.memory.lexical`,
  :mod:`~robochar.memory.retrieval` (pure scoring), :mod:`~robochar.memory.query`, :mod:`~robochar.memory.config`;
- :class:`robochar.memory.collection.MemoryCollection`: the chromadb collections and the lexical index; records in
  and out, embedding, confirmed writes, deletes and metadata updates;
- the operations on a collection: :mod:`~robochar.memory.episodes`, :mod:`~robochar.memory.facts`,
  :mod:`~robochar.memory.archive`, :mod:`~robochar.memory.recall`, :mod:`~robochar.memory.inspection`,
  :mod:`~robochar.memory.reflection`;
- :class:`MemoryStore` (this module), which owns a collection and delegates.

Every write is confirmed by reading the ids back; a write the store did not take raises :class:`MemoryWriteError`.
Metadata is validated before the write (:func:`robochar.memory.records.validate_metadata`), so bad input raises
``ValueError`` and leaves the store unchanged.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path
from typing import Any
from urllib.parse import urlparse

import numpy as np

from robochar.util.clock import SimTime
from robochar.memory import archive, episodes, facts, inspection, recall, reflection
from robochar.memory.collection import KIND_COLLECTIONS, MemoryCollection
from robochar.memory.config import MemoryConfig
from robochar.memory.lexical import LexicalIndex
from robochar.memory.records import MemoryWriteError
from robochar.memory.retrieval import Retrieved

__all__ = ["KIND_COLLECTIONS", "MemoryStore", "MemoryWriteError"]

_ROBOT_NAME = re.compile(r"^[a-z0-9][a-z0-9_-]{0,62}$")


class MemoryStore:
    """Episodic + semantic memory of one robot.

    Args:
        path: Folder for the persistent chromadb (created if missing); ignored when ``url`` is given.
        robot: Robot name, e.g. ``"caleb"`` (lower-cased; letters, digits, ``_`` and ``-``).
        config: Retrieval, decay and reflection settings.
        url: ``http://host:port`` of a chroma server; then ``chromadb.HttpClient`` is used instead.

    Attributes:
        backend: The :class:`~robochar.memory.collection.MemoryCollection` the operations work on.
        last_reflection: The :class:`~robochar.memory.reflection.ReflectionReport` of the latest :meth:`reflect`.
    """

    def __init__(self, path: str | Path | None, robot: str = "robot", config: MemoryConfig | None = None,
                 url: str | None = None) -> None:
        import chromadb

        robot = str(robot).strip().lower()
        if not _ROBOT_NAME.match(robot):
            raise ValueError(f"MemoryStore: robot must match {_ROBOT_NAME.pattern} (e.g. 'caleb'), got {robot!r}")
        self.robot = robot
        config = config or MemoryConfig()
        if not isinstance(config, MemoryConfig):
            raise ValueError(f"MemoryStore: config must be a MemoryConfig, got {type(config).__name__}")
        self.url = url
        if url:
            parsed = urlparse(url)
            if parsed.scheme not in ("http", "https") or not parsed.hostname:
                raise ValueError(f"MemoryStore: url must look like http://host:port, got {url!r}")
            self.path = None
            client = chromadb.HttpClient(host=parsed.hostname, port=parsed.port or 8000, ssl=parsed.scheme == "https")
        else:
            if path is None:
                raise ValueError("MemoryStore: give a folder path (or a url for a chroma server)")
            self.path = Path(path)
            self.path.mkdir(parents=True, exist_ok=True)
            client = chromadb.PersistentClient(path=str(self.path))
        self.last_reflection: reflection.ReflectionReport | None = None
        self.backend = MemoryCollection(client, robot, config)
        archive.reconcile(self.backend)

    @property
    def config(self) -> MemoryConfig:
        """Retrieval, decay and reflection settings (assignable; the operations read it at each call)."""
        return self.backend.config

    @config.setter
    def config(self, value: MemoryConfig) -> None:
        if not isinstance(value, MemoryConfig):
            raise ValueError(f"MemoryStore: config must be a MemoryConfig, got {type(value).__name__}")
        self.backend.config = value

    # ------------------------------------------------------------------------------------------------ low level
    def collection(self, kind: str):
        """The chromadb collection of ``kind`` (episodic | semantic | archived)."""
        return self.backend.collection(kind)

    def lexical_index(self) -> LexicalIndex:
        """The BM25 index of every record (live and archived); built from chromadb on first use, then kept in step
        with every write, delete and archive move of this store (:mod:`robochar.memory.lexical`)."""
        return self.backend.lexical_index()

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
        return self.backend.add_many(kind, ids, texts, metadatas, embeddings)

    def get(self, ids: Sequence[str]) -> list[dict]:
        """Records by id from any collection: dicts with id, text, kind, collection, metadata (decoded)."""
        return self.backend.get(ids)

    def records(self, kind: str) -> list[dict]:
        """Every record of one collection (for inspection; reads the whole collection)."""
        return self.backend.records(kind)

    def count(self, kind: str | None = None) -> int:
        """Number of records.

        Args:
            kind: ``None`` for everything stored (live + archived), or ``episodic`` / ``semantic`` (live records of
                that kind, superseded semantic memories included) / ``archived``.
        """
        return self.backend.count(kind)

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
        return episodes.add_episode(
            self.backend, time=time, speaker=speaker, utterance=utterance, cues=cues, human_emotion=human_emotion,
            human_valence=human_valence, appraisal_summary=appraisal_summary, robot_emotion=robot_emotion,
            action=action, speech=speech, importance=importance, people=people, objects=objects, location=location)

    def add_episodes(self, turns: Sequence[dict]) -> list[str]:
        """Bulk import of turns: the same records as :meth:`add_episode` one by one, batched; see
        :func:`robochar.memory.episodes.add_episodes`."""
        return episodes.add_episodes(self.backend, turns)

    def add_reaction(self, episode_id: str, reaction_text: str, valence: float | None = None) -> None:
        """Record the human's reaction to a turn in that turn's episode (text re-embedded, metadata updated).

        ``reaction_text`` is what the robot perceived (her words, and her cues if it saw them); ``valence`` is the
        robot's perception of it in [-1, 1], or ``None`` when it has none (reflection then works from the words).

        Raises:
            KeyError: No episode with that id.
            ValueError: ``valence`` outside [-1, 1] or empty text; the episode is unchanged.
        """
        episodes.add_reaction(self.backend, episode_id, reaction_text, valence)

    def add_fact(self, text: str, now: SimTime, *, subject: str = "", relation: str = "fact", obj: str = "",
                 polarity: int = 0, evidence: Sequence[str] = (), importance: float = 5.0, people: Sequence[str] = (),
                 objects: Sequence[str] = (), strength: float | None = None, source: str = "reflection",
                 fact_id: str | None = None, valence: float = 0.0, emotion: str = "",
                 sources: Sequence[str] = ()) -> str:
        """Store a semantic memory as is (no merge or contradiction check; see ``reflect``/``remember_fact``).

        Returns:
            The new id (``fact_id`` if given, else ``sem-<hash>``).
        """
        return facts.add_fact(self.backend, text, now, subject=subject, relation=relation, obj=obj, polarity=polarity,
                              evidence=evidence, importance=importance, people=people, objects=objects,
                              strength=strength, source=source, fact_id=fact_id, valence=valence, emotion=emotion,
                              sources=sources)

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
        return recall.retrieve(self.backend, query, now, k, include_archived=include_archived,
                               include_superseded=include_superseded, refresh=refresh)

    def known_about(self, subject: str, relations: Sequence[str] = ("likes", "dislikes", "comforted_by")
                    ) -> list[Retrieved]:
        """What the robot knows of ``subject``'s likes and dislikes, whether or not a query would retrieve it: the
        live semantic memories about them with one of ``relations`` (no refresh, no strengthening; ``score`` 0,
        so retrieved memories rank first). For grounding: a person's dislike vetoes an offer on every turn.
        """
        return [Retrieved(id=r["id"], text=r["text"], kind="semantic", score=0.0, recency=0.0, importance=0.0,
                          relevance=0.0, metadata=r["metadata"]) for r in facts.facts_about(self.backend, subject,
                                                                                           relations)]

    def flush(self) -> None:
        """Write the pending recall refreshes (last access, strength) and confirm them.

        Called by every other read and write of the store, by :meth:`close` and at interpreter exit; call it
        yourself before reading the collections with another client.
        """
        self.backend.flush()

    def close(self) -> None:
        """Flush pending refreshes (the store stays usable)."""
        self.backend.flush()

    # ------------------------------------------------------------------------------------------------ archive
    def archive(self, ids: Sequence[str]) -> list[str]:
        """Move live records to the archive collection (metadata ``archived=True``); returns the ids moved."""
        return archive.archive(self.backend, ids)

    def sweep(self, now: SimTime) -> list[str]:
        """Archive every live memory whose retention is below the threshold (a full scan; end of day, not per turn)."""
        return archive.sweep(self.backend, now)

    # ------------------------------------------------------------------------------------------------ higher level
    def reflect(self, day: int, llm: Any, now: SimTime) -> list[str]:
        """Turn the episodes of ``day`` into semantic memories (<= 2 LLM calls); see :mod:`robochar.memory.reflection`.

        Returns:
            The new or merged semantic memory ids; what was dropped, ignored and reworded is in
            :attr:`last_reflection`.
        """
        self.last_reflection = reflection.reflect(self.backend, day, llm, now)
        return self.last_reflection.stored

    def describe(self, about: str = "Ella", now: SimTime | None = None) -> str:
        """What the robot remembers about someone; see :func:`robochar.memory.inspection.describe`."""
        return inspection.describe(self.backend, about, now)

    def forget(self, id_or_query: str, now: SimTime | None = None) -> list[dict]:
        """Remove a memory by id, or the top match of a query; see :func:`robochar.memory.inspection.forget`."""
        return inspection.forget(self.backend, id_or_query, now)

    def load_seed(self, path: str | Path) -> list[str]:
        """Load seed memories from YAML; see :func:`robochar.memory.inspection.load_seed`."""
        return inspection.load_seed(self.backend, path)
