"""The words head on MELD dev (words only): floors set from the first honest measurement, and reproducible fitting.

First measurement (benchmarks/perception.py --quick, dev utterances 0-299): words head sentiment macro-F1 0.621,
emotion macro-F1 0.395; Perception.analyse (coarse seven emotions) sentiment macro-F1 0.544, emotion 0.340.
With the "top" spread at weight 0.7 and the neutral shrink 1.0 (chosen on held-out train), the whole dev split:
analyse sentiment macro-F1 0.560, emotion 0.362.
"""

import numpy as np
import pytest

from robochar.perception import Perception
from robochar.perception.evaluation import category_to_meld, evaluate_meld
from robochar.perception.words import (MELD_EMOTIONS, WORDS_HEAD_PATH, SoftmaxFit, WordsHead, fit_softmax, load_meld,
                                       macro_f1, meld_dir)

try:
    DEV = load_meld(meld_dir() / "dev_sent_emo.csv")[:300]
except FileNotFoundError:  # pragma: no cover - the development data lives outside the checkout
    DEV = None


@pytest.fixture(scope="module")
def report():
    if DEV is None:
        pytest.skip("MELD development data not found (set ROBOCHAR_MELD_DIR)")
    return evaluate_meld(Perception(), DEV)


def test_words_head_floors_on_meld_dev(report):
    assert report["n"] == 300
    assert report["sentiment"]["head"]["macro_f1"] >= 0.58, report["sentiment"]
    assert report["emotion"]["head"]["macro_f1"] >= 0.36, report["emotion"]
    # and it beats the baselines it is reported next to
    assert report["sentiment"]["head"]["macro_f1"] > report["sentiment"]["vader"]["macro_f1"] + 0.1
    assert report["emotion"]["head"]["acc"] > report["emotion"]["majority"]["acc"]


def test_perception_words_only_floors_on_meld_dev(report):
    assert report["sentiment"]["perception"]["macro_f1"] >= 0.50, report["sentiment"]
    assert report["emotion"]["perception"]["macro_f1"] >= 0.30, report["emotion"]


def test_committed_weights_carry_their_provenance():
    head = WordsHead.load(WORDS_HEAD_PATH)
    assert head.meta["data"] == "MELD train_sent_emo.csv" and head.meta["seed"] == 0
    assert head.w_sent.shape == (391, 3) and head.w_emo.shape == (391, 7)
    assert set(category_to_meld().values()) <= set(MELD_EMOTIONS)


def test_fit_is_reproducible_from_the_seed_and_learns():
    rng = np.random.default_rng(3)
    x = rng.normal(size=(300, 12))
    y = (x[:, 0] > 0).astype(int) + (x[:, 1] > 1).astype(int)  # 3 classes, learnable
    a = fit_softmax(x, y, 3, SoftmaxFit(epochs=60), seed=5)
    b = fit_softmax(x, y, 3, SoftmaxFit(epochs=60), seed=5)
    assert all(np.array_equal(p, q) for p, q in zip(a, b))
    pred = np.argmax(x @ a[0] + a[1], axis=1)
    assert macro_f1(y, pred, (0, 1, 2)) > 0.6


def test_macro_f1_by_hand():
    assert macro_f1(["a", "a", "b"], ["a", "b", "b"], ("a", "b")) == pytest.approx((2 / 3 + 2 / 3) / 2)
    assert macro_f1(["a", "a"], ["a", "a"], ("a", "b")) == pytest.approx(0.5)  # an absent class scores 0


def test_meld_emotion_mass_follows_the_words_own_reading():
    """The head's MELD emotion mass goes to its categories by the words' own reading and keeps its total per MELD
    emotion: with the "reading" spread in proportion to it (equally where it gives the categories nothing), with the
    default "top" spread all of it to the category the reading ranks highest; a bad spread names the allowed ones."""
    from robochar.perception.core import PerceptionConfig

    top, reading = Perception(), Perception(PerceptionConfig(words_emotion_spread="reading"))
    assert top.config.words_emotion_spread == "top"
    p = top
    joy = [c for c in p.labels if category_to_meld()[c] == "joy"]  # in emotions.yaml order
    assert len(joy) >= 3
    meld = np.zeros(len(MELD_EMOTIONS))
    meld[MELD_EMOTIONS.index("joy")] = 0.8
    meld[MELD_EMOTIONS.index("surprise")] = 0.2
    within = np.zeros(len(p.labels))
    within[p.labels.index(joy[1])] = 0.3
    within[p.labels.index(joy[2])] = 0.1
    within[p.labels.index("surprised")] = 0.1
    within[p.labels.index("neutral")] = 0.5  # outside both groups: it takes none of their mass
    out = reading._spread_meld(meld, within)
    assert out.sum() == pytest.approx(1.0) and out[p.labels.index("surprised")] == pytest.approx(0.2)
    assert out[p.labels.index(joy[1])] == pytest.approx(0.6) and out[p.labels.index(joy[2])] == pytest.approx(0.2)
    assert out[p.labels.index("neutral")] == 0.0
    equal = reading._spread_meld(meld, np.zeros(len(p.labels)))  # no reading: joy's mass split equally
    assert [equal[p.labels.index(c)] for c in joy] == pytest.approx([0.8 / len(joy)] * len(joy))

    out = top._spread_meld(meld, within)
    assert out.sum() == pytest.approx(1.0) and out[p.labels.index(joy[1])] == pytest.approx(0.8)
    assert out[p.labels.index(joy[2])] == 0.0 and out[p.labels.index("surprised")] == pytest.approx(0.2)
    tie = top._spread_meld(meld, np.zeros(len(p.labels)))  # no reading: the first joy category in emotions.yaml
    assert tie[p.labels.index(joy[0])] == pytest.approx(0.8)
    with pytest.raises(ValueError, match=r"words_emotion_spread must be one of \['top', 'reading'\], got 'equal'"):
        Perception(PerceptionConfig(words_emotion_spread="equal"))


def test_a_given_words_head_replaces_the_shipped_one():
    """``Perception(words_head=...)`` reads the words with that head (how tools/perception_settings.py scores a head
    refit on part of MELD train): a head that always says "joy" and "positive" is what the reading reports."""
    shipped = WordsHead.load(WORDS_HEAD_PATH)
    d = shipped.w_sent.shape[0]
    joy = np.full(len(MELD_EMOTIONS), -10.0, np.float32)
    joy[MELD_EMOTIONS.index("joy")] = 10.0
    always = WordsHead(shipped.mean, shipped.std, np.zeros((d, 3)), np.array([-10.0, -10.0, 10.0]),
                       np.zeros((d, len(MELD_EMOTIONS))), joy)
    text = "The report is on the table."
    mine, default = Perception(words_head=always).analyse(text), Perception().analyse(text)
    assert mine.words["emotion"]["joy"] > 0.99 and mine.words["sentiment"]["positive"] > 0.99
    assert default.words["emotion"]["joy"] < 0.9
    assert mine.valence > default.valence


def test_without_cues_words_the_head_reads_as_neutral_carry_less_valence():
    """``words_neutral_shrink``: without cues the words' valence is scaled by 1 - k * P(neutral) of the head; with
    cues it is not; 0 turns it off; a value outside [0, 1] names the field and the range."""
    from robochar.perception.core import PerceptionConfig

    shipped = WordsHead.load(WORDS_HEAD_PATH)
    d = shipped.w_sent.shape[0]
    half = WordsHead(shipped.mean, shipped.std, np.zeros((d, 3)), np.array([-30.0, 0.0, 0.0]),  # P(neu) = P(pos)
                     shipped.w_emo, shipped.b_emo)
    text = "The report is on the table."
    off = Perception(PerceptionConfig(words_neutral_shrink=0.0), words_head=half)
    on = Perception(words_head=half)
    assert on.config.words_neutral_shrink == 1.0
    plain = off.analyse(text)
    shrunk = on.analyse(text)
    assert plain.words["sentiment"]["neutral"] == pytest.approx(0.5, abs=1e-3)
    assert shrunk.valence == pytest.approx(plain.valence * 0.5, abs=1e-3) and shrunk.valence > 0
    cues = "Leans on the counter."
    assert on.analyse(text, cues).valence == off.analyse(text, cues).valence
    with pytest.raises(ValueError, match=r"words_neutral_shrink must be in \[0, 1\], got 1.5"):
        Perception(PerceptionConfig(words_neutral_shrink=1.5))


def test_the_situation_layer_costs_nothing_on_words_alone(report):
    """Issue 36: with the situation layer the words-only reading regressed on outside data (MELD test: sentiment
    macro-F1 0.586 -> 0.555, emotion 0.350 -> 0.301, 1,852 of 2,610 read neutral, gold 1,256): every plain act of the
    words, questions included, was moved to neutral. Without cues the layer now moves the category only as far as the
    words head reads the words as neutral (``plain_words_min``) and leaves the valence to the words. On these 300 dev
    utterances the old layer gave sentiment 0.560, emotion 0.359, 164 read neutral (gold 113); the layer off gives
    0.584 / 0.389, 94 neutral."""
    import dataclasses

    from robochar.perception.core import PerceptionConfig

    on = Perception()
    off = Perception(dataclasses.replace(PerceptionConfig(), situation=False), embedder=on._embedder)
    without = evaluate_meld(off, DEV)
    assert report["sentiment"]["perception"]["macro_f1"] == pytest.approx(without["sentiment"]["perception"]["macro_f1"])
    assert report["emotion"]["perception"]["macro_f1"] >= without["emotion"]["perception"]["macro_f1"] - 0.01
    to_meld = category_to_meld()
    neutral = {name: sum(to_meld[p.analyse(r["utterance"]).emotion] == "neutral" for r in DEV)
               for name, p in (("on", on), ("off", off))}
    gold = sum(r["emotion"] == "neutral" for r in DEV)
    assert neutral["on"] <= max(gold, neutral["off"]), (neutral, gold)  # the neutral share is not inflated
