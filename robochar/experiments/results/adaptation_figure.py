"""Learning curves of the adaptation experiment, from run folders only (``adaptation.jsonl`` and ``metrics.json``).

:func:`adaptation_frame` reads every finished adaptation run under a folder into one row per run x day;
:func:`curves` gives, per person x robot x day, the mean over seeds with a 95 % interval (Student t over the seeds'
values; a single seed has no interval); :func:`goals` checks the issue's goals (docs/adaptation.md) on the
finished runs and says what it could not check; :func:`adaptation_figure` draws ``fig_adaptation.{png,pdf}``.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path
from typing import Any

from robochar.experiments.running import runfolder as rf

ROBOT_ORDER = ("full", "no_memory", "no_reflection", "random")
COLOURS = {"full": "#1b7837", "no_memory": "#c51b7d", "no_reflection": "#2166ac", "random": "#7f7f7f"}
STYLES = {"full": "-", "no_memory": "-", "no_reflection": "--", "random": ":"}
WEEK = 7
#: The first days a learning curve is read from (issue 38: learning happens inside the first week).
FIRST_DAYS = 3


def adaptation_runs(runs_dir: str | Path) -> list[dict[str, Any]]:
    """Every finished adaptation run folder under ``runs_dir``: ``{"dir", "config", "days", "summary"}``."""
    root = Path(runs_dir)
    out = []
    for d in sorted(root.iterdir()) if root.is_dir() else []:
        if not (d.is_dir() and rf.is_finished(d) and (d / "adaptation.jsonl").is_file()):
            continue
        cfg = json.loads((d / rf.CONFIG_FILE).read_text(encoding="utf-8"))
        if cfg.get("experiment") != "adaptation":
            continue
        out.append({"dir": d, "config": cfg, "days": rf.read_jsonl(d / "adaptation.jsonl"),
                    "summary": json.loads((d / rf.METRICS_FILE).read_text(encoding="utf-8"))["summary"]})
    return out


def adaptation_frame(runs: list[dict[str, Any]]):
    """One row per run x day: person, robot, backend, seed, day, helpful_share (that day), helpful_week (the
    trailing 7 days' turns pooled), belief_precision, change_followed, llm_seconds."""
    import pandas as pd

    rows = []
    for r in runs:
        for i, d in enumerate(r["days"]):
            week = r["days"][max(0, i - WEEK + 1):i + 1]  # the trailing week, turns pooled
            rows.append({"person": d["person"], "robot": d["robot"], "backend": d["backend"], "seed": d["seed"],
                         "day": d["day"], "helpful_share": d["helpful_share"],
                         "helpful_week": sum(x["helpful"] for x in week) / sum(x["turns"] for x in week),
                         "belief_precision": d["beliefs"]["precision"],
                         "change_followed": None if d["change"] is None else float(d["change"]["followed"]),
                         "llm_seconds": d["llm_seconds"]})
    return pd.DataFrame(rows)


#: two-sided 95 % quantiles of Student's t for 1..30 degrees of freedom (then the normal's 1.96)
_T975 = (12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145, 2.131,
         2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042)


def t975(df: int) -> float:
    return _T975[df - 1] if 1 <= df <= len(_T975) else 1.96


def t_interval(values: list[float], bounds: tuple[float, float] = (0.0, 1.0)
               ) -> tuple[float | None, float | None, float | None]:
    """(mean, low, high): mean over seeds with a 95 % Student-t interval (None bounds for fewer than two values),
    clipped to ``bounds``, the range the value can take (every value here is a share or a precision: [0, 1]; with
    two or three seeds the t interval can reach far beyond it)."""
    vals = [float(v) for v in values if v is not None and not (isinstance(v, float) and math.isnan(v))]
    if not vals:
        return None, None, None
    mean = sum(vals) / len(vals)
    if len(vals) < 2:
        return mean, None, None
    sd = math.sqrt(sum((v - mean) ** 2 for v in vals) / (len(vals) - 1))
    half = t975(len(vals) - 1) * sd / math.sqrt(len(vals))
    return mean, max(bounds[0], mean - half), min(bounds[1], mean + half)


def curves(frame, metric: str = "helpful_share"):
    """Mean and 95 % interval over seeds per person x robot x day."""
    import pandas as pd

    rows = []
    for (person, robot, day), g in frame.groupby(["person", "robot", "day"]):
        m, lo, hi = t_interval(list(g[metric]))
        rows.append({"person": person, "robot": robot, "day": day, "mean": m, "low": lo, "high": hi,
                     "n": int(g[metric].notna().sum())})
    return pd.DataFrame(rows)


def _week_share(run: dict[str, Any], first: bool) -> float | None:
    days = run["days"][:WEEK] if first else run["days"][-WEEK:]
    n = sum(d["turns"] for d in days)
    return sum(d["helpful"] for d in days) / n if n else None


def _first_days_share(run: dict[str, Any], days: int = FIRST_DAYS) -> float | None:
    """The helpful share of the run's first ``days`` days (turns pooled): where learning starts."""
    n = sum(d["turns"] for d in run["days"][:days])
    return sum(d["helpful"] for d in run["days"][:days]) / n if n else None


def _week_state_better(run: dict[str, Any], first: bool) -> float | None:
    """The week's share of turns after which her hidden valence went up (no one in the room sees it)."""
    days = run["days"][:WEEK] if first else run["days"][-WEEK:]
    n = sum(d["turns"] for d in days)
    return sum(d.get("state_better", 0) for d in days) / n if n else None


def goals(runs: list[dict[str, Any]]) -> dict[str, Any]:
    """The issue's goals per person, on the finished runs (each value with its 95 % interval over seeds):

    - the full robot's last-week helpful share >= its first week's + 0.25, and >= its first three days' + 0.25
      (``FIRST_DAYS``: learning happens inside the first week), and above no_memory's with non-overlapping
      intervals;
    - learned-fact precision >= 0.8 (facts learned by reflection that are checkable against her profile);
    - the changed preference followed within 5 days of the change (every seed).
    """
    out: dict[str, Any] = {}
    for person in sorted({r["config"]["person_id"] for r in runs}):
        mine = [r for r in runs if r["config"]["person_id"] == person]
        full = [r for r in mine if r["config"]["robot"] == "full"]
        nomem = [r for r in mine if r["config"]["robot"] == "no_memory"]
        res: dict[str, Any] = {"seeds_full": len(full), "seeds_no_memory": len(nomem)}
        if full:
            first = t_interval([_week_share(r, True) for r in full])
            last = t_interval([_week_share(r, False) for r in full])
            res["full_first_week"], res["full_last_week"] = first, last
            res["gain_goal_met"] = last[0] is not None and first[0] is not None and last[0] >= first[0] + 0.25
            start = t_interval([_first_days_share(r) for r in full])
            res["full_first_days"] = start
            res["gain_from_day_one_goal_met"] = (last[0] is not None and start[0] is not None
                                                 and last[0] >= start[0] + 0.25)
            prec = t_interval([r["summary"]["learned_precision"] for r in full])
            res["learned_precision"] = prec
            res["precision_goal_met"] = prec[0] is not None and prec[0] >= 0.8
            lat = [r["summary"]["change_followed_after_days"] for r in full]
            res["change_followed_after_days"] = lat
            reached = all(r["summary"]["days"] >= r["summary"]["change_day"] + 5 for r in full)
            # None: the runs end before day change + 5, so the goal cannot be checked on them
            res["change_goal_met"] = all(x is not None and x <= 5 for x in lat) if reached else None
        if full and nomem:
            nm = t_interval([_week_share(r, False) for r in nomem])
            res["no_memory_last_week"] = nm
            fl = res["full_last_week"]
            # None: one seed on either side gives no interval, so non-overlap cannot be checked
            res["above_no_memory_goal_met"] = None if None in (fl[1], nm[2]) else fl[1] > nm[2]
        out[person] = res
    return out


def adaptation_figure(runs_dir: str | Path, out_dir: str | Path = "figures",
                      name: str = "fig_adaptation") -> list[Path]:
    """Draw the learning curves (helpful share over the trailing week and belief precision per day, one row per
    person, one line per robot with its 95 % interval over seeds, the day of the change marked) from the run
    folders under ``runs_dir``; writes ``<out_dir>/<name>.png`` and ``.pdf`` and returns them.

    Raises:
        FileNotFoundError: no finished adaptation run under ``runs_dir``.
    """
    import matplotlib.pyplot as plt  # the caller's backend (inline in a notebook, Agg without a display)
    from matplotlib.ticker import MaxNLocator

    from robochar.experiments.running.run import resolve_path

    runs = adaptation_runs(resolve_path(runs_dir))
    if not runs:
        raise FileNotFoundError(f"no finished adaptation runs under {resolve_path(runs_dir)}; run "
                                f"python -m robochar.experiments.adaptation first")
    frame = adaptation_frame(runs)
    people = sorted(frame["person"].unique())
    metrics = (("helpful_week", "helpful share, trailing 7 days"), ("belief_precision", "precision of live beliefs"))
    fig, axes = plt.subplots(len(people), 2, figsize=(10, 3.2 * len(people)), squeeze=False, sharex=True)
    change_day = {r["config"]["person_id"]: r["summary"]["change_day"] for r in runs}
    for i, person in enumerate(people):
        for j, (metric, label) in enumerate(metrics):
            ax = axes[i][j]
            c = curves(frame[frame["person"] == person], metric)
            for robot in [r for r in ROBOT_ORDER if r in set(c["robot"])]:
                g = c[c["robot"] == robot].sort_values("day")
                g = g[g["mean"].notna()]
                if g.empty:
                    continue
                n = int(g["n"].max())
                ax.plot(g["day"], g["mean"], marker=".", color=COLOURS[robot], label=f"{robot} (n={n})",
                        linestyle=STYLES[robot], zorder=3 if robot == "full" else 2)
                band = g[g["low"].notna()]
                if not band.empty:
                    ax.fill_between(band["day"], band["low"].clip(0, 1), band["high"].clip(0, 1),
                                    color=COLOURS[robot], alpha=0.18, linewidth=0)
            if change_day.get(person) and change_day[person] <= frame["day"].max():
                ax.axvline(change_day[person], color="k", linestyle=":", linewidth=1)
            ax.set_ylim(-0.02, 1.02)
            ax.xaxis.set_major_locator(MaxNLocator(integer=True))
            ax.set_title(f"{person}: {label}", fontsize=10)
            ax.set_xlabel("simulated day")
            if j == 0:
                ax.legend(fontsize=7, loc="upper left")
    backends = sorted(frame["backend"].unique())
    fig.suptitle(f"Adaptation over a simulated month ({', '.join(backends)}); mean over seeds, 95 % t interval; "
                 f"dotted: her preference changes", fontsize=9)
    fig.tight_layout()
    out = resolve_path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    files = []
    for ext in ("png", "pdf"):
        path = out / f"{name}.{ext}"
        fig.savefig(path, dpi=150 if ext == "png" else None)
        files.append(path)
    plt.close(fig)
    return files


def _ci(v: tuple[float | None, float | None, float | None]) -> str:
    m, lo, hi = v
    if m is None:
        return "–"
    return f"{m:.2f}" + (f" [{lo:.2f}, {hi:.2f}]" if lo is not None else "")


def results_markdown(runs: list[dict[str, Any]]) -> str:
    """The runs' results as a markdown table (one row per person x robot: seeds, the first three days', first and last
    week's helpful
    share (her reaction as the reaction reader reads it), the last week's share of turns that raised her hidden
    valence, and learned-fact precision with their 95 % t intervals over seeds, days until the change was followed per
    seed, LLM seconds per day) and the goals per person (:func:`goals`), for docs/adaptation.md."""
    lines = ["| backend | person | robot | seeds | days 1-3 helpful | first week helpful | last week helpful | last week, "
             "her valence up (hidden) | learned-fact precision | change followed after (days, per seed) | LLM s/day |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    key = lambda r: (r["config"]["backend"], r["config"]["person_id"], ROBOT_ORDER.index(r["config"]["robot"]))
    groups: dict[tuple, list] = {}
    for r in sorted(runs, key=key):
        groups.setdefault(key(r), []).append(r)
    for (backend, person, robot_i), rs in groups.items():
        s = [r["summary"] for r in rs]
        lat = ", ".join("never" if x["change_followed_after_days"] is None else str(x["change_followed_after_days"])
                        for x in s)
        llm = [x["llm_seconds_per_day"] for x in s if x["llm_seconds_per_day"] is not None]
        prec = [x["learned_precision"] for x in s if x["learned_precision"] is not None]
        llm_txt = f"{sum(llm) / len(llm):.1f}" if llm else "–"
        prec_txt = _ci(t_interval(prec)) if prec else "–"
        lines.append(f"| {backend} | {person} | {ROBOT_ORDER[robot_i]} | {len(rs)} | "
                     f"{_ci(t_interval([_first_days_share(r) for r in rs]))} | "
                     f"{_ci(t_interval([_week_share(r, True) for r in rs]))} | "
                     f"{_ci(t_interval([_week_share(r, False) for r in rs]))} | "
                     f"{_ci(t_interval([_week_state_better(r, False) for r in rs]))} | {prec_txt} | {lat} | "
                     f"{llm_txt} |")
    out = ["\n".join(lines), ""]
    for backend in sorted({r["config"]["backend"] for r in runs}):
        for person, g in goals([r for r in runs if r["config"]["backend"] == backend]).items():
            verdict = lambda k: {True: "met", False: "not met", None: "cannot tell"}[g.get(k)]
            above = verdict("above_no_memory_goal_met") if "above_no_memory_goal_met" in g else "cannot tell"
            out.append(f"- {backend}, {person}: gain >= 0.25 {verdict('gain_goal_met')} (over days 1-3: "
                       f"{verdict('gain_from_day_one_goal_met')}); above no_memory "
                       f"(non-overlapping intervals) {above}; precision >= 0.8 {verdict('precision_goal_met')}; "
                       f"change within 5 days {verdict('change_goal_met')}.")
    return "\n".join(out)


#: the generated block of docs/adaptation.md (``python -m robochar.experiments.results.adaptation_figure --write-docs``)
DOCS_BLOCK = re.compile(r"(<!-- adaptation:begin results -->\n)(.*?)(<!-- adaptation:end -->)", re.S)


def fill_docs(text: str, runs: list[dict[str, Any]]) -> str:
    """``text`` with its results block replaced by :func:`results_markdown` of ``runs``.

    Raises:
        ValueError: the text has no ``<!-- adaptation:begin results -->`` ... ``<!-- adaptation:end -->`` block.
    """
    if not DOCS_BLOCK.search(text):
        raise ValueError("no <!-- adaptation:begin results --> ... <!-- adaptation:end --> block")
    return DOCS_BLOCK.sub(lambda m: f"{m.group(1)}{results_markdown(runs)}\n{m.group(3)}", text)


def main(argv: list[str] | None = None) -> int:
    import argparse

    from robochar.experiments.running.run import resolve_path

    p = argparse.ArgumentParser(prog="python -m robochar.experiments.results.adaptation_figure",
                                description="results of the adaptation runs under --runs (every subfolder)")
    p.add_argument("--runs", default="data/adaptation/runs", help="a folder of run folders, or of such folders")
    p.add_argument("--write-docs", default=None, help="fill the results block of this markdown file")
    a = p.parse_args(argv)
    root = resolve_path(a.runs)
    runs = adaptation_runs(root) + [r for sub in sorted(root.iterdir()) if sub.is_dir()
                                    for r in adaptation_runs(sub)] if root.is_dir() else []
    if not runs:  # an empty table would overwrite the docs' results with nothing
        p.error(f"--runs: no finished adaptation run under {root} (a folder of run folders, or of such folders; "
                "python -m robochar.experiments.adaptation makes them)")
    if a.write_docs:
        path = resolve_path(a.write_docs)
        path.write_text(fill_docs(path.read_text(encoding="utf-8"), runs), encoding="utf-8")
        print(f"wrote {path}")
    else:
        print(results_markdown(runs))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
