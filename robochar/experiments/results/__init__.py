"""Results: the tables, statistics, claims, quoted numbers and every figure, made from run folders only.

Modules: :mod:`.metrics` (one row per run x scenario) and :mod:`.stats` (the sweep's summary), :mod:`.claims` (the
paper's claims against our runs), :mod:`.quoted` (every number the docs quote, regenerated), :mod:`.grounding_eval`
(the grounding's actions against the stories' gold), :mod:`.figures` and :mod:`.figures_metrics` (shared figure
code), :mod:`.fig_components`, :mod:`.fig_overview`, :mod:`.fig_scenarios`, :mod:`.fig_actions` and
:mod:`.adaptation_figure` (one module per figure).

Imports: :mod:`robochar.experiments.world`, :mod:`robochar.experiments.judging` and
:mod:`robochar.experiments.running` (the run folders it reads).
"""

#: Packages of ``robochar.experiments`` this one may import (downward only; checked by ``robochar.tools.layers``).
MAY_IMPORT = ("world", "judging", "running")
