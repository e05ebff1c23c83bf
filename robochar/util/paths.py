"""Paths of notebooks and runs, resolved against the project root whatever the working directory.

JupyterLab starts kernels in ``notebooks/``, papermill in whatever ``--cwd`` says; a notebook's ``out_dir = "runs"``
must mean the project's ``runs/`` in both cases.
"""

from __future__ import annotations

from pathlib import Path

from robochar import PROJECT_ROOT


def project_path(path: str | Path) -> Path:
    """``path`` if absolute (``~`` expanded), else ``PROJECT_ROOT / path``; resolved.

    Raises:
        ValueError: An empty path.
    """
    if path is None or str(path).strip() == "":
        raise ValueError("project_path: give a path (absolute, or relative to the project root)")
    p = Path(path).expanduser()
    return (p if p.is_absolute() else PROJECT_ROOT / p).resolve()


def shown(path: str | Path) -> str:
    """A path for messages: relative to the project root when inside it, else absolute."""
    p = Path(path).resolve()
    try:
        return str(p.relative_to(PROJECT_ROOT))
    except ValueError:
        return str(p)
