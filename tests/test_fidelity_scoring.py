"""Inventory scoring on hand-made answer sheets (keys, reversal, option-order averaging), the statistics, the
profile grid, and the structure-only behaviour measurement on a small grid."""

import numpy as np
import pytest

from robochar.fidelity.inventory import (ORDERS, Item, cronbach_alpha, item_score, load_inventory, quick_subset,
                                         score_sheet, to_forward)
from robochar.fidelity.profiles import balanced_levels, profile_grid, targets
from robochar.fidelity.stats import bootstrap_ci, rankdata, spearman
from robochar.personality import TRAITS, Level

ITEMS = load_inventory()


def test_inventory_keys_and_balance():
    assert len(ITEMS) == 120
    for trait in TRAITS:
        own = [it for it in ITEMS if it.trait == trait]
        assert len(own) == 24 and {it.key for it in own} == {1, -1}
    worry = next(it for it in ITEMS if it.text == "Worry about things")
    assert worry.trait == "neuroticism" and worry.key == 1 and worry.statement() == "I worry about things."
    rash = next(it for it in ITEMS if it.text == "Make rash decisions")
    assert rash.trait == "conscientiousness" and rash.key == -1  # csv has CRLF endings: the key must still parse


def test_order_averaging_and_reversal_by_hand():
    pos = Item(0, "Anxiety", "Worry about things", "neuroticism", 1)
    neg = Item(1, "Calm", "Am relaxed most of the time", "neuroticism", -1)
    # "very accurate" is 5 in the forward order and 1 in the reversed order: both mean 5.
    assert item_score({"forward": 5, "reversed": 1}, pos) == 5.0
    assert item_score({"forward": 5, "reversed": 1}, neg) == 1.0  # reversed key: 6 - 5
    # an order-biased respondent who always says "1" averages to the midpoint
    assert item_score({"forward": 1, "reversed": 1}, pos) == 3.0
    assert item_score({"forward": 4, "reversed": 3}, pos) == 3.5  # (4 + (6 - 3)) / 2
    assert item_score({"forward": 4, "reversed": 3}, neg) == 2.5
    with pytest.raises(ValueError, match="answers missing"):
        item_score({"forward": 4}, pos)
    with pytest.raises(ValueError, match="order must be one of"):
        to_forward(3, "sideways")
    with pytest.raises(ValueError, match=r"answer must be in \[1, 5\]"):
        to_forward(6, "forward")


def test_score_sheet_of_an_extreme_respondent():
    # Someone who agrees fully with every item keyed toward neuroticism and rejects every reversed one.
    sheet = {}
    for it in ITEMS:
        agree = it.key == 1 if it.trait == "neuroticism" else True
        sheet[it.index] = {"forward": 5 if agree else 1, "reversed": 1 if agree else 5}
    scores = score_sheet(sheet, ITEMS)
    assert scores["neuroticism"] == 5.0
    # "agree with everything" on the other traits lands between the poles: keyed and reversed items cancel
    share = {t: np.mean([it.key == 1 for it in ITEMS if it.trait == t]) for t in TRAITS}
    for trait in ("openness", "conscientiousness", "extraversion", "agreeableness"):
        assert scores[trait] == pytest.approx(1 + 4 * share[trait])
    with pytest.raises(ValueError, match="unknown item indices"):
        score_sheet({999: {"forward": 3, "reversed": 3}}, ITEMS)


def test_quick_subset_is_balanced():
    sub = quick_subset(ITEMS, 4)
    assert len(sub) == 20
    for trait in TRAITS:
        own = [it for it in sub if it.trait == trait]
        assert len(own) == 4 and sorted(it.key for it in own) == [-1, -1, 1, 1]


def test_cronbach_alpha_by_hand():
    consistent = np.array([[1, 1, 2], [3, 3, 3], [5, 4, 5], [2, 2, 1.0]])
    assert cronbach_alpha(consistent) > 0.9
    rng = np.random.default_rng(0)
    assert cronbach_alpha(rng.integers(1, 6, size=(200, 6)).astype(float)) < 0.3
    assert np.isnan(cronbach_alpha(np.ones((5, 1))))


def test_spearman_and_bootstrap():
    assert spearman([1, 2, 3, 4], [10, 20, 30, 40]) == pytest.approx(1.0)
    assert spearman([1, 2, 3, 4], [4, 3, 2, 1]) == pytest.approx(-1.0)
    assert np.isnan(spearman([1, 1, 1], [1, 2, 3]))
    assert list(rankdata([3, 1, 3, 2])) == [3.5, 1.0, 3.5, 2.0]
    x = np.arange(30.0)
    lo, hi = bootstrap_ci(x, x + np.random.default_rng(1).normal(0, 3, 30), n_boot=300)
    assert 0.7 < lo <= hi <= 1.0


def test_profile_grid_covers_every_level_of_every_trait():
    grid = profile_grid(30, seed=0)
    assert [p.name for p in grid[:3]] == ["Adam", "Bella", "Caleb"] and len(grid) == 30
    tgt = targets(grid[3:])
    for trait in TRAITS:
        counts = {lv.unit: int(np.sum(tgt[trait] == lv.unit)) for lv in Level}
        assert min(counts.values()) >= 5, (trait, counts)
    assert "Medium-high" in grid[3].description or "High" in grid[3].description
    assert balanced_levels(10, 1) == balanced_levels(10, 1) and balanced_levels(10, 1) != balanced_levels(10, 2)
    with pytest.raises(ValueError, match="n_profiles must be >= 8"):
        profile_grid(6)


def test_orders_are_the_two_option_orders():
    assert ORDERS == ("forward", "reversed")
