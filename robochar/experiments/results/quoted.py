"""The figures the README and ``docs/`` quote about the recording, computed from its run folders only.

Every number or named outcome of the recorded sweep (``data/recorded``) that a page of the documentation states sits
in a block between ``<!-- quoted:begin KEY -->`` and ``<!-- quoted:end -->``; the block's text is :func:`blocks`'
``KEY`` entry, computed here from the run folders (their traces, reflections, call logs and the metrics and claims of
:mod:`robochar.experiments.results.metrics` and :mod:`robochar.experiments.results.claims`). ``tests/test_quoted.py`` checks that the
committed blocks equal what the recording gives now, so a re-record that changes a figure fails until the pages
follow. ``notebooks/15_fig_claims.ipynb`` writes the same blocks to ``figures/quoted.md``.

Usage:
    python -m robochar.experiments.results.quoted            # print figures/quoted.md's text
    python -m robochar.experiments.results.quoted --write    # update the blocks in README.md and docs/*.md
    python -m robochar.experiments.results.quoted --check    # exit 1 when a block differs from the recording
"""

from __future__ import annotations

import argparse
import re
import sys
from collections import Counter
from pathlib import Path
from typing import Any

from robochar import PROJECT_ROOT
from robochar.experiments.results.claims import CLAIMS, evaluate_claims
from robochar.experiments.results.grounding_eval import fmt_rate, run_turns, summarise
from robochar.experiments.results.metrics import run_metrics
from robochar.experiments.running.runfolder import CALLS_FILE, find_runs, read_jsonl, run_label, scenario_file_of
from robochar.experiments.results.stats import VARIANT_LABELS, VARIANTS, fmt

RECORDED = PROJECT_ROOT / "data" / "recorded"
#: The pages whose blocks are generated (relative to the project root).
PAGES = ("README.md", "docs/pipeline.md", "docs/memory.md")
BLOCK = re.compile(r"(<!-- quoted:begin (\w+) -->\n)(.*?)(<!-- quoted:end -->)", re.S)
MIKE = "Mike teaches Ella's fluids course."
_MEMORY_ID = re.compile(r"\[((?:sem|seed)-[^\]]+)\] ([^\n]*)")


def load(runs_dir: str | Path = RECORDED) -> list[dict[str, Any]]:
    """The finished runs under ``runs_dir`` (:func:`robochar.experiments.running.runfolder.find_runs`), by run id."""
    return find_runs(runs_dir)


def _who(run: dict[str, Any]) -> str:
    return run_label(run)


def turns(runs: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """One record per (run, scenario): robot label, robot id, ablation, seed, scenario and its metrics entry."""
    out = []
    for r in runs:
        cfg, m = r["config"], run_metrics(r)
        for sid, s in m["scenarios"].items():
            out.append({"who": _who(r), "robot": cfg["robot"], "ablation": cfg.get("ablation", "none"),
                        "seed": cfg["seed"], "scenario": sid, "m": s,
                        "row": next((t for t in r["trace"] if t["scenario_id"] == sid), {})})
    return out


def action_text(s: dict[str, Any]) -> str:
    """``slide_plate(object=plate)`` of a scenario's metrics entry."""
    args = ", ".join(f"{k}={v}" for k, v in sorted((s.get("action_args") or {}).items()))
    return f"{s['action']}({args})" if args else str(s["action"])


def actions_table(recs: list[dict[str, Any]]) -> str:
    """Per robot and scenario, the action each seed chose (and where it came from: the LLM or the first offer)."""
    scenarios = list(dict.fromkeys(r["scenario"] for r in recs))
    lines = ["| robot | " + " | ".join(f"Scenario {s}" for s in scenarios) + " |",
             "|---|" + "---|" * len(scenarios)]
    for who in dict.fromkeys(r["who"] for r in recs):
        cells = []
        for sid in scenarios:
            mine = sorted((r for r in recs if r["who"] == who and r["scenario"] == sid), key=lambda r: r["seed"])
            cells.append("<br>".join(f"s{r['seed']}: `{action_text(r['m'])}`"
                                     + (" (first offer)" if r["m"].get("action_provenance") == "first_offer" else "")
                                     for r in mine))
        lines.append(f"| {who} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def count_action(recs: list[dict[str, Any]], who: str, action: str, scenario: str | None = None) -> tuple[int, int]:
    """(turns of robot ``who`` whose action is ``action``, its turns), in ``scenario`` or all."""
    mine = [r for r in recs if r["who"] == who and (scenario is None or r["scenario"] == scenario)]
    return sum(r["m"]["action"] == action for r in mine), len(mine)


def _names_id(s: dict[str, Any]) -> bool:
    """Whether the student-ID fact was used (in the speech or the action's arguments) as the robot ran."""
    return any(ok for fact, ok in ((s.get("ran") or {}).get("facts") or {}).items() if "student id" in fact.lower())


def first_offer(rec: dict[str, Any]) -> str | None:
    """The action the grounding offered first in a turn (a request, a memory or a perceived state), or None."""
    grounding = (rec["row"].get("step") or {}).get("grounding") or {}
    return (grounding.get("first") or {}).get("action")


def provenance_counts(recs: list[dict[str, Any]], field: str) -> Counter:
    """How many turns' ``field`` (speech, thought, action) had each provenance."""
    key = "action_provenance" if field == "action" else None
    return Counter(r["m"].get(key) if key else (r["m"].get("provenance") or {}).get(field, "unknown") for r in recs)


def memory_texts(run: dict[str, Any]) -> dict[str, str]:
    """Memory id -> text, from what the run shows of its memories: the memories its turns retrieved and the ids
    listed in its LLM prompts (the reflection's review prompt lists the live memories nearest to its candidates)."""
    texts: dict[str, str] = {}
    for row in run["trace"]:
        for m in (row.get("step") or {}).get("retrieved") or []:
            texts.setdefault(m["id"], m["text"])
    path = Path(run["dir"]) / CALLS_FILE
    for call in read_jsonl(path) if path.is_file() else []:
        for _, message in call.get("messages") or []:
            for mid, text in _MEMORY_ID.findall(str(message)):
                texts.setdefault(mid, text)
    return texts


def reflections(runs: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per memory robot run and reflected day: the memories the reflection stored or merged into (``result``), each
    as (id, its text where the run shows it, else ``None``: a fact stored on the last day is never retrieved, whether
    it is new: a reflected fact not stored on an earlier day)."""
    out = []
    for r in runs:
        if "no_memory" in (r["config"].get("ablations") or []):
            continue
        texts, seen = memory_texts(r), set()
        for day in r["reflections"]:
            ids = day.get("result") or []
            out.append({"run": r["config"]["run_id"], "who": _who(r), "seed": r["config"]["seed"], "day": day["day"],
                        "stored": [(mid, texts.get(mid), mid.startswith("sem-") and mid not in seen) for mid in ids]})
            seen.update(ids)
    return out


def reflection_table(days: list[dict[str, Any]]) -> str:
    """One row per memory run: what each day's reflection stored (``merged into``: a memory it already had)."""
    names = list(dict.fromkeys(d["day"] for d in days))
    lines = ["| run | " + " | ".join(f"day {n}" for n in names) + " |", "|---|" + "---|" * len(names)]
    for run in dict.fromkeys(d["run"] for d in days):
        cells = []
        for n in names:
            day = next((d for d in days if d["run"] == run and d["day"] == n), None)
            items = [("" if new else "merged into: ")
                     + (f'"{text}"' if text else f"`{mid}` (text not shown by the run)")
                     for mid, text, new in (day or {}).get("stored", [])]
            cells.append("<br>".join(items) or "nothing")
        lines.append(f"| {run} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def grounding_text(runs: list[dict[str, Any]]) -> str:
    """The exam-week row of ``benchmarks/grounding.py`` (:mod:`robochar.experiments.results.grounding_eval`) over these runs,
    and the LLM-written speeches that contradict the robot's own perception."""
    files: dict[str, Any] = {}
    turns_ = []
    for r in runs:
        name = r["config"]["scenario_file"]
        files.setdefault(name, scenario_file_of(r))
        turns_ += run_turns(r["dir"], files[name])
    summ, ran, so = summarise(turns_), "ran", "structure_only"
    bad = [t for t in turns_ if t[f"{ran}.contradicts"]]
    lines = "; ".join(f'"{t[f"{ran}.speech"]}" ({t["robot"]}{"" if t["ablation"] == "none" else "+" + t["ablation"]}'
                      f", seed {t['seed']}, Scenario {t['scenario']})" for t in bad)
    return (f"Exam week (`data/recorded`, {summ['turns']} turns, no request in its gold), as the robots ran: a needed "
            f"fact used {fmt_rate(summ[ran]['fact_used'])} (structure only {fmt_rate(summ[so]['fact_used'])}); "
            f"action fit (mean) {fmt_rate(summ[ran]['action_fit'])}; speech contradicts perception "
            f"{fmt_rate(summ[ran]['contradicts_perception'])} (structure only "
            f"{fmt_rate(summ[so]['contradicts_perception'])})" + (f": {lines}." if lines else "."))


def _ratio(k: int, n: int) -> str:
    return f"{k} of {n}"


def _claim_line(rows: list[dict[str, Any]], claim_id: str) -> str:
    mine = [r for r in rows if r["claim"] == claim_id]
    parts = []
    for v in VARIANTS:
        g = next((r for r in mine if r["variant"] == v), None)
        if g is None:
            continue
        if g["verdict"] == "not measured by this judge":
            parts.append(f"{VARIANT_LABELS[v]}: **not measured by this judge**")
        else:
            parts.append(f"{VARIANT_LABELS[v]}: **{g['verdict']}** (A {fmt(g['a'])}, B {fmt(g['b'])})")
    text = next(c.text for c in CLAIMS if c.id == claim_id)
    joined = "; ".join(parts)
    return f"- {text} {joined[:1].upper()}{joined[1:]}."


def blocks(runs: list[dict[str, Any]], embedder: Any = None, agreement: dict[str, Any] | None = None,
           claim_rows: list[dict[str, Any]] | None = None) -> dict[str, str]:
    """Every generated block's text, by key.

    Args:
        runs: Loaded run folders (:func:`load`).
        embedder: Texts -> unit vectors, for the speech claim (:func:`robochar.experiments.results.metrics.default_embedder`).
        agreement: The rule judge's agreement with the hand labels
            (:func:`robochar.experiments.judging.judge_agreement.committed_agreement`).
        claim_rows: :func:`robochar.experiments.results.claims.evaluate_claims` of these runs, if already computed.

    Returns:
        ``{key: markdown}`` for ``recording``, ``claims``, ``actions``, ``caleb``, ``student_id_offer``, ``copies``,
        ``reflection``, ``reflection_summary``, ``grounding``.
    """
    recs = turns(runs)
    rows = claim_rows if claim_rows is not None else evaluate_claims(runs, embedder, agreement=agreement)
    n = len(recs)
    shas = sorted({f"`{str((r['config'].get('git') or {}).get('sha') or 'unknown')[:7]}`" for r in runs})
    robots = list(dict.fromkeys(r["who"] for r in recs))
    seeds = sorted({r["seed"] for r in recs})
    speech, thought, action = (provenance_counts(recs, f) for f in ("speech", "thought", "action"))
    plate, caleb_n = count_action(recs, "Caleb", "slide_plate")
    plate_objects = sorted({(r["m"]["action_args"] or {}).get("object") for r in recs
                            if r["who"] == "Caleb" and r["m"]["action"] == "slide_plate"} - {None})
    ii = sorted((r for r in recs if r["who"] == "Caleb" and r["scenario"] == "II"), key=lambda r: r["seed"])
    days = reflections(runs)
    with_facts = sum(any(new for _, _, new in d["stored"]) for d in days)
    memory_runs = list(dict.fromkeys(d["run"] for d in days))
    mike = [run for run in memory_runs if any(t == MIKE for d in days if d["run"] == run for _, t, _ in d["stored"])]
    offers = [r for r in recs if r["scenario"] == "II" and first_offer(r) == "hand_over"]
    taken = sum(r["m"]["action"] == "hand_over" for r in offers)
    llm_texts = {f: c.get("llm", 0) + c.get("copied", 0) for f, c in (("speech", speech), ("thought", thought))}
    out: dict[str, str] = {}
    out["recording"] = (
        f"The recording (`data/recorded`, from commit{'s' if len(shas) > 1 else ''} {', '.join(shas)}): "
        f"{len(runs)} runs, {', '.join(robots)} with seeds "
        f"{', '.join(map(str, seeds))}, {n} turns. The speech was composed from structure in "
        f"{_ratio(speech.get('composed', 0), n)} turns and written by the LLM in {_ratio(speech.get('llm', 0), n)}; "
        f"the LLM chose an action other than the ranker's first offer in {_ratio(action.get('llm', 0), n)} turns "
        f"(the first offer in {action.get('first_offer', 0)}). The memory robots' reflections stored a new fact on "
        f"{_ratio(with_facts, len(days))} days; {_ratio(len(mike), len(memory_runs))} memory runs stored \"{MIKE}\" "
        f"Caleb slid a plate in {_ratio(plate, caleb_n)} of his turns (objects: "
        f"{', '.join(plate_objects) or 'none'}).")
    out["claims"] = "\n".join(_claim_line(rows, c.id) for c in CLAIMS)
    out["actions"] = actions_table(recs)
    out["caleb"] = ("In Scenario II Caleb chose " + "; ".join(f"`{action_text(r['m'])}` (seed {r['seed']})"
                                                              for r in ii)
                    + f"; in all his turns `slide_plate` {_ratio(plate, caleb_n)}.")
    named = [r for r in recs if r["scenario"] == "II" and r["ablation"] != "no_memory" and _names_id(r["m"])]
    composed = sum((r["m"].get("provenance") or {}).get("speech") not in ("llm", "copied") for r in named)
    memory_ii = sum(r["scenario"] == "II" and r["ablation"] != "no_memory" for r in recs)
    out["student_id_offer"] = (f"In Scenario II the memory's first offer was `hand_over(object=student_id)` in "
                               f"{len(offers)} turns; the robot took it in {taken}. The memory robots' speech or "
                               f"action named the student ID in {_ratio(len(named), memory_ii)} of their Scenario II "
                               f"turns, in {composed} of them with speech composed from structure.")
    out["copies"] = (f"In the recording the LLM-written speeches and thoughts number {sum(llm_texts.values())} "
                     f"(speech {llm_texts['speech']}, thought {llm_texts['thought']}); the rule tags "
                     f"{speech.get('copied', 0) + thought.get('copied', 0)} of them as copies.")
    out["reflection_summary"] = (f"In the recording (`data/recorded`, {len(memory_runs)} memory runs x their "
                                 f"reflected days) the reflection stored a new fact on {_ratio(with_facts, len(days))} "
                                 f"days; {_ratio(len(mike), len(memory_runs))} runs stored \"{MIKE}\"")
    out["reflection"] = reflection_table(days)
    out["grounding"] = grounding_text(runs)
    return out


def quoted_markdown(values: dict[str, str], runs: list[dict[str, Any]]) -> str:
    """``figures/quoted.md``: every block with its key, as the pages quote it."""
    lines = ["# What the documentation quotes of the recording", "",
             f"Computed by `robochar/experiments/results/quoted.py` from {len(runs)} run folders; the README and docs/ hold "
             "these blocks between `<!-- quoted:begin KEY -->` and `<!-- quoted:end -->` "
             "(`python -m robochar.experiments.results.quoted --write`).", ""]
    for key, text in values.items():
        lines += [f"## {key}", "", text, ""]
    return "\n".join(lines)


def page_blocks(text: str) -> dict[str, str]:
    """The generated blocks of a page's text: key -> the text between its markers (stripped)."""
    return {m.group(2): m.group(3).strip() for m in BLOCK.finditer(text)}


def fill(text: str, values: dict[str, str]) -> str:
    """``text`` with every block's content replaced by ``values[key]``.

    Raises:
        KeyError: A block names a key :func:`blocks` does not compute.
    """
    return BLOCK.sub(lambda m: f"{m.group(1)}{values[m.group(2)]}\n{m.group(4)}", text)


def differences(values: dict[str, str], root: Path = PROJECT_ROOT) -> list[str]:
    """The blocks of :data:`PAGES` that differ from ``values``, as ``page: key``."""
    out = []
    for page in PAGES:
        for key, text in page_blocks((root / page).read_text(encoding="utf-8")).items():
            if values.get(key, "").strip() != text:
                out.append(f"{page}: {key}")
    return out


def compute(runs_dir: str | Path = RECORDED) -> tuple[dict[str, str], list[dict[str, Any]]]:
    """The blocks of the recording under ``runs_dir`` with the judge's embedder and agreement, and its runs."""
    from robochar.experiments.judging.judge_agreement import committed_agreement
    from robochar.experiments.results.metrics import default_embedder

    runs = load(runs_dir)
    return blocks(runs, default_embedder(), committed_agreement()), runs


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m robochar.experiments.results.quoted", description=__doc__.splitlines()[0])
    parser.add_argument("--runs-dir", default=str(RECORDED), help="the recorded run folders")
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--write", action="store_true", help="update the blocks in " + ", ".join(PAGES))
    group.add_argument("--check", action="store_true", help="exit 1 when a block differs from the recording")
    args = parser.parse_args(argv)
    values, runs = compute(args.runs_dir)
    if args.write:
        for page in PAGES:
            path = PROJECT_ROOT / page
            text = path.read_text(encoding="utf-8")
            new = fill(text, values)
            if new != text:
                path.write_text(new, encoding="utf-8")
            print("updated" if new != text else "unchanged", page)
        return 0
    if args.check:
        stale = differences(values)
        for s in stale:
            print("differs from the recording:", s)
        return 1 if stale else 0
    print(quoted_markdown(values, runs))
    return 0


if __name__ == "__main__":
    sys.exit(main())
