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
# # 02 · Interaction: a robot plays the scenario file against the simulated human
#
# One run of the paper's evaluation: the robot (a Table I personality, optionally ablated) meets Ella in the scenarios in order on the simulated clock, reflects at the end of each day, acts every chosen action on the MuJoCo arm, and Ella (a simulated human with a hidden profile) reacts. Everything is written to `runs/<run id>/` (config, seed, git SHA, trace, LLM call log, memory, metrics). The logic is `robochar.experiments.running.run.run_experiment`; this notebook only wires it and shows the results. The sweep (`python -m robochar.experiments`) runs it with papermill.

# %% tags=["parameters"]
# Parameters (papermill injects its own values after this cell)
robot = "caleb"                  # adam | bella | caleb | path/to/profile.yaml
ablation = "none"                # none | no_memory | no_emotion | no_personality | e.g. "no_memory+no_emotion"
backend = "local"                # local (embedded SmolLM2-135M) | openai | ollama | replay
model = ""                       # model name or GGUF path (empty: the backend's default)
base_url = ""                    # OpenAI-compatible or Ollama server address
seed = 0
scenario_file = "data/scenarios/exam_week.yaml"
scenarios = []                   # scenario ids to play (empty: all; tests play one)
arm = True                       # execute each action on the MuJoCo arm
runs_dir = "runs"
run_dir = ""                     # empty: runs_dir/<run id>
replay_log = ""                  # call log for the replay backend (empty: data/recorded/<run id>/llm_calls.jsonl)
recorded_backend = "local"       # the backend whose recorded run a replay reproduces
lead = "auto"                    # who leads the turn: llm | structure | auto ($ROBOCHAR_LEAD, else per backend)
n_threads = 0                    # llama.cpp threads of the local model (0: the LLM layer's default)

# %%
import os
os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("ANONYMIZED_TELEMETRY", "False")

from robochar.experiments import RunConfig, load_run, run_experiment

config = RunConfig(robot=robot, ablation=ablation, backend=backend, model=model or None,
                   base_url=base_url or None, seed=seed, scenario_file=scenario_file,
                   scenarios=list(scenarios), arm=arm, runs_dir=runs_dir, run_dir=run_dir or None,
                   replay_log=replay_log or None, recorded_backend=recorded_backend, lead=lead,
                   n_threads=n_threads or None)
run_path = run_experiment(config)
run = load_run(run_path)
print("run folder:", run_path, "· lead:", run["config"].get("lead"))

# %% [markdown]
# ## The turns: what the robot thought, did and said, and how Ella reacted

# %%
import pandas as pd

pd.set_option("display.max_colwidth", 200)
pd.DataFrame([{
    "scenario": t["scenario_id"], "time": t["label"],
    "Ella": f"[{t['percept']['cues']}] {t['percept']['utterance']}",
    "thought": t["step"].get("thought"),
    "action": t["step"]["action"]["name"], "args": t["step"]["action"].get("args"),
    "speech": t["step"].get("speech"),
    "arm": None if t["arm"] is None else t["arm"]["success"],
    "reaction": f"[{t['human']['cues']}] {t['human']['utterance']}",
    "valence": t["human"]["state"]["valence"], "engagement": t["human"]["state"]["engagement"],
} for t in run["trace"]])

# %% [markdown]
# ## Metrics (also in `metrics.json`)

# %%
import json

from robochar.experiments.results.metrics import scenario_table

print(json.dumps(run["metrics"]["summary"], indent=2))
scenario_table(run["metrics"])
