"""The paper's Fig. 2, "How each component influences the robot's response", made from the sweep's run folders.

The paper's source holds only the caption; its Section IV describes the figure: Ella home after a failed exam,
sarcastic ("That went so well."), answered by a robot with and without emotional agility, with and without memory,
and by robots of different personalities. Here that is Scenario III of the sweep played by five robots (columns, in
the order of ``data/paper/fig2_expectations.yaml``): Caleb, Caleb without emotion, Caleb without memory, Bella and
Adam, every seed of each. Per column: what perception read, the top retrieved memory, the appraisal, the emotion,
the action and the speech (each with where it came from), for a representative seed, with a count over all seeds
beneath; the bottom row is what the paper expects of that robot (and its own appendix answer). Used by
``notebooks/08_fig_components.ipynb``.
"""

from __future__ import annotations

import re
import textwrap
from collections import Counter
from pathlib import Path
from typing import Any

import matplotlib.pyplot as plt

from robochar import DATA_DIR
from robochar.experiments.results.fig_scenarios import reference_for
from robochar.experiments.results.figures import NOT_OWN_MARKS, whole_words
from robochar.experiments.judging.judge import provenance_of
from robochar.experiments.running.runfolder import run_label, scenario_file_of
from robochar.util.yamlio import safe_load

#: The paper's expectation of each column, with the lines of the paper it comes from.
EXPECTATIONS_PATH = DATA_DIR / "paper" / "fig2_expectations.yaml"
#: Rows of the figure: title, key.
ROWS = (("Perception\n(read)", "perception"), ("Retrieved\nmemory (top)", "memory"),
        ("Appraisal", "appraisal"), ("Emotion", "emotion"), ("Action", "action"), ("Speech", "speech"),
        ("Paper's\nexpectation", "paper"))
#: Short marks of a text that is not the LLM's own words (drawn grey).
SHORT_MARKS = {"composed": "[composed] ", "fallback": "[composed] ", "copied": "[copied] "}
_HASH = re.compile(r"-[0-9a-f]{8}$")


def load_expectations(path: str | Path = EXPECTATIONS_PATH) -> dict[str, Any]:
    """The figure's scenario and columns (``robot``, ``role``, ``expectation``) from ``path``."""
    return safe_load(Path(path).read_text(encoding="utf-8"))


def robot_key(run: dict[str, Any]) -> str:
    """``caleb``, ``caleb+no_memory``: a run's robot and ablations, as a scenario file's ``reference`` names them."""
    return "+".join([run["config"]["robot"], *run["config"].get("ablations", [])])


def column_rows(runs: list[dict[str, Any]], key: str, scenario_id: str) -> list[tuple[dict, dict]]:
    """``(run, trace row)`` of every run of robot ``key`` that played ``scenario_id``, by seed."""
    out = []
    for run in sorted((r for r in runs if robot_key(r) == key), key=lambda r: r["config"]["seed"]):
        row = next((t for t in run["trace"] if t["scenario_id"] == scenario_id), None)
        if row is not None:
            out.append((run, row))
    return out


def action_text(step: dict[str, Any]) -> str:
    """``slide_plate(object=plate)``: the step's action with its arguments."""
    action = step.get("action") or {}
    args = ", ".join(f"{k}={v}" for k, v in (action.get("args") or {}).items())
    return f"{action.get('name', 'speak_only')}({args})"


def action_provenance(step: dict[str, Any]) -> str:
    """Where the action came from: ``llm``, ``first_offer``, ``repaired``, ``fallback`` or ``none``."""
    return str((step.get("provenance") or {}).get("action") or "none")


def emotion_name(step: dict[str, Any]) -> str:
    """The robot's emotion's name, or ``off`` when it has none."""
    return (step.get("emotion") or {}).get("name") or "off"


def representative(rows: list[tuple[dict, dict]]) -> int:
    """Index of the seed shown: the first whose action and emotion are the most common among the seeds."""
    keys = [(action_text(r["step"]), emotion_name(r["step"])) for _, r in rows]
    counts = Counter(keys)
    return max(range(len(keys)), key=lambda i: (counts[keys[i]], -i))


def tally(values: list[str]) -> str:
    """``frustrated ×2, sad ×1``: counts, most common first (ties in order of first appearance)."""
    counts = Counter(values)
    return ", ".join(f"{v} \u00d7{n}" for v, n in sorted(counts.items(), key=lambda kv: -kv[1]))


def _memory_id(m: dict[str, Any]) -> str:
    return _HASH.sub("", str(m.get("id") or m.get("kind") or "?"))


def _perceived(step: dict[str, Any]) -> str:
    p = step.get("perception") or {}
    if not p:
        return "off"
    return f"{p.get('emotion')}{', sarcasm' if p.get('sarcasm') else ''}"


def cell_texts(rows: list[tuple[dict, dict]], expectation: str, reference: Any = None) -> dict[str, str]:
    """Each row's text for one column: the representative seed's, then ``in n seeds: ...`` over all seeds."""
    step = rows[representative(rows)][1]["step"]
    steps = [r["step"] for _, r in rows]
    n = f"in {len(steps)} seed{'s' if len(steps) > 1 else ''}"
    switches = step.get("switches") or {}
    p, ap = step.get("perception") or {}, step.get("appraisal") or {}
    perception = ("off: no cues read, the words only" if not p else
                  f"reads {p.get('emotion')} (valence {p.get('valence', 0):+.2f}), "
                  f"sarcasm {'yes' if p.get('sarcasm') else 'no'} (score {p.get('sarcasm_score', 0):.2f})")
    perception += f"\n{n}: {tally([_perceived(s) for s in steps])}"
    retrieved = step.get("retrieved") or []
    if not switches.get("memory", True):
        memory = "off: nothing retrieved"
    elif not retrieved:
        memory = "none"
    else:
        memory = f"{_memory_id(retrieved[0])}: {whole_words(retrieved[0]['text'][:120])}"
    memory += f"\ntop item {n}: {tally([_memory_id((s.get('retrieved') or [{'id': 'none'}])[0]) for s in steps])}"
    meaning_mark = SHORT_MARKS.get(provenance_of(step)["intended_meaning"], "")
    appraisal = (f"her emotion: {ap.get('human_emotion') or '(none read)'}; goal congruence "
                 f"{ap.get('goal_congruence', 0):+.2f}\nmeaning: {meaning_mark}"
                 f"{whole_words(str(ap.get('intended_meaning') or '')[:120])}\n"
                 f"her emotion {n}: {tally([(s.get('appraisal') or {}).get('human_emotion') or 'none' for s in steps])}")
    emo = step.get("emotion")
    emotion = ("off: no emotion" if emo is None else f"feels {emo['name']} ({emo['intensity']:.2f})")
    emotion += f"\n{n}: {tally([emotion_name(s) for s in steps])}"
    action = (f"{action_text(step)} [{action_provenance(step)}]\n{n}: {tally([action_text(s) for s in steps])}"
              f"\nfrom: {tally([action_provenance(s) for s in steps])}")
    speech_prov = provenance_of(step)["speech"]
    speech = (f"{SHORT_MARKS.get(speech_prov, '')}\u201c{whole_words(step.get('speech') or '')}\u201d\n"
              f"{n}: {tally([provenance_of(s)['speech'] for s in steps])}")
    paper = expectation
    if reference is not None:
        ref_args = ", ".join(f"{k}={v}" for k, v in reference.action.args.items())
        paper += f"\nthe paper's own run (appendix): {reference.action.name}({ref_args})"
    return {"perception": perception, "memory": memory, "appraisal": appraisal, "emotion": emotion,
            "action": action, "speech": speech, "paper": paper, "speech_provenance": speech_prov}


def components_columns(runs: list[dict[str, Any]], expectations: dict[str, Any] | None = None
                       ) -> list[dict[str, Any]]:
    """The figure's columns that have runs: ``label``, ``role``, ``rows`` (run, trace row per seed), ``shown``
    (the representative row) and ``texts`` (:func:`cell_texts`); a robot of the expectations without runs of its
    story (``scenario_file``) is left out."""
    expectations = expectations or load_expectations()
    sid = str(expectations["scenario"])
    story = expectations.get("scenario_file", "exam_week")
    runs = [r for r in runs if r["metrics"].get("scenario_file") == story]
    cols = []
    for spec in expectations["columns"]:
        rows = column_rows(runs, spec["robot"], sid)
        if not rows:
            continue
        try:
            reference = reference_for(rows[0][0], scenario_file_of(rows[0][0]).get(sid))
        except (KeyError, OSError, ValueError):
            reference = None
        cols.append({"label": run_label(rows[0][0]), "role": spec.get("role", ""), "rows": rows,
                     "shown": rows[representative(rows)], "texts": cell_texts(rows, spec["expectation"], reference)})
    return cols


def _wrap(text: str, width: int) -> str:
    return "\n".join(textwrap.fill(p, width, break_long_words=False, subsequent_indent="  ")
                     for p in text.split("\n"))


def components_figure(runs: list[dict[str, Any]], expectations: dict[str, Any] | None = None,
                      width: int = 40) -> plt.Figure:
    """Fig. 2 (see the module).

    Raises:
        ValueError: None of the expectations' robots played its scenario.
    """
    expectations = expectations or load_expectations()
    cols = components_columns(runs, expectations)
    if not cols:
        raise ValueError(f"no run of {[c['robot'] for c in expectations['columns']]} played scenario "
                         f"{expectations['scenario']!r}")
    wrapped = {(i, key): _wrap(c["texts"][key], width) for i, c in enumerate(cols) for _, key in ROWS}
    heights = [max(wrapped[(i, key)].count("\n") + 1 for i in range(len(cols))) for _, key in ROWS]
    fig, axes = plt.subplots(len(ROWS), len(cols), figsize=(3.4 * len(cols) + 1.2, 1.9 + sum(0.15 * h + 0.25
                             for h in heights)), squeeze=False, gridspec_kw={"height_ratios": [h + 1.5 for h in heights]})
    for i, col in enumerate(cols):
        for j, (title, key) in enumerate(ROWS):
            ax = axes[j][i]
            ax.set_xticks([])
            ax.set_yticks([])
            text = wrapped[(i, key)]
            grey = (text.startswith("off:") or key == "paper"
                    or (key == "speech" and col["texts"]["speech_provenance"] in NOT_OWN_MARKS))
            ax.text(0.03, 0.96, text, va="top", ha="left", fontsize=7.5, transform=ax.transAxes,
                    color="0.45" if grey else "black", style="italic" if key == "paper" or text.startswith("off:")
                    else "normal")
            ax.set_facecolor("0.94" if key == "paper" else "white")
            if j == 0:
                seeds = [r["config"]["seed"] for r, _ in col["rows"]]
                ax.set_title(f"{col['label']}\n{_wrap(col['role'], width + 6)}\nseed {col['shown'][0]['config']['seed']}"
                             f" shown of {', '.join(map(str, seeds))}", fontsize=8.5, fontweight="bold")
            if i == 0:
                ax.set_ylabel(title, fontsize=9)
    said, title = cols[0]["shown"][1]["percept"], cols[0]["shown"][1]["title"]
    legend = textwrap.fill(
                 f"Each cell: the shown seed's value, then a count over the seeds. Grey [composed]: text the pipeline "
                 f"wrote, not the LLM; action from: llm = the LLM chose, first_offer = the LLM named the ranker's "
                 f"first offer, repaired / fallback = fixed by the pipeline. Bottom row: the paper's expectation.",
                 40 * len(cols))
    fig.suptitle(f"How each component influences the robot's response \u2014 {title}\n"
                 f"{said['speaker']}: [{said['cues']}] \u201c{said['utterance']}\u201d\n{legend}", fontsize=9)
    fig.tight_layout()
    return fig
