"""Running: one run, its run folder, the sweep's grid of runs (processes or Dask) and the simulated month.

Modules: :mod:`.run` (one run of a story: the robot, the simulated person, the judge, written to a run folder),
:mod:`.run_config` (a run's settings, its ablations and lead), :mod:`.runfolder` (the run folder's files: config,
seed, git SHA, trace, LLM call log, metrics, ``DONE``), :mod:`.run_compare` (two runs' records compared),
:mod:`.grid` (the sweep's grid of runs as papermill executions, on processes or a Dask scheduler, and the figure
notebooks run on them), :mod:`.month` and :mod:`.adaptation_llm` (the simulated month and its LLM).

Imports: :mod:`robochar.experiments.world` and :mod:`robochar.experiments.judging` (a run judges its turns as it
goes). The sweep end to end (grid, summary, figures) is :mod:`robochar.experiments.sweep`, above this package.
"""

#: Packages of ``robochar.experiments`` this one may import (downward only; checked by ``robochar.tools.layers``).
MAY_IMPORT = ("world", "judging")
