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
# # 01 · Personality generation
#
# The robot's personality is the Big Five on the paper's five-level scale (Low, Medium-low, Medium, Medium-high, High
# → 0, 0.25, 0.5, 0.75, 1) plus a few words of *extra specification*. The paper initialises it in three ways, all run
# here through one `StructuredLLM` (validated, bounded-repair, logged calls):
#
# 1. **traits**: from given trait levels (+ optional words), here a Table I robot's;
# 2. **description**: from a free-text description; the LLM infers the levels (closed choices), trait-marker adjectives
#    in the text fix the traits they mark;
# 3. **random**: levels drawn from a seeded RNG, then described.
#
# Every run writes a run folder (`config.json`, `llm_calls.jsonl`, `profiles/`, `table1_personalities.csv`,
# `metrics.json`); the Table I figure is made from the run folder's CSV. Switch the LLM with `backend`
# (e.g. `"openai:gpt-4o-mini"` with `base_url` for any OpenAI-compatible server, `"ollama:llama3.1"`), or replay a
# recorded run exactly with `backend="replay:<run folder>/llm_calls.jsonl"`.

# %% tags=["parameters"]
# Parameters: papermill injects overrides after this cell.
backend = None  # "local" (embedded SmolLM2-135M), "openai:<model>", "ollama:<model>", "replay:<llm_calls.jsonl>"; None: $ROBOCHAR_LLM or "local"
base_url = None  # OpenAI-compatible or Ollama server address; None: $ROBOCHAR_LLM_BASE_URL
seed = 0  # LLM sampling seed, and the RNG seed of the random mode
temperature = 0.2  # LLM sampling temperature
max_repairs = 2  # re-asks after an invalid reply, then LLMOutputError
modes = ["traits", "description", "random"]  # which of the paper's three ways to run
traits_robot = "Adam"  # traits mode: the Table I robot whose levels and extra specification are used
description_name = "Dora"  # description mode: name of the new character
description_text = "A curious and outgoing companion willing to explore and engage in interactions."
random_name = "Rex"  # random mode: name of the new character
out_dir = "runs"  # run folders go to <out_dir>/<run_id>/ (relative: to the project root, whatever the cwd)
run_id = None  # None: personality-<UTC time>
figures_dir = "figures"  # where table1_from_profiles.{png,csv} are written (relative: to the project root)
quick = False  # short texts (CI and tests): fewer tokens to decode

# %%
# NBVAL_IGNORE_OUTPUT
import json
import subprocess
import time
from datetime import datetime, timezone
from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd

from robochar import PROJECT_ROOT
from robochar.util.paths import project_path, shown

from robochar.llm import CallLog, LLMSettings, StructuredLLM, make_chat_model
from robochar.personality import (
    TRAITS,
    CharacterProfile,
    GenerationConfig,
    available_personalities,
    generate_profile_from_description,
    generate_profile_from_traits,
    generate_random_profile,
    load_personality,
    save_profile,
)

MODES = ("traits", "description", "random")
unknown_modes = sorted(set(modes) - set(MODES))
if unknown_modes:
    raise ValueError(f"modes: unknown {unknown_modes}; allowed: {', '.join(MODES)}")

settings = LLMSettings.from_spec(backend, base_url=base_url, seed=seed, temperature=temperature,
                                 max_repairs=max_repairs)
config = GenerationConfig.short() if quick else GenerationConfig()
run_id = run_id or f"personality-{datetime.now(timezone.utc):%Y%m%d-%H%M%S}"
run_dir = project_path(out_dir) / run_id
run_dir.mkdir(parents=True, exist_ok=True)
try:
    git_sha = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, check=True,
                             cwd=PROJECT_ROOT).stdout.strip()
except (OSError, subprocess.CalledProcessError):
    git_sha = "unknown"

resolved = {"notebook": "01_personality_generation", "run_id": run_id, "git_sha": git_sha, "seed": seed,
            "llm": settings.to_dict(), "generation": config.__dict__, "modes": list(modes),
            "traits_robot": traits_robot, "description_name": description_name,
            "description_text": description_text, "random_name": random_name, "quick": quick}
(run_dir / "config.json").write_text(json.dumps(resolved, indent=2))
llm = StructuredLLM(make_chat_model(settings), call_log=CallLog(run_dir / "llm_calls.jsonl"),
                    max_repairs=settings.max_repairs)
print(f"run folder: {run_dir}\nLLM: {llm.backend} / {llm.model}")

# %% [markdown]
# ## Table I
#
# The three robots of the paper, loaded from `data/personalities/` (the paper's header "Consciousness" is
# conscientiousness). The figure (`table1_from_profiles`; the sweep's runs give `table1_personalities`,
# `notebooks/10_fig_table1.ipynb`) is drawn from the CSV written to the run folder.

# %%
# NBVAL_CHECK_OUTPUT
table1 = pd.DataFrame(
    [{"Robot": p.name, "Extra Specification": ", ".join(p.extra_specification),
      **{trait.capitalize(): level for trait, level in p.traits.as_labels().items()}}
     for p in map(load_personality, available_personalities())]
).set_index("Robot")
table1.to_csv(run_dir / "table1_personalities.csv")
print(table1.to_string())

# %%
# NBVAL_IGNORE_OUTPUT
table = pd.read_csv(run_dir / "table1_personalities.csv", index_col="Robot")
figures = project_path(figures_dir)
figures.mkdir(parents=True, exist_ok=True)
table.to_csv(figures / "table1_from_profiles.csv")

fig, ax = plt.subplots(figsize=(11, 1.5))
ax.axis("off")
grid = ax.table(cellText=table.reset_index().values.tolist(), colLabels=["Robot", *table.columns],
                loc="center", cellLoc="center")
grid.auto_set_font_size(False)
grid.set_fontsize(9)
grid.auto_set_column_width(col=list(range(len(table.columns) + 1)))
grid.scale(1, 1.5)
ax.set_title("Table I: personality traits of the robots", fontsize=10)
fig.savefig(figures / "table1_from_profiles.png", dpi=150, bbox_inches="tight")
print("saved", shown(figures / "table1_from_profiles.png"), "and", shown(figures / "table1_from_profiles.csv"))
plt.show()

# %% [markdown]
# ## The three ways
#
# ### 1 · From trait levels (+ extra specification)

# %%
# NBVAL_IGNORE_OUTPUT
profiles, seconds = {}, {}


def timed(mode, generate):
    """Run one generation, keep its profile and wall time, save it to the run folder."""
    start = time.perf_counter()
    profile = generate()
    seconds[mode] = round(time.perf_counter() - start, 3)
    profiles[mode] = profile
    save_profile(profile, run_dir / "profiles" / f"{mode}_{profile.name.lower()}.yaml")
    print(profile.to_prompt())


if "traits" in modes:
    reference = load_personality(traits_robot)
    timed("traits", lambda: generate_profile_from_traits(llm, reference.name, reference.traits,
                                                         reference.extra_specification, config=config))

# %% [markdown]
# ### 2 · From a free-text description (the LLM infers the levels)

# %%
# NBVAL_IGNORE_OUTPUT
if "description" in modes:
    timed("description", lambda: generate_profile_from_description(llm, description_name, description_text,
                                                                   config=config))

# %% [markdown]
# ### 3 · Random (levels from a seeded RNG, then described)

# %%
# NBVAL_IGNORE_OUTPUT
if "random" in modes:
    timed("random", lambda: generate_random_profile(llm, random_name, seed=seed, config=config))

# %% [markdown]
# ## Generated characters next to Table I (levels on [0, 1])

# %%
# NBVAL_IGNORE_OUTPUT
rows = {f"{p.name} (Table I)": p.traits.as_unit() for p in map(load_personality, available_personalities())}
rows |= {f"{p.name} ({mode})": p.traits.as_unit() for mode, p in profiles.items()}
levels = pd.DataFrame(rows).T[list(TRAITS)]
levels

# %% [markdown]
# ## Metrics

# %%
# NBVAL_IGNORE_OUTPUT
calls = llm.calls
metrics = {
    "run_id": run_id,
    "backend": llm.backend,
    "model": llm.model,
    "modes": list(profiles),
    "profiles_valid": all(CharacterProfile.model_validate(p.model_dump()) == p for p in profiles.values()),
    "traits": {mode: p.traits.as_labels() for mode, p in profiles.items()},
    "extra_specification": {mode: p.extra_specification for mode, p in profiles.items()},
    "seconds_per_mode": seconds,
    "llm_calls": len(calls),
    "repairs": sum(c.attempt > 0 for c in calls),
    "failed_calls": sum(not c.ok for c in calls),
    "prompt_tokens": sum(c.prompt_tokens for c in calls),
    "completion_tokens": sum(c.completion_tokens for c in calls),
    "llm_seconds": round(sum(c.latency_s for c in calls), 3),
    "table1_rows": len(table1),
}
(run_dir / "metrics.json").write_text(json.dumps(metrics, indent=2))
print(json.dumps(metrics, indent=2))
print("wrote", ", ".join(sorted(shown(p) for p in run_dir.rglob("*") if p.is_file())))
