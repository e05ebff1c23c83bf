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
# # The project's own figure · Ella's valence and engagement across the scenarios, per robot
#
# Mean over seeds with a 95 % bootstrap band; dashed: her reaction to the structure-only reference robot (where traced).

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

fig = FM.affect_figure(frame)
files = F.save(fig, out, "own_affect")
F.record_figure(out, "own_affect", runs, "notebooks/12_fig_affect.ipynb",
                "Ella's valence and engagement after each scenario, per robot (mean over seeds, 95 % "
                "bootstrap band, n seeds per point in the title).", files)
frame.pivot_table(index="label", columns="scenario", values=["valence", "engagement"], sort=False)
