"""The paper's Fig. 2, "How each component influences the robot's response", made from run folders.

The paper's source holds only the caption. This figure reads it as the ablation runs can show it: one robot and
scenario, the full robot beside the same robot with a component turned off (same seed), and for each column what
each component gave that turn (its personality, the memories it retrieved and what grounding offered from them,
what it perceived and appraised, its emotion and mood) above the response it produced (action, speech) and Ella's
reaction. A component that is off says so. Used by ``notebooks/11_fig_scenarios.ipynb``.
"""

from __future__ import annotations

import textwrap
from typing import Any

import matplotlib.pyplot as plt

from robochar.experiments.figures import COMPOSED_MARK, NOT_OWN_MARKS, TRAIT_COLUMNS, whole_words
from robochar.experiments.judge import provenance_of
from robochar.experiments.runfolder import ABLATIONS, run_label

#: Rows of the figure: title, key.
ROWS = (("Personality", "personality"), ("Memory", "memory"), ("Perception\n& appraisal", "appraisal"),
        ("Emotion\n& mood", "emotion"), ("Response", "response"), ("Ella's reaction", "reaction"))
#: Rows drawn as components (shaded) rather than results.
COMPONENT_ROWS = ("personality", "memory", "appraisal", "emotion")
MEMORIES_SHOWN = 2


def ablation_columns(runs: list[dict[str, Any]], scenario_id: str) -> list[tuple[str, dict, dict]]:
    """``(label, trace row, run)`` of the robot with the most ablation variants: its full run first, then each
    variant, each the lowest seed that played ``scenario_id``; empty when no robot ran with an ablation."""
    variants: dict[str, dict[tuple, dict]] = {}
    for r in sorted(runs, key=lambda r: r["config"]["seed"]):
        cfg = r["config"]
        if any(t["scenario_id"] == scenario_id for t in r["trace"]):
            variants.setdefault(cfg["robot"], {}).setdefault(tuple(cfg.get("ablations", [])), r)
    robots = [(len(v), robot) for robot, v in variants.items() if () in v and len(v) > 1]
    if not robots:
        return []
    chosen = variants[max(robots)[1]]
    rank = {a: i for i, a in enumerate(ABLATIONS)}  # the paper's order: no memory, then no emotion
    order = sorted(chosen, key=lambda a: (len(a), [rank.get(x, len(rank)) for x in a]))
    return [(run_label(chosen[a]), next(t for t in chosen[a]["trace"] if t["scenario_id"] == scenario_id),
             chosen[a]) for a in order]


def _texts(row: dict[str, Any], run: dict[str, Any]) -> dict[str, str]:
    step, human = row["step"], row["human"]
    switches = step.get("switches") or {}
    traits = run["config"]["profile"]["traits"]
    motion = step.get("motion") or {}
    personality = ", ".join(f"{t[0].upper()} {traits[t]}" for t in TRAIT_COLUMNS)
    if motion:
        personality += f"\nmoves: speed {motion.get('speed', 0):.2f}, amplitude {motion.get('amplitude', 0):.2f}"
    if not switches.get("memory", True):
        memory = "off: nothing retrieved, no grounding offer from memory"
    else:
        shown = [f"\u2022 {whole_words(m['text'][:110])}" for m in (step.get("retrieved") or [])[:MEMORIES_SHOWN]]
        first = (step.get("grounding") or {}).get("first") or {}
        if first.get("source") == "memory":
            args = ", ".join(f"{k}={v}" for k, v in (first.get("args") or {}).items())
            shown.append(f"offers first: {first.get('action')}({args})")
        memory = "\n".join(shown) or "nothing retrieved"
    ap, perception = step.get("appraisal") or {}, step.get("perception")
    seen = ("perception off: no cues read" if perception is None else
            f"reads {perception.get('emotion')} (valence {perception.get('valence', 0):+.2f}"
            f"{', sarcasm' if perception.get('sarcasm') else ''})")
    appraisal = (f"{seen}\nappraises her as {ap.get('human_emotion') or '(no emotion of hers)'}, goal congruence "
                 f"{ap.get('goal_congruence', 0):+.2f}\nmeaning: {whole_words(str(ap.get('intended_meaning'))[:120])}")
    emo, mood = step.get("emotion"), step.get("mood_after")
    mood_line = (f"\nmood P {mood['pleasure']:+.2f} A {mood['arousal']:+.2f} D {mood['dominance']:+.2f}"
                 if mood else "")
    emotion = "off: no emotion, no mood" if emo is None else f"feels {emo['name']} ({emo['intensity']:.2f}){mood_line}"
    action = step.get("action") or {}
    args = ", ".join(f"{k}={v}" for k, v in (action.get("args") or {}).items())
    mark = NOT_OWN_MARKS.get(provenance_of(step)["speech"], "")
    response = f"{action.get('name')}({args})\n{mark}\u201c{whole_words(step.get('speech') or '')}\u201d"
    said_mark = COMPOSED_MARK if human.get("utterance_provenance") == "composed" else ""
    reaction = (f"[{human['cues']}] {said_mark}\u201c{human.get('utterance') or ''}\u201d\n"
                f"valence {human['state']['valence']:+.2f}, engagement {human['state']['engagement']:.2f}")
    return {"personality": personality, "memory": memory, "appraisal": appraisal, "emotion": emotion,
            "response": response, "reaction": reaction}


def components_figure(runs: list[dict[str, Any]], scenario_id: str, width: int = 44) -> plt.Figure:
    """Fig. 2 for ``scenario_id`` (see the module); raises ValueError when no robot ran with an ablation."""
    cols = ablation_columns(runs, scenario_id)
    if not cols:
        raise ValueError(f"no robot played {scenario_id!r} both in full and with an ablation")
    texts = [_texts(row, run) for _, row, run in cols]
    wrapped = {(i, key): "\n".join(textwrap.fill(p, width, break_long_words=False, subsequent_indent="  ")
                                   for p in texts[i][key].split("\n"))
               for i in range(len(cols)) for _, key in ROWS}
    heights = [max(wrapped[(i, key)].count("\n") + 1 for i in range(len(cols))) for _, key in ROWS]
    fig, axes = plt.subplots(len(ROWS), len(cols), figsize=(3.7 * len(cols) + 1.0, 1.5 + sum(0.16 * h + 0.3
                             for h in heights)), squeeze=False, gridspec_kw={"height_ratios": [h + 2 for h in heights]})
    for i, (label, _, _) in enumerate(cols):
        for j, (title, key) in enumerate(ROWS):
            ax = axes[j][i]
            ax.set_xticks([])
            ax.set_yticks([])
            off = wrapped[(i, key)].startswith("off:")
            ax.text(0.03, 0.95, wrapped[(i, key)], va="top", ha="left", fontsize=8, transform=ax.transAxes,
                    color="0.5" if off else "black", style="italic" if off else "normal")
            ax.set_facecolor("0.96" if key in COMPONENT_ROWS else "white")
            if j == 0:
                ax.set_title(label, fontsize=10, fontweight="bold")
            if i == 0:
                ax.set_ylabel(title, fontsize=10)
    first, said = cols[0][1], cols[0][1]["percept"]
    fig.suptitle(f"How each component influences the robot's response \u2014 {first['title']}\n"
                 f"{said['speaker']}: [{said['cues']}] \u201c{said['utterance']}\u201d"
                 f"\nShaded rows: what each component gave this turn (off where the ablation removes it); below: "
                 f"the response and Ella's reaction. Seed {cols[0][2]['config']['seed']} of each run.", fontsize=10)
    fig.tight_layout()
    return fig
