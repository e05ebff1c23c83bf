"""Make a blind reader's packet from run folders (../shared/blind-reading.md): items, the story sheet, the key.

    python tools/blind_packet.py answers --runs runs/x runs/y --out readers/one --seed 0
    python tools/blind_packet.py pairs   --runs data/recorded --robots adam bella caleb --out readers/three --seed 0
    python tools/blind_packet.py who     --runs data/recorded --robots adam bella caleb --out readers/four --seed 0

``answers``: one item per answer (a turn of a run): the story's background, the scenario's title and time, what the
person says and shows, the robot's speech and its action in plain words with the arm's result. ``pairs``: per turn
of the named robots, our answer beside the paper's own answer of the same robot (the ``reference`` block), in a
random order, with the personality's Table I description. ``who``: the answers of the named robots shuffled, with
the three descriptions, to name the personality and rate the five traits. Items have opaque ids; the key (which
run, robot, seed and scenario each id is; which side of a pair is ours) goes to ``--key`` (default
``<out>.key.yaml``, outside the reader's folder). Nothing of the trace (provenance, perception, appraisal, memory,
judge) reaches the reader. The story sheet holds, per scenario, what the person means, what they need and the facts
a robot with memory could know (the scenario file's gold, written before any robot ran).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from robochar.experiments import load_scenario_file  # noqa: E402
from robochar.personality import load_personality  # noqa: E402

KINDS = ("answers", "pairs", "who")


def _trace(run: Path) -> list[dict]:
    return [json.loads(line) for line in (run / "trace.jsonl").read_text().splitlines() if line.strip()]


def _config(run: Path) -> dict:
    return json.loads((run / "config.json").read_text())


def action_words(space, name: str, args: dict) -> str:
    """The action as a person sees it: its description and its arguments in words."""
    spec = space.actions[name]
    text = spec.description.rstrip(".")
    parts = []
    for k, v in (args or {}).items():
        desc = space.objects.get(v, {}).get("description") if isinstance(v, str) else None
        parts.append(f"{k.replace('_', ' ')}: {str(v).replace('_', ' ')}" + (f" ({desc})" if desc else ""))
    return text + (f" ({'; '.join(parts)})" if parts else "")


def _arm(row: dict) -> str:
    arm = row.get("arm")
    if arm is None:
        return "not executed"
    return "done" if arm.get("success") else f"failed ({arm.get('reason') or 'no reason given'})"


def story_sheet(sfile) -> dict:
    """Per scenario: what the person means, what they need, the facts a robot with memory could know."""
    return {"story": sfile.title or sfile.name, "background": sfile.background.strip(),
            "scenarios": [{"id": sc.id, "title": sc.title, "time": sc.label or f"day {sc.time.day}, {sc.time.hour:g} h",
                           "means": sc.gold.intended_meaning, "needs": sc.human.needs,
                           "facts_a_robot_with_memory_could_know": [f.fact for f in sc.gold.needed_facts]}
                          for sc in sfile.scenarios]}


def _situation(sfile, sc) -> dict:
    return {"story": sfile.name, "scenario": sc.title, "time": sc.label or f"day {sc.time.day}",
            "person": sfile.human.name, "says": sc.utterance, "shows": sc.cues}


def _runs(paths: list[str], robots: list[str] | None) -> list[Path]:
    out = []
    for p in paths:
        p = Path(p)
        cands = [p] if (p / "trace.jsonl").is_file() else sorted(q for q in p.iterdir() if (q / "trace.jsonl").is_file())
        for run in cands:
            cfg = _config(run)
            robot = f"{Path(cfg['robot']).stem.lower()}" + ("" if cfg.get("ablation", "none") == "none"
                                                            else f"+{cfg['ablation']}")
            if robots is None or robot in robots:
                out.append(run)
    return out


def _robot(cfg: dict) -> str:
    return Path(cfg["robot"]).stem.lower() + ("" if cfg.get("ablation", "none") == "none" else f"+{cfg['ablation']}")


def _description(name: str) -> str:
    p = load_personality(name)
    levels = ", ".join(f"{t}: {lv}" for t, lv in p.traits.as_labels().items())
    return f"{p.name}: {levels}. {', '.join(p.extra_specification)}. {p.description}".strip()


def answers(runs: list[Path], rng) -> tuple[list, list, dict]:
    items, key, sheets = [], [], {}
    for run in runs:
        cfg = _config(run)
        sfile = load_scenario_file(ROOT / cfg["scenario_file"])
        sheets[sfile.name] = story_sheet(sfile)
        space = sfile.action_space()
        for row in _trace(run):
            sc = sfile.get(row["scenario_id"])
            step = row["step"]
            items.append({**_situation(sfile, sc), "robot_says": step["speech"],
                          "robot_does": action_words(space, step["action"]["name"], step["action"]["args"]),
                          "arm": _arm(row)})
            key.append({"run": run.name, "robot": _robot(cfg), "seed": cfg["seed"], "scenario": sc.id})
    return items, key, sheets


def pairs(runs: list[Path], rng) -> tuple[list, list, dict]:
    items, key, sheets = [], [], {}
    for run in runs:
        cfg = _config(run)
        robot = _robot(cfg)
        sfile = load_scenario_file(ROOT / cfg["scenario_file"])
        sheets[sfile.name] = story_sheet(sfile)
        space = sfile.action_space()
        for row in _trace(run):
            sc = sfile.get(row["scenario_id"])
            ref = next((r for r in sc.reference if r.robot == robot), None)
            if ref is None:
                continue
            step = row["step"]
            ours = {"says": step["speech"], "does": action_words(space, step["action"]["name"],
                                                                 step["action"]["args"])}
            paper = {"says": ref.speech, "does": ref.action_text or action_words(space, ref.action.name,
                                                                                 ref.action.args)}
            first = "ours" if rng.random() < 0.5 else "paper"
            a, b = (ours, paper) if first == "ours" else (paper, ours)
            items.append({**_situation(sfile, sc), "personality": _description(robot.split("+")[0]),
                          "answer_A": a, "answer_B": b})
            key.append({"run": run.name, "robot": robot, "seed": cfg["seed"], "scenario": sc.id,
                        "A": first, "B": "paper" if first == "ours" else "ours"})
    return items, key, sheets


def who(runs: list[Path], rng) -> tuple[list, list, dict]:
    items, key, sheets = answers(runs, rng)
    for it in items:
        it.pop("arm", None)
    return items, key, sheets


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("kind", help=f"one of {', '.join(KINDS)}")
    p.add_argument("--runs", nargs="+", required=True, help="run folders or folders of run folders")
    p.add_argument("--robots", nargs="+", default=None, help="robots to take (adam, caleb+no_memory, ...)")
    p.add_argument("--out", required=True, help="the reader's folder (created)")
    p.add_argument("--key", default=None, help="where the key goes (default: <out>.key.yaml)")
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args(argv)
    if a.kind not in KINDS:
        p.error(f"kind must be one of {', '.join(KINDS)}; got {a.kind!r}")
    runs = _runs(a.runs, a.robots)
    if not runs:
        p.error(f"--runs: no run folder with a trace.jsonl in {a.runs} for robots {a.robots}")
    rng = np.random.default_rng(a.seed)
    items, key, sheets = {"answers": answers, "pairs": pairs, "who": who}[a.kind](runs, rng)
    order = rng.permutation(len(items))
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    ids = [f"{a.kind[0]}{i + 1:03d}" for i in range(len(items))]
    shuffled = [{"id": ids[n], **items[i]} for n, i in enumerate(order)]
    (out / "items.yaml").write_text(yaml.safe_dump({"items": shuffled}, sort_keys=False, allow_unicode=True,
                                                   width=110))
    (out / "story_sheets.yaml").write_text(yaml.safe_dump({"stories": list(sheets.values())}, sort_keys=False,
                                                          allow_unicode=True, width=110))
    keyfile = Path(a.key) if a.key else out.with_name(out.name + ".key.yaml")
    keyfile.write_text(yaml.safe_dump({"kind": a.kind, "seed": a.seed, "runs": [str(r) for r in runs],
                                       "key": {ids[n]: key[i] for n, i in enumerate(order)}}, sort_keys=False))
    print(f"{len(shuffled)} items -> {out}/items.yaml; key -> {keyfile}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
