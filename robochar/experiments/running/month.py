"""Adaptation over a simulated month: the robot learns its person (docs/adaptation.md).

:func:`play_all` (``python -m robochar.experiments.adaptation``) plays, for each person x robot x seed, ``--days`` simulated days of
``--situations-per-day`` situations drawn by the seed from ``data/adaptation/templates.yaml``. The person has a
hidden profile (``data/adaptation/people/``) whose needs are filled into each day's scenario file, and reacts, as the
project's :class:`~robochar.experiments.world.human.SimulatedHuman`, only to what she observes (speech, action, arguments,
whether the arm managed it). The robot perceives her words and cues only; each day ends with its reflection (the
memory store's ``reflect``, which ends with forgetting: ``sweep``).

Robots: ``full``; ``no_memory`` (no store); ``no_reflection`` (episodes only: the day ends with forgetting but no
reflection); ``random`` (a uniform choice among the actions the scene allows, seeded; it says nothing).

Each run folder holds ``config.json``, ``seed``, ``git_sha``, ``trace.jsonl``, ``llm_calls.jsonl``,
``reflections.jsonl``, ``memory/``, ``adaptation.jsonl`` (one row per day: the share of turns her reaction shows as
helpful, read from her cues and words by :mod:`robochar.experiments.judging.reaction_judge`; facts learned and how many
are true of her hidden profile that day, whether the changed preference is followed, LLM seconds), ``metrics.json``
and ``DONE``. :mod:`robochar.experiments.results.adaptation_figure` draws the learning curves from run folders only.
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from robochar.util.clock import SimTime
from robochar.experiments.running import runfolder as rf
from robochar.experiments.world.adaptation_person import (DEFAULT_TEMPLATES, REMARKS_FILE, AdaptationPerson,
                                                          day_scenario_file, load_cues, load_person, load_remarks,
                                                          load_templates, words)
from robochar.experiments.world.human import HumanModelConfig, Observation, direction
from robochar.experiments.running.adaptation_llm import make_llm
from robochar.experiments.judging.adaptation_metrics import (call_costs, cost_line, facts_of, precision, summarise,
                                                              turn_outcome)
from robochar.experiments.running.run import (END_OF_DAY_HOUR, arm_summary, calls_dicts, check_lead_field, load_profile,
                                      resolve_path, run_lead)

ROBOTS = ("full", "no_memory", "no_reflection", "random")
BACKENDS = ("local", "replay", "structure", "scripted", "openai", "ollama")
ADAPTATION_FILE = "adaptation.jsonl"
#: The paths of ``config.json``, written relative (:func:`~robochar.experiments.running.runfolder.portable_config`).
PATH_KEYS = ("run_dir", "runs_dir", "templates", "remarks_file", "cues_file")


@dataclass
class AdaptationConfig:
    """One run: a person, a robot, a seed, a number of days.

    Attributes:
        person: A profile id of ``data/adaptation/people/`` or a profile YAML path.
        robot: One of :data:`ROBOTS`.
        character: The robot's personality (``adam``, ``bella``, ``caleb`` or a profile YAML).
        days: Simulated days; situations_per_day: ``"3-4"`` (drawn per day by the seed) or ``"3"``.
        backend: LLM backend: ``local`` (embedded model), ``replay``, ``structure`` (no model: every reply the first
            valid value of its schema, so the pipeline's structure decides; the person's words are composed),
            ``scripted`` (tests, with ``chat``), ``openai``, ``ollama``.
        arm: Execute each action on the MuJoCo arm (her reaction sees whether it managed).
        lead: Who leads the robot's turns (``robochar.character.CharacterConfig.lead``): ``llm``, ``structure`` or
            ``auto`` (``ROBOCHAR_LEAD`` if set, else ``llm`` for ``openai``/``ollama`` and ``structure`` otherwise;
            a replay takes the lead recorded next to its call log). ``config.json`` records the lead that ran
            (``lead``; ``None`` for the ``random`` robot, which has no character) and this value
            (``lead_requested``); a lead other than ``auto`` suffixes the run id with ``-lead_<lead>``.
        remarks_file: Her remarks' phrases (a YAML file, :func:`~robochar.experiments.world.adaptation_phrasing.
            load_remarks`); None: ``data/adaptation/remarks.yaml``. A file given suffixes the run id with
            ``-remarks_<file stem>``.
        cues_file: Her cues' phrasings (a YAML file, :func:`~robochar.experiments.world.adaptation_phrasing.
            load_cues`), each turn's drawn by a generator of its own seeded from ``seed``; None: the nine fixed cues
            (:func:`~robochar.experiments.world.human_state.cues_for`). A file given suffixes the run id with
            ``-cues_<file stem>``. ``config.json`` records both files used (relative paths).
        calls: Which LLM calls are made (``robochar.character.CALLS``): ``all`` (every call, as before) or
            ``needed``: the robot's ``CharacterConfig.calls`` (with the structure leading: no appraisal call, no
            action call when one action is offered) and her words are not asked of the LLM on a turn she makes a
            remark (:class:`~robochar.experiments.world.adaptation_person.AdaptationPerson`). ``needed`` suffixes
            the run id with ``-calls_needed``; ``metrics.json``'s ``cost`` holds the LLM calls and seconds per day,
            by stage.
    """

    person: str = "mara"
    robot: str = "full"
    character: str = "adam"
    days: int = 28
    situations_per_day: str = "3-4"
    seed: int = 0
    backend: str = "local"
    model: str | None = None
    base_url: str | None = None
    temperature: float | None = None
    n_threads: int | None = None
    templates: str = str(DEFAULT_TEMPLATES)
    arm: bool = True
    runs_dir: str = "runs/adaptation"
    run_dir: str | None = None
    replay_log: str | None = None
    max_repairs: int = 2
    lead: str = "auto"
    remarks_file: str | None = None
    cues_file: str | None = None
    calls: str = "all"

    def __post_init__(self) -> None:
        from robochar.character import check_calls

        check_lead_field("AdaptationConfig", self.lead)
        check_calls(self.calls, "AdaptationConfig")
        if self.robot not in ROBOTS:
            raise ValueError(f"robot {self.robot!r} unknown; allowed: {', '.join(ROBOTS)}")
        if self.backend not in BACKENDS:
            raise ValueError(f"backend {self.backend!r} unknown; allowed: {', '.join(BACKENDS)}")
        if not isinstance(self.days, int) or self.days < 1:
            raise ValueError(f"days must be an integer >= 1, got {self.days!r}")
        self.situation_range()

    def situation_range(self) -> tuple[int, int]:
        text = str(self.situations_per_day).strip()
        try:
            lo, _, hi = text.partition("-")
            lo_i, hi_i = int(lo), int(hi or lo)
        except ValueError:
            raise ValueError(f"situations_per_day must be 'N' or 'A-B' (e.g. 3-4), got {text!r}") from None
        if not 1 <= lo_i <= hi_i:
            raise ValueError(f"situations_per_day must be 'N' or 'A-B' with 1 <= A <= B, got {text!r}")
        return lo_i, hi_i

    def run_id(self) -> str:
        lead = "" if self.lead == "auto" else f"-lead_{self.lead}"
        phrasing = "".join(f"-{what}_{Path(path).stem}" for what, path in (("remarks", self.remarks_file),
                                                                           ("cues", self.cues_file)) if path)
        calls = "" if self.calls == "all" else f"-calls_{self.calls}"
        return (f"adaptation-{Path(self.person).stem}-{self.robot}-{self.backend}-s{self.seed}-d{self.days}{lead}"
                f"{phrasing}{calls}")

    def resolved_run_dir(self) -> Path:
        return resolve_path(self.run_dir) if self.run_dir else resolve_path(self.runs_dir) / self.run_id()


def random_action(space: Any, scene: list[str], rng: np.random.Generator) -> dict[str, Any]:
    """A uniform choice among the actions the scene allows, each argument uniform among its allowed values."""
    names = space.available(scene)
    name = names[int(rng.integers(len(names)))]
    args = {}
    for arg, a in space.actions[name].arguments.items():
        values = space.allowed_values(a.type, scene)
        args[arg] = values[int(rng.integers(len(values)))]
    return {"name": name, "args": args}


def run_adaptation(config: AdaptationConfig | dict[str, Any], chat: Any = None) -> Path:
    """Play one run (person x robot x seed) and write its run folder; returns it (``DONE`` written last)."""
    cfg = AdaptationConfig(**config) if isinstance(config, dict) else config
    templates, raw = load_templates(resolve_path(cfg.templates))
    person = load_person(cfg.person, templates)
    remarks_path = resolve_path(cfg.remarks_file) if cfg.remarks_file else REMARKS_FILE
    cues_path = resolve_path(cfg.cues_file) if cfg.cues_file else None
    remarks = load_remarks(remarks_path)  # a bad file is refused before the run starts
    cues = load_cues(cues_path) if cues_path else None
    run_dir = cfg.resolved_run_dir()
    git = rf.start_run_dir(run_dir, cfg.seed)
    started = time.time()
    space = templates.action_space()
    use_llm = cfg.robot != "random"
    llm = make_llm(cfg, run_dir, chat) if use_llm else None
    resolved = {**asdict(cfg), "run_id": run_dir.name, "run_dir": str(run_dir), "experiment": "adaptation",
                "person_id": person.id, "templates": str(templates.path), "remarks_file": str(remarks_path),
                "cues_file": None if cues_path is None else str(cues_path), "git": git,
                "versions": rf.package_versions(), "human_model": asdict(HumanModelConfig()), "started_at": started,
                "llm": {"backend": "none", "model": None, "injected": False} if llm is None else
                {"backend": llm.backend, "model": llm.model, "injected": chat is not None}}
    lead = None
    if llm is None:  # the random robot: no character, nobody leads
        resolved.update({"lead": None, "lead_requested": cfg.lead, "lead_from": "no character"})
    else:
        lead, lead_entries = run_lead(cfg.lead, llm.backend,
                                      resolve_path(cfg.replay_log) if cfg.backend == "replay" and cfg.replay_log
                                      else None)
        resolved.update(lead_entries)
    rf.write_json(run_dir / rf.CONFIG_FILE, rf.portable_config(resolved, keys=PATH_KEYS))

    store = character = None
    if cfg.robot in ("full", "no_reflection"):
        from robochar.memory import MemoryStore

        store = MemoryStore(run_dir / "memory", robot=load_profile(cfg.character).name.lower())
    if use_llm:
        from robochar.character import Character, CharacterConfig

        character = Character(load_profile(cfg.character), llm, memory=store,
                              config=CharacterConfig(memory=store is not None, lead=lead, calls=cfg.calls),
                              action_space=space, seed=cfg.seed)
        if character.lead != resolved["lead"]:  # the character's own resolution is the record
            resolved["lead"] = character.lead
            rf.write_json(run_dir / rf.CONFIG_FILE,
                          rf.portable_config(resolved, keys=PATH_KEYS))
    lo, hi = cfg.situation_range()
    first = day_scenario_file(person, templates, raw, 1, lo, cfg.seed)
    # her words: the run's LLM writes them (composed from her state with the structure backend or no robot LLM)
    human = AdaptationPerson(first, None if cfg.backend == "structure" else llm, seed=cfg.seed,
                             remarks_share=person.remarks, remarks=remarks, cues=cues, calls=cfg.calls)
    arm = templates.make_arm(seed=cfg.seed) if cfg.arm else None
    rng_random = np.random.default_rng([cfg.seed, 97])
    changed = person.change
    summary_days: list[dict] = []

    for d in range(1, cfg.days + 1):
        n = int(np.random.default_rng([cfg.seed, d, 7]).integers(lo, hi + 1))
        day = first if d == 1 and n == lo else day_scenario_file(person, templates, raw, d, n, cfg.seed)
        human.start_day(day)
        calls_at, t_day = (len(llm.calls) if llm else 0), time.perf_counter()
        turns = []
        for sc in day.sfile.scenarios:
            percept = day.sfile.percept(sc)
            t0 = time.perf_counter()
            trace = None
            if character is not None:
                trace = character.step(percept)
                step = trace.to_dict()
            else:
                step = {"action": random_action(space, percept.scene_objects, rng_random), "speech": ""}
            arm_row = None
            if arm is not None:
                arm.reset()
                arm_row = arm_summary(arm.execute(step["action"]["name"], dict(step["action"]["args"]),
                                                   trace.motion if trace is not None else None))
            # the structure backend's robot says what its pipeline composes from structure (no LLM text)
            composed = cfg.backend == "structure" and trace is not None
            obs = Observation.from_trace(step, arm_row, structure_only=composed)
            reaction = human.react(sc, obs)
            if trace is not None:
                character.observe_reaction(trace, reaction.utterance, reaction.cues)
            dv = reaction.state.valence - reaction.before.valence
            served = human.objects_of(obs) if obs.arm_success is not False else []
            turn = {"scenario_id": sc.id, "kind": sc.id.split("-", 1)[1], "action": step["action"],
                    "served": served, "asked": [o for o in served if f" {words(o)}" in f" {sc.utterance.lower()}"],
                    "dv": round(dv, 4), "direction": direction(dv, human.config),
                    **turn_outcome(reaction.to_dict(), direction(dv, human.config)), "score": round(reaction.score, 4)}
            turns.append(turn)
            rf.append_jsonl(run_dir / rf.TRACE_FILE, {
                "scenario_id": sc.id, "title": sc.title, "time": percept.time.to_dict(),
                "percept": percept.to_dict(), "step": step, "human": reaction.to_dict(), "arm": arm_row,
                "adaptation": turn, "turn_seconds": round(time.perf_counter() - t0, 3)})
        now = SimTime(d, END_OF_DAY_HOUR)
        start, t0 = (len(llm.calls) if llm else 0), time.perf_counter()
        new_ids: list[str] = []
        if cfg.robot == "full":
            new_ids = character.end_of_day(d, now)  # reflection, then forgetting (MemoryStore.sweep)
        elif store is not None:
            store.sweep(now)  # episodes only: forgetting without reflection
        if llm is not None:
            calls = llm.calls_since(start)
            rf.append_jsonl(run_dir / rf.REFLECTIONS_FILE, {
                "day": d, "time": now.to_dict(), "result": new_ids, "reflected": cfg.robot == "full",
                "llm_calls": len(calls), "calls": calls_dicts(calls),
                "elapsed_s": round(time.perf_counter() - t0, 3)})
        learned = facts_of(store, new_ids, person, d, space) if new_ids else []
        live = facts_of(store, None, person, d, space)
        change = None
        if d >= changed.day:
            # followed: the new item served unasked (not in a turn whose words named it) and the old one not at all
            new_n = sum(changed.starts_liking in t["served"] and changed.starts_liking not in t["asked"]
                        for t in turns)
            asked_n = sum(changed.starts_liking in t["asked"] for t in turns)
            old_n = sum(changed.stops_liking in t["served"] for t in turns)
            change = {"served_new": new_n, "served_new_asked": asked_n, "served_old": old_n,
                      "followed": new_n > 0 and old_n == 0}
        helpful = sum(t["helpful"] for t in turns)
        state_better = sum(t["state_better"] for t in turns)
        day_calls = llm.calls_since(calls_at) if llm else []
        row = {"day": d, "person": person.id, "robot": cfg.robot, "seed": cfg.seed, "backend": cfg.backend,
               "situations": [t["kind"] for t in turns], "turns": len(turns), "helpful": helpful,
               "helpful_share": round(helpful / len(turns), 4), "state_better": state_better,
               "mean_dv": round(sum(t["dv"] for t in turns) / len(turns), 4),
               "actions": [f"{t['action']['name']}:{','.join(map(str, t['action']['args'].values()))}" for t in turns],
               "learned": {**precision(learned), "facts": learned}, "beliefs": precision(live),
               "change": change, "hidden": {"likes": day.likes, "dislikes": day.dislikes},
               "llm_calls": len(day_calls), "llm_seconds": round(sum(c.latency_s for c in day_calls), 3),
               "day_seconds": round(time.perf_counter() - t_day, 3)}
        rf.append_jsonl(run_dir / ADAPTATION_FILE, row)
        summary_days.append(row)

    identity = {k: resolved[k] for k in ("run_id", "person", "robot", "character", "backend", "seed", "days")}
    cost = {"calls": cfg.calls, **call_costs(llm.calls if llm else [], len(summary_days))}
    rf.write_json(run_dir / rf.METRICS_FILE, {"identity": identity, "summary": summarise(summary_days, changed.day),
                                              "cost": cost})
    (run_dir / rf.DONE_MARKER).write_text(f"{time.time() - started:.2f} s\n", encoding="utf-8")
    if store is not None:
        store.close()
    return run_dir


def play(config: dict[str, Any]) -> str:
    """Play one run from its config dict (a worker's task: picklable in, a printable line out); a run that raises
    is marked broken (``--resume`` redoes it)."""
    cfg = AdaptationConfig(**config)
    run_dir = cfg.resolved_run_dir()
    try:
        out = run_adaptation(cfg)
    except Exception as err:
        rf.mark_broken(run_dir, f"{type(err).__name__}: {err}")
        raise
    metrics = json.loads((out / rf.METRICS_FILE).read_text())
    s = metrics["summary"]
    return (f"{out.name}: helpful first week {s['first_week_helpful']} last week {s['last_week_helpful']}"
            f" precision {s['learned_precision']} change followed after {s['change_followed_after_days']}"
            f" days; {s['seconds_per_day']} s/day; {cost_line(metrics['cost'])}")


def play_all(configs: list[AdaptationConfig], workers: int = 1, dask_address: str | None = None) -> list[str]:
    """Play runs one after the other, on ``workers`` local processes (each local run then gets an equal share of
    the cores as llama.cpp threads), or on a Dask distributed scheduler (``dask_address``), as the exam-week sweep
    does (:mod:`robochar.experiments.sweep`)."""
    from concurrent.futures import ProcessPoolExecutor, as_completed

    from robochar.experiments.running.grid import threads_per_run

    if workers < 1:
        raise ValueError(f"workers must be an integer >= 1, got {workers!r}")
    todo = [asdict(c) for c in configs]
    if dask_address is None and workers == 1:
        return [print(line, flush=True) or line for line in map(play, todo)]
    if dask_address is None:
        for c in todo:
            if c["backend"] == "local" and c["n_threads"] is None:
                c["n_threads"] = threads_per_run(workers)
    client = None
    if dask_address is not None:
        from distributed import Client

        client = Client(dask_address)
        pool = client.get_executor()
    else:
        pool = ProcessPoolExecutor(max_workers=workers)
    lines = []
    try:
        for fut in as_completed([pool.submit(play, c) for c in todo]):
            lines.append(fut.result())
            print(lines[-1], flush=True)
    finally:
        pool.shutdown(wait=True)
        if client is not None:
            client.close()
    return lines
