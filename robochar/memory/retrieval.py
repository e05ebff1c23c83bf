"""Retrieval scoring: recency x importance x relevance (Generative Agents), with MemoryBank-style strength.

Pure functions over numpy arrays, so the direction of every term is unit-testable without a store:

- recency = decay ** (hours since last access): the newest memory has the highest recency (1.0 at zero hours).
  (Not Generative Agents' code, which decays by rank and gives the oldest node the highest recency.)
- retention R = exp(-t_days / S), S the strength in days; S grows by a fixed increment on each recall, so a stronger
  memory fades more slowly. (Not MemoryBank's code, exp(-t / 5 * S), which makes strong memories fade faster.)
- each component is min-max normalised over the candidates; a component that is the same for all candidates
  normalises to 0.5 (as in Generative Agents), so it neither helps nor hurts anyone.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from robochar.memory.config import RetrievalWeights

HOURS_PER_DAY = 24.0


@dataclass
class Retrieved:
    """One retrieved memory and why it was retrieved.

    Attributes:
        id: Record id.
        text: The memory as text.
        kind: ``episodic`` or ``semantic``.
        score: Weighted sum of the normalised components.
        recency: Normalised recency in [0, 1].
        importance: Normalised importance in [0, 1].
        relevance: Normalised relevance in [0, 1].
        metadata: Decoded metadata as stored before this retrieval refreshed it (lists as lists).
        cosine: Raw cosine similarity to the query.
        recency_raw: Raw recency decay ** hours, in (0, 1].
        retention: MemoryBank retention exp(-t_days / S) before the refresh.
        lexical: Raw BM25 score (0 when no query word matches).
        speaker_match: 1 if the memory's speaker is named in the query, 0.5 if it only mentions them, else 0.
        in_window: The memory's time lies in the time window the query names.
    """

    id: str
    text: str
    kind: str
    score: float
    recency: float
    importance: float
    relevance: float
    metadata: dict[str, Any] = field(default_factory=dict)
    cosine: float = 0.0
    recency_raw: float = 0.0
    retention: float = 1.0
    lexical: float = 0.0
    speaker_match: float = 0.0
    in_window: bool = False

    def to_dict(self) -> dict:
        """JSON-ready dict (for traces)."""
        return asdict(self)


def recency(last_access_hours: np.ndarray, now_hours: float, decay_per_hour: float) -> np.ndarray:
    """decay ** elapsed hours; elapsed is clipped at 0 (a memory from the future counts as just accessed).

    Args:
        last_access_hours: (n,) simulated hours of last access.
        now_hours: Current simulated hours.
        decay_per_hour: Factor per hour in (0, 1].

    Returns:
        (n,) recency in (0, 1], larger for more recent access.
    """
    elapsed = np.clip(now_hours - np.asarray(last_access_hours, dtype=np.float64), 0.0, None)
    return np.power(decay_per_hour, elapsed)


def retention(last_access_hours: np.ndarray, now_hours: float, strength_days: np.ndarray) -> np.ndarray:
    """MemoryBank retention R = exp(-t / S), t in days since last access, S strength in days.

    Returns:
        (n,) retention in (0, 1]; larger strength -> slower fading.
    """
    elapsed_days = np.clip(now_hours - np.asarray(last_access_hours, dtype=np.float64), 0.0, None) / HOURS_PER_DAY
    return np.exp(-elapsed_days / np.asarray(strength_days, dtype=np.float64))


def min_max(values: np.ndarray) -> np.ndarray:
    """Scale to [0, 1] over the candidates; a constant vector maps to 0.5."""
    values = np.asarray(values, dtype=np.float64)
    if values.size == 0:
        return values
    low, high = float(values.min()), float(values.max())
    if high - low < 1e-12:
        return np.full_like(values, 0.5)
    return (values - low) / (high - low)


def ranks(values: np.ndarray, present: np.ndarray, decimals: int = 6) -> np.ndarray:
    """1-based competition rank of each value, best (largest) first; equal values (to ``decimals``) share a rank;
    entries not ``present`` get rank inf."""
    v = np.round(np.asarray(values, dtype=np.float64), decimals)
    out = np.full(v.shape, np.inf)
    pv = v[present]
    out[present] = 1.0 + (pv[None, :] > pv[:, None]).sum(axis=1)  # (n,) how many present values are larger
    return out


def fuse(cosine: np.ndarray, lexical: np.ndarray, method: str, rrf_k: int = 60, lexical_weight: float = 0.5
         ) -> np.ndarray:
    """Relevance of each candidate from its cosine and BM25 score.

    Args:
        cosine: (n,) cosine similarity to the query.
        lexical: (n,) BM25 score, 0 when no query word occurs in the memory.
        method: ``rrf``: sum of 1 / (rrf_k + rank) over the cosine ranking and the BM25 ranking (a memory without a
            query word has no BM25 rank); ``weighted``: (1 - w) cosine + w BM25 / max BM25 of the candidates (both
            in [0, 1] and kept in proportion: a memory half as good by words gets half the lexical share);
            ``cosine`` or ``bm25``: one of them alone.

    Returns:
        (n,) relevance, larger is more relevant (min-max normalised later by :func:`score`).
    """
    cosine, lexical = np.asarray(cosine, dtype=np.float64), np.asarray(lexical, dtype=np.float64)
    if method == "cosine":
        return cosine
    if method == "bm25":
        return lexical
    if method == "weighted":
        top = float(lexical.max()) if lexical.size else 0.0
        return (1.0 - lexical_weight) * cosine + lexical_weight * (lexical / top if top > 0 else lexical)
    if method != "rrf":
        raise ValueError(f"fusion must be one of ['rrf', 'weighted', 'cosine', 'bm25'], got {method!r}")
    rc = ranks(cosine, np.ones(cosine.shape, dtype=bool))
    rl = ranks(lexical, lexical > 0)
    return 1.0 / (rrf_k + rc) + 1.0 / (rrf_k + rl)


def speaker_match(rows: list[dict], names: list[str]) -> np.ndarray:
    """1 where the memory's speaker (a fact's subject) is one of ``names``, 0.5 where it only mentions one, else 0."""
    if not names:
        return np.zeros(len(rows))
    low = {n.lower() for n in names}
    return np.array([1.0 if r["speaker"].lower() in low else 0.5 if low & {p.lower() for p in r["people"]} else 0.0
                     for r in rows])


def in_window(time_hours: np.ndarray, window: tuple[float, float] | None) -> np.ndarray:
    """1.0 where start <= time < end, else 0.0 (all 0 without a window)."""
    t = np.asarray(time_hours, dtype=np.float64)
    if window is None:
        return np.zeros(t.shape)
    return ((t >= window[0]) & (t < window[1])).astype(np.float64)


def score(
    recency_raw: np.ndarray, importance_raw: np.ndarray, cosine: np.ndarray, weights: RetrievalWeights
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Weighted sum of the min-max normalised components (``cosine`` is the fused relevance in retrieval).

    Returns:
        (score, recency_norm, importance_norm, relevance_norm), each (n,).
    """
    r, i, c = min_max(recency_raw), min_max(importance_raw), min_max(cosine)
    total = weights.recency * r + weights.importance * i + weights.relevance * c
    return total, r, i, c


def day_context(days: np.ndarray, relevance: np.ndarray) -> np.ndarray:
    """Each candidate's day's best relevance.

    Args:
        days: (n,) day number of each candidate.
        relevance: (n,) normalised relevance in [0, 1].

    Returns:
        (n,) the largest relevance among the candidates of the same day.
    """
    best: dict[float, float] = {}
    for d, r in zip(np.asarray(days).tolist(), np.asarray(relevance, dtype=np.float64).tolist()):
        best[d] = max(best.get(d, 0.0), r)
    return np.array([best[d] for d in np.asarray(days).tolist()], dtype=np.float64)


def diversify(scores: np.ndarray, days: np.ndarray, order: list[int], k: int, penalty: float) -> list[int]:
    """Pick k candidates one by one, each time the best by score minus ``penalty`` x memories of its day chosen so far.

    Args:
        scores: (n,) candidate scores.
        days: (n,) day number of each candidate.
        order: Candidate indices best first (:func:`rank`); ties keep this order.
        k: How many to pick.
        penalty: Score lost per memory of the same day already picked (0: the first k of ``order``).

    Returns:
        Up to k candidate indices in the order picked.
    """
    if penalty <= 0:
        return list(order[:k])
    left, picked, per_day = list(order), [], {}
    day = np.asarray(days).tolist()
    while left and len(picked) < k:
        best = max(range(len(left)), key=lambda n: (float(scores[left[n]]) - penalty * per_day.get(day[left[n]], 0), -n))
        j = left.pop(best)
        picked.append(j)
        per_day[day[j]] = per_day.get(day[j], 0) + 1
    return picked


def rank(scores: np.ndarray, kinds: list[str], tie_tolerance: float) -> list[int]:
    """Candidate indices, best first; among scores within ``tie_tolerance`` a semantic memory comes first.

    Ties are resolved by quantising the score to the tolerance, then ordering semantic before episodic, then by index.
    """
    scale = 1.0 / tie_tolerance if tie_tolerance > 0 else 1e12
    keys = [(-int(round(float(s) * scale)), 0 if k == "semantic" else 1, i) for i, (s, k) in enumerate(zip(scores, kinds))]
    return [key[2] for key in sorted(keys)]
