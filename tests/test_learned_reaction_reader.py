"""robochar.experiments.judging.learned_reaction_reader: a reader of her reaction learned from labelled parts."""

from __future__ import annotations

import numpy as np
import pytest

from robochar.experiments.judging.learned_reaction_reader import LearnedReaderConfig, LearnedReactionReader
from robochar.experiments.judging.reaction_agreement import evaluate_reactions, load_reactions

VOCAB = ("lovely", "perfect", "smiles", "no", "wrong", "frowns", "okay", "shrugs", "weather", "again")


def bag(texts):
    """A scripted embedder for the logic: unit bag-of-words vectors over VOCAB."""
    out = np.zeros((len(texts), len(VOCAB)))
    for i, t in enumerate(texts):
        for j, w in enumerate(VOCAB):
            out[i, j] = t.lower().count(w)
    norms = np.linalg.norm(out, axis=1, keepdims=True)
    return out / np.where(norms == 0, 1, norms)


def item(cues, words, label=None):
    it = {"id": "x", "situation": {}, "robot": {}, "reaction": {"cues": cues, "words": words}}
    return {**it, "label": label} if label else it


TRAIN = [item("Smiles.", "Lovely, perfect.", "helpful"), item("Smiles widely.", "Perfect!", "helpful"),
         item("Frowns.", "No, that's wrong.", "unhelpful"), item("Frowns hard.", "Wrong one, no.", "unhelpful"),
         item("Shrugs.", "Okay.", "neutral"), item("Shrugs again.", "Okay, okay.", "neutral")] * 3


def test_it_learns_the_labels_from_the_items_and_reads_new_wordings():
    reader = LearnedReactionReader(items=TRAIN, embed=bag)
    assert reader.read_item(item("She smiles.", "That's perfect.")).label == "helpful"
    assert reader.read_item(item("A frown.", "No.")).label == "unhelpful"
    assert reader.read_item(item("A shrug.", "Okay then.")).label == "neutral"
    reading = reader.read_item(item("Smiles.", "Lovely."))
    assert reading.rule == "learned" and len(reading.evidence) == 3


def test_the_same_items_give_the_same_weights_and_the_label_never_reaches_it():
    a, b = LearnedReactionReader(items=TRAIN, embed=bag), LearnedReactionReader(items=TRAIN, embed=bag)
    assert np.array_equal(a.weights, b.weights) and np.array_equal(a.bias, b.bias)
    probe = item("Frowns.", "Wrong.")
    assert a.probabilities([probe]).tolist() == a.probabilities([{**probe, "label": "helpful"}]).tolist()


@pytest.mark.parametrize("kwargs, message", [({"l2": -1.0}, "l2 must be >= 0"), ({"steps": 0}, "steps must be >= 1"),
                                             ({"rule_weight": -0.5}, "rule_weight must be >= 0")])
def test_bad_settings_name_the_field(kwargs, message):
    with pytest.raises(ValueError, match=message):
        LearnedReaderConfig(**kwargs)


def test_bad_training_items_are_refused():
    with pytest.raises(ValueError, match="needs labelled items"):
        LearnedReactionReader(items=[], embed=bag)
    with pytest.raises(ValueError, match=r"labels must be one of \['helpful', 'unhelpful', 'neutral'\]"):
        LearnedReactionReader(items=[item("Smiles.", "Yes.", "great")], embed=bag)


def test_on_minilm_trained_on_dev_it_reads_the_held_out_half_of_the_same_draw():
    reader = LearnedReactionReader(parts=("dev",))
    result = evaluate_reactions(load_reactions("test"), reader.read_item)
    assert result["n"] == 100 and result["binary"]["kappa"]["value"] >= 0.7, result["binary"]
