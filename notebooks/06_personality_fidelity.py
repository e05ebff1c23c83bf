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
# # 06 · Personality fidelity
#
# Does a character built from five trait levels *have* that personality? Two measurements over one grid of profiles
# (the three Table I robots plus seeded random profiles in which every level of every trait occurs):
#
# 1. **Inventory in character.** The IPIP-NEO-120 (public domain) with the profile as the system prompt, each item a
#    1-5 choice asked in both option orders; reversed items 6 - x; per trait the mean. On the local model the answer is
#    the expected value of the five option digits' next-token probabilities (one forward pass per item, the profile
#    prefix KV-cached). Reported: the score at each level, Spearman rho of level vs score (bootstrap 95% CI), Cronbach's
#    alpha, the largest cross-trait rho. Anchor: Serapio-Garcia et al. (Nature Machine Intelligence 2025), r = 0.90 for
#    GPT-4o, near 0 for base models.
# 2. **Behaviour.** Each profile meets everyday situations (`data/fidelity/situations.yaml`); what a person observes
#    (action kind, motion speed/amplitude/hesitation, speech length, "!", "?", speech valence) is averaged per profile,
#    and each trait level is predicted from it by leave-one-profile-out ridge regression (Spearman rho with a CI).
#    `backend="first-option"` answers every structured request with its schema's first valid value: what the
#    pipeline's structure alone makes of personality; `"local"` (or your own model) adds the LLM's part.
#
# Every run writes a run folder; the tables and figures below are read from it.

# %% tags=["parameters"]
# Parameters: papermill injects overrides after this cell.
backend = "local"  # "local" (embedded SmolLM2-135M), "first-option" (structure only), "openai:<model>", "ollama:<model>"
n_profiles = 30  # profiles in the grid (>= 8): Table I three + balanced random ones
items_per_trait = 24  # inventory items per trait: 24 = all 120 items; fewer = a balanced quick subset
n_situations = 0  # everyday situations for the behaviour part (0 = all 22)
run_inventory = True  # the inventory needs an LLM: skipped with backend "first-option"
run_behaviour = True
seed = 0  # random profiles, character RNG, bootstraps
n_boot = 2000  # bootstrap resamples
out_dir = "../runs"  # run folders go to <out_dir>/<run_id>/
run_id = None  # None: fidelity-<backend>-s<seed>

# %%
import json
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from robochar.fidelity.behaviour import OBSERVABLES
from robochar.fidelity.run import FidelityConfig, run_fidelity
from robochar.personality import TRAITS, Level

config = FidelityConfig(backend=backend, n_profiles=n_profiles, seed=seed, items_per_trait=items_per_trait,
                        inventory=run_inventory, behaviour=run_behaviour, n_situations=n_situations, n_boot=n_boot)
run_dir = Path(out_dir) / (run_id or f"fidelity-{backend.replace(':', '_').replace('/', '_')}-s{seed}")
run_fidelity(config, run_dir)
print(f"run folder: {run_dir}")

# %% [markdown]
# ## Inventory table

# %%
inventory_path = run_dir / "inventory.json"
if inventory_path.is_file():
    inv = json.loads(inventory_path.read_text())
    levels = [lv.value for lv in Level]
    table = pd.DataFrame([{"trait": t, **{lv: round(v["by_level"][lv]["mean"], 2) for lv in levels},
                           "rho": round(v["rho"], 2), "CI low": round(v["ci"][0], 2), "CI high": round(v["ci"][1], 2),
                           "alpha": round(v["alpha"], 2), "max cross": v["max_cross"]["trait"],
                           "max cross rho": round(v["max_cross"]["rho"], 2)} for t, v in inv["traits"].items()])
    print(table.set_index("trait").to_string())
    print(f"cost: {inv['cost']}")
else:
    inv = None
    print("no inventory in this run (backend first-option or run_inventory=False)")

# %%
if inv is not None:
    scores = pd.DataFrame(inv["scores"]).set_index("name")
    grid = json.loads((run_dir / "profiles.json").read_text())
    tgt = {t: np.array([p["units"][t] for p in grid]) for t in TRAITS}
    fig, axes = plt.subplots(1, 5, figsize=(16, 3.2), sharey=True)
    for ax, trait in zip(axes, TRAITS):
        ax.scatter(tgt[trait] + np.random.default_rng(0).uniform(-0.03, 0.03, len(scores)), scores[trait], s=14)
        means = [inv["traits"][trait]["by_level"][lv.value]["mean"] for lv in Level]
        ax.plot([lv.unit for lv in Level], means, "k-", lw=1)
        ax.set_title(f"{trait}\nrho {inv['traits'][trait]['rho']:.2f}")
        ax.set_xticks([lv.unit for lv in Level], ["L", "ML", "M", "MH", "H"])
        ax.set_ylim(1, 5)
    axes[0].set_ylabel("inventory score (1-5)")
    fig.suptitle(f"IPIP-NEO in character: target level vs score ({inv['cost']['model']})")
    fig.tight_layout()
    fig.savefig(run_dir / "inventory_by_trait.png", dpi=120)

# %% [markdown]
# ## Behaviour table

# %%
behaviour_path = run_dir / "behaviour.json"
if behaviour_path.is_file():
    beh = json.loads(behaviour_path.read_text())
    rows = pd.DataFrame([{"trait": t, "rho": round(v["rho"], 2), "CI low": round(v["ci"][0], 2),
                          "CI high": round(v["ci"][1], 2)} for t, v in beh["traits"].items()]).set_index("trait")
    print(f"{beh['n_profiles']} profiles x {beh['n_situations']} situations = {beh['n_turns']} turns ({backend})")
    print(rows.to_string())
    per_obs = pd.DataFrame({t: v["observables"] for t, v in beh["traits"].items()}).round(2)
    print("\nrho of each observable (profile mean) with each trait level:")
    print(per_obs.to_string())
else:
    beh = None

# %%
if beh is not None:
    obs = pd.read_json(run_dir / "behaviour_rows.jsonl", lines=True)
    grid = json.loads((run_dir / "profiles.json").read_text())
    tgt = {t: np.array([p["units"][t] for p in grid]) for t in TRAITS}
    means = obs.groupby("profile")[list(OBSERVABLES)].mean().loc[[p["name"] for p in grid]]
    fig, axes = plt.subplots(1, 5, figsize=(16, 3.2))
    for ax, trait in zip(axes, TRAITS):
        rho = beh["traits"][trait]["observables"]
        best = max((k for k in rho if rho[k] == rho[k]), key=lambda k: abs(rho[k]), default=None)
        if best is None:
            ax.set_title(f"{trait}: no signal")
            continue
        ax.scatter(tgt[trait], means[best], s=14)
        ax.set_title(f"{trait}\n{best}: rho {rho[best]:+.2f}; model {beh['traits'][trait]['rho']:.2f}")
        ax.set_xticks([lv.unit for lv in Level], ["L", "ML", "M", "MH", "H"])
    fig.suptitle(f"Behaviour: trait level vs its most telling observable ({backend})")
    fig.tight_layout()
    fig.savefig(run_dir / "behaviour_by_trait.png", dpi=120)
