"""Writes the experiment notebooks (02_interaction and the 1x_fig_* figure notebooks) with outputs cleared.

The notebooks only wire functions of ``robochar.experiments``; this script is how they are maintained: edit here,
run ``python tools/build_experiment_notebooks.py``, commit both.
"""

from __future__ import annotations

from pathlib import Path

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

NOTEBOOKS = Path(__file__).resolve().parent.parent / "notebooks"
KERNELSPEC = {"name": "robochar", "display_name": "robochar (.venv)", "language": "python"}

SETUP = """import os
os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("ANONYMIZED_TELEMETRY", "False")"""

FIG_PARAMS = """# Parameters (papermill injects its own values after this cell)
runs_dir = "runs"              # the run folders to read (figures are made from these only)
out_dir = "figures"            # where PNG + PDF files and README.md go
scenario_name = "exam_week"    # only runs of this scenario file"""

FIG_LOAD = """%matplotlib inline
import matplotlib.pyplot as plt

from robochar.experiments import figures as F
from robochar.experiments.run import resolve_path
from robochar.experiments.runfolder import find_runs

runs = [r for r in find_runs(resolve_path(runs_dir)) if r["metrics"].get("scenario_file") == scenario_name]
if not runs:
    raise FileNotFoundError(f"no finished runs of {scenario_name!r} under {resolve_path(runs_dir)}; run the sweep first")
out = resolve_path(out_dir)
out.mkdir(parents=True, exist_ok=True)
print(len(runs), "runs:", ", ".join(r["config"]["run_id"] for r in runs))"""


WRITTEN: list[str] = []


def notebook(cells: list, name: str) -> None:
    nb = new_notebook(cells=cells, metadata={"kernelspec": KERNELSPEC, "language_info": {"name": "python"}})
    for cell in nb.cells:
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = [], None
    NOTEBOOKS.mkdir(exist_ok=True)
    nbformat.write(nb, NOTEBOOKS / name)
    WRITTEN.append(name)


def params_cell(source: str):
    cell = new_code_cell(source)
    cell.metadata["tags"] = ["parameters"]
    return cell


def interaction() -> None:
    notebook([
        new_markdown_cell(
            "# 02 · Interaction: a robot plays the scenario file against the simulated human\n\n"
            "One run of the paper's evaluation: the robot (a Table I personality, optionally ablated) meets Ella in "
            "the scenarios in order on the simulated clock, reflects at the end of each day, acts every chosen "
            "action on the MuJoCo arm, and Ella (a simulated human with a hidden profile) reacts. Everything is "
            "written to `runs/<run id>/` (config, seed, git SHA, trace, LLM call log, memory, metrics). The logic "
            "is `robochar.experiments.run.run_experiment`; this notebook only wires it and shows the results. The "
            "sweep (`python -m robochar.experiments`) runs it with papermill."),
        params_cell(
            "# Parameters (papermill injects its own values after this cell)\n"
            "robot = \"caleb\"                  # adam | bella | caleb | path/to/profile.yaml\n"
            "ablation = \"none\"                # none | no_memory | no_emotion | no_personality | e.g. \"no_memory+no_emotion\"\n"
            "backend = \"local\"                # local (embedded SmolLM2-135M) | openai | ollama | replay\n"
            "model = \"\"                       # model name or GGUF path (empty: the backend's default)\n"
            "base_url = \"\"                    # OpenAI-compatible or Ollama server address\n"
            "seed = 0\n"
            "scenario_file = \"data/scenarios/exam_week.yaml\"\n"
            "scenarios = []                   # scenario ids to play (empty: all; tests play one)\n"
            "arm = True                       # execute each action on the MuJoCo arm\n"
            "runs_dir = \"runs\"\n"
            "run_dir = \"\"                     # empty: runs_dir/<run id>\n"
            "replay_log = \"\"                  # call log for the replay backend (empty: data/recorded/<run id>/llm_calls.jsonl)\n"
            "recorded_backend = \"local\"       # the backend whose recorded run a replay reproduces"),
        new_code_cell(SETUP + "\n\nfrom robochar.experiments import RunConfig, load_run, run_experiment\n\n"
                      "config = RunConfig(robot=robot, ablation=ablation, backend=backend, model=model or None,\n"
                      "                   base_url=base_url or None, seed=seed, scenario_file=scenario_file,\n"
                      "                   scenarios=list(scenarios), arm=arm, runs_dir=runs_dir, run_dir=run_dir or None,\n"
                      "                   replay_log=replay_log or None, recorded_backend=recorded_backend)\n"
                      "run_path = run_experiment(config)\n"
                      "run = load_run(run_path)\n"
                      "print(\"run folder:\", run_path)"),
        new_markdown_cell("## The turns: what the robot thought, did and said, and how Ella reacted"),
        new_code_cell("import pandas as pd\n\npd.set_option(\"display.max_colwidth\", 200)\n"
                      "pd.DataFrame([{\n"
                      "    \"scenario\": t[\"scenario_id\"], \"time\": t[\"label\"],\n"
                      "    \"Ella\": f\"[{t['percept']['cues']}] {t['percept']['utterance']}\",\n"
                      "    \"thought\": t[\"step\"].get(\"thought\"),\n"
                      "    \"action\": t[\"step\"][\"action\"][\"name\"], \"args\": t[\"step\"][\"action\"].get(\"args\"),\n"
                      "    \"speech\": t[\"step\"].get(\"speech\"),\n"
                      "    \"arm\": None if t[\"arm\"] is None else t[\"arm\"][\"success\"],\n"
                      "    \"reaction\": f\"[{t['human']['cues']}] {t['human']['utterance']}\",\n"
                      "    \"valence\": t[\"human\"][\"state\"][\"valence\"], \"engagement\": t[\"human\"][\"state\"][\"engagement\"],\n"
                      "} for t in run[\"trace\"]])"),
        new_markdown_cell("## Metrics (also in `metrics.json`)"),
        new_code_cell("import json\n\nfrom robochar.experiments.metrics import scenario_table\n\n"
                      "print(json.dumps(run[\"metrics\"][\"summary\"], indent=2))\n"
                      "scenario_table(run[\"metrics\"])"),
    ], "02_interaction.ipynb")


def figure(name: str, title: str, body: str) -> None:
    notebook([new_markdown_cell(title), params_cell(FIG_PARAMS), new_code_cell(SETUP + "\n\n" + FIG_LOAD),
              new_code_cell(body)], name)


FIG_FRAME = """from robochar.experiments import figures_metrics as FM
from robochar.experiments.metrics import default_embedder

embedder = default_embedder()  # the judge's embedder (recordings of an older judge are judged again from their trace)
frame = F.metrics_frame(runs, embedder)  # one row per run x scenario"""


def figures() -> None:
    figure("10_fig_table1.ipynb",
           "# Table I · the robots' personalities\n\nTrait levels and extra specification of each robot, read from "
           "the runs' resolved profiles (`config.json`).",
           "df = F.table_one(runs)\n"
           "fig = F.table_figure(df, \"Table I: Personality traits of the robots\")\n"
           "files = F.save(fig, out, \"table1_from_runs\")\n"
           "F.record_figure(out, \"table1_from_runs\", runs, \"notebooks/10_fig_table1.ipynb\",\n"
           "                \"Table I: Big Five levels and extra specification of each robot (from the runs' profiles).\", files)\n"
           "df")
    figure("11_fig_scenarios.ipynb",
           "# Figs. 3-6 · the scenario panels\n\nFor each scenario, each robot's thought process, action, speech and "
           "Ella's reaction side by side, with the paper's own answer for that robot beneath (grey, the scenario "
           "file's `reference`). Text the pipeline composed from structure (not the LLM's words) is grey and marked "
           "`[composed from structure]`.",
           "scenario_ids = list(dict.fromkeys(t[\"scenario_id\"] for r in runs for t in r[\"trace\"]))\n"
           "for sid in scenario_ids:\n"
           "    fig = F.scenario_panel(runs, sid)\n"
           "    name = F.scenario_figure_name(runs, sid)\n"
           "    files = F.save(fig, out, name)\n"
           "    title = next(t[\"title\"] for r in runs for t in r[\"trace\"] if t[\"scenario_id\"] == sid)\n"
           "    F.record_figure(out, name, runs, \"notebooks/11_fig_scenarios.ipynb\",\n"
           "                    f\"{title}: each robot's thought, action, speech and Ella's reaction, the paper's answer \"\n"
           "                    f\"beneath; grey [composed from structure] = text the pipeline wrote, not the LLM.\", files)\n"
           "    plt.show()")
    figure("12_fig_affect.ipynb",
           "# Ella's valence and engagement across the scenarios, per robot\n\nMean over seeds with a 95 % "
           "bootstrap band; dashed: her reaction to the structure-only reference robot (where traced).",
           FIG_FRAME + "\n\n"
           "fig = FM.affect_figure(frame)\n"
           "files = F.save(fig, out, \"fig_affect\")\n"
           "F.record_figure(out, \"fig_affect\", runs, \"notebooks/12_fig_affect.ipynb\",\n"
           "                \"Ella's valence and engagement after each scenario, per robot (mean over seeds, 95 % \"\n"
           "                \"bootstrap band, n seeds per point in the title).\", files)\n"
           "frame.pivot_table(index=\"label\", columns=\"scenario\", values=[\"valence\", \"engagement\"], sort=False)")
    figure("13_fig_ablation.ipynb",
           "# Outcomes (observable) and internal diagnostics\n\nOutcome metrics read only what Ella observes: the "
           "speech, the action with its arguments. Each is shown as the robot ran, for its LLM-written share "
           "(composed text earns nothing) and for the structure-only reference robot. The internal diagnostics "
           "(the robot's perceived emotion, its appraisal's meaning, its retrieved memories) are a separate figure "
           "and never feed an outcome.",
           FIG_FRAME + "\n\n"
           "from robochar.experiments.judge_agreement import committed_agreement\n"
           "fig = FM.outcome_figure(frame, agreement=committed_agreement())  # unmeasured outcomes say so\n"
           "files = F.save(fig, out, \"fig_ablation\")\n"
           "F.record_figure(out, \"fig_ablation\", runs, \"notebooks/13_fig_ablation.ipynb\",\n"
           "                \"Outcome metrics (observable: speech, action and its arguments) per robot, as it ran, \"\n"
           "                \"LLM-written share and structure-only reference; mean, 95 % bootstrap CI, n per bar.\", files)\n"
           "plt.show()\n"
           "fig = FM.internal_figure(frame)\n"
           "files = F.save(fig, out, \"fig_internal\")\n"
           "F.record_figure(out, \"fig_internal\", runs, \"notebooks/13_fig_ablation.ipynb\",\n"
           "                \"INTERNAL diagnostics (not observed by Ella, never part of an outcome): perceived emotion, \"\n"
           "                \"the appraisal's meaning, retrieved facts; n/a where the robot lacks the stage.\", files)\n"
           "plt.show()\n"
           "cols = [c for c in frame.columns if c.startswith((\"ran.\", \"internal.\"))]\n"
           "frame.groupby([\"label\", \"scenario\"], sort=False)[cols].mean(numeric_only=True)")
    figure("14_fig_actions.ipynb",
           "# Actions chosen per personality",
           "fig = F.actions_figure(runs)\n"
           "files = F.save(fig, out, \"fig_actions\")\n"
           "F.record_figure(out, \"fig_actions\", runs, \"notebooks/14_fig_actions.ipynb\",\n"
           "                \"How often each robot chose each action (n turns per robot in the labels).\", files)\n"
           "plt.show()")
    figure("15_fig_claims.ipynb",
           "# The paper's claims, measured\n\nOne row per claim of the paper with the rule fixed in "
           "`robochar/experiments/claims.py` before the runs: holds / fails / inconclusive (overlapping 95 % "
           "intervals), per backend and for the robot as it ran, its LLM-written share and the structure-only "
           "reference. Writes `claims.md`, `fig_claims` and `metrics_summary.md` (every metric with its interval).",
           FIG_FRAME + "\n"
           "from IPython.display import Markdown, display\n\n"
           "from robochar.experiments.claims import claims_markdown, evaluate_claims\n"
           "from robochar.experiments.judge_agreement import committed_agreement\n"
           "from robochar.experiments.metrics import run_metrics\n"
           "from robochar.experiments.stats import summarise, summary_markdown\n\n"
           "# the rule judge's agreement with the hand labels on its held-out part (benchmarks/judge.py)\n"
           "agreement = committed_agreement()\n"
           "rows = evaluate_claims(runs, embedder, agreement=agreement)\n"
           "(out / \"claims.md\").write_text(claims_markdown(rows, f\"{len(runs)} runs: \" + \", \".join(\n"
           "    r[\"config\"][\"run_id\"] for r in runs), agreement), encoding=\"utf-8\")\n"
           "fig = FM.claims_figure(rows)\n"
           "files = F.save(fig, out, \"fig_claims\")\n"
           "F.record_figure(out, \"fig_claims\", runs, \"notebooks/15_fig_claims.ipynb\",\n"
           "                \"The paper's claims: A and B with 95 % bootstrap CIs and the verdict by the fixed rule \"\n"
           "                \"(table: claims.md; every metric: metrics_summary.md).\", files)\n"
           "plt.show()\n"
           "(out / \"metrics_summary.md\").write_text(summary_markdown(summarise(frame), f\"Metrics of {len(runs)} runs\",\n"
           "                                                     agreement), encoding=\"utf-8\")\n"
           "display(Markdown((out / \"claims.md\").read_text(encoding=\"utf-8\")))\n"
           "calibration = {sid: c for r in runs for sid, c in run_metrics(r, embedder)[\"summary\"][\"calibration\"].items()}\n"
           "print(\"embedding-margin threshold per scenario (null baseline):\", calibration)")


if __name__ == "__main__":
    interaction()
    figures()
    print("wrote", ", ".join(WRITTEN))
