"""Reflection benchmark: precision and recall of the facts daily reflection learns from day logs.

Usage:
    python benchmarks/reflection.py                          # structure-only backend, all days
    python benchmarks/reflection.py --backend local          # the embedded SmolLM2-135M (slow: ~1 min per day)
    python benchmarks/reflection.py --backend local --quick  # first 3 days
    python benchmarks/reflection.py --days data/memories/reflection_eval/nora_days.yaml --out r.json

The day logs (``data/memories/reflection_eval/*.yaml``, format at the top of each file) were written for issue 10
before the reflection code was changed: each day's turns as the robot perceived them and, for each day, the facts a
careful reader would take from it. Every day is played into a fresh-per-run :class:`MemoryStore` the way
:class:`robochar.character.Character` stores a turn (``add_episode`` with the robot's perception of her emotion from
``robochar.perception``, the action's objects, its speech; ``add_reaction`` with her words and cues and the perceived
valence), then ``store.reflect(day, llm, now)`` runs and the facts it returns (new or merged) are judged:

- a reflected fact is correct if it states one of the expected facts of that day or of an earlier day (a merge into an
  older fact is correct): same relation group (likes/comforted_by, dislikes, routine, people relations,
  concern/event) and every ``match`` word (stemmed) in the fact's text;
- precision = correct reflected facts / reflected facts; recall = expected facts of the day stated by some reflected
  fact of that day / expected facts. 95% intervals by bootstrap over days (``--seed``).

Backends: ``structure`` (no LLM: every candidate kept as worded, no insight, every undecided pair compatible;
what the deterministic extraction alone carries), ``scripted`` (the same answers through ``StructuredLLM`` and the
scripted chat model), or any ``make_chat_model`` spec (``local`` = embedded SmolLM2-135M).
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from robochar import DATA_DIR
from robochar.util.clock import SimTime
from robochar.memory import MemoryStore
from robochar.memory.lexical import stem
from robochar.memory.reflection import ContradictionJudgements, ReflectionReview

DAYS = DATA_DIR / "memories" / "reflection_eval" / "nora_days.yaml"
GROUPS = {"likes": "pref+", "comforted_by": "pref+", "dislikes": "pref-", "routine": "routine",
          **{r: "people" for r in ("family", "friend", "teacher", "classmate", "colleague", "person")},
          "concern": "happening", "event": "happening", "fact": "fact"}


class StructureOnly:
    """A reflection "LLM" that decides nothing: drops nothing, rewords nothing, no insight, pairs compatible.

    Anything with ``call(stage, schema, messages)`` can reflect; this one shows what the deterministic extraction
    carries alone. ``calls`` counts the calls as :class:`robochar.llm.StructuredLLM` does.
    """

    def __init__(self) -> None:
        self.calls: list[str] = []

    def call(self, stage: str, schema: Any, messages: list) -> Any:
        self.calls.append(stage)
        if schema is ReflectionReview:
            return ReflectionReview()
        if schema is ContradictionJudgements:
            return ContradictionJudgements()
        raise ValueError(f"unexpected reflection schema {schema.__name__} for stage {stage!r}")


def make_llm(backend: str):
    """The reflection LLM for a backend name."""
    if backend == "structure":
        return StructureOnly()
    from robochar.llm import StructuredLLM, make_chat_model

    if backend == "scripted":
        return _ScriptedNeutral()
    return StructuredLLM(make_chat_model(backend))


class _ScriptedNeutral:
    """The StructureOnly answers sent through StructuredLLM + the scripted chat model (JSON parsing and validation)."""

    def __init__(self) -> None:
        from robochar.llm import StructuredLLM, make_chat_model

        self._make = lambda reply: StructuredLLM(make_chat_model("scripted", replies=[reply]), max_repairs=0)
        self.calls: list[str] = []

    def call(self, stage: str, schema: Any, messages: list) -> Any:
        self.calls.append(stage)
        if schema is ReflectionReview:
            reply = json.dumps({"drop": [], "reword": [], "insight": "", "insight_evidence": []})
        elif schema is ContradictionJudgements:
            reply = json.dumps({"pairs": []})
        else:
            raise ValueError(f"unexpected reflection schema {schema.__name__} for stage {stage!r}")
        return self._make(reply).call(stage=stage, schema=schema, messages=messages)


def _objects(action: str) -> list[str]:
    """Object arguments of an action string, as Character stores them: brew_drink(drink=green_tea) -> [green_tea]."""
    return re.findall(r"=\s*([A-Za-z_][\w]*)", action or "")


def _stems(text: str) -> set[str]:
    return {stem(w) for w in re.findall(r"[a-z0-9]+", text.lower())}


def matches(fact: dict, expected: dict) -> bool:
    """A reflected fact (text, relation) states an expected fact (relation, match words)."""
    if GROUPS.get(fact["relation"]) != GROUPS.get(expected["relation"]):
        return False
    words = _stems(fact["text"])
    return all(_stems(m) <= words for m in expected["match"])


def _text(value) -> str:
    """A cue field as text: a string, or a list of cue phrases (written so by some day logs) joined."""
    return ", ".join(map(str, value)) if isinstance(value, (list, tuple)) else str(value or "")


def play_day(store: MemoryStore, day: dict, perception) -> list[str]:
    """Store one day's turns as Character does; returns the episode ids."""
    ids = []
    for turn in day["turns"]:
        turn = {**turn, "cues": _text(turn.get("cues")), "reaction_cues": _text(turn.get("reaction_cues"))}
        t = SimTime(int(day["day"]), float(turn["hour"]))
        feats = perception.analyse(turn["utterance"], turn.get("cues", ""))
        action = turn.get("action", "")
        eid = store.add_episode(time=t, speaker=turn["speaker"], utterance=turn["utterance"],
                                cues=turn.get("cues", ""), human_emotion=feats.emotion,
                                human_valence=float(feats.valence), action=action, speech=turn.get("speech", ""),
                                importance=5, people=[turn["speaker"]], objects=_objects(action))
        if turn.get("reaction"):
            cues = turn.get("reaction_cues", "")
            rv = perception.analyse(turn["reaction"], cues).valence
            text = (f"[{cues}] " if cues else "") + f'"{turn["reaction"]}"'
            store.add_reaction(eid, text, float(rv))
        ids.append(eid)
    return ids


def evaluate(days_path: Path, backend: str, root: Path, limit: int = 0) -> dict:
    """Play every day, reflect, judge; returns per-day rows and the facts."""
    from robochar.perception import get_perception

    doc = yaml.safe_load(days_path.read_text(encoding="utf-8"))
    days = doc["days"][: limit or None]
    store = MemoryStore(root / f"refl-{backend.replace(':', '_')}", robot="refl")
    perception = get_perception()
    llm = make_llm(backend)
    rows, seen_expected = [], []
    for day in days:
        play_day(store, day, perception)
        t0 = time.perf_counter()
        ids = store.reflect(int(day["day"]), llm, now=SimTime(int(day["day"]), 23.0))
        secs = time.perf_counter() - t0
        facts = [{"id": r["id"], "text": r["text"], "relation": r["metadata"]["relation"],
                  "evidence": r["metadata"]["evidence"]} for r in (store.get(ids) if ids else [])]
        seen_expected += day["facts"]
        correct = [f for f in facts if any(matches(f, e) for e in seen_expected)]
        found = [e for e in day["facts"] if any(matches(f, e) for f in facts)]
        rep = store.last_reflection  # what the review call dropped (checked) and which drops were ignored
        rows.append({"day": day["day"], "n_facts": len(facts), "n_correct": len(correct),
                     "n_expected": len(day["facts"]), "n_found": len(found), "seconds": secs,
                     "facts": facts, "missed": [e["text"] for e in day["facts"] if e not in found],
                     "dropped": rep.dropped, "ignored": rep.ignored, "reworded": rep.reworded})
    return {"backend": backend, "rows": rows, "n_days": len(days)}


def summarise(result: dict, seed: int = 0) -> dict:
    """Micro precision and recall with 95% bootstrap intervals over days."""
    rows = result["rows"]
    arr = np.array([[r["n_correct"], r["n_facts"], r["n_found"], r["n_expected"]] for r in rows], dtype=float)

    def pr(a: np.ndarray) -> tuple[float, float]:
        return (a[:, 0].sum() / max(a[:, 1].sum(), 1.0), a[:, 2].sum() / max(a[:, 3].sum(), 1.0))

    p, r = pr(arr)
    rng = np.random.default_rng(seed)
    boots = np.array([pr(arr[rng.integers(0, len(arr), len(arr))]) for _ in range(2000)])
    lo, hi = np.percentile(boots, [2.5, 97.5], axis=0)
    return {"backend": result["backend"], "n_days": len(rows), "n_reflected": int(arr[:, 1].sum()),
            "n_expected": int(arr[:, 3].sum()), "precision": float(p), "recall": float(r),
            "precision_ci95": [float(lo[0]), float(hi[0])], "recall_ci95": [float(lo[1]), float(hi[1])],
            "seconds_per_day": float(np.mean([x["seconds"] for x in rows]))}


def main(argv: list[str] | None = None) -> list[dict]:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--days", type=Path, default=DAYS, help="day-log YAML")
    parser.add_argument("--backend", action="append", default=None,
                        help="structure | scripted | a make_chat_model spec such as local (repeatable)")
    parser.add_argument("--quick", action="store_true", help="first 3 days only")
    parser.add_argument("--seed", type=int, default=0, help="bootstrap seed")
    parser.add_argument("--show", action="store_true", help="print every reflected fact and every missed one")
    parser.add_argument("--out", type=Path, default=None, help="also write the results as JSON here")
    args = parser.parse_args(argv)
    root = Path(tempfile.mkdtemp(prefix="robochar-reflect-"))
    out = []
    try:
        for backend in args.backend or ["structure"]:
            result = evaluate(args.days, backend, root, limit=3 if args.quick else 0)
            s = summarise(result, args.seed)
            out.append({**s, "rows": result["rows"]})
            print(f"{backend:<10} days {s['n_days']}: precision {s['precision']:.2f} "
                  f"[{s['precision_ci95'][0]:.2f}, {s['precision_ci95'][1]:.2f}] (n={s['n_reflected']} reflected), "
                  f"recall {s['recall']:.2f} [{s['recall_ci95'][0]:.2f}, {s['recall_ci95'][1]:.2f}] "
                  f"(n={s['n_expected']} expected); {s['seconds_per_day']:.1f} s per day", flush=True)
            if args.show:
                for row in result["rows"]:
                    print(f"  day {row['day']}: " + " | ".join(f["text"] for f in row["facts"]))
                    for miss in row["missed"]:
                        print(f"    missed: {miss}")
                    for d in row["dropped"]:
                        print(f"    dropped ({d['reason']} {d['ref']}): {d['text']}")
                    for d in row["ignored"]:
                        print(f"    drop ignored ({d['reason']} {d['ref']}: {d['why']}): {d.get('text', '')}")
                    for d in row["reworded"]:
                        print(f"    reworded: {d['from']} -> {d['text']}")
    finally:
        shutil.rmtree(root, ignore_errors=True)
    if args.out:
        args.out.write_text(json.dumps(out, indent=2))
    return out


if __name__ == "__main__":
    main()
