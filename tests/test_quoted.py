"""The README and docs/ say only what the recording shows: every block of figures they quote from ``data/recorded``
is what :mod:`robochar.experiments.results.quoted` computes from it now (a re-record that changes a figure fails until
``python -m robochar.experiments.results.quoted --write`` is run), the computation agrees with direct counts of the run
folders, and the statements the recording contradicted are gone."""

from __future__ import annotations

import json
import re

import pytest

from robochar import PROJECT_ROOT
from robochar.experiments.results import quoted

RECORDED = PROJECT_ROOT / "data" / "recorded"
needs_recording = pytest.mark.skipif(not any(RECORDED.glob("*/metrics.json")), reason="no recorded sweep")
#: Numbers of the pages that are not about data/recorded and may stay outside a block, each with its reason:
#: they are benchmarks on other data or timings, and the sentence names the command or the date it comes from.
ALLOWED_OUTSIDE = {
    "kappa 0.73 [0.54, 0.88]": "the judge's agreement with the hand labels (data/judging), benchmarks/judge.py",
    "| 8:34 |": "a timing of make paper, dated in its row of the timing table",
    "| 9:16 |": "a timing of make paper, dated in its row of the timing table",
    "rho 0.58-0.95": "personality fidelity runs (data/fidelity/recorded), benchmarks/personality_fidelity.py",
}


def _pages() -> dict[str, str]:
    return {p: (PROJECT_ROOT / p).read_text(encoding="utf-8") for p in quoted.PAGES}


@pytest.fixture(scope="module")
def runs():
    return quoted.load(RECORDED)


@pytest.fixture(scope="module")
def values(runs):
    from robochar.experiments.judging.judge_agreement import committed_agreement
    from robochar.experiments.results.metrics import default_embedder

    return quoted.blocks(runs, default_embedder(), committed_agreement())


@needs_recording
def test_every_quoted_block_is_what_the_recording_gives_now(values):
    keys = {k for text in _pages().values() for k in quoted.page_blocks(text)}
    assert keys == set(values), f"blocks in the pages {sorted(keys)} != computed {sorted(values)}"
    assert quoted.differences(values) == [], "run: python -m robochar.experiments.results.quoted --write"


@needs_recording
def test_a_changed_recording_makes_the_check_fail(runs, values):
    changed = json.loads(json.dumps([{k: v for k, v in r.items() if k != "dir"} for r in runs]))
    for r, orig in zip(changed, runs):
        r["dir"] = orig["dir"]
    caleb = next(r for r in changed if r["config"]["run_id"] == "exam_week-caleb-none-local-s0")
    sid, s = next(iter(caleb["metrics"]["scenarios"].items()))
    s["action"] = "block_door" if s["action"] != "block_door" else "speak_only"
    s["action_args"] = {}
    other = quoted.blocks(changed, claim_rows=[])
    assert other["caleb"] != values["caleb"] or other["actions"] != values["actions"]
    assert quoted.differences({**values, "actions": other["actions"]}) == ["docs/pipeline.md: actions"]


@needs_recording
def test_the_slide_plate_count_is_a_direct_count_of_the_traces(values):
    took, turns, ii = 0, 0, []
    for path in sorted(RECORDED.glob("exam_week-caleb-none-*/trace.jsonl")):
        for line in path.read_text(encoding="utf-8").splitlines():
            row = json.loads(line)
            name = row["step"]["action"]["name"]
            turns += 1
            took += name == "slide_plate"
            if row["scenario_id"] == "II":
                ii.append(name)
    assert f"`slide_plate` {took} of {turns}" in values["caleb"]
    assert f"Caleb slid a plate in {took} of {turns}" in values["recording"]
    assert values["caleb"].count("`slide_plate(") == ii.count("slide_plate")


@needs_recording
def test_the_reflection_counts_are_direct_counts_of_the_reflections(values):
    days = stored = 0
    for path in sorted(RECORDED.glob("*/reflections.jsonl")):
        if "no_memory" in path.parent.name:
            continue
        seen: set[str] = set()
        for line in path.read_text(encoding="utf-8").splitlines():
            ids = json.loads(line)["result"]
            days += 1
            stored += any(i.startswith("sem-") and i not in seen for i in ids)
            seen.update(ids)
    assert f"a new fact on {stored} of {days} days" in values["reflection_summary"]


@needs_recording
def test_the_statements_the_recording_contradicted_are_gone(values):
    pages = _pages()
    pipeline, memory, readme = pages["docs/pipeline.md"], pages["docs/memory.md"], pages["README.md"]
    caleb_ii = values["caleb"].split(";")[:3]
    if not any("block_door" in c for c in caleb_ii):
        assert "block_door in II" not in pipeline and "gave the paper's own actions" not in pipeline
    assert "44 of the 45 recorded" not in memory
    assert "ice cream bowl I offered" not in memory  # no recorded run stored it
    assert "every cue of the paper's appendix" not in readme
    assert "every cue of the appendix" not in pipeline
    assert "all nine learned" not in readme and "56 speeches" not in pipeline


def test_numbers_left_outside_the_blocks_are_listed_with_a_reason():
    outside = re.sub(r"<!-- quoted:begin \w+ -->.*?<!-- quoted:end -->", "", _pages()["README.md"], flags=re.S)
    for number in ALLOWED_OUTSIDE:
        assert number in outside, f"{number!r} is no longer in the README: drop it from ALLOWED_OUTSIDE"
    for stale in ("38 of the 60 turns", "33 of its 36 days", "10 of his 12", "0.89 between them"):
        assert stale not in outside, f"{stale!r} quotes the recording outside a generated block"


def test_fill_replaces_only_the_blocks_and_needs_a_known_key():
    text = "a\n<!-- quoted:begin x -->\nold\n<!-- quoted:end -->\nb"
    assert quoted.fill(text, {"x": "new"}) == "a\n<!-- quoted:begin x -->\nnew\n<!-- quoted:end -->\nb"
    with pytest.raises(KeyError):
        quoted.fill(text, {})
