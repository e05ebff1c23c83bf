"""Draw the reactions to be labelled by hand (docs/reactions.md) from kept run folders, without labels.

    python tools/sample_reactions.py --seed 0 --per-part 100 --out data/judging/reactions

Reads every ``trace.jsonl`` / ``trace.jsonl.gz`` under ``data/adaptation/runs`` (adaptation months on the
structure backend and on the embedded model) and ``data/recorded`` (the exam week on the embedded model). One item
is one turn: the situation (title, her words and cues before the answer), what she observed of the robot's answer
(speech, action with arguments, whether the arm did it) and her reaction (cues, words). Nothing of her state, her
profile or any provenance is written. Turns showing the same thing (situation kind, speech, action, reaction) are
kept once. The items are shuffled by ``--seed`` and split into ``dev.yaml`` and ``test.yaml`` with the same share
of each source in both.
"""

from __future__ import annotations

import argparse
import gzip
import json
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
SOURCES = {"adaptation_structure": ROOT / "data/adaptation/runs/structure",
           "adaptation_local": ROOT / "data/adaptation/runs/local",
           "exam_week_local": ROOT / "data/recorded"}
#: share of each source among the items of a part
SHARES = {"adaptation_structure": 0.4, "adaptation_local": 0.45, "exam_week_local": 0.15}


def _rows(run: Path):
    for name, opener in (("trace.jsonl", open), ("trace.jsonl.gz", gzip.open)):
        if (run / name).is_file():
            with opener(run / name, "rt", encoding="utf-8") as f:
                for line in f:
                    if line.strip():
                        yield json.loads(line)
            return


def item_of(row: dict, source: str, run: str) -> dict:
    """One labelling item of a trace row (only what a person in the room observes)."""
    step, percept, human = row["step"], row["percept"], row["human"]
    structure = source == "adaptation_structure"
    speech = (step.get("structure_only") or {}).get("speech", "") if structure else step.get("speech", "")
    action = step.get("action") or {}
    success = (row.get("arm") or {}).get("success")
    return {"source": source, "run": run, "scenario_id": row["scenario_id"],
            "situation": {"title": row.get("title", ""), "her_words": percept.get("utterance", ""),
                          "her_cues": percept.get("cues", "")},
            "robot": {"speech": speech or "", "action": action.get("name", "speak_only"),
                      "args": dict(action.get("args") or {}),
                      "arm_did_it": None if success is None else bool(success)},
            "reaction": {"cues": human.get("cues", ""), "words": human.get("utterance", "")}}


def collect() -> dict[str, list[dict]]:
    out: dict[str, list[dict]] = {}
    for source, folder in SOURCES.items():
        seen, items = set(), []
        for run in sorted(p for p in folder.iterdir() if p.is_dir()):
            for row in _rows(run):
                it = item_of(row, source, run.name)
                key = json.dumps([row["scenario_id"].split("-", 1)[-1], it["robot"], it["reaction"]], sort_keys=True)
                if key not in seen:
                    seen.add(key)
                    items.append(it)
        out[source] = items
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--per-part", type=int, default=100)
    p.add_argument("--out", default=str(ROOT / "data/judging/reactions"))
    a = p.parse_args(argv)
    if a.per_part < 1:
        p.error(f"--per-part must be an integer >= 1, got {a.per_part}")
    missing = [f"{name}: {folder}" for name, folder in SOURCES.items() if not folder.is_dir()]
    if missing:
        p.error("source folder(s) of kept runs not found: " + "; ".join(missing))
    rng = np.random.default_rng(a.seed)
    parts: dict[str, list[dict]] = {"dev": [], "test": []}
    for source, items in collect().items():
        k = int(round(SHARES[source] * a.per_part))
        order = rng.permutation(len(items))[: 2 * k]
        for i, j in enumerate(order):
            parts["dev" if i % 2 == 0 else "test"].append(items[j])
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    for part, items in parts.items():
        order = rng.permutation(len(items))
        rows = [{"id": f"{part}-{n:03d}", **items[j]} for n, j in enumerate(order)]
        (out / f"{part}_items.yaml").write_text(yaml.safe_dump(rows, sort_keys=False, allow_unicode=True, width=110),
                                                encoding="utf-8")
        print(f"{part}: {len(rows)} items -> {out / f'{part}_items.yaml'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
