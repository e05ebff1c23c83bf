"""Read her reactions in kept adaptation runs again with the current reaction reader, without playing them again.

    python tools/rescore_adaptation_runs.py data/adaptation/runs/structure data/adaptation/runs/local

The robot never sees how a turn is counted, so counting it anew changes no choice of the run. For every finished run
folder under the given roots, each turn's outcome (``helpful``, ``reaction_read``, ``reaction_rule``,
``state_better``) is recomputed from the trace's ``human`` entry (her cues and words) and the turn's ``direction``
(:func:`robochar.experiments.judging.adaptation_metrics.turn_outcome`), in ``trace.jsonl[.gz]`` and in the days of
``adaptation.jsonl``; ``metrics.json``'s summary is recomputed from the days and gets
``rescored: {"reader", "git_sha"}``. Everything else of the folder is left as it was.
"""

from __future__ import annotations

import gzip
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from robochar.experiments.running import runfolder as rf  # noqa: E402
from robochar.experiments.judging.adaptation_metrics import reader_name, summarise, turn_outcome  # noqa: E402


def _read(path: Path) -> list[dict]:
    opener = gzip.open if path.suffix == ".gz" else open
    with opener(path, "rt", encoding="utf-8") as f:
        return [json.loads(line) for line in f if line.strip()]


def _write(path: Path, rows: list[dict]) -> None:
    text = "".join(json.dumps(r, sort_keys=False) + "\n" for r in rows)
    if path.suffix == ".gz":
        with gzip.GzipFile(path, "wb", mtime=0) as f:
            f.write(text.encode("utf-8"))
    else:
        path.write_text(text, encoding="utf-8")


def rescore(run: Path, sha: str) -> dict:
    """Re-read one run folder's turns; returns its new summary."""
    trace_path = next(p for p in (run / "trace.jsonl.gz", run / "trace.jsonl") if p.is_file())
    rows = _read(trace_path)
    per_day: dict[int, list[dict]] = {}
    for row in rows:
        turn = row["adaptation"]
        out = turn_outcome(row["human"], turn["direction"])
        row["adaptation"] = {**{k: v for k, v in turn.items() if k not in out and k != "score"}, **out,
                             "score": turn["score"]}
        per_day.setdefault(row["time"]["day"], []).append(row["adaptation"])
    days = _read(run / "adaptation.jsonl")
    for d in days:
        turns = per_day[d["day"]]
        if len(turns) != d["turns"]:
            raise ValueError(f"{run}: day {d['day']} has {d['turns']} turns but the trace {len(turns)}")
        d["helpful"] = sum(t["helpful"] for t in turns)
        d["helpful_share"] = round(d["helpful"] / d["turns"], 4)
        d["state_better"] = sum(t["state_better"] for t in turns)
    metrics = json.loads((run / rf.METRICS_FILE).read_text(encoding="utf-8"))
    summary = summarise(days, metrics["summary"]["change_day"])
    counted_by = metrics.get("rescored", {}).get("reader") or metrics["summary"].get("reader")
    if counted_by == reader_name() and summary == metrics["summary"] and days == _read(run / "adaptation.jsonl"):
        return summary  # counted by this reader already: nothing to write
    metrics["summary"] = summary
    metrics["rescored"] = {"reader": reader_name(), "git_sha": sha}
    _write(trace_path, rows)
    _write(run / "adaptation.jsonl", days)
    rf.write_json(run / rf.METRICS_FILE, metrics)
    return metrics["summary"]


def main(argv: list[str]) -> int:
    if not argv:
        print(__doc__.split("\n\n")[1].strip(), file=sys.stderr)
        return 2
    sha = rf.git_info()["sha"]
    for root in map(Path, argv):
        if not root.is_dir():
            print(f"{root}: not a folder of run folders", file=sys.stderr)
            return 2
        runs = sorted(p for p in root.iterdir()
                      if (p / rf.DONE_MARKER).is_file() and (p / "adaptation.jsonl").is_file())
        if not runs:
            print(f"{root}: no finished adaptation run", file=sys.stderr)
            return 2
        for run in runs:
            s = rescore(run, sha)
            print(f"{run.name}: helpful {s['first_week_helpful']} -> {s['last_week_helpful']} "
                  f"(state better {s['first_week_state_better']} -> {s['last_week_state_better']})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
