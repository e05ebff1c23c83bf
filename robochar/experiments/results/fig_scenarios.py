"""The paper's scenario panels (Figs. 3, 4, 6 and 7) made from run folders: the whole exchange of one scenario.

One column per robot (plain robots, then ablations). Of a robot's seeds the column shows the one whose judge
outcome (``judgement.outcome.score``, :mod:`robochar.experiments.judging.judge`) is the median (the lower median, ties to the
lowest seed): its thought, action and speech, Ella's reaction (cues, words, valence and engagement before -> after),
the judge's outcome, and the other seeds' outcomes in one line. The bottom row is the paper's answer for that robot
(the scenario file's ``reference``, quoted from the paper's appendix): thought, action, speech and Ella's reaction.
Text the pipeline composed (not the LLM's words) and the LLM's text that copies the pipeline's readings are grey
italics with a tag (:data:`robochar.experiments.results.figures.NOT_OWN_MARKS`). Used by ``notebooks/11_fig_scenarios.ipynb``.
"""

from __future__ import annotations

import textwrap
from dataclasses import dataclass
from typing import Any

import matplotlib.pyplot as plt

from robochar.experiments.results.figures import COMPOSED_MARK, COPIED_MARK, NOT_OWN_MARKS, whole_words
from robochar.experiments.judging.judge import provenance_of
from robochar.experiments.results.metrics import scenario_file_of
from robochar.experiments.running.runfolder import group_runs

#: Rows of a panel: title, key.
PANEL_ROWS = (("Thought", "thought"), ("Action", "action"), ("Speech", "speech"), ("Ella's\nreaction", "reaction"),
              ("Judge's\noutcome", "judge"), ("The paper's\nanswer\n(quoted)", "paper"))
#: Action provenance -> tag after the action (the LLM named the ranker's first offer, or the pipeline chose).
ACTION_MARKS = {"first_offer": " [ranker's first offer]", "repaired": " [repaired]", "fallback": " [fallback]"}
#: A segment's style: the robot's or Ella's own (LLM) words, text marked as not the LLM's own, the paper's text.
OWN, NOT_OWN, PAPER = "own", "not_own", "paper"
STYLES = {OWN: {"color": "black", "style": "normal"}, NOT_OWN: {"color": "0.42", "style": "italic"},
          PAPER: {"color": "black", "style": "normal"}}
FONT_PT = 8
LINE_PT = 9.8  # height of one line of 8 pt DejaVu Sans (matplotlib's default line spacing)
GAP_PT = 3.0  # between two segments of a cell
PAD_PT = 5.0  # above and below a cell's text
COLUMN_IN = 3.4  # inches per robot column
WRAP = 50  # characters per line in a column


@dataclass
class Column:
    """One robot's column: its label, the shown run and trace row, and the other seeds' ``(run, row)``."""

    label: str
    run: dict[str, Any]
    row: dict[str, Any]
    others: list[tuple[dict[str, Any], dict[str, Any]]]
    n_seeds: int


def outcome_of(row: dict[str, Any]) -> dict[str, Any]:
    """The judge's observable outcome of a trace row (``judgement.outcome``; empty when not judged)."""
    return (row.get("judgement") or {}).get("outcome") or {}


def _score(row: dict[str, Any]) -> float:
    score = outcome_of(row).get("score")
    return float("-inf") if score is None else float(score)


def median_outcome_pick(played: list[tuple[dict[str, Any], dict[str, Any]]]) -> int:
    """Index into ``played`` (``(run, row)`` pairs) of the lowest seed whose judge score is the median score (the
    lower median of an even count). An unjudged row counts as the lowest score."""
    median = sorted(_score(t) for _, t in played)[(len(played) - 1) // 2]
    at_median = [i for i, (_, t) in enumerate(played) if _score(t) == median]
    return min(at_median, key=lambda i: played[i][0]["config"]["seed"])


def panel_columns(runs: list[dict[str, Any]], scenario_id: str) -> list[Column]:
    """Each robot's column for ``scenario_id``: the median-outcome seed (:func:`median_outcome_pick`) and the rest.

    Raises:
        ValueError: No run played the scenario.
    """
    cols = []
    for label, members in group_runs(runs).items():
        turns = [(r, next((t for t in r["trace"] if t["scenario_id"] == scenario_id), None)) for r in members]
        played = [(r, t) for r, t in turns if t is not None]
        if not played:
            continue
        k = median_outcome_pick(played)
        cols.append(Column(label, played[k][0], played[k][1], played[:k] + played[k + 1:], len(played)))
    if not cols:
        raise ValueError(f"no run played scenario {scenario_id!r}")
    return cols


def reference_for(run: dict[str, Any], scenario: Any) -> Any:
    """The scenario's published answer for this run's robot (``caleb+no_memory`` style), or ``None``."""
    cfg = run["config"]
    key = "+".join([cfg["robot"], *cfg.get("ablations", [])])
    return next((r for r in scenario.reference if r.robot == key), None)


def _marked(text: str, provenance: str) -> tuple[str, str]:
    mark = NOT_OWN_MARKS.get(provenance)
    return (mark + text, NOT_OWN) if mark else (text, OWN)


def outcome_words(outcome: dict[str, Any]) -> str:
    """A judge outcome in a few words: ``+0.38 fits`` / ``-0.25 no fit, misread``."""
    if not outcome:
        return "not judged"
    meaning = "misread" if outcome.get("misread_hits") else "meaning shown" if outcome.get("meaning_shown") else ""
    return ", ".join(w for w in (f"{outcome['score']:+.2f} {'fits' if outcome.get('fits') else 'no fit'}",
                                 meaning) if w)


def _valence_change(row: dict[str, Any]) -> float:
    human = row["human"]
    return human["state"]["valence"] - (human.get("before") or human["state"])["valence"]


def _judge_text(row: dict[str, Any], others: list[tuple[dict[str, Any], dict[str, Any]]]) -> list[tuple[str, str]]:
    o = outcome_of(row)
    if not o:
        return [("not judged", OWN)]
    facts = o.get("facts_used") or {}
    meaning = "misread" if o.get("misread_hits") else "shown" if o.get("meaning_shown") else "neither"
    detail = (f"meaning {meaning}; emotion named: {'yes' if o.get('emotion_acknowledged') else 'no'}; facts used "
              f"{sum(facts.values())}/{len(facts)}; action fit {o.get('action_fit', 0):.1f}")
    share = (row.get("judgement") or {}).get("llm_written") or {}
    out = [(f"score {o['score']:+.2f}, {'fits' if o.get('fits') else 'does not fit'}", OWN), (detail, OWN)]
    if share:
        out.append((f"LLM-written share: {outcome_words(share)}", OWN))
    if others:
        out.append(("other seeds: " + "; ".join(
            f"s{r['config']['seed']} {outcome_words(outcome_of(t))}, valence {_valence_change(t):+.2f}"
            for r, t in others), OWN))
    return out


def _paper_text(ref: Any) -> list[tuple[str, str]]:
    if ref is None:
        return [("(no published answer)", PAPER)]
    args = ", ".join(f"{k}={v}" for k, v in ref.action.args.items())
    action = f"{ref.action_text} " if ref.action_text else ""
    return [(f"Thought: {ref.thought}", PAPER), (f"Action: {action}[{ref.action.name}({args})]", PAPER),
            (f"Speech: \u201c{ref.speech}\u201d", PAPER),
            (f"Ella: [{ref.reaction_cues}] \u201c{ref.reaction}\u201d (mood {ref.direction})", PAPER)]


def cell_segments(col: Column, ref: Any = None) -> dict[str, list[tuple[str, str]]]:
    """Each row's text of a column as ``(text, style)`` segments (style :data:`OWN`, :data:`NOT_OWN` or
    :data:`PAPER`); a text that is not the LLM's own starts with its mark."""
    row = col.row
    step, human = row["step"], row["human"]
    prov = provenance_of(step)
    action = step.get("action") or {}
    args = ", ".join(f"{k}={v}" for k, v in (action.get("args") or {}).items())
    arm = row.get("arm")
    arm_note = "" if arm is None else (" [arm: ok]" if arm.get("success") else f" [arm failed: {arm.get('reason')}]")
    action_mark = ACTION_MARKS.get(str((step.get("provenance") or {}).get("action")), "")
    before, st = human.get("before") or human["state"], human["state"]
    words = f"\u201c{human.get('utterance') or ''}\u201d"
    said = (COMPOSED_MARK + words, NOT_OWN) if human.get("utterance_provenance") == "composed" else (words, OWN)
    return {"thought": [_marked(whole_words(step.get("thought") or ""), prov["thought"])],
            "action": [(f"{action.get('name', '')}({args}){arm_note}{action_mark}", OWN)],
            "speech": [_marked(f"\u201c{whole_words(step.get('speech') or '')}\u201d", prov["speech"])],
            "reaction": [(f"[{human['cues']}]", OWN), said,
                         (f"valence {before['valence']:+.2f} \u2192 {st['valence']:+.2f} ({_valence_change(row):+.2f})"
                          f"; engagement {before.get('engagement', st['engagement']):.2f} \u2192 "
                          f"{st['engagement']:.2f}", OWN)],
            "judge": _judge_text(row, col.others),
            "paper": _paper_text(ref)}


def _wrap(text: str, width: int) -> str:
    return "\n".join(textwrap.fill(par, width, break_long_words=False, break_on_hyphens=False)
                     for par in text.split("\n"))


def _height_pt(segments: list[tuple[str, str]]) -> float:
    lines = [s.count("\n") + 1 for s, _ in segments]
    return 2 * PAD_PT + LINE_PT * sum(lines) + GAP_PT * (len(lines) - 1)


def scenario_panel(runs: list[dict[str, Any]], scenario_id: str, width: int = WRAP) -> plt.Figure:
    """One scenario (the paper's Figs. 3, 4, 6 and 7): the whole exchange per robot (see the module docstring)."""
    cols = panel_columns(runs, scenario_id)
    try:
        scenario = scenario_file_of(cols[0].run).get(scenario_id)
    except (KeyError, OSError, ValueError):
        scenario = None
    cells = [{k: [(_wrap(t, width), s) for t, s in segs] for k, segs in
              cell_segments(c, reference_for(c.run, scenario) if scenario is not None else None).items()}
             for c in cols]
    heights = [max(_height_pt(cell[key]) for cell in cells) / 72 for _, key in PANEL_ROWS]  # inches
    first = cols[0].row
    seeds = max(c.n_seeds for c in cols)
    shown = (f"Each column: the seed (of {seeds}) with the median judge score, ties to the lowest seed; the others' "
             f"outcomes under Judge's outcome." if seeds > 1 else "One seed per robot.")
    title = _wrap(f"{first['title']}\n{first['percept']['speaker']}: [{first['percept']['cues']}] "
                  f"\u201c{first['percept']['utterance']}\u201d", 150)
    legend = _wrap(f"Grey italics {COMPOSED_MARK.strip()}: text the pipeline wrote, not the LLM; "
                   f"{COPIED_MARK.strip()}: the LLM's text copying the pipeline's own readings; "
                   f"{ACTION_MARKS['first_offer'].strip()}: the LLM named the ranker's first action. Bottom row: the "
                   f"paper's answer, quoted from its appendix. {shown}", 180)
    head_in = (LINE_PT * (title.count("\n") + legend.count("\n") + 2) + 30) / 72
    left_in, col_head_in = 1.25, 0.45
    fig_w = left_in + COLUMN_IN * len(cols) + 0.1
    fig_h = head_in + col_head_in + sum(heights) + 0.1
    fig = plt.figure(figsize=(fig_w, fig_h))
    grid = fig.add_gridspec(len(PANEL_ROWS), len(cols), height_ratios=heights, hspace=0, wspace=0,
                            left=left_in / fig_w, right=1 - 0.1 / fig_w, bottom=0.1 / fig_h,
                            top=1 - (head_in + col_head_in) / fig_h)
    fig.text(0.5, 1 - 0.1 / fig_h, title, ha="center", va="top", fontsize=10, fontweight="bold")
    fig.text(0.5, 1 - (0.1 + LINE_PT * (title.count("\n") + 1.4) / 72) / fig_h, legend, ha="center", va="top",
             fontsize=8.5, color="0.25")
    for i, (col, cell) in enumerate(zip(cols, cells)):
        for j, (row_title, key) in enumerate(PANEL_ROWS):
            ax = fig.add_subplot(grid[j, i])
            ax.set_xticks([])
            ax.set_yticks([])
            if key == "paper":
                ax.set_facecolor("0.93")
            y = PAD_PT
            for text, style in cell[key]:
                ax.annotate(text, xy=(0, 1), xycoords="axes fraction", xytext=(5, -y), textcoords="offset points",
                            va="top", ha="left", fontsize=FONT_PT, family="DejaVu Sans", **STYLES[style])
                y += LINE_PT * (text.count("\n") + 1) + GAP_PT
            if j == 0:
                seed = col.run["config"]["seed"]
                sub = f"seed {seed} (median of {col.n_seeds} seeds)" if col.n_seeds > 1 else f"seed {seed}"
                ax.set_title(f"{col.label}\n{sub}", fontsize=10, fontweight="bold")
            if i == 0:
                ax.set_ylabel(row_title, fontsize=10, rotation=0, ha="right", va="center", labelpad=6)
    return fig
