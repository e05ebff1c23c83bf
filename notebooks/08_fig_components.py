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
# # Fig. 2 · how each component influences the robot's response
#
# The paper's source holds only this figure's caption; its Section IV describes it: Ella comes home after a failed exam and says, sarcastically, "That went so well." Here that is Scenario III of the sweep, played by Caleb, Caleb without emotion, Caleb without memory, the agreeable Bella and the structured Adam (Table I: Caleb is the extraverted one), every seed of each. Per column: what perception read, the top retrieved memory, the appraisal, the emotion, the action (and whether the LLM chose it, named the ranker's first offer, or the pipeline repaired it) and the speech (grey `[composed]` = written by the pipeline, not the LLM), for a representative seed (the first with the most common action and emotion), each with a count over all seeds; the bottom row is the paper's expectation for that robot (`data/paper/fig2_expectations.yaml`, which quotes the paper's lines) and the action of the paper's own run.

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

runs, out = F.figure_runs(runs_dir, scenario_name, out_dir)

# %%
from robochar.experiments.results.fig_components import components_columns, components_figure, load_expectations

expectations = load_expectations()
columns = components_columns(runs, expectations)
for col in columns:  # which seeds each column counts, and which one it shows
    print(f"{col['label']}: seeds {[r['config']['seed'] for r, _ in col['rows']]}, "
          f"shown {col['shown'][0]['config']['seed']}")
if columns:
    fig = components_figure(runs, expectations)
    files = F.save(fig, out, "fig2_components")
    F.record_figure(out, "fig2_components", [run for col in columns for run, _ in col["rows"]],
                    "notebooks/08_fig_components.ipynb",
                    f"How each component influences the robot's response: Scenario {expectations['scenario']} "
                    f"(Ella's sarcastic \"That went so well.\") played by Caleb, Caleb without emotion, Caleb without "
                    f"memory, Bella (agreeable) and Adam, every seed; per column what perception read, the top "
                    f"retrieved memory, the appraisal, the emotion, the action and the speech with their provenance "
                    f"(grey [composed] = the pipeline's text) for a representative seed, counts over the seeds, and "
                    f"the paper's expectation beneath. The paper's image is not in its source; this is its "
                    f"Section IV text as the runs can show it.", files)
    plt.show()
else:
    print(f"no run of {[c['robot'] for c in expectations['columns']]} played scenario {expectations['scenario']}")
