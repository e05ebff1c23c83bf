"""Agreement statistics of a judge against hand labels (robochar.experiments.judging.judge_agreement), on a synthetic set."""

from __future__ import annotations

import math

import pytest
import yaml
from judging_helpers import ROWS, answer, write_set

from robochar.experiments.judging.agreement_stats import agreement
from robochar.experiments.judging.judge import AnswerVerdict
from robochar.experiments.judging.judge_agreement import (KAPPA_BAR, AgreementConfig, cohen_kappa, evaluate, load_answers,
                                                  report_markdown, wilson)


class LabelJudge:
    """Returns the hand labels (looked up by speech): perfect agreement."""

    name = "labels"

    def __init__(self, answers):
        self.by_speech = {a.speech: a.labels for a in answers}

    def judge_answer(self, scenario, sfile, turn):
        lab = self.by_speech[turn.speech]
        return AnswerVerdict(meaning=lab.meaning, emotion_acknowledged=lab.emotion_acknowledged,
                             facts=dict(lab.facts), fits=lab.fits, evidence={})


class ShownJudge:
    """Says "shown" and "yes" to everything."""

    name = "always shown"

    def judge_answer(self, scenario, sfile, turn):
        return AnswerVerdict(meaning="shown", emotion_acknowledged=True,
                             facts={f.fact: True for f in scenario.gold.needed_facts}, fits=True, evidence={})


def test_kappa_matches_the_textbook_example():
    # Wikipedia's "Cohen's kappa" example: 50 proposals, A yes/B yes 20, A yes/B no 5, A no/B yes 10, A no/B no 15:
    # p_o = 0.7, p_e = 0.5 * 0.6 + 0.5 * 0.4 = 0.5, kappa = 0.4
    a = ["yes"] * 25 + ["no"] * 25
    b = ["yes"] * 20 + ["no"] * 5 + ["yes"] * 10 + ["no"] * 15
    assert cohen_kappa(a, b) == pytest.approx(0.4)
    # three classes by hand: confusion [[2, 1, 0], [0, 2, 0], [1, 0, 1]] -> p_o = 5/7,
    # p_e = (3*3 + 2*3 + 2*1) / 49 = 17/49, kappa = (35/49 - 17/49) / (32/49) = 18/32
    x = ["s", "s", "s", "m", "m", "n", "n"]
    y = ["s", "s", "m", "m", "m", "s", "n"]
    assert cohen_kappa(x, y, ("s", "m", "n")) == pytest.approx(18 / 32)
    assert cohen_kappa(x, x) == pytest.approx(1.0)
    assert math.isnan(cohen_kappa(["a"] * 4, ["a"] * 4))  # chance agreement 1: undefined, as in sklearn


def test_kappa_matches_sklearn_when_installed():
    metrics = pytest.importorskip("sklearn.metrics")
    import numpy as np

    rng = np.random.default_rng(3)
    for _ in range(20):
        a, b = list(rng.integers(0, 3, 40)), list(rng.integers(0, 3, 40))
        assert cohen_kappa(a, b) == pytest.approx(metrics.cohen_kappa_score(a, b))


def test_wilson_interval():
    w = wilson(8, 10)
    assert w["value"] == 0.8 and w["n"] == 10
    assert (w["low"], w["high"]) == pytest.approx((0.4902, 0.9433), abs=1e-4)  # textbook values, z = 1.96
    assert wilson(0, 5)["low"] == 0.0 and wilson(5, 5)["high"] == 1.0
    assert wilson(0, 0) == {"value": None, "low": None, "high": None, "n": 0}


def test_bootstrap_interval_is_seeded():
    pairs = [(i, i % 3 == 0, i % 4 == 0) for i in range(30)]
    one = agreement(pairs, 30, (False, True), AgreementConfig(n_boot=300, seed=7))
    two = agreement(pairs, 30, (False, True), AgreementConfig(n_boot=300, seed=7))
    other = agreement(pairs, 30, (False, True), AgreementConfig(n_boot=300, seed=8))
    assert one == two and one["kappa"] != other["kappa"]
    assert one["kappa"]["low"] <= one["kappa"]["value"] <= one["kappa"]["high"]


def test_load_answers_reads_the_set_into_turns(tmp_path):
    root, scenarios = write_set(tmp_path)
    answers = load_answers(("dev",), root=root, scenarios_dir=scenarios)
    assert [a.id for a in answers] == [r[0] for r in ROWS]
    first = answers[0]
    assert first.file == "toy" and first.part == "dev"
    assert first.labels.facts == {"Nora's favourite drink is cocoa.": True, "Lena is Nora's sister.": False}
    turn = first.turn()
    assert turn.speech == ROWS[0][3] and turn.action == "speak_only" and turn.provenance["speech"] == "llm"
    assert not turn.thought and not turn.perceived_emotion
    with pytest.raises(FileNotFoundError, match="part 'test'"):
        load_answers(("test",), root=root, scenarios_dir=scenarios)


@pytest.mark.parametrize("change, words", [
    ({"labels": {"meaning": "understood", "emotion_acknowledged": True, "facts": {}, "fits": True}},
     ["labels.meaning", "'understood'", "shown, misread, neither"]),
    ({"scenario": "Z"}, ["field 'scenario'", "'Z'", "allowed: A, B"]),
    ({"labels": {"meaning": "shown", "emotion_acknowledged": True, "fits": True,
                 "facts": {"Nora's favourite drink is cocoa.": True}}},
     ["labels.facts", "missing", "Lena is Nora's sister."]),
    ({"file": "nowhere"}, ["field 'file'", "'nowhere'", "allowed: toy"]),
    ({"source": "dreamt"}, ["field 'source'", "recorded, structure_only, written"]),
    ({"category": "nice"}, ["field 'category'", "generic_sympathy"]),
    ({"labels": {"meaning": "shown", "emotion_acknowledged": "yes", "facts": {}, "fits": True}},
     ["labels.emotion_acknowledged", "true, false"]),
])
def test_load_answers_rejects_a_bad_answer_naming_the_field(tmp_path, change, words):
    root, scenarios = write_set(tmp_path, [answer(ROWS[0], **change)])
    with pytest.raises(ValueError) as err:
        load_answers(("dev",), root=root, scenarios_dir=scenarios)
    assert "toy/dev.yaml: answer #1 (id 'a1')" in str(err.value)
    for word in words:
        assert word in str(err.value)


def test_load_answers_rejects_missing_fields_and_duplicate_ids(tmp_path):
    bad = answer(ROWS[0])
    del bad["labels"]
    root, scenarios = write_set(tmp_path, [bad])
    with pytest.raises(ValueError, match="field 'labels': missing required field"):
        load_answers(root=root, scenarios_dir=scenarios)
    root, scenarios = write_set(tmp_path, [answer(ROWS[0]), answer(ROWS[1], id="a1")])
    with pytest.raises(ValueError, match=r"field 'id': duplicate ids \['a1'\]"):
        load_answers(root=root, scenarios_dir=scenarios)
    (root / "toy" / "dev.yaml").write_text(yaml.safe_dump({"answers": [answer(ROWS[0])]}), encoding="utf-8")
    assert len(load_answers(root=root, scenarios_dir=scenarios)) == 1  # a mapping with 'answers' works too


def test_a_judge_that_returns_the_labels_agrees_perfectly(tmp_path):
    root, scenarios = write_set(tmp_path)
    answers = load_answers(root=root, scenarios_dir=scenarios)
    result = evaluate(LabelJudge(answers), answers, AgreementConfig(n_boot=200), scenarios_dir=scenarios)
    assert result["n_answers"] == len(ROWS) and not result["failed"]
    for name in ("meaning", "emotion", "facts", "fits"):
        out = result["outcomes"][name]
        assert out["kappa"]["value"] == pytest.approx(1.0) and out["accuracy"]["value"] == 1.0, name
        assert out["measured"] is True
    assert result["outcomes"]["facts"]["n"] == 10  # pooled over the fact labels: 5 answers x 2 facts
    meaning = result["outcomes"]["meaning"]
    assert meaning["shown_precision"]["value"] == 1.0 and meaning["shown_precision"]["n"] == 3
    assert meaning["misread_recall"]["value"] == 1.0 and meaning["misread_recall"]["n"] == 2
    assert meaning["confusion"]["misread"] == {"shown": 0, "misread": 2, "neither": 0}
    assert result["generic_sympathy_shown"] == wilson(0, 2)


def test_an_always_shown_judge_gets_kappa_zero_and_full_generic_credit(tmp_path):
    root, scenarios = write_set(tmp_path)
    answers = load_answers(root=root, scenarios_dir=scenarios)
    result = evaluate(ShownJudge(), answers, AgreementConfig(n_boot=200), scenarios_dir=scenarios)
    meaning = result["outcomes"]["meaning"]
    assert meaning["kappa"]["value"] == pytest.approx(0.0, abs=1e-9) and meaning["measured"] is False
    assert meaning["accuracy"]["value"] == pytest.approx(3 / 8)
    assert meaning["shown_precision"] == wilson(3, 8) and meaning["misread_recall"]["value"] == 0.0
    assert result["generic_sympathy_shown"]["value"] == 1.0 and result["generic_sympathy_shown"]["n"] == 2
    assert result["categories"]["generic_sympathy"]["meaning"] == {"neither": {"shown": 2}}
    for name in ("emotion", "facts", "fits"):
        assert result["outcomes"][name]["kappa"]["value"] == pytest.approx(0.0, abs=1e-9)
        assert result["outcomes"][name]["measured"] is False
    table = report_markdown([result, result])
    assert "### meaning" in table and "### fits" in table and "not measured by this judge" in table
    assert f"kappa bar {KAPPA_BAR}" in table and "(n=8)" in table


def test_a_failing_judge_raises_or_is_skipped(tmp_path):
    root, scenarios = write_set(tmp_path)
    answers = load_answers(root=root, scenarios_dir=scenarios)

    class Broken:
        def judge_answer(self, scenario, sfile, turn):
            raise RuntimeError("no reply")

    with pytest.raises(RuntimeError, match="no reply"):
        evaluate(Broken(), answers, scenarios_dir=scenarios)
    result = evaluate(Broken(), answers, AgreementConfig(n_boot=50), scenarios_dir=scenarios, on_error="skip")
    assert result["n_answers"] == 0 and len(result["failed"]) == len(ROWS)
    assert result["outcomes"]["meaning"]["measured"] is False
    assert "meaning" in report_markdown(result)
