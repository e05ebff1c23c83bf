"""Scenario files: the story, the simulated human's hidden profile, and the turns to play, with gold labels.

A scenario file (YAML, format in ``data/scenarios/README.md``) is loaded and validated by :func:`load_scenario_file`.
Every problem is a :class:`ScenarioFileError` whose message names the file, the scenario (by id) and the field, and
lists the allowed values where the field has a closed set (objects and actions come from ``data/action_space.yaml``).
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Callable

import yaml
from pydantic import ValidationError

from robochar import DATA_DIR
from robochar.util import yamlio
from robochar.experiments.world.keywords import find_keywords, keyword_pattern, normalise_text
from robochar.experiments.world.scenario_schema import (RESERVED_NAMES, SUPPORTED_VERSIONS, ActionRef, Gold,
                                                        HumanProfile, NeededFact, ReferenceAnswer, Scenario,
                                                        ScenarioFile, ScenarioHumanNeeds, SeedMemory, TimeSpec)

# The schema lives in .scenario_schema and the text helpers in .keywords; their names stay importable from here.
__all__ = ["DEFAULT_ACTION_SPACE", "RESERVED_NAMES", "SUPPORTED_VERSIONS", "ActionRef", "Gold", "HumanProfile",
           "NeededFact", "ReferenceAnswer", "Scenario", "ScenarioFile", "ScenarioFileError", "ScenarioHumanNeeds",
           "SeedMemory", "TimeSpec", "find_keywords", "keyword_pattern", "load_scenario_file", "normalise_text",
           "read_mapping"]

DEFAULT_ACTION_SPACE = DATA_DIR / "action_space.yaml"


class ScenarioFileError(ValueError):
    """A scenario file is unreadable or invalid; the message names file, scenario and field."""


@lru_cache(maxsize=8)
def _action_space(path: str) -> dict:
    return yamlio.safe_load(Path(path).read_text(encoding="utf-8"))


def read_mapping(path: Path, error: type[ValueError], what: str, fields: str,
                 available: Callable[[], str] = lambda: "") -> dict:
    """The YAML mapping in ``path``; ``error`` names the file if it is missing (``what`` not found, then
    ``available()``), not YAML, or not a mapping (then ``fields``, the mapping's fields)."""
    if not path.is_file():
        raise error(f"{path}: {what} not found{available()}")
    try:
        raw = yamlio.safe_load(path.read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        raise error(f"{path}: not valid YAML: {exc}") from exc
    if not isinstance(raw, dict):
        raise error(f"{path}: top level must be a mapping{fields}")
    return raw


def _format_errors(path: Path, raw: dict, err: ValidationError) -> str:
    lines = []
    scenarios = raw.get("scenarios") if isinstance(raw, dict) else None
    for e in err.errors():
        loc = list(e["loc"])
        where = ""
        if len(loc) >= 2 and loc[0] == "scenarios" and isinstance(loc[1], int):
            sid = None
            if isinstance(scenarios, list) and loc[1] < len(scenarios) and isinstance(scenarios[loc[1]], dict):
                sid = scenarios[loc[1]].get("id")
            where = f"scenario {sid!r}" if sid is not None else f"scenario #{loc[1] + 1} (no id)"
            loc = loc[2:]
        field = ".".join(str(p) if not isinstance(p, int) else f"[{p}]" for p in loc).replace(".[", "[") or "(file)"
        msg = e["msg"].removeprefix("Value error, ")
        if e["type"] == "missing":
            msg = "missing required field"
        elif e["type"] == "extra_forbidden":
            msg = "unknown field (check the spelling; see data/scenarios/README.md for the allowed fields)"
        lines.append(f"{path}: {where + ': ' if where else ''}field {field!r}: {msg}")
    return "invalid scenario file:\n  " + "\n  ".join(lines)


def load_scenario_file(path: str | Path, action_space: str | Path = DEFAULT_ACTION_SPACE) -> ScenarioFile:
    """Load and validate a scenario file.

    Args:
        path: The YAML file.
        action_space: The action space whose object and action names the file may use.

    Returns:
        The validated :class:`ScenarioFile` (texts normalised, ``path`` set).

    Raises:
        ScenarioFileError: unreadable YAML, a missing or unknown field, an unknown object or action, a duplicate id,
            scenarios out of time order, or a seed memory file that does not exist; the message names the file, the
            scenario and the field.
    """
    path = Path(path).resolve()
    raw = read_mapping(path, ScenarioFileError, "scenario file",
                       " with fields version, name, background, scene_objects, human, scenarios")
    space = _action_space(str(Path(action_space).resolve()))
    story = raw.get("objects") if isinstance(raw.get("objects"), dict) else {}
    context = {"objects": frozenset(space["objects"]) | frozenset(map(str, story)), "actions": frozenset(space["actions"]),
               "builtin_objects": space["objects"], "argument_types": space["argument_types"]}
    try:
        sf = ScenarioFile.model_validate({**raw, "path": path}, context=context)
    except ValidationError as exc:
        raise ScenarioFileError(_format_errors(path, raw, exc)) from None
    seed = sf.seed_memory_path()
    if seed is not None and not seed.is_file():
        raise ScenarioFileError(f"{path}: field 'seed_memories': file {seed} does not exist (paths are relative to "
                                f"the scenario file)")
    return sf
