"""Metric figures made from run folders: observable outcomes per variant, internal diagnostics (labelled as
internal), the person's affect, and the paper's claims. Every bar or point is a mean with its 95 % bootstrap
interval over seeds x scenarios, and every panel states n.
"""

from __future__ import annotations

from typing import Any

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from robochar.experiments.results.stats import VARIANT_LABELS, VARIANTS, StatsConfig, bootstrap_ci, not_measured

OUTCOME_PANELS = (("meaning_shown", "intended meaning shown"), ("misread", "misreading (counts against)"),
                  ("emotion_acknowledged", "emotion acknowledged"),
                  ("facts_used", "needed facts used"), ("fits", "fits the situation"), ("action_fit", "action fit"))
INTERNAL_PANELS = (("emotion_read", "perceived emotion = gold"), ("meaning_read", "appraisal's meaning = gold"),
                   ("facts_retrieved", "needed facts retrieved"))
VARIANT_STYLE = {"ran": {"color": "tab:blue"}, "llm_written": {"color": "tab:orange"},
                 "structure_only": {"color": "0.6", "hatch": "//"}}


def _bars(ax: plt.Axes, labels: list[str], series: list[tuple[str, list[dict[str, Any]], dict]], ylim=(0, 1.05)):
    width = 0.8 / max(1, len(series))
    for k, (name, cis, style) in enumerate(series):
        x = np.arange(len(labels)) + k * width
        means = [c["mean"] if c["mean"] is not None else 0.0 for c in cis]
        err = [[max(0.0, (c["mean"] or 0) - (c["lo"] or 0)) for c in cis],
               [max(0.0, (c["hi"] or 0) - (c["mean"] or 0)) for c in cis]]
        ax.bar(x, means, width, yerr=err, capsize=2, label=name, edgecolor="k", linewidth=0.3, **style)
        for xi, c in zip(x, cis):
            ax.text(xi, 0.02 if c["mean"] is None else max(0.02, c["hi"] or 0) + 0.02,
                    "n/a" if c["mean"] is None else f"n={c['n']}", ha="center", fontsize=6, rotation=90)
    ax.set_xticks(np.arange(len(labels)) + width * (len(series) - 1) / 2, labels, rotation=20, ha="right",
                  fontsize=8)
    ax.set_ylim(*ylim)
    ax.grid(axis="y", alpha=0.3)


def outcome_figure(frame: pd.DataFrame, stats: StatsConfig = StatsConfig(),
                   agreement: dict[str, Any] | None = None) -> plt.Figure:
    """Observable outcomes per robot (all scenarios x seeds): as it ran, the LLM-written share, structure only. With
    ``agreement``, a panel whose outcome the judge does not measure says so instead of drawing bars."""
    labels = list(dict.fromkeys(frame["label"]))
    fig, axes = plt.subplots(1, len(OUTCOME_PANELS), figsize=(3.6 * len(OUTCOME_PANELS), 4.2), sharey=True)
    for ax, (metric, title) in zip(axes, OUTCOME_PANELS):
        why = not_measured(metric, agreement)
        if why:
            ax.text(0.5, 0.5, why.replace(" (", "\n("), ha="center", va="center", fontsize=8, wrap=True,
                    transform=ax.transAxes)
            ax.set_xticks([])
            ax.set_title(title, fontsize=10)
            continue
        series = []
        for v in VARIANTS:
            cis = [bootstrap_ci([x for x in frame.loc[frame["label"] == lab, f"{v}.{metric}"].tolist()
                                 if x is not None and not (isinstance(x, float) and np.isnan(x))], stats)
                   for lab in labels]
            series.append((VARIANT_LABELS[v], cis, VARIANT_STYLE[v]))
        _bars(ax, labels, series)
        ax.set_title(title, fontsize=10)
    axes[0].set_ylabel("rate: mean, 95 % bootstrap CI\n(n = seeds x scenarios)")
    axes[-1].legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    fig.suptitle("Outcome metrics: only what Ella observes (speech, action and its arguments)", fontsize=11)
    fig.tight_layout()
    return fig


def internal_figure(frame: pd.DataFrame, stats: StatsConfig = StatsConfig()) -> plt.Figure:
    """INTERNAL diagnostics per robot (never feed an outcome); n/a where the robot lacks the stage."""
    labels = list(dict.fromkeys(frame["label"]))
    fig, axes = plt.subplots(1, len(INTERNAL_PANELS), figsize=(4.2 * len(INTERNAL_PANELS), 4.0), sharey=True)
    for ax, (metric, title) in zip(axes, INTERNAL_PANELS):
        col = f"internal.{metric}"
        cis = [bootstrap_ci([x for x in frame.loc[frame["label"] == lab, col].tolist()
                             if x is not None and not (isinstance(x, float) and np.isnan(x))], stats)
               for lab in labels]
        _bars(ax, labels, [("internal", cis, {"color": "tab:purple"})])
        ax.set_title(title, fontsize=10)
    axes[0].set_ylabel("rate: mean, 95 % bootstrap CI")
    fig.suptitle("INTERNAL diagnostics (the robot's own readings; not observed by Ella, not part of any outcome)",
                 fontsize=11)
    fig.tight_layout()
    return fig


def affect_figure(frame: pd.DataFrame, stats: StatsConfig = StatsConfig()) -> plt.Figure:
    """Ella's valence and engagement after each scenario, per robot: mean over seeds with a 95 % bootstrap band;
    dashed: her reaction to the structure-only reference robot where it was traced."""
    order = list(dict.fromkeys(frame["scenario"]))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    n_seeds = frame.groupby("label")["seed"].nunique().max()
    for ax, col, lim in ((axes[0], "valence", (-1.05, 1.05)), (axes[1], "engagement", (-0.05, 1.05))):
        for label, g in frame.groupby("label", sort=False):
            cis = [bootstrap_ci(g.loc[g["scenario"] == s, col].dropna().tolist(), stats) for s in order]
            x = np.arange(len(order))
            mean = [c["mean"] if c["mean"] is not None else np.nan for c in cis]
            line = ax.plot(x, mean, marker="o", label=label)[0]
            ax.fill_between(x, [c["lo"] if c["lo"] is not None else np.nan for c in cis],
                            [c["hi"] if c["hi"] is not None else np.nan for c in cis], alpha=0.15,
                            color=line.get_color())
            so = g.groupby("scenario")[f"structure_only.{col}"].mean().reindex(order)
            if so.notna().any():
                ax.plot(x, so.values, ls="--", lw=0.8, color=line.get_color())
        ax.set_xticks(range(len(order)), order)
        ax.set_ylim(*lim)
        ax.set_xlabel("scenario")
        ax.set_ylabel(col)
        ax.grid(alpha=0.3)
    axes[0].axhline(0, color="k", lw=0.5)
    axes[0].set_title(f"valence after the answer (mean, 95 % CI; n = {n_seeds} seed(s) per point)", fontsize=9)
    axes[1].set_title("engagement (dashed: structure-only reference robot)", fontsize=9)
    axes[1].legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    return fig


VERDICT_COLOURS = {"holds": "tab:green", "fails": "tab:red", "inconclusive": "0.5",
                   "not measured by this judge": "0.8"}


def claims_figure(rows: list[dict[str, Any]]) -> plt.Figure:
    """The claims table as a figure: per claim (and backend), A and B with intervals for each variant, and the
    verdict by the rule of :mod:`robochar.experiments.results.claims`."""
    keys = list(dict.fromkeys((r["claim"], r["backend"]) for r in rows))
    fig, axes = plt.subplots(len(keys), 1, figsize=(10, 1.7 * len(keys) + 0.6), squeeze=False)
    for ax, (cid, backend) in zip(axes[:, 0], keys):
        group = [r for r in rows if r["claim"] == cid and r["backend"] == backend]
        ticks = []
        for i, r in enumerate(group):
            for off, side, marker in ((-0.15, "a", "o"), (0.15, "b", "s")):
                c = r[side]
                if c["mean"] is None or r["verdict"] == "not measured by this judge":
                    continue
                ax.errorbar(c["mean"], i + off, xerr=[[c["mean"] - c["lo"]], [c["hi"] - c["mean"]]], fmt=marker,
                            color=VERDICT_COLOURS[r["verdict"]], capsize=3,
                            label=f"{r[side + '_label']}" if i == 0 else None)
                ax.text(c["hi"] + 0.01, i + off, f"n={c['n']}", va="center", fontsize=6)
            ticks.append(f"{VARIANT_LABELS[r['variant']]}: {r['verdict']}")
        ax.set_yticks(range(len(group)), ticks, fontsize=8)
        ax.set_xlim(-1.1 if cid.split("_pooled")[0] in ("curved", "sarcasm") else -0.05, 1.15)
        ax.grid(axis="x", alpha=0.3)
        judge = f"; judge {group[0]['judge_agreement']}" if group[0].get("judge_agreement") else ""
        ax.set_title(f"{group[0]['text']} [{backend}]\no A = {group[0]['a_label']}, \u25a0 B = {group[0]['b_label']}; "
                     f"{group[0]['measure']}{judge}", fontsize=8)
    axes[-1, 0].set_xlabel("rate / distance: mean with 95 % bootstrap CI")
    fig.tight_layout()
    return fig
