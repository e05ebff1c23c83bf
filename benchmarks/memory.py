"""Memory benchmarks: embeddings/s, insert rate, retrieval latency at scale, recall@5 of planted facts.

Usage:
    python benchmarks/memory.py            # full sizes: latency at 1k, 10k, 100k; recall among 10k distractors
    python benchmarks/memory.py --quick    # small sizes for CI (latency at 1k and 5k; recall among 2k)

What is measured:
- embeddings/s: ``get_embedder().embed`` on real sentences (int8 ONNX, ``intra_op_threads`` from EmbedderConfig).
- insert rate: ``add_episode`` one turn at a time (embedding + validated write + read-back confirmation),
  ``add_episodes`` (bulk import of turns: the same records, batched embedding and writes) and ``add_many`` in bulk
  with precomputed vectors.
- retrieval latency: ``MemoryStore.retrieve(query, now, k=5)`` end to end (query embedding, two HNSW queries of
  ``candidates_per_kind`` each, scoring in Python, refresh of the 5 returned records with confirmation). The store
  is filled with SYNTHETIC records for scale: random unit vectors (the worst case for HNSW) and random metadata;
  queries are real sentences. 90% episodic, 10% semantic.
- recall@5: 20 planted facts hidden among N distractor episodes with REAL embeddings (templated daily-life episodes
  from a seeded RNG, many on the same topics: tea, exams, dinner, friends); each fact is asked by a paraphrase, and it
  counts if it is in the top 5 of ``retrieve`` with the default weights. Planted facts get importance and times
  drawn from the same distributions as the distractors. Also reported: relevance-only weights.

Targets (issue 3): p95 retrieval <= 50 ms at 100k, recall@5 >= 0.9.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import tempfile
import time
from pathlib import Path

import numpy as np

from robochar.util.clock import SimTime
from robochar.embeddings import EMBEDDING_DIM, get_embedder
from robochar.memory import MemoryConfig, MemoryStore, RetrievalWeights
from robochar.memory.records import Episode

PLANTED = [
    ("Last semester Ella forgot her student ID and was stopped at the exam front desk.", "What did Ella forget before an exam once?"),
    ("Ella's favourite tea is jasmine tea.", "Which tea does Ella like best?"),
    ("Mike is the professor who teaches Ella's fluids course.", "Who teaches the fluids class?"),
    ("After a bad day a bowl of ice cream always cheers Ella up.", "What food comforts Ella when she is down?"),
    ("Ella celebrates good news with a glass of sparkling juice.", "What does Ella drink to celebrate?"),
    ("We planned steak for dinner after the final exam.", "What are we having for dinner after the exam?"),
    ("Ella is allergic to peanuts.", "Does Ella have any food allergies?"),
    ("Ella's sister Mia visits every other Sunday.", "How often does Ella's sister come over?"),
    ("Ella's bike was stolen outside the library in October.", "What happened to Ella's bicycle?"),
    ("Ella plays the cello in the university orchestra.", "Which instrument does Ella play?"),
    ("Ella's grandmother lives in Lisbon.", "Where does Ella's grandma live?"),
    ("Ella gets migraines when she skips breakfast.", "Why does Ella get headaches?"),
    ("Tom, Ella's lab partner, always arrives late.", "Who is Ella's lab partner?"),
    ("Ella wants an internship at a wind turbine company.", "What kind of internship does Ella want?"),
    ("Ella hates the sound of the blender in the morning.", "Which kitchen noise annoys Ella?"),
    ("The fluids final is on Tuesday at 9 am in room 204.", "When and where is the fluids exam?"),
    ("The spare keys are hidden under the blue flower pot.", "Where are the spare keys?"),
    ("Ella's cat Pixel is afraid of the vacuum cleaner.", "What is Ella's cat scared of?"),
    ("Ella runs five kilometres every Saturday morning.", "What exercise does Ella do on weekends?"),
    ("Ella failed her first driving test because of parallel parking.", "Why did Ella fail her driving test?"),
]

_WHO = ["I", "My friend Sara", "Tom", "Mia", "My roommate", "The TA", "Our neighbour", "My study group", "Mom", "Jake"]
_DID = ["made", "talked about", "bought", "cleaned", "forgot about", "watched", "cooked", "borrowed", "fixed",
        "finished", "started", "complained about", "lost", "found", "tried", "planned", "ordered", "returned"]
_WHAT = ["the laundry", "a movie", "pasta", "the groceries", "my lecture notes", "green tea", "black tea", "a pizza",
         "the thermodynamics homework", "a new playlist", "the dishes", "my calculus quiz", "a birthday present",
         "the chemistry lab report", "coffee", "a salad", "the rent", "a museum trip", "my phone charger", "soup",
         "the statistics midterm", "a yoga class", "the bus pass", "chocolate cake", "the group project"]
_WHERE = ["at home", "in the kitchen", "at the library", "on campus", "at the cafe", "downtown", "at the gym",
          "in the lab", "online", "at the supermarket"]
_WHEN = ["this morning", "yesterday", "after class", "last weekend", "before dinner", "late at night", "at lunch",
         "on the way home", "during the break", "on Friday"]
_FEEL = [("happy", 0.6), ("tired", -0.3), ("bored", -0.2), ("stressed", -0.6), ("relaxed", 0.4), ("annoyed", -0.4),
         ("neutral", 0.0), ("excited", 0.7)]


def distractors(n: int, rng: np.random.Generator) -> list[tuple[str, str, float]]:
    """n templated episodes as (utterance, emotion, valence); many share topics with the planted facts."""
    out = []
    for _ in range(n):
        who, did, what = rng.choice(_WHO), rng.choice(_DID), rng.choice(_WHAT)
        where, when = rng.choice(_WHERE), rng.choice(_WHEN)
        emo, val = _FEEL[int(rng.integers(len(_FEEL)))]
        out.append((f"{who} {did} {what} {where} {when}.", emo, val))
    return out


def _meta(kind: str, t: SimTime, importance: float, valence: float, emotion: str, cfg: MemoryConfig) -> dict:
    return {"kind": kind, "day": t.day, "hour": float(t.hour), "time_hours": t.hours, "importance": importance,
            "valence": valence, "emotion": emotion, "speaker": "Ella", "subject": "Ella", "people": ["Ella"],
            "strength": cfg.initial_strength(importance), "last_access_hours": t.hours, "valid_from": t.hours}


def pct(xs: list[float], q: float) -> float:
    return float(np.percentile(np.array(xs) * 1000.0, q))


def bench_embeddings(n: int) -> dict:
    emb = get_embedder()
    texts = [u for u, _, _ in distractors(n, np.random.default_rng(1))]
    emb.embed(texts[:8])  # warm up
    t0 = time.perf_counter()
    emb.embed(texts)
    dt = time.perf_counter() - t0
    return {"embeddings_per_s": n / dt, "n": n}


def bench_insert(root: Path, n_single: int, n_bulk: int, n_import: int) -> dict:
    store = MemoryStore(root / "insert", robot="bench")
    rng = np.random.default_rng(2)
    texts = distractors(n_single, rng)
    t0 = time.perf_counter()
    for i, (u, emo, val) in enumerate(texts):
        store.add_episode(time=SimTime.from_hours(1.0 + i * 0.1), speaker="Ella", utterance=u, human_emotion=emo,
                          human_valence=val, importance=int(rng.integers(1, 11)))
    single = n_single / (time.perf_counter() - t0)
    turns = [dict(time=SimTime.from_hours(50.0 + i * 0.1), speaker="Ella", utterance=u, human_emotion=emo,
                  human_valence=val, importance=int(rng.integers(1, 11)))
             for i, (u, emo, val) in enumerate(distractors(n_import, rng))]
    t0 = time.perf_counter()
    store.add_episodes(turns)
    imported = n_import / (time.perf_counter() - t0)
    vecs = _unit(rng.standard_normal((n_bulk, EMBEDDING_DIM)))
    cfg = store.config
    metas = [_meta("episodic", SimTime.from_hours(100.0 + i * 0.01), 5, 0.0, "", cfg) for i in range(n_bulk)]
    t0 = time.perf_counter()
    store.add_many("episodic", [f"bulk-{i}" for i in range(n_bulk)], [f"synthetic {i}" for i in range(n_bulk)],
                   metas, vecs)
    bulk = n_bulk / (time.perf_counter() - t0)
    assert store.count() == n_single + n_bulk + n_import
    return {"add_episode_per_s": single, "add_episodes_per_s": imported, "add_many_per_s": bulk,
            "n_single": n_single, "n_import": n_import, "n_bulk": n_bulk}


def _unit(x: np.ndarray) -> np.ndarray:
    return (x / np.linalg.norm(x, axis=1, keepdims=True)).astype(np.float32)


def bench_latency(root: Path, size: int, n_queries: int) -> dict:
    store = MemoryStore(root / f"lat{size}", robot="bench")
    rng = np.random.default_rng(size)
    cfg = store.config
    t_build = time.perf_counter()
    for kind, n in (("episodic", size - size // 10), ("semantic", size // 10)):
        hours = rng.uniform(0.0, 24.0 * 60, n)
        imps = rng.integers(1, 11, n)
        metas = [_meta(kind, SimTime.from_hours(float(h)), int(i), 0.0, "", cfg) for h, i in zip(hours, imps)]
        # strong enough that nothing is archived during the benchmark (archiving is measured by the tests)
        for m in metas:
            m["strength"] = 1000.0
        store.add_many(kind, [f"{kind[:3]}-{i}" for i in range(n)], [f"synthetic {kind} {i}" for i in range(n)],
                       metas, _unit(rng.standard_normal((n, EMBEDDING_DIM))))
    build_s = time.perf_counter() - t_build
    queries = [q for _, q in PLANTED]
    now = SimTime(61, 12.0)
    store.retrieve(queries[0], now, k=5)  # warm up
    lat, cpu, emb_lat = [], [], []
    for i in range(n_queries):
        q = queries[i % len(queries)] + f" ({i})"
        t0 = time.perf_counter()
        get_embedder().embed([q])
        emb_lat.append(time.perf_counter() - t0)
        t0, c0 = time.perf_counter(), time.process_time()
        hits = store.retrieve(q, now, k=5)
        lat.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)  # CPU seconds of this process (all threads): less load-dependent
        assert len(hits) == 5
    store.flush()
    assert store.count() == size
    return {"size": size, "build_s": build_s, "p50_ms": pct(lat, 50), "p95_ms": pct(lat, 95),
            "cpu_p50_ms": pct(cpu, 50), "cpu_p95_ms": pct(cpu, 95), "embed_query_p50_ms": pct(emb_lat, 50),
            "n_queries": n_queries, "load_average_1min": os.getloadavg()[0]}


def bench_recall(root: Path, n_distractors: int) -> dict:
    rng = np.random.default_rng(7)
    out = {}
    d = distractors(n_distractors, rng)
    horizon = 24.0 * 14  # two simulated weeks
    hours = rng.uniform(0.0, horizon, n_distractors + len(PLANTED))
    imps = rng.integers(1, 11, n_distractors + len(PLANTED))
    rows = [(u, e, v) for u, e, v in d] + [(fact, "neutral", 0.0) for fact, _ in PLANTED]
    texts, embed_texts, metas, ids = [], [], [], []
    cfg = MemoryConfig()
    for i, ((u, emo, val), h, imp) in enumerate(zip(rows, hours, imps)):
        t = SimTime.from_hours(float(h))
        ep = Episode(speaker="Ella", utterance=u, human_emotion=emo, human_valence=val)
        texts.append(ep.text(str(t)))
        embed_texts.append(f"{ep.speaker}: {ep.embedding_text()}" if cfg.embed_speaker
                           else ep.embedding_text())  # what add_episode embeds
        m = _meta("episodic", t, int(imp), val, emo, cfg)
        m["strength"] = 1000.0
        metas.append(m)
        ids.append(f"planted-{i - n_distractors}" if i >= n_distractors else f"d-{i}")
    t0 = time.perf_counter()
    vecs = get_embedder().embed(embed_texts)
    out["embed_s"] = time.perf_counter() - t0
    weights = {"default": RetrievalWeights(), "relevance_only": RetrievalWeights(0.0, 0.0, 1.0, 0.0, 0.0, 0.0),
               "before_issue_10": None,
               "paper_1_1_1": RetrievalWeights(1.0, 1.0, 1.0), "ga_code_0.5_2_3": RetrievalWeights(0.5, 2.0, 3.0),
               "0.5_1_3": RetrievalWeights(0.5, 1.0, 3.0)}
    store = MemoryStore(root / "recall", robot="bench")
    store.add_many("episodic", ids, texts, metas, vecs)
    now = SimTime.from_hours(horizon + 1.0)
    for name, w in weights.items():
        # same records, other weights; "before_issue_10" = cosine only, MemoryBank hiding, the three-term score
        store.config = (MemoryConfig(weights=w) if w is not None else
                        MemoryConfig(fusion="cosine", forgetting="hide", weights=RetrievalWeights(0.5, 1, 3, 0, 0, 0)))
        found = 0
        for j, (_, question) in enumerate(PLANTED):
            hits = store.retrieve(question, now, k=5, refresh=False)
            found += f"planted-{j}" in [h.id for h in hits]
        out[f"recall@5_{name}"] = found / len(PLANTED)
    out["n_distractors"] = n_distractors
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="small sizes (CI)")
    parser.add_argument("--out", type=Path, default=None, help="also write the numbers as JSON here")
    args = parser.parse_args()
    sizes = [1000, 5000] if args.quick else [1000, 10_000, 100_000]
    root = Path(tempfile.mkdtemp(prefix="robochar-membench-"))
    results: dict = {"quick": args.quick}
    try:
        results["embeddings"] = bench_embeddings(128 if args.quick else 1024)
        print(f"embeddings/s: {results['embeddings']['embeddings_per_s']:.0f}", flush=True)
        results["insert"] = bench_insert(root, 30 if args.quick else 200, 2000 if args.quick else 5000,
                                         300 if args.quick else 2000)
        ins = results["insert"]
        print(f"insert: add_episode {ins['add_episode_per_s']:.1f}/s one by one (embedding + confirmed write), "
              f"add_episodes {ins['add_episodes_per_s']:.1f}/s bulk import of turns (batched embedding, "
              f"{ins['add_episodes_per_s'] / ins['add_episode_per_s']:.1f}x), add_many "
              f"{ins['add_many_per_s']:.0f}/s (precomputed vectors)", flush=True)
        results["latency"] = []
        for size in sizes:
            r = bench_latency(root, size, 40 if args.quick else 200)
            results["latency"].append(r)
            print(f"retrieve k=5 at {size:>7,} memories (synthetic vectors): p50 {r['p50_ms']:.1f} ms, "
                  f"p95 {r['p95_ms']:.1f} ms wall; CPU p50 {r['cpu_p50_ms']:.1f} ms, p95 {r['cpu_p95_ms']:.1f} ms "
                  f"(query embedding p50 {r['embed_query_p50_ms']:.1f} ms; build {r['build_s']:.0f} s; "
                  f"load average {r['load_average_1min']:.1f})", flush=True)
            shutil.rmtree(root / f"lat{size}", ignore_errors=True)
        results["recall"] = bench_recall(root, 2000 if args.quick else 10_000)
        rc = results["recall"]
        print(f"recall@5 of {len(PLANTED)} planted facts among {rc['n_distractors']:,} real-embedded distractors: "
              f"default weights {rc['recall@5_default']:.2f}, relevance only {rc['recall@5_relevance_only']:.2f}, "
              f"paper 1/1/1 {rc['recall@5_paper_1_1_1']:.2f}, Generative Agents code (rec 0.5, imp 2, rel 3) "
              f"{rc['recall@5_ga_code_0.5_2_3']:.2f}, (0.5, 1, 3) {rc['recall@5_0.5_1_3']:.2f}, store before issue 10 "
              f"(cosine only) {rc['recall@5_before_issue_10']:.2f}", flush=True)
    finally:
        shutil.rmtree(root, ignore_errors=True)
    if args.out:
        args.out.write_text(json.dumps(results, indent=2))
    print(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
