"""The lab bench: talk to one robot character live and see why it answers as it does.

:class:`LabSession` is the logic (build a character, run turns, mood history, memory panel, arm and meshcat viewer);
:class:`robochar.lab.app.LabApp` wires ipywidgets to it for ``notebooks/05_talk_to_a_robot.ipynb`` (import it from
``robochar.lab.app``: it needs ipywidgets); :mod:`robochar.lab.view` turns a trace step into what is shown.
"""

from robochar.lab.session import CUSTOM, LAB_BACKENDS, LEVELS, LabConfig, LabSession, build_profile, robot_choices
from robochar.lab.view import TurnView, mood_figure, provenance, turn_view

__all__ = ["CUSTOM", "LAB_BACKENDS", "LEVELS", "LabConfig", "LabSession", "TurnView", "build_profile", "mood_figure",
           "provenance", "robot_choices", "turn_view"]
