"""The world the robot meets: the scenario files, the simulated person and her words, the month's person and days.

Modules: :mod:`.scenarios` (a story's scenarios, the person's gold, seed memories), :mod:`.human` and
:mod:`.human_words` (the simulated person of the exam week and her reactions), :mod:`.reading` (how a careful person
reads the robot's speech; the rule judge reads it the same way), :mod:`.adaptation_person` (the month's person: her
hidden profile, remarks and days).

Imports: nothing of :mod:`robochar.experiments` outside this package (it is the lowest floor).
"""

#: Packages of ``robochar.experiments`` this one may import (downward only; checked by ``robochar.tools.layers``).
MAY_IMPORT: tuple[str, ...] = ()
