"""The paper's Fig. 1, the overview of the framework, drawn from the code's declared stages.

:func:`overview_figure` lays out :data:`robochar.pipeline.PIPELINE_STAGES` (no stage, box or arrow is written here):
each stage is a box in its group's band (the paper's colours: human influences red, mentality processing purple,
robot influences blue), placed left to right by the longest chain of flows that leads to it; each box names its
module and the flows it writes (StepTrace fields, run-row keys or memory kinds); an arrow joins a writer to each
reader, dashed where the flow arrives on a later turn or day (the mood carried on, the stored episode, the
reflection's facts). Used by ``notebooks/09_fig_overview.ipynb``. No run folder is read.
"""

from __future__ import annotations

import textwrap

import matplotlib.pyplot as plt
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch, Patch

from robochar.pipeline import EXTERNAL_INPUTS, GROUPS, PIPELINE_STAGES, Stage, edges

#: Band order top to bottom, and each group's edge and fill colours (the paper's red, purple, blue).
BAND_ORDER = ("human", "mentality", "robot")
COLOURS = {"human": ("#c0392b", "#fdecea"), "mentality": ("#7d3c98", "#f4ecf7"), "robot": ("#1f618d", "#eaf2f8")}
COL_W, ROW_H = 1.0, 0.74         # data units per column / per stage row
BOX_W, BOX_H = 0.88, 0.58        # a stage's box
INCH = 1.45                      # inches per data unit
WRAP = 18                        # characters per line of a box's title


def layers(stages: tuple[Stage, ...] = PIPELINE_STAGES) -> dict[str, int]:
    """Stage key -> column: the longest chain of forward flows (writer declared before reader) that reaches it."""
    col: dict[str, int] = {}
    forward = [(a, b) for a, b, _, feedback in edges() if not feedback]
    for s in stages:  # declared order is a topological order of the forward flows
        col[s.key] = max([col[a] + 1 for a, b in forward if b == s.key and a in col], default=0)
    return col


def layout(stages: tuple[Stage, ...] = PIPELINE_STAGES) -> tuple[dict[str, tuple[float, float]], dict[str, tuple]]:
    """Stage key -> box centre ``(x, y)``, and group -> band ``(y bottom, y top)``.

    Stages of one group in one column are stacked in declared order from the band's top row; a band is as tall as
    its tallest stack.
    """
    col = layers(stages)
    stacks: dict[tuple[str, int], list[str]] = {}
    for s in stages:
        stacks.setdefault((s.group, col[s.key]), []).append(s.key)
    centres, bands, top = {}, {}, 0.0
    for group in BAND_ORDER:
        rows = max([len(v) for (g, _), v in stacks.items() if g == group], default=0)
        if not rows:
            continue
        height = rows * ROW_H + 0.35
        bottom = top - height
        bands[group] = (bottom, top)
        for (g, c), keys in stacks.items():
            if g != group:
                continue
            for i, key in enumerate(keys):
                centres[key] = (c * COL_W, top - 0.175 - (i + 0.5) * ROW_H)
        top = bottom - 0.25
    return centres, bands


def _box_text(s: Stage) -> tuple[str, str]:
    """The box's title (with its LLM / daily marks) and its body: module (without ``robochar.``) and its outputs."""
    marks = [m for m, on in (("LLM call", s.llm), ("daily", s.when == "day")) if on]
    title = "\n".join(textwrap.wrap(s.title, WRAP)) + (f"\n[{', '.join(marks)}]" if marks else "")
    out = "\n".join(textwrap.wrap("\u2192 " + ", ".join(s.outputs), WRAP + 4))
    return title, f"{s.module.removeprefix('robochar.')}\n{out}"


def overview_figure(stages: tuple[Stage, ...] = PIPELINE_STAGES) -> plt.Figure:
    """Fig. 1: the pipeline's stages in the paper's three bands and the flows between them (see the module)."""
    centres, bands = layout(stages)
    by_key = {s.key: s for s in stages}
    ncols = max(layers(stages).values()) + 1
    x0, x1 = -0.95, (ncols - 1) * COL_W + 0.55
    y0, y1 = min(b for b, _ in bands.values()) - 0.55, 0.5
    fig = plt.figure(figsize=((x1 - x0) * INCH, (y1 - y0) * INCH))
    ax = fig.add_axes((0, 0, 1, 1))
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.axis("off")

    for group, (bottom, top) in bands.items():
        edge, fill = COLOURS[group]
        ax.add_patch(FancyBboxPatch((x0 + 0.05, bottom), x1 - x0 - 0.1, top - bottom,
                                    boxstyle="round,pad=0,rounding_size=0.06", facecolor=fill, edgecolor=edge,
                                    linewidth=0.8, alpha=0.55, zorder=0))
        ax.text(x0 + 0.12, (bottom + top) / 2, "\n".join(textwrap.wrap(GROUPS[group], 12)), rotation=90,
                ha="center", va="center", fontsize=10, fontweight="bold", color=edge)

    boxes = {}
    for key, (x, y) in centres.items():
        s = by_key[key]
        edge, _ = COLOURS[s.group]
        box = FancyBboxPatch((x - BOX_W / 2, y - BOX_H / 2), BOX_W, BOX_H, boxstyle="round,pad=0,rounding_size=0.05",
                             facecolor="white", edgecolor=edge, linewidth=1.6 if s.llm else 1.0,
                             linestyle="--" if s.when == "day" else "-", zorder=3)
        ax.add_patch(box)
        boxes[key] = box
        title, body = _box_text(s)
        ax.text(x, y + BOX_H / 2 - 0.04, title, ha="center", va="top", fontsize=8, fontweight="bold",
                color=edge, zorder=4, linespacing=1.05)
        ax.text(x, y - BOX_H / 2 + 0.04, body, ha="center", va="bottom", fontsize=6.6, family="DejaVu Sans Mono",
                color="0.2", zorder=4, linespacing=1.1)

    into: dict[str, int] = {}  # feedback arrows already drawn into a stage: each next one arcs higher
    for a, b, flows, feedback in edges():
        if a not in boxes or b not in boxes:
            continue
        (xa, ya), (xb, yb) = centres[a], centres[b]
        colour = COLOURS[by_key[a].group][0]
        rad = 0.0 if abs(ya - yb) < 1e-6 and abs(xa - xb) <= COL_W + 1e-6 else 0.12
        if feedback:  # the arc's middle stands 0.45 (+0.17 per earlier arc into the same stage) off the chord
            rad = (0.9 + 0.34 * into.get(b, 0)) / max(abs(xa - xb), COL_W)
            into[b] = into.get(b, 0) + 1
        ends = {"posA": (xa, ya), "posB": (xb, yb), "patchA": boxes[a], "patchB": boxes[b]}
        if feedback:  # from the top of the writer to the top of the reader, so the head points at the right box
            ya, yb = ya + BOX_H / 2, yb + BOX_H / 2
            ends = {"posA": (xa, ya), "posB": (xb, yb)}
        arrow = FancyArrowPatch(**ends, arrowstyle="-|>",
                                mutation_scale=8, color=colour, alpha=0.85 if feedback else 0.4,
                                linewidth=1.1 if feedback else 0.8, linestyle=(0, (4, 2)) if feedback else "-",
                                connectionstyle=f"arc3,rad={rad}", zorder=2 if feedback else 1)
        ax.add_patch(arrow)
        if feedback:  # the label at the arc's middle (arc3: control point = midpoint + rad * (dy, -dx))
            mid_x, mid_y = (xa + xb) / 2 + 0.5 * rad * (yb - ya), (ya + yb) / 2 - 0.5 * rad * (xb - xa)
            when = "next day" if by_key[a].when == "day" else "next turn"
            ax.text(mid_x, mid_y, f"{', '.join(flows)} ({when})",
                    ha="center", va="center", fontsize=6.5, style="italic", color=colour, zorder=5,
                    bbox={"facecolor": "white", "edgecolor": "none", "alpha": 0.8, "pad": 0.5})

    inputs = [f"{k}: {v}" for k, v in EXTERNAL_INPUTS.items()]
    handles = [Patch(facecolor=COLOURS[g][1], edgecolor=COLOURS[g][0], label=GROUPS[g]) for g in BAND_ORDER
               if g in bands]
    ax.legend(handles=handles, loc="center right", fontsize=8, frameon=False, ncol=len(handles),
              bbox_to_anchor=(1.0, 0.3 / (y1 - y0)))
    ax.text(x0 + 0.1, y0 + 0.3, "Inputs from outside \u2014 " + "; ".join(inputs), fontsize=7.5, va="center",
            color="0.25")
    ax.text(x0 + 0.1, y0 + 0.1, "Bold box: calls the LLM; dashed box: once a day; \u2192 the flows a stage writes "
            "(StepTrace fields, run-row keys, memory kinds); dashed arrow: reaches its reader on a later turn or day. "
            "Modules are robochar's. Drawn from robochar.pipeline.PIPELINE_STAGES.", fontsize=7.5, va="center",
            color="0.25")
    ax.text((x0 + x1) / 2, y1 - 0.18, "Fig. 1 \u00b7 Overview of the framework, from the code's declared stages",
            ha="center", va="center", fontsize=12, fontweight="bold")
    return fig
