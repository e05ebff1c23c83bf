"""Lexical evidence for retrieval: a BM25 index kept beside the chromadb collections.

The index is derived data: chromadb stays the only thing persisted. :class:`LexicalIndex` is built from the stored
documents and metadata the first time a store needs it (:func:`build`), and every later write, delete and archive
move updates it in the same call that changes chromadb (``write``, ``delete`` and ``index`` of
:class:`robochar.memory.collection.MemoryCollection`), so the index always holds exactly the records of the live and
archived collections. A store reopened in a new process rebuilds it from what chromadb holds, so it cannot drift from
the collections.

BM25 (Robertson et al.; Okapi weighting, ``k1 = 1.2``, ``b = 0.75``, the textbook defaults, not tuned here) over
lower-cased word tokens with a short English stop list and a light suffix strip (plural ``s``, ``ing``, ``ed``), so
"painted" finds "painting" and "kids" finds "kid". The stop list is generic English function words (written before
any measurement, not from the benchmark's questions).
"""

from __future__ import annotations

import json
import math
import re
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from robochar.memory.records import Episode

_WORD = re.compile(r"[a-z0-9]+")
STOP_WORDS = frozenset(
    "a an the and or but if then of to in on at by for with from about as into over after before is are was were be "
    "been being am do does did done have has had having i me my mine you your yours he him his she her hers it its we "
    "us our they them their what which who whom whose when where why how this that these those there here so not no "
    "can could would should will shall may might must just very too also than s t d ll re ve m".split()
)


def stem(word: str) -> str:
    """A light suffix strip (not Porter): ``painting``/``painted`` -> ``paint``, ``kids`` -> ``kid``."""
    for suffix, keep in (("ing", 4), ("ed", 4), ("es", 5), ("s", 3)):
        if word.endswith(suffix) and len(word) - len(suffix) >= keep and not word.endswith("ss"):
            return word[: -len(suffix)]
    return word


def tokens(text: str) -> list[str]:
    """Search tokens of a text: lower-cased words, stop words dropped, lightly stemmed."""
    return [stem(w) for w in _WORD.findall(text.lower()) if w not in STOP_WORDS]


def search_text(document: str, metadata: dict) -> str:
    """The text a record is indexed under: for an episode its speaker and content (:meth:`Episode.embedding_text`),
    not the date and boilerplate of the stored paragraph; for a semantic memory its text."""
    fields = metadata.get("fields_json")
    if fields:
        ep = Episode(**json.loads(fields))
        return f"{ep.speaker} {ep.embedding_text()}"
    return document


class LexicalIndex:
    """An in-memory BM25 index over records of several collections (ids are unique across a store's collections).

    Args:
        k1: Term-frequency saturation.
        b: Length normalisation.
    """

    def __init__(self, k1: float = 1.2, b: float = 0.75) -> None:
        self.k1, self.b = k1, b
        self._docs: dict[str, tuple[str, Counter]] = {}  # id -> (collection, term counts)
        self._postings: dict[str, dict[str, int]] = {}  # term -> {id: tf}
        self._lengths: dict[str, int] = {}  # id -> number of tokens
        self._total_len = 0
        self.names: set[str] = set()  # speakers, subjects and people of the indexed records (for query parsing)

    def __len__(self) -> int:
        return len(self._docs)

    def __contains__(self, rid: str) -> bool:
        return rid in self._docs

    def collection_of(self, rid: str) -> str | None:
        """The collection a record is indexed under, or ``None``."""
        entry = self._docs.get(rid)
        return entry[0] if entry else None

    def add(self, rid: str, collection: str, text: str, names: Iterable[str] = ()) -> None:
        """Index (or re-index) one record under ``collection``; ``names`` join the known names."""
        self.remove([rid])
        self.names.update(n for n in names if n)
        counts = Counter(tokens(text))
        self._docs[rid] = (collection, counts)
        self._lengths[rid] = sum(counts.values())
        self._total_len += self._lengths[rid]
        for term, tf in counts.items():
            self._postings.setdefault(term, {})[rid] = tf

    def remove(self, ids: Iterable[str], collection: str | None = None) -> None:
        """Drop records (only those indexed under ``collection`` when it is given)."""
        for rid in ids:
            entry = self._docs.get(rid)
            if entry is None or (collection is not None and entry[0] != collection):
                continue
            del self._docs[rid]
            self._total_len -= self._lengths.pop(rid)
            for term in entry[1]:
                posting = self._postings[term]
                posting.pop(rid, None)
                if not posting:
                    del self._postings[term]

    def search(self, query: str, k: int, collections: Sequence[str]) -> list[tuple[str, str, float]]:
        """Top ``k`` records of the given collections by BM25.

        Returns:
            (id, collection, score) best first; only records sharing at least one term with the query.
        """
        n = len(self._docs)
        if n == 0:
            return []
        avg_len = self._total_len / n
        allowed = set(collections)
        scores: dict[str, float] = {}
        for term in sorted(set(tokens(query))):  # a fixed order: the float sums must not depend on the hash seed
            posting = self._postings.get(term)
            if not posting:
                continue
            idf = math.log(1.0 + (n - len(posting) + 0.5) / (len(posting) + 0.5))
            for rid, tf in posting.items():
                dl = self._lengths[rid]
                scores[rid] = scores.get(rid, 0.0) + idf * tf * (self.k1 + 1) / (
                    tf + self.k1 * (1 - self.b + self.b * dl / avg_len))
        ranked = sorted(((s, rid) for rid, s in scores.items() if self._docs[rid][0] in allowed), reverse=True)[:k]
        return [(rid, self._docs[rid][0], s) for s, rid in ranked]


def names_of(metadata: dict) -> list[str]:
    """Speaker, subject and people of stored (comma-joined) or decoded metadata."""
    people = metadata.get("people") or []
    if isinstance(people, str):
        people = [p for p in people.split(",") if p]
    return [metadata.get("speaker") or "", metadata.get("subject") or ""] + list(people)


def index_records(index: LexicalIndex, collection: str, ids: Sequence[str], documents: Sequence[str],
                  metadatas: Sequence[dict]) -> None:
    """Add records as stored in chromadb (documents and encoded metadata) to the index."""
    for rid, doc, meta in zip(ids, documents, metadatas):
        index.add(rid, collection, search_text(doc or "", meta or {}), names_of(meta or {}))


def build(collections: Mapping[str, Any]) -> LexicalIndex:
    """Build an index from what chromadb collections hold.

    Args:
        collections: Collection name (episodic, semantic, archived) -> chromadb collection.
    """
    index = LexicalIndex()
    for kind, col in collections.items():
        got = col.get(include=["documents", "metadatas"])
        index_records(index, kind, got["ids"], got["documents"], got["metadatas"])
    return index
