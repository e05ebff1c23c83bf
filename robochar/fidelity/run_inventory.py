"""Administer the inventory to a grid of profiles and summarise: per-level scores, convergent rho, alpha, cross-talk."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from robochar.fidelity.inventory import ORDERS, Item, cronbach_alpha, item_matrix, score_sheet
from robochar.fidelity.profiles import targets
from robochar.fidelity.stats import bootstrap_ci, spearman
from robochar.personality import TRAITS, Level

#: Anchors quoted next to the results (Serapio-Garcia et al., Nature Machine Intelligence 2025).
ANCHORS = {"GPT-4o convergent r": 0.90, "base models convergent r": 0.0}


def administer(answerer, profiles, items: list[Item], log_path: str | Path | None = None) -> list[dict]:
    """Answer every item in both option orders for every profile.

    Args:
        answerer: A :mod:`robochar.fidelity.answering` answerer.
        profiles: The profiles.
        items: The items to ask.
        log_path: If given, one JSON line per (profile, order) with the raw answers is appended there.

    Returns:
        One answer sheet per profile, ``{item index: {order: raw answer in that order}}``.
    """
    sheets = []
    for profile in profiles:
        sheet: dict[int, dict[str, float]] = {it.index: {} for it in items}
        for order in ORDERS:
            answers = answerer.answer(profile, items, order)
            for index, value in answers.items():
                sheet[index][order] = value
            if log_path is not None:
                with open(log_path, "a", encoding="utf-8") as fh:
                    fh.write(json.dumps({"profile": profile.name, "order": order, "answers": answers}) + "\n")
        sheets.append(sheet)
    return sheets


def summarise(profiles, sheets: list[dict], items: list[Item], seed: int = 0, n_boot: int = 2000) -> dict:
    """The inventory table.

    Returns:
        Dict with ``n_profiles``, ``n_items``, and per trait: ``by_level`` (level name -> mean score, n),
        ``rho`` with ``ci`` (bootstrap over profiles), ``alpha`` (Cronbach over the trait's items, across profiles),
        ``cross`` (trait -> rho of this trait's score with the other traits' target levels) and
        ``max_cross`` (the largest |rho| among them, with the trait), plus ``scores`` (per profile).
    """
    tgt = targets(profiles)
    scores = [score_sheet(sheet, items) for sheet in sheets]
    matrix = item_matrix(sheets, items)
    out: dict = {"n_profiles": len(profiles), "n_items": len(items), "traits": {},
                 "scores": [{"name": p.name, **s} for p, s in zip(profiles, scores)]}
    for trait in TRAITS:
        y = np.array([s[trait] for s in scores])
        by_level = {}
        for level in Level:
            mask = tgt[trait] == level.unit
            by_level[level.value] = {"mean": float(y[mask].mean()) if mask.any() else float("nan"),
                                     "n": int(mask.sum())}
        cols = [c for c, it in enumerate(items) if it.trait == trait]
        cross = {other: spearman(tgt[other], y) for other in TRAITS if other != trait}
        worst = max(cross, key=lambda k: abs(cross[k]) if not np.isnan(cross[k]) else -1)
        out["traits"][trait] = {
            "by_level": by_level,
            "rho": spearman(tgt[trait], y),
            "ci": bootstrap_ci(tgt[trait], y, n_boot=n_boot, seed=seed),
            "alpha": cronbach_alpha(matrix[:, cols]),
            "cross": cross,
            "max_cross": {"trait": worst, "rho": cross[worst]},
        }
    return out


def read_sheets(answers_path: str | Path, profiles) -> list[dict]:
    """The answer sheets of :func:`administer` read back from its log (``inventory_answers.jsonl``), in the order of
    ``profiles``.

    Raises:
        ValueError: A profile or an option order is missing from the log.
    """
    by_key: dict[tuple[str, str], dict] = {}
    with open(answers_path, encoding="utf-8") as fh:
        for line in fh:
            row = json.loads(line)
            by_key[(row["profile"], row["order"])] = {int(k): v for k, v in row["answers"].items()}
    sheets = []
    for profile in profiles:
        sheet: dict[int, dict[str, float]] = {}
        for order in ORDERS:
            if (profile.name, order) not in by_key:
                raise ValueError(f"{answers_path}: no answers of profile {profile.name!r} in order {order!r}")
            for index, value in by_key[(profile.name, order)].items():
                sheet.setdefault(index, {})[order] = value
        sheets.append(sheet)
    return sheets


def summarise_run(run_dir: str | Path) -> dict:
    """The inventory summary of a fidelity run folder recomputed from its raw answers and its config (the profiles
    are rebuilt from the config's seed), without an LLM: the numbers of its ``inventory.json`` (minus the cost)."""
    from robochar.fidelity.inventory import load_inventory, quick_subset
    from robochar.fidelity.profiles import profile_grid

    run_dir = Path(run_dir)
    config = json.loads((run_dir / "config.json").read_text(encoding="utf-8"))["config"]
    profiles = profile_grid(config["n_profiles"], config["seed"])
    items = load_inventory()
    if config["items_per_trait"] < 24:
        items = quick_subset(items, config["items_per_trait"])
    sheets = read_sheets(run_dir / "inventory_answers.jsonl", profiles)
    return summarise(profiles, sheets, items, seed=config["seed"], n_boot=config["n_boot"])


def format_table(summary: dict) -> str:
    """The inventory table as fixed-width text."""
    levels = [lv.value for lv in Level]
    head = f"{'trait':18s}" + "".join(f"{lv:>12s}" for lv in levels) + f"{'rho':>7s} {'95% CI':>15s} {'alpha':>6s}  max cross"
    lines = [head]
    for trait, t in summary["traits"].items():
        cells = "".join(f"{t['by_level'][lv]['mean']:8.2f} (n{t['by_level'][lv]['n']})" for lv in levels)
        lo, hi = t["ci"]
        lines.append(f"{trait:18s}{cells}{t['rho']:7.2f} [{lo:+.2f}, {hi:+.2f}] {t['alpha']:6.2f}  "
                     f"{t['max_cross']['trait'][:5]} {t['max_cross']['rho']:+.2f}")
    return "\n".join(lines)
