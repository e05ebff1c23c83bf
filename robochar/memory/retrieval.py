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


def score(
    recency_raw: np.ndarray, importance_raw: np.ndarray, cosine: np.ndarray, weights: RetrievalWeights
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Weighted sum of the min-max normalised components.

    Returns:
        (score, recency_norm, importance_norm, relevance_norm), each (n,).
    """
    r, i, c = min_max(recency_raw), min_max(importance_raw), min_max(cosine)
    total = weights.recency * r + weights.importance * i + weights.relevance * c
    return total, r, i, c


def rank(scores: np.ndarray, kinds: list[str], tie_tolerance: float) -> list[int]:
    """Candidate indices, best first; among scores within ``tie_tolerance`` a semantic memory comes first.

    Ties are resolved by quantising the score to the tolerance, then ordering semantic before episodic, then by index.
    """
    scale = 1.0 / tie_tolerance if tie_tolerance > 0 else 1e12
    keys = [(-int(round(float(s) * scale)), 0 if k == "semantic" else 1, i) for i, (s, k) in enumerate(zip(scores, kinds))]
    return [key[2] for key in sorted(keys)]
