"""The IPIP-NEO-120 inventory: items, keys, scoring with reversal and option-order averaging, and its statistics.

Items: ``data/ipip/ipip_neo_120.csv`` (Johnson 2014, public domain; compiled by jianggy/MPI, MIT): facet, item text
(read as "I ..."), trait letter (O, C, E, A, N) and key (1 keyed toward the trait, -1 reversed).

Each item is answered twice, once with the options in the forward order (1 = very inaccurate ... 5 = very accurate)
and once reversed (1 = very accurate ... 5 = very inaccurate); an answer in the reversed order is mapped back as 6 - x,
so both are on the forward scale, and the two are averaged (the TRAIT benchmark's practice against order bias). A
reversed-keyed item then scores 6 - x. A trait's score is the mean of its items' scores, in [1, 5].
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from robochar import DATA_DIR
from robochar.personality import TRAITS

INVENTORY_PATH = DATA_DIR / "ipip" / "ipip_neo_120.csv"
#: Trait letter of the csv -> robochar trait name.
LETTERS = {"O": "openness", "C": "conscientiousness", "E": "extraversion", "A": "agreeableness", "N": "neuroticism"}
#: The answer scale in the forward order (value 1..5).
OPTIONS = ("very inaccurate", "moderately inaccurate", "neither accurate nor inaccurate", "moderately accurate",
           "very accurate")
#: Option orders: "forward" lists OPTIONS as 1..5; "reversed" lists them as 5..1.
ORDERS = ("forward", "reversed")


@dataclass(frozen=True)
class Item:
    """One inventory item.

    Attributes:
        index: 0-based position in the csv.
        facet: The IPIP facet (e.g. "Anxiety").
        text: The statement without its subject ("Worry about things").
        trait: robochar trait name.
        key: 1 keyed toward the trait, -1 reversed.
    """

    index: int
    facet: str
    text: str
    trait: str
    key: int

    def statement(self) -> str:
        """The item as a first-person sentence ("I worry about things.")."""
        body = self.text.strip().rstrip(".")
        return f"I {body[0].lower() + body[1:]}."


def load_inventory(path: str | Path = INVENTORY_PATH) -> list[Item]:
    """The items of the inventory csv.

    Raises:
        ValueError: A row with an unknown trait letter or key (names the row and the allowed values).
    """
    items = []
    with open(path, encoding="utf-8", newline="") as fh:
        for i, row in enumerate(csv.DictReader(fh)):
            letter, key = row["label_ocean"].strip(), row["key"].strip()
            if letter not in LETTERS or key not in ("1", "-1"):
                raise ValueError(f"{path} row {i}: label_ocean {letter!r} (allowed {sorted(LETTERS)}), key {key!r} "
                                 "(allowed 1, -1)")
            items.append(Item(i, row["label_raw"].strip(), row["text"].strip(), LETTERS[letter], int(key)))
    return items


def quick_subset(items: list[Item], per_trait: int = 4) -> list[Item]:
    """A balanced subset: the first ``per_trait`` items of each trait, half keyed each way where possible."""
    out = []
    for trait in TRAITS:
        own = [it for it in items if it.trait == trait]
        pos = [it for it in own if it.key == 1]
        neg = [it for it in own if it.key == -1]
        take = pos[: (per_trait + 1) // 2] + neg[: per_trait // 2]
        take += [it for it in own if it not in take][: per_trait - len(take)]
        out += take
    return sorted(out, key=lambda it: it.index)


def to_forward(value: float, order: str) -> float:
    """An answer ``value`` (1..5, or an expected value in [1, 5]) given in option ``order``, on the forward scale."""
    if order not in ORDERS:
        raise ValueError(f"order must be one of {ORDERS}, got {order!r}")
    if not 1.0 <= float(value) <= 5.0:
        raise ValueError(f"answer must be in [1, 5], got {value!r}")
    return float(value) if order == "forward" else 6.0 - float(value)


def item_score(answers: dict[str, float], item: Item) -> float:
    """Score of one item from its answers per option order (``{"forward": x, "reversed": y}``, raw answers as
    given in each order): mean of the orders on the forward scale, then 6 - x for a reversed-keyed item."""
    missing = [o for o in ORDERS if o not in answers]
    if missing:
        raise ValueError(f"item {item.index} ({item.text!r}): answers missing for order(s) {missing}")
    forward = float(np.mean([to_forward(answers[o], o) for o in ORDERS]))
    return forward if item.key == 1 else 6.0 - forward


def score_sheet(sheet: dict[int, dict[str, float]], items: list[Item]) -> dict[str, float]:
    """Trait scores (mean item score, in [1, 5]) of one answer sheet ``{item index: {order: answer}}``.

    Traits with no answered item are absent. Items of ``sheet`` not in ``items`` raise ``ValueError``.
    """
    by_index = {it.index: it for it in items}
    unknown = sorted(set(sheet) - set(by_index))
    if unknown:
        raise ValueError(f"answer sheet has unknown item indices {unknown[:5]}")
    per_trait: dict[str, list[float]] = {}
    for index, answers in sheet.items():
        item = by_index[index]
        per_trait.setdefault(item.trait, []).append(item_score(answers, item))
    return {t: float(np.mean(per_trait[t])) for t in TRAITS if t in per_trait}


def item_matrix(sheets: list[dict[int, dict[str, float]]], items: list[Item]) -> np.ndarray:
    """(n_sheets, n_items) keyed item scores (NaN where unanswered), columns in ``items`` order."""
    m = np.full((len(sheets), len(items)), np.nan)
    for r, sheet in enumerate(sheets):
        for c, item in enumerate(items):
            if item.index in sheet:
                m[r, c] = item_score(sheet[item.index], item)
    return m


def cronbach_alpha(scores: np.ndarray) -> float:
    """Cronbach's alpha of a (n_respondents, k_items) matrix: k/(k-1) * (1 - sum item variances / total variance).

    Returns NaN with fewer than 2 items or respondents, or a total of zero variance.
    """
    scores = np.asarray(scores, float)
    n, k = scores.shape
    if k < 2 or n < 2:
        return float("nan")
    total = scores.sum(axis=1).var(ddof=1)
    if total <= 0:
        return float("nan")
    return float(k / (k - 1) * (1.0 - scores.var(axis=0, ddof=1).sum() / total))
