"""One experiment run: a robot (with ablations) plays a scenario file against the simulated human.

``run_experiment(RunConfig(...))`` plays the scenarios in order on the simulated clock, reflects at the end of each
simulated day, executes every chosen action on the MuJoCo arm (``arm=True``; a few of its simulated states per turn are kept in
``arm_frames.npz`` to draw the paper's Fig. 5 from, :mod:`robochar.sim.frames`), lets the simulated person react to what
she observed (speech, action, objects, whether the arm managed it), lets the robot perceive her reaction (her words
and cues only; her hidden state never reaches it), judges the turn and the structure-only reference turn, and writes a
run folder (:mod:`robochar.experiments.running.runfolder`).
``notebooks/02_interaction.ipynb`` only wires this function; the sweep runs that notebook with papermill.

The run's settings (:class:`RunConfig`, the ablations, the lead) are :mod:`.run_config`; they stay importable from
here.
"""

from __future__ import annotations

import hashlib
import inspect
import json
import time
from dataclasses import asdict
from pathlib import Path
from typing import Any

import yaml

from robochar.util.clock import SimTime
from robochar.experiments.running import runfolder as rf
from robochar.experiments.running.run_config import (DEFAULT_SCENARIO_FILE, RECORDED_DIR, RunConfig, ablation_name,
                                                     check_lead_field, parse_ablation, recorded_lead, resolve_path,
                                                     run_lead)
from robochar.experiments.running.runfolder import ABLATIONS
from robochar.experiments.world.human import HumanModelConfig, Observation, SimulatedHuman
from robochar.experiments.judging.judge import JudgeConfig, RobotTurn, judge_turn
from robochar.experiments.judging.scores import compute_run_metrics
from robochar.experiments.world.scenarios import ScenarioFile, load_scenario_file

END_OF_DAY_HOUR = 23.0  # reflection time of a simulated day


def load_profile(robot: str) -> Any:
    """A character profile by name (``data/personalities/<name>.yaml``) or from a profile YAML file."""
    from robochar.personality import load_personality

    p = Path(robot)
    if p.suffix in (".yaml", ".yml"):
        path = resolve_path(p)
        if not path.is_file():
            raise FileNotFoundError(f"robot profile file {path} not found")
        return load_personality(str(path))
    return load_personality(robot)


def _profile_dict(profile: Any) -> Any:
    return profile.model_dump(mode="json")


def _make_llm(cfg: RunConfig, run_dir: Path, chat: Any = None) -> Any:
    from robochar.llm import CallLog, StructuredLLM, make_chat_model

    if chat is not None:
        return StructuredLLM(chat, call_log=CallLog(run_dir / rf.CALLS_FILE), max_repairs=cfg.max_repairs)
    overrides: dict[str, Any] = {"seed": cfg.seed, "model": cfg.model, "base_url": cfg.base_url,
                                 "temperature": cfg.temperature, "n_threads": cfg.n_threads}
    if cfg.backend == "replay":
        log = cfg.resolved_replay_log()
        if not log.is_file():
            raise FileNotFoundError(f"replay log {log} not found; record a run first or pass replay_log=")
        chat = make_chat_model("replay", log_path=log)
    elif cfg.backend == "scripted":
        chat = make_chat_model("scripted", replies=list(cfg.scripted_replies))
    else:
        chat = make_chat_model(cfg.backend, **overrides)
    return StructuredLLM(chat, call_log=CallLog(run_dir / rf.CALLS_FILE), max_repairs=cfg.max_repairs)


def _seed_memories(sfile: ScenarioFile, run_dir: Path) -> Path | None:
    """The seed memory file to load (inline memories are written to the run folder in the file format)."""
    if sfile.seed_memories is None:
        return None
    path = sfile.seed_memory_path()
    if path is not None:
        return path
    out = run_dir / "seed_memories.yaml"
    out.write_text(yaml.safe_dump({"memories": [m.model_dump() for m in sfile.seed_memories]}, sort_keys=False,
                                  allow_unicode=True), encoding="utf-8")
    return out


def arm_summary(result: Any) -> dict[str, Any]:
    """The arm's :meth:`SkillResult.summary` (outcome, simulated duration, metrics), JSON-safe."""
    return json.loads(json.dumps(result.summary(), default=float))


def calls_dicts(records: list[Any]) -> list[dict[str, Any]]:
    keys = ("stage", "backend", "model", "request_hash", "attempt", "ok", "prompt_tokens", "completion_tokens",
            "latency_s")
    return [{k: (r.ok if k == "ok" else getattr(r, k, None)) for k in keys} for r in records]


def robot_turn(step: dict[str, Any], structure_only: bool = False) -> RobotTurn:
    """The judge's view of a trace step (``RobotTurn.from_trace``); ``structure_only`` the structure-only reference
    turn (same action, the texts of ``step["structure_only"]``). Builds it locally if the judge's ``from_trace``
    does not take ``structure_only`` yet."""
    if "structure_only" in inspect.signature(RobotTurn.from_trace).parameters:
        return RobotTurn.from_trace(step, structure_only=structure_only)
    if not structure_only:
        return RobotTurn.from_trace(step)
    so = step.get("structure_only") or {}
    return RobotTurn.from_trace({**step, "speech": so.get("speech", ""), "thought": so.get("thought", ""),
                                 "appraisal": {**(step.get("appraisal") or {}),
                                               "intended_meaning": so.get("intended_meaning", "")}})


def run_experiment(config: RunConfig | dict[str, Any], chat: Any = None) -> Path:
    """Play one run and write its run folder.

    Args:
        config: A :class:`RunConfig` or a dict of its fields.
        chat: Optional LangChain chat model used instead of the one ``config.backend`` names (any
            ``BaseChatModel``; the call log records its type as the backend).

    Returns:
        The run folder (``metrics.json`` and ``DONE`` written).

    Raises:
        ScenarioFileError: invalid scenario file. ValueError: unknown robot, ablation, backend or scenario id.
        robochar.llm.LLMOutputError: an LLM reply failed validation after the bounded repairs.
    """
    cfg = RunConfig.from_dict(config) if isinstance(config, dict) else config
    ablation = parse_ablation(cfg.ablation)
    sfile = load_scenario_file(resolve_path(cfg.scenario_file))
    scenarios = sfile.select(cfg.scenarios)
    profile = load_profile(cfg.robot)

    run_dir = cfg.resolved_run_dir()
    git = rf.start_run_dir(run_dir, cfg.seed)
    started = time.time()
    resolved = {**asdict(cfg), "run_id": run_dir.name, "run_dir": str(run_dir),
                "scenario_file": str(sfile.path), "scenarios": [s.id for s in scenarios],
                "scenario_file_sha256": hashlib.sha256(Path(sfile.path).read_bytes()).hexdigest(),
                "ablation": ablation_name(ablation), "ablations": list(ablation),
                "replay_log": str(cfg.resolved_replay_log()) if cfg.backend == "replay" else None,
                "profile": _profile_dict(profile), "human_model": asdict(HumanModelConfig()),
                "judge": asdict(JudgeConfig()), "git": git, "versions": rf.package_versions(), "started_at": started}
    resolved.pop("scripted_replies")

    from robochar.character import Character, CharacterConfig

    llm = _make_llm(cfg, run_dir, chat)
    resolved["llm"] = {"backend": llm.backend, "model": llm.model, "injected": chat is not None}
    lead, lead_entries = run_lead(cfg.lead, llm.backend,
                                  cfg.resolved_replay_log() if cfg.backend == "replay" else None)
    resolved.update(lead_entries)
    rf.write_json(run_dir / rf.CONFIG_FILE, rf.portable_config(resolved))
    store = None
    if "no_memory" not in ablation:
        from robochar.memory import MemoryStore

        store = MemoryStore(run_dir / "memory", robot=cfg.robot_slug())
        seed_path = _seed_memories(sfile, run_dir)
        if seed_path is not None:
            store.load_seed(seed_path)
    char_cfg = CharacterConfig(memory="no_memory" not in ablation, emotion="no_emotion" not in ablation,
                               personality="no_personality" not in ablation, lead=lead)
    character = Character(profile, llm, memory=store, config=char_cfg, action_space=sfile.action_space(),
                          seed=cfg.seed)  # the action space with the story's own objects and argument values
    if character.lead != resolved["lead"]:  # the character's own resolution is the record
        resolved["lead"] = character.lead
        rf.write_json(run_dir / rf.CONFIG_FILE, rf.portable_config(resolved))
    embedder = None
    if cfg.judge_embeddings:
        from robochar.embeddings import get_embedder

        embedder = get_embedder().embed
    human = SimulatedHuman(sfile, llm)
    human_structure_only = SimulatedHuman(sfile, None)  # the same person, reacting to the structure-only turns
    judge_config = JudgeConfig()
    arm = recorder = None
    if cfg.arm:
        from robochar.sim.frames import FRAMES_FILE, FrameRecorder

        arm = sfile.make_arm(seed=cfg.seed)  # the built-in kitchen plus the story's objects
        recorder = FrameRecorder(run_dir / FRAMES_FILE, arm.model)  # keyframes of every turn, to draw Fig. 5 from

    rows: list[dict[str, Any]] = []
    reflections: list[dict[str, Any]] = []

    def reflect(day: int) -> None:
        start, t0 = len(llm.calls), time.perf_counter()
        new_ids = character.end_of_day(day, SimTime(day, END_OF_DAY_HOUR))
        calls = llm.calls_since(start)
        row = {"day": day, "time": SimTime(day, END_OF_DAY_HOUR).to_dict(), "result": new_ids,
               "llm_calls": len(calls), "calls": calls_dicts(calls),
               "elapsed_s": round(time.perf_counter() - t0, 3)}
        reflections.append(row)
        rf.append_jsonl(run_dir / rf.REFLECTIONS_FILE, row)

    day = None
    for sc in scenarios:
        percept = sfile.percept(sc)
        if day is not None and percept.time.day != day:
            reflect(day)
        day = percept.time.day
        t0 = time.perf_counter()
        trace = character.step(percept)
        step = trace.to_dict()
        arm_row = frames = None
        if arm is not None:
            arm.reset()
            result = arm.execute(trace.action.name, dict(trace.action.args), trace.motion)
            arm_row = arm_summary(result)
            frames = recorder.add(len(rows), result)
        reaction = human.react(sc, Observation.from_trace(step, arm_row))
        reaction_so = human_structure_only.react(sc, Observation.from_trace(step, arm_row, structure_only=True))
        character.observe_reaction(trace, reaction.utterance, reaction.cues)
        judgement = judge_turn(sc, sfile, robot_turn(step), embedder, judge_config)
        judgement_so = judge_turn(sc, sfile, robot_turn(step, structure_only=True), embedder, judge_config)
        row = {"scenario_id": sc.id, "title": sc.title, "label": sc.label, "time": percept.time.to_dict(),
               "percept": percept.to_dict(), "step": step, "human": reaction.to_dict(),
               "human_structure_only": reaction_so.state_dict(), "judgement": judgement.to_dict(),
               "judgement_structure_only": judgement_so.to_dict(),
               "arm": arm_row if frames is None else {**arm_row, "frames": frames},
               "turn_seconds": round(time.perf_counter() - t0, 3)}
        rows.append(row)
        rf.append_jsonl(run_dir / rf.TRACE_FILE, row)
    if day is not None:
        reflect(day)

    identity = {"run_id": run_dir.name, "robot": cfg.robot_slug(), "ablation": ablation_name(ablation),
                "backend": cfg.backend, "model": cfg.model, "seed": cfg.seed, "scenario_file": sfile.name}
    metrics = compute_run_metrics(rows, reflections, identity)
    metrics["summary"]["wall_seconds"] = round(time.time() - started, 2)
    rf.write_json(run_dir / rf.METRICS_FILE, metrics)
    (run_dir / rf.DONE_MARKER).write_text(f"{time.time() - started:.2f} s\n", encoding="utf-8")
    return run_dir
