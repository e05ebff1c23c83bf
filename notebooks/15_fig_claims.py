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
# # The project's own figure · the paper's claims, measured
#
# One row per claim of the paper with the rule fixed in `robochar/experiments/results/claims.py` before the runs: holds / fails / inconclusive (overlapping 95 % intervals), per backend and for the robot as it ran, its LLM-written share and the structure-only reference. Writes `claims.md`, `own_claims` (the project's own figure) and `metrics_summary.md` (every metric with its interval).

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
from IPython.display import Markdown, display

from robochar.experiments.results.claims import claims_markdown, evaluate_claims
from robochar.experiments.judging.judge_agreement import committed_agreement
from robochar.experiments.results.metrics import run_metrics
from robochar.experiments.results.stats import summarise, summary_markdown

# the rule judge's agreement with the hand labels on its held-out part (benchmarks/judge.py)
agreement = committed_agreement()
rows = evaluate_claims(runs, embedder, agreement=agreement)
(out / "claims.md").write_text(claims_markdown(rows, f"{len(runs)} runs: " + ", ".join(
    r["config"]["run_id"] for r in runs), agreement), encoding="utf-8")
fig = FM.claims_figure(rows)
files = F.save(fig, out, "own_claims")
F.record_figure(out, "own_claims", runs, "notebooks/15_fig_claims.ipynb",
                "The paper's claims: A and B with 95 % bootstrap CIs and the verdict by the fixed rule "
                "(table: claims.md; every metric: metrics_summary.md).", files)
plt.show()
(out / "metrics_summary.md").write_text(summary_markdown(summarise(frame), f"Metrics of {len(runs)} runs",
                                                     agreement), encoding="utf-8")
display(Markdown((out / "claims.md").read_text(encoding="utf-8")))
calibration = {sid: c for r in runs for sid, c in run_metrics(r, embedder)["summary"]["calibration"].items()}
print("embedding-margin threshold per scenario (null baseline):", calibration)

# %% [markdown]
# Every figure of the recording that the README and `docs/` quote, computed from these runs (`robochar/experiments/results/quoted.py`; the pages hold the same blocks, updated by `python -m robochar.experiments.results.quoted --write`).

# %%
from robochar.experiments.results import quoted

(out / "quoted.md").write_text(quoted.quoted_markdown(quoted.blocks(runs, embedder, agreement, claim_rows=rows), runs),
                               encoding="utf-8")
