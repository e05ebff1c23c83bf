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
# # The project's own figures · outcomes (observable) and internal diagnostics
#
# Outcome metrics read only what Ella observes: the speech, the action with its arguments. Each is shown as the robot ran, for its LLM-written share (composed text earns nothing) and for the structure-only reference robot. The internal diagnostics (the robot's perceived emotion, its appraisal's meaning, its retrieved memories) are a separate figure and never feed an outcome.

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
from robochar.experiments.results import figures_metrics as FM
from robochar.experiments.results.metrics import default_embedder

embedder = default_embedder()  # the judge's embedder (recordings of an older judge are judged again from their trace)
frame = F.metrics_frame(runs, embedder)  # one row per run x scenario

from robochar.experiments.judging.judge_agreement import committed_agreement
fig = FM.outcome_figure(frame, agreement=committed_agreement())  # unmeasured outcomes say so
files = F.save(fig, out, "own_ablation")
F.record_figure(out, "own_ablation", runs, "notebooks/13_fig_ablation.ipynb",
                "Outcome metrics (observable: speech, action and its arguments) per robot, as it ran, "
                "LLM-written share and structure-only reference; mean, 95 % bootstrap CI, n per bar.", files)
plt.show()
fig = FM.internal_figure(frame)
files = F.save(fig, out, "own_internal_diagnostics")
F.record_figure(out, "own_internal_diagnostics", runs, "notebooks/13_fig_ablation.ipynb",
                "INTERNAL diagnostics (not observed by Ella, never part of an outcome): perceived emotion, "
                "the appraisal's meaning, retrieved facts; n/a where the robot lacks the stage.", files)
plt.show()
cols = [c for c in frame.columns if c.startswith(("ran.", "internal."))]
frame.groupby(["label", "scenario"], sort=False)[cols].mean(numeric_only=True)
