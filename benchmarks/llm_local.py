"""Benchmark of the local backend (embedded SmolLM2-135M-Instruct on llama-cpp-python); prints numbers.

Measures, in one fresh process:
- cold load: the first ``get_llama`` (import of llama_cpp + reading the GGUF);
- raw prompt tokens/s and decode tokens/s (batched evaluation, then single-token decodes, no sampling: the limit a
  call can reach; ``--repeats`` times, medians);
- prompt tokens/s and completion tokens/s, from llama.cpp's own perf counters (free-text generation);
- latency of one structured call (``StructuredLLM.call`` with a schema-constrained reply), first vs later calls,
  with different prompts so that llama.cpp's prefix reuse does not flatter the later calls; a reload would show
  up as a later call as slow as the first and as a second entry in ``loaded_models()``.

Usage: ``python benchmarks/llm_local.py [--quick] [--threads N] [--n-batch 512] [--flash-attn] [--repeats 3]``
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import time
from typing import Literal

from langchain_core.messages import HumanMessage, SystemMessage
from pydantic import BaseModel, Field

from robochar.llm import StructuredLLM, make_chat_model
from robochar.llm.local import get_llama, loaded_models
from robochar.llm.local_pool import perf_counters

PEOPLE = ["Ella", "Mike", "Nora", "Omar", "Pia", "Quinn", "Rosa", "Sam"]


class Appraisal(BaseModel):
    """A small appraisal-like reply: closed choices and one bounded text."""

    emotion: Literal["joy", "sadness", "anger", "fear", "surprise", "neutral"]
    intensity: Literal["low", "medium", "high"]
    reason: str = Field(min_length=5, max_length=80)


def _perf(llama) -> tuple[float, int, float, int]:
    return perf_counters(llama)


RATE_TEXT = " ".join(f"Note {i}: the kitchen robot brewed tea for {PEOPLE[i % 8]} at {i % 12 + 1} o'clock." for i in range(400))


def raw_rates(llama, prompt_tokens: int = 512, decode_tokens: int = 32) -> dict[str, float]:
    """The model's unconstrained speed on ``llama``: a batched prompt evaluation from an empty KV cache, then
    single-token decodes after it (no sampling, no grammar), timed by llama.cpp's counters.

    Args:
        llama: A ``llama_cpp.Llama`` (its KV cache is cleared; use a context that serves no calls).
        prompt_tokens: Tokens evaluated as a prompt (in the context's ``n_batch`` chunks).
        decode_tokens: Tokens decoded one at a time after the prompt.

    Returns:
        ``{"prompt_tps", "decode_tps"}``: tokens per second.
    """
    import llama_cpp

    tokens = llama.tokenize(RATE_TEXT.encode("utf-8"))[: prompt_tokens + decode_tokens]
    if len(tokens) < prompt_tokens + decode_tokens:
        raise ValueError(f"RATE_TEXT has only {len(tokens)} tokens")
    llama.reset()
    llama_cpp.llama_perf_context_reset(llama.ctx)
    llama.eval(tokens[:prompt_tokens])
    llama_cpp.llama_synchronize(llama.ctx)  # llama.cpp books queued tokens as one batch when it synchronises
    for token in tokens[prompt_tokens:]:
        llama.eval([token])
        llama_cpp.llama_synchronize(llama.ctx)
    t_p, n_p, t_e, n_e = perf_counters(llama)
    llama.reset()
    return {"prompt_tps": n_p / (t_p / 1000.0), "decode_tps": n_e / (t_e / 1000.0)}


def _messages(person: str) -> list:
    return [SystemMessage("You appraise what a person says. Reply with JSON."),
            HumanMessage(f"{person} comes home after an exam, sighs and says: 'Great. Just great.' "
                         "Which emotion does this show, how strong, and why?")]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer tokens and calls (CI)")
    parser.add_argument("--threads", type=int, default=2, help="llama.cpp threads (default 2)")
    parser.add_argument("--n-batch", type=int, default=512, help="prompt batch (n_batch = n_ubatch), tokens")
    parser.add_argument("--flash-attn", action="store_true")
    parser.add_argument("--repeats", type=int, default=3, help="raw-rate measurements (medians reported)")
    args = parser.parse_args()
    free_tokens = 32 if args.quick else 128
    later_calls = 2 if args.quick else 5

    levers = {"n_batch": args.n_batch, "n_ubatch": args.n_batch, "flash_attn": args.flash_attn}
    chat = make_chat_model("local", n_threads=args.threads, seed=0).model_copy(update=levers)
    start = time.perf_counter()
    llama, _ = get_llama(chat.model_path, chat.n_ctx, chat.n_threads, **levers)
    cold_load_s = time.perf_counter() - start
    meter = chat.pool().load_context()  # a context of its own: the raw rates do not evict the calls' prefixes
    samples = [raw_rates(meter, 128 if args.quick else 512, 16 if args.quick else 32) for _ in range(args.repeats)]

    import llama_cpp

    # prompt and completion throughput (free text, no grammar), from llama.cpp's counters
    llama_cpp.llama_perf_context_reset(llama.ctx)
    long_prompt = " ".join(f"Note {i}: the kitchen robot brewed tea for {PEOPLE[i % 8]}." for i in range(40))
    chat.invoke([HumanMessage(long_prompt + " Summarise the notes.")], max_tokens=free_tokens)
    t_prompt_ms, n_prompt, t_eval_ms, n_eval = _perf(llama)

    llm = StructuredLLM(chat)
    # first structured call in a fresh chat model vs later ones (different people: no prefix reuse)
    fresh = StructuredLLM(make_chat_model("local", n_threads=args.threads, seed=1).model_copy(update=levers))
    start = time.perf_counter()
    fresh.call("benchmark", Appraisal, _messages(PEOPLE[0]))
    first_s = time.perf_counter() - start
    later = []
    for person in PEOPLE[1:1 + later_calls]:
        start = time.perf_counter()
        llm.call("benchmark", Appraisal, _messages(person))
        later.append(time.perf_counter() - start)
    structured = llm.calls[-1]

    results = {
        "threads": args.threads, **levers,
        "raw_prompt_tps_median": round(statistics.median(x["prompt_tps"] for x in samples), 1),
        "raw_decode_tps_median": round(statistics.median(x["decode_tps"] for x in samples), 1),
        "raw_rate_samples": len(samples),
        "omp_wait_policy": os.environ.get("OMP_WAIT_POLICY"),
        "cold_load_s": round(cold_load_s, 3),
        "prompt_tokens": n_prompt,
        "prompt_tokens_per_s": round(n_prompt / (t_prompt_ms / 1000), 1) if t_prompt_ms else None,
        "completion_tokens": n_eval,
        "completion_tokens_per_s": round(n_eval / (t_eval_ms / 1000), 1) if t_eval_ms else None,
        "structured_call_latency_s": round(structured.latency_s, 3),
        "structured_call_tokens": [structured.prompt_tokens, structured.completion_tokens],
        "first_structured_call_s": round(first_s, 3),
        "later_structured_call_median_s": round(statistics.median(later), 3),
        "models_loaded": len(loaded_models()),
    }
    width = max(map(len, results))
    for key, value in results.items():
        print(f"{key:<{width}}  {value}")
    print(json.dumps(results))


if __name__ == "__main__":
    main()
