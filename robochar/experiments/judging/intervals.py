"""The judge's numbers and their intervals: the outcome metrics' names and variants, means with 95 % bootstrap
intervals (seeded). The sweep's summary tables across runs are :mod:`robochar.experiments.results.stats`.

Every number the figures and tables report is ``{"mean", "lo", "hi", "n"}``: the mean of ``n`` values (one per
seed x scenario, ``None`` values = not applicable are left out) and the percentile bootstrap interval of the mean
(``n_boot`` resamples with a fixed seed, so a replay reproduces it exactly).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Iterable

import numpy as np


@dataclass(frozen=True)
class StatsConfig:
    """Bootstrap settings.

    Attributes:
        n_boot: Bootstrap resamples.
        level: Coverage of the interval.
        seed: Seed of the resampling RNG.
    """

    n_boot: int = 2000
    level: float = 0.95
    seed: int = 0


def bootstrap_ci(values: Iterable[Any], config: StatsConfig = StatsConfig()) -> dict[str, Any]:
    """Mean and percentile bootstrap interval of ``values`` (booleans count 0/1; ``None`` is left out).

    Returns:
        ``{"mean", "lo", "hi", "n"}``; all ``None`` but ``n`` = 0 when no value applies. With n = 1 the interval is
        the value itself (no spread can be measured).
    """
    x = np.asarray([float(v) for v in values if v is not None], dtype=float)
    x = x[~np.isnan(x)]  # NaN (a missing value in a DataFrame) is not applicable too
    if x.size == 0:
        return {"mean": None, "lo": None, "hi": None, "n": 0}
    mean = float(x.mean())
    if x.size == 1 or np.all(x == x[0]):
        return {"mean": round(mean, 6), "lo": round(mean, 6), "hi": round(mean, 6), "n": int(x.size)}
    rng = np.random.default_rng(config.seed)
    idx = rng.integers(0, x.size, size=(config.n_boot, x.size))
    means = x[idx].mean(axis=1)
    a = (1.0 - config.level) / 2.0
    lo, hi = np.quantile(means, [a, 1.0 - a])
    return {"mean": round(mean, 6), "lo": round(float(lo), 6), "hi": round(float(hi), 6), "n": int(x.size)}


def fmt(ci: dict[str, Any], digits: int = 2) -> str:
    """``0.67 [0.33, 1.00] (n=3)``, or ``n/a (n=0)``."""
    mean = (ci or {}).get("mean")
    if mean is None or (isinstance(mean, float) and np.isnan(mean)):
        return "n/a (n=0)"
    return f"{ci['mean']:.{digits}f} [{ci['lo']:.{digits}f}, {ci['hi']:.{digits}f}] (n={ci['n']})"


#: Outcome columns of the metrics frame (observable), then internal diagnostics.
OUTCOME_METRICS = ("meaning_shown", "misread", "meaning_value", "emotion_acknowledged", "facts_used", "action_fit",
                   "action_done", "fits", "asks_to_explain", "affect_free", "score")
INTERNAL_METRICS = ("emotion_read", "meaning_read", "facts_retrieved")
VARIANTS = ("ran", "llm_written", "structure_only")
#: The rubric outcome (docs/judging.md) each outcome metric rests on; a metric whose outcome the judge does not measure
#: (kappa below the bar on held-out hand labels) is reported as "not measured by this judge", not as a number.
#: ``action_fit``/``action_done`` read the action against the scenario's helpful actions only; ``asks_to_explain``
#: and ``affect_free`` are lexicon rules with no labelled outcome.
METRIC_OUTCOME = {"meaning_shown": "meaning", "misread": "meaning", "meaning_value": "meaning",
                  "emotion_acknowledged": "emotion", "facts_used": "facts", "fits": "fits", "score": "meaning"}


def not_measured(metric: str, agreement: dict[str, Any] | None) -> str | None:
    """Why ``metric`` is not reported as a number (its outcome's kappa is below the bar), or None.

    Args:
        metric: An outcome metric (:data:`OUTCOME_METRICS`).
        agreement: ``{outcome: {"kappa": ci, "measured": bool}}``
            (:func:`robochar.experiments.judging.judge_agreement.committed_agreement`); None: nothing is withheld.
    """
    outcome = METRIC_OUTCOME.get(metric)
    if not agreement or outcome is None or outcome not in agreement or agreement[outcome]["measured"]:
        return None
    return f"not measured by this judge (kappa {fmt(agreement[outcome]['kappa'])} on held-out hand labels)"
VARIANT_LABELS = {"ran": "as it ran", "llm_written": "LLM-written share", "structure_only": "structure only"}
