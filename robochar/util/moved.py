"""Old import paths of modules that moved, kept working for one release with a ``DeprecationWarning``.

``import robochar.clock`` (moved to ``robochar.util.clock``) still works: a finder on ``sys.meta_path`` imports the
new module, warns with both names, and registers the module under the old name too (the same module object, so
``robochar.clock.SimTime is robochar.util.clock.SimTime``). Remove an entry one release after its move.
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import sys
import warnings

#: Old dotted path -> new dotted path (moves of the last release; ``git log --diff-filter=R -- robochar``).
MOVED = {
    "robochar.clock": "robochar.util.clock",
    "robochar.paths": "robochar.util.paths",
    "robochar.yamlio": "robochar.util.yamlio",
    "robochar.grounding": "robochar.actions.grounding",
    "robochar.motion": "robochar.actions.motion",
    "robochar.objects": "robochar.actions.objects",
    "robochar.speech_plan": "robochar.expression.plan",
    "robochar.action_prompt": "robochar.prompts.action",
    "robochar.prompt_parts": "robochar.prompts.parts",
    "robochar.readings": "robochar.prompts.readings",
    "robochar.turn_prompt": "robochar.prompts.turn",
    # robochar.experiments by role (world / judging / running / results)
    "robochar.experiments.scenarios": "robochar.experiments.world.scenarios",
    "robochar.experiments.human_words": "robochar.experiments.world.human_words",
    "robochar.experiments.human": "robochar.experiments.world.human",
    "robochar.experiments.adaptation_person": "robochar.experiments.world.adaptation_person",
    "robochar.experiments.judge": "robochar.experiments.judging.judge",
    "robochar.experiments.judge_text": "robochar.experiments.judging.judge_text",
    "robochar.experiments.calibration": "robochar.experiments.judging.calibration",
    "robochar.experiments.llm_judge": "robochar.experiments.judging.llm_judge",
    "robochar.experiments.reaction_judge": "robochar.experiments.judging.reaction_judge",
    "robochar.experiments.llm_reaction_reader": "robochar.experiments.judging.llm_reaction_reader",
    "robochar.experiments.reaction_agreement": "robochar.experiments.judging.reaction_agreement",
    "robochar.experiments.judge_agreement": "robochar.experiments.judging.judge_agreement",
    "robochar.experiments.agreement_stats": "robochar.experiments.judging.agreement_stats",
    "robochar.experiments.adaptation_metrics": "robochar.experiments.judging.adaptation_metrics",
    "robochar.experiments.runfolder": "robochar.experiments.running.runfolder",
    "robochar.experiments.run": "robochar.experiments.running.run",
    "robochar.experiments.adaptation_llm": "robochar.experiments.running.adaptation_llm",
    "robochar.experiments.metrics": "robochar.experiments.results.metrics",
    "robochar.experiments.stats": "robochar.experiments.results.stats",
    "robochar.experiments.claims": "robochar.experiments.results.claims",
    "robochar.experiments.quoted": "robochar.experiments.results.quoted",
    "robochar.experiments.figures": "robochar.experiments.results.figures",
    "robochar.experiments.figures_metrics": "robochar.experiments.results.figures_metrics",
    "robochar.experiments.fig_actions": "robochar.experiments.results.fig_actions",
    "robochar.experiments.fig_components": "robochar.experiments.results.fig_components",
    "robochar.experiments.fig_overview": "robochar.experiments.results.fig_overview",
    "robochar.experiments.fig_scenarios": "robochar.experiments.results.fig_scenarios",
    "robochar.experiments.adaptation_figure": "robochar.experiments.results.adaptation_figure",
    "robochar.experiments.grounding_eval": "robochar.experiments.results.grounding_eval",
}


class _MovedLoader(importlib.abc.Loader):
    def __init__(self, old: str, new: str) -> None:
        self.old, self.new = old, new

    def create_module(self, spec):
        warnings.warn(f"{self.old} moved to {self.new}; import {self.new} (the old path goes in the next release)",
                      DeprecationWarning, stacklevel=2)
        return importlib.import_module(self.new)

    def exec_module(self, module) -> None:  # the new module is already executed
        return None


class MovedFinder(importlib.abc.MetaPathFinder):
    """Finds the old names of :data:`MOVED` only; every other import goes on to the usual finders."""

    def find_spec(self, fullname, path=None, target=None):
        new = MOVED.get(fullname)
        if new is None:
            return None
        return importlib.machinery.ModuleSpec(fullname, _MovedLoader(fullname, new))


def install() -> None:
    """Put :class:`MovedFinder` on ``sys.meta_path`` once."""
    if not any(isinstance(f, MovedFinder) for f in sys.meta_path):
        sys.meta_path.append(MovedFinder())
