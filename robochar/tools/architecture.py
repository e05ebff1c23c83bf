"""The package's floors, drawn from its imports: which top-level module or package imports which, lowest first.

A *unit* is a module or package directly under ``robochar/`` (``robochar.memory``, ``robochar.character``); a unit's
floor is 0 when it imports no other unit, else one more than the highest floor it imports (so every import goes
down). ``docs/ARCHITECTURE.md`` holds the table between ``<!-- floors:begin -->`` and ``<!-- floors:end -->``; a
test checks it equals what the imports give today, so it cannot drift.

Usage:
    python -m robochar.tools.architecture            # print the table
    python -m robochar.tools.architecture --write    # update docs/ARCHITECTURE.md
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from robochar.tools.layers import read_imports, strongly_connected

BEGIN, END = "<!-- floors:begin -->", "<!-- floors:end -->"
DOC = Path(__file__).resolve().parents[2] / "docs" / "ARCHITECTURE.md"
#: What each unit is, for the table (the pipeline's stages first).
ROLES = {
    "personality": "stage: Big Five profile and its prompt text",
    "perception": "stage: words, cues and the situation (act, bodily states)",
    "appraisal": "stage: the LLM's appraisal of the turn",
    "emotion": "stage: the robot's emotion and mood",
    "memory": "stage: vector-store memory, retrieval, daily reflection",
    "actions": "stage: the action space, grounding in requests, perception and memory",
    "expression": "stage: the guard of LLM text and the sentence planner",
    "character": "the turn: every stage in order (the facade)",
    "character_config": "the switches and settings of the turn (CharacterConfig)",
    "lead": "who leads the turn (llm, structure, auto)",
    "turn_action": "the turn's offers, its validated action and what the robot understood",
    "turn_record": "what the turn records: LLM call rows, provenance, the episode and the reaction",
    "prompts": "every text the LLM is told: templates and the builders of the turn's prompts",
    "llm": "chat models behind BaseChatModel, structured calls, replay, call logs",
    "sim": "the MuJoCo arm and its skills",
    "experiments": "the sweep, the simulated person, the judge, metrics, claims, figures",
    "fidelity": "personality fidelity (IPIP answers and behaviour)",
    "lab": "the JupyterLab session",
    "util": "the simulated clock, YAML, project paths",
    "tools": "checks of the package itself (layers, this table)",
    "percept": "the input of a turn (who says what, the cues, the time, the scene)",
    "trace": "the record of a turn (every stage's output, provenance)",
    "embeddings": "the offline MiniLM embedder",
    "cli": "the `robochar` command",
    "pipeline": "the declared stages of a turn (drawn as Fig. 1)",
}


def unit_graph(root: Path) -> dict[str, set[str]]:
    """Unit -> the other units it imports (module-level imports of any module inside it)."""
    graph, _ = read_imports(root)
    pkg = root.name

    def unit(module: str) -> str:
        parts = module.split(".")
        return parts[1] if len(parts) > 1 else "__init__"

    units: dict[str, set[str]] = {}
    for importer, targets in graph.items():
        if not importer.startswith(pkg):
            continue
        u = unit(importer)
        units.setdefault(u, set())
        for target in targets:
            v = unit(target)
            if v != u and v != "__init__":
                units[u].add(v)
    units.pop("__init__", None)
    return units


def floors(units: dict[str, set[str]]) -> dict[str, int]:
    """Unit -> floor (0: imports no other unit). Raises ValueError on a cycle between units, naming it."""
    cyclic = [c for c in strongly_connected({u: {v: 0 for v in vs} for u, vs in units.items()}) if len(c) > 1]
    if cyclic:
        raise ValueError(f"import cycle between units: {sorted(cyclic[0])}")
    out: dict[str, int] = {}

    def floor(u: str) -> int:
        if u not in out:
            out[u] = 1 + max((floor(v) for v in units.get(u, ())), default=-1)
        return out[u]

    for u in units:
        floor(u)
    return out


def markdown(root: Path) -> str:
    """The table: floor, unit, what it is, the units it imports (highest floor first)."""
    units = unit_graph(root)
    level = floors(units)
    lines = ["| floor | unit | what it is | imports |", "|---|---|---|---|"]
    for u in sorted(units, key=lambda x: (-level[x], x)):
        deps = ", ".join(f"`{v}`" for v in sorted(units[u], key=lambda x: (-level[x], x))) or "–"
        lines.append(f"| {level[u]} | `{u}` | {ROLES.get(u, '')} | {deps} |")
    return "\n".join(lines)


def write(doc: Path, table: str) -> bool:
    """Replace the block between the markers in ``doc``; True if it changed."""
    text = doc.read_text(encoding="utf-8")
    if BEGIN not in text or END not in text:
        raise ValueError(f"{doc}: no {BEGIN} ... {END} block")
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    new = f"{head}{BEGIN}\n{table}\n{END}{tail}"
    if new != text:
        doc.write_text(new, encoding="utf-8")
    return new != text


def committed(doc: Path = DOC) -> str:
    """The table as committed in ``doc``."""
    text = doc.read_text(encoding="utf-8")
    return text.split(BEGIN, 1)[1].split(END, 1)[0].strip()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m robochar.tools.architecture", description=__doc__.splitlines()[0])
    parser.add_argument("--write", action="store_true", help=f"update {DOC.name}")
    args = parser.parse_args(argv)
    table = markdown(Path(__file__).resolve().parents[1])
    if args.write:
        print("updated" if write(DOC, table) else "unchanged", DOC)
    else:
        print(table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
