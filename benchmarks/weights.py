"""Encodings of the embedded model's weights: speed on this CPU and closeness to the shipped Q4_1 file; prints numbers.

For the wheel's Q4_1 GGUF and each re-encoding of it (``robochar.llm.model_files``; Q4_0 and Q5_0 are included as
lossy references, made in a temporary folder), in one process:

- raw prompt tokens/s (a batched evaluation of ``--prompt-tokens`` tokens) and decode tokens/s (single-token
  decodes, no sampling), medians of ``--repeats``;
- fidelity to the Q4_1 model on a fixed text (the prompt templates of ``robochar/prompts``, which the model reads at
  every call): mean KL divergence of the next-token distributions (nats), agreement of the most likely next token,
  and the text's negative log-likelihood per token.

Usage: ``python benchmarks/weights.py [--quick] [--repeats 3] [--prompt-tokens 600] [--json out.json]``
"""

from __future__ import annotations

import argparse
import ctypes
import json
import os
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from robochar.llm.local import embedded_model_path
from robochar.llm.model_files import WEIGHT_TYPES, reencoded

PROMPTS = Path(__file__).resolve().parents[1] / "robochar" / "prompts"
LOSSY = {"q5_0": "LLAMA_FTYPE_MOSTLY_Q5_0", "q4_0": "LLAMA_FTYPE_MOSTLY_Q4_0"}


def lossy_copy(source: Path, name: str, folder: Path) -> Path:
    import llama_cpp

    target = folder / f"{source.stem}.{name}.gguf"
    params = llama_cpp.llama_model_quantize_default_params()
    params.ftype = getattr(llama_cpp, LOSSY[name])
    params.allow_requantize = True
    params.nthread = 2
    if llama_cpp.llama_model_quantize(str(source).encode(), str(target).encode(), ctypes.byref(params)) != 0:
        raise RuntimeError(f"could not make {name}")
    return target


def measure(path: Path, text: str, prompt_tokens: int, repeats: int) -> dict:
    from llama_cpp import Llama

    llama = Llama(model_path=str(path), n_ctx=2048, n_threads=2, n_threads_batch=2, logits_all=True, verbose=False)
    tokens = llama.tokenize(text.encode())
    batch = (tokens * (prompt_tokens // max(1, len(tokens)) + 1))[:prompt_tokens]
    prompt_rates, decode_rates = [], []
    for _ in range(repeats):
        llama.reset()
        start = time.perf_counter()
        llama.eval(batch)
        prompt_rates.append(len(batch) / (time.perf_counter() - start))
        start = time.perf_counter()
        for token in batch[:32]:
            llama.eval([token])
        decode_rates.append(32 / (time.perf_counter() - start))
    llama.reset()
    sample = tokens[:800]
    llama.eval(sample)
    logits = np.array(llama.scores[: len(sample)], dtype=np.float64)  # shape (n_tokens, n_vocab)
    logits -= logits.max(axis=1, keepdims=True)
    log_probs = logits - np.log(np.exp(logits).sum(axis=1, keepdims=True))
    return {"file": path.name, "size_mb": round(path.stat().st_size / 1e6, 1),
            "prompt_tps": statistics.median(prompt_rates), "decode_tps": statistics.median(decode_rates),
            "tokens": sample, "log_probs": log_probs}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="one repeat, 300 prompt tokens, no lossy references")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--prompt-tokens", type=int, default=600)
    parser.add_argument("--json", default=None)
    args = parser.parse_args()
    os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
    repeats, n_prompt = (1, 300) if args.quick else (args.repeats, args.prompt_tokens)
    text = "\n".join(p.read_text(encoding="utf-8") for p in sorted(PROMPTS.glob("*.txt")))
    source = embedded_model_path()
    with tempfile.TemporaryDirectory() as tmp:
        files = {"q4_1 (shipped)": source}
        files.update({name: reencoded(source, name) for name in WEIGHT_TYPES})
        if not args.quick:
            files.update({f"{name} (lossy)": lossy_copy(source, name, Path(tmp)) for name in LOSSY})
        rows = {name: measure(path, text, n_prompt, repeats) for name, path in files.items()}
    reference = rows["q4_1 (shipped)"]
    ref_lp, tokens = reference["log_probs"], reference["tokens"]
    print(f"{'weights':<16} {'MB':>6} {'prompt t/s':>10} {'decode t/s':>10} {'KL nats':>8} {'top1':>5} {'NLL':>6}")
    out = []
    for name, row in rows.items():
        lp = row.pop("log_probs")
        row.pop("tokens")
        row["kl_to_q4_1"] = float(np.mean(np.sum(np.exp(ref_lp) * (ref_lp - lp), axis=1)))
        row["top1_agreement"] = float(np.mean(ref_lp.argmax(axis=1) == lp.argmax(axis=1)))
        row["nll_per_token"] = float(-np.mean([lp[i, tokens[i + 1]] for i in range(len(tokens) - 1)]))
        row["weights"] = name
        out.append(row)
        print(f"{name:<16} {row['size_mb']:>6.1f} {row['prompt_tps']:>10.1f} {row['decode_tps']:>10.1f} "
              f"{row['kl_to_q4_1']:>8.4f} {row['top1_agreement']:>5.3f} {row['nll_per_token']:>6.3f}")
    print(f"(n = {len(tokens)} next-token positions; rates: median of {repeats}; load average "
          f"{os.getloadavg()[0]:.2f})")
    if args.json:
        Path(args.json).write_text(json.dumps(out, indent=2), encoding="utf-8")


if __name__ == "__main__":
    main()
