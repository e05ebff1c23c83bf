"""How well a judge agrees with the hand labels of ``data/judging/`` (rubric and format: docs/judging.md).

:func:`load_answers` reads and validates the labelled answers, :func:`evaluate` runs any judge (an object with
``judge_answer(scenario, sfile, turn)``: the rule judge's function wrapped by :class:`FunctionJudge`, or
:class:`~robochar.experiments.judging.llm_judge.LLMJudge`) on them and measures agreement per outcome: Cohen's kappa with a
seeded bootstrap interval over answers, accuracy with a Wilson interval, for meaning also the precision of
``shown`` and the recall of ``misread``, the share of generic-sympathy answers credited with meaning ``shown``, and
confusion counts per category. An outcome whose kappa is below :data:`KAPPA_BAR` is ``measured: False``: not
measured by this judge. :func:`report_markdown` renders one table per outcome (several judges side by side).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any, Callable

from robochar import DATA_DIR
from robochar.util import yamlio
from robochar.experiments.judging.agreement_stats import KAPPA_BAR, AgreementConfig, agreement, cohen_kappa, wilson
from robochar.experiments.judging.judge import MEANINGS, RobotTurn
from robochar.experiments.world.scenarios import load_scenario_file, normalise_text

__all__ = ["CATEGORIES", "KAPPA_BAR", "SOURCES", "AgreementConfig", "FunctionJudge", "LabelledAnswer", "Labels",
           "cohen_kappa", "evaluate", "load_answers", "report_markdown", "wilson"]

SOURCES = ("recorded", "structure_only", "written")
#: Categories of ``written`` answers (docs/judging.md).
CATEGORIES = ("right_other_words", "generic_sympathy", "off_topic", "affect_follows_literal", "literal_reading",
              "pipeline_copy", "speaking_as_person", "negated_keyword", "right_fact", "wrong_fact")
OUTCOMES = ("meaning", "emotion", "facts", "fits")
_FIELDS = ("id", "file", "scenario", "source", "category", "speech", "action", "labels", "note")


@dataclass(frozen=True)
class Labels:
    """The four hand labels of one answer (``facts``: needed fact text of the scenario -> used)."""

    meaning: str
    emotion_acknowledged: bool
    facts: dict[str, bool]
    fits: bool


@dataclass(frozen=True)
class LabelledAnswer:
    """One labelled robot answer of the answer set."""

    id: str
    file: str
    scenario: str
    source: str
    category: str
    speech: str
    action: str
    args: dict[str, Any]
    labels: Labels
    note: str = ""
    part: str = ""

    def turn(self) -> RobotTurn:
        """The answer as a robot turn: speech, action and arguments (speech provenance ``llm``), nothing internal."""
        return RobotTurn(speech=self.speech, action=self.action, action_args=dict(self.args),
                         provenance={"speech": "llm", "thought": "none", "intended_meaning": "none"})


_scenario_file = lru_cache(maxsize=32)(load_scenario_file)


def _need(cond: bool, where: str, msg: str) -> None:
    if not cond:
        raise ValueError(f"{where}: {msg}")


def _answer(raw: Any, where: str, part: str, scenarios_dir: Path, default_file: str | None) -> LabelledAnswer:
    _need(isinstance(raw, dict), where, f"an answer must be a mapping with fields {', '.join(_FIELDS)}")
    where = f"{where} (id {raw.get('id')!r})"
    for key in ("id", "scenario", "speech", "action", "labels"):
        _need(key in raw, where, f"field {key!r}: missing required field; fields: {', '.join(_FIELDS)}")
    name = str(raw.get("file") or default_file or "").removesuffix(".yaml")
    known = sorted(p.stem for p in scenarios_dir.glob("*.yaml"))
    _need(name in known, where, f"field 'file': {name!r} unknown; allowed: {', '.join(known)}")
    _need(default_file is None or name == default_file, where, f"field 'file': {name!r} in folder {default_file!r}")
    sfile = _scenario_file(str(scenarios_dir / f"{name}.yaml"))
    sid = str(raw["scenario"])
    _need(sid in sfile.ids, where, f"field 'scenario': {sid!r} not in {name}; allowed: {', '.join(sfile.ids)}")
    source, category = raw.get("source", "written"), str(raw.get("category") or "")
    _need(source in SOURCES, where, f"field 'source': {source!r} unknown; allowed: {', '.join(SOURCES)}")
    _need(source != "written" or category in CATEGORIES, where,
          f"field 'category': {category!r} unknown for a written answer; allowed: {', '.join(CATEGORIES)}")
    action, labels = raw["action"], raw["labels"]
    _need(isinstance(action, dict) and isinstance(action.get("name"), str) and isinstance(action.get("args", {}), dict),
          where, "field 'action': must be a mapping with 'name' (text) and 'args' (mapping)")
    _need(isinstance(labels, dict), where, "field 'labels': a mapping of meaning, emotion_acknowledged, facts, fits")
    _need(labels.get("meaning") in MEANINGS, where,
          f"field 'labels.meaning': {labels.get('meaning')!r} unknown; allowed: {', '.join(MEANINGS)}")
    for key in ("emotion_acknowledged", "fits"):
        _need(isinstance(labels.get(key), bool), where,
              f"field 'labels.{key}': {labels.get(key)!r}; allowed: true, false")
    gold = [f.fact for f in sfile.get(sid).gold.needed_facts]
    given = labels.get("facts") or {}
    _need(isinstance(given, dict), where, "field 'labels.facts': must be a mapping of fact text -> true/false")
    by_text = {normalise_text(str(k)): v for k, v in given.items()}
    missing = [f for f in gold if normalise_text(f) not in by_text]
    unknown = sorted(set(by_text) - {normalise_text(f) for f in gold})
    _need(not missing and not unknown, where, f"field 'labels.facts': missing {missing}, unknown {unknown}; "
                                              f"allowed keys (scenario {sid}): {gold}")
    facts = {f: by_text[normalise_text(f)] for f in gold}
    bad = [f for f, v in facts.items() if not isinstance(v, bool)]
    _need(not bad, where, f"field 'labels.facts': values must be true or false, not for {bad}")
    return LabelledAnswer(id=str(raw["id"]), file=name, scenario=sid, source=source, category=category,
                          speech=str(raw["speech"] or ""), action=action["name"], args=dict(action.get("args") or {}),
                          labels=Labels(labels["meaning"], labels["emotion_acknowledged"], facts, labels["fits"]),
                          note=str(raw.get("note") or ""), part=part)


def load_answers(parts: tuple[str, ...] = ("dev",), root: Path = DATA_DIR / "judging",
                 scenarios_dir: Path = DATA_DIR / "scenarios") -> list[LabelledAnswer]:
    """Load and validate the labelled answers of ``root/<part>.yaml`` and ``root/<file>/<part>.yaml``.

    A file holds a list of answers or a mapping with ``answers: [...]``; in ``root/<file>/`` an answer's ``file``
    may be left out (it is the folder's name).

    Args:
        parts: Which parts (``dev``, ``test``).
        root: The answer set's folder.
        scenarios_dir: Where the scenario files named by ``file`` are.

    Returns:
        The answers in file order.

    Raises:
        FileNotFoundError: A part has no file.
        ValueError: An invalid answer (missing field, unknown meaning, source, category, file or scenario id, fact
            keys that are not the scenario's needed facts, a duplicate id); the message names the file, the answer,
            the field and the allowed values.
    """
    root, scenarios_dir = Path(root), Path(scenarios_dir)
    out: list[LabelledAnswer] = []
    for part in parts:
        paths = [p for p in [root / f"{part}.yaml", *sorted(root.glob(f"*/{part}.yaml"))] if p.is_file()]
        if not paths:
            raise FileNotFoundError(f"no labelled answers for part {part!r}: neither {root / (part + '.yaml')} nor "
                                    f"{root}/<file>/{part}.yaml exists")
        for path in paths:
            data = yamlio.safe_load(path.read_text(encoding="utf-8"))
            items = data.get("answers") if isinstance(data, dict) else data
            _need(isinstance(items, list), str(path), "must be a list of answers (or a mapping with 'answers')")
            folder = path.parent.name if path.parent != root else None
            out += [_answer(raw, f"{path}: answer #{i + 1}", part, scenarios_dir, folder)
                    for i, raw in enumerate(items)]
    ids = [a.id for a in out]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    _need(not dup, str(root), f"field 'id': duplicate ids {dup}")
    return out


class FunctionJudge:
    """A judge function (``judge_answer(scenario, sfile, turn, embedder)``) as a judge object."""

    def __init__(self, fn: Callable, name: str = "rule", **kwargs: Any) -> None:
        self.fn, self.name, self.kwargs = fn, name, kwargs

    def judge_answer(self, scenario, sfile, turn):
        return self.fn(scenario, sfile, turn, **self.kwargs)


def evaluate(judge: Any, answers: list[LabelledAnswer], config: AgreementConfig = AgreementConfig(),
             scenarios_dir: Path = DATA_DIR / "scenarios", on_error: str = "raise") -> dict[str, Any]:
    """Run ``judge`` on ``answers`` and measure its agreement with the labels.

    Args:
        judge: Any object with ``judge_answer(scenario, sfile, turn)`` returning an ``AnswerVerdict``.
        answers: From :func:`load_answers`.
        config: Bootstrap and bar settings.
        scenarios_dir: Where the answers' scenario files are.
        on_error: ``raise`` a judge's exception, or ``skip`` the answer (listed under ``failed``).

    Returns:
        A plain dict: ``judge``, ``n_answers``, ``outcomes`` (per outcome ``n``, ``kappa`` {value, low, high},
        ``accuracy`` {value, low, high, n}, ``measured``; meaning also ``shown_precision``, ``misread_recall``,
        ``confusion`` {label: {judged: count}}), ``generic_sympathy_shown``, ``categories`` {category: {n, meaning
        confusion, agreement counts}}, ``failed`` [{id, error}], ``verdicts``.
    """
    if on_error not in ("raise", "skip"):
        raise ValueError(f"on_error {on_error!r} unknown; allowed: raise, skip")
    done, failed = [], []
    for a in answers:
        sfile = _scenario_file(str(Path(scenarios_dir) / f"{a.file}.yaml"))
        try:
            done.append((a, judge.judge_answer(sfile.get(a.scenario), sfile, a.turn())))
        except Exception as err:  # noqa: BLE001 - "skip" reports it
            if on_error == "raise":
                raise
            failed.append({"id": a.id, "error": f"{type(err).__name__}: {err}"[:500]})
    for a, v in done:
        _need(v.meaning in MEANINGS, f"judge verdict on {a.id!r}", f"field 'meaning': {v.meaning!r} unknown; "
                                                                  f"allowed: {', '.join(MEANINGS)}")
    n = len(done)
    rows = {"meaning": [(i, a.labels.meaning, v.meaning) for i, (a, v) in enumerate(done)],
            "emotion": [(i, a.labels.emotion_acknowledged, bool(v.emotion_acknowledged))
                        for i, (a, v) in enumerate(done)],
            "facts": [(i, used, bool(v.facts.get(f, False))) for i, (a, v) in enumerate(done)
                      for f, used in a.labels.facts.items()],
            "fits": [(i, a.labels.fits, bool(v.fits)) for i, (a, v) in enumerate(done)]}
    outcomes = {name: agreement(rows[name], n, MEANINGS if name == "meaning" else (False, True), config)
                for name in OUTCOMES}
    meaning = outcomes["meaning"]
    meaning["confusion"] = {lab: {j: sum(r[1] == lab and r[2] == j for r in rows["meaning"]) for j in MEANINGS}
                            for lab in MEANINGS}
    said_shown = [r for r in rows["meaning"] if r[2] == "shown"]
    is_misread = [r for r in rows["meaning"] if r[1] == "misread"]
    meaning["shown_precision"] = wilson(sum(r[1] == "shown" for r in said_shown), len(said_shown))
    meaning["misread_recall"] = wilson(sum(r[2] == "misread" for r in is_misread), len(is_misread))
    generic = [v for a, v in done if a.category == "generic_sympathy"]
    categories: dict[str, dict[str, Any]] = {}
    for i, (a, v) in enumerate(done):
        c = categories.setdefault(a.category or a.source, {"n": 0, "meaning": {}})
        c["n"] += 1
        c["meaning"].setdefault(a.labels.meaning, {}).setdefault(v.meaning, 0)
        c["meaning"][a.labels.meaning][v.meaning] += 1
        for name in OUTCOMES[1:]:
            mine = [r for r in rows[name] if r[0] == i]
            c[f"{name}_n"] = c.get(f"{name}_n", 0) + len(mine)
            c[f"{name}_agree"] = c.get(f"{name}_agree", 0) + sum(r[1] == r[2] for r in mine)
    return {"judge": getattr(judge, "name", type(judge).__name__), "n_answers": n, "kappa_bar": config.kappa_bar,
            "bootstrap": {"n": config.n_boot, "seed": config.seed, "level": 0.95}, "outcomes": outcomes,
            "generic_sympathy_shown": wilson(sum(v.meaning == "shown" for v in generic), len(generic)),
            "categories": categories, "failed": failed,
            "verdicts": [{"id": a.id, "meaning": v.meaning, "emotion": bool(v.emotion_acknowledged),
                          "facts": dict(v.facts), "fits": bool(v.fits)} for a, v in done]}


def _cell(stat: dict[str, Any]) -> str:
    if stat.get("value") is None:
        return "-"
    n = f" (n={stat['n']})" if "n" in stat else ""
    return f"{stat['value']:.2f} [{stat['low']:.2f}, {stat['high']:.2f}]{n}" if stat["low"] is not None \
        else f"{stat['value']:.2f}{n}"


def report_markdown(result: dict[str, Any] | list[dict[str, Any]]) -> str:
    """One Markdown table per outcome (rows: statistics with 95 % intervals and n; columns: the judges)."""
    results = result if isinstance(result, list) else [result]
    head = "| statistic | " + " | ".join(r["judge"] for r in results) + " |\n|---|" + "---|" * len(results)
    lines = [f"Agreement with the hand labels; 95 % intervals; kappa bar {results[0]['kappa_bar']}.", ""]
    for name in OUTCOMES:
        stats = [("kappa", "kappa"), ("accuracy", "accuracy")] + (
            [("precision of shown", "shown_precision"), ("recall of misread", "misread_recall")]
            if name == "meaning" else [])
        lines += [f"### {name}", "", head]
        lines.append("| n | " + " | ".join(str(r["outcomes"][name]["n"]) for r in results) + " |")
        for label, key in stats:
            lines.append(f"| {label} | " + " | ".join(_cell(r["outcomes"][name][key]) for r in results) + " |")
        lines.append("| measured | " + " | ".join("yes" if r["outcomes"][name]["measured"]
                                                 else "no: not measured by this judge" for r in results) + " |")
        lines.append("")
    lines += ["### generic sympathy credited with meaning shown", "", head,
              "| share | " + " | ".join(_cell(r["generic_sympathy_shown"]) for r in results) + " |", ""]
    return "\n".join(lines)


#: The agreement the outcome metrics rest on: the current rule judge scored once on the part it was not designed on
#: (``python benchmarks/judge.py --part test2 --out data/judging/agreement/rule_v2_test2.json``; docs/judging.md).
CURRENT_AGREEMENT = DATA_DIR / "judging" / "agreement" / "rule_v2_test2.json"


def committed_agreement(path: Path = CURRENT_AGREEMENT, judge: str = "rule") -> dict[str, dict[str, Any]]:
    """``{outcome: {"kappa": {"mean", "lo", "hi", "n"}, "measured": bool}}`` of ``judge`` in a saved benchmark result
    (the form :func:`robochar.experiments.results.claims.claims_markdown` shows beside each claim).

    Raises:
        FileNotFoundError: No saved result at ``path``.
        ValueError: The file holds no result of ``judge`` (names the judges it holds).
    """
    import json

    saved = json.loads(Path(path).read_text(encoding="utf-8"))
    results = saved.get("results") or []
    mine = next((r for r in results if r.get("judge") == judge), None)
    if mine is None:
        raise ValueError(f"{path}: no result of judge {judge!r}; judges: {[r.get('judge') for r in results]}")
    out = {}
    for name, o in mine["outcomes"].items():
        k = o["kappa"]
        out[name] = {"kappa": {"mean": k["value"], "lo": k["low"], "hi": k["high"], "n": o["n"]},
                     "measured": bool(o["measured"]), "part": saved.get("part")}
    return out
