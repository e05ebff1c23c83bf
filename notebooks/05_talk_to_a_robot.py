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
# # 05 · Talk to a robot
#
# Pick a Table I robot (or `custom` and set the five traits), an ablation and an LLM backend, press **Start robot**, then
# type what the person says and their cues (tone, face, gestures) and press **Say**. Each turn shows what perception
# read (emotion, valence, sarcasm and the cue words that made it), the appraisal, the robot's emotion and why, the
# memories retrieved with their scores, the action with its arguments, the thought and the speech, each tagged
# *LLM-written*, *composed* (from structure, when the LLM's text was unusable) or *fallback*. The mood (PAD) plot grows
# turn by turn and the arm performs the action in the meshcat view (*Open Controls → Animations* replays it). The
# **memory** tab lists what the robot remembers, runs the day's reflection, and forgets a memory by id.
#
# The robot starts with exam week's seed memories (`data/memories/exam_week_seed.yaml`). Everything goes to a run
# folder under `runs/lab/` (config with seed and git SHA, trace, LLM call log, memory); paths are resolved against the
# project root whatever the working directory. Run non-interactively (papermill) with the turns in `utterances`.
# The logic is `robochar.lab.LabSession`; the controls are `robochar.lab.app.LabApp`.

# %% tags=["parameters"]
# Parameters (papermill injects its own values after this cell)
robot = "caleb"            # adam | bella | caleb | custom (then the five levels in `traits`)
traits = {"openness": "Medium", "conscientiousness": "Medium", "extraversion": "Medium",
          "agreeableness": "Medium", "neuroticism": "Medium"}  # Low | Medium-low | Medium | Medium-high | High
name = "Robo"              # the custom robot's name
ablation = "none"          # none | no_memory | no_emotion | no_personality | e.g. "no_memory+no_emotion"
backend = "local"          # local (embedded SmolLM2-135M) | openai | ollama | replay | scripted
model = ""                 # model name or GGUF path (empty: the backend's default)
base_url = ""              # OpenAI-compatible or Ollama server address
replay_log = ""            # replay backend: an earlier session's llm_calls.jsonl
scripted_replies = []      # scripted backend: the LLM replies in order (tests)
seed = 0
arm = True                 # perform each action on the MuJoCo arm
meshcat = True             # show the arm in a meshcat view
runs_dir = "runs/lab"      # the session's run folder goes here (relative: to the project root)
run_id = ""                # empty: lab-<robot>-<ablation>-<backend>-s<seed>-<UTC time>
lead = "auto"              # who leads the turn: llm | structure | auto ($ROBOCHAR_LEAD, else per backend)
# Turns played when the notebook runs (papermill, nbval); empty: talk through the controls only. E.g.
# [{"utterance": "That went so well.", "cues": "Looks concerned and speaks in a dry and flat voice."}]
utterances = []
reflect_after = False      # run the day's reflection after those turns
forget_id = ""             # forget this memory id after them

# %%
import os

os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("ANONYMIZED_TELEMETRY", "False")

from robochar.lab import LabConfig
from robochar.lab.app import LabApp

config = LabConfig(robot=robot, traits=dict(traits), name=name, ablation=ablation, backend=backend,
                   model=model or None, base_url=base_url or None, replay_log=replay_log or None,
                   scripted_replies=list(scripted_replies), seed=seed, arm=arm, meshcat=meshcat, runs_dir=runs_dir,
                   run_id=run_id or None, lead=lead)
app = LabApp(config)
session = app.start()
print("run folder:", session.run_dir, "· lead:", session.lead)
app

# %% [markdown]
# ## The turns of `utterances`
#
# The same code path as the **Say** button (`app.say`); each turn also appears in the log above.

# %%
for turn in utterances:
    view = app.say(turn["utterance"], turn.get("cues", ""))
    print(view.text(), end="\n\n")
if reflect_after:
    print("reflection added:", app.reflect())
if forget_id:
    print("forgot:", [r["id"] for r in app.forget(forget_id)])

# %% [markdown]
# ## What the session wrote
#
# The mood plot (saved to the run folder and shown here), the latest arm motion as a standalone meshcat HTML
# file, and `metrics.json` (per turn: emotion, action, provenance of the texts; memory counts).

# %%
from robochar.lab import mood_figure
from robochar.lab.report import write_session_report

mood = mood_figure(session.mood_history) if session.mood_history else None  # shown inline below
written = write_session_report(session, mood)
for what, path in written.items():
    print(f"{what}: {path}")

# %% [markdown]
# When you are done, `app.close()` ends the meshcat server (it is also ended when the kernel shuts down).
