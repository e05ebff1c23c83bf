"""Personality fidelity: the IPIP-NEO-120 answered in character, and trait recovery from observable behaviour.

Prints the inventory table (score per level, Spearman rho of level vs score with a bootstrap 95% CI, Cronbach's
alpha, the largest cross-trait rho), the inventory's cost (s per item answer, KV-cached profile prefix), and the
behaviour table (leave-one-profile-out recovery rho per trait with a CI). Every run writes a run folder.

Anchor: Serapio-Garcia et al. (Nature Machine Intelligence 2025): convergent validity r = 0.90 for GPT-4o, near 0 for
base models.

Usage:
    python benchmarks/personality_fidelity.py [--quick] [--backend local|first-option|openai:MODEL]
        [--profiles 30] [--items-per-trait 24] [--situations 0] [--no-inventory] [--no-behaviour] [--out runs/x]
        [--workers N] [--resume]

``--workers 0`` runs one behaviour profile per core (each with an equal share of the llama.cpp threads);
``--resume`` continues an interrupted run folder of the same settings (finished profiles are kept).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from robochar.experiments.sweep import auto_workers  # noqa: E402
from robochar.fidelity.behaviour import format_recovery  # noqa: E402
from robochar.fidelity.run import FidelityConfig, run_fidelity  # noqa: E402
from robochar.fidelity.run_inventory import ANCHORS, format_table  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="10 profiles, 4 items per trait, 6 situations")
    parser.add_argument("--backend", default="local")
    parser.add_argument("--profiles", type=int, default=None)
    parser.add_argument("--items-per-trait", type=int, default=None)
    parser.add_argument("--situations", type=int, default=None)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--no-inventory", action="store_true")
    parser.add_argument("--no-behaviour", action="store_true")
    parser.add_argument("--out", type=Path, default=None)
    parser.add_argument("--workers", type=int, default=1, help="behaviour profiles at once (0: one per core)")
    parser.add_argument("--resume", action="store_true", help="continue the run folder (same settings)")
    args = parser.parse_args()
    workers = args.workers or auto_workers(args.profiles or 30)
    quick = dict(n_profiles=10, items_per_trait=4, n_situations=6, n_boot=500) if args.quick else {}
    given = dict(n_profiles=args.profiles, items_per_trait=args.items_per_trait, n_situations=args.situations)
    config = FidelityConfig(backend=args.backend, seed=args.seed, inventory=not args.no_inventory,
                            behaviour=not args.no_behaviour,
                            **(quick | {k: v for k, v in given.items() if v is not None}))
    out_dir = args.out or ROOT / "runs" / f"fidelity-{args.backend.replace(':', '_').replace('/', '_')}-s{args.seed}"
    result = run_fidelity(config, out_dir, workers=workers, resume=args.resume,
                          progress=lambda name, done, total: print(f"  profile {name} done ({done}/{total})",
                                                                   flush=True))
    print(f"run folder: {out_dir}")
    if "inventory" in result:
        inv = result["inventory"]
        cost = inv["cost"]
        print(f"\nINVENTORY in character ({cost['model']}): {inv['n_profiles']} profiles x {inv['n_items']} items x 2 "
              f"option orders = {cost['answers']} answers")
        print(format_table(inv))
        rhos = [t["rho"] for t in inv["traits"].values()]
        print(f"mean convergent rho {sum(rhos) / len(rhos):+.2f} (anchors: GPT-4o r = {ANCHORS['GPT-4o convergent r']}, "
              f"base models ~{ANCHORS['base models convergent r']})")
        mass = cost["mean_option_mass"]
        print(f"cost: {cost['s_per_item']:.3f} s per item answer, {cost['seconds']:.0f} s total; prefix tokens "
              f"{cost['prefix_tokens']}, item tokens {cost['item_tokens']}"
              + (f"; mean probability on the five digits {mass:.2f}" if mass is not None else ""))
    if "behaviour" in result:
        beh = result["behaviour"]
        print(f"\nBEHAVIOUR ({args.backend}): {beh['n_profiles']} profiles x {beh['n_situations']} situations = "
              f"{beh['n_turns']} turns, {beh['seconds']:.0f} s this session ({beh['workers']} at a time), "
              f"{beh['turn_seconds']['llm_seconds_per_turn']} LLM s per turn; trait level recovered from observables "
              "(leave-one-profile-out ridge, Spearman rho, bootstrap 95% CI)")
        print(format_recovery(beh))


if __name__ == "__main__":
    main()
