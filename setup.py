"""Build hook: the wheel carries the repository's top-level ``data/`` and ``notebooks/`` inside the package.

The repository layout is fixed (``data/`` and ``notebooks/`` at the root); the build copies them to
``robochar/data`` and ``robochar/notebooks`` in the build tree, where ``robochar.PROJECT_ROOT`` finds them through
``importlib.resources`` wherever the wheel is installed. An editable install reads them from the checkout instead.
Everything else is declared in ``pyproject.toml``.
"""

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

ROOT = Path(__file__).resolve().parent
#: (source folder at the repository root, file patterns that are not carried).
CARRIED = {"data": ("*.pyc", "__pycache__", ".ipynb_checkpoints"), "notebooks": (".ipynb_checkpoints",)}


class BuildWithData(build_py):
    """``build_py`` that also copies the carried folders into ``<build_lib>/robochar/``."""

    def run(self) -> None:
        super().run()
        if getattr(self, "editable_mode", False):
            return
        for folder, ignore in CARRIED.items():
            source = ROOT / folder
            if not source.is_dir():  # building from an sdist that lacks it would make a broken wheel
                raise FileNotFoundError(f"{source} is missing; the wheel must carry it")
            target = Path(self.build_lib) / "robochar" / folder
            shutil.rmtree(target, ignore_errors=True)
            shutil.copytree(source, target, ignore=shutil.ignore_patterns(*ignore))


setup(cmdclass={"build_py": BuildWithData})
