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
# # The project's own figure · actions chosen per personality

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

from robochar.experiments import figures as F

runs, out = F.figure_runs(runs_dir, scenario_name, out_dir)

# %%
fig = F.actions_figure(runs)
files = F.save(fig, out, "own_actions")
F.record_figure(out, "own_actions", runs, "notebooks/14_fig_actions.ipynb",
                "How often each robot chose each action (n turns per robot in the labels).", files)
plt.show()
