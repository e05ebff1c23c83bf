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
# # Fig. 1 · overview of the framework
#
# The paper's Fig. 1: human influences (red) shape the robot's memory, stored each turn and reflected on each day; robot influences (blue) are its personality and its actions on the arm; mentality processing (purple) integrates personality, memory and appraisal into emotion and the choice of action. Drawn from the stages the package declares (`robochar.pipeline.PIPELINE_STAGES`: module, inputs, outputs), which `tests/test_pipeline.py` checks against the code; no run folder is read.

# %% tags=["parameters"]
# Parameters (papermill injects its own values after this cell)
runs_dir = "runs"              # not read: Fig. 1 is drawn from the code (kept so every figure notebook takes the same)
out_dir = "figures"            # where PNG + PDF files and README.md go
scenario_name = "exam_week"    # not read

# %%
import os
os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("ANONYMIZED_TELEMETRY", "False")

# %matplotlib inline
import matplotlib.pyplot as plt
import pandas as pd

from robochar.experiments.results import figures as F
from robochar.experiments.results.fig_overview import overview_figure
from robochar.experiments.running.run import resolve_path
from robochar.pipeline import PIPELINE_STAGES

out = resolve_path(out_dir)
out.mkdir(parents=True, exist_ok=True)

# %%
fig = overview_figure()
files = F.save(fig, out, "fig1_overview")
F.record_figure(out, "fig1_overview", [], "notebooks/09_fig_overview.ipynb",
                "Overview of the framework: the pipeline's stages in the paper's three groups (human influences, "
                "mentality processing, robot influences) and the flows between them, drawn from "
                "robochar.pipeline.PIPELINE_STAGES.", files)
plt.show()
pd.DataFrame([{"stage": s.title, "group": s.group, "module": s.module, "inputs": ", ".join(s.inputs),
               "outputs": ", ".join(s.outputs), "LLM": s.llm, "when": s.when} for s in PIPELINE_STAGES])
