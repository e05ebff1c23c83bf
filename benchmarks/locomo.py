"""LoCoMo retrieval benchmark: long conversations fed through ``MemoryStore.add_episode``, questions by ``retrieve``.

Usage:
    python benchmarks/locomo.py                       # every conv-*.json in --data (default: shared/data/locomo
                                                      # beside the checkout or a parent of it; or ROBOCHAR_LOCOMO)
    python benchmarks/locomo.py --quick               # one conversation
    python benchmarks/locomo.py --data DIR --out results.json

What it does, per conversation (LoCoMo format, Maharana et al. 2024: ``session_N`` turn lists with ``speaker``,
``dia_id``, ``text``, sometimes ``blip_caption``; ``session_N_date_time``; ``qa`` with ``evidence`` dia_ids):

- ingest: every turn through the public API, ``add_episode`` one turn at a time, at simulated time = the session's
  date and clock time counted from the first session (SimTime day 1 = the first session's date), turn i of a session
  i minutes after its start; a shared photo's caption is the turn's ``cues`` ("shares a photo: ..."). Importance 5
  for every turn (no appraisal). After each session the store's end-of-day ``sweep`` runs (faded memories move to the
  archive, as after a robot's day).
- questions: every question of categories 1-4 (1 multi-hop, 2 temporal, 3 open-domain, 4 single-hop) with
  ``retrieve(question, now=one day after the last session, k=10, refresh=False)``; turn recall@k = share of the
  question's evidence turns in the top k, session recall@k = share of its evidence sessions with a turn in the top k.
- the same records scored with other configs (``store.config`` swapped, same records): relevance-only weights,
  cosine-only fusion, the calendar date of Day 1 given (absolute dates in questions usable), the opt-in day
  diversity and day context (``MemoryConfig.day_diversity``, ``day_context``), and last the store as
  it was before issue 10 (cosine only, MemoryBank hiding, no retention/speaker/date terms), which archives what it
  finds faded.
- baselines in the same run on the same turn texts, outside the store: all-MiniLM cosine over "speaker: text"
  (and over the text alone, to measure the embedded text), plain BM25 (:class:`robochar.memory.lexical.LexicalIndex`)
  and the two fused by reciprocal rank (k = 60) over the full rankings. Embeddings are computed once per run.
- prints recall@5/@10 per category and overall with a 95% bootstrap interval (``--seed``), the insert rate of
  ``add_episode`` and the retrieval latency p50/p95 of the default config (wall clock, includes query embedding).
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import os
import re
import shutil
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from robochar.util.clock import SimTime
from robochar.embeddings import get_embedder
from robochar.memory import MemoryConfig, MemoryStore, RetrievalWeights
from robochar.memory.lexical import LexicalIndex

CATEGORIES = (1, 2, 3, 4)
CATEGORY_NAMES = {1: "multi-hop", 2: "temporal", 3: "open-domain", 4: "single-hop"}
_FOUND = [p / "shared" / "data" / "locomo" for p in Path(__file__).resolve().parents[1].parents
          if (p / "shared" / "data" / "locomo").is_dir()]
DEFAULT_DATA = _FOUND[0] if _FOUND else Path("shared") / "data" / "locomo"  # beside the checkout or a parent of it
_EVIDENCE = re.compile(r"D:?(\d+):(\d+)")


def parse_date(text: str) -> dt.datetime:
    """LoCoMo's "1:56 pm on 8 May, 2023" -> datetime."""
    return dt.datetime.strptime(text.strip(), "%I:%M %p on %d %B, %Y")


def load_conversation(path: Path) -> dict:
    """Turns (with session, time, text) and questions (categories 1-4, evidence normalised) of one file."""
    d = json.loads(path.read_text(encoding="utf-8"))
    conv = d.get("conversation", d)
    sessions = sorted((int(k.split("_")[1]), k) for k in conv if re.fullmatch(r"session_\d+", k) and conv[k])
    starts = {n: parse_date(conv[f"{key}_date_time"]) for n, key in sessions}
    day0 = min(starts.values()).date()
    turns = []
    for n, key in sessions:
        start = starts[n]
        for i, t in enumerate(conv[key]):
            hours = (start.date() - day0).days * 24.0 + start.hour + start.minute / 60.0 + i / 60.0
            turns.append({"dia_id": t["dia_id"], "session": n, "speaker": t["speaker"], "text": t["text"],
                          "caption": t.get("blip_caption", ""), "time": SimTime.from_hours(hours)})
    questions = []
    for q in d["qa"]:
        if q.get("category") not in CATEGORIES:
            continue
        ev = sorted({f"D{a}:{b}" for e in q.get("evidence", []) for a, b in _EVIDENCE.findall(str(e))})
        questions.append({"question": q["question"], "category": q["category"], "evidence": ev})
    return {"name": path.stem, "turns": turns, "questions": questions, "day1": day0.isoformat()}


def turn_text(turn: dict, with_speaker: bool = True) -> str:
    """A turn as the baselines see it: "speaker: text (shares a photo: caption)"."""
    text = turn["text"] + (f" (shares a photo: {turn['caption']})" if turn["caption"] else "")
    return f"{turn['speaker']}: {text}" if with_speaker else text


def recall(ranked: list[str], evidence: list[str], session_of: dict[str, int], k: int) -> tuple[float, float]:
    """(turn recall@k, session recall@k) of one question."""
    top = ranked[:k]
    turn = len(set(top) & set(evidence)) / len(evidence)
    ev_s = {session_of[e] for e in evidence}
    sess = len({session_of[t] for t in top if t in session_of} & ev_s) / len(ev_s)
    return turn, sess


def rrf(*rankings: list[str], k: int = 60) -> list[str]:
    score: dict[str, float] = {}
    for ranking in rankings:
        for r, item in enumerate(ranking, 1):
            score[item] = score.get(item, 0.0) + 1.0 / (k + r)
    return sorted(score, key=lambda i: -score[i])


def store_configs(day1: str) -> dict[str, MemoryConfig]:
    """Retrieval-time variants over the same records; the last one ("before") archives what it finds faded."""
    default = MemoryConfig()
    return {
        "store default": default,
        "store relevance-only": replace(default, weights=RetrievalWeights(0.0, 0.0, 1.0, 0.0, 0.0, 0.0)),
        "store cosine-only fusion": replace(default, fusion="cosine"),
        "store RRF fusion": replace(default, fusion="rrf"),
        "store default + day1_date": replace(default, day1_date=day1),
        # opt-in session coverage (values chosen on the five development conversations, docs/memory.md)
        "store + day diversity 0.75": replace(default, day_diversity=0.75),
        "store + day ctx 2, div 0.75": replace(default, day_context=2.0, day_diversity=0.75),
        "store before issue 10": replace(default, fusion="cosine", forgetting="hide",
                                         weights=RetrievalWeights(0.5, 1.0, 3.0, 0.0, 0.0, 0.0)),
    }


def run_conversation(conv: dict, root: Path, k_max: int = 10, configs: list[str] | None = None) -> dict:
    """Ingest one conversation, ask its questions; returns per-method per-question recalls and timings.

    ``configs``: names of :func:`store_configs` to score (default all; "store default" is always scored, it gives
    the latency)."""
    store = MemoryStore(root / conv["name"], robot="locomo")
    id_to_dia: dict[str, str] = {}
    session_of = {t["dia_id"]: t["session"] for t in conv["turns"]}
    valid = [q for q in conv["questions"] if q["evidence"] and all(e in session_of for e in q["evidence"])]
    t0 = time.perf_counter()
    for n, t in enumerate(conv["turns"]):
        cues = f"shares a photo: {t['caption']}" if t["caption"] else ""
        eid = store.add_episode(time=t["time"], speaker=t["speaker"], utterance=t["text"], cues=cues, importance=5)
        id_to_dia[eid] = t["dia_id"]
        last = n + 1 == len(conv["turns"])
        if last or conv["turns"][n + 1]["session"] != t["session"]:
            store.sweep(t["time"])  # end of the session's day: faded memories move to the archive
    insert_s = time.perf_counter() - t0
    now = conv["turns"][-1]["time"].plus(24.0)
    out: dict = {"n_turns": len(conv["turns"]), "n_questions": len(valid), "insert_s": insert_s,
                 "archived_after_ingest": store.count("archived"), "methods": {}, "latency_s": [], "cpu_s": []}
    variants = store_configs(conv["day1"])
    unknown = sorted(set(configs or []) - set(variants))
    if unknown:
        raise ValueError(f"run_conversation: unknown configs {unknown}; allowed: {sorted(variants)}")
    for name, cfg in variants.items():
        if configs is not None and name != "store default" and name not in configs:
            continue
        store.config = cfg
        rows = []
        for q in valid:
            t1, c1 = time.perf_counter(), time.process_time()
            hits = store.retrieve(q["question"], now=now, k=k_max, refresh=False)
            if name == "store default":
                out["latency_s"].append(time.perf_counter() - t1)
                out["cpu_s"].append(time.process_time() - c1)  # CPU of this process: less load-dependent
            ranked = [id_to_dia[h.id] for h in hits if h.id in id_to_dia]
            rows.append([*recall(ranked, q["evidence"], session_of, 5), *recall(ranked, q["evidence"], session_of, 10)])
        out["methods"][name] = rows
    # baselines outside the store, on the same turns
    dia = [t["dia_id"] for t in conv["turns"]]
    emb = get_embedder()
    qv = emb.embed([q["question"] for q in valid])  # (nq, 384)
    lex = LexicalIndex()
    for t in conv["turns"]:
        lex.add(t["dia_id"], "turns", turn_text(t))
    cos_rank = {}
    for label, with_speaker in (("cosine 'speaker: text'", True), ("cosine text alone", False)):
        tv = emb.embed([turn_text(t, with_speaker) for t in conv["turns"]])  # (n, 384)
        sims = qv @ tv.T
        cos_rank[label] = [[dia[j] for j in np.argsort(-s, kind="stable")] for s in sims]
    bm = [[i for i, _, _ in lex.search(q["question"], len(dia), ["turns"])] for q in valid]
    fused = [rrf(c, b) for c, b in zip(cos_rank["cosine 'speaker: text'"], bm)]
    for label, rankings in (*cos_rank.items(), ("BM25", bm), ("cosine + BM25 (RRF)", fused)):
        out["methods"][label] = [[*recall(r, q["evidence"], session_of, 5), *recall(r, q["evidence"], session_of, 10)]
                                 for r, q in zip(rankings, valid)]
    out["categories"] = [q["category"] for q in valid]
    return out


def bootstrap(values: np.ndarray, seed: int, n: int = 2000) -> tuple[float, float]:
    rng = np.random.default_rng(seed)
    means = rng.choice(values, size=(n, values.size), replace=True).mean(axis=1)
    return float(np.percentile(means, 2.5)), float(np.percentile(means, 97.5))


def report(results: list[dict], seed: int) -> dict:
    cats = np.concatenate([np.array(r["categories"]) for r in results])
    methods = list(results[0]["methods"])
    summary: dict = {"n_questions": int(cats.size), "n_turns": sum(r["n_turns"] for r in results), "methods": {}}
    header = f"{'method':<28}" + "".join(f"{CATEGORY_NAMES[c][:11] + ' (n=' + str(int((cats == c).sum())) + ')':>26}"
                                         for c in CATEGORIES) + f"{'all (n=' + str(cats.size) + ')':>40}"
    print("turn R@5/R@10 | session R@5/R@10, categories 1-4")
    print(header)
    for m in methods:
        rows = np.concatenate([np.array(r["methods"][m]) for r in results])  # (nq, 4): tR5 sR5 tR10 sR10
        line = f"{m:<28}"
        per = {}
        for c in CATEGORIES:
            sel = rows[cats == c]
            per[c] = sel.mean(axis=0).tolist() if sel.size else [float("nan")] * 4
            line += f"{per[c][0]:>7.2f}{per[c][2]:>5.2f} |{per[c][1]:>5.2f}{per[c][3]:>5.2f}  "
        allm = rows.mean(axis=0)
        lo, hi = bootstrap(rows[:, 2], seed)
        slo, shi = bootstrap(rows[:, 3], seed)
        line += (f"  {allm[0]:.2f} {allm[2]:.2f} [{lo:.2f}, {hi:.2f}] | {allm[1]:.2f} {allm[3]:.2f} "
                 f"[{slo:.2f}, {shi:.2f}]")
        print(line)
        summary["methods"][m] = {"turn_r5": allm[0], "session_r5": allm[1], "turn_r10": allm[2],
                                 "session_r10": allm[3], "turn_r10_ci95": [lo, hi], "session_r10_ci95": [slo, shi],
                                 "per_category": {CATEGORY_NAMES[c]: dict(zip(["turn_r5", "session_r5", "turn_r10",
                                                                              "session_r10"], per[c]))
                                                  for c in CATEGORIES}}
    lat = np.concatenate([np.array(r["latency_s"]) for r in results]) * 1000.0
    cpu = np.concatenate([np.array(r.get("cpu_s", [])) for r in results]) * 1000.0
    ins = sum(r["n_turns"] for r in results) / sum(r["insert_s"] for r in results)
    summary.update(insert_per_s=ins, retrieve_p50_ms=float(np.percentile(lat, 50)),
                   retrieve_p95_ms=float(np.percentile(lat, 95)), n_latency=int(lat.size),
                   retrieve_cpu_p50_ms=float(np.percentile(cpu, 50)) if cpu.size else None,
                   retrieve_cpu_p95_ms=float(np.percentile(cpu, 95)) if cpu.size else None,
                   archived_after_ingest=sum(r["archived_after_ingest"] for r in results),
                   load_average_1min=os.getloadavg()[0])
    print(f"add_episode insert rate {ins:.1f} turns/s over {summary['n_turns']} turns "
          f"(embedding + confirmed write + BM25 update; end-of-session sweeps included); "
          f"{summary['archived_after_ingest']} turns archived by the sweeps")
    print(f"retrieve k=10 (store default): p50 {summary['retrieve_p50_ms']:.1f} ms, p95 "
          f"{summary['retrieve_p95_ms']:.1f} ms wall over {lat.size} queries (load average "
          f"{summary['load_average_1min']:.1f})" + (f"; CPU p50 {summary['retrieve_cpu_p50_ms']:.1f} ms, p95 "
                                                    f"{summary['retrieve_cpu_p95_ms']:.1f} ms" if cpu.size else ""))
    return summary


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--data", type=Path, default=Path(os.environ.get("ROBOCHAR_LOCOMO", DEFAULT_DATA)),
                        help="folder of LoCoMo conv-*.json files")
    parser.add_argument("--quick", action="store_true", help="one conversation")
    parser.add_argument("--limit", type=int, default=0, help="at most this many conversations (0 = all)")
    parser.add_argument("--seed", type=int, default=0, help="bootstrap seed")
    parser.add_argument("--out", type=Path, default=None, help="also write the numbers as JSON here")
    args = parser.parse_args(argv)
    files = sorted(args.data.glob("*.json"))
    if not files:
        raise SystemExit(f"no LoCoMo .json files in {args.data} (give --data DIR)")
    files = files[:1] if args.quick else files[: args.limit or None]
    root = Path(tempfile.mkdtemp(prefix="robochar-locomo-"))
    results = []
    try:
        for f in files:
            conv = load_conversation(f)
            t0 = time.perf_counter()
            results.append(run_conversation(conv, root))
            print(f"{conv['name']}: {len(conv['turns'])} turns, {results[-1]['n_questions']} questions, "
                  f"{time.perf_counter() - t0:.0f} s", flush=True)
    finally:
        shutil.rmtree(root, ignore_errors=True)
    summary = report(results, args.seed)
    summary["files"] = [f.name for f in files]
    if args.out:
        args.out.write_text(json.dumps(summary, indent=2))
    return summary


if __name__ == "__main__":
    main()
