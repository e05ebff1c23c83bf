"""The world the robot meets: the scenario files, the simulated person and her words, the month's person and days.

Modules: :mod:`.scenarios` (a story's scenarios, the person's gold, seed memories: loading a scenario file),
:mod:`.scenario_schema` (the scenario file's fields and their validation), :mod:`.keywords` (quotes normalised,
keywords found in a text), :mod:`.human` and :mod:`.human_words` (the simulated person of the exam week and her
reactions), :mod:`.human_state` (her affect model: weights, state, observation, reaction, next state and cues),
:mod:`.reading` (how a careful person reads the robot's speech; the rule judge reads it the same way),
:mod:`.adaptation_person` (the month's person: her reactions and remarks), :mod:`.adaptation_profile` (her hidden
profile and its loading), :mod:`.adaptation_days` (the templates and each day's scenario file),
:mod:`.adaptation_phrasing` (her remarks and cues files and their loading).

Imports: nothing of :mod:`robochar.experiments` outside this package (it is the lowest floor).
"""

#: Packages of ``robochar.experiments`` this one may import (downward only; checked by ``robochar.tools.layers``).
MAY_IMPORT: tuple[str, ...] = ()
