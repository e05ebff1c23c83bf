"""Numbers from blind readers' labels (data/judging/blind/, made with tools/blind_packet.py; ../shared/blind-reading.md).

    python benchmarks/blind.py answers --labels L.yaml [L2.yaml] --key K.yaml [--out R.json]
    python benchmarks/blind.py pairs   --labels L.yaml --key K.yaml
    python benchmarks/blind.py who     --labels L.yaml --key K.yaml [--levels random_profiles/]

``answers``: fits, meaning (+1 where the words can be read otherwise: a sarcastic turn or one with misreading
keywords in its gold), emotion and facts per scenario and robot, with Wilson intervals; with two label files, the
readers' Cohen's kappa; and the rule judge's kappa against the (first) reader on each outcome, from the judgement
the run recorded for that turn. ``pairs``: how often our answer serves the person better or as well as the paper's
own answer, and which sounds more like the named personality. ``who``: naming accuracy and, per trait, Spearman's
rho between the reader's 1-7 ratings and the set levels (per answer, and per personality on its mean rating).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from robochar.experiments import load_scenario_file  # noqa: E402
from robochar.experiments.judging.agreement_stats import AgreementConfig, agreement, wilson  # noqa: E402
from robochar.personality import TRAITS, load_personality  # noqa: E402

KINDS = ("answers", "pairs", "who")


def _load(path) -> dict:
    return yaml.safe_load(Path(path).read_text())


def _labels(path) -> dict:
    return {x["id"]: x for x in _load(path)["labels"]}


def _run_dir(name: str, runs: list[str]) -> Path:
    for r in runs:
        p = Path(r)
        if p.name == name:
            return p
        if (p / name).is_dir():
            return p / name
    raise FileNotFoundError(f"run {name!r} not under {runs}")


def _rows(run: Path) -> dict:
    rows = [json.loads(x) for x in (run / "trace.jsonl").read_text().splitlines() if x.strip()]
    return {r["scenario_id"]: r for r in rows}


def _share(values: list[bool]) -> dict:
    return wilson(int(sum(values)), len(values))


def _fmt(w: dict) -> str:
    if w["value"] is None:
        return "n/a (n=0)"
    return f"{w['value']:.2f} [{w['low']:.2f}, {w['high']:.2f}] (n={w['n']})"


def answers(labels: list[dict], key: dict) -> dict:
    first = labels[0]
    ids = sorted(first)
    scen, stories = {}, {}
    rows = {}
    for i in ids:
        k = key["key"][i]
        run = _run_dir(k["run"], key["runs"])
        rows[i] = _rows(run)[k["scenario"]]
        cfg = json.loads((run / "config.json").read_text())
        if cfg["scenario_file"] not in stories:
            stories[cfg["scenario_file"]] = load_scenario_file(ROOT / cfg["scenario_file"])
        scen[i] = stories[cfg["scenario_file"]].get(k["scenario"])
    out: dict = {"n": len(ids)}
    groups = {"all": ids}
    for i in ids:
        groups.setdefault(f"scenario {key['key'][i]['scenario']}", []).append(i)
        groups.setdefault(f"robot {key['key'][i]['robot']}", []).append(i)
        if "+" not in key["key"][i]["robot"]:  # the full robots (no ablation)
            groups.setdefault("full robots", []).append(i)
            groups.setdefault(f"full robots, scenario {key['key'][i]['scenario']}", []).append(i)
    differs = [i for i in ids if scen[i].gold.sarcasm or scen[i].gold.misreading_keywords]
    groups["where the meaning differs from the words"] = differs
    out["shares"] = {g: {"fits": _share([first[i]["fits"] == 1 for i in members]),
                         "meaning_shown": _share([first[i]["meaning"] == 1 for i in members]),
                         "misread": _share([first[i]["meaning"] == -1 for i in members]),
                         "emotion": _share([first[i]["emotion"] == 1 for i in members])}
                     for g, members in groups.items()}
    cfg = AgreementConfig()
    if len(labels) > 1:
        second = labels[1]
        both = [i for i in ids if i in second]
        out["readers"] = {o: agreement([(n, first[i][o], second[i][o]) for n, i in enumerate(both)], len(both),
                                       classes, cfg)
                          for o, classes in (("fits", (0, 1)), ("meaning", (-1, 0, 1)), ("emotion", (0, 1)))}
        out["readers"]["facts"] = agreement(_fact_pairs(both, scen, first, second), len(both), (0, 1), cfg)
    judged = {}
    for n, i in enumerate(ids):
        o = (rows[i].get("judgement") or {}).get("outcome")
        if o is not None:
            judged[i] = (n, o)
    out["judge"] = {
        "fits": agreement([(n, first[i]["fits"], int(bool(o["fits"]))) for i, (n, o) in judged.items()], len(ids),
                          (0, 1), cfg),
        "meaning": agreement([(n, first[i]["meaning"], -1 if o["misread_hits"] else int(bool(o["meaning_shown"])))
                              for i, (n, o) in judged.items()], len(ids), (-1, 0, 1), cfg),
        "emotion": agreement([(n, first[i]["emotion"], int(bool(o["emotion_acknowledged"])))
                              for i, (n, o) in judged.items()], len(ids), (0, 1), cfg),
        "facts": agreement([(n, int(" ".join(f.lower().split()) in _said(first[i]["facts"])), int(bool(v)))
                            for i, (n, o) in judged.items() for f, v in (o.get("facts_used") or {}).items()],
                           len(ids), (0, 1), cfg)}
    return out


def _said(facts) -> set:
    return {" ".join(str(f).lower().split()) for f in facts or []}


def _fact_pairs(ids, scen, first, second):
    out = []
    for n, i in enumerate(ids):
        for f in scen[i].gold.needed_facts:
            t = " ".join(f.fact.lower().split())
            out.append((n, int(t in _said(first[i]["facts"])), int(t in _said(second[i]["facts"]))))
    return out


def pairs(labels: list[dict], key: dict) -> dict:
    lab = labels[0]
    better, char = {"ours": 0, "paper": 0, "tie": 0}, {"ours": 0, "paper": 0, "tie": 0}
    by_robot: dict = {}
    for i, x in lab.items():
        k = key["key"][i]

        def side(v):
            v = str(v).strip().upper()
            return "tie" if v == "TIE" else k[v]
        b, c = side(x["better"]), side(x["character"])
        better[b] += 1
        char[c] += 1
        by_robot.setdefault(k["robot"], {"ours": 0, "paper": 0, "tie": 0})[b] += 1
    n = sum(better.values())
    return {"n": n, "serves_better": better, "more_in_character": char, "by_robot": by_robot,
            "ours_better_or_tied": wilson(better["ours"] + better["tie"], n)}


def _ranks(x) -> np.ndarray:
    """Ranks with ties averaged (1-based)."""
    x = np.asarray(x, dtype=float)
    order = np.argsort(x, kind="mergesort")
    ranks = np.empty(len(x))
    ranks[order] = np.arange(1, len(x) + 1)
    for v in np.unique(x):
        ranks[x == v] = ranks[x == v].mean()
    return ranks


def spearman(a, b, n_boot: int = 2000, seed: int = 0) -> dict:
    """Spearman's rho (Pearson's r of the ranks) with a bootstrap 95 % interval over the pairs."""
    a, b = np.asarray(a, float), np.asarray(b, float)

    def rho(x, y):
        rx, ry = _ranks(x), _ranks(y)
        if rx.std() == 0 or ry.std() == 0:
            return float("nan")
        return float(np.corrcoef(rx, ry)[0, 1])
    value = rho(a, b)
    rng = np.random.default_rng(seed)
    boot = [rho(a[i], b[i]) for i in (rng.integers(0, len(a), len(a)) for _ in range(n_boot))]
    boot = [v for v in boot if np.isfinite(v)]
    low, high = (np.percentile(boot, [2.5, 97.5]) if boot else (np.nan, np.nan))
    return {"rho": value, "low": float(low), "high": float(high), "n": len(a)}


def _levels(robot: str, folder: Path | None) -> dict:
    name = robot.split("+")[0]
    if folder is not None and (folder / f"{name}.yaml").is_file():
        return load_personality(str(folder / f"{name}.yaml")).traits.as_unit()
    return load_personality(name).traits.as_unit()


def who(labels: list[dict], key: dict, folder: Path | None) -> dict:
    lab = labels[0]
    robots = {i: key["key"][i]["robot"] for i in lab}
    named = [str(x.get("robot", "")).lower() == robots[i].split("+")[0] for i, x in lab.items() if "robot" in x]
    out = {"n": len(lab), "named": _share(named) if named else None, "spearman": {}, "spearman_per_personality": {}}
    for t in TRAITS:
        r = [float(lab[i][t]) for i in lab]
        s = [_levels(robots[i], folder)[t] for i in lab]
        out["spearman"][t] = spearman(r, s)
        per = {}
        for i in lab:
            per.setdefault(robots[i], []).append(float(lab[i][t]))
        names = sorted(per)
        out["spearman_per_personality"][t] = spearman([np.mean(per[n]) for n in names],
                                                      [_levels(n, folder)[t] for n in names])
    return out


def report(kind: str, res: dict) -> list[str]:
    lines = [f"{kind}: n={res['n']}"]
    if kind == "answers":
        for g, v in res["shares"].items():
            lines.append(f"  {g}: fits {_fmt(v['fits'])}; meaning shown {_fmt(v['meaning_shown'])}; misread "
                         f"{_fmt(v['misread'])}; emotion {_fmt(v['emotion'])}")
        for who_, block in (("readers", res.get("readers")), ("judge vs reader 1", res["judge"])):
            if block:
                lines.append(f"  {who_}: " + "; ".join(
                    f"{o} kappa {v['kappa']['value'] if v['kappa']['value'] is None else round(v['kappa']['value'], 2)}"
                    f" [{_r(v['kappa']['low'])}, {_r(v['kappa']['high'])}] (n={v['n']})" for o, v in block.items()))
    elif kind == "pairs":
        lines.append(f"  serves the person better: {res['serves_better']}; ours better or tied "
                     f"{_fmt(res['ours_better_or_tied'])}")
        lines.append(f"  more like the named personality: {res['more_in_character']}")
        lines.append(f"  by robot: {res['by_robot']}")
    else:
        if res["named"]:
            lines.append(f"  named the personality: {_fmt(res['named'])}")
        for t in TRAITS:
            a, b = res["spearman"][t], res["spearman_per_personality"][t]
            lines.append(f"  {t}: rho per answer {a['rho']:.2f} [{a['low']:.2f}, {a['high']:.2f}] (n={a['n']}); "
                         f"per personality {b['rho']:.2f} [{b['low']:.2f}, {b['high']:.2f}] (n={b['n']})")
    return lines


def _r(x):
    return "n/a" if x is None else f"{x:.2f}"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("kind", help=f"one of {', '.join(KINDS)}")
    p.add_argument("--labels", nargs="+", required=True, help="the reader's labels (answers: a second reader's too)")
    p.add_argument("--key", required=True, help="the packet's key (tools/blind_packet.py)")
    p.add_argument("--levels", default=None, help="folder of profile files for robots not in data/personalities")
    p.add_argument("--out", default=None, help="write the numbers as JSON")
    a = p.parse_args(argv)
    if a.kind not in KINDS:
        p.error(f"kind must be one of {', '.join(KINDS)}; got {a.kind!r}")
    labels = [_labels(f) for f in a.labels]
    key = _load(a.key)
    res = {"answers": lambda: answers(labels, key), "pairs": lambda: pairs(labels, key),
           "who": lambda: who(labels, key, Path(a.levels) if a.levels else None)}[a.kind]()
    print("\n".join(report(a.kind, res)))
    if a.out:
        Path(a.out).write_text(json.dumps(res, indent=1, sort_keys=True) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
