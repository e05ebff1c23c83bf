"""``python -m robochar.experiments``: the paper's sweep (five robots x four scenarios), then the figures.

Examples::

    python -m robochar.experiments                                   # the paper's five robots x 3 seeds, embedded model
    python -m robochar.experiments --robots adam bella --ablations none no_memory --seeds 0 1 2
    python -m robochar.experiments --backends replay                 # reproduce data/recorded exactly
    python -m robochar.experiments --backends openai --model gpt-4o-mini --workers 2
    python -m robochar.experiments --lead llm --dry-run              # the LLM leads every run (ids end -lead_llm)
    python -m robochar.experiments --dask tcp://scheduler:8786       # a Dask cluster runs the grid
"""

from __future__ import annotations

import argparse
import json
import os
import sys

from pathlib import Path

from robochar.experiments.running.runfolder import git_info, is_finished
from robochar.experiments.sweep import (DEFAULT_SEEDS, SweepConfig, grid, plan, record_runs, resolve_parallelism,
                                        run_sweep)


#: Values of ``--lead`` (``robochar.character.LEADS``; not imported from there, so ``--help`` stays fast).
LEADS = ("llm", "structure", "auto")


def planned_lead(rc) -> str:
    """The lead a planned run will run with (what its ``config.json`` will record as ``lead``): the recorded run's
    for a replay with ``auto``, else :func:`robochar.character.resolve_lead` for its backend."""
    from robochar.character import resolve_lead

    return resolve_lead((rc.recorded_lead() or "auto") if rc.lead == "auto" else rc.lead, rc.backend)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m robochar.experiments", description=__doc__.split("\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    p.add_argument("--robots", nargs="+", help="robot names or profile files; 'caleb+no_memory' carries an ablation "
                   "(default: adam bella caleb caleb+no_memory caleb+no_emotion)")
    p.add_argument("--ablations", nargs="+", help="ablations crossed with every robot: none, no_memory, no_emotion, "
                   "no_personality, or '+'-combinations")
    p.add_argument("--seeds", nargs="+", type=int, default=list(DEFAULT_SEEDS),
                   help="seeds crossed with the grid (default: 0 1 2; any number)")
    p.add_argument("--backends", nargs="+", default=["local"], help="local, openai, ollama, replay")
    p.add_argument("--model", default=None, help="model name / GGUF path for the backend")
    p.add_argument("--base-url", default=None, help="OpenAI-compatible or Ollama server address")
    p.add_argument("--scenario-file", default=SweepConfig.scenario_file)
    p.add_argument("--scenarios", nargs="+", default=[], help="scenario ids to play (default: all)")
    p.add_argument("--no-arm", action="store_true", help="do not execute the actions on the MuJoCo arm")
    p.add_argument("--runs-dir", default="runs")
    p.add_argument("--replay-log-dir", default=None, help="recorded runs for --backends replay (default data/recorded)")
    p.add_argument("--workers", type=int, default=0, help="parallel runs (ProcessPoolExecutor) on this machine; "
                   "0: one per core, at most 4 (default); local runs share the cores' llama.cpp threads")
    p.add_argument("--lead", choices=LEADS, default="auto",
                   help="who leads the turn: llm (every allowed action offered, grounding as advice, the LLM writes "
                        "the speech), structure (grounding's offers, the speech generator writes it) or auto "
                        "(default: $ROBOCHAR_LEAD if set, else llm for openai/ollama and structure for local/replay; "
                        "a replay takes its recorded run's lead); not auto: run ids end in -lead_<lead>")
    p.add_argument("--threads", type=int, default=None, help="llama.cpp threads of each local run (default: "
                   "2 for runs one at a time, cores / workers in parallel)")
    p.add_argument("--dask", default=None, metavar="ADDRESS", help="Dask distributed scheduler address")
    p.add_argument("--kernel", default="robochar", help="Jupyter kernel for papermill")
    p.add_argument("--out-dir", default="figures", help="where the figure notebooks save figures")
    p.add_argument("--no-figures", action="store_true", help="skip the figure notebooks")
    p.add_argument("--force", action="store_true", help="redo finished runs too")
    p.add_argument("--record-to", default=None, metavar="DIR",
                   help="after the sweep, copy each finished run's call log, trace, config and metrics to DIR/<run id>/ "
                        "(e.g. data/recorded) so --backends replay reproduces it")
    p.add_argument("--execution-timeout", type=float, default=SweepConfig.execution_timeout_s, metavar="SECONDS",
                   help="papermill's per-cell limit for every notebook; 0: none (default %(default)s)")
    p.add_argument("--dry-run", action="store_true", help="print the plan and exit")
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.lead == "auto" and os.environ.get("ROBOCHAR_LEAD", "").strip():
        from robochar.character import resolve_lead

        try:
            resolve_lead("auto", "local")  # a bad ROBOCHAR_LEAD fails here, not in every run
        except ValueError as err:
            print(f"python -m robochar.experiments: {err}", file=sys.stderr)
            return 2
    cfg = SweepConfig(robots=args.robots, ablations=args.ablations, seeds=args.seeds, backends=args.backends,
                      model=args.model, base_url=args.base_url, scenario_file=args.scenario_file,
                      scenarios=args.scenarios, arm=not args.no_arm, runs_dir=args.runs_dir,
                      replay_log_dir=args.replay_log_dir, workers=args.workers, dask_address=args.dask,
                      n_threads=args.threads, lead=args.lead,
                      kernel=args.kernel, figures=not args.no_figures, out_dir=args.out_dir, force=args.force,
                      execution_timeout_s=args.execution_timeout or None)
    if args.dry_run:
        todo, skip = plan(cfg)
        resolved = resolve_parallelism(cfg, todo)
        threads = sorted({rc.n_threads for rc in todo if rc.backend == "local"} - {None}) or ["default"]
        print(f"workers {resolved.workers}, llama.cpp threads per local run {', '.join(map(str, threads))}")
        print(f"lead {cfg.lead}" + (f" (ROBOCHAR_LEAD={os.environ['ROBOCHAR_LEAD']})"
                                    if cfg.lead == "auto" and os.environ.get("ROBOCHAR_LEAD") else ""))
        for rc in grid(cfg):
            print(("skip " if rc in skip else "run  ") + rc.run_dir + f"  (lead {planned_lead(rc)})")
        return 0
    if args.record_to and git_info().get("dirty") is not False:
        print("python -m robochar.experiments: --record-to needs a clean commit (the work tree has uncommitted "
              "changes, or is not a git checkout): commit first, so every recorded run names the code it ran",
              file=sys.stderr)
        return 2
    result = run_sweep(cfg)
    if args.record_to:
        finished = [rc for rc in grid(cfg) if is_finished(Path(rc.run_dir))]
        try:
            result["recorded"] = [str(p) for p in record_runs(finished, args.record_to, require_clean=True)]
        except ValueError as err:
            print(f"python -m robochar.experiments: {err}", file=sys.stderr)
            return 2
    print(json.dumps(result, indent=2))
    return 1 if result["failed"] else 0


if __name__ == "__main__":
    sys.exit(main())
