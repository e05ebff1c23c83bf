"""Bootstrap intervals (seeded, n reported, not-applicable values left out) and the null-baseline threshold of the
embedding margin (unrelated text passes at most 5 %)."""

from __future__ import annotations

import numpy as np
import pytest

from robochar import DATA_DIR
from robochar.experiments.judging.calibration import calibrate, null_lines, null_texts, threshold_for
from robochar.experiments.judging.judge import JudgeConfig
from robochar.experiments.world.scenarios import load_scenario_file
from robochar.experiments.results.stats import StatsConfig, bootstrap_ci, fmt

SF = load_scenario_file(DATA_DIR / "scenarios" / "exam_week.yaml")


def test_bootstrap_interval_is_seeded_and_contains_the_mean():
    x = [1, 0, 1, 1, 0, 1, None, 0.5]
    a, b = bootstrap_ci(x), bootstrap_ci(x)
    assert a == b and a["n"] == 7  # None = not applicable, left out
    assert a["lo"] <= a["mean"] <= a["hi"] and a["hi"] - a["lo"] > 0.1
    assert bootstrap_ci(x, StatsConfig(n_boot=500)) == bootstrap_ci(x, StatsConfig(n_boot=500))  # seeded
    assert bootstrap_ci([None, None]) == {"mean": None, "lo": None, "hi": None, "n": 0}
    assert bootstrap_ci([True, True]) == {"mean": 1.0, "lo": 1.0, "hi": 1.0, "n": 2}
    wide, narrow = bootstrap_ci([0, 1] * 3), bootstrap_ci([0, 1] * 50)
    assert wide["hi"] - wide["lo"] > narrow["hi"] - narrow["lo"]  # more seeds x scenarios: a tighter interval
    assert fmt(a).endswith("(n=7)") and fmt(bootstrap_ci([])) == "n/a (n=0)"


def test_threshold_lets_at_most_the_allowed_share_of_the_null_pass():
    rng = np.random.default_rng(0)
    null = list(rng.normal(0.0, 0.05, size=200))
    thr, rate = threshold_for(null, 0.05, -1.0)
    assert rate <= 0.05 and sum(x > thr for x in null) == int(0.05 * 200)
    assert threshold_for(null, 0.05, 0.5)[0] == 0.5  # the floor
    assert threshold_for([0.3], 0.05, 0.0) == (0.3, 0.0)


def test_null_texts_are_other_scenarios_references_and_generic_lines():
    sc = SF.get("III")
    texts = null_texts(SF, sc)
    own = {r.speech for r in sc.reference}
    assert not own & set(texts)
    groups = null_lines()
    assert set(groups["generic_sympathy"]) | set(groups["neutral"]) <= set(texts)
    others = {r.speech for s in SF.scenarios if s.id != "III" for r in s.reference}
    assert others <= set(texts)


@pytest.mark.slow
def test_calibrated_threshold_on_the_real_embedder():
    from robochar.embeddings import get_embedder

    emb = get_embedder().embed
    for sc in SF.scenarios:
        cal = calibrate(SF, sc, emb, JudgeConfig())
        assert cal.calibration_pass_rate <= 0.05 and cal.calibration_n + cal.null_n == len(null_texts(SF, sc))
        assert cal.threshold >= JudgeConfig().min_margin
        v = np.asarray(emb([sc.gold.intended_meaning, sc.gold.intended_meaning, sc.gold.literal_meaning]))
        assert float(v[0] @ v[1] - v[0] @ v[2]) > cal.threshold  # the gold meaning itself passes
