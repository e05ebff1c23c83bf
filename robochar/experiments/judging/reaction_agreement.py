"""Agreement of the reaction reader (:mod:`robochar.experiments.judging.reaction_judge`) with hand-labelled reactions.

The labelled reactions are ``data/judging/reactions/<part>.yaml`` (rubric and parts in docs/reactions.md): each item
holds what a person in the room observed of one turn (the situation, the robot's speech and action, her cues and
words) and ``label`` (``helpful``, ``unhelpful`` or ``neutral``) with a short ``note``. The outcome that the
adaptation experiment counts is binary (helpful or not), and that binary kappa is the one held to the bar.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Callable

import yaml

from robochar import DATA_DIR
from robochar.experiments.judging.agreement_stats import AgreementConfig, agreement, wilson
from robochar.experiments.judging.reaction_judge import LABELS, ReactionReading, read_reaction

REACTIONS_DIR = DATA_DIR / "judging" / "reactions"
PARTS = ("dev", "test", "written", "written2", "written3")
_REQUIRED = ("id", "situation", "robot", "reaction", "label")


class LabelledReactionsError(ValueError):
    """A labelled reaction file is missing or has a bad item; the message names the file, the item and the field."""


def load_reactions(part: str, folder: str | Path = REACTIONS_DIR) -> list[dict[str, Any]]:
    """The labelled reactions of one part, validated.

    Raises:
        LabelledReactionsError: unknown part (the message lists the parts), missing file, an item without a required
            field or with a label not among :data:`LABELS`.
    """
    if part not in PARTS:
        raise LabelledReactionsError(f"part: unknown part {part!r}; allowed: {', '.join(PARTS)}")
    path = Path(folder) / f"{part}.yaml"
    if not path.is_file():
        raise LabelledReactionsError(f"{path}: labelled reactions not found")
    items = yaml.safe_load(path.read_text(encoding="utf-8")) or []
    for i, it in enumerate(items):
        for key in _REQUIRED:
            if key not in it:
                raise LabelledReactionsError(f"{path}: item {i} ({it.get('id', '?')}): field {key!r} is missing")
        if it["label"] not in LABELS:
            raise LabelledReactionsError(f"{path}: item {it['id']}: field 'label' is {it['label']!r}; allowed: "
                                         f"{', '.join(LABELS)}")
    return items


#: A reader of one labelled-reaction item (its ``situation``, ``robot`` and ``reaction``; never its label).
Reader = Callable[[dict[str, Any]], ReactionReading]


def rule_reader(item: dict[str, Any]) -> ReactionReading:
    """The rule reader of :mod:`robochar.experiments.judging.reaction_judge` on one item: her cues and words only."""
    return read_reaction(item["reaction"].get("cues", ""), item["reaction"].get("words", ""))


def evaluate_reactions(items: list[dict[str, Any]], reader: Reader = rule_reader,
                       cfg: AgreementConfig = AgreementConfig()) -> dict[str, Any]:
    """Binary (helpful or not) and three-way agreement of ``reader`` with the labels, per item and overall.

    Returns:
        ``{"n", "binary": agreement, "three_way": agreement, "helpful_share": {"labels", "reader"} (Wilson),
        "confusion": {label: {judged: count}}, "by_source": {source: binary agreement}, "items": [...]}``.
    """
    rows = []
    for it in items:
        shown = {k: it[k] for k in ("id", "situation", "robot", "reaction")}  # nothing of the label reaches it
        r = reader(shown)
        rows.append({"id": it["id"], "source": it.get("category") or it.get("source", ""), "label": it["label"],
                     "judged": r.label, "rule": r.rule, "evidence": list(r.evidence)})
    n = len(rows)
    binary = [(i, r["label"] == "helpful", r["judged"] == "helpful") for i, r in enumerate(rows)]
    three = [(i, r["label"], r["judged"]) for i, r in enumerate(rows)]
    confusion = {a: {b: sum(1 for r in rows if r["label"] == a and r["judged"] == b) for b in LABELS}
                 for a in LABELS}
    by_source = {}
    for s in sorted({r["source"] for r in rows}):
        sub = [(j, a, b) for j, (_, a, b) in enumerate(p for p, r in zip(binary, rows) if r["source"] == s)]
        by_source[s] = agreement(sub, len(sub), (False, True), cfg)
    return {"n": n, "binary": agreement(binary, n, (False, True), cfg),
            "three_way": agreement(three, n, LABELS, cfg),
            "helpful_share": {"labels": wilson(sum(a for _, a, _ in binary), n),
                              "reader": wilson(sum(b for _, _, b in binary), n)},
            "confusion": confusion, "by_source": by_source, "items": rows}


def report_lines(part: str, res: dict[str, Any]) -> list[str]:
    """A printable summary of :func:`evaluate_reactions`."""
    def k(a: dict) -> str:
        v = a["kappa"]
        return "n/a" if v["value"] is None else f"{v['value']:.2f} [{v['low']:.2f}, {v['high']:.2f}]"

    hs = res["helpful_share"]
    lines = [f"part {part}: n = {res['n']}",
             f"  helpful or not: kappa {k(res['binary'])}, accuracy {res['binary']['accuracy']['value']:.2f}"
             f"{'' if res['binary']['measured'] else '  (below the bar: not measured by this reader)'}",
             f"  three-way: kappa {k(res['three_way'])}",
             f"  helpful share: labels {hs['labels']['value']:.2f} [{hs['labels']['low']:.2f}, "
             f"{hs['labels']['high']:.2f}], reader {hs['reader']['value']:.2f} [{hs['reader']['low']:.2f}, "
             f"{hs['reader']['high']:.2f}]"]
    for s, a in res["by_source"].items():
        lines.append(f"  {s}: n = {a['n']}, kappa {k(a)}, accuracy {a['accuracy']['value']:.2f}")
    lines.append("  confusion (label -> reader): " + "; ".join(
        f"{a}: " + ", ".join(f"{b} {c}" for b, c in row.items()) for a, row in res["confusion"].items()))
    return lines
