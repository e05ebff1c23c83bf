"""Fit the words channel's MELD head (robochar.perception.words) on MELD train and write its weights.

Hyper-parameters (L2 penalty) are chosen on a dialogue-disjoint 20 % of train (seeded), by macro-F1; the final heads are
then fitted on all of train. MELD dev is never read here (benchmarks/perception.py reports on it); the test split is
not used at all. Same seed and data -> the same weights (full-batch optimisation, seeded initialisation).

Usage:
    python tools/train_perception.py [--meld DIR] [--seed 0] [--out data/perception/meld_head.npz]
"""

from __future__ import annotations

import argparse
import hashlib
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from robochar.embeddings import get_embedder  # noqa: E402
from robochar.perception.words import (MELD_EMOTIONS, SENTIMENTS, WORDS_HEAD_PATH, SoftmaxFit, WordsHead,  # noqa: E402
                                       extra_features, fit_softmax, held_out_dialogues, load_meld, macro_f1, meld_dir)

L2_GRID = (3e-4, 1e-3, 3e-3)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--meld", type=Path, default=None, help="folder with train_sent_emo.csv")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=WORDS_HEAD_PATH)
    parser.add_argument("--cache", type=Path, default=None,
                        help="optional .npy file to keep the train embeddings in between runs")
    args = parser.parse_args()
    from vaderSentiment.vaderSentiment import SentimentIntensityAnalyzer

    train_csv = (args.meld or meld_dir()) / "train_sent_emo.csv"
    rows = load_meld(train_csv)
    texts = [r["utterance"] for r in rows]
    t0 = time.perf_counter()
    if args.cache is not None and args.cache.is_file():
        emb = np.load(args.cache)
    else:
        emb = get_embedder().embed(texts)  # (n, 384)
        if args.cache is not None:
            np.save(args.cache, emb)
    extra = extra_features(texts, SentimentIntensityAnalyzer())  # (n, 7)
    print(f"train: {len(rows)} utterances embedded in {time.perf_counter() - t0:.1f} s")
    mean, std = extra.mean(axis=0), extra.std(axis=0) + 1e-6
    head0 = WordsHead(mean, std, np.zeros((391, 3)), np.zeros(3), np.zeros((391, 7)), np.zeros(7))
    x = head0.features(emb, extra)
    targets = {"sentiment": (np.array([SENTIMENTS.index(r["sentiment"]) for r in rows]), SENTIMENTS),
               "emotion": (np.array([MELD_EMOTIONS.index(r["emotion"]) for r in rows]), MELD_EMOTIONS)}

    val = held_out_dialogues(rows, args.seed)
    chosen, fitted = {}, {}
    for name, (y, labels) in targets.items():
        scores = {}
        for l2 in L2_GRID:
            w, b = fit_softmax(x[~val], y[~val], len(labels), SoftmaxFit(l2=l2), seed=args.seed)
            pred = np.argmax(x[val] @ w + b, axis=1)
            scores[l2] = macro_f1(y[val], pred, tuple(range(len(labels))))
        chosen[name] = max(scores, key=scores.get)
        print(f"{name}: macro-F1 on the held-out train dialogues by l2 "
              + ", ".join(f"{k:g}: {v:.3f}" for k, v in scores.items()) + f" -> l2 {chosen[name]:g}")
        fitted[name] = fit_softmax(x, y, len(labels), SoftmaxFit(l2=chosen[name]), seed=args.seed)
    digest = hashlib.sha256(train_csv.read_bytes()).hexdigest()[:16]
    meta = {"data": "MELD train_sent_emo.csv", "data_sha256_16": digest, "n_train": len(rows), "seed": args.seed,
            "l2": chosen, "fit": vars(SoftmaxFit()) | {"l2": "chosen per head"}, "script": "tools/train_perception.py",
            "model_selection": "dialogue-disjoint 20% of train, macro-F1"}
    head = WordsHead(mean, std, *fitted["sentiment"], *fitted["emotion"], meta=meta)
    print(f"wrote {head.save(args.out)}")


if __name__ == "__main__":
    main()
