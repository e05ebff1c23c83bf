"""Agreement of the judges with the hand-labelled answer set (data/judging/, rubric in docs/judging.md).

Prints, per outcome (meaning, emotion acknowledged, needed facts used, fits), Cohen's kappa with a seeded bootstrap
95 % interval over answers and accuracy with its Wilson interval (meaning also the precision of "shown" and the
recall of "misread"), the share of generic-sympathy answers credited with meaning "shown", and marks an outcome whose
kappa is below the bar (0.7) "not measured by this judge". Several --judge options are printed side by side.

Judges: ``rule`` (robochar.experiments.judging.judge.judge_answer, with the offline MiniLM embedder unless --no-embeddings)
and LLM judges by spec: ``openai:<model>`` (with --base-url or ROBOCHAR_LLM_BASE_URL for a local server),
``ollama:<model>``, ``local`` (the embedded SmolLM2-135M; expect low agreement).

Usage:
    python benchmarks/judge.py [--part dev|test|all] [--judge rule] [--judge openai:<model> ...] [--quick]
                               [--no-embeddings] [--out result.json] [--markdown table.md]
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

from robochar.experiments.judging.judge_agreement import (AgreementConfig, FunctionJudge, evaluate, load_answers,
                                                  report_markdown)

#: Labelled parts: `dev` and `test` designed rule v2 (rule v1 was designed on `dev` and scored on `test`); `test2` is
#: held out for rule v2 (docs/judging.md).
PARTS = {"dev": ("dev",), "test": ("test",), "test2": ("test2",), "design": ("dev", "test"),
         "all": ("dev", "test", "test2")}
#: Answers per scenario file with --quick.
QUICK_N = 5


def make_judge(spec: str, args: argparse.Namespace):
    """The judge object of a --judge value."""
    if spec == "rule":
        from robochar.experiments.judging.judge import judge_answer

        embedder = None
        if not args.no_embeddings:
            from robochar.experiments.results.metrics import default_embedder

            embedder = default_embedder()
        return FunctionJudge(judge_answer, name="rule" if embedder else "rule (no embeddings)", embedder=embedder)
    from robochar.experiments.judging.llm_judge import LLMJudge

    return LLMJudge(spec, call_log=args.call_log, base_url=args.base_url)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--part", choices=sorted(PARTS), default=None,
                        help="which labelled part (default test2, the held-out part of the current judge; dev with "
                             "--quick, so `make bench` never scores a held-out part)")
    parser.add_argument("--judge", action="append", default=None,
                        help="rule (default), openai:<model>, ollama:<model> or local; repeat to compare")
    parser.add_argument("--quick", action="store_true", help=f"the first {QUICK_N} answers per scenario file")
    parser.add_argument("--no-embeddings", action="store_true", help="rule judge without the sentence embedder")
    parser.add_argument("--base-url", default=None, help="server address of an openai:/ollama: judge")
    parser.add_argument("--call-log", type=Path, default=None, help="JSONL log of the LLM judges' requests")
    parser.add_argument("--seed", type=int, default=0, help="bootstrap seed")
    parser.add_argument("--out", type=Path, default=None, help="also write the results as JSON here")
    parser.add_argument("--markdown", type=Path, default=None, help="also write the tables here")
    args = parser.parse_args()
    if args.part is None:
        args.part = "dev" if args.quick else "test2"
    answers = load_answers(PARTS[args.part])
    if args.quick:
        by_file: dict[str, list] = {}
        for answer in answers:
            by_file.setdefault(answer.file, []).append(answer)
        answers = [a for group in by_file.values() for a in group[:QUICK_N]]
    files = sorted({a.file for a in answers})
    print(f"labelled answers: part {args.part}, n={len(answers)} ({', '.join(files)})" + (" [quick]" * args.quick))
    results = []
    for spec in args.judge or ["rule"]:
        judge = make_judge(spec, args)
        start = time.perf_counter()
        on_error = "raise" if spec == "rule" else "skip"  # an LLM judge's invalid reply is counted, not fatal
        result = evaluate(judge, answers, AgreementConfig(seed=args.seed), on_error=on_error)
        elapsed = time.perf_counter() - start
        print(f"judge {result['judge']}: {result['n_answers']} answers judged in {elapsed:.1f} s, "
              f"{len(result['failed'])} failed")
        for fail in result["failed"][:5]:
            print(f"  failed {fail['id']}: {fail['error'][:200]}")
        result["seconds"] = round(elapsed, 3)
        results.append(result)
    table = report_markdown(results)
    print()
    print(table)
    if args.out:
        args.out.write_text(json.dumps({"part": args.part, "quick": args.quick, "results": results}, indent=2),
                            encoding="utf-8")
    if args.markdown:
        args.markdown.write_text(table + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
