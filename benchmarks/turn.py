"""Cost of one character turn: LLM calls, tokens and latency, split into LLM time and the pipeline's own time.

Runs the first ``--turns`` scenarios of data/scenarios/exam_week.yaml through one character with memory on (a real
chromadb store in a temporary folder) on the backend of ROBOCHAR_LLM (default: the embedded SmolLM2-135M). The model,
the embedder and the perception prototypes are loaded before timing. The pipeline's overhead (perception, retrieval,
schema building, validation, emotion, memory writes) must stay under 10% of the LLM time.

Usage:
    python benchmarks/turn.py [--robot Caleb] [--turns 2] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import time

import yaml

from robochar import DATA_DIR
from robochar.character import Character, CharacterConfig
from robochar.clock import SimTime
from robochar.llm import StructuredLLM, make_chat_model
from robochar.memory import MemoryStore
from robochar.percept import Percept
from robochar.perception import Perception
from robochar.personality import load_personality


def scenario_percepts(n: int) -> list[Percept]:
    story = yaml.safe_load((DATA_DIR / "scenarios" / "exam_week.yaml").read_text(encoding="utf-8"))
    scene = story["scene_objects"]
    out = []
    for sc in story["scenarios"][:n]:
        t = SimTime(int(sc["time"]["day"]), float(sc["time"]["hour"]))
        out.append(Percept(story["human"]["name"], sc["utterance"], sc.get("cues", ""), story.get("location", "kitchen"),
                           t, list(sc.get("scene_objects", scene))))
    return out


def warm_up(chat) -> float:
    """Load the embedded model before timing (other backends: nothing to load)."""
    t0 = time.perf_counter()
    if hasattr(chat, "model_path") and hasattr(chat, "n_ctx"):
        from robochar.llm.local import get_llama

        get_llama(chat.model_path, chat.n_ctx, chat.n_threads)
    return time.perf_counter() - t0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot", default="Caleb")
    parser.add_argument("--turns", type=int, default=2)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", help="also write the numbers to this file")
    parser.add_argument("--quick", action="store_true", help="one turn (CI)")
    args = parser.parse_args()
    if args.quick:
        args.turns = 1

    chat = make_chat_model()
    load_s = warm_up(chat)
    t0 = time.perf_counter()
    perception = Perception()
    perception.analyse("warm up", "Looks calm.")
    perception_init_s = time.perf_counter() - t0
    llm = StructuredLLM(chat)
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        store = MemoryStore(folder, robot=args.robot.lower())
        store.retrieve("warm up", now=SimTime(1, 0.0), k=1)
        ch = Character(load_personality(args.robot), llm, memory=store, config=CharacterConfig(), seed=args.seed,
                       perception=perception)
        for p in scenario_percepts(args.turns):
            trace = ch.step(p)
            calls = trace.llm_calls
            rows.append({
                "turn": trace.step, "time": str(p.time), "calls": len(calls),
                "first_attempt_calls": sum(1 for c in calls if c["attempt"] == 0),
                "prompt_tokens": sum(c["prompt_tokens"] for c in calls),
                "completion_tokens": sum(c["completion_tokens"] for c in calls),
                "llm_s": trace.timing["llm_s"], "pipeline_s": trace.timing["pipeline_s"],
                "total_s": trace.timing["total_s"],
                "overhead_pct": 100.0 * trace.timing["pipeline_s"] / max(trace.timing["llm_s"], 1e-9),
                "action": trace.action.name, "args": trace.action.args, "emotion": trace.emotion.name,
                "speech": trace.speech, "notes": trace.notes,
            })
            r = rows[-1]
            print(f"turn {r['turn']} ({r['time']}): {r['calls']} calls, {r['prompt_tokens']} prompt + "
                  f"{r['completion_tokens']} completion tokens, LLM {r['llm_s']:.2f} s, pipeline {r['pipeline_s']:.3f} s "
                  f"({r['overhead_pct']:.2f}% of LLM) -> {r['action']} {r['args']} [{r['emotion']}] {r['speech']!r}")
    n = len(rows)
    llm_s = sum(r["llm_s"] for r in rows)
    pipe_s = sum(r["pipeline_s"] for r in rows)
    tokens = sum(r["completion_tokens"] for r in rows)
    summary = {
        "backend": llm.backend, "model": llm.model, "robot": args.robot, "turns": n, "model_load_s": load_s,
        "perception_init_s": perception_init_s, "calls_per_turn": sum(r["calls"] for r in rows) / n,
        "prompt_tokens_per_turn": sum(r["prompt_tokens"] for r in rows) / n,
        "completion_tokens_per_turn": tokens / n, "llm_s_per_turn": llm_s / n, "pipeline_s_per_turn": pipe_s / n,
        "overhead_pct": 100.0 * pipe_s / max(llm_s, 1e-9), "completion_tokens_per_llm_s": tokens / max(llm_s, 1e-9),
        "load_average": os.getloadavg()[0], "overhead_under_10pct": pipe_s < 0.1 * llm_s,
    }
    print(json.dumps(summary, indent=2))
    if args.json:
        with open(args.json, "w", encoding="utf-8") as fh:
            json.dump({"summary": summary, "turns": rows}, fh, indent=2)


if __name__ == "__main__":
    main()
