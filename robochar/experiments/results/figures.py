"""Figures of the paper made only from run folders (``runs/``), and the ``figures/README.md`` that says which run
made each and which figure of the paper it stands for. Used by ``notebooks/08_fig_components.ipynb`` and ``notebooks/1x_fig_*.ipynb``; every function takes
the loaded runs (:func:`runfolder.find_runs`). Fig. 1 is drawn from the code: :mod:`robochar.experiments.results.fig_overview`.
The metric figures (outcomes with intervals, internal diagnostics, claims, affect) are in
:mod:`robochar.experiments.results.figures_metrics`, the scenario panels (Figs. 3, 4, 6, 7) in
:mod:`robochar.experiments.results.fig_scenarios`. No module switches matplotlib's backend: notebooks show figures inline.
"""

from __future__ import annotations

import fcntl
import json
from collections import OrderedDict
from pathlib import Path
from typing import Any

import matplotlib.pyplot as plt
import pandas as pd

# metrics_frame, group_runs and run_label are used by the figure notebooks as F.<name> (they live in the lower layers)
from robochar.experiments.results.metrics import metrics_frame
from robochar.experiments.running.runfolder import CALLS_FILE, group_runs, read_jsonl, run_label, write_json

TRAIT_COLUMNS = ("openness", "conscientiousness", "extraversion", "agreeableness", "neuroticism")
COMPOSED_MARK = "[composed from structure] "  # prefix of a text the pipeline composed (not the LLM's words)
COPIED_MARK = "[copied from the pipeline] "  # prefix of an LLM text that copies the pipeline's readings in its prompt
#: Provenance -> mark of a text that is not the LLM's own words (grey italics in the scenario panels,
#: :mod:`robochar.experiments.results.fig_scenarios`).
NOT_OWN_MARKS = {"composed": COMPOSED_MARK, "fallback": COMPOSED_MARK, "copied": COPIED_MARK}
SENTENCE_END = (".", "!", "?", "\u2026", '"', "'", "\u201d", ")")
MANIFEST = "manifest.json"
MANIFEST_LOCK = ".manifest.lock"
#: The paper's figure number of each exam-week scenario (its Fig. 5 is the robot actions, between II and III).
SCENARIO_FIGURES = {"I": 3, "II": 4, "III": 6, "IV": 7}
#: Each file stem in ``figures/`` -> the paper's figure or table it stands beside (by the paper's numbering and
#: ``\label``); a stem not listed (``own_*``, ``lab_*``) is the project's own, named so it cannot be mistaken for one.
#: The paper's Fig. 2 (fig:internal): its image is not in the paper's source, only its caption; fig2_components shows
#: its Section IV text as the runs can (:mod:`robochar.experiments.results.fig_components`).
PAPER_FIGURES = {
    "fig1_overview": "Fig. 1 (fig:overview): overview of the framework",
    "fig2_components": "Fig. 2 (fig:internal): how each component influences the robot's response (the paper's "
                       "image is not in its source; made from the runs as its Section IV text describes it)",
    "table1_personalities": "Table I (tab:robot_traits): personality traits of the robots",
    "table1_from_profiles": "Table I (tab:robot_traits), from the personality files",
    "fig3_scenario_I": "Fig. 3 (fig:day1): Scenario I",
    "fig4_scenario_II": "Fig. 4 (fig:day2morning): Scenario II",
    "fig5_robot_actions": "Fig. 5 (fig:robot_actions): robot actions, the ones the robots chose most often in the "
                          "runs, drawn from the arm states the runs recorded",
    "fig5_paper_actions": "Fig. 5 (fig:robot_actions): the paper's actions (a)-(c), rendered on request, not from a "
                          "run",
    "fig5a_making_tea": "Fig. 5 (a) Making Tea, rendered on request",
    "fig5b_holding_a_flower": "Fig. 5 (b) Holding a Flower, rendered on request",
    "fig5c_sway_and_twirl": "Fig. 5 (c) Sway and Twirl, rendered on request",
    "fig6_scenario_III": "Fig. 6 (fig:day2afternoon): Scenario III",
    "fig7_scenario_IV": "Fig. 7 (fig:day10): Scenario IV",
}
PROJECT_OWN = "the project's own (no figure of the paper)"
#: Figures not made by the figure notebooks from ``runs/``: stem prefix -> where they come from.
OTHER_SOURCES = {
    "fig5": "the paper's actions executed in the MuJoCo kitchen and rendered on request, not from a run, by "
            "`notebooks/14_fig_actions.ipynb` and `notebooks/04_arm_actions.ipynb` (`make fig7`; its run folder is "
            "`runs/arm_actions/`)",
    "table1_from_profiles": "drawn by `notebooks/01_personality_generation.ipynb` from `data/personalities/` "
                            "(its run folder is `runs/personality-<UTC time>/`)",
    "lab_": "a screenshot of `notebooks/05_talk_to_a_robot.ipynb` in JupyterLab (headless Chromium, "
            "`tests/test_browser_lab.py`, scripted LLM; no run folder)",
}



def figure_runs(runs_dir: str | Path, scenario_name: str, out_dir: str | Path) -> tuple[list[dict[str, Any]], Path]:
    """What every figure notebook starts with: the finished runs of ``scenario_name`` under ``runs_dir`` and the
    folder ``out_dir`` (created); prints how many runs and which.

    Raises:
        FileNotFoundError: No finished run of that scenario file there.
    """
    from robochar.experiments.running.run import resolve_path
    from robochar.experiments.running.runfolder import find_runs

    runs = [r for r in find_runs(resolve_path(runs_dir)) if r["metrics"].get("scenario_file") == scenario_name]
    if not runs:
        raise FileNotFoundError(f"no finished runs of {scenario_name!r} under {resolve_path(runs_dir)}; "
                                f"run the sweep first")
    out = resolve_path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    print(len(runs), "runs:", ", ".join(r["config"]["run_id"] for r in runs))
    return runs, out

def paper_figure(name: str) -> str:
    """The paper's figure (or table) a file stem of ``figures/`` stands for, or :data:`PROJECT_OWN`."""
    return PAPER_FIGURES.get(name, PROJECT_OWN)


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


#: PDF metadata without the creation date (matplotlib writes the current time otherwise).
REPRODUCIBLE_PDF = {"CreationDate": None}


def save(fig: plt.Figure, out_dir: str | Path, name: str) -> list[Path]:
    """Save a figure as PNG (150 dpi) and PDF; returns both paths.

    Both files depend only on the figure: the PDF carries no creation date, so the same runs give the same bytes
    (``tests/test_figures_recorded.py`` compares regenerated figures with the committed ones).
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = [out_dir / f"{name}.png", out_dir / f"{name}.pdf"]
    fig.savefig(paths[0], dpi=150, bbox_inches="tight")
    fig.savefig(paths[1], bbox_inches="tight", metadata=REPRODUCIBLE_PDF)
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


def whole_words(text: str) -> str:
    """``text`` without a trailing cut-off word: a text that does not end a sentence loses its last (possibly
    partial) word and ends in an ellipsis, so no figure shows a thought cut mid-word."""
    text = " ".join(str(text or "").split())
    if not text or text.endswith(SENTENCE_END):
        return text
    head = text.rsplit(" ", 1)[0] if " " in text else text
    return head.rstrip(",;:-") + " \u2026"


def actions_figure(runs: list[dict[str, Any]]) -> plt.Figure:
    """How often each robot chose each action (all scenarios and seeds; n turns per robot in the labels)."""
    rows = [{"label": label, "action": (t["step"].get("action") or {}).get("name", "speak_only")}
            for label, members in group_runs(runs).items() for r in members for t in r["trace"]]
    df = pd.DataFrame(rows)
    counts = df.groupby(["label", "action"]).size().unstack(fill_value=0)
    counts = counts.reindex(list(dict.fromkeys(df["label"])))
    fig, ax = plt.subplots(figsize=(10, 0.6 + 0.55 * len(counts)))
    left = [0] * len(counts)
    cmap = plt.get_cmap("tab20")
    for k, action in enumerate(counts.columns):
        ax.barh(range(len(counts)), counts[action], left=left, label=action, color=cmap(k % 20))
        left = [a + b for a, b in zip(left, counts[action])]
    ax.set_yticks(range(len(counts)), [f"{lab} (n={int(t)})" for lab, t in zip(counts.index, counts.sum(axis=1))])
    ax.invert_yaxis()
    ax.set_xlabel("turns (seeds x scenarios)")
    ax.legend(fontsize=8, ncol=2, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    ax.set_title("actions chosen per robot")
    fig.tight_layout()
    return fig


def scenario_figure_name(runs: list[dict[str, Any]], scenario_id: str) -> str:
    """``fig3_scenario_I``, ``fig4_scenario_II``, ``fig6_scenario_III``, ``fig7_scenario_IV`` for the paper's file
    (the paper's numbering, :data:`SCENARIO_FIGURES`: its Fig. 5 is the robot actions); ``scenario_<file>_<id>`` for
    any other scenario file or a scenario the paper has no figure of."""
    name = runs[0]["metrics"].get("scenario_file") or Path(runs[0]["config"]["scenario_file"]).stem
    if name == "exam_week" and scenario_id in SCENARIO_FIGURES:
        return f"fig{SCENARIO_FIGURES[scenario_id]}_scenario_{scenario_id}"
    return f"scenario_{name}_{scenario_id}"


def record_figure(out_dir: str | Path, name: str, runs: list[dict[str, Any]], notebook: str, caption: str,
                  files: list[Path]) -> None:
    """Note in ``out_dir/manifest.json`` which runs made a figure, and rewrite ``out_dir/README.md`` from it.

    Safe when several figure notebooks write to the same ``out_dir`` at once (the sweep runs them in parallel): the
    read-modify-write holds an exclusive lock on ``out_dir/.manifest.lock``; the entries are kept sorted by name, so
    the file does not depend on which notebook finished first.
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / MANIFEST
    entry = {"caption": caption, "paper": paper_figure(name), "notebook": notebook,
             "files": [Path(f).name for f in files],
             "runs": [{"run_id": r["config"]["run_id"], **_model_of(r), "seed": r["config"]["seed"],
                       "git_sha": r["config"].get("git", {}).get("sha", "unknown"),
                       "dirty": r["config"].get("git", {}).get("dirty")} for r in runs]}
    with open(out_dir / MANIFEST_LOCK, "a", encoding="utf-8") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # released when the file is closed
        manifest = json.loads(path.read_text(encoding="utf-8")) if path.is_file() else {}
        manifest[name] = entry
        manifest = dict(sorted(manifest.items()))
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
    """``figures/README.md``: every figure, the paper's figure it stands for (or the project's own), its caption,
    the notebook and the runs (backend, model, git SHA); then the figures not made from ``runs/``."""
    lines = ["# Figures", "",
             "Written by the figure notebooks (`notebooks/08_fig_components.ipynb`, `notebooks/09_fig_overview.ipynb`, "
             "`notebooks/1x_fig_*.ipynb`) from "
             "run folders only (Fig. 1 from the code's declared pipeline stages); do not edit by hand. Each entry "
             "names the paper's figure it stands beside (files named `figN_*` / `tableN_*` follow the paper's "
             "numbering; `own_*` are the project's own) and the runs that made it, with their backend, model and "
             "git commit. The paper's source holds only the caption of its Fig. 2 (fig:internal, \"How each component "
             "influences the robot's response\"), not its image: `fig2_components` shows its Section IV text as the "
             "runs can (Scenario III, Ella's sarcasm, played by Caleb, Caleb without emotion, Caleb without memory, "
             "Bella and Adam, every seed, beside the paper's expectation for each).", "",
             "Outcome metrics read only what the person observes (the robot's speech, its action and arguments, the "
             "arm's success); the robot's own readings are a separate figure labelled INTERNAL. Every number is a "
             "mean with a 95 % bootstrap interval over seeds x scenarios, with n. The scenario figures show, per "
             "robot, the seed whose judge score is the median (the other seeds' outcomes summarised in the cell): "
             "its thought, action, speech, Ella's reaction words and valence change, the judge's outcome, and the "
             "paper's own thought, action, speech and reaction (quoted) beneath; grey italics marked [composed from "
             "structure] were written by the pipeline, not the LLM, and [copied from the pipeline] marks the LLM's "
             "text that copies the pipeline's own readings. The claims of the paper and their verdicts: "
             "`claims.md`; every metric with its interval: `metrics_summary.md`.", ""]
    models = sorted({f"{r['backend']}: {r['model']}" for e in manifest.values() for r in e["runs"]})
    if models:
        lines += ["Models that made these figures: " + "; ".join(models) + ".", ""]
    for name in sorted(manifest):
        e = manifest[name]
        lines += [f"## {name}", "", f"Paper: {e.get('paper') or paper_figure(name)}.", "", e["caption"], "",
                  f"![{name}]({e['files'][0]})", "",
                  f"Files: {', '.join(e['files'])}. Notebook: `{e['notebook']}`.", ""]
        if e["runs"]:
            lines += ["Runs:", ""]
        else:
            lines += ["Runs: none (drawn from the code, not from a run folder)."]
        lines += [f"- `{r['run_id']}` ({r['backend']}, {r['model']}, seed {r['seed']}, git {r['git_sha'][:12]}"
                  f"{', dirty' if r['dirty'] else ''})" for r in e["runs"]]
        lines.append("")
    others = sorted(p.name for p in out_dir.glob("*.png")
                    if not any(p.name in e["files"] for e in manifest.values()))
    if others:
        lines += ["## Other figures", "", "Not made from `runs/` by the figure notebooks:", ""]
        for f in others:
            source = next((v for k, v in OTHER_SOURCES.items() if f.startswith(k)), "not recorded in the manifest")
            pdf = " (and `.pdf`)" if (out_dir / f"{Path(f).stem}.pdf").is_file() else ""
            lines.append(f"- `{f}`{pdf}: {paper_figure(Path(f).stem)}; {source}.")
        lines.append("")
    path = out_dir / "README.md"
    path.write_text("\n".join(lines), encoding="utf-8")
    return path
