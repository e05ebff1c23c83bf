"""The cue channel on the held-out cue test set (descriptions the paper never wrote) and the general resources.

Measured before the resources were added (commit 'Held-out cue test set ...'): emotion 0.280, top-3 0.613, valence
0.520 (n=75). With the NRC/VADER back-off and definition prototypes: emotion 0.280, top-3 0.573, valence 0.600.
"""

from dataclasses import replace


from robochar.perception import Perception, evaluate, load_appendix_cues, load_cue_testset
from robochar.perception.resources import lookup, nrc_lexicon


def test_cue_testset_is_held_out_and_complete():
    items = load_cue_testset()
    assert len(items) >= 60 and len({i["id"] for i in items}) == len(items)
    appendix = {i["cues"].lower() for i in load_appendix_cues()}
    assert not appendix & {i["cues"].lower() for i in items}
    for item in items:
        assert item["utterance"] == "" and item["valence"] and item["emotions"]
    issue_examples = {"Taps her foot.", "Avoids eye contact.", "Beaming.", "Wipes away a tear."}
    assert issue_examples <= {i["cues"] for i in items}


def test_floors_on_the_held_out_cues(perception):
    report = evaluate(perception, load_cue_testset())
    assert report["emotion_acc"] >= 0.25, report["emotion_acc"]
    assert report["valence_acc"] >= 0.56, report["valence_acc"]


def test_resources_improve_valence_on_the_held_out_cues(perception):
    without = Perception(replace(perception.config, resources=False), embedder=perception._embedder)
    items = load_cue_testset()
    assert evaluate(perception, items)["valence_acc"] > evaluate(without, items)["valence_acc"]


def test_nrc_lexicon_offline_and_inflections():
    lex = nrc_lexicon()
    assert len(lex) > 5000
    assert "joy" in lookup("beaming", lex) and "joy" in lookup("giggles", lex)
    assert lookup("qwertyuiop", lex) == frozenset()


def test_resources_back_off_reads_words_the_lexicon_lacks(perception):
    res = perception._resources.read("Giggles at the joke.")
    assert res["valence"] > 0 and res["mass"][perception.labels.index("amused")] > 0
    # a thumbs-up is a message, not a felt state: it is not read by the resources
    f = perception.analyse("Great.", "Frowns while giving a thumbs-up.")
    assert f.sarcasm
