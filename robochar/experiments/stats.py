"""Statistics of the metrics: means with 95 % bootstrap intervals (seeded), and the sweep's summary across runs.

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
            (:func:`robochar.experiments.judge_agreement.committed_agreement`); None: nothing is withheld.
    """
    outcome = METRIC_OUTCOME.get(metric)
    if not agreement or outcome is None or outcome not in agreement or agreement[outcome]["measured"]:
        return None
    return f"not measured by this judge (kappa {fmt(agreement[outcome]['kappa'])} on held-out hand labels)"
VARIANT_LABELS = {"ran": "as it ran", "llm_written": "LLM-written share", "structure_only": "structure only"}


def summarise(frame: Any, by: tuple[str, ...] = ("label", "backend"), config: StatsConfig = StatsConfig()) -> Any:
    """The sweep's summary: every outcome metric per variant and every internal diagnostic, per group.

    Args:
        frame: :func:`robochar.experiments.metrics.metrics_frame` (one row per run x scenario).
        by: Grouping columns.
        config: Bootstrap settings.

    Returns:
        A DataFrame with ``by`` columns, ``kind`` (outcome | internal), ``variant``, ``metric``, mean, lo, hi, n.
    """
    import pandas as pd

    rows = []
    for keys, g in frame.groupby(list(by), sort=False):
        keys = keys if isinstance(keys, tuple) else (keys,)
        base = dict(zip(by, keys))
        for variant in VARIANTS:
            for metric in OUTCOME_METRICS:
                col = f"{variant}.{metric}"
                if col in g:
                    rows.append({**base, "kind": "outcome", "variant": variant, "metric": metric,
                                 **bootstrap_ci(_values(g[col]), config)})
        for metric in INTERNAL_METRICS:
            col = f"internal.{metric}"
            if col in g:
                rows.append({**base, "kind": "internal", "variant": "internal", "metric": metric,
                             **bootstrap_ci(_values(g[col]), config)})
        for metric, col, value in PROVENANCE_SHARES:
            if col in g:
                rows.append({**base, "kind": "provenance", "variant": "provenance", "metric": metric,
                             **bootstrap_ci([v == value for v in g[col].tolist()], config)})
    return pd.DataFrame(rows)


#: Provenance shares of the summary: (metric, frame column, value counted).
PROVENANCE_SHARES = (("action chosen by the LLM (not the first offer, a repair or a fallback)", "action_provenance",
                      "llm"),
                     ("speech written by the LLM (not composed, copied or a fallback)", "provenance.speech", "llm"))


def _values(series: Any) -> list[Any]:
    return [None if (v is None or (isinstance(v, float) and np.isnan(v))) else v for v in series.tolist()]


def _value_table(rows: Any, groups: list[str], what: str, title: str) -> list[str]:
    """A section of one value per row (group columns, the metric, mean [interval] (n)); nothing when empty."""
    if not len(rows):
        return []
    lines = [f"## {title}", "", "| " + " | ".join(groups) + f" | {what} | value |", "|" + "---|" * (len(groups) + 2)]
    for _, r in rows.iterrows():
        lines.append("| " + " | ".join(str(r[c]) for c in groups) + f" | {r['metric']} | {fmt(r.to_dict())} |")
    return lines + [""]


def summary_markdown(summary: Any, title: str = "Metrics", agreement: dict[str, Any] | None = None) -> str:
    """The summary as Markdown tables: outcomes (each variant a column), provenance shares, then internal
    diagnostics (labelled). With ``agreement``, a metric whose outcome the judge does not measure shows why instead
    of a number (:func:`not_measured`)."""
    lines = [f"# {title}", "", "Mean [95 % bootstrap interval] (n = seeds x scenarios). Outcome metrics read only "
             "what the person observes (speech, action and its arguments, the arm's success); internal diagnostics "
             "are the robot's own readings, which the person never sees.", ""]
    groups = [c for c in summary.columns if c not in ("kind", "variant", "metric", "mean", "lo", "hi", "n")]
    out = summary[summary["kind"] == "outcome"]
    withheld = {}
    for metric in dict.fromkeys(out["metric"]) if len(out) else ():
        why = not_measured(metric, agreement)
        if why:
            withheld.setdefault(why, []).append(metric)
    for why, metrics in withheld.items():
        lines += [f"**{', '.join(metrics)}: {why}** (docs/judging.md); the rule's numbers are in each run's "
                  "`metrics.json`, not reported here.", ""]
    if len(out):
        lines += ["## Outcome (observable)", "", "| " + " | ".join(groups) + " | metric | "
                  + " | ".join(VARIANT_LABELS[v] for v in VARIANTS) + " |",
                  "|" + "---|" * (len(groups) + 1 + len(VARIANTS))]
        for keys, g in out.groupby(groups + ["metric"], sort=False):
            cells = []
            why = not_measured(keys[-1], agreement)
            for v in VARIANTS:
                r = g[g["variant"] == v]
                cells.append("not measured by this judge" if why else fmt(r.iloc[0].to_dict()) if len(r) else "n/a")
            lines.append("| " + " | ".join(str(k) for k in keys) + " | " + " | ".join(cells) + " |")
        lines.append("")
    lines += _value_table(summary[summary["kind"] == "provenance"], groups, "share",
                          "Provenance (who produced what the person observed)")
    lines += _value_table(summary[summary["kind"] == "internal"], groups, "metric",
                          "INTERNAL diagnostics (not observed by the person; never feed an outcome)")
    return "\n".join(lines)
