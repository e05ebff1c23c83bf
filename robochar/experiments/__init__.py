"""The paper's experiments: scenario files, the simulated human, runs, metrics, the sweep and the figures.

Example:
    >>> from robochar.experiments import RunConfig, run_experiment
    >>> run_dir = run_experiment(RunConfig(robot="caleb", ablation="no_memory", scenarios=["IV"]))  # doctest: +SKIP

See docs/experiments.md.
"""

from robochar.experiments.human import HumanModelConfig, HumanState, Reaction, SimulatedHuman
from robochar.experiments.metrics import JudgeConfig, Judgement, RobotTurn, compute_run_metrics, judge_turn
from robochar.experiments.run import ABLATIONS, RunConfig, parse_ablation, run_experiment
from robochar.experiments.runfolder import canonical, find_runs, git_info, is_finished, load_run, run_differences
from robochar.experiments.scenarios import Scenario, ScenarioFile, ScenarioFileError, load_scenario_file
from robochar.experiments.sweep import PAPER_ROBOTS, SweepConfig, grid, run_sweep

__all__ = [
    "ABLATIONS", "PAPER_ROBOTS", "HumanModelConfig", "HumanState", "JudgeConfig", "Judgement", "Reaction",
    "RobotTurn", "RunConfig", "Scenario", "ScenarioFile", "ScenarioFileError", "SimulatedHuman", "SweepConfig",
    "canonical", "compute_run_metrics", "find_runs", "git_info", "grid", "is_finished", "judge_turn",
    "load_run", "load_scenario_file", "parse_ablation", "run_differences", "run_experiment", "run_sweep",
]
