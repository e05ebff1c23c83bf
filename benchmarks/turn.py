"""Cost of one character turn, call by call: where the LLM time goes and how far it is from what the model can do.

Runs the first ``--turns`` scenarios of data/scenarios/exam_week.yaml through one character per ``--robots`` entry
with memory on (a real chromadb store in a temporary folder) on the backend of ROBOCHAR_LLM (default: the embedded
SmolLM2-135M). The model, the embedder and the perception prototypes are loaded before timing.

On the embedded model every call is broken down with llama.cpp's counters: prompt tokens evaluated vs reused from
the KV cache, prompt seconds, completion tokens, decode seconds, and the rest of the call (sampling, the JSON-schema
grammar, the chat template, Python). Next to each call's actual time it prints its *limit*: its prompt tokens at the
model's unconstrained prompt rate plus its completion tokens at the unconstrained decode rate, both measured in the
same run on a separate context (a batched prompt evaluation and single-token decodes, no sampling, no grammar;
repeated between turns, medians used), and the ratio actual/limit. The machine is shared, so seconds are noisy; the
ratio is not (both sides see the same load). A ratio below 1 means the KV cache saved more than the rest cost.

``--grammar-probe`` re-sends the last appraisal and action requests twice more: as they are, and as a plain decode
of the same number of tokens without the grammar, and prints the difference (the grammar's cost).

The pipeline's overhead (perception, retrieval, schema building, validation, emotion, memory writes) must stay under
10% of the LLM time. Reply quality: calls valid at the first attempt, repairs, fallbacks, and text the pipeline had
to compose because the LLM's was unusable.

Usage:
    python benchmarks/turn.py [--robots Caleb] [--turns 2] [--slots 4] [--n-batch 512] [--json out.json] [--quick]
                              [--action-prompt continuation] [--exact-history]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
from llm_local import raw_rates  # noqa: E402  (benchmarks/ is not a package)

from robochar import DATA_DIR  # noqa: E402
from robochar.prompts.action import ACTION_PROMPTS  # noqa: E402
from robochar.character import Character, CharacterConfig  # noqa: E402
from robochar.util.clock import SimTime  # noqa: E402
from robochar.llm import StructuredLLM, make_chat_model  # noqa: E402
from robochar.memory import MemoryStore  # noqa: E402
from robochar.percept import Percept  # noqa: E402
from robochar.perception import Perception  # noqa: E402
from robochar.personality import load_personality  # noqa: E402

QUALITY_NOTES = ("composed from structure", "read from perception", "fallback", "fell back", "repaired", "salvaging")


def scenario_percepts(n: int) -> list[Percept]:
    story = yaml.safe_load((DATA_DIR / "scenarios" / "exam_week.yaml").read_text(encoding="utf-8"))
    scene = story["scene_objects"]
    out = []
    for sc in story["scenarios"][:n]:
        t = SimTime(int(sc["time"]["day"]), float(sc["time"]["hour"]))
        out.append(Percept(story["human"]["name"], sc["utterance"], sc.get("cues", ""), story.get("location", "kitchen"),
                           t, list(sc.get("scene_objects", scene))))
    return out


def local_chat(args):
    """The embedded chat model configured by the command line (the levers), or the ROBOCHAR_LLM backend."""
    chat = make_chat_model(seed=args.seed)
    if chat._llm_type != "llamacpp-local":
        return chat
    return chat.model_copy(update={"n_slots": args.slots, "n_batch": args.n_batch, "n_ubatch": args.n_ubatch or
                                   args.n_batch, "flash_attn": args.flash_attn,
                                   "grammar_check_first": not args.grammar_everywhere,
                                   "fill_structure": not args.no_fill, "jump_enums": not args.no_jump_enums,
                                   "exact_history": args.exact_history})


class RateMeter:
    """Unconstrained prompt/decode rates, measured on a context of its own with the same configuration."""

    def __init__(self, chat, prompt_tokens: int, decode_tokens: int) -> None:
        self.llama = chat.pool().load_context()
        self.prompt_tokens, self.decode_tokens = prompt_tokens, decode_tokens
        self.samples: list[dict] = []

    def measure(self) -> dict:
        self.samples.append(raw_rates(self.llama, self.prompt_tokens, self.decode_tokens))
        return self.samples[-1]

    def median(self) -> dict:
        return {k: statistics.median(s[k] for s in self.samples) for k in ("prompt_tps", "decode_tps")}


def call_rows(trace, stats, rates: dict | None) -> list[dict]:
    """One row per LLM call of a turn: the call log's fields plus the local counters and the limit."""
    rows = []
    for i, call in enumerate(trace.llm_calls):
        row = {"turn": trace.step, "stage": call["stage"], "attempt": call["attempt"], "ok": call["ok"],
               "prompt_tokens": call["prompt_tokens"], "completion_tokens": call["completion_tokens"],
               "actual_s": call["latency_s"]}
        if stats is not None and i < len(stats):
            row.update({k: v for k, v in stats[i].to_dict().items() if k not in ("prompt_tokens", "completion_tokens")})
        if rates:
            row["limit_s"] = row["prompt_tokens"] / rates["prompt_tps"] + row["completion_tokens"] / rates["decode_tps"]
            row["ratio"] = row["actual_s"] / row["limit_s"]
        rows.append(row)
    return rows


def print_calls(rows: list[dict]) -> None:
    head = (f"{'turn':>4} {'stage':<10} {'att':>3} {'prompt':>6} {'reused':>6} {'evald':>5} {'prompt_s':>8} "
            f"{'compl':>5} {'decode_s':>8} {'other_s':>7} {'actual_s':>8} {'limit_s':>7} {'ratio':>5}")
    print(head)
    for r in rows:
        print(f"{r['turn']:>4} {r['stage']:<10} {r['attempt']:>3} {r['prompt_tokens']:>6} {r.get('reused_tokens', 0):>6} "
              f"{r.get('evaluated_tokens', r['prompt_tokens']):>5} {r.get('prompt_s', float('nan')):>8.2f} "
              f"{r['completion_tokens']:>5} {r.get('decode_s', float('nan')):>8.2f} {r.get('other_s', float('nan')):>7.2f} "
              f"{r['actual_s']:>8.2f} {r.get('limit_s', float('nan')):>7.2f} {r.get('ratio', float('nan')):>5.2f}")


class RecordingLLM(StructuredLLM):
    """StructuredLLM that remembers the last first-attempt request of each stage (messages and JSON schema)."""

    def __init__(self, chat) -> None:
        super().__init__(chat)
        self.last: dict[str, tuple[list, dict]] = {}

    def _invoke(self, stage, messages, json_schema):
        self.last.setdefault(stage, (messages, json_schema))
        if len(messages) <= 2:
            self.last[stage] = (messages, json_schema)
        return super()._invoke(stage, messages, json_schema)


def grammar_probe(chat, llm: RecordingLLM) -> list[dict]:
    """Re-send the last appraisal and action requests with the schema grammar and as a plain decode (no grammar)
    of as many tokens; the prompt is cached for both, so the difference is the grammar's sampling cost."""
    out = []
    for stage in ("appraisal", "action"):
        if stage not in llm.last:
            continue
        messages, schema = llm.last[stage]
        chat.invoke(messages, response_format={"type": "json_object", "schema": schema})
        g = chat.call_stats[-1]
        chat.invoke(messages, max_tokens=g.completion_tokens)
        p = chat.call_stats[-1]
        out.append({"stage": stage, "plain_tokens": p.completion_tokens, "plain_decode_s": p.decode_s,
                    "plain_other_s": p.other_s, "grammar_tokens": g.completion_tokens, "grammar_decode_s": g.decode_s,
                    "grammar_other_s": g.other_s, "grammar_other_s_per_token": g.other_s / max(1, g.completion_tokens),
                    "plain_other_s_per_token": p.other_s / max(1, p.completion_tokens)})
    return out


def quality(traces) -> dict:
    calls = [c for t in traces for c in t.llm_calls]
    first = [c for c in calls if c["attempt"] == 0]
    notes = [n for t in traces for n in t.notes]
    return {"calls": len(calls), "first_attempt_valid": sum(1 for c in first if c["ok"]), "first_attempts": len(first),
            "repairs": len(calls) - len(first),
            **{f"notes_{k.replace(' ', '_')}": sum(1 for n in notes if k in n) for k in QUALITY_NOTES}}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", default="Caleb", help="comma-separated robots, each runs --turns scenarios")
    parser.add_argument("--turns", type=int, default=2)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--slots", type=int, default=4, help="llama.cpp contexts kept (1: one shared context)")
    parser.add_argument("--n-batch", type=int, default=512)
    parser.add_argument("--n-ubatch", type=int, default=0, help="default: --n-batch")
    parser.add_argument("--flash-attn", action="store_true")
    parser.add_argument("--no-fill", action="store_true",
                        help="decode the whole reply under one grammar instead of filling the schema's values")
    parser.add_argument("--no-jump-enums", action="store_true",
                        help="decode every token of an enum value instead of forcing it once the choice is made")
    parser.add_argument("--grammar-everywhere", action="store_true",
                        help="llama-cpp-python's sampler chain: the grammar over the whole vocabulary at every token")
    parser.add_argument("--rate-tokens", type=int, default=512, help="prompt tokens of each rate measurement")
    parser.add_argument("--grammar-probe", action="store_true", help="measure the grammar against a plain decode")
    parser.add_argument("--action-prompt", default=CharacterConfig.action_prompt, choices=ACTION_PROMPTS,
                        help="layout of the turn's two calls (CharacterConfig.action_prompt)")
    parser.add_argument("--exact-history", action="store_true",
                        help="give the model's replies back as the tokens it sampled (ChatLlamaCppLocal.exact_history)")
    parser.add_argument("--json", help="also write the numbers to this file")
    parser.add_argument("--quick", action="store_true", help="one turn, short rate measurements (CI)")
    args = parser.parse_args()
    if args.quick:
        args.turns, args.rate_tokens = 1, 128

    chat = local_chat(args)
    local = chat._llm_type == "llamacpp-local"
    t0 = time.perf_counter()
    meter = RateMeter(chat, args.rate_tokens, 16 if args.quick else 32) if local else None
    if local:
        chat.pool().first()
    load_s = time.perf_counter() - t0
    t0 = time.perf_counter()
    perception = Perception()
    perception.analyse("warm up", "Looks calm.")
    perception_init_s = time.perf_counter() - t0
    llm = RecordingLLM(chat)
    if meter:
        meter.measure()
    rows, turns, traces = [], [], []
    run_start = time.perf_counter()
    for robot in args.robots.split(","):
        with tempfile.TemporaryDirectory() as folder:
            store = MemoryStore(folder, robot=robot.lower())
            store.retrieve("warm up", now=SimTime(1, 0.0), k=1)
            ch = Character(load_personality(robot), llm, memory=store,
                           config=CharacterConfig(action_prompt=args.action_prompt), seed=args.seed, perception=perception)
            for p in scenario_percepts(args.turns):
                n_stats = len(chat.call_stats) if local else 0
                trace = ch.step(p)
                traces.append(trace)
                stats = chat.call_stats[n_stats:] if local else None
                if meter:
                    meter.measure()
                calls = call_rows(trace, stats, meter.median() if meter else None)
                for c in calls:
                    c["robot"] = robot
                rows += calls
                turns.append({"robot": robot, "turn": trace.step, "time": str(p.time), "calls": len(calls),
                              "llm_s": trace.timing["llm_s"], "pipeline_s": trace.timing["pipeline_s"],
                              "total_s": trace.timing["total_s"], "limit_s": sum(c.get("limit_s", 0.0) for c in calls),
                              "action": trace.action.name, "speech": trace.speech})
                t = turns[-1]
                print(f"{robot} turn {t['turn']} ({t['time']}): {t['calls']} calls, LLM {t['llm_s']:.2f} s "
                      f"(limit {t['limit_s']:.2f} s), pipeline {t['pipeline_s']:.3f} s -> {t['action']} "
                      f"{t['speech']!r}", flush=True)
    run_s = time.perf_counter() - run_start
    rates = meter.median() if meter else None
    if rates:  # final limits with the run's medians
        for r in rows:
            r["limit_s"] = r["prompt_tokens"] / rates["prompt_tps"] + r["completion_tokens"] / rates["decode_tps"]
            r["ratio"] = r["actual_s"] / r["limit_s"]
    print_calls(rows)
    probe = grammar_probe(chat, llm) if args.grammar_probe and local else []
    for g in probe:
        print(f"grammar probe {g['stage']}: other_s/token with grammar {g['grammar_other_s_per_token']*1000:.1f} ms, "
              f"plain {g['plain_other_s_per_token']*1000:.1f} ms; decode_s {g['grammar_decode_s']:.2f} vs "
              f"{g['plain_decode_s']:.2f} ({g['grammar_tokens']} vs {g['plain_tokens']} tokens)")
    llm_turns = [t["llm_s"] for t in turns]
    by_stage = {}
    for stage in sorted({r["stage"] for r in rows}):
        sel = [r for r in rows if r["stage"] == stage]
        by_stage[stage] = {"calls": len(sel), "median_actual_s": statistics.median(r["actual_s"] for r in sel),
                           "median_ratio": statistics.median(r["ratio"] for r in sel) if rates else None,
                           "mean_reused_tokens": statistics.mean(r.get("reused_tokens", 0) for r in sel),
                           "mean_prompt_tokens": statistics.mean(r["prompt_tokens"] for r in sel),
                           "mean_completion_tokens": statistics.mean(r["completion_tokens"] for r in sel)}
    pipe_s, llm_s = sum(t["pipeline_s"] for t in turns), sum(llm_turns)
    summary = {
        "backend": llm.backend, "model": llm.model, "robots": args.robots, "turns": len(turns),
        "levers": {"slots": args.slots, "n_batch": args.n_batch, "n_ubatch": args.n_ubatch or args.n_batch,
                   "flash_attn": args.flash_attn, "grammar_check_first": not args.grammar_everywhere,
                   "fill_structure": not args.no_fill, "jump_enums": not args.no_jump_enums,
                   "action_prompt": args.action_prompt,
                   "exact_history": args.exact_history},
        "model_load_s": load_s, "perception_init_s": perception_init_s,
        "rates_median": rates, "rate_samples": len(meter.samples) if meter else 0,
        "median_turn_llm_s": statistics.median(llm_turns),
        "median_turn_limit_s": statistics.median(t["limit_s"] for t in turns) if rates else None,
        "median_turn_ratio": statistics.median(t["llm_s"] / t["limit_s"] for t in turns) if rates else None,
        "run_s": run_s, "stages": by_stage, "quality": quality(traces), "grammar_probe": probe,
        "pipeline_overhead_pct": 100.0 * pipe_s / max(llm_s, 1e-9), "overhead_under_10pct": pipe_s < 0.1 * llm_s,
        "load_average": os.getloadavg()[0],
    }
    print(json.dumps(summary, indent=2))
    if args.json:
        with open(args.json, "w", encoding="utf-8") as fh:
            json.dump({"summary": summary, "turns": turns, "calls": rows}, fh, indent=2)


if __name__ == "__main__":
    main()
