"""Is the robot's choice grounded in what it was asked, perceived and remembers? Measured from run folders.

Per turn of a run (its ``trace.jsonl`` and ``metrics.json``), against the scenario file's gold:

* **request read**: on a turn whose gold names a request (``gold.request``, e.g. ``pour:milk``), grounding read a
  request with that action (and that object, when the gold names one; a request without an object, "something to
  eat", may be read as any of the turn's helpful actions);
* **request honoured**: on such a turn, the action answers it as the gold says (``human.helpful_actions``: the
  request itself, or the alternative her own rule or health asks for): the judge's ``action_fit`` is 1;
* **facts used**: on a turn that needs facts, the judge's share of them used in the speech or the action
  (``facts_used``), and whether at least one was (``fact_used``: the share of such turns);
* **action fit**: on every turn, the judge's ``action_fit`` (1 a helpful action with its object, 0.5 the right action
  with another object);
* **speech contradicts perception**: the speech states or reacts with a feeling of the opposite sign to what the
  robot's own perception read (glad about what it read as bad, "what a letdown" to what it read as neutral or good;
  the judge's lexicon, ``data/judging/lexicon.yaml``, written before these stories).

Each is reported for the speech as it ran and for the structure-only speech (same action). Rates come with n and a
95 % Wilson interval. ``python benchmarks/grounding.py`` prints them.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from robochar.experiments.judging import judge_text as jt
from robochar.experiments.judging.agreement_stats import wilson
from robochar.experiments.running.runfolder import read_jsonl
from robochar.experiments.world.scenarios import ScenarioFile, load_scenario_file

#: |perceived valence| from which a feeling of the opposite sign in the speech contradicts it (the judge's band).
AFFECT_BAND = 0.2
VARIANTS = ("ran", "structure_only")


def _names_a_state(keyword: str, states: list[str]) -> bool:
    """The keyword is a word of one of the perceived states ("worn out" of ``tired``): saying it agrees with what
    was perceived, whatever the valence."""
    from robochar.perception.situation import load_situation

    table = load_situation()["states"]
    return any(p.search(keyword) for st in states if st in table for p in table[st]["terms"])


def contradiction(speech: str, valence: float | None, name: str, said: str = "",
                  states: list[str] = ()) -> list[str]:
    """Feelings in ``speech`` of the opposite sign to the perceived ``valence`` ([] when none, or no perception).

    Bad perceived: good-news reactions, positive states said of the person. Good perceived: bad-news reactions,
    negative states said of the person. Neutral perceived: bad-news reactions ("what a letdown" to a greeting).
    Words the person said (``said``) are masked first, as the judge does; a state word of a perceived state
    (``states``: "you look worn out" to someone perceived as tired) is no contradiction.
    """
    if valence is None or not speech.strip():
        return []
    lex = jt.load_lexicon()
    text = jt.mask_phrases(jt.mask_echo(speech, said), lex.not_a_feeling)
    if valence <= -AFFECT_BAND:
        reactions, state_words = lex.good_news_reaction, lex.positive_state
    elif valence >= AFFECT_BAND:
        reactions, state_words = lex.bad_news_reaction, lex.negative_state
    else:
        reactions, state_words = lex.bad_news_reaction, ()
    hits = [h.keyword for h in jt.find_hits(text, list(reactions), name, lex) if h.counts]
    hits += [h.keyword for h in jt.find_hits(text, list(state_words), name, lex) if h.counts and h.ascribed]
    return [k for k in dict.fromkeys(hits) if not _names_a_state(k, list(states))]


def _spec_matches(spec: str, action: str | None, args: dict | None) -> bool:
    name, _, obj = spec.partition(":")
    return action == name and (not obj or obj in (args or {}).values())


def run_turns(run_dir: str | Path, sfile: ScenarioFile | None = None) -> list[dict[str, Any]]:
    """The grounding measures of every turn of one run folder."""
    run_dir = Path(run_dir)
    metrics = json.loads((run_dir / "metrics.json").read_text())
    if sfile is None:
        sfile = load_scenario_file(json.loads((run_dir / "config.json").read_text())["scenario_file"])
    by_id = {s.id: s for s in sfile.scenarios}
    out = []
    for row in read_jsonl(run_dir / "trace.jsonl"):
        sc, step = by_id[row["scenario_id"]], row["step"]
        m = metrics["scenarios"][row["scenario_id"]]
        perception = step.get("perception") or {}
        grounding = step.get("grounding") or {}
        request = grounding.get("request") or {}
        said = " ".join([sc.utterance, sc.cues])
        turn = {"run": run_dir.name, "robot": metrics["robot"], "ablation": metrics["ablation"],
                "seed": metrics["seed"], "scenario": sc.id, "gold_request": sc.gold.request,
                "action": step["action"]["name"], "args": step["action"].get("args") or {},
                "act": perception.get("act"), "states": perception.get("states") or [],
                "perceived_emotion": perception.get("emotion"), "perceived_valence": perception.get("valence"),
                "first_source": (grounding.get("first") or {}).get("source"),
                "request_read": None, "needs_fact": bool(sc.gold.needed_facts)}
        if sc.gold.request is not None:  # the gold's action (and object); an objectless one: any helpful answer too
            specs = [sc.gold.request] + (list(sc.human.helpful_actions) if ":" not in sc.gold.request else [])
            turn["request_read"] = any(_spec_matches(x, request.get("action"), request.get("args")) for x in specs)
        for variant in VARIANTS:
            o = m[variant]
            speech = step["speech"] if variant == "ran" else (step.get("structure_only") or {}).get("speech", "")
            turn[f"{variant}.action_fit"] = o["action_fit"]
            turn[f"{variant}.request_honoured"] = (None if sc.gold.request is None else o["action_fit"] >= 1.0)
            turn[f"{variant}.facts_used"] = o["facts_used"] if sc.gold.needed_facts else None
            turn[f"{variant}.fact_used"] = (any((o.get("facts") or {}).values()) if sc.gold.needed_facts else None)
            valence = perception.get("valence") if perception else None
            turn[f"{variant}.contradicts"] = contradiction(speech or "", valence, sfile.human.name, said,
                                                           perception.get("states") or [])
            turn[f"{variant}.speech"] = speech
        out.append(turn)
    return out


def _rate(values: list) -> dict[str, Any]:
    vals = [float(v) for v in values if v is not None]
    n = len(vals)
    if not n:
        return {"n": 0, "rate": None, "lo": None, "hi": None}
    if all(v in (0.0, 1.0) for v in vals):
        ci = wilson(int(sum(vals)), n)
        return {"n": n, "rate": round(sum(vals) / n, 4), "lo": round(ci["low"], 4), "hi": round(ci["high"], 4)}
    return {"n": n, "rate": round(sum(vals) / n, 4), "lo": None, "hi": None}


def summarise(turns: list[dict[str, Any]]) -> dict[str, Any]:
    """Rates over ``turns`` (any runs), per variant: request read, honoured, facts used, action fit, contradiction."""
    out: dict[str, Any] = {"turns": len(turns), "request_read": _rate([t["request_read"] for t in turns])}
    for variant in VARIANTS:
        out[variant] = {
            "request_honoured": _rate([t[f"{variant}.request_honoured"] for t in turns]),
            "facts_used": _rate([t[f"{variant}.facts_used"] for t in turns]),
            "fact_used": _rate([t[f"{variant}.fact_used"] for t in turns]),
            "action_fit": _rate([t[f"{variant}.action_fit"] for t in turns]),
            "action_fit_full": _rate([t[f"{variant}.action_fit"] >= 1.0 for t in turns]),
            "contradicts_perception": _rate([bool(t[f"{variant}.contradicts"]) for t in turns]),
        }
    return out


def fmt_rate(r: dict[str, Any]) -> str:
    """``0.83 [0.55, 0.95] (n=12)`` or ``- (n=0)``."""
    if r["rate"] is None:
        return "- (n=0)"
    ci = f" [{r['lo']:.2f}, {r['hi']:.2f}]" if r["lo"] is not None else ""
    return f"{r['rate']:.2f}{ci} (n={r['n']})"
