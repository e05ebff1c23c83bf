"""The words channel's learned part: a softmax-regression head on MiniLM sentence embeddings, fitted on MELD train.

Two heads share one feature vector per utterance: the L2-normalised all-MiniLM-L6-v2 embedding (384) that perception
already computes, VADER's four scores (neg, neu, pos, compound) and three surface features ("!", "?", log length),
the last seven standardised with the training set's mean and standard deviation. The sentiment head predicts MELD's
three sentiments, the emotion head its seven emotions. ``tools/train_perception.py`` fits both (seeded, class-balanced
cross-entropy with L2, full-batch Adam; hyper-parameters chosen on a dialogue-disjoint split of train) and writes
``data/perception/meld_head.npz``; the numbers on MELD dev are printed by ``benchmarks/perception.py``.

Example:
    >>> head = WordsHead.load()
    >>> sent, emo = head.predict(embedder.embed(["Oh my God, this is great!"]), ["Oh my God, this is great!"], vader)
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from robochar import DATA_DIR

#: MELD's sentiment classes (the sentiment head's output order).
SENTIMENTS = ("negative", "neutral", "positive")
#: MELD's emotion classes (the emotion head's output order).
MELD_EMOTIONS = ("anger", "disgust", "fear", "joy", "neutral", "sadness", "surprise")
#: The committed weights.
WORDS_HEAD_PATH = DATA_DIR / "perception" / "meld_head.npz"
#: Number of non-embedding features (VADER neg, neu, pos, compound; "!", "?", log length).
N_EXTRA = 7


def extra_features(texts: list[str], vader) -> np.ndarray:
    """VADER's neg/neu/pos/compound and surface features of each text: (n, 7) float32, unstandardised."""
    rows = []
    for text in texts:
        s = vader.polarity_scores(text)
        rows.append([s["neg"], s["neu"], s["pos"], s["compound"], float("!" in text), float("?" in text),
                     math.log1p(len(text.split()))])
    return np.asarray(rows, dtype=np.float32).reshape(len(texts), N_EXTRA)


def softmax(z: np.ndarray) -> np.ndarray:
    """Row-wise softmax of (n, k) logits."""
    z = z - z.max(axis=1, keepdims=True)
    e = np.exp(z)
    return e / e.sum(axis=1, keepdims=True)


@dataclass
class SoftmaxFit:
    """Settings of :func:`fit_softmax`.

    Attributes:
        l2: L2 penalty on the weights (not the bias), per example.
        epochs: Full-batch Adam steps.
        lr: Adam step size.
        balanced: Weight each class by n / (k * n_class) (macro-F1 is the target metric).
    """

    l2: float = 1e-3
    epochs: int = 150
    lr: float = 0.1
    balanced: bool = True


def fit_softmax(x: np.ndarray, y: np.ndarray, n_classes: int, fit: SoftmaxFit, seed: int = 0) -> tuple[np.ndarray,
                                                                                                        np.ndarray]:
    """Multinomial logistic regression by full-batch Adam.

    Args:
        x: (n, d) features.
        y: (n,) integer labels in [0, n_classes).
        n_classes: k.
        fit: Penalty, steps, step size, class balancing.
        seed: Seed of the small random initialisation.

    Returns:
        W (d, k) and b (k,), float32.
    """
    rng = np.random.default_rng(seed)
    x = np.asarray(x, np.float64)  # one dtype: mixed float32/float64 products are ~3x slower
    n, d = x.shape
    w = rng.normal(0.0, 0.01, size=(d, n_classes))
    b = np.zeros(n_classes)
    onehot = np.eye(n_classes)[y]  # (n, k)
    counts = np.bincount(y, minlength=n_classes).astype(float)
    cw = n / (n_classes * np.maximum(counts, 1.0)) if fit.balanced else np.ones(n_classes)
    sw = cw[y][:, None] / n  # (n, 1) per-example weight, sums to ~1
    mw, vw, mb, vb = np.zeros_like(w), np.zeros_like(w), np.zeros_like(b), np.zeros_like(b)
    beta1, beta2, eps = 0.9, 0.999, 1e-8
    for t in range(1, fit.epochs + 1):
        p = softmax(x @ w + b)
        g = (p - onehot) * sw  # (n, k)
        gw = x.T @ g + fit.l2 * w
        gb = g.sum(axis=0)
        for param, grad, m, v in ((w, gw, mw, vw), (b, gb, mb, vb)):
            m *= beta1
            m += (1 - beta1) * grad
            v *= beta2
            v += (1 - beta2) * grad * grad
            param -= fit.lr * (m / (1 - beta1**t)) / (np.sqrt(v / (1 - beta2**t)) + eps)
    return w.astype(np.float32), b.astype(np.float32)


def macro_f1(gold: list[str] | np.ndarray, pred: list[str] | np.ndarray, labels: tuple[str, ...]) -> float:
    """Unweighted mean of the per-class F1 over ``labels`` (a class never predicted nor gold counts 0)."""
    gold, pred = np.asarray(gold), np.asarray(pred)
    scores = []
    for label in labels:
        tp = float(np.sum((pred == label) & (gold == label)))
        fp = float(np.sum((pred == label) & (gold != label)))
        fn = float(np.sum((pred != label) & (gold == label)))
        scores.append(0.0 if tp == 0 else 2 * tp / (2 * tp + fp + fn))
    return float(np.mean(scores))


def load_meld(path: str | Path) -> list[dict]:
    """Rows of a MELD csv (``train_sent_emo.csv`` / ``dev_sent_emo.csv``) as dicts with ``utterance``, ``emotion``,
    ``sentiment``, ``dialogue``; typographic apostrophes and quotes normalised to ASCII.

    Raises:
        ValueError: A row whose emotion or sentiment is not one of MELD's classes (names the row and the value).
    """
    rows = []
    with open(path, encoding="utf-8", newline="") as fh:
        for i, r in enumerate(csv.DictReader(fh)):
            text = r["Utterance"].replace("\u2019", "'").replace("\u2018", "'").replace("\u201c", '"')
            text = text.replace("\u201d", '"').replace("\u0092", "'").replace("\x92", "'")
            if r["Emotion"] not in MELD_EMOTIONS or r["Sentiment"] not in SENTIMENTS:
                raise ValueError(f"{path} row {i}: emotion {r['Emotion']!r} / sentiment {r['Sentiment']!r}; allowed: "
                                 f"{MELD_EMOTIONS} / {SENTIMENTS}")
            rows.append(dict(utterance=" ".join(text.split()), emotion=r["Emotion"], sentiment=r["Sentiment"],
                             dialogue=int(r["Dialogue_ID"])))
    return rows


def held_out_dialogues(rows: list[dict], seed: int = 0) -> np.ndarray:
    """(n,) bool mask of the rows in a seeded 20 % of the dialogues (model selection held out from fitting, split by
    dialogue so that no conversation is on both sides)."""
    rng = np.random.default_rng(seed)
    dialogues = np.array(sorted({r["dialogue"] for r in rows}))
    held = set(rng.choice(dialogues, size=len(dialogues) // 5, replace=False).tolist())
    return np.array([r["dialogue"] in held for r in rows])


def meld_dir() -> Path:
    """The MELD development data: $ROBOCHAR_MELD_DIR, else the first ``shared/data/meld`` beside the checkout or
    one level up (the project's ``../shared/data/``).

    Raises:
        FileNotFoundError: No folder with ``train_sent_emo.csv`` (names the places looked in).
    """
    import os

    root = Path(__file__).resolve().parents[2]
    env = os.environ.get("ROBOCHAR_MELD_DIR")
    places = [Path(env)] if env else [root.parent / "shared" / "data" / "meld",
                                      root.parent.parent / "shared" / "data" / "meld"]
    for place in places:
        if (place / "train_sent_emo.csv").is_file():
            return place
    raise FileNotFoundError(f"MELD data not found in {[str(p) for p in places]}; set ROBOCHAR_MELD_DIR")


class WordsHead:
    """The fitted heads (see the module docstring); :meth:`load` reads ``meld_head.npz``.

    Attributes:
        mean, std: (7,) standardisation of the extra features.
        w_sent, b_sent: (391, 3) and (3,) sentiment head.
        w_emo, b_emo: (391, 7) and (7,) emotion head.
        meta: Training provenance (seed, data, hyper-parameters) as stored in the file.
    """

    def __init__(self, mean, std, w_sent, b_sent, w_emo, b_emo, meta: dict | None = None) -> None:
        self.mean, self.std = np.asarray(mean, np.float32), np.asarray(std, np.float32)
        self.w_sent, self.b_sent = np.asarray(w_sent, np.float32), np.asarray(b_sent, np.float32)
        self.w_emo, self.b_emo = np.asarray(w_emo, np.float32), np.asarray(b_emo, np.float32)
        self.meta = dict(meta or {})
        if self.w_sent.shape[1] != len(SENTIMENTS) or self.w_emo.shape[1] != len(MELD_EMOTIONS):
            raise ValueError(f"words head: expected {len(SENTIMENTS)} sentiment and {len(MELD_EMOTIONS)} emotion "
                             f"outputs, got {self.w_sent.shape[1]} and {self.w_emo.shape[1]}")

    @classmethod
    def load(cls, path: str | Path = WORDS_HEAD_PATH) -> "WordsHead":
        """Read weights written by :meth:`save`."""
        import json

        with np.load(path) as z:
            meta = json.loads(str(z["meta"])) if "meta" in z else {}
            return cls(z["mean"], z["std"], z["w_sent"], z["b_sent"], z["w_emo"], z["b_emo"], meta)

    def save(self, path: str | Path) -> Path:
        """Write the weights (float32) and provenance to ``path`` (.npz)."""
        import json

        path = Path(path)
        np.savez_compressed(path, mean=self.mean, std=self.std, w_sent=self.w_sent, b_sent=self.b_sent,
                            w_emo=self.w_emo, b_emo=self.b_emo, meta=np.array(json.dumps(self.meta, sort_keys=True)))
        return path

    def features(self, embeddings: np.ndarray, extra: np.ndarray) -> np.ndarray:
        """(n, 391) features from (n, 384) embeddings and (n, 7) :func:`extra_features`."""
        return np.concatenate([embeddings, (extra - self.mean) / self.std], axis=1).astype(np.float32)

    def predict(self, embeddings: np.ndarray, texts: list[str], vader) -> tuple[np.ndarray, np.ndarray]:
        """Sentiment (n, 3) and emotion (n, 7) probabilities of ``texts`` with their (n, 384) ``embeddings``."""
        x = self.features(np.asarray(embeddings, np.float32), extra_features(texts, vader))
        return softmax(x @ self.w_sent + self.b_sent), softmax(x @ self.w_emo + self.b_emo)
