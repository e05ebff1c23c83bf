"""A live session with one robot character: the logic behind ``notebooks/05_talk_to_a_robot.ipynb``.

``LabSession(LabConfig(...))`` builds a :class:`robochar.character.Character` from a Table I name or five trait
levels, an ablation and an LLM backend, with a real chromadb memory (seeded with exam week's seed memories) and
optionally the MuJoCo arm and a meshcat viewer. ``session.turn(utterance, cues)`` runs one turn on the simulated
clock, performs the action on the arm and returns a :class:`robochar.lab.view.TurnView` (what perception read, the
appraisal, the emotion, the memories retrieved with their scores, the action, the thought and the speech with their
provenance). The session keeps the PAD mood history and offers the memory panel's operations (list, reflect, forget).

Like every run, a session writes a run folder: ``config.json`` (resolved config, seed, git SHA), ``trace.jsonl`` (one
row per turn), ``llm_calls.jsonl``, ``reflections.jsonl`` and ``memory/``.

Example:
    >>> s = LabSession(LabConfig(robot="caleb", backend="local", arm=False))         # doctest: +SKIP
    >>> view = s.turn("That went so well.", "Looks concerned and speaks in a dry and flat voice.")  # doctest: +SKIP
    >>> view.speech, view.provenance["speech"]                                         # doctest: +SKIP
"""

from __future__ import annotations

import atexit
import time
from dataclasses import asdict, dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from robochar.util.clock import SimTime
from robochar.emotion import PAD
from robochar.experiments.running import runfolder as rf
from robochar.experiments.running.run import (ABLATIONS, ablation_name, check_lead_field, parse_ablation, resolve_path,
                                      run_lead)
from robochar.lab.view import TurnView, turn_view
from robochar.util.paths import project_path
from robochar.percept import Percept
from robochar.personality import TRAITS, BigFive, CharacterProfile, Level, available_personalities, load_personality

#: Backends a lab session can talk to (the ``scripted`` one needs ``scripted_replies``; ``replay`` a call log).
LAB_BACKENDS = ("local", "openai", "ollama", "replay", "scripted")
#: The five levels of every trait, in order (the paper's scale).
LEVELS = tuple(level.value for level in Level)
CUSTOM = "custom"
DEFAULT_SEED_MEMORIES = "data/memories/exam_week_seed.yaml"


@dataclass
class LabConfig:
    """Everything that makes a session (the notebook's parameters cell and controls mirror it).

    Attributes:
        robot: A Table I robot (``adam``, ``bella``, ``caleb``), ``custom`` (then ``traits``) or a profile YAML file.
        traits: Trait -> level (one of :data:`LEVELS`) for ``robot="custom"``; all five traits.
        name: The custom robot's name.
        ablation: ``none`` or a ``+``-combination of ``no_memory``, ``no_emotion``, ``no_personality``.
        backend: One of :data:`LAB_BACKENDS`.
        model: Model name or GGUF path (``None``: the backend's default).
        base_url: OpenAI-compatible or Ollama server address.
        replay_log: The call log the ``replay`` backend answers from (e.g. an earlier session's ``llm_calls.jsonl``).
        scripted_replies: The ``scripted`` backend's replies, in order (tests and demos without a model).
        seed: Seed of the LLM sampling, the character's RNG and the arm's object placement.
        speaker: Who talks to the robot.
        location: Where (a percept field).
        start: Simulated time of the first turn, ``(day, hour)``.
        hours_per_turn: Simulated hours between turns (the mood decays over them).
        scene_objects: Objects the robot can act on (empty: every object of the action space).
        seed_memories: Seed memory file loaded into the fresh store (``""``: none).
        arm: Perform each action on the MuJoCo arm.
        meshcat: Show the arm in a meshcat viewer (needs ``arm``).
        runs_dir: Parent of the session's run folder.
        run_id: The run folder's name (``None``: ``lab-<robot>-<ablation>-<backend>-s<seed>-<UTC time>``).
        lead: Who leads the turn (``robochar.character.CharacterConfig.lead``): ``llm`` (every action the scene
            allows is offered, grounding is advice, the LLM writes the speech), ``structure`` (grounding's offers,
            the speech generator writes the speech) or ``auto`` (``ROBOCHAR_LEAD`` if set, else ``llm`` for
            ``openai``/``ollama`` and ``structure`` for ``local``/``scripted``/``replay``; a replay takes the lead
            the session it replays recorded next to its call log). ``LabSession.lead`` is the lead that runs.
    """

    robot: str = "caleb"
    traits: dict[str, str] = field(default_factory=dict)
    name: str = "Robo"
    ablation: str = "none"
    backend: str = "local"
    model: str | None = None
    base_url: str | None = None
    replay_log: str | None = None
    scripted_replies: list[str] = field(default_factory=list)
    seed: int = 0
    speaker: str = "Ella"
    location: str = "kitchen"
    start: tuple[int, float] = (1, 18.0)
    hours_per_turn: float = 0.25
    scene_objects: list[str] = field(default_factory=list)
    seed_memories: str = DEFAULT_SEED_MEMORIES
    arm: bool = True
    meshcat: bool = True
    runs_dir: str = "runs/lab"
    run_id: str | None = None
    lead: str = "auto"

    def __post_init__(self) -> None:
        check_lead_field("LabConfig", self.lead)
        if self.backend not in LAB_BACKENDS:
            raise ValueError(f"LabConfig.backend {self.backend!r} unknown; allowed: {', '.join(LAB_BACKENDS)}")
        parse_ablation(self.ablation)  # raises naming the allowed parts
        if self.backend == "replay" and not self.replay_log:
            raise ValueError("LabConfig.replay_log: the replay backend needs a call log (an llm_calls.jsonl)")
        if self.hours_per_turn < 0:
            raise ValueError(f"LabConfig.hours_per_turn must be >= 0, got {self.hours_per_turn!r}")
        SimTime(int(self.start[0]), float(self.start[1]))  # raises naming day/hour

    def slug(self) -> str:
        p = Path(self.robot)
        if p.suffix in (".yaml", ".yml"):
            return p.stem.lower()
        return (self.name if self.robot.lower() == CUSTOM else self.robot).strip().lower().replace(" ", "_")


def build_profile(config: LabConfig) -> CharacterProfile:
    """The session's profile: a stored robot, a profile file, or ``custom`` from the five trait levels.

    Raises:
        ValueError: An unknown robot (lists the stored ones), a missing or unknown trait, or a bad level (lists the
            allowed levels).
    """
    if config.robot.strip().lower() != CUSTOM:
        robot = config.robot
        if Path(robot).suffix in (".yaml", ".yml"):
            robot = str(resolve_path(robot))
        return load_personality(robot)
    traits = dict(config.traits)
    missing = [t for t in TRAITS if t not in traits]
    unknown = sorted(set(traits) - set(TRAITS))
    if missing or unknown:
        raise ValueError(f"LabConfig.traits: missing {missing}, unknown {unknown}; give exactly {', '.join(TRAITS)} "
                         f"with levels from {', '.join(LEVELS)}")
    return CharacterProfile(name=config.name, traits=BigFive(**traits),
                            source="robochar.lab: trait levels set in the lab notebook")


def robot_choices() -> list[str]:
    """The stored Table I robots (lower case) and ``custom``."""
    return [n.lower() for n in available_personalities()] + [CUSTOM]


def _make_llm(config: LabConfig, run_dir: Path):
    from robochar.llm import CallLog, StructuredLLM, make_chat_model

    log = CallLog(run_dir / rf.CALLS_FILE)
    if config.backend == "scripted":
        chat = make_chat_model("scripted", replies=list(config.scripted_replies))
    elif config.backend == "replay":
        path = resolve_path(config.replay_log)
        if not path.is_file():
            raise FileNotFoundError(f"LabConfig.replay_log: {path} not found")
        chat = make_chat_model("replay", log_path=path)
    else:
        chat = make_chat_model(config.backend, model=config.model, base_url=config.base_url, seed=config.seed)
    return StructuredLLM(chat, call_log=log)


class LabSession:
    """One robot to talk to, turn by turn, with its memory, mood history, arm and viewer.

    Args:
        config: The session's settings.
        chat: Optional LangChain chat model used instead of the one ``config.backend`` names.

    Attributes:
        run_dir: The session's run folder.
        character: The :class:`robochar.character.Character`.
        store: Its :class:`robochar.memory.MemoryStore` (None with ``no_memory``).
        views: The turns so far, as :class:`TurnView`.
        mood_history: (label, PAD) pairs: the baseline, then the mood after each turn (empty with ``no_emotion``).
        lead: The lead that runs (``llm`` or ``structure``; ``config.lead`` resolved, see :class:`LabConfig`).
        viewer: The :class:`robochar.sim.viewer.MeshcatViewer` (None without ``arm``/``meshcat``).
    """

    def __init__(self, config: LabConfig | None = None, chat: Any = None) -> None:
        from robochar.actions import load_action_space
        from robochar.character import Character, CharacterConfig

        self.config = cfg = config or LabConfig()
        self.ablation = parse_ablation(cfg.ablation)
        self.profile = build_profile(cfg)
        run_id = cfg.run_id or (f"lab-{cfg.slug()}-{ablation_name(self.ablation)}-{cfg.backend}-s{cfg.seed}-"
                                f"{datetime.now(timezone.utc):%Y%m%d-%H%M%S}")
        self.run_dir = project_path(cfg.runs_dir) / run_id
        rf.clear_run_dir(self.run_dir)
        self.llm = _make_llm(cfg, self.run_dir) if chat is None else self._injected(chat)
        self.action_space = load_action_space()
        self.scene = list(cfg.scene_objects) or sorted(self.action_space.objects)
        self.store = None
        if "no_memory" not in self.ablation:
            from robochar.memory import MemoryStore

            self.store = MemoryStore(self.run_dir / "memory", robot=cfg.slug())
            if cfg.seed_memories:
                self.store.load_seed(resolve_path(cfg.seed_memories))
        lead, lead_entries = run_lead(cfg.lead, self.llm.backend,
                                      resolve_path(cfg.replay_log) if cfg.backend == "replay" else None)
        char_cfg = CharacterConfig(memory="no_memory" not in self.ablation, emotion="no_emotion" not in self.ablation,
                                   personality="no_personality" not in self.ablation, lead=lead)
        self.character = Character(self.profile, self.llm, memory=self.store, config=char_cfg,
                                   action_space=self.action_space, seed=cfg.seed)
        self.lead = self.character.lead
        self.now = SimTime(int(cfg.start[0]), float(cfg.start[1]))
        self.views: list[TurnView] = []
        self.reflections: list[dict] = []
        base = self.character.mood
        self.mood_history: list[tuple[str, PAD]] = [] if base is None else [("baseline", base)]
        self.arm = self.viewer = self.last_result = self.last_motion = None
        if cfg.arm:
            from robochar.sim import KitchenArm

            self.arm = KitchenArm(seed=cfg.seed)
            if cfg.meshcat:
                from robochar.sim.viewer import MeshcatViewer

                self.viewer = MeshcatViewer(self.arm)
                atexit.register(self.close)  # the kernel's exit ends the meshcat server too
        git = rf.git_info()
        resolved = {**asdict(cfg), "run_id": run_id, "run_dir": str(self.run_dir), "ablations": list(self.ablation),
                    "ablation": ablation_name(self.ablation), "profile": self.profile.model_dump(mode="json"),
                    "scene_objects": self.scene, "llm": {"backend": self.llm.backend, "model": self.llm.model,
                                                         "injected": chat is not None},
                    "git": git, "git_sha": git.get("sha"), "started_at": time.time(),
                    **lead_entries, "lead": self.lead}
        resolved.pop("scripted_replies")
        rf.write_json(self.run_dir / rf.CONFIG_FILE, resolved)

    def _injected(self, chat):
        from robochar.llm import CallLog, StructuredLLM

        return StructuredLLM(chat, call_log=CallLog(self.run_dir / rf.CALLS_FILE))

    # ------------------------------------------------------------------------------------------------ turns
    def turn(self, utterance: str, cues: str = "", scene_objects: list[str] | None = None) -> TurnView:
        """Run one turn at the session's clock, perform the action on the arm, advance the clock.

        Args:
            utterance: What the person says.
            cues: Their non-verbal cues and tone, as text.
            scene_objects: Objects available this turn (None: the session's scene).

        Returns:
            The turn as shown in the notebook (also appended to :attr:`views` and ``trace.jsonl``).

        Raises:
            TypeError, ValueError: A malformed utterance or cues (names the field).
        """
        for name, value in (("utterance", utterance), ("cues", cues)):
            if not isinstance(value, str):
                raise TypeError(f"LabSession.turn: {name} must be a str, got {type(value).__name__}")
        t0 = time.perf_counter()
        percept = Percept(self.config.speaker, utterance, cues, location=self.config.location, time=self.now,
                          scene_objects=list(self.scene if scene_objects is None else scene_objects))
        trace = self.character.step(percept)
        step = trace.to_dict()
        result = None
        if self.arm is not None:
            self.arm.reset()
            result = self.arm.execute(trace.action.name, dict(trace.action.args), trace.motion)
            if self.viewer is not None and len(result.times) > 1:
                self.viewer.animate(result, fps=25, repetitions=1)
        arm = None if result is None else {"success": bool(result.success), "reason": result.reason,
                                           "duration_s": float(result.times[-1]) if len(result.times) else 0.0}
        view = turn_view(len(self.views), step, arm)
        if trace.mood_after is not None:
            self.mood_history.append((f"turn {view.index + 1}", trace.mood_after))
        self.views.append(view)
        rf.append_jsonl(self.run_dir / rf.TRACE_FILE, {"time": self.now.to_dict(), "percept": percept.to_dict(),
                                                      "step": step, "arm": arm, "provenance": view.provenance,
                                                      "turn_seconds": round(time.perf_counter() - t0, 3)})
        self.last_result = result
        if result is not None and len(result.times) > 1:
            self.last_motion = result  # the latest turn whose action moved the arm
        self.now = self.now.plus(self.config.hours_per_turn)
        return view

    # ------------------------------------------------------------------------------------------------ memory panel
    def memories(self) -> list[dict]:
        """Every stored memory (episodic, semantic, archived): id, kind, time, importance, strength, text.

        Empty with ``no_memory``.
        """
        if self.store is None:
            return []
        self.store.flush()
        rows = []
        for kind in ("semantic", "episodic", "archived"):
            for rec in self.store.records(kind):
                m = rec["metadata"]
                rows.append({"id": rec["id"], "kind": kind, "time": str(SimTime(int(m["day"]), float(m["hour"]))),
                             "importance": m.get("importance"), "strength": round(float(m.get("strength", 0.0)), 2),
                             "text": rec["text"]})
        return sorted(rows, key=lambda r: (r["kind"] != "semantic", r["kind"], r["time"], r["id"]))

    def reflect(self) -> list[str]:
        """The day's reflection now (the paper's end-of-day step): new semantic memory ids (empty: memory off)."""
        start = len(self.llm.calls)
        ids = self.character.end_of_day(self.now.day, self.now)
        row = {"day": self.now.day, "time": self.now.to_dict(), "result": ids,
               "llm_calls": len(self.llm.calls_since(start))}
        self.reflections.append(row)
        rf.append_jsonl(self.run_dir / rf.REFLECTIONS_FILE, row)
        return ids

    def forget(self, memory_id: str) -> list[dict]:
        """Forget a memory by id (and the reflected facts whose only evidence it was).

        Raises:
            ValueError: memory is off, or no memory has that id (nothing is removed).
        """
        if self.store is None:
            raise ValueError("forget: this session has no memory (ablation no_memory)")
        memory_id = (memory_id or "").strip()
        if not self.store.get([memory_id]):
            raise ValueError(f"forget: no memory with id {memory_id!r}; see LabSession.memories() for the ids")
        return self.store.forget(memory_id)

    def describe(self, about: str | None = None) -> str:
        """What the robot remembers about ``about`` (default: the session's speaker)."""
        if self.store is None:
            return "(memory is off)"
        return self.store.describe(about or self.config.speaker)

    # ------------------------------------------------------------------------------------------------ end
    def close(self) -> None:
        """Flush the memory and end the meshcat server by PID."""
        if self.viewer is not None:
            self.viewer.close()
            self.viewer = None
        if self.store is not None:
            self.store.flush()

    def __enter__(self) -> "LabSession":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


__all__ = ["ABLATIONS", "CUSTOM", "LAB_BACKENDS", "LEVELS", "LabConfig", "LabSession", "build_profile",
           "robot_choices"]
