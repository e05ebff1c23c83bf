"""Agreement of the reaction readers with the hand-labelled reactions (data/judging/reactions/, docs/reactions.md).

Prints, per part and reader, Cohen's kappa of the binary outcome (helpful or not; the one the adaptation experiment
counts) with a seeded bootstrap 95 % interval, accuracy, the three-way kappa, the helpful share by the labels and by
the reader with Wilson intervals, the kappa per source or kind, and the confusion matrix.

Readers: ``rule`` (robochar.experiments.judging.reaction_judge, the default), ``learned`` (robochar.experiments.judging.
learned_reaction_reader, trained on dev, test, written and written2) and LLM readers by spec: ``openai:<model>``
(with --base-url or ROBOCHAR_LLM_BASE_URL for a local server), ``ollama:<model>``, ``local`` (the embedded
SmolLM2-135M; expect low agreement).

Usage:
    python benchmarks/reactions.py [--part dev|test|written|written2|written3 ...] [--reader rule|learned]
                                   [--reader openai:<m> ...]
                                   [--limit N] [--call-log calls.jsonl] [--out result.json]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from robochar.experiments.judging.reaction_agreement import (PARTS, evaluate_reactions, load_reactions, report_lines,
                                                     rule_reader)
from robochar.experiments.judging.reaction_judge import load_reaction_lexicon


def make_reader(spec: str, args: argparse.Namespace):
    """(name, reader of one item) for a --reader value."""
    if spec == "rule":
        return f"rule v{load_reaction_lexicon().version}", rule_reader
    if spec == "learned":
        from robochar.experiments.judging.learned_reaction_reader import TRAIN_PARTS, LearnedReactionReader

        seen = sorted(set(args.part or []) & set(TRAIN_PARTS))
        if seen:
            print(f"note: the learned reader was trained on {', '.join(seen)}; its agreement there is not a score",
                  file=sys.stderr)
        reader = LearnedReactionReader()
        return reader.name, reader.read_item
    from robochar.experiments.judging.llm_reaction_reader import LLMReactionReader

    extra = {"base_url": args.base_url} if args.base_url else {}
    reader = LLMReactionReader(spec, call_log=args.call_log, **extra)
    return reader.name, reader.read_item


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--part", nargs="+", default=["dev"], choices=PARTS)
    p.add_argument("--reader", action="append", default=None, help="rule (default) or an LLM spec; repeatable")
    p.add_argument("--base-url", default=None)
    p.add_argument("--call-log", default=None, help="JSONL log of the LLM readers' requests")
    p.add_argument("--limit", type=int, default=None, help="only the first N items of each part")
    p.add_argument("--out", default=None, help="write the results (per part, with every item's verdict) as JSON")
    a = p.parse_args(argv)
    if a.limit is not None and a.limit < 1:
        p.error(f"--limit must be an integer >= 1, got {a.limit}")
    specs = a.reader or ["rule"]
    readers = [make_reader(s, a) for s in specs]
    out: dict = {"reader": readers[0][0], "parts": {}} if len(readers) == 1 else {"readers": {}}
    for name, reader in readers:
        for part in a.part:
            items = load_reactions(part)[: a.limit]
            t0 = time.perf_counter()
            res = evaluate_reactions(items, reader)
            print(f"[{name}, {time.perf_counter() - t0:.1f} s]")
            print("\n".join(report_lines(part, res)))
            if len(readers) == 1:
                out["parts"][part] = res
            else:
                out["readers"].setdefault(name, {})[part] = res
    if a.out:
        Path(a.out).write_text(json.dumps(out, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
