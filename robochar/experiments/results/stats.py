"""Statistics of the metrics across runs: the sweep's summary table and its markdown.

Every number is ``{"mean", "lo", "hi", "n"}`` (:func:`robochar.experiments.judging.intervals.bootstrap_ci`, whose
names this module re-exports).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from robochar.experiments.judging.intervals import (INTERNAL_METRICS, METRIC_OUTCOME, OUTCOME_METRICS, VARIANT_LABELS,
                                                    VARIANTS, StatsConfig, bootstrap_ci, fmt, not_measured)

__all__ = ["INTERNAL_METRICS", "METRIC_OUTCOME", "OUTCOME_METRICS", "PROVENANCE_SHARES", "VARIANT_LABELS", "VARIANTS",
           "StatsConfig", "bootstrap_ci", "fmt", "not_measured", "summarise", "summary_markdown"]


def summarise(frame: Any, by: tuple[str, ...] = ("label", "backend"), config: StatsConfig = StatsConfig()) -> Any:
    """The sweep's summary: every outcome metric per variant and every internal diagnostic, per group.

    Args:
        frame: :func:`robochar.experiments.results.metrics.metrics_frame` (one row per run x scenario).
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
