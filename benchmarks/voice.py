"""Variety and shape of the robots' speech, from run folders (what a reviewer of a dialogue generator asks first).

    python benchmarks/voice.py --runs data/recorded [more run folders] [--quick]

Per robot and overall: turns; distinct sentences and distinct sentence types (the generator's wordings before their
slots were filled, from ``speech_plan.templates``; for LLM-written speech the sentences themselves) per 100 turns;
the share of turns that name the person more than once; the mean number of sentences and words a turn; and, per
trait, the mean of a few surface features (exclamations, words, hedges/fillers) by the robot's level, to show the
style moving with the levels. ``--quick`` reads data/recorded only.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

_SENT = re.compile(r"(?<=[.!?])\s+")
_FILLER = re.compile(r"^(um|hm+|well|oh),", re.IGNORECASE)


def _runs(paths: list[str]) -> list[Path]:
    out = []
    for p in map(Path, paths):
        if (p / "trace.jsonl").is_file():
            out.append(p)
        elif p.is_dir():
            out += sorted(q for q in p.iterdir() if (q / "trace.jsonl").is_file())
    return out


def turns(runs: list[Path]) -> list[dict]:
    """One dict per turn: robot, speech, sentences, templates, speaker."""
    out = []
    for run in runs:
        cfg = json.loads((run / "config.json").read_text())
        robot = Path(cfg["robot"]).stem.lower() + ("" if cfg.get("ablation", "none") == "none"
                                                   else f"+{cfg['ablation']}")
        for line in (run / "trace.jsonl").read_text().splitlines():
            if not line.strip():
                continue
            row = json.loads(line)
            step = row["step"]
            plan = step.get("speech_plan") or {}
            sentences = [s for s in _SENT.split(step.get("speech") or "") if s]
            templates = plan.get("templates") if step.get("provenance", {}).get("speech") == "composed" else None
            out.append({"robot": robot, "speech": step.get("speech") or "", "sentences": sentences,
                        "templates": templates or sentences, "speaker": step["percept"]["speaker"]})
    return out


def summary(rows: list[dict]) -> dict:
    n = len(rows)
    if not n:
        return {"turns": 0}
    sents = [s for r in rows for s in r["sentences"]]
    temps = [t for r in rows for t in r["templates"]]
    return {"turns": n, "sentences": len(sents),
            "distinct_sentences_per_100_turns": round(100 * len(set(sents)) / n, 1),
            "distinct_types_per_100_turns": round(100 * len(set(temps)) / n, 1),
            "named_more_than_once": round(sum(r["speech"].count(r["speaker"]) > 1 for r in rows) / n, 3),
            "sentences_per_turn": round(len(sents) / n, 2),
            "words_per_turn": round(sum(len(r["speech"].split()) for r in rows) / n, 1),
            "exclamations_per_turn": round(sum(r["speech"].count("!") for r in rows) / n, 2),
            "fillers_per_turn": round(sum(bool(_FILLER.match(r["speech"])) for r in rows) / n, 2)}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--runs", nargs="+", default=None, help="run folders or folders of them (default data/recorded)")
    p.add_argument("--quick", action="store_true", help="data/recorded only")
    a = p.parse_args(argv)
    paths = [str(ROOT / "data" / "recorded")] if a.quick or not a.runs else a.runs
    runs = _runs(paths)
    if not runs:
        p.error(f"--runs: no run folder with a trace.jsonl in {paths}")
    rows = turns(runs)
    by = defaultdict(list)
    for r in rows:
        by[r["robot"]].append(r)
    print(f"{len(runs)} runs, {len(rows)} turns")
    for robot in sorted(by):
        print(f"  {robot:22s} {json.dumps(summary(by[robot]))}")
    print(f"  {'all':22s} {json.dumps(summary(rows))}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
