"""The speech guard on labelled replies (data/judging/guard/: items.yaml, split.yaml, RUBRIC.md; docs/pipeline.md).

Runs :func:`robochar.expression.guard_fault` with the chosen lead on one part of the items and prints n, the share
of good replies accepted and of bad replies rejected (Wilson 95 % intervals), per fault kind (the share of that
kind's bad replies rejected, and how many were given that kind), the kinds that rejected good replies, and every item
the guard gets wrong (id, label, verdict). The guard sees what the robot would see: the person's name, their words
and the cues; no prompt (so the structure lead's prompt-echo check finds nothing) and no memory.

Usage:
    python benchmarks/guard.py [--part dev|test] [--lead llm|structure] [--quick] [--out result.json]

``--quick`` runs the dev part only. The test part was scored once with the first rules (``results/test_*.txt``);
since then both parts are development data (docs/pipeline.md), and an estimate needs a new set written separately.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import Any

from robochar import DATA_DIR
from robochar.experiments.judging.agreement_stats import wilson
from robochar.expression import FAULT_KINDS, LEADS, TextGuardConfig, guard_fault
from robochar.util import yamlio

GUARD_DIR = DATA_DIR / "judging" / "guard"
#: dev and test (of items.yaml; both development data since test was scored once), test2 (items_test2.yaml,
#: written by another hand after the guard was revised on dev and test, scored once; development data since) and
#: test3 (items_test3.yaml, written by a further hand after the revision on dev, test and test2, scored once;
#: development data since) and test4 (items_test4.yaml, written by a further hand after the revision on all four).
PARTS = ("dev", "test", "test2", "test3", "test4")


def load_items(part: str, folder: Path = GUARD_DIR) -> list[dict]:
    """The labelled items of one part (``split.yaml``'s ids, in its order).

    Raises:
        ValueError: ``part`` is not one of :data:`PARTS`, or the split names an id that ``items.yaml`` lacks.
    """
    if part not in PARTS:
        raise ValueError(f"part must be one of {list(PARTS)} (got {part!r})")
    if part in ("test2", "test3", "test4"):
        return list(yamlio.safe_load((folder / f"items_{part}.yaml").read_text(encoding="utf-8"))["items"])
    items = {i["id"]: i for i in yamlio.safe_load((folder / "items.yaml").read_text(encoding="utf-8"))["items"]}
    ids = yamlio.safe_load((folder / "split.yaml").read_text(encoding="utf-8"))[part]
    missing = [i for i in ids if i not in items]
    if missing:
        raise ValueError(f"split.yaml part {part!r} names ids missing from items.yaml: {missing[:5]}")
    return [items[i] for i in ids]


def verdict(item: dict, config: TextGuardConfig) -> tuple[str, str] | None:
    """The guard's ``(kind, reason)`` for one item's reply, or None (accepted)."""
    return guard_fault(item.get("reply") or "", "", config, item.get("utterance") or "", item.get("cues") or "",
                       item.get("person") or "", field="speech")


def evaluate(items: list[dict], lead: str = "llm", config: TextGuardConfig | None = None) -> dict[str, Any]:
    """Accept and reject shares of the guard on ``items``.

    Args:
        items: Labelled items (``label`` good/bad, ``fault``).
        lead: The guard's lead (one of ``robochar.expression.LEADS``).
        config: The guard; default ``TextGuardConfig(lead=lead)``.

    Returns:
        ``{"lead", "n", "accept_good", "reject_bad"`` (Wilson dicts), ``"per_kind"`` (gold kind -> rejected share and
        kinds given), ``"false_kinds"`` (kind -> good replies it rejected), ``"wrong"`` (items got wrong),
        ``"items"`` (every verdict)}.
    """
    if lead not in LEADS:
        raise ValueError(f"lead must be one of {list(LEADS)} (got {lead!r})")
    config = config or TextGuardConfig(lead=lead)
    rows = []
    for item in items:
        found = verdict(item, config)
        rows.append({"id": item["id"], "label": item["label"], "fault": item.get("fault", "none"),
                     "verdict": found[0] if found else "accept", "reason": found[1] if found else ""})
    good = [r for r in rows if r["label"] == "good"]
    bad = [r for r in rows if r["label"] == "bad"]
    per_kind = {}
    for kind in FAULT_KINDS:
        mine = [r for r in bad if r["fault"] == kind]
        if mine:
            given = {}
            for r in mine:
                given[r["verdict"]] = given.get(r["verdict"], 0) + 1
            per_kind[kind] = {"rejected": wilson(sum(r["verdict"] != "accept" for r in mine), len(mine)),
                              "same_kind": sum(r["verdict"] == kind for r in mine), "given": given}
    false_kinds = {}
    for r in good:
        if r["verdict"] != "accept":
            false_kinds[r["verdict"]] = false_kinds.get(r["verdict"], 0) + 1
    wrong = [r for r in rows if (r["label"] == "good") != (r["verdict"] == "accept")]
    return {"lead": config.lead, "n": len(rows),
            "accept_good": wilson(sum(r["verdict"] == "accept" for r in good), len(good)),
            "reject_bad": wilson(sum(r["verdict"] != "accept" for r in bad), len(bad)),
            "per_kind": per_kind, "false_kinds": false_kinds, "wrong": wrong, "items": rows}


def _share(w: dict) -> str:
    if not w["n"]:
        return "n=0"
    k = round(w["value"] * w["n"])
    return f"{w['value']:.3f} [{w['low']:.3f}, {w['high']:.3f}] ({k}/{w['n']})"


def report_lines(part: str, res: dict) -> list[str]:
    """The printed report of one :func:`evaluate` result."""
    lines = [f"part {part}, lead {res['lead']}: n={res['n']}",
             f"  good replies accepted: {_share(res['accept_good'])}",
             f"  bad replies rejected:  {_share(res['reject_bad'])}", "  per fault kind (bad replies):"]
    for kind, v in res["per_kind"].items():
        given = ", ".join(f"{k} {n}" for k, n in sorted(v["given"].items()))
        lines.append(f"    {kind:15s} rejected {_share(v['rejected'])}; given {given}")
    lines.append("  good replies rejected, by kind: "
                 + (", ".join(f"{k} {n}" for k, n in sorted(res["false_kinds"].items())) or "none"))
    lines.append(f"  wrong ({len(res['wrong'])}):")
    for r in res["wrong"]:
        lines.append(f"    {r['id']} label {r['label']} ({r['fault']}), verdict {r['verdict']}"
                     + (f": {r['reason']}" if r["reason"] else ""))
    return lines


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--part", default="dev", help="dev (default), test, test2, test3 or test4")
    p.add_argument("--lead", default="llm", help="llm (default: hard faults only) or structure (plus style checks)")
    p.add_argument("--quick", action="store_true", help="the dev part only")
    p.add_argument("--out", default=None, help="write the result (with every item's verdict) as JSON")
    a = p.parse_args(argv)
    if a.part not in PARTS:
        p.error(f"--part must be one of {', '.join(PARTS)} (got {a.part!r})")
    if a.lead not in LEADS:
        p.error(f"--lead must be one of {', '.join(LEADS)} (got {a.lead!r})")
    if a.quick and a.part != "dev":
        p.error(f"--quick runs the dev part only: --part must be dev with --quick (got {a.part!r})")
    t0 = time.perf_counter()
    res = evaluate(load_items(a.part), a.lead)
    print("\n".join(report_lines(a.part, res)))
    print(f"[{time.perf_counter() - t0:.2f} s]")
    if a.out:
        Path(a.out).write_text(json.dumps({"part": a.part, **res}, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
