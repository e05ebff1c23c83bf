"""Figures of the paper made only from run folders (``runs/``), and the ``figures/README.md`` that says which run
made each. Used by ``notebooks/1x_fig_*.ipynb``; every function takes the loaded runs (:func:`runfolder.find_runs`).
"""

from __future__ import annotations

import json
import textwrap
from collections import OrderedDict
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from robochar.experiments.run import ABLATIONS  # noqa: E402
from robochar.experiments.runfolder import CALLS_FILE, read_jsonl, write_json  # noqa: E402

TRAIT_COLUMNS = ("openness", "conscientiousness", "extraversion", "agreeableness", "neuroticism")
ABLATION_LABELS = {"none": "", "no_memory": "no memory", "no_emotion": "no emotion", "no_personality": "no personality"}
PANEL_ROWS = (("Thought", "thought"), ("Action", "action"), ("Speech", "speech"), ("Reaction", "reaction"))
MANIFEST = "manifest.json"


def run_label(run: dict[str, Any], with_backend: bool = False) -> str:
    """``Caleb``, ``Caleb (no memory)``, ... (+ backend/model when several are compared)."""
    cfg = run["config"]
    name = cfg.get("profile", {}).get("name") or cfg["robot"].capitalize()
    abl = [ABLATION_LABELS.get(a, a) for a in cfg.get("ablations", [])]
    label = name + (f" ({', '.join(abl)})" if abl else "")
    if with_backend:
        label += f" [{cfg['backend']}{':' + cfg['model'] if cfg.get('model') else ''}]"
    return label


def group_runs(runs: list[dict[str, Any]]) -> "OrderedDict[str, list[dict[str, Any]]]":
    """Runs grouped by label (seeds of one robot together), in the paper's order: plain robots, then ablations."""
    with_backend = len({(r["config"]["backend"], r["config"].get("model")) for r in runs}) > 1
    rank = {a: i for i, a in enumerate(ABLATIONS)}
    order = sorted(runs, key=lambda r: (len(r["config"].get("ablations", [])), r["config"]["robot"],
                                        [rank.get(a, len(rank)) for a in r["config"].get("ablations", [])],
                                        r["config"]["seed"]))
    groups: OrderedDict[str, list[dict[str, Any]]] = OrderedDict()
    for r in order:
        groups.setdefault(run_label(r, with_backend), []).append(r)
    return groups


def metrics_frame(runs: list[dict[str, Any]]) -> pd.DataFrame:
    """One row per (run, scenario) with the per-scenario metrics and the run's label."""
    rows = []
    for label, members in group_runs(runs).items():
        for r in members:
            for sid, m in r["metrics"]["scenarios"].items():
                rows.append({"label": label, "run_id": r["config"]["run_id"], "seed": r["config"]["seed"],
                             "scenario": sid, **{k: v for k, v in m.items() if not isinstance(v, dict)}})
    return pd.DataFrame(rows)


def table_one(runs: list[dict[str, Any]]) -> pd.DataFrame:
    """Table I (robot, extra specification, the five trait levels) from the runs' resolved profiles."""
    rows = OrderedDict()
    for r in runs:
        if r["config"].get("ablations"):
            continue
        p = r["config"]["profile"]
        rows[p["name"]] = {"Robot": p["name"], "Extra Specification": ", ".join(p.get("extra_specification", [])),
                           **{t.capitalize(): p["traits"][t] for t in TRAIT_COLUMNS}}
    return pd.DataFrame(list(rows.values()))


def save(fig: plt.Figure, out_dir: str | Path, name: str) -> list[Path]:
    """Save a figure as PNG (150 dpi) and PDF; returns both paths."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = [out_dir / f"{name}.png", out_dir / f"{name}.pdf"]
    fig.savefig(paths[0], dpi=150, bbox_inches="tight")
    fig.savefig(paths[1], bbox_inches="tight")
    return paths


def table_figure(df: pd.DataFrame, title: str) -> plt.Figure:
    """A DataFrame drawn as a matplotlib table."""
    fig, ax = plt.subplots(figsize=(min(16, 2 + 1.6 * len(df.columns)), 0.6 + 0.45 * (len(df) + 1)))
    ax.axis("off")
    tab = ax.table(cellText=df.values, colLabels=list(df.columns), loc="center", cellLoc="center")
    tab.auto_set_font_size(False)
    tab.set_fontsize(9)
    tab.auto_set_column_width(list(range(len(df.columns))))
    tab.scale(1, 1.5)
    ax.set_title(title, fontsize=11)
    return fig


def _panel_texts(row: dict[str, Any]) -> dict[str, str]:
    step, human = row["step"], row["human"]
    action = step.get("action") or {}
    args = ", ".join(f"{k}={v}" for k, v in (action.get("args") or {}).items())
    arm = row.get("arm")
    arm_note = "" if arm is None else (" [arm: ok]" if arm.get("success") else f" [arm failed: {arm.get('reason')}]")
    st = human["state"]
    return {"thought": step.get("thought") or "", "action": f"{action.get('name', '')}({args}){arm_note}",
            "speech": f"\u201c{step.get('speech') or ''}\u201d",
            "reaction": f"[{human['cues']}] \u201c{human['utterance']}\u201d\nvalence {st['valence']:+.2f}, "
                        f"engagement {st['engagement']:.2f}"}


def scenario_panel(runs: list[dict[str, Any]], scenario_id: str, width: int = 34) -> plt.Figure:
    """One scenario (Figs. 3-6): each robot's thought, action, speech and the person's reaction, side by side.

    With several seeds per robot, the first seed's turn is shown.
    """
    groups = group_runs(runs)
    cols = []
    for label, members in groups.items():
        rows = [t for t in members[0]["trace"] if t["scenario_id"] == scenario_id]
        if rows:
            cols.append((label, rows[0]))
    if not cols:
        raise ValueError(f"no run played scenario {scenario_id!r}")
    first = cols[0][1]
    wrapped = {(i, key): "\n".join(textwrap.fill(par, width) for par in _panel_texts(row)[key].split("\n"))
               for i, (_, row) in enumerate(cols) for _, key in PANEL_ROWS}
    heights = [max(wrapped[(i, key)].count("\n") + 1 for i in range(len(cols))) for _, key in PANEL_ROWS]
    line_h = 0.16  # inches per text line at 8 pt
    fig_h = 1.3 + sum(h * line_h + 0.35 for h in heights)
    fig, axes = plt.subplots(len(PANEL_ROWS), len(cols), figsize=(2.9 * len(cols) + 0.8, fig_h), squeeze=False,
                             gridspec_kw={"height_ratios": [h + 2 for h in heights]})
    for i, (label, _) in enumerate(cols):
        for j, (title, key) in enumerate(PANEL_ROWS):
            ax = axes[j][i]
            ax.set_xticks([])
            ax.set_yticks([])
            ax.text(0.03, 0.97, wrapped[(i, key)], va="top", ha="left", fontsize=8, transform=ax.transAxes,
                    family="DejaVu Sans")
            if j == 0:
                ax.set_title(label, fontsize=10, fontweight="bold")
            if i == 0:
                ax.set_ylabel(title, fontsize=10)
    person = first["percept"]["speaker"]
    fig.suptitle(f"{first['title']}\n{person}: [{first['percept']['cues']}] \u201c{first['percept']['utterance']}\u201d",
                 fontsize=11)
    fig.tight_layout()
    return fig


def affect_figure(runs: list[dict[str, Any]]) -> plt.Figure:
    """The person's valence and engagement after each scenario, per robot (mean over seeds, range as a band)."""
    df = metrics_frame(runs)
    order = list(dict.fromkeys(df["scenario"]))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for ax, col, lim in ((axes[0], "valence", (-1.05, 1.05)), (axes[1], "engagement", (-0.05, 1.05))):
        for label, g in df.groupby("label", sort=False):
            stats = g.groupby("scenario")[col].agg(["mean", "min", "max"]).reindex(order)
            x = range(len(order))
            ax.plot(x, stats["mean"], marker="o", label=label)
            ax.fill_between(x, stats["min"], stats["max"], alpha=0.15)
        ax.set_xticks(range(len(order)), order)
        ax.set_ylim(*lim)
        ax.set_xlabel("scenario")
        ax.set_ylabel(col)
        ax.grid(alpha=0.3)
    axes[0].axhline(0, color="k", lw=0.5)
    axes[0].set_title("valence after the robot's answer")
    axes[1].set_title("engagement (willingness to keep talking)")
    axes[1].legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    return fig


def ablation_figure(runs: list[dict[str, Any]]) -> plt.Figure:
    """Intended meaning read, emotion read and needed facts recalled per scenario, for each robot/ablation."""
    df = metrics_frame(runs)
    for col in ("meaning_read", "emotion_read"):
        df[col] = df[col].astype(float)
    order = list(dict.fromkeys(df["scenario"]))
    labels = list(dict.fromkeys(df["label"]))
    fig, axes = plt.subplots(1, 3, figsize=(14, 3.8), sharey=True)
    width = 0.8 / max(1, len(labels))
    for ax, col, title in ((axes[0], "meaning_read", "intended meaning read"),
                           (axes[1], "emotion_read", "emotion read"),
                           (axes[2], "facts_recalled", "needed facts recalled")):
        for k, label in enumerate(labels):
            vals = df[df["label"] == label].groupby("scenario")[col].mean().reindex(order)
            ax.bar([i + k * width for i in range(len(order))], vals.fillna(0.0), width, label=label)
        ax.set_xticks([i + width * (len(labels) - 1) / 2 for i in range(len(order))], order)
        ax.set_title(title)
        ax.set_ylim(0, 1.05)
        ax.grid(axis="y", alpha=0.3)
    axes[0].set_ylabel("rate (mean over seeds)")
    axes[2].legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    fig.tight_layout()
    return fig


def actions_figure(runs: list[dict[str, Any]]) -> plt.Figure:
    """How often each robot chose each action (all scenarios and seeds)."""
    df = metrics_frame(runs)
    counts = df.groupby(["label", "action"]).size().unstack(fill_value=0)
    counts = counts.reindex(list(dict.fromkeys(df["label"])))
    fig, ax = plt.subplots(figsize=(10, 0.6 + 0.55 * len(counts)))
    left = [0] * len(counts)
    cmap = plt.get_cmap("tab20")
    for k, action in enumerate(counts.columns):
        ax.barh(range(len(counts)), counts[action], left=left, label=action, color=cmap(k % 20))
        left = [a + b for a, b in zip(left, counts[action])]
    ax.set_yticks(range(len(counts)), counts.index)
    ax.invert_yaxis()
    ax.set_xlabel("turns")
    ax.legend(fontsize=8, ncol=2, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    ax.set_title("actions chosen per robot")
    fig.tight_layout()
    return fig


def scenario_figure_name(runs: list[dict[str, Any]], scenario_id: str) -> str:
    """``fig3_scenario_I`` ... ``fig6_scenario_IV`` for the paper's file (Figs. 3-6 by the file's scenario order);
    ``scenario_<file>_<id>`` for any other scenario file."""
    name = runs[0]["metrics"].get("scenario_file") or Path(runs[0]["config"]["scenario_file"]).stem
    if name == "exam_week":
        from robochar import DATA_DIR
        from robochar.experiments.scenarios import load_scenario_file

        path = Path(runs[0]["config"]["scenario_file"])
        ids = load_scenario_file(path if path.is_file() else DATA_DIR / "scenarios" / f"{name}.yaml").ids
        return f"fig{3 + ids.index(scenario_id)}_scenario_{scenario_id}"
    return f"scenario_{name}_{scenario_id}"


def record_figure(out_dir: str | Path, name: str, runs: list[dict[str, Any]], notebook: str, caption: str,
                  files: list[Path]) -> None:
    """Note in ``out_dir/manifest.json`` which runs made a figure, and rewrite ``out_dir/README.md`` from it."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / MANIFEST
    manifest = json.loads(path.read_text(encoding="utf-8")) if path.is_file() else {}
    manifest[name] = {"caption": caption, "notebook": notebook, "files": [Path(f).name for f in files],
                      "runs": [{"run_id": r["config"]["run_id"], **_model_of(r), "seed": r["config"]["seed"],
                                "git_sha": r["config"].get("git", {}).get("sha", "unknown"),
                                "dirty": r["config"].get("git", {}).get("dirty")} for r in runs]}
    write_json(path, manifest)
    write_readme(out_dir, manifest)


def _model_of(run: dict[str, Any]) -> dict[str, str]:
    """Backend and model of a run, from its call log (a replayed call names the model that was recorded)."""
    backend = run["config"].get("llm", {}).get("backend") or run["config"]["backend"]
    calls = read_jsonl(Path(run["dir"]) / CALLS_FILE)
    models = sorted({str(c.get("model")) for c in calls if c.get("model")})
    model = ", ".join(Path(m).name for m in models) or run["config"].get("llm", {}).get("model") or "default"
    if backend == "replay":
        backend = f"replay of {run['config'].get('recorded_backend', 'a recorded run')}"
    return {"backend": backend, "model": model}


def write_readme(out_dir: Path, manifest: dict[str, Any]) -> Path:
    """``figures/README.md``: every figure, its caption, the notebook and the runs (backend, model, git SHA)."""
    lines = ["# Figures", "",
             "Written by the figure notebooks (`notebooks/1x_fig_*.ipynb`) from run folders only; do not edit by "
             "hand. Each entry names the runs that made it, with their backend, model and git commit.", ""]
    models = sorted({f"{r['backend']}: {r['model']}" for e in manifest.values() for r in e["runs"]})
    if models:
        lines += ["Models that made these figures: " + "; ".join(models) + ".", ""]
    for name in sorted(manifest):
        e = manifest[name]
        lines += [f"## {name}", "", e["caption"], "", f"![{name}]({e['files'][0]})", "",
                  f"Files: {', '.join(e['files'])}. Notebook: `{e['notebook']}`.", "", "Runs:", ""]
        lines += [f"- `{r['run_id']}` ({r['backend']}, {r['model']}, seed {r['seed']}, git {r['git_sha'][:12]}"
                  f"{', dirty' if r['dirty'] else ''})" for r in e["runs"]]
        lines.append("")
    others = sorted(p.name for p in out_dir.glob("*.png")
                    if not any(p.name in e["files"] for e in manifest.values()))
    if others:
        lines += ["## Other figures", "", "Not made from `runs/` (e.g. Fig. 7, rendered by "
                  "`notebooks/04_arm_actions.ipynb` from the MuJoCo scene): " + ", ".join(others) + ".", ""]
    path = out_dir / "README.md"
    path.write_text("\n".join(lines), encoding="utf-8")
    return path
