"""robochar: a robot character with a Big Five personality, appraisal, emotion, memory and a MuJoCo arm.

The package is thin: one module per pipeline stage (see docs/ARCHITECTURE.md). Notebooks in ``notebooks/`` wire the
stages together and show the results.
"""

from pathlib import Path

__version__ = "0.1.0"

#: Repository root when running from a checkout (data/ lives there).
PROJECT_ROOT = Path(__file__).resolve().parent.parent
#: The data folder: personalities, scenarios, the action space, seed memories, recorded call logs.
DATA_DIR = PROJECT_ROOT / "data"
