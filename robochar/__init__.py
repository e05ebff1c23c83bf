"""robochar: a robot character with a Big Five personality, appraisal, emotion, memory and a MuJoCo arm.

The package is thin: one module per pipeline stage (see docs/ARCHITECTURE.md). Notebooks in ``notebooks/`` wire the
stages together and show the results.

Where the files are:

- In a checkout, :data:`PROJECT_ROOT` is the repository root and :data:`DATA_DIR` its top-level ``data/``.
- In an installed wheel, the build copied ``data/`` and ``notebooks/`` into the package (``robochar/data``,
  ``robochar/notebooks``, see ``setup.py``); they are found with :mod:`importlib.resources` and
  :data:`PROJECT_ROOT` is the installed package folder, so ``PROJECT_ROOT / "data"`` and
  ``PROJECT_ROOT / "notebooks"`` hold in both cases.
- A user's own data folder (same layout as ``data/``) is one setting: the environment variable
  ``ROBOCHAR_DATA_DIR`` (read at import; the ``robochar --data-dir`` option sets it).
"""

import os
from importlib import resources
from pathlib import Path

__version__ = "0.1.0"

#: Environment variable naming a user's own data folder (the layout of the repository's ``data/``).
ENV_DATA_DIR = "ROBOCHAR_DATA_DIR"


def _package_root() -> Path:
    """The folder holding ``data/`` and ``notebooks/``: the checkout root, else the installed package folder."""
    package = Path(str(resources.files("robochar")))
    if (package / "data").is_dir():  # an installed wheel: the build copied data/ into the package
        return package
    return package.parent  # a checkout (or an editable install of one): data/ is at the repository root


def data_dir() -> Path:
    """The data folder in force: ``$ROBOCHAR_DATA_DIR`` if set, else the packaged or checkout ``data/``.

    Raises:
        NotADirectoryError: ``ROBOCHAR_DATA_DIR`` is set but is not a folder.
    """
    own = os.environ.get(ENV_DATA_DIR, "").strip()
    if own:
        path = Path(own).expanduser().resolve()
        if not path.is_dir():
            raise NotADirectoryError(f"{ENV_DATA_DIR}={own!r} is not a folder; point it at a copy of data/")
        return path
    return PROJECT_ROOT / "data"


#: Repository root in a checkout; the installed package folder in a wheel install (both hold data/, notebooks/).
PROJECT_ROOT = _package_root().resolve()
#: The data folder: personalities, scenarios, the action space, lexicons, seed memories, recorded call logs.
DATA_DIR = data_dir()

from robochar.util import moved as _moved  # noqa: E402  (old import paths of moved modules, with a warning)

_moved.install()
