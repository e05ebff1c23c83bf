"""One fidelity run into a run folder: resolved config, seed, git SHA, answers, traces, LLM call log, summaries.

Layout::

    runs/<run id>/
        config.json          FidelityConfig, git info, package versions
        profiles.json        the grid: name, trait levels (names and units), source
        seed, git_sha
        inventory_answers.jsonl   one line per (profile, option order): raw answers
        inventory.json            the inventory summary (robochar.fidelity.run_inventory.summarise) + cost
        llm_calls.jsonl           the LLM call log of the inventory's structured answers (server backends)
        behaviour/<profile>/      one folder per profile: rows, trace, LLM call log, git_sha, DONE
                                  (robochar.fidelity.run_behaviour)
        behaviour_rows.jsonl      one line per (profile, situation): the observables, profiles in grid order
        behaviour.json            the recovery summary
        DONE

The behaviour part runs ``workers`` profiles at a time and can be resumed: ``run_fidelity(..., resume=True)`` keeps
what a run folder of the same config already holds (the inventory summary, finished profiles).
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict
from pathlib import Path

from robochar.experiments.running.runfolder import DONE_MARKER, clear_run_dir, git_info, package_versions, write_json
# FidelityConfig, make_llm and turn_seconds are imported from here by the notebook, benchmarks and tests
from robochar.fidelity.config import STRUCTURE_BACKEND, FidelityConfig, make_llm
from robochar.fidelity.run_behaviour import run_profiles, turn_seconds

def check_resumable(config: FidelityConfig, run_dir: str | Path) -> None:
    """Raise ``ValueError`` unless ``run_dir`` holds a fidelity run of exactly ``config`` (naming what differs)."""
    path = Path(run_dir) / "config.json"
    if not path.exists():
        raise ValueError(f"cannot resume {run_dir}: it has no config.json (start it with resume=False)")
    stored = json.loads(path.read_text(encoding="utf-8")).get("config", {})
    wanted = asdict(config)
    differ = sorted(k for k in set(stored) | set(wanted) if stored.get(k) != wanted.get(k))
    if differ:
        details = ", ".join(f"{k}: stored {stored.get(k)!r}, given {wanted.get(k)!r}" for k in differ)
        raise ValueError(f"cannot resume {run_dir}: its config differs ({details})")


def run_fidelity(config: FidelityConfig, run_dir: str | Path, *, workers: int = 1, resume: bool = False,
                 progress=None) -> dict:
    """Run the configured measurements into ``run_dir`` and return both summaries.

    Args:
        config: What to measure.
        run_dir: The run folder; cleared first unless ``resume``.
        workers: Behaviour profiles run at once, each in its own process with an equal share of the cores' llama.cpp
            threads (the profiles' turns are the same whatever the count).
        resume: Continue a run folder of the same ``config``: keep its inventory summary and finished profiles.
        progress: Optional ``(profile name, finished, total) -> None`` called as behaviour profiles finish.

    Returns:
        ``{"config": ..., "inventory": summary, "behaviour": summary}`` (the measured parts).

    Raises:
        ValueError: ``resume`` on a folder without a run of ``config`` (the differing fields are named).
    """
    from robochar.fidelity.behaviour import load_situations, recovery
    from robochar.fidelity.inventory import load_inventory, quick_subset
    from robochar.fidelity.profiles import profile_grid
    from robochar.fidelity.run_inventory import administer, summarise
    from robochar.llm import CallLog

    run_dir = Path(run_dir)
    if resume:
        check_resumable(config, run_dir)
        (run_dir / DONE_MARKER).unlink(missing_ok=True)
    else:
        clear_run_dir(run_dir)
        run_dir.mkdir(parents=True, exist_ok=True)
        write_json(run_dir / "config.json", {"config": asdict(config), "git": git_info(),
                                             "packages": package_versions()})
        (run_dir / "seed").write_text(str(config.seed), encoding="utf-8")
        (run_dir / "git_sha").write_text(git_info().get("sha", "unknown"), encoding="utf-8")
    call_log = CallLog(run_dir / "llm_calls.jsonl")
    profiles = profile_grid(config.n_profiles, config.seed)
    write_json(run_dir / "profiles.json", [{"name": p.name, "levels": p.traits.as_labels(), "units": p.traits.as_unit(),
                                            "source": p.source} for p in profiles])
    out: dict = {"config": asdict(config)}
    if config.inventory and config.backend != STRUCTURE_BACKEND and resume and (run_dir / "inventory.json").exists():
        out["inventory"] = json.loads((run_dir / "inventory.json").read_text(encoding="utf-8"))
    elif config.inventory and config.backend != STRUCTURE_BACKEND:
        (run_dir / "inventory_answers.jsonl").unlink(missing_ok=True)  # a resumed, unfinished inventory starts over
        items = load_inventory()
        if config.items_per_trait < 24:
            items = quick_subset(items, config.items_per_trait)
        if config.backend.split(":")[0] == "local":
            from robochar.fidelity.answering import LocalChoiceScorer

            path = config.backend.split(":", 1)[1] if ":" in config.backend else None
            answerer = LocalChoiceScorer(path)
        else:
            from robochar.fidelity.answering import StructuredChoiceAnswerer

            answerer = StructuredChoiceAnswerer(make_llm(config.backend, call_log))
        sheets = administer(answerer, profiles, items, run_dir / "inventory_answers.jsonl")
        summary = summarise(profiles, sheets, items, seed=config.seed, n_boot=config.n_boot)
        st = answerer.stats
        summary["cost"] = {"answers": st.items, "seconds": round(st.seconds, 2),
                           "s_per_item": round(st.seconds_per_item(), 4), "prefix_tokens": st.prefix_tokens,
                           "item_tokens": st.item_tokens, "model": answerer.model_name,
                           "mean_option_mass": (sum(st.option_mass) / len(st.option_mass)
                                                if st.option_mass else None)}
        write_json(run_dir / "inventory.json", summary)
        out["inventory"] = summary
    if config.behaviour:
        situations = load_situations()
        situations = situations[: config.n_situations] if config.n_situations else situations
        start = time.perf_counter()
        rows = run_profiles(config, run_dir, profiles, workers=workers, progress=progress)
        summary = recovery(profiles, rows, seed=config.seed, n_boot=config.n_boot)
        summary["seconds"] = round(time.perf_counter() - start, 2)
        summary["turn_seconds"] = turn_seconds(run_dir, profiles)
        summary["workers"] = workers
        summary["n_situations"] = len(situations)
        write_json(run_dir / "behaviour.json", summary)
        out["behaviour"] = summary
    (run_dir / DONE_MARKER).write_text("", encoding="utf-8")
    return out
