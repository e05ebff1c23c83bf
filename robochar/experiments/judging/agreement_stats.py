"""Agreement statistics of two raters: Cohen's kappa (with a seeded bootstrap interval over answers) and Wilson
intervals of proportions, for :mod:`robochar.experiments.judging.judge_agreement`."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["KAPPA_BAR", "AgreementConfig", "agreement", "cohen_kappa", "kappa_of_confusion", "wilson"]

#: Kappa below which an outcome counts as not measured by a judge.
KAPPA_BAR = 0.7
_Z95 = 1.959963984540054


@dataclass(frozen=True)
class AgreementConfig:
    """Agreement statistics: ``n_boot`` bootstrap resamples of answers (seeded by ``seed``) for the kappa intervals;
    ``kappa_bar``: kappa below which an outcome is not measured by the judge."""

    n_boot: int = 2000
    seed: int = 0
    kappa_bar: float = KAPPA_BAR


def wilson(k: int, n: int, z: float = _Z95) -> dict[str, Any]:
    """A proportion ``k/n`` with its Wilson score interval: ``{"value", "low", "high", "n"}`` (``None`` if n=0)."""
    if n == 0:
        return {"value": None, "low": None, "high": None, "n": 0}
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return {"value": p, "low": max(0.0, centre - half), "high": min(1.0, centre + half), "n": n}


def kappa_of_confusion(conf: np.ndarray) -> np.ndarray:
    """Kappa of (weighted) confusion matrices ``(..., k, k)``; NaN when chance agreement is 1."""
    total = conf.sum(axis=(-2, -1))
    with np.errstate(invalid="ignore", divide="ignore"):
        p_o = np.trace(conf, axis1=-2, axis2=-1) / total
        p_e = (conf.sum(axis=-1) * conf.sum(axis=-2)).sum(axis=-1) / total ** 2
        return np.where(np.isclose(p_e, 1.0), np.nan, (p_o - p_e) / (1.0 - p_e))


def cohen_kappa(labels: list, judged: list, classes: tuple | None = None) -> float:
    """Cohen's kappa of two raters (``nan`` when both give one class only, as in sklearn)."""
    classes = classes or tuple(sorted(set(labels) | set(judged), key=str))
    idx = {c: i for i, c in enumerate(classes)}
    conf = np.zeros((len(classes), len(classes)))
    for a, b in zip(labels, judged):
        conf[idx[a], idx[b]] += 1
    return float(kappa_of_confusion(conf))


def agreement(pairs: list[tuple[int, Any, Any]], n_answers: int, classes: tuple, cfg: AgreementConfig) -> dict:
    """Cohen's kappa with a bootstrap interval over answers (an answer's items are resampled together) and
    accuracy with its Wilson interval, of ``(answer index, label, judged)`` triples.

    Args:
        pairs: The triples (an answer may give several, e.g. one per needed fact).
        n_answers: Number of answers (the bootstrap draws this many answers with replacement).
        classes: The label classes.
        cfg: Resamples, seed and the kappa bar.

    Returns:
        ``{"n", "kappa": {value, low, high}, "accuracy": {value, low, high, n}, "measured"}``; values ``None``
        where undefined (no items, or one class only in both raters).
    """
    k, idx = len(classes), {c: i for i, c in enumerate(classes)}
    if not pairs:
        return {"n": 0, "kappa": {"value": None, "low": None, "high": None}, "accuracy": wilson(0, 0),
                "measured": False}
    cell = np.array([idx[a] * k + idx[b] for _, a, b in pairs])
    group = np.array([g for g, _, _ in pairs])
    rng = np.random.default_rng(cfg.seed)
    draws = rng.integers(0, n_answers, (cfg.n_boot, n_answers)) + n_answers * np.arange(cfg.n_boot)[:, None]
    counts = np.bincount(draws.ravel(), minlength=cfg.n_boot * n_answers).reshape(cfg.n_boot, n_answers)
    weights = counts[:, group]  # (B, items)
    conf = (weights @ np.eye(k * k)[cell]).reshape(-1, k, k)  # weighted confusion matrix per resample
    value = float(kappa_of_confusion(np.bincount(cell, minlength=k * k).reshape(k, k).astype(float)))
    boot = kappa_of_confusion(conf)
    low, high = (np.nanpercentile(boot, [2.5, 97.5]) if np.isfinite(boot).any() else (np.nan, np.nan))
    clean = lambda x: None if x is None or not math.isfinite(x) else float(x)  # noqa: E731
    agree = sum(a == b for _, a, b in pairs)
    return {"n": len(pairs), "kappa": {"value": clean(value), "low": clean(low), "high": clean(high)},
            "accuracy": wilson(agree, len(pairs)), "measured": bool(math.isfinite(value) and value >= cfg.kappa_bar)}
