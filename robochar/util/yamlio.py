"""YAML reading through libyaml where PyYAML was built with it: ~10x faster than the pure-Python loader on the
scenario files (exam_week.yaml: 12 vs 130 ms; a run reads it several times), and the same documents
(``tests/test_yamlio.py`` compares both loaders on every YAML file of the project)."""

from __future__ import annotations

from typing import IO, Any

import yaml

#: libyaml's safe loader when available, else PyYAML's own: both build plain Python objects only.
SafeLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def safe_load(stream: str | bytes | IO[Any]) -> Any:
    """``yaml.safe_load`` with :data:`SafeLoader`. Raises ``yaml.YAMLError`` on a malformed document."""
    return yaml.load(stream, Loader=SafeLoader)  # noqa: S506 - a safe loader
