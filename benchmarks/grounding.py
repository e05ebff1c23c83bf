"""Grounding benchmark: are the robot's choices grounded in requests, perception and memory? Prints numbers.

Usage:
    python benchmarks/grounding.py --runs data/recorded                     # runs already made (any story)
    python benchmarks/grounding.py --play data/scenarios/night_shift.yaml data/scenarios/allotment.yaml \\
        --runs-dir runs/grounding --seeds 0                                 # play the sweep's robots first
    python benchmarks/grounding.py --play ... --no-arm --out grounding.json

Per story and robot: request read and honoured (turns whose gold names a request), facts used (turns that need
one), action fit (every turn), and the share of turns whose speech contradicts the robot's own perception; as the
speech ran and structure only (the same action). Measures: :mod:`robochar.experiments.results.grounding_eval`.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from robochar.experiments.results.grounding_eval import fmt_rate, run_turns, summarise  # noqa: E402
from robochar.experiments.world.scenarios import load_scenario_file  # noqa: E402


def play(files: list[str], runs_dir: Path, seeds: list[str], arm: bool, robots: list[str] | None) -> None:
    """Run the sweep on each story file into ``runs_dir/<story>`` (resumable: finished runs are kept)."""
    for f in files:
        cmd = [sys.executable, "-m", "robochar.experiments", "--scenario-file", f, "--runs-dir",
               str(runs_dir / Path(f).stem), "--seeds", *seeds, "--no-figures", "--workers", "1"]
        cmd += [] if arm else ["--no-arm"]
        cmd += ["--robots", *robots] if robots else []
        print("+", " ".join(cmd), flush=True)
        subprocess.run(cmd, check=True, cwd=ROOT)


def run_dirs(paths: list[Path]) -> list[Path]:
    """Finished run folders under ``paths`` (a folder with ``metrics.json`` and ``trace.jsonl``)."""
    out = []
    for p in paths:
        out += sorted({m.parent for m in p.rglob("metrics.json") if (m.parent / "trace.jsonl").exists()})
    return out


def main(argv: list[str] | None = None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", nargs="*", default=[], help="folders holding run folders to measure")
    ap.add_argument("--play", nargs="*", default=[], help="story files to play with the sweep first")
    ap.add_argument("--runs-dir", default="runs/grounding", help="where --play writes its runs")
    ap.add_argument("--seeds", nargs="+", default=["0"])
    ap.add_argument("--robots", nargs="+", default=None, help="the sweep's --robots (default: its five)")
    ap.add_argument("--no-arm", action="store_true")
    ap.add_argument("--out", default=None, help="write the summary as JSON here")
    args = ap.parse_args(argv)
    runs_dir = (ROOT / args.runs_dir) if not Path(args.runs_dir).is_absolute() else Path(args.runs_dir)
    if args.play:
        play(args.play, runs_dir, args.seeds, not args.no_arm, args.robots)
    roots = [Path(r) for r in args.runs] + ([runs_dir / Path(f).stem for f in args.play] if args.play else [])
    if not roots:
        ap.error("give --runs or --play")
    files: dict[str, object] = {}
    groups: dict[tuple[str, str], list[dict]] = defaultdict(list)
    for d in run_dirs(roots):
        metrics = json.loads((d / "metrics.json").read_text())
        path = json.loads((d / "config.json").read_text())["scenario_file"]
        local = ROOT / "data" / "scenarios" / Path(path).name  # judged by this checkout's gold, as the figures are
        path = str(local if local.is_file() else path)
        if path not in files:
            files[path] = load_scenario_file(path)
        story = files[path].name
        label = metrics["robot"] + ("" if metrics["ablation"] == "none" else f"+{metrics['ablation']}")
        turns = run_turns(d, files[path])
        groups[(story, label)] += turns
        groups[(story, "all robots")] += turns
    result = {}
    cols = ("request_honoured", "fact_used", "facts_used", "action_fit", "action_fit_full", "contradicts_perception")
    for story in sorted({s for s, _ in groups}):
        print(f"\n## {story}\n")
        print("| robot | turns | request read | " + " | ".join(f"{c} (ran / structure only)" for c in cols) + " |")
        print("|---|---|---|" + "---|" * len(cols))
        for (s, label), turns in sorted(groups.items(), key=lambda kv: (kv[0][1] == "all robots", kv[0][1])):
            if s != story:
                continue
            summ = summarise(turns)
            result[f"{story}/{label}"] = summ
            cells = [f"{fmt_rate(summ['ran'][c])} / {fmt_rate(summ['structure_only'][c])}" for c in cols]
            print(f"| {label} | {summ['turns']} | {fmt_rate(summ['request_read'])} | " + " | ".join(cells) + " |")
    if args.out:
        Path(args.out).write_text(json.dumps(result, indent=1))
    return result


if __name__ == "__main__":
    main()
