"""How varied the month's person is with each phrasing: distinct reactions per 100 turns (issue 38 item 1).

Plays, for each phrasing (``default``: data/adaptation/remarks.yaml and the nine fixed cues; ``files2``:
data/adaptation/remarks2.yaml and data/adaptation/cues2.yaml), one structure-backend month of one person (default
the held-out Tomasz, data/adaptation/held_out/tomasz.yaml) with the full robot, seed 0, no arm, in a temporary runs
folder, and counts over her first 100 turns (all turns, scaled to 100, if the run has fewer) the distinct

* reactions: her cue and the remark she made (``[cue] remark``), the text the phrasing files write;
* cues, and her whole words (composed line and remark), per 100 turns; remarks: distinct of those she said;

and the helpful share the reaction reader reads of those turns. The robot learns from what she shows, so the two
runs' turns may differ after the first day: the counts are of each run's own turns.

First measurement (Tomasz, seed 0, 30 days, 112 turns, the first 100 counted; about 35 s CPU a run on this
2-core machine): default 34 distinct reactions per 100 turns (cues 4, words 34; 20 distinct remarks of 72 said),
remarks2 + cues2 87 (cues 33, words 62; 55 distinct remarks of 70 said); the helpful share the reader reads of
those turns 0.50 and 0.39.

Usage:
    python benchmarks/phrasing.py [--person PATH_OR_ID] [--days N] [--seed S] [--quick] [--out result.json]
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

from robochar.experiments.adaptation import AdaptationConfig, run_adaptation
from robochar.experiments.running.runfolder import read_jsonl

PHRASINGS = {"default": (None, None),
             "files2": ("data/adaptation/remarks2.yaml", "data/adaptation/cues2.yaml")}
PER = 100


def measure(person: str, days: int, seed: int, remarks: str | None, cues: str | None, runs_dir: Path) -> dict:
    """One month's reactions counted (see the module's docstring)."""
    t0 = time.process_time()
    run = run_adaptation(AdaptationConfig(person=person, robot="full", days=days, seed=seed, backend="structure",
                                          arm=False, runs_dir=str(runs_dir), remarks_file=remarks, cues_file=cues))
    rows = read_jsonl(run / "trace.jsonl")
    turns = rows[:PER]
    scale = PER / len(turns)
    said = [r["human"] for r in turns]
    count = lambda texts: round(len(set(texts)) * scale, 1)  # noqa: E731
    return {"run_id": run.name, "turns_played": len(rows), "turns_counted": len(turns),
            "distinct_reactions_per_100": count(f"[{h['cues']}] {h.get('remark', '')}".strip() for h in said),
            "distinct_cues_per_100": count(h["cues"] for h in said),
            "distinct_remarks": len({h["remark"] for h in said if h.get("remark")}),
            "remarks_said": sum(bool(h.get("remark")) for h in said),
            "distinct_words_per_100": count(h["utterance"] for h in said),
            "helpful_share": round(sum(r["adaptation"]["helpful"] for r in turns) / len(turns), 4),
            "cpu_seconds": round(time.process_time() - t0, 1)}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--person", default="data/adaptation/held_out/tomasz.yaml")
    p.add_argument("--days", type=int, default=30, help="days played (30: about 105 turns)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--quick", action="store_true", help="7 days (about 25 turns, counts scaled to 100)")
    p.add_argument("--out", default=None, help="write the numbers as JSON here")
    a = p.parse_args(argv)
    days = 7 if a.quick else a.days
    result = {"person": a.person, "days": days, "seed": a.seed, "backend": "structure", "robot": "full"}
    with tempfile.TemporaryDirectory() as tmp:
        for name, (remarks, cues) in PHRASINGS.items():
            result[name] = m = measure(a.person, days, a.seed, remarks, cues, Path(tmp))
            print(f"{name:8s} remarks={remarks or 'data/adaptation/remarks.yaml'} cues={cues or 'fixed (9)'}: "
                  f"{m['distinct_reactions_per_100']} distinct reactions per 100 turns "
                  f"(cues {m['distinct_cues_per_100']}, words {m['distinct_words_per_100']}; remarks: "
                  f"{m['distinct_remarks']} distinct of {m['remarks_said']} said; {m['turns_counted']} of "
                  f"{m['turns_played']} turns counted); helpful share read {m['helpful_share']}; "
                  f"{m['cpu_seconds']} s CPU", flush=True)
    if a.out:
        Path(a.out).write_text(json.dumps(result, indent=2) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
