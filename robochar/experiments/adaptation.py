"""Adaptation over a simulated month: the robot learns its person (docs/adaptation.md).

``python -m robochar.experiments.adaptation`` plays, for each person x robot x seed, ``--days`` simulated days of
``--situations-per-day`` situations; ``--figure`` then draws the learning curves. This module is the month's
command line only: what a month plays, which robots there are and what each run folder holds is
:mod:`robochar.experiments.running.month` (whose names are re-exported here); the figure is
:mod:`robochar.experiments.results.adaptation_figure`.
"""

from __future__ import annotations

import argparse
import sys

from robochar.experiments.running import runfolder as rf
from robochar.experiments.running.month import (ADAPTATION_FILE, BACKENDS, ROBOTS, AdaptationConfig, play, play_all,
                                                random_action, run_adaptation)
from robochar.experiments.world.adaptation_person import DEFAULT_TEMPLATES, available_people

__all__ = ["ADAPTATION_FILE", "BACKENDS", "ROBOTS", "AdaptationConfig", "main", "play", "play_all", "random_action",
           "run_adaptation"]


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m robochar.experiments.adaptation", description=__doc__.split("\n")[0])
    p.add_argument("--days", type=int, default=28)
    p.add_argument("--situations-per-day", default="3-4", help="N or A-B (drawn per day by the seed)")
    p.add_argument("--robots", nargs="+", default=list(ROBOTS), choices=ROBOTS)
    p.add_argument("--people", nargs="+", default=None, help=f"profile ids or YAML files (default: all: "
                                                              f"{', '.join(available_people())})")
    p.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    p.add_argument("--quick", action="store_true", help="3 days, 2 situations a day")
    p.add_argument("--runs-dir", default="runs/adaptation")
    p.add_argument("--backend", default="local", choices=[b for b in BACKENDS if b != "scripted"])
    p.add_argument("--model", default=None)
    p.add_argument("--base-url", default=None)
    p.add_argument("--replay-log", default=None)
    p.add_argument("--character", default="adam")
    p.add_argument("--lead", choices=("llm", "structure", "auto"), default="auto",
                   help="who leads the robot's turns: llm (every allowed action offered, grounding as advice, the "
                        "LLM writes the speech), structure (grounding's offers, the speech generator writes it) or "
                        "auto (default: $ROBOCHAR_LEAD if set, else llm for openai/ollama, structure otherwise)")
    p.add_argument("--calls", choices=("all", "needed"), default="all",
                   help="which LLM calls are made: all (default) or needed (with the structure leading: no appraisal "
                        "call, no action call when one action is offered; her words not asked when she makes a "
                        "remark); the run's metrics.json 'cost' holds the calls and LLM seconds per day")
    p.add_argument("--templates", default=str(DEFAULT_TEMPLATES))
    p.add_argument("--remarks", default=None, metavar="PATH",
                   help="her remarks' phrases, a YAML file of the categories disliked, gone_off, liked, rather, want "
                        "(default: data/adaptation/remarks.yaml; e.g. data/adaptation/remarks2.yaml)")
    p.add_argument("--cues", default=None, metavar="PATH",
                   help="her cues' phrasings, a YAML file of the nine cue categories and disengaged_suffix, one drawn "
                        "per turn by the seed (default: none, the nine fixed cues; e.g. data/adaptation/cues2.yaml)")
    p.add_argument("--no-arm", action="store_true", help="do not execute the actions on the MuJoCo arm")
    p.add_argument("--resume", action="store_true", help="skip runs whose folder is finished (DONE)")
    p.add_argument("--workers", type=int, default=1, help="parallel runs on this machine (each local run gets "
                                                          "cores / workers llama.cpp threads)")
    p.add_argument("--dask-address", default=None, help="run on a Dask distributed scheduler at this address")
    p.add_argument("--figure", action="store_true", help="draw figures/fig_adaptation from --runs-dir at the end")
    a = p.parse_args(argv)
    days, per_day = (3, "2") if a.quick else (a.days, a.situations_per_day)
    configs = []
    for person in a.people or available_people():
        for robot in a.robots:
            for seed in a.seeds:
                cfg = AdaptationConfig(person=person, robot=robot, character=a.character, days=days,
                                       situations_per_day=per_day, seed=seed, backend=a.backend, model=a.model,
                                       base_url=a.base_url, templates=a.templates, arm=not a.no_arm,
                                       runs_dir=a.runs_dir, replay_log=a.replay_log, lead=a.lead,
                                       remarks_file=a.remarks, cues_file=a.cues, calls=a.calls)
                if a.resume and rf.is_finished(cfg.resolved_run_dir()):
                    print(f"skip {cfg.resolved_run_dir().name} (finished)")
                    continue
                configs.append(cfg)
    play_all(configs, workers=a.workers, dask_address=a.dask_address)
    if a.figure:
        from robochar.experiments.results.adaptation_figure import adaptation_figure

        print(adaptation_figure(a.runs_dir))
    return 0


if __name__ == "__main__":
    sys.exit(main())
