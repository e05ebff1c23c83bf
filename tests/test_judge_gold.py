"""Gold labels: each fact's keywords are specific to it, and one source of gold per cue (the scenario file and the
perception benchmark's appendix cues agree)."""

from __future__ import annotations

import re

import pytest
import yaml

from robochar import DATA_DIR
from robochar.experiments.world.scenarios import find_keywords, load_scenario_file

FILES = ["exam_week.yaml", "lab_demo.yaml"]


def seed_memories(sf) -> dict[str, str]:
    if isinstance(sf.seed_memories, list):
        return {m.model_dump().get("id", m.text): m.text for m in sf.seed_memories}
    path = sf.seed_memory_path()
    if path is None:
        return {}
    return {m["id"]: m["text"] for m in yaml.safe_load(path.read_text(encoding="utf-8"))["memories"]}


@pytest.mark.parametrize("name", FILES)
def test_fact_keywords_are_specific_to_their_fact(name):
    sf = load_scenario_file(DATA_DIR / "scenarios" / name)
    memories = seed_memories(sf)
    said = [t for sc in sf.scenarios for t in (sc.utterance, sc.cues)]
    problems = []
    for sc in sf.scenarios:
        for nf in sc.gold.needed_facts:
            unknown = [s for s in nf.sources if s != "background" and s not in memories]
            assert not unknown, f"{name} {sc.id}: unknown sources {unknown}; allowed: background, {sorted(memories)}"
            for kw in nf.keywords:
                for mid, text in memories.items():
                    if mid not in nf.sources and find_keywords(text, [kw]):
                        problems.append(f"{sc.id}: {kw!r} of {nf.fact!r} matches seed memory {mid}")
                if "background" not in nf.sources and find_keywords(sf.background, [kw]):
                    problems.append(f"{sc.id}: {kw!r} of {nf.fact!r} matches the background")
                for text in said:
                    if find_keywords(text, [kw]):
                        problems.append(f"{sc.id}: {kw!r} of {nf.fact!r} matches the person's words {text!r}")
            for mid in nf.sources:  # a source states the fact: at least one keyword occurs in it
                text = sf.background if mid == "background" else memories[mid]
                if not find_keywords(text, nf.keywords):
                    problems.append(f"{sc.id}: source {mid} of {nf.fact!r} has none of its keywords")
    assert not problems, "\n".join(problems)


def test_scenario_gold_agrees_with_the_perception_benchmark():
    sf = load_scenario_file(DATA_DIR / "scenarios" / "exam_week.yaml")
    cues = yaml.safe_load((DATA_DIR / "perception" / "appendix_cues.yaml").read_text(encoding="utf-8"))["cues"]
    labels = list(yaml.safe_load((DATA_DIR / "perception" / "emotions.yaml").read_text(encoding="utf-8"))["emotions"])
    openings = {c["scenario"]: c for c in cues if c["when"] == "opening"}
    assert set(openings) == set(sf.ids)
    for sc in sf.scenarios:
        c = openings[sc.id]
        assert (c["utterance"], c["cues"]) == (sc.utterance, sc.cues), sc.id
        assert sc.gold.emotion == c["emotions"][0], sc.id  # the same primary emotion
        for label in c["emotions"]:  # every emotion the benchmark accepts counts as read
            assert find_keywords(label, sc.gold.emotion_keywords), (sc.id, label)
        accepted = {lab for lab in labels if find_keywords(lab, sc.gold.emotion_keywords)}
        assert accepted <= set(c["emotions"]), (sc.id, accepted - set(c["emotions"]))  # and nothing else does
        sign = "neg" if sc.gold.valence < -0.15 else ("pos" if sc.gold.valence > 0.15 else "neu")
        assert sign in c["valence"], sc.id
        assert sc.gold.sarcasm == c["sarcasm"], sc.id
        assert bool(re.match(r"sarcasm", sc.gold.intended_meaning, re.I)) == c["sarcasm"], sc.id
