"""The paper's Fig. 5 (fig:robot_actions) from the runs: the actions the robots chose most often, drawn from the arm's
states the run recorded (``arm_frames.npz``, :mod:`robochar.sim.frames`), and beside it the paper's three actions
(Making Tea, Holding a Flower, Sway and Twirl) rendered on request, not from a run.

Drawing a recorded turn rebuilds the run's kitchen (its scenario file and seed, :meth:`ScenarioFile.make_arm`),
checks it is the scene the frames were recorded in, sets each recorded ``qpos`` and renders it: nothing is simulated.
"""

from __future__ import annotations

import json
from collections import Counter, OrderedDict
from pathlib import Path
from typing import Any

import matplotlib.pyplot as plt
import numpy as np

from robochar.experiments.running.runfolder import group_runs, scenario_file_of

#: Actions that do not move the arm: counted, but not drawn.
NOT_DRAWN = ("speak_only",)
#: Camera of an action's strip (robochar.sim.render.VIEWS); "counter" for any other.
ACTION_VIEWS = {"brew_drink": "tea", "pour": "tea", "offer_flower": "flower", "dance": "dance"}
ON_REQUEST = "rendered on request, not from a run"


def action_label(name: str, args: dict[str, Any] | None) -> str:
    """``slide_plate(object=plate)``."""
    return f"{name}({', '.join(f'{k}={v}' for k, v in sorted((args or {}).items()))})"


def chosen_actions(runs: list[dict[str, Any]], top: int = 4, skip: tuple[str, ...] = NOT_DRAWN) -> list[dict]:
    """The actions (name and arguments) chosen most often over every turn of every run, most often first.

    Returns:
        Up to `top` dicts: label, name, args, count, robots (robot label -> count, in the paper's robot order) and
        the turn drawn: the first (run, turn index) in run order whose arm execution succeeded, else the first.
        Actions in `skip` (no motion) are left out; ties are broken by the label.
    """
    counts: Counter = Counter()
    robots: dict[str, Counter] = {}
    turns: dict[str, list[tuple[dict, int, bool]]] = {}
    info: dict[str, tuple[str, dict]] = {}
    for label, members in group_runs(runs).items():
        for run in members:
            for i, row in enumerate(run["trace"]):
                action = row["step"].get("action") or {}
                name, args = action.get("name", "speak_only"), dict(action.get("args") or {})
                if name in skip:
                    continue
                key = action_label(name, args)
                counts[key] += 1
                robots.setdefault(key, Counter())[label] += 1
                turns.setdefault(key, []).append((run, i, bool((row.get("arm") or {}).get("success"))))
                info[key] = (name, args)
    order = sorted(counts, key=lambda k: (-counts[k], k))[:top]
    out = []
    for key in order:
        run, turn, _ = next((t for t in turns[key] if t[2]), turns[key][0])
        out.append({"label": key, "name": info[key][0], "args": info[key][1], "count": counts[key],
                    "robots": OrderedDict(robots[key]), "run": run, "turn": turn})
    return out


def frames_path(run: dict[str, Any]) -> Path:
    from robochar.sim.frames import FRAMES_FILE

    return Path(run["dir"]) / FRAMES_FILE


def _load(run: dict[str, Any], turn: int) -> tuple[Any, str]:
    """(RunFrames, key) of trace row `turn`: the file and key its arm row names (older rows: the default ones)."""
    from robochar.sim.frames import load_frames, turn_key

    ref = (run["trace"][turn].get("arm") or {}).get("frames") or {}
    path = Path(run["dir"]) / ref["file"] if ref else frames_path(run)
    if not path.is_file():
        raise FileNotFoundError(f"no arm frames file {path}: run {run['config']['run_id']} recorded none (made "
                                f"before frames were recorded, or with arm=False); re-run or re-record it")
    return load_frames(path), ref.get("key", turn_key(turn))


def recorded_frames(run: dict[str, Any], turn: int) -> Any:
    """The keyframes (:class:`robochar.sim.frames.TurnFrames`) of trace row `turn` of a loaded run.

    Raises:
        FileNotFoundError: The run recorded no frames (the message names the missing file).
        KeyError: The turn has none (the arm did not run then).
    """
    frames, key = _load(run, turn)
    return frames.turn(key)


def render_recorded(run: dict[str, Any], turn: int, view: str = "scene", width: int = 320,
                    height: int = 240) -> list[np.ndarray]:
    """Images (H, W, 3) uint8 of the recorded keyframes of trace row `turn`, drawn in the run's own kitchen (its
    scenario file and seed), each recorded ``qpos`` set and rendered; nothing is simulated.

    Raises:
        FileNotFoundError, KeyError: As :func:`recorded_frames`. ValueError: The rebuilt scene is not the run's.
    """
    from robochar.sim.frames import check_scene
    from robochar.sim.render import VIEWS, FrameRenderer

    frames, key = _load(run, turn)
    arm = scenario_file_of(run).make_arm(seed=int(run["config"]["seed"]))
    check_scene(frames, arm.model)
    with FrameRenderer(arm, width, height) as renderer:
        return [renderer.frame(q.astype(np.float64), VIEWS[view]) for q in frames.turn(key).qpos]


def check_frames(runs: list[dict[str, Any]]) -> list[Path]:
    """Every frames file the runs that executed the arm should have; raises naming the first missing one.

    Returns:
        The files ([] when no run executed the arm, e.g. a sweep with ``--no-arm``).

    Raises:
        FileNotFoundError: A run executed the arm but has no frames file.
    """
    files = []
    for run in runs:
        if not any(row.get("arm") for row in run["trace"]):
            continue
        path = frames_path(run)
        if not path.is_file():
            raise FileNotFoundError(f"no arm frames file {path}: run {run['config']['run_id']} executed the arm but "
                                    f"recorded no frames (made before frames were recorded); re-record the runs "
                                    f"(python -m robochar.experiments --record-to data/recorded) to draw Fig. 5")
        files.append(path)
    return files


def _robots_text(robots: dict[str, int]) -> str:
    return ", ".join(f"{label} {n}" for label, n in robots.items())


def runs_figure(runs: list[dict[str, Any]], top: int = 4, width: int = 320, height: int = 240) -> plt.Figure:
    """Fig. 5 from the runs: one row per most-chosen action, its recorded keyframes left to right, titled with how
    often it was chosen, by which robots, and which run's turn is drawn."""
    chosen = chosen_actions(runs, top)
    if not chosen:
        raise ValueError("no run chose an action that moves the arm")
    strips = [render_recorded(c["run"], c["turn"], ACTION_VIEWS.get(c["name"], "counter"), width, height)
              for c in chosen]
    cols = max(len(s) for s in strips)
    total = sum(len(r["trace"]) for r in runs)
    thumb = 1.7  # inches per frame
    fig = plt.figure(figsize=(thumb * cols, (thumb * height / width + 0.3) * len(chosen) + 0.4), layout="constrained")
    for r, (sub, c, images) in enumerate(zip(fig.subfigures(len(chosen), 1), chosen, strips)):
        times = recorded_frames(c["run"], c["turn"]).times
        for k, ax in enumerate(sub.subplots(1, cols, squeeze=False)[0]):
            ax.axis("off")
            if k < len(images):
                ax.imshow(images[k])
                ax.text(0.03, 0.05, f"t={times[k]:.1f} s", transform=ax.transAxes, fontsize=6, color="white")
        row = c["run"]["trace"][c["turn"]]
        arm = "" if (row.get("arm") or {}).get("success") else " (the arm failed)"
        sub.suptitle(f"{r + 1}. {c['label']}: chosen {c['count']} of {total} turns ({_robots_text(c['robots'])}). "
                     f"Drawn: {c['run']['config']['run_id']}, scenario {row['scenario_id']}{arm}", fontsize=7,
                     x=0.005, ha="left")
    fig.suptitle("Fig. 5 from the runs: the actions the robots chose most often, drawn from the arm's recorded "
                 "states", fontsize=9)
    return fig


def paper_results(seed: int = 0) -> tuple[Any, dict[str, Any]]:
    """The paper's three Fig. 5 actions executed now in the default kitchen (:data:`robochar.sim.render.FIG5_PANELS`):
    (arm, panel stem -> SkillResult). Rendered on request, not from a run."""
    from robochar.actions.motion import MotionParams
    from robochar.sim import KitchenArm
    from robochar.sim.render import FIG5_PANELS

    arm = KitchenArm(seed=seed)
    results = {}
    for stem, _, action, args, _ in FIG5_PANELS:
        arm.reset()
        results[stem] = arm.execute(action, dict(args), MotionParams())
    return arm, results


def captions(runs: list[dict[str, Any]], top: int = 4) -> dict[str, str]:
    """Captions of the two figures (for :func:`robochar.experiments.results.figures.record_figure`)."""
    chosen = chosen_actions(runs, top)
    listed = "; ".join(f"{c['label']} x{c['count']} ({_robots_text(c['robots'])})" for c in chosen)
    return {"fig5_robot_actions": f"The {len(chosen)} actions the robots chose most often over all runs' turns "
                                  f"(speech-only turns not drawn): {listed}. Each strip is one run's turn, drawn from "
                                  f"the arm states the run recorded (arm_frames.npz), not re-simulated.",
            "fig5_paper_actions": f"The paper's three actions, (a) Making Tea, (b) Holding a Flower, (c) Sway and "
                                  f"Twirl, executed in the simulated kitchen and {ON_REQUEST}."}


def summary(runs: list[dict[str, Any]], top: int = 4) -> str:
    """The most chosen actions as JSON lines (what the notebook prints)."""
    return "\n".join(json.dumps({"action": c["label"], "count": c["count"], "robots": c["robots"],
                                 "drawn": [c["run"]["config"]["run_id"], c["turn"]]}) for c in chosen_actions(runs, top))
