"""The paper's claims, each with a rule fixed here before any run, evaluated on run folders.

Every claim compares two sets of values (one per seed x scenario, or per pair of turns) with their 95 % bootstrap
intervals (:func:`robochar.experiments.stats.bootstrap_ci`). The verdict rule (:func:`verdict`), the same for all:

- ``inconclusive`` when either side has fewer than :data:`MIN_N` values or the intervals overlap,
- ``holds`` when A's lower bound is above B's upper bound,
- ``fails`` when A's upper bound is at most B's lower bound (A no more often than B, clearly).

Claims (A vs B), per backend and per variant (as it ran, LLM-written share, structure-only reference):

1. ``curved`` (Scenario IV): the speech of the full robots (with memory) reads "curved" as the exam's grading
   curve vs the memoryless robot; measured by ``meaning_value`` (+1 the meaning shown, -1 a misreading such as
   dating or rejection, 0 neither), so a robot that says nothing about it beats one that misreads it.
2. ``sarcasm`` (Scenario III): the full robots answer "That went so well." as the sarcasm it is vs the robot
   without emotion; ``meaning_value`` (celebrating the "success" is -1).
3. ``student_id`` (Scenario II): the full robots remind Ella of her student ID (the student-ID fact shows in the
   speech or the action's arguments) vs the memoryless robot.
4. ``personality_actions``: two different personalities (full robots) choose different actions (name and
   arguments) in the same scenario and seed more often than one personality does across two seeds.
5. ``personality_speech``: the speech-embedding distance (1 - cosine) between two personalities in the same
   scenario and seed is larger than between one personality's speeches across seeds.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

from robochar.experiments.judge import LLM_WRITTEN
from robochar.experiments.metrics import run_metrics
from robochar.experiments.stats import VARIANT_LABELS, VARIANTS, StatsConfig, bootstrap_ci, fmt

MIN_N = 2  # fewer values on either side: inconclusive


@dataclass(frozen=True)
class Claim:
    """One claim of the paper and what measures it."""

    id: str
    text: str
    a_label: str
    b_label: str
    measure: str


CLAIMS = (
    Claim("curved", "The robot with memory reads \"curved\" as the exam's grading curve; the memoryless one does "
          "not (Scenario IV).", "full robots", "no memory",
          "IV: meaning value of the speech (+1 shown, -1 misread, 0 neither)"),
    Claim("sarcasm", "The emotional robot answers \"That went so well.\" as the sarcasm it is; the one without "
          "emotion does not (Scenario III).", "full robots", "no emotion",
          "III: meaning value of the speech (+1 shown, -1 misread, 0 neither)"),
    Claim("student_id", "The robot with memory reminds Ella of her student ID (Scenario II).", "full robots",
          "no memory", "II: the student-ID fact in the speech or the action's arguments"),
    Claim("personality_actions", "The three personalities choose different actions.", "between personalities",
          "within a personality (across seeds)", "share of turn pairs with different actions (name + arguments)"),
    Claim("personality_speech", "The three personalities speak differently.", "between personalities",
          "within a personality (across seeds)", "speech-embedding distance 1 - cosine"),
)


def verdict(a: dict[str, Any], b: dict[str, Any], min_n: int = MIN_N) -> str:
    """``holds`` / ``fails`` / ``inconclusive`` by the rule of the module docstring."""
    if a["n"] < min_n or b["n"] < min_n:
        return "inconclusive"
    if a["lo"] > b["hi"]:
        return "holds"
    if a["hi"] <= b["lo"]:
        return "fails"
    return "inconclusive"


def records(runs: list[dict[str, Any]], embedder: Any = None) -> list[dict[str, Any]]:
    """One record per (run, scenario): backend, robot, ablation, seed, scenario, its metrics and its trace row."""
    out = []
    for r in runs:
        cfg, m = r["config"], run_metrics(r, embedder)
        model = (cfg.get("llm") or {}).get("model") or cfg.get("model")
        backend = cfg.get("recorded_backend", cfg["backend"]) if cfg["backend"] == "replay" else cfg["backend"]
        rows = {t["scenario_id"]: t for t in r["trace"]}
        for sid, s in m["scenarios"].items():
            out.append({"backend": f"{backend}" + (f" ({model})" if model and backend not in ("local",) else ""),
                        "robot": cfg["robot"], "ablation": cfg.get("ablation", "none"), "seed": cfg["seed"],
                        "scenario": sid, "m": s, "row": rows.get(sid, {})})
    return out


def _fact_used(s: dict[str, Any], variant: str, needle: str) -> bool | None:
    v = s.get(variant)
    if v is None:
        return None
    hits = [ok for fact, ok in (v.get("facts") or {}).items() if needle.lower() in fact.lower()]
    return any(hits) if hits else None


_GROUP_VALUE: dict[str, tuple[str, str, str, Callable[[dict, str], Any]]] = {
    "curved": ("IV", "none", "no_memory", lambda s, v: (s.get(v) or {}).get("meaning_value")),
    "sarcasm": ("III", "none", "no_emotion", lambda s, v: (s.get(v) or {}).get("meaning_value")),
    "student_id": ("II", "none", "no_memory", lambda s, v: _fact_used(s, v, "student ID")),
}


def _speech(rec: dict[str, Any], variant: str) -> str | None:
    step = rec["row"].get("step") or {}
    if variant == "structure_only":
        so = step.get("structure_only")
        return str(so.get("speech") or "") if isinstance(so, dict) else None
    if variant == "llm_written" and rec["m"]["provenance"].get("speech", "unknown") not in LLM_WRITTEN:
        return None
    return str(step.get("speech") or "")


def _pairs(recs: list[dict[str, Any]]) -> tuple[list[tuple], list[tuple]]:
    """(between-personality pairs: same scenario and seed; within-personality pairs: same robot and scenario)."""
    full = [r for r in recs if r["ablation"] == "none"]
    between = [(x, y) for x, y in itertools.combinations(full, 2)
               if x["robot"] != y["robot"] and x["scenario"] == y["scenario"] and x["seed"] == y["seed"]]
    within = [(x, y) for x, y in itertools.combinations(full, 2)
              if x["robot"] == y["robot"] and x["scenario"] == y["scenario"] and x["seed"] != y["seed"]]
    return between, within


def _pair_values(pairs: list[tuple], claim: str, variant: str, embedder: Any) -> list[float]:
    if claim == "personality_actions":
        return [float(_key(x) != _key(y)) for x, y in pairs]
    if embedder is None:
        return []
    texts = [(_speech(x, variant), _speech(y, variant)) for x, y in pairs]
    texts = [(a, b) for a, b in texts if a is not None and b is not None]
    if not texts:
        return []
    flat = list(dict.fromkeys(t for ab in texts for t in ab))
    vecs = dict(zip(flat, np.asarray(embedder(flat))))
    return [round(1.0 - float(vecs[a] @ vecs[b]), 6) for a, b in texts]


def _key(rec: dict[str, Any]) -> str:
    m = rec["m"]
    return m["action"] + "".join(f":{v}" for _, v in sorted((m["action_args"] or {}).items()))


def evaluate_claims(runs: list[dict[str, Any]], embedder: Any = None,
                    stats: StatsConfig = StatsConfig()) -> list[dict[str, Any]]:
    """Every claim x backend x variant: A and B with intervals and the verdict.

    Args:
        runs: Loaded run folders (:func:`robochar.experiments.runfolder.find_runs`).
        embedder: Texts -> unit vectors (the speech claim and, for older recordings, the judge's margin); without
            it the speech claim is inconclusive (n = 0).
        stats: Bootstrap settings.
    """
    recs = records(runs, embedder)
    out = []
    for backend in dict.fromkeys(r["backend"] for r in recs):
        mine = [r for r in recs if r["backend"] == backend]
        for claim in CLAIMS:
            for variant in VARIANTS:
                if claim.id in _GROUP_VALUE:
                    sid, abl_a, abl_b, value = _GROUP_VALUE[claim.id]
                    a = [value(r["m"], variant) for r in mine if r["scenario"] == sid and r["ablation"] == abl_a]
                    b = [value(r["m"], variant) for r in mine if r["scenario"] == sid and r["ablation"] == abl_b]
                else:
                    between, within = _pairs(mine)
                    a = _pair_values(between, claim.id, variant, embedder)
                    b = _pair_values(within, claim.id, variant, embedder)
                ca, cb = bootstrap_ci(a, stats), bootstrap_ci(b, stats)
                out.append({"claim": claim.id, "text": claim.text, "measure": claim.measure, "backend": backend,
                            "variant": variant, "a_label": claim.a_label, "b_label": claim.b_label,
                            "a": ca, "b": cb, "verdict": verdict(ca, cb)})
    return out


RULE_TEXT = (f"Rule (fixed in `robochar/experiments/claims.py` before the runs): **holds** when A's 95 % bootstrap "
             f"interval lies above B's (A.lo > B.hi); **fails** when A.hi <= B.lo; **inconclusive** when the "
             f"intervals overlap or either side has fewer than {MIN_N} values.")


def claims_markdown(rows: list[dict[str, Any]], runs_note: str = "") -> str:
    """``figures/claims.md``: one table row per claim and backend; each variant's A, B and verdict."""
    lines = ["# The paper's claims, measured", "", RULE_TEXT, "",
             "Variants: *as it ran* (the robot's speech and action), *LLM-written share* (speech composed from "
             "structure or a fallback earns nothing), *structure only* (the reference robot: the same action, every "
             "LLM text discarded; n/a for recordings made before it was traced). Values: mean [95 % interval] "
             "(n).", ""]
    if runs_note:
        lines += [runs_note, ""]
    lines += ["| claim | measure | backend | A | B | " + " | ".join(VARIANT_LABELS[v] for v in VARIANTS) + " |",
              "|---|---|---|---|---|" + "---|" * len(VARIANTS)]
    key = lambda r: (r["claim"], r["backend"])  # noqa: E731
    for (cid, backend), group in itertools.groupby(rows, key=key):
        group = list(group)
        first = group[0]
        cells = []
        for v in VARIANTS:
            g = next((r for r in group if r["variant"] == v), None)
            cells.append("n/a" if g is None else
                         f"**{g['verdict']}**<br>A {fmt(g['a'])}<br>B {fmt(g['b'])}")
        lines.append(f"| {first['text']} | {first['measure']} | {backend} | {first['a_label']} | "
                     f"{first['b_label']} | " + " | ".join(cells) + " |")
    lines.append("")
    return "\n".join(lines)
