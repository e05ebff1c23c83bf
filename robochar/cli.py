"""The ``robochar`` console command: the paper sweep, one run, the figures.

Examples::

    robochar paper                                   # the paper's sweep (= python -m robochar.experiments)
    robochar paper --backends openai --model qwen2.5 --base-url http://localhost:8000/v1 --no-figures
    robochar run --robot caleb --scenarios IV --no-arm --backend local
    robochar figures --runs-dir runs --out-dir figures
    robochar --data-dir ~/my_data run --robot mybot  # a user's own data folder (layout of data/)

``--data-dir`` sets ``ROBOCHAR_DATA_DIR`` before anything else of robochar is imported (see
:func:`robochar.data_dir`).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

__all__ = ["build_parser", "main"]


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``robochar`` (subcommands ``paper``, ``run``, ``figures``)."""
    parser = argparse.ArgumentParser(prog="robochar", description=__doc__.split("\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    parser.add_argument("--data-dir", default=None, metavar="DIR",
                        help="your own data folder (same layout as data/); default: the packaged data")
    sub = parser.add_subparsers(dest="command", required=True, metavar="{paper,run,figures}")
    sub.add_parser("paper", help="the sweep (robots x ablations x seeds x backends), then the figures; "
                   "options as `python -m robochar.experiments --help`", add_help=False)
    run = sub.add_parser("run", help="one run: a robot plays the scenarios against the simulated person")
    run.add_argument("--robot", default="caleb", help="adam, bella, caleb or a profile YAML file")
    run.add_argument("--ablation", default="none", help="none, no_memory, no_emotion, no_personality or '+'-combos")
    run.add_argument("--backend", default="local", help="local, openai, ollama, replay")
    run.add_argument("--model", default=None, help="model name / GGUF path for the backend")
    run.add_argument("--base-url", default=None, help="OpenAI-compatible or Ollama server address")
    run.add_argument("--seed", type=int, default=0)
    run.add_argument("--scenario-file", default=None, help="scenario YAML (default: the exam week)")
    run.add_argument("--scenarios", nargs="+", default=[], help="scenario ids to play (default: all)")
    run.add_argument("--no-arm", action="store_true", help="do not execute the actions on the MuJoCo arm")
    run.add_argument("--runs-dir", default="runs")
    run.add_argument("--run-dir", default=None, help="explicit run folder (default: <runs-dir>/<run id>)")
    run.add_argument("--replay-log", default=None, help="call log for --backend replay")
    run.add_argument("--lead", choices=("llm", "structure", "auto"), default="auto",
                     help="who leads the turn (default auto: $ROBOCHAR_LEAD, else llm for openai/ollama, structure "
                          "otherwise; a replay takes its recorded run's)")
    figures = sub.add_parser("figures", help="execute the figure notebooks on the finished runs of a folder")
    figures.add_argument("--runs-dir", default="runs")
    figures.add_argument("--out-dir", default="figures")
    figures.add_argument("--kernel", default="robochar", help="Jupyter kernel for papermill")
    figures.add_argument("--execution-timeout", type=float, default=None, metavar="SECONDS",
                         help="papermill's per-cell limit (default: none)")
    figures.add_argument("--workers", type=int, default=0,
                         help="figure notebooks at once (default 0: one per core, at most 4)")
    return parser


def _run(args: argparse.Namespace) -> int:
    from robochar.experiments.running.run import DEFAULT_SCENARIO_FILE, RunConfig, run_experiment

    cfg = RunConfig(robot=args.robot, ablation=args.ablation, backend=args.backend, model=args.model,
                    base_url=args.base_url, seed=args.seed, scenario_file=args.scenario_file or DEFAULT_SCENARIO_FILE,
                    scenarios=list(args.scenarios), arm=not args.no_arm, runs_dir=args.runs_dir, run_dir=args.run_dir,
                    replay_log=args.replay_log, lead=args.lead)
    run_dir = run_experiment(cfg)
    metrics = json.loads((Path(run_dir) / "metrics.json").read_text(encoding="utf-8"))
    print(json.dumps({"run_dir": str(run_dir), "summary": metrics.get("summary")}, indent=2, default=str))
    return 0


def _figures(args: argparse.Namespace) -> int:
    from robochar.experiments.running.run import resolve_path
    from robochar.experiments.running.runfolder import find_runs, write_summary
    from robochar.experiments.sweep import FIGURE_NOTEBOOKS, SweepConfig, auto_workers, run_figure_notebooks

    if args.workers < 0:
        print(f"robochar figures: --workers must be an integer >= 0 (0: one per core), got {args.workers}",
              file=sys.stderr)
        return 2
    runs_dir = resolve_path(args.runs_dir)
    if not find_runs(runs_dir):
        print(f"robochar figures: no finished run under {runs_dir}", file=sys.stderr)
        return 2
    write_summary(runs_dir)
    cfg = SweepConfig(runs_dir=str(runs_dir), out_dir=args.out_dir, kernel=args.kernel,
                      execution_timeout_s=args.execution_timeout, progress=False)
    done = run_figure_notebooks(cfg, args.workers or auto_workers(len(FIGURE_NOTEBOOKS)))
    print(json.dumps({"figures": done}, indent=2))
    return 0


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``robochar`` console script.

    Returns:
        The exit status (0: done; 1: a run of the sweep failed; 2: bad usage or nothing to do).
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser()
    # `paper` takes the sweep's own options: split them off before argparse sees them.
    head, rest = argv, []
    if "paper" in argv:
        index = argv.index("paper")
        head, rest = argv[: index + 1], argv[index + 1:]
    args = parser.parse_args(head)
    if args.data_dir:
        import robochar

        os.environ[robochar.ENV_DATA_DIR] = str(Path(args.data_dir).expanduser().resolve())
        try:
            robochar.DATA_DIR = robochar.data_dir()  # before the stage modules read it (they import it lazily here)
        except NotADirectoryError as err:
            print(f"robochar: --data-dir: {err}", file=sys.stderr)
            return 2
    if args.command == "paper":
        from robochar.experiments.__main__ import main as sweep_main

        return sweep_main(rest)
    if args.command == "run":
        return _run(args)
    return _figures(args)


if __name__ == "__main__":
    sys.exit(main())
