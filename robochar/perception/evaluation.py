"""Gold-labelled cue sets and accuracy of :class:`~robochar.perception.Perception` on them."""

from __future__ import annotations

import math
from pathlib import Path

from robochar.util import yamlio
from robochar.perception.core import PERCEPTION_DIR, Perception, PerceptionConfig


def _load_yaml(path: str | Path) -> dict:
    """One YAML data file of ``data/perception``."""
    return yamlio.safe_load(Path(path).read_text(encoding="utf-8"))


def valence_class(value: float, band: float = PerceptionConfig.neutral_band) -> str:
    """"neg", "neu" or "pos" for a valence in [-1, 1]."""
    return "pos" if value > band else "neg" if value < -band else "neu"


def load_appendix_cues(path: Path | None = None) -> list[dict]:
    """The gold-labelled appendix cues (``data/perception/appendix_cues.yaml``)."""
    return list(_load_yaml(str(path or PERCEPTION_DIR / "appendix_cues.yaml"))["cues"])


def load_cue_testset(path: Path | None = None) -> list[dict]:
    """The held-out cue test set (``data/perception/cue_testset.yaml``): cue descriptions written from the emotion
    categories' definitions, never from the paper's cues; utterance empty, no sarcasm, in :func:`evaluate`'s format."""
    items = _load_yaml(str(path or PERCEPTION_DIR / "cue_testset.yaml"))["cues"]
    return [{"utterance": "", "sarcasm": False} | dict(item) for item in items]


def evaluate(perception: Perception, items: list[dict] | None = None) -> dict:
    """Accuracy of ``perception`` on gold-labelled cues.

    Returns:
        Dict with ``n``, ``emotion_acc`` (top-1 in the acceptable set), ``emotion_top3_acc``, ``valence_acc`` (class in
        the acceptable set), ``sarcasm_acc``, ``sarcasm_detected`` (ids) and ``rows`` (one per item).
    """
    items = load_appendix_cues() if items is None else items
    rows = []
    for item in items:
        f = perception.analyse(item["utterance"], item["cues"])
        top3 = [name for name, _ in f.top(3)]
        rows.append(dict(
            id=item["id"], cues=item["cues"], emotion=f.emotion, gold=item["emotions"],
            emotion_ok=f.emotion in item["emotions"], top3_ok=bool(set(top3) & set(item["emotions"])),
            valence=f.valence, valence_class=f.valence_class(perception.config.neutral_band),
            valence_ok=f.valence_class(perception.config.neutral_band) in item["valence"],
            sarcasm=f.sarcasm, sarcasm_score=f.sarcasm_score, sarcasm_ok=f.sarcasm == bool(item["sarcasm"]),
        ))
    n = len(rows)
    mean = lambda key: sum(r[key] for r in rows) / n if n else math.nan  # noqa: E731
    return dict(n=n, emotion_acc=mean("emotion_ok"), emotion_top3_acc=mean("top3_ok"), valence_acc=mean("valence_ok"),
                sarcasm_acc=mean("sarcasm_ok"), sarcasm_detected=[r["id"] for r in rows if r["sarcasm"]], rows=rows)


def category_to_meld(data_dir: Path | None = None) -> dict[str, str]:
    """robochar category -> the first MELD emotion that lists it in ``meld_map.yaml`` (the coarse mapping)."""
    spread = _load_yaml(str(Path(data_dir or PERCEPTION_DIR) / "meld_map.yaml"))["meld_to_categories"]
    out: dict[str, str] = {}
    for meld, names in spread.items():
        for name in names:
            out.setdefault(name, meld)
    return out


def evaluate_meld(perception: Perception, rows: list[dict]) -> dict:
    """Words-only scores on MELD rows (:func:`robochar.perception.words.load_meld`), each with accuracy and macro-F1.

    Readers: ``majority`` (always neutral), ``vader`` (compound, |c| < 0.05 neutral; sentiment only), ``head`` (the
    words head's argmax, MELD's own classes), ``perception`` (:meth:`Perception.analyse` with no cues: sentiment from
    the valence class, emotion from the top category mapped by :func:`category_to_meld`).

    Returns:
        ``{"n", "sentiment": {reader: {"acc", "macro_f1", "neutral"}}, "emotion": {reader: {...}}, "gold_neutral":
        {task: n}, "ms_per_utterance"}``; ``neutral`` is how many utterances the reader read as neutral.
    """
    import time

    import numpy as np

    from robochar.perception.words import MELD_EMOTIONS, SENTIMENTS, macro_f1

    gold_s = [r["sentiment"] for r in rows]
    gold_e = [r["emotion"] for r in rows]
    to_meld = category_to_meld()
    band = perception.config.neutral_band
    pred: dict[str, dict[str, list]] = {"sentiment": {"majority": [], "vader": [], "head": [], "perception": []},
                                        "emotion": {"majority": [], "head": [], "perception": []}}
    cls = {"neg": "negative", "neu": "neutral", "pos": "positive"}
    start = time.perf_counter()
    for r in rows:
        f = perception.analyse(r["utterance"], "")
        pred["sentiment"]["perception"].append(cls[f.valence_class(band)])
        pred["emotion"]["perception"].append(to_meld[f.emotion])
        if f.words:
            pred["sentiment"]["head"].append(max(f.words["sentiment"], key=f.words["sentiment"].get))
            pred["emotion"]["head"].append(max(f.words["emotion"], key=f.words["emotion"].get))
    elapsed = time.perf_counter() - start
    for r in rows:
        c = perception._vader.polarity_scores(r["utterance"])["compound"]
        pred["sentiment"]["vader"].append("neutral" if abs(c) < 0.05 else "positive" if c > 0 else "negative")
        pred["sentiment"]["majority"].append("neutral")
        pred["emotion"]["majority"].append("neutral")
    out: dict = {"n": len(rows), "ms_per_utterance": 1000 * elapsed / max(1, len(rows)),
                 "gold_neutral": {"sentiment": gold_s.count("neutral"), "emotion": gold_e.count("neutral")}}
    for task, gold, labels in (("sentiment", gold_s, SENTIMENTS), ("emotion", gold_e, MELD_EMOTIONS)):
        out[task] = {}
        for reader, p in pred[task].items():
            if len(p) != len(gold):
                continue
            out[task][reader] = {"acc": float(np.mean(np.asarray(p) == np.asarray(gold))),
                                 "macro_f1": macro_f1(gold, p, labels), "neutral": p.count("neutral")}
    return out
