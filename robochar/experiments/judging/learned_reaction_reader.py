"""A reader of her reaction learned from the hand-labelled reactions (docs/reactions.md), beside the rule reader.

The rule reader (:mod:`robochar.experiments.judging.reaction_judge`) knows the phrases of its lexicon; on phrasing
that no run produced it agrees with the hand labels at kappa 0.46 only. This reader learns the three labels from the
labelled parts instead: a multinomial logistic regression (L2, full-batch gradient descent from zeros, so the same
parts give the same weights) on the MiniLM sentence vectors (:mod:`robochar.embeddings`) of her cues, of her words
and of both together (the rule reader's verdict can be added as three more features). It reads only what the rule
reader reads:
her reaction's cues and words, never the label, the situation's source or her state.

It is trained when made, from the parts named (default :data:`TRAIN_PARTS`, every part labelled before the
``written3`` part was written); a part it was trained on says nothing of its agreement: score it on a part it was
not trained on (``python benchmarks/reactions.py --reader learned --part written3``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

from robochar.experiments.judging.reaction_agreement import load_reactions, rule_reader
from robochar.experiments.judging.reaction_judge import LABELS, ReactionReading

__all__ = ["TRAIN_PARTS", "LearnedReaderConfig", "LearnedReactionReader"]

#: The labelled parts the reader learns from by default.
TRAIN_PARTS = ("dev", "test", "written", "written2")


@dataclass(frozen=True)
class LearnedReaderConfig:
    """How the reader learns.

    Attributes:
        l2: Weight of the L2 penalty on the weights (not the biases), per item.
        steps: Gradient steps.
        rate: Step size.
        rule_weight: Scale of the rule reader's one-hot verdict among the features (0: left out).

    The defaults were chosen by holding out ``written`` and ``written2`` in turn (trained on the other three parts:
    binary kappa 0.70 and 0.68; the rule reader's own 0.46 on ``written2``); with the rule's verdict among the
    features the reader copies it (0.46 on ``written2``), since the rule was written from the other parts.
    """

    l2: float = 0.0001
    steps: int = 3000
    rate: float = 2.0
    rule_weight: float = 0.0

    def __post_init__(self) -> None:
        for name in ("l2", "rule_weight"):
            if getattr(self, name) < 0:
                raise ValueError(f"LearnedReaderConfig.{name} must be >= 0 (got {getattr(self, name)})")
        if self.steps < 1 or self.rate <= 0:
            raise ValueError(f"LearnedReaderConfig.steps must be >= 1 and rate > 0 (got {self.steps}, {self.rate})")


Embed = Callable[[list[str]], np.ndarray]


def _texts(items: list[dict[str, Any]]) -> tuple[list[str], list[str], list[str]]:
    cues = [(it["reaction"].get("cues") or "").strip() or "(no visible change)" for it in items]
    words = [(it["reaction"].get("words") or "").strip() or "(says nothing)" for it in items]
    return cues, words, [f"{c} {w}" for c, w in zip(cues, words)]


class LearnedReactionReader:
    """Multinomial logistic regression on her reaction's sentence vectors and the rule reader's verdict.

    Args:
        parts: Labelled parts to learn from (names of :func:`~robochar.experiments.judging.reaction_agreement.
            load_reactions`), or ``items``.
        items: Labelled items to learn from instead of ``parts``.
        embed: Texts -> unit vectors; default the project's offline MiniLM.
        config: How it learns.

    Raises:
        ValueError: no items to learn from, or an item whose label is not one of ``LABELS``.
    """

    name = "learned (MiniLM, logistic regression)"

    def __init__(self, parts: tuple[str, ...] = TRAIN_PARTS, items: list[dict[str, Any]] | None = None,
                 embed: Embed | None = None, config: LearnedReaderConfig = LearnedReaderConfig()) -> None:
        if embed is None:
            from robochar.embeddings import get_embedder

            embed = get_embedder().embed
        self.embed, self.config = embed, config
        train = items if items is not None else [it for p in parts for it in load_reactions(p)]
        if not train:
            raise ValueError("LearnedReactionReader needs labelled items to learn from (got none)")
        bad = sorted({str(it.get("label")) for it in train} - set(LABELS))
        if bad:
            raise ValueError(f"labels must be one of {list(LABELS)} (got {bad})")
        x = self.features(train)
        y = np.array([LABELS.index(it["label"]) for it in train])
        self.weights, self.bias = self._fit(x, y)
        self.trained_on = len(train)

    def features(self, items: list[dict[str, Any]]) -> np.ndarray:
        """One row per item: the vectors of her cues, her words, both, and the rule reader's one-hot verdict."""
        cues, words, both = _texts(items)
        vectors = np.asarray(self.embed(cues + words + both), dtype=np.float64)
        n = len(items)
        parts = [vectors[:n], vectors[n:2 * n], vectors[2 * n:]]
        if self.config.rule_weight:
            rule = np.zeros((n, len(LABELS)))
            for i, it in enumerate(items):
                rule[i, LABELS.index(rule_reader(it).label)] = self.config.rule_weight
            parts.append(rule)
        return np.hstack(parts)

    def _fit(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        n, d = x.shape
        k = len(LABELS)
        onehot = np.eye(k)[y]
        w, b = np.zeros((d, k)), np.zeros(k)
        for _ in range(self.config.steps):
            p = self._softmax(x @ w + b)
            grad = p - onehot
            w -= self.config.rate * (x.T @ grad / n + self.config.l2 * w)
            b -= self.config.rate * grad.mean(axis=0)
        return w, b

    @staticmethod
    def _softmax(z: np.ndarray) -> np.ndarray:
        z = z - z.max(axis=1, keepdims=True)
        e = np.exp(z)
        return e / e.sum(axis=1, keepdims=True)

    def probabilities(self, items: list[dict[str, Any]]) -> np.ndarray:
        """The three labels' probabilities per item (columns in the order of ``LABELS``)."""
        return self._softmax(self.features(items) @ self.weights + self.bias)

    def read_item(self, item: dict[str, Any]) -> ReactionReading:
        """The label of one reaction item (its cues and words only); ``evidence`` holds the probabilities."""
        p = self.probabilities([item])[0]
        best = int(np.argmax(p))
        return ReactionReading(LABELS[best], "learned", tuple(f"{lab} {q:.2f}" for lab, q in zip(LABELS, p)))
