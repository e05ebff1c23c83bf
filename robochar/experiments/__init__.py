"""The paper's experiments: scenario files, the simulated human, runs, metrics, the sweep and the figures.

Example:
    >>> from robochar.experiments import RunConfig, run_experiment
    >>> run_dir = run_experiment(RunConfig(robot="caleb", ablation="no_memory", scenarios=["IV"]))  # doctest: +SKIP

See docs/experiments.md.
"""

from robochar.experiments.world.human import HumanModelConfig, HumanState, Reaction, SimulatedHuman
from robochar.experiments.judging.judge import JudgeConfig, Judgement, RobotTurn, judge_turn
from robochar.experiments.judging.scores import compute_run_metrics
from robochar.experiments.running.run import ABLATIONS, RunConfig, parse_ablation, run_experiment
from robochar.experiments.running.runfolder import canonical, find_runs, git_info, is_finished, load_run, run_differences
from robochar.experiments.world.scenarios import Scenario, ScenarioFile, ScenarioFileError, load_scenario_file
from robochar.experiments.sweep import PAPER_ROBOTS, SweepConfig, grid, run_sweep

__all__ = [
    "ABLATIONS", "PAPER_ROBOTS", "HumanModelConfig", "HumanState", "JudgeConfig", "Judgement", "Reaction",
    "RobotTurn", "RunConfig", "Scenario", "ScenarioFile", "ScenarioFileError", "SimulatedHuman", "SweepConfig",
    "canonical", "compute_run_metrics", "find_runs", "git_info", "grid", "is_finished", "judge_turn",
    "load_run", "load_scenario_file", "parse_ablation", "run_differences", "run_experiment", "run_sweep",
]
