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
# # Table I · the robots' personalities
#
# Trait levels and extra specification of each robot, read from the runs' resolved profiles (`config.json`).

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
df = F.table_one(runs)
fig = F.table_figure(df, "Table I: Personality traits of the robots")
files = F.save(fig, out, "table1_personalities")
F.record_figure(out, "table1_personalities", runs, "notebooks/10_fig_table1.ipynb",
                "Table I: Big Five levels and extra specification of each robot (from the runs' profiles).", files)
df
