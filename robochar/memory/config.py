"""Configuration of the memory store: retrieval weights, decay, forgetting, reflection thresholds.

Every number the memory uses lives here with its unit and the reason for its default (docs/memory.md has the longer
story). Time is simulated time from :class:`robochar.util.clock.SimTime`: hours for recency, days for retention.
"""

from __future__ import annotations

from dataclasses import asdict, field
from typing import Annotated, Literal

from pydantic import Field

from robochar.util.configs import config_dataclass


FORGETTING = ("demote", "hide")
FUSIONS = ("rrf", "weighted", "cosine", "bm25")
#: A count of candidates, neighbours or lines: an integer >= 1.
Count = Annotated[int, Field(ge=1, strict=True)]
#: A share or a cosine: a number in [0, 1].
Unit = Annotated[float, Field(ge=0.0, le=1.0)]
#: A retrieval weight: a number in [0, 100].
Weight = Annotated[float, Field(ge=0.0, le=100.0)]


@config_dataclass
class RetrievalWeights:
    """Weights of the retrieval components.

    score = recency * recency_norm + importance * importance_norm + relevance * relevance_norm
            + retention * R + speaker * speaker_match + date * in_window

    recency, importance and relevance are min-max normalised over the candidates; relevance is the fused lexical and
    semantic evidence (``MemoryConfig.fusion``). R = exp(-t / S) in [0, 1] is MemoryBank's retention: a faded memory
    loses up to ``retention`` points but stays a candidate (``MemoryConfig.forgetting = "demote"``).
    speaker_match is 1 when the memory's speaker (or a fact's subject) is a name the query mentions, 0.5 when the
    memory only mentions that person; in_window is 1 when the memory's time lies in the window the query names
    ("last week", "on 8 May"; :mod:`robochar.memory.query`).

    Park et al. write 1, 1, 1 in the paper; the Generative Agents code ships recency 0.5, relevance 3, importance 2.
    Defaults here: recency 0.5, importance 1, relevance 3. Relevance dominates so an answer fits the question; with
    min-max normalisation over the ~100 nearest candidates the relevance spread is small, so a large importance weight
    lets a salient but unrelated memory push the relevant one out of the top 5 (measured: one planted fact more lost
    with importance 2 than 1 at 2k distractors; both 0.95 recall@5 at 10k after the embedding-text fix; 1, 1, 1 gets
    0.60), while importance 1 keeps it a strong tie-breaker (an exam, a forgotten ID ahead of small talk); recency
    only breaks near-ties. ``benchmarks/memory.py`` reports recall@5 for all of these (docs/memory.md).
    """

    recency: Weight = 0.5
    importance: Weight = 1.0
    relevance: Weight = 3.0
    retention: Weight = 0.5
    speaker: Weight = 0.5
    date: Weight = 1.0

    def __post_init__(self) -> None:
        if self.recency + self.importance + self.relevance <= 0:
            raise ValueError("RetrievalWeights: at least one of recency, importance, relevance must be > 0")


@config_dataclass
class MemoryConfig:
    """Every knob of :class:`robochar.memory.MemoryStore`.

    Attributes:
        weights: Retrieval weights (see :class:`RetrievalWeights`).
        recency_decay_per_hour: recency = decay ** (simulated hours since last access); 0.995/h as in Generative
            Agents (0.887 after a day, 0.43 after a week). Newest memory scores highest.
        candidates_per_kind: Nearest neighbours fetched by embedding from each collection before scoring in Python
            (over-fetch instead of chromadb metadata filters, which cost ~100 ms at 100k records).
        hnsw_ef_construction, hnsw_ef_search, hnsw_max_neighbors: chromadb HNSW index settings, fixed when a
            collection is created (ef_search can be changed later). chromadb's defaults (100, 100, 16) missed 10 of
            the true top-50 neighbours over 20 queries on 2k templated episodes, and planted facts that lie far from
            the dense cluster of everyday episodes were not found at all; (200, 400, 16) missed 2 of 1000.
        initial_strength_days: MemoryBank strength S of a new memory before its importance bonus (days).
        strength_per_importance_days: Extra initial strength per importance point (days): importance 10 -> S = 6 days.
        semantic_initial_strength_days: Initial S of a reflected semantic memory (days); facts last longer than events.
        strength_increment_days: S += this on every retrieval (MemoryBank's S += 1, in days).
        retention_threshold: A memory whose retention R = exp(-t_days / S) falls below this is moved to the archive
            collection by ``sweep`` (never deleted; 0.05 is about 3 S days without recall). With ``forgetting="demote"``
            the archive is still searched on every query (the move only keeps the live collections small); with
            ``"hide"`` archived memories are not retrieved by default.
        merge_cosine: A new semantic memory at least this similar to a live one merges into it (strength up, evidence
            union) instead of being stored twice.
        contradiction_cosine: A live semantic memory about the same subject, at least this similar to a new one (but
            below ``merge_cosine``), where one of the two is free text (no object to compare), is sent to the LLM's
            contradiction check (call 3). all-MiniLM gives ~0.6 for any two facts about Ella, ~0.72 for "Ella does not
            drink sparkling juice any more" vs "Ella's favourite drink ... is sparkling juice".
        forget_min_cosine: ``forget(query)`` removes the top match only if its cosine is at least this.
        tie_tolerance: Scores closer than this are ties; semantic memories win ties.
        defer_refresh: Write the recall refresh of ``retrieve`` (last access, strength) with the store's next write
            or read (``flush()``; e.g. the turn's ``add_episode``) instead of at once, so retrieval does not wait for a
            chromadb write (~10-40 ms here). Scoring sees the new values at once (in-process cache). Memories
            themselves are always written synchronously; a crash can lose only refreshes not yet flushed.
        reflection_like_valence: A reaction with valence >= this marks what the robot did as liked.
        reflection_dislike_valence: A reaction with valence <= this marks it as disliked.
        reflection_comfort_gain: A reaction at least this much more positive than the human's valence before the turn
            (which was negative) means the robot's action comforted her.
        reflection_max_candidates: Most candidate facts offered to the LLM in one reflection (prompt budget).
        reflection_max_people: Most people whose relation to the speaker is asked in one reflection.
        describe_max_semantic: Most semantic memories in ``describe()``.
        describe_max_episodes: Most episodes in ``describe()``.
        forgetting: ``demote`` (default): retention only lowers the score (``RetrievalWeights.retention``); archived
            memories stay candidates, so one that clearly answers is still found. ``hide``: MemoryBank as published,
            a faded candidate is archived and no longer retrieved unless ``include_archived=True``.
        fusion: How relevance combines the evidence: ``rrf`` (reciprocal rank fusion of the cosine ranking and the
            BM25 ranking), ``weighted`` (``1 - lexical_weight`` x min-max cosine + ``lexical_weight`` x min-max BM25),
            ``cosine`` (embedding only, the store before issue 10) or ``bm25`` (lexical only).
        rrf_k: The constant of reciprocal rank fusion, 1 / (rrf_k + rank) (60 as in Cormack et al. 2009).
        lexical_weight: Share of BM25 in ``weighted`` fusion.
        lexical_candidates: Records fetched from the BM25 index per query (besides ``candidates_per_kind`` nearest
            neighbours of each collection).
        day1_date: ISO calendar date of Day 1 ("2023-05-08"), so queries can name absolute dates and weekdays;
            "" = unknown (relative dates such as "yesterday" still work).
        embed_speaker: Embed an episode as "speaker: content" instead of its content alone (see docs/memory.md for
            the measurement that chose the default).
        day_context: Weight of a day's best relevance added to each of that day's memories, so that a day (a
            session) holding a strong match lifts its other memories (0 = off, the default).
        day_diversity: Penalty per memory of the same day already chosen when the top k are picked one by one, so
            that the k memories cover more days (0 = off, the default: the top k by score). Both were measured on
            LoCoMo (docs/memory.md): they trade turn recall for session recall and are off by default.
    """

    weights: RetrievalWeights = field(default_factory=RetrievalWeights)
    recency_decay_per_hour: Annotated[float, Field(gt=0.0, le=1.0)] = 0.995
    candidates_per_kind: Count = 50
    hnsw_ef_construction: Count = 200
    hnsw_ef_search: Count = 400
    hnsw_max_neighbors: Count = 16
    initial_strength_days: Annotated[float, Field(gt=0.0, le=1e6)] = 1.0
    strength_per_importance_days: Annotated[float, Field(ge=0.0, le=1e6)] = 0.5
    semantic_initial_strength_days: Annotated[float, Field(gt=0.0, le=1e6)] = 10.0
    strength_increment_days: Annotated[float, Field(ge=0.0, le=1e6)] = 1.0
    retention_threshold: Unit = 0.05
    merge_cosine: Unit = 0.92
    contradiction_cosine: Unit = 0.65
    forget_min_cosine: Unit = 0.45
    tie_tolerance: Unit = 1e-9
    defer_refresh: bool = True
    reflection_like_valence: Annotated[float, Field(ge=-1.0, le=1.0)] = 0.4
    reflection_dislike_valence: Annotated[float, Field(ge=-1.0, le=1.0)] = -0.4
    reflection_comfort_gain: Annotated[float, Field(ge=0.0, le=2.0)] = 0.3
    reflection_max_candidates: Count = 12
    reflection_max_people: Count = 4
    describe_max_semantic: Count = 12
    describe_max_episodes: Count = 5
    forgetting: Literal["demote", "hide"] = "demote"  # FORGETTING
    fusion: Literal["rrf", "weighted", "cosine", "bm25"] = "weighted"  # FUSIONS
    rrf_k: Count = 60
    lexical_weight: Unit = 0.5
    lexical_candidates: Count = 50
    day1_date: str = ""
    embed_speaker: Annotated[bool, Field(strict=True)] = True
    day_context: Annotated[float, Field(ge=0.0, le=10.0)] = 0.0
    day_diversity: Annotated[float, Field(ge=0.0, le=10.0)] = 0.0

    def __post_init__(self) -> None:
        if self.day1_date:
            import datetime

            try:
                datetime.date.fromisoformat(self.day1_date)
            except (TypeError, ValueError):
                raise ValueError(f"MemoryConfig.day1_date must be an ISO date like '2023-05-08' or '', "
                                 f"got {self.day1_date!r}") from None
        if self.contradiction_cosine > self.merge_cosine:
            raise ValueError("MemoryConfig.contradiction_cosine must be <= merge_cosine")

    def initial_strength(self, importance: float) -> float:
        """Initial MemoryBank strength (days) of an episode of this importance (1-10)."""
        return self.initial_strength_days + self.strength_per_importance_days * float(importance)

    def to_dict(self) -> dict:
        """Plain dict (for a run's resolved config)."""
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> "MemoryConfig":
        """Inverse of :meth:`to_dict`; unknown keys raise ValueError listing the known ones."""
        known = set(cls.__dataclass_fields__)
        unknown = set(d) - known
        if unknown:
            raise ValueError(f"MemoryConfig: unknown field(s) {sorted(unknown)}; known fields: {sorted(known)}")
        d = dict(d)
        if isinstance(d.get("weights"), dict):
            d["weights"] = RetrievalWeights(**d["weights"])
        return cls(**d)
