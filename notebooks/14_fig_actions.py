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
# # Actions chosen per personality, and the paper's Fig. 5 from the runs
#
# The project's own figure (how often each robot chose each action), then Fig. 5 (fig:robot_actions) made from the
# run folders: the actions the robots chose most often, each drawn from the arm states its run recorded
# (`arm_frames.npz`: a few `qpos` per turn, set into the run's own kitchen and rendered, not re-simulated), and beside
# it the paper's three actions (Making Tea, Holding a Flower, Sway and Twirl) rendered on request, not from a run.

# %% tags=["parameters"]
# Parameters (papermill injects its own values after this cell)
runs_dir = "runs"              # the run folders to read (figures are made from these only)
out_dir = "figures"            # where PNG + PDF files and README.md go
scenario_name = "exam_week"    # only runs of this scenario file
top_actions = 4                # Fig. 5 from the runs: this many most chosen actions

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
fig = F.actions_figure(runs)
files = F.save(fig, out, "own_actions")
F.record_figure(out, "own_actions", runs, "notebooks/14_fig_actions.ipynb",
                "How often each robot chose each action (n turns per robot in the labels).", files)
plt.show()

# %% [markdown]
# ## Fig. 5 from the runs
#
# Every run that executed the arm must have its `arm_frames.npz`; a run recorded before frames were kept fails here,
# naming the missing file. A sweep without the arm (`--no-arm`) has nothing to draw: Fig. 5 is skipped.

# %%
from robochar.experiments.results import fig_actions as FA

frame_files = FA.check_frames(runs)
print(f"{len(frame_files)} runs with arm frames")
if frame_files:
    print(FA.summary(runs, top_actions))
    caps = FA.captions(runs, top_actions)
    fig5 = FA.runs_figure(runs, top_actions)
    files = F.save(fig5, out, "fig5_robot_actions")
    F.record_figure(out, "fig5_robot_actions", runs, "notebooks/14_fig_actions.ipynb", caps["fig5_robot_actions"],
                    files)
    plt.show()
else:
    print("no run executed the arm: Fig. 5 is not drawn")

# %% [markdown]
# ## The paper's three actions, rendered on request (not from a run)

# %%
if frame_files:
    from robochar.sim.render import save_fig5

    arm, results = FA.paper_results()
    print({stem: (r.success, round(float(r.times[-1]), 2)) for stem, r in results.items()})
    written = save_fig5(arm, results, out)
    F.record_figure(out, "fig5_paper_actions", [], "notebooks/14_fig_actions.ipynb", caps["fig5_paper_actions"],
                    [written[k] for k in ("fig5_paper_actions", "fig5_paper_actions_pdf", "fig5a_making_tea",
                                          "fig5b_holding_a_flower", "fig5c_sway_and_twirl")])
    from IPython.display import Image, display

    display(Image(filename=str(written["fig5_paper_actions"])))
