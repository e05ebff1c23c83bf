"""Perception accuracy on the paper's appendix cues, on the held-out cue test set, and on MELD dev (words only).

Prints the combined reader and its parts: VADER on the words alone (valence only), the MiniLM prototypes alone, the
cue lexicon alone. Emotion accuracy counts a top-1 category in the item's acceptable set; "primary" counts only the
first gold category; valence accuracy counts the neg/neu/pos class; sarcasm accuracy counts the flag.

MELD dev (words only, data in ../shared/data/meld or $ROBOCHAR_MELD_DIR; the words head was fitted on train by
tools/train_perception.py) is scored next to VADER and the majority class, with the situation layer on (the default)
and off, and how many utterances each reader reads as neutral; --quick scores its first 300 utterances.

Usage:
    python benchmarks/perception.py [--quick] [--rows] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import replace

from robochar.perception import Perception, evaluate, load_appendix_cues, load_cue_testset, valence_class
from robochar.perception.evaluation import evaluate_meld
from robochar.perception.words import load_meld, meld_dir


def vader_only(perception: Perception, items: list[dict]) -> float:
    """Valence-class accuracy of VADER's compound on the words (the issue's baseline)."""
    ok = 0
    for item in items:
        v = perception._vader.polarity_scores(item["utterance"])["compound"]
        ok += valence_class(v, perception.config.neutral_band) in item["valence"]
    return ok / len(items)


def words_part_ms(perception: Perception, texts: list[str]) -> float:
    """Milliseconds per utterance of the words part alone: one MiniLM embedding and the words head."""
    start = time.perf_counter()
    for text in texts:
        vec = perception._embedder.embed([text])
        perception._words_head.predict(vec, [text], perception._vader)
    return 1000 * (time.perf_counter() - start) / max(1, len(texts))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", action="store_true", help="print one line per cue")
    parser.add_argument("--json", help="also write the numbers to this file")
    parser.add_argument("--quick", action="store_true", help="MELD dev: the first 300 utterances only")
    args = parser.parse_args()
    items = load_appendix_cues()
    t0 = time.perf_counter()
    full = Perception()
    init_s = time.perf_counter() - t0
    t0 = time.perf_counter()
    report = evaluate(full, items)
    per_item_ms = (time.perf_counter() - t0) / len(items) * 1000
    variants = {
        "combined (lexicon + MiniLM + VADER)": report,
        "MiniLM prototypes only": evaluate(Perception(replace(full.config, lexicon_weight=0.0),
                                                      embedder=full._embedder), items),
        "cue lexicon only": evaluate(Perception(replace(full.config, embedding_weight=1e-9),
                                                embedder=full._embedder), items),
    }
    primary = sum(r["emotion"] == item["emotions"][0] for r, item in zip(report["rows"], items)) / len(items)
    print(f"appendix cues: {len(items)} (4 scenario openings + 20 reactions)")
    print(f"{'reader':40s} {'emotion':>8s} {'top-3':>6s} {'valence':>8s} {'sarcasm':>8s}")
    for name, r in variants.items():
        print(f"{name:40s} {r['emotion_acc']:8.3f} {r['emotion_top3_acc']:6.3f} {r['valence_acc']:8.3f} "
              f"{r['sarcasm_acc']:8.3f}")
    print(f"{'VADER on the words only':40s} {'-':>8s} {'-':>6s} {vader_only(full, items):8.3f} {'-':>8s}")
    print(f"combined, primary gold category only: emotion {primary:.3f}")
    print(f"sarcasm detected in: {report['sarcasm_detected']} (gold: "
          f"{[i['id'] for i in items if i['sarcasm']]})")
    print(f"time: init {init_s:.2f} s (embedder + prototypes), {per_item_ms:.1f} ms per percept")
    held_out = load_cue_testset()
    cue_report = evaluate(full, held_out)
    print(f"held-out cue test set (data/perception/cue_testset.yaml, cues only): n={cue_report['n']} "
          f"emotion {cue_report['emotion_acc']:.3f}, top-3 {cue_report['emotion_top3_acc']:.3f}, "
          f"valence {cue_report['valence_acc']:.3f}")
    dev = load_meld(meld_dir() / "dev_sent_emo.csv")
    dev = dev[:300] if args.quick else dev
    meld = evaluate_meld(full, dev)
    no_layer = evaluate_meld(Perception(replace(full.config, situation=False), embedder=full._embedder), dev)
    meld["sentiment"]["perception_no_situation"] = no_layer["sentiment"]["perception"]
    meld["emotion"]["perception_no_situation"] = no_layer["emotion"]["perception"]
    words_ms = words_part_ms(full, [r["utterance"] for r in dev[:200]])
    print(f"MELD dev, words only: n={meld['n']} (targets: sentiment macro-F1 >= 0.55, emotion macro-F1 >= 0.35); "
          f"gold neutral {meld['gold_neutral']['sentiment']}")
    print(f"  {'reader':38s} {'sent acc':>8s} {'sent F1':>8s} {'emo acc':>8s} {'emo F1':>8s} {'neutral':>12s}")
    for reader, name in (("majority", "majority class (neutral)"), ("vader", "VADER compound"),
                         ("head", "words head (MELD classes)"), ("perception", "Perception.analyse (coarse 7)"),
                         ("perception_no_situation", "  the same, situation layer off")):
        s, e = meld["sentiment"].get(reader), meld["emotion"].get(reader)
        cell = lambda d, k: f"{d[k]:8.3f}" if d else f"{'-':>8s}"  # noqa: E731
        neutral = "/".join(str(d["neutral"]) if d else "-" for d in (s, e))
        print(f"  {name:38s} {cell(s, 'acc')} {cell(s, 'macro_f1')} {cell(e, 'acc')} {cell(e, 'macro_f1')} "
              f"{neutral:>12s}")
    print(f"  time: words part (MiniLM embedding + head) {words_ms:.2f} ms per utterance; whole analyse() "
          f"{meld['ms_per_utterance']:.1f} ms per utterance")
    if args.rows:
        for r in report["rows"] + cue_report["rows"]:
            mark = "ok " if r["emotion_ok"] and r["valence_ok"] else "ERR"
            print(f"  {mark} {r['id']:3s} {r['emotion']:13s} {r['valence']:+.2f} {'sarcasm' if r['sarcasm'] else '':7s} "
                  f"gold {r['gold']}  [{r['cues']}]")
    if args.json:
        out = {name: {k: v for k, v in r.items() if k != "rows"} for name, r in variants.items()}
        out["vader_words_valence_acc"] = vader_only(full, items)
        out["cue_testset"] = {k: v for k, v in cue_report.items() if k != "rows"}
        out["meld_dev"] = meld | {"words_part_ms": words_ms}
        with open(args.json, "w", encoding="utf-8") as fh:
            json.dump(out, fh, indent=2)


if __name__ == "__main__":
    main()
