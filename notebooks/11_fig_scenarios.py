# ---
# jupyter:
#   jupytext:
#     formats: ipynb,py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#       format_version: '1.3'
#       jupytext_version: 1.19.6
#   kernelspec:
#     display_name: robochar (.venv)
#     language: python
#     name: robochar
# ---

# %% [markdown]
# # Figs. 3, 4, 6 and 7 · the scenario panels
#
# The paper's Figs. 3, 4, 6 and 7 (Scenarios I-IV; its Fig. 5 is the robot actions, `notebooks/14_fig_actions.ipynb`; its Fig. 2, the components, is `notebooks/08_fig_components.ipynb`). For each scenario the whole exchange, one column per robot: of its seeds the one whose judge outcome (the score of `judgement.outcome`) is the median, ties to the lowest seed, with its thought, action, speech, Ella's reaction (cues, words, valence and engagement before -> after) and the judge's outcome, the other seeds' outcomes in one line beneath it. The bottom row is the paper's own thought, action, speech and Ella's reaction for that robot (the scenario file's `reference`, quoted from the paper's appendix). Text the pipeline composed from structure (not the LLM's words) is grey italics marked `[composed from structure]`; the LLM's text that copies the pipeline's own readings is marked `[copied from the pipeline]`.

# %% tags=["parameters"]
# Parameters (papermill injects its own values after this cell)
runs_dir = "runs"              # the run folders to read (figures are made from these only)
out_dir = "figures"            # where PNG + PDF files and README.md go
scenario_name = "exam_week"    # only runs of this scenario file

# %%
import os
os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("ANONYMIZED_TELEMETRY", "False")

# %matplotlib inline
import matplotlib.pyplot as plt

from robochar.experiments.results import figures as F
from robochar.experiments.results.fig_scenarios import scenario_panel

runs, out = F.figure_runs(runs_dir, scenario_name, out_dir)

# %%
scenario_ids = list(dict.fromkeys(t["scenario_id"] for r in runs for t in r["trace"]))
for sid in scenario_ids:
    fig = scenario_panel(runs, sid)
    name = F.scenario_figure_name(runs, sid)
    files = F.save(fig, out, name)
    title = next(t["title"] for r in runs for t in r["trace"] if t["scenario_id"] == sid)
    F.record_figure(out, name, runs, "notebooks/11_fig_scenarios.ipynb",
                    f"{title}: per robot the seed with the median judge score (the others' outcomes summarised): "
                    f"its thought, action, speech, Ella's reaction words and valence change, the judge's outcome; "
                    f"the paper's thought, action, speech and reaction beneath (quoted); grey italics [composed "
                    f"from structure] = text the pipeline wrote, not the LLM; [copied from the pipeline] = the "
                    f"LLM's text copying the pipeline's readings.", files)
    plt.show()
