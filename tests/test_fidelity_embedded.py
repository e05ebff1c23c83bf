"""The inventory in character on the embedded SmolLM2-135M: a quick subset, the KV-cached prefix checked against a
full uncached evaluation, determinism, and the cost per item."""

import pytest

from robochar.fidelity.inventory import load_inventory, quick_subset, score_sheet
from robochar.fidelity.profiles import profile_grid
from robochar.fidelity.run_inventory import administer

pytestmark = pytest.mark.embedded


@pytest.fixture(scope="module")
def scorer():
    from robochar.fidelity.answering import LocalChoiceScorer

    return LocalChoiceScorer()


def test_quick_inventory_on_the_embedded_model(scorer):
    items = quick_subset(load_inventory(), 1)  # 5 items, one per trait
    profiles = profile_grid(8, seed=0)[:1]  # Adam
    sheets = administer(scorer, profiles, items)
    for sheet in sheets:
        assert set(sheet) == {it.index for it in items}
        for answers in sheet.values():
            assert set(answers) == {"forward", "reversed"} and all(1.0 <= v <= 5.0 for v in answers.values())
        scores = score_sheet(sheet, items)
        assert set(scores) == {"openness", "conscientiousness", "extraversion", "agreeableness", "neuroticism"}
    stats = scorer.stats
    assert stats.items == 2 * len(items)
    # the prefix is evaluated once per (profile, order); each item adds only its own few tokens
    assert stats.item_tokens / stats.items < stats.prefix_tokens / 2 / 3
    # the model does put its mass on the digits (a constrained choice, not an off-format reply)
    assert sum(stats.option_mass) / len(stats.option_mass) > 0.3


def test_cached_answer_equals_uncached_and_is_deterministic(scorer):
    items = quick_subset(load_inventory(), 1)[:1]
    adam = profile_grid(8, seed=0)[0]
    cached = scorer.answer(adam, items, "reversed")
    again = scorer.answer(adam, items, "reversed")
    assert cached == again  # scorer state is reset between calls
    for item in items:
        assert scorer.answer_uncached(adam, item, "reversed") == pytest.approx(cached[item.index], abs=0.02)
