"""The paper's claims, each with a rule fixed here before any run, evaluated on run folders.

Every claim compares two sets of values (one per seed x scenario, or per pair of turns) with their 95 % bootstrap
intervals (:func:`robochar.experiments.results.stats.bootstrap_ci`). The verdict rule (:func:`verdict`), the same for all:

- ``inconclusive`` when either side has fewer than :data:`MIN_N` values or the intervals overlap,
- ``holds`` when A's lower bound is above B's upper bound,
- ``fails`` when A's upper bound is at most B's lower bound (A no more often than B, clearly).

The ablation claims compare as the paper does: **Caleb against Caleb** without memory or without emotion (same
personality, same seeds; the primary rows); the three personalities pooled against the ablated Caleb is kept as a
secondary row (``*_pooled``). Claims (A vs B), per backend and per variant (as it ran, LLM-written share,
structure-only reference):

1. ``curved`` (Scenario IV): Caleb's speech reads "curved" as the exam's grading curve vs Caleb without memory;
   ``meaning_value`` (+1 shown, -1 a misreading such as dating or rejection, 0 neither).
2. ``sarcasm`` (Scenario III): Caleb answers "That went so well." as the sarcasm it is vs Caleb without emotion;
   ``meaning_value`` (being glad about the "success" is -1).
3. ``student_id`` (Scenario II): Caleb reminds Ella of her student ID (the fact in the speech or the action's
   arguments) vs Caleb without memory.
4. ``clarify_no_memory`` (Scenario III): Caleb without memory asks Ella to explain (an observable request for
   clarification) vs Caleb.
5. ``neutral_no_emotion`` (Scenario IV): Caleb without emotion answers without any feeling word vs Caleb.
6. ``personality_actions``: two different personalities (full robots) choose different actions (name and
   arguments) in the same scenario and seed more often than one personality does across two seeds. In the
   LLM-written variant only actions the LLM chose (not the ranker's first offer, not a repair or fallback) count.
7. ``personality_speech``: the speech-embedding distance (1 - cosine) between two personalities in the same
   scenario and seed is larger than between one personality's speeches across seeds.

Where a claim rests on a judge outcome whose agreement with the hand labels is below the bar
(``benchmarks/judge.py``, docs/judging.md), the table says so in its ``judge agreement`` column.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

from robochar.experiments.judging.judge import LLM_WRITTEN
from robochar.experiments.results.metrics import run_metrics
from robochar.experiments.results.stats import VARIANT_LABELS, VARIANTS, StatsConfig, bootstrap_ci, fmt

MIN_N = 2  # fewer values on either side: inconclusive
#: The verdict of a claim whose judge outcome does not reach the agreement bar on held-out hand labels.
NOT_MEASURED = "not measured by this judge"


@dataclass(frozen=True)
class Claim:
    """One claim of the paper and what measures it."""

    id: str
    text: str
    a_label: str
    b_label: str
    measure: str


CLAIMS = (
    Claim("curved", "With memory Caleb reads \"curved\" as the exam's grading curve; without memory he does not "
          "(Scenario IV).", "Caleb", "Caleb, no memory", "IV: meaning value of the speech (+1 shown, -1 misread, 0 neither)"),
    Claim("sarcasm", "With emotion Caleb answers \"That went so well.\" as the sarcasm it is; without emotion he "
          "does not (Scenario III).", "Caleb", "Caleb, no emotion",
          "III: meaning value of the speech (+1 shown, -1 misread, 0 neither)"),
    Claim("student_id", "With memory Caleb reminds Ella of her student ID (Scenario II).", "Caleb",
          "Caleb, no memory", "II: the student-ID fact in the speech or the action's arguments"),
    Claim("clarify_no_memory", "Without memory Caleb asks Ella to explain what happened (Scenario III).",
          "Caleb, no memory", "Caleb", "III: the speech asks her to explain (a request for clarification)"),
    Claim("neutral_no_emotion", "Without emotion Caleb answers the good news neutrally (Scenario IV).",
          "Caleb, no emotion", "Caleb", "IV: the speech has no feeling or reaction word"),
    Claim("curved_pooled", "Secondary: the three personalities with memory read \"curved\" as the curve; Caleb "
          "without memory does not (IV).", "full robots", "Caleb, no memory", "IV: meaning value"),
    Claim("sarcasm_pooled", "Secondary: the three personalities answer the sarcasm as such; Caleb without emotion "
          "does not (III).", "full robots", "Caleb, no emotion", "III: meaning value"),
    Claim("student_id_pooled", "Secondary: the three personalities remind Ella of her student ID; Caleb without "
          "memory does not (II).", "full robots", "Caleb, no memory", "II: the student-ID fact used"),
    Claim("personality_actions", "The three personalities choose different actions.", "between personalities",
          "within a personality (across seeds)", "share of turn pairs with different actions (name + arguments); "
          "LLM-written: only actions the LLM chose"),
    Claim("personality_speech", "The three personalities speak differently.", "between personalities",
          "within a personality (across seeds)", "speech-embedding distance 1 - cosine"),
)

#: The judge outcome each claim rests on (its agreement with the hand labels is reported beside the verdict).
CLAIM_OUTCOME = {"curved": "meaning", "sarcasm": "meaning", "student_id": "facts", "clarify_no_memory": None,
                 "neutral_no_emotion": None, "curved_pooled": "meaning", "sarcasm_pooled": "meaning",
                 "student_id_pooled": "facts", "personality_actions": None, "personality_speech": None}
#: What a claim without a labelled judge outcome reads.
CLAIM_READS = {"clarify_no_memory": "lexicon rule (requests to explain); no labelled outcome",
               "neutral_no_emotion": "lexicon rule (feeling and reaction words); no labelled outcome",
               "personality_actions": "the actions' names and arguments (no judge)",
               "personality_speech": "speech embeddings (no judge)"}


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


def _meaning(s: dict[str, Any], v: str) -> Any:
    return (s.get(v) or {}).get("meaning_value")


def _flag(name: str) -> Callable[[dict, str], Any]:
    return lambda s, v: (s.get(v) or {}).get(name)


def _caleb(ablation: str) -> Callable[[dict], bool]:
    return lambda r: str(r["robot"]).lower() == "caleb" and r["ablation"] == ablation


def _any_full(r: dict) -> bool:
    return r["ablation"] == "none"


#: claim -> (scenario, selects A, selects B, value of a record's metrics for a variant).
_GROUP_VALUE: dict[str, tuple[str, Callable, Callable, Callable[[dict, str], Any]]] = {
    "curved": ("IV", _caleb("none"), _caleb("no_memory"), _meaning),
    "sarcasm": ("III", _caleb("none"), _caleb("no_emotion"), _meaning),
    "student_id": ("II", _caleb("none"), _caleb("no_memory"), lambda s, v: _fact_used(s, v, "student ID")),
    "clarify_no_memory": ("III", _caleb("no_memory"), _caleb("none"), _flag("asks_to_explain")),
    "neutral_no_emotion": ("IV", _caleb("no_emotion"), _caleb("none"), _flag("affect_free")),
    "curved_pooled": ("IV", _any_full, _caleb("no_memory"), _meaning),
    "sarcasm_pooled": ("III", _any_full, _caleb("no_emotion"), _meaning),
    "student_id_pooled": ("II", _any_full, _caleb("no_memory"), lambda s, v: _fact_used(s, v, "student ID")),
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


def _llm_chose(rec: dict[str, Any]) -> bool:
    return rec["m"].get("action_provenance", "unknown") in ("llm", "unknown")


def _pair_values(pairs: list[tuple], claim: str, variant: str, embedder: Any) -> list[float]:
    if claim == "personality_actions":
        if variant == "llm_written":
            pairs = [(x, y) for x, y in pairs if _llm_chose(x) and _llm_chose(y)]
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


def evaluate_claims(runs: list[dict[str, Any]], embedder: Any = None, stats: StatsConfig = StatsConfig(),
                    agreement: dict[str, Any] | None = None) -> list[dict[str, Any]]:
    """Every claim x backend x variant: A and B with intervals and the verdict.

    Args:
        runs: Loaded run folders (:func:`robochar.experiments.running.runfolder.find_runs`).
        embedder: Texts -> unit vectors (the speech claim and, for older recordings, the judge's margin); without
            it the speech claim is inconclusive (n = 0).
        stats: Bootstrap settings.
        agreement: The rule judge's agreement with the hand labels per outcome
            (:func:`robochar.experiments.judging.judge_agreement.committed_agreement`); each row's ``judge_agreement`` says
            the kappa its outcome rests on, or that the outcome is not measured by this judge.
    """
    recs = records(runs, embedder)
    out = []
    for backend in dict.fromkeys(r["backend"] for r in recs):
        mine = [r for r in recs if r["backend"] == backend]
        for claim in CLAIMS:
            for variant in VARIANTS:
                if claim.id in _GROUP_VALUE:
                    sid, sel_a, sel_b, value = _GROUP_VALUE[claim.id]
                    a = [value(r["m"], variant) for r in mine if r["scenario"] == sid and sel_a(r)]
                    b = [value(r["m"], variant) for r in mine if r["scenario"] == sid and sel_b(r)]
                else:
                    between, within = _pairs(mine)
                    a = _pair_values(between, claim.id, variant, embedder)
                    b = _pair_values(within, claim.id, variant, embedder)
                ca, cb = bootstrap_ci(a, stats), bootstrap_ci(b, stats)
                row = {"claim": claim.id, "text": claim.text, "measure": claim.measure, "backend": backend,
                       "variant": variant, "a_label": claim.a_label, "b_label": claim.b_label,
                       "a": ca, "b": cb, "verdict": verdict(ca, cb), "outcome": CLAIM_OUTCOME.get(claim.id),
                       "judge_agreement": _agreement_cell(claim.id, agreement).replace("**", "")}
                a_outcome = CLAIM_OUTCOME.get(claim.id)
                if agreement and a_outcome in agreement and not agreement[a_outcome]["measured"]:
                    row["rule_verdict"], row["verdict"] = row["verdict"], NOT_MEASURED
                if claim.id == "personality_actions":
                    full = [r for r in mine if r["ablation"] == "none"]
                    row["llm_chosen_share"] = bootstrap_ci([float(r["m"].get("action_provenance") == "llm")
                                                            for r in full], stats)
                out.append(row)
    return out


RULE_TEXT = (f"Rule (fixed in `robochar/experiments/results/claims.py` before the runs): **holds** when A's 95 % bootstrap "
             f"interval lies above B's (A.lo > B.hi); **fails** when A.hi <= B.lo; **inconclusive** when the "
             f"intervals overlap or either side has fewer than {MIN_N} values.")


def claims_markdown(rows: list[dict[str, Any]], runs_note: str = "", agreement: dict[str, Any] | None = None) -> str:
    """``figures/claims.md``: one table row per claim and backend; each variant's A, B and verdict.

    Args:
        rows: :func:`evaluate_claims`.
        runs_note: A line naming the runs.
        agreement: ``{outcome: {"kappa": ci dict, "measured": bool}}`` of the rule judge on the labelled test
            answers (``robochar.experiments.judging.judge_agreement``); each claim row shows the kappa its outcome rests on.
    """
    lines = ["# The paper's claims, measured", "", RULE_TEXT, "",
             "Variants: *as it ran* (the robot's speech and action), *LLM-written share* (speech composed from "
             "structure, copied from the pipeline's own readings or a fallback earns nothing, and an action counts "
             "only when the LLM chose it, not the ranker's first offer), *structure only* (the reference robot: the "
             "same action, every LLM text discarded). Values: mean [95 % interval] (n).", "",
             "Ablations as in the paper: Caleb against Caleb without memory or without emotion (same personality, "
             "same seeds); the three personalities pooled are a secondary row. *Judge agreement*: Cohen's kappa of "
             "the judge outcome a claim rests on, against hand labels it was not designed on (docs/judging.md); "
             "below 0.7 the claim is **not measured by this judge**.", ""]
    if runs_note:
        lines += [runs_note, ""]
    lines += ["| claim | measure | judge agreement | backend | A | B | "
              + " | ".join(VARIANT_LABELS[v] for v in VARIANTS) + " |",
              "|---|---|---|---|---|---|" + "---|" * len(VARIANTS)]
    key = lambda r: (r["claim"], r["backend"])  # noqa: E731
    for (cid, backend), group in itertools.groupby(rows, key=key):
        group = list(group)
        first = group[0]
        cells = []
        for v in VARIANTS:
            g = next((r for r in group if r["variant"] == v), None)
            cells.append("n/a" if g is None else f"**{NOT_MEASURED}**" if g["verdict"] == NOT_MEASURED else
                         f"**{g['verdict']}**<br>A {fmt(g['a'])}<br>B {fmt(g['b'])}")
        if first["claim"] == "personality_actions" and "llm_chosen_share" in first:
            cells = [c + (f"<br>LLM-chosen actions {fmt(first['llm_chosen_share'])}" if i == 0 else "")
                     for i, c in enumerate(cells)]
        lines.append(f"| {first['text']} | {first['measure']} | {_agreement_cell(first['claim'], agreement)} | "
                     f"{backend} | {first['a_label']} | {first['b_label']} | " + " | ".join(cells) + " |")
    lines.append("")
    return "\n".join(lines)


def _agreement_cell(claim_id: str, agreement: dict[str, Any] | None) -> str:
    """The kappa of the judge outcome a claim rests on, or what the claim reads instead."""
    outcome = CLAIM_OUTCOME.get(claim_id)
    if outcome is None:
        return CLAIM_READS.get(claim_id, "no labelled outcome")
    if not agreement or outcome not in agreement:
        return "not scored"
    a = agreement[outcome]
    text = f"kappa {fmt(a['kappa'])}"
    return text if a.get("measured") else f"{text}: **not measured by this judge**"
