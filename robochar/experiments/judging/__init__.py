"""Judging: what a run's turns earned, and how far each judge can be trusted.

Modules: :mod:`.judge` (the rule judge of a turn), :mod:`.outcomes` (its outcome rules and settings),
:mod:`.robot_turn` (the turn it reads, its texts' provenance) and :mod:`.judge_text` (its text rules),
:mod:`.calibration` (the null baseline of its embedding margin), :mod:`.llm_judge` (an LLM as judge), :mod:`.scores`
(a run's ``metrics.json`` from its judged turns) and :mod:`.intervals` (the metrics' names and bootstrap intervals),
:mod:`.reaction_judge` and :mod:`.llm_reaction_reader` (reading the person's reaction), :mod:`.adaptation_metrics`
(a month's day: helpful share, facts learned), :mod:`.judge_agreement`, :mod:`.reaction_agreement` and
:mod:`.agreement_stats` (each judge against hand labels: kappa with intervals).

Imports: :mod:`robochar.experiments.world` only (the stories and the person's words the judges read against).
"""

#: Packages of ``robochar.experiments`` this one may import (downward only; checked by ``robochar.tools.layers``).
MAY_IMPORT = ("world",)
