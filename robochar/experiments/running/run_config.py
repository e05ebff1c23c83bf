"""The settings of one run: :class:`RunConfig` (every knob, the run id, the run folder and the replay log it names),
the ablations as written (:func:`parse_ablation`, :func:`ablation_name`) and the lead a run takes (:func:`run_lead`,
:func:`recorded_lead`).
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

from robochar import DATA_DIR, PROJECT_ROOT
from robochar.experiments.running import runfolder as rf
from robochar.experiments.running.runfolder import ABLATIONS

DEFAULT_SCENARIO_FILE = "data/scenarios/exam_week.yaml"
RECORDED_DIR = DATA_DIR / "recorded"


def parse_ablation(spec: str | None) -> tuple[str, ...]:
    """``"none"`` / ``""`` -> ``()``; ``"no_emotion+no_memory"`` -> ``("no_memory", "no_emotion")`` (canonical order).

    Raises:
        ValueError: an unknown part (the message lists the allowed ones).
    """
    if spec is None or spec.strip().lower() in ("", "none"):
        return ()
    parts = [p.strip().lower() for p in spec.replace(",", "+").split("+") if p.strip()]
    unknown = [p for p in parts if p not in ABLATIONS]
    if unknown:
        raise ValueError(f"ablation {spec!r}: unknown part(s) {unknown}; allowed: none or any '+'-combination of "
                         f"{', '.join(ABLATIONS)}")
    return tuple(a for a in ABLATIONS if a in parts)


def ablation_name(parts: tuple[str, ...]) -> str:
    """Canonical ablation string (``"none"`` or ``"no_memory+no_emotion"``)."""
    return "+".join(parts) if parts else "none"


def check_lead_field(owner: str, lead: Any) -> str:
    """``lead`` if it is one of ``robochar.character.LEADS`` (``llm``, ``structure``, ``auto``).

    Raises:
        ValueError: naming ``owner``'s field ``lead`` and the allowed values.
    """
    from robochar.character import LEADS

    if not isinstance(lead, str) or lead not in LEADS:
        raise ValueError(f"{owner}: field 'lead' must be one of {', '.join(LEADS)}; got {lead!r}")
    return lead


def resolve_path(path: str | Path) -> Path:
    """A path as given if it exists (absolute or relative to the cwd), else relative to the project root."""
    p = Path(path).expanduser()
    if p.is_absolute() or p.exists():
        return p.resolve()
    return (PROJECT_ROOT / p).resolve()


@dataclass
class RunConfig:
    """Every knob of one run (the notebook's parameters cell mirrors it).

    Attributes:
        robot: Personality name (``adam``, ``bella``, ``caleb``) or a profile YAML file.
        ablation: ``none`` or a ``+``-combination of ``no_memory``, ``no_emotion``, ``no_personality``.
        backend: LLM backend (``local``, ``openai``, ``ollama``, ``scripted``, ``replay``).
        model: Model name / GGUF path for the backend (``None``: its default).
        base_url: Server address for ``openai``/``ollama``.
        temperature: Sampling temperature (``None``: the LLM layer's default).
        seed: The run's seed (LLM sampling, the character's RNG, the arm).
        scenario_file: The scenario file (relative paths: cwd, then project root).
        scenarios: Scenario ids to play (``[]``: all, in file order).
        arm: Execute each action on the MuJoCo arm.
        runs_dir: Parent folder of run folders.
        run_dir: Explicit run folder (``None``: ``runs_dir/<run id>``).
        replay_log: Call log for ``backend="replay"`` (``None``: ``data/recorded/<recorded run id>/llm_calls.jsonl``).
        recorded_backend: The backend whose recorded run a replay reproduces (names the default replay log).
        scripted_replies: Replies of the ``scripted`` backend, in order (tests).
        max_repairs: LLM output repairs before a typed error.
        judge_embeddings: Use the embedding margin in the intended-meaning judgement.
        n_threads: CPU threads of the local model (``None``: the LLM layer's default, 2). A reply does not depend
            on it (llama.cpp splits a matrix product by rows; measured bit-identical logits at 1 and 2 threads), so
            it is not part of the run id; the sweep gives each of its parallel runs a share of the cores.
        lead: Who leads the turn (``robochar.character.CharacterConfig.lead``): ``llm`` (every action the scene
            allows is offered, grounding is advice, the LLM writes the speech), ``structure`` (grounding's offers,
            the speech generator writes the speech) or ``auto`` (``ROBOCHAR_LEAD`` if set, else ``llm`` for
            ``openai``/``ollama`` and ``structure`` for ``local``/``scripted``/``replay``; a replay takes the lead
            its recorded run's ``config.json`` names, so it reproduces that run). ``config.json`` records the lead
            that ran (``lead``) and this value (``lead_requested``); a lead other than ``auto`` suffixes the run id
            with ``-lead_<lead>``.
    """

    robot: str = "caleb"
    ablation: str = "none"
    backend: str = "local"
    model: str | None = None
    base_url: str | None = None
    temperature: float | None = None
    seed: int = 0
    scenario_file: str = DEFAULT_SCENARIO_FILE
    scenarios: list[str] = field(default_factory=list)
    arm: bool = True
    runs_dir: str = "runs"
    run_dir: str | None = None
    replay_log: str | None = None
    recorded_backend: str = "local"
    scripted_replies: list[str] = field(default_factory=list)
    max_repairs: int = 2
    judge_embeddings: bool = True
    n_threads: int | None = None
    lead: str = "auto"

    def __post_init__(self) -> None:
        check_lead_field("RunConfig", self.lead)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> "RunConfig":
        """From a dict (e.g. notebook parameters); unknown keys raise naming the allowed ones."""
        names = {f.name for f in fields(cls)}
        unknown = set(data) - names
        if unknown:
            raise ValueError(f"unknown run settings {sorted(unknown)}; allowed: {sorted(names)}")
        data = {k: (v if v != "" else None) if k in ("model", "base_url", "run_dir", "replay_log") else v
                for k, v in data.items()}
        return cls(**data)

    def robot_slug(self) -> str:
        p = Path(self.robot)
        return p.stem.lower() if p.suffix in (".yaml", ".yml") else self.robot.strip().lower()

    def run_id(self, backend: str | None = None) -> str:
        """``<scenario file>-<robot>-<ablation>-<backend>-s<seed>[-<scenario ids>][-lead_<lead>]``, stable across
        machines (no lead suffix for ``auto``)."""
        backend = backend or self.backend
        parts = [Path(self.scenario_file).stem, self.robot_slug(), ablation_name(parse_ablation(self.ablation)),
                 backend + (f"_{Path(self.model).stem}" if self.model and backend not in ("local", "replay") else ""),
                 f"s{self.seed}"]
        if self.scenarios:
            parts.append("_".join(self.scenarios))
        if self.lead != "auto":
            parts.append(f"lead_{self.lead}")
        return "-".join(p.replace("/", "_").replace(":", "_") for p in parts)

    def resolved_run_dir(self) -> Path:
        return resolve_path(self.run_dir) if self.run_dir else resolve_path(self.runs_dir) / self.run_id()

    def resolved_replay_log(self) -> Path:
        if self.replay_log:
            return resolve_path(self.replay_log)
        return RECORDED_DIR / self.run_id(self.recorded_backend) / rf.CALLS_FILE

    def recorded_lead(self) -> str | None:
        """For ``backend="replay"``: the lead (``llm`` or ``structure``) the recorded run's ``config.json`` (next to
        its call log) says ran; ``None`` for other backends, or when that file is missing or names none (a run
        recorded before the lead was recorded)."""
        return recorded_lead(self.resolved_replay_log()) if self.backend == "replay" else None


def recorded_lead(calls_log: str | Path) -> str | None:
    """The lead (``llm`` or ``structure``) the ``config.json`` next to a recorded call log says ran; ``None`` when
    there is none, or it names no lead (a run recorded before the lead was recorded)."""
    path = Path(calls_log).parent / rf.CONFIG_FILE
    try:
        lead = json.loads(path.read_text(encoding="utf-8")).get("lead")
    except (OSError, ValueError, AttributeError):
        return None
    return lead if lead in ("llm", "structure") else None


def run_lead(requested: str, backend: str, replay_log: str | Path | None = None) -> tuple[str, dict[str, Any]]:
    """The lead a run gives its ``CharacterConfig`` and what its ``config.json`` records of it.

    Args:
        requested: The run's ``lead`` setting (``llm``, ``structure``, ``auto``).
        backend: The LLM's backend (``StructuredLLM.backend``), which ``auto`` resolves by.
        replay_log: A replay's call log: with ``auto`` the lead its recorded run's ``config.json`` names is used.

    Returns:
        ``(lead, {"lead": the lead that runs, "lead_requested": requested, "lead_from": "config" | "recorded run" |
        "ROBOCHAR_LEAD" | "backend"})``.

    Raises:
        ValueError: a bad ``requested`` or ``ROBOCHAR_LEAD`` (names it and the allowed values).
    """
    from robochar.character import resolve_lead

    from_record = recorded_lead(replay_log) if requested == "auto" and replay_log is not None else None
    lead = from_record or requested
    env = os.environ.get("ROBOCHAR_LEAD", "").strip()
    source = ("config" if requested != "auto" else "recorded run" if from_record else
              "ROBOCHAR_LEAD" if env not in ("", "auto") else "backend")
    return lead, {"lead": resolve_lead(lead, backend), "lead_requested": requested, "lead_from": source}
