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
# # Adaptation over a simulated month: the robot learns its person
#
# Each run is one person (a hidden profile of `data/adaptation/people/`) living with one robot for a number of simulated days; the situations of each day are drawn by the seed from `data/adaptation/templates.yaml`. She reacts only to what she observes; the robot learns only from what it perceives of her reactions, and reflects at the end of each day. Robots: `full`, `no_memory`, `no_reflection` (episodes only) and `random` (a uniform choice among the available actions). Runs are made by `python -m robochar.experiments.adaptation` (docs/adaptation.md); this notebook only reads their folders.
#
# A turn counts as helpful when her reaction shows it: her visible cues and her words, read by the rule reaction reader (`robochar/experiments/judging/reaction_judge.py`), whose agreement with hand labels is reported in docs/reactions.md. Her hidden valence change is kept beside it in each run's summary (`*_state_better`); no one in the room sees it.
#
# The curves are means over seeds with 95 % Student-t intervals (no interval with one seed); the dotted line is the day her preference changes.

# %% tags=["parameters"]
# Parameters (papermill injects its own values after this cell)
runs_dir = "runs/adaptation"   # the adaptation run folders to read (figures are made from these only)
out_dir = "figures"            # where the figure's .png / .pdf go
figure_name = "fig_adaptation" # its file name (fig_adaptation: the structure runs; fig_adaptation_local: the model's)

# %%
import os
os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("ANONYMIZED_TELEMETRY", "False")

# %matplotlib inline
import pandas as pd
from IPython.display import Image, display

from robochar.experiments.results import adaptation_figure as AF
from robochar.experiments.results import figures as F
from robochar.experiments.running.run import resolve_path

runs = AF.adaptation_runs(resolve_path(runs_dir))
if not runs:
    raise FileNotFoundError(f"no finished adaptation runs under {resolve_path(runs_dir)}; run "
                            "python -m robochar.experiments.adaptation first")
print(len(runs), "runs:", ", ".join(r["config"]["run_id"] for r in runs))

# %%
files = AF.adaptation_figure(runs_dir, out_dir, name=figure_name)
F.record_figure(resolve_path(out_dir), figure_name, runs, "notebooks/07_adaptation.ipynb",
                "Adaptation over a simulated month: helpful share of turns and precision of the robot's live beliefs "
                "about her, per day, per robot; mean over seeds, 95 % t interval.", files)
display(Image(filename=str(files[0])))

# %% [markdown]
# ## The goals of the issue, on these runs
#
# Full robot's last-week helpful share at least its first week's + 0.25 and above the no-memory robot's with non-overlapping intervals; learned-fact precision at least 0.8; the changed preference followed within 5 days. Each value is (mean, 95 % low, 95 % high) over seeds; `None` where the runs cannot tell (too few seeds or days).

# %%
pd.DataFrame(AF.goals(runs)).T

# %% [markdown]
# ## Per run

# %%
pd.DataFrame([{"run": r["config"]["run_id"], **{k: v for k, v in r["summary"].items()}} for r in runs]).set_index("run")
