"""How the no-cue reading of `Perception.analyse` scores on held-out MELD *train* dialogues, by setting.

`benchmarks/perception.py` reports MELD dev for the shipped settings; this script is where a setting could be
chosen without looking at dev. It refits the words head (same features, L2 and fit as `tools/train_perception.py`)
on 80 % of MELD train, split by dialogue with the same seed, and scores on the other 20 %:

* sentiment macro-F1 of the three-class valence (`valence_class(neutral_band)`) of the blend
  `words_head_weight * (P(pos) - P(neg)) + (1 - words_head_weight) * VADER`, per weight and band, next to the
  head's own argmax, and of the blend scaled by `1 - words_neutral_shrink * P(neutral)`, per shrink and band;
* emotion macro-F1 of `analyse()`'s top category mapped to MELD (as `benchmarks/perception.py` does), per
  `words_emotion_spread` and `words_emotion_weight`, next to the head's own argmax and to the head's argmax taken
  through the category round trip (each MELD emotion to its first category in `meld_map.yaml` and back: the best a
  reading in robochar's categories can score, since no category maps back to disgust);
* the situation layer on words alone (issue 36): sentiment and emotion macro-F1 and how many utterances read neutral,
  the layer off and on by `plain_words_min` (the least P(neutral) of the words head for the layer to move a words-only
  reading; 0: scaled by P(neutral) without a gate). 0.5 was set a priori (the head finds "no feeling" more likely than
  any feeling). With seeds 0, 1 and 2, sentiment is the layer-off value at every setting (words alone, the valence is
  the words'), emotion macro-F1 is at or above it for 0, 0.3 and 0.5 (means 0.3595, 0.3592, 0.3595; off 0.3556),
  and 0.5 moves the fewest utterances to neutral.

MELD dev and test are never read. Usage:
    python tools/perception_settings.py [--meld DIR] [--seed 0] [--cache train_embeddings.npy] [--situation-only]
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from robochar.embeddings import get_embedder  # noqa: E402
from robochar.perception import Perception  # noqa: E402
from robochar.perception.core import PERCEPTION_DIR, PerceptionConfig  # noqa: E402
from robochar.perception.evaluation import category_to_meld, evaluate_meld  # noqa: E402
from robochar.perception.words import (MELD_EMOTIONS, SENTIMENTS, SoftmaxFit, WordsHead, extra_features,  # noqa: E402
                                       fit_softmax, held_out_dialogues, load_meld, macro_f1, meld_dir, softmax)

HEAD_WEIGHTS = (0.6, 0.7, 0.8, 0.9, 1.0)
BANDS = (0.1, 0.15, 0.2, 0.25, 0.3)
EMOTION_WEIGHTS = (0.5, 0.7, 0.9, 1.0)
SPREADS = ("reading", "top")
SHRINKS = (0.0, 0.5, 1.0)
PLAIN_WORDS_MINS = (0.0, 0.3, 0.5, 0.7, 1.0)


def three_classes(valence: np.ndarray, band: float) -> np.ndarray:
    """0 negative, 1 neutral, 2 positive for each valence, with ``band`` as the neutral half-width (shape kept)."""
    return np.where(valence > band, 2, np.where(valence < -band, 0, 1))


def situation_grid(head: WordsHead, held_rows: list[dict]) -> None:
    """The no-cue reading with the situation layer off and on by ``plain_words_min`` (the refit head)."""
    print("situation layer on words alone: sentiment / emotion macro-F1 of analyse(), utterances read neutral "
          f"(sentiment / emotion; gold {sum(r['emotion'] == 'neutral' for r in held_rows)})")
    embedder = get_embedder()
    settings = [("layer off", {"situation": False})] + [(f"plain_words_min {m}", {"plain_words_min": m})
                                                         for m in PLAIN_WORDS_MINS]
    for name, change in settings:
        out = evaluate_meld(Perception(dataclasses.replace(PerceptionConfig(), **change), embedder=embedder,
                                       words_head=head), held_rows)
        s, e = out["sentiment"]["perception"], out["emotion"]["perception"]
        print(f"  {name:22} {s['macro_f1']:.4f} / {e['macro_f1']:.4f}   neutral {s['neutral']} / {e['neutral']}",
              flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--meld", type=Path, default=None, help="folder with train_sent_emo.csv")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--cache", type=Path, default=None, help="optional .npy file for the train embeddings")
    parser.add_argument("--situation-only", action="store_true", help="only the situation layer's grid")
    args = parser.parse_args()
    from vaderSentiment.vaderSentiment import SentimentIntensityAnalyzer

    vader = SentimentIntensityAnalyzer()
    rows = load_meld((args.meld or meld_dir()) / "train_sent_emo.csv")
    texts = [r["utterance"] for r in rows]
    if args.cache is not None and args.cache.is_file():
        emb = np.load(args.cache)
    else:
        emb = get_embedder().embed(texts)  # (n, 384)
        if args.cache is not None:
            np.save(args.cache, emb)
    extra = extra_features(texts, vader)  # (n, 7)
    val = held_out_dialogues(rows, args.seed)  # the split of tools/train_perception.py
    shipped = WordsHead.load()
    l2 = shipped.meta.get("l2", {"sentiment": 1e-3, "emotion": 1e-3})
    mean, std = extra[~val].mean(axis=0), extra[~val].std(axis=0) + 1e-6
    x = WordsHead(mean, std, np.zeros((391, 3)), np.zeros(3), np.zeros((391, 7)), np.zeros(7)).features(emb, extra)
    y_sent = np.array([SENTIMENTS.index(r["sentiment"]) for r in rows])
    y_emo = np.array([MELD_EMOTIONS.index(r["emotion"]) for r in rows])
    w_s, b_s = fit_softmax(x[~val], y_sent[~val], 3, SoftmaxFit(l2=l2["sentiment"]), seed=args.seed)
    w_e, b_e = fit_softmax(x[~val], y_emo[~val], 7, SoftmaxFit(l2=l2["emotion"]), seed=args.seed)
    head = WordsHead(mean, std, w_s, b_s, w_e, b_e)
    print(f"MELD train: {len(rows)} utterances; head refit on {int((~val).sum())}, scored on {int(val.sum())} "
          f"utterances of {len({r['dialogue'] for r, v in zip(rows, val) if v})} held-out dialogues (seed {args.seed})")

    held_rows = [r for r, v in zip(rows, val) if v]
    situation_grid(head, held_rows)
    if args.situation_only:
        return
    p_sent = softmax(x[val] @ w_s + b_s)  # (n_val, 3): negative, neutral, positive
    head_v = p_sent[:, 2] - p_sent[:, 0]
    vader_v = np.array([vader.polarity_scores(t)["compound"] for t, v in zip(texts, val) if v])
    gold = y_sent[val]
    print(f"sentiment macro-F1, the head's argmax: {macro_f1(gold, p_sent.argmax(axis=1), (0, 1, 2)):.3f}")
    print("sentiment macro-F1 of the valence class, words_head_weight (rows) x neutral_band (columns)")
    print("        " + "".join(f"{b:>7}" for b in BANDS))
    for w in HEAD_WEIGHTS:
        blend = w * head_v + (1.0 - w) * vader_v
        cells = [macro_f1(gold, three_classes(blend, b), (0, 1, 2)) for b in BANDS]
        print(f"  {w:<5} " + "".join(f"{c:>7.3f}" for c in cells))

    p_emo = softmax(x[val] @ w_e + b_e)  # (n_val, 7)
    to_meld = category_to_meld()
    spread = yaml.safe_load((PERCEPTION_DIR / "meld_map.yaml").read_text(encoding="utf-8"))["meld_to_categories"]
    round_trip = [to_meld[spread[MELD_EMOTIONS[i]][0]] for i in p_emo.argmax(axis=1)]
    print(f"emotion macro-F1, the head's argmax {macro_f1(y_emo[val], p_emo.argmax(axis=1), range(7)):.3f}; "
          f"through the category round trip {macro_f1([MELD_EMOTIONS[i] for i in y_emo[val]], round_trip, MELD_EMOTIONS):.3f}")
    print(f"with words_neutral_shrink k (rows) at words_head_weight {PerceptionConfig.words_head_weight}: the blend "
          "scaled by 1 - k * P(neutral), by neutral_band (columns)")
    blend = PerceptionConfig.words_head_weight * head_v + (1.0 - PerceptionConfig.words_head_weight) * vader_v
    for k in SHRINKS:
        shrunk = blend * (1.0 - k * p_sent[:, 1])
        cells = [macro_f1(gold, three_classes(shrunk, b), (0, 1, 2)) for b in BANDS]
        print(f"  {k:<5} " + "".join(f"{c:>7.3f}" for c in cells))

    print("emotion macro-F1 of analyse()'s top category mapped to MELD, by words_emotion_spread and words_emotion_weight")
    for how in SPREADS:
        for w in EMOTION_WEIGHTS:
            # the refit head: the shipped one was fitted on these dialogues too
            config = dataclasses.replace(PerceptionConfig(), words_emotion_weight=w, words_emotion_spread=how)
            out = evaluate_meld(Perception(config, words_head=head), held_rows)
            print(f"  {how:<8} {w:<5} analyse {out['emotion']['perception']['macro_f1']:.3f}", flush=True)
    config = dataclasses.replace(PerceptionConfig(), words_neutral_shrink=0.0)
    out = evaluate_meld(Perception(config, words_head=head), held_rows)
    print(f"  the defaults with words_neutral_shrink 0: emotion {out['emotion']['perception']['macro_f1']:.3f}, "
          f"sentiment {out['sentiment']['perception']['macro_f1']:.3f}")
    out = evaluate_meld(Perception(PerceptionConfig(), words_head=head), held_rows)
    print(f"  the defaults: emotion {out['emotion']['perception']['macro_f1']:.3f}, "
          f"sentiment {out['sentiment']['perception']['macro_f1']:.3f}", flush=True)


if __name__ == "__main__":
    main()
