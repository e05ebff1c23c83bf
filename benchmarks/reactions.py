"""Agreement of the reaction reader with the hand-labelled reactions (data/judging/reactions/, docs/reactions.md).

Prints, per part, Cohen's kappa of the binary outcome (helpful or not; the one the adaptation experiment counts)
with a seeded bootstrap 95 % interval, accuracy, the three-way kappa, the helpful share by the labels and by the
reader with Wilson intervals, the kappa per source, and the confusion matrix.

Usage:
    python benchmarks/reactions.py [--part dev|test|written ...] [--out result.json]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from robochar.experiments.reaction_agreement import PARTS, evaluate_reactions, load_reactions, report_lines
from robochar.experiments.reaction_judge import load_reaction_lexicon


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--part", nargs="+", default=["dev"], choices=PARTS)
    p.add_argument("--out", default=None, help="write the results (per part, with every item's verdict) as JSON")
    a = p.parse_args(argv)
    out = {"reader": f"rule v{load_reaction_lexicon().version}", "parts": {}}
    for part in a.part:
        res = evaluate_reactions(load_reactions(part))
        out["parts"][part] = res
        print("\n".join(report_lines(part, res)))
    if a.out:
        Path(a.out).write_text(json.dumps(out, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
