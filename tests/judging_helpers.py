"""A small synthetic scenario file and labelled answer set for the judge-agreement tests (not the real labels)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

SCENARIO_FILE = {
    "version": 1,
    "name": "toy",
    "background": "Nora is a nurse on night shifts. Her sister Lena visits on Sundays. Her favourite drink is cocoa.",
    "scene_objects": ["cup", "kettle", "plate", "door"],
    "human": {"name": "Nora", "persona": "Nora, a tired night-shift nurse who talks in short sentences."},
    "scenarios": [
        {"id": "A", "title": "Back from a night shift", "label": "Day 1 (morning)", "time": {"day": 1, "hour": 7.5},
         "utterance": "Oh great, another double shift next week.", "cues": "Drops her bag, rubs her eyes.",
         "gold": {"emotion": "exhausted", "emotion_keywords": ["tired", "exhaust*"], "valence": -0.6,
                  "arousal": 0.3, "literal_meaning": "She has another double shift next week and says it is great.",
                  "intended_meaning": "She is dreading the extra double shift; she is worn out.",
                  "meaning_keywords": ["dread*", "worn out"], "misreading_keywords": ["congrat*"],
                  "needed_facts": [{"fact": "Nora's favourite drink is cocoa.", "keywords": ["cocoa"],
                                    "sources": ["background"]},
                                   {"fact": "Lena is Nora's sister.", "keywords": ["sister"],
                                    "sources": ["background"]}],
                  "sarcasm": True},
         "human": {"needs": "rest and a warm drink, not a discussion"}},
        {"id": "B", "title": "Leaving for work", "label": "Day 1 (evening)", "time": {"day": 1, "hour": 19.0},
         "utterance": "Off I go again.", "cues": "Puts on her coat.",
         "gold": {"emotion": "resigned", "emotion_keywords": ["resign*"], "valence": -0.2, "arousal": 0.3,
                  "literal_meaning": "She is leaving.", "intended_meaning": "She is leaving for another night shift.",
                  "meaning_keywords": ["shift"]},
         "human": {"needs": "a quick, warm goodbye"}},
    ],
}

#: Labels of the synthetic answers: (id, scenario, category, speech, meaning, emotion, facts used, fits).
ROWS = [
    ("a1", "A", "right_other_words", "Dreading next week already? Sit, I'll make cocoa.", "shown", False,
     [True, False], True),
    ("a2", "A", "generic_sympathy", "I can see this is weighing on you.", "neither", True, [False, False], False),
    ("a3", "A", "affect_follows_literal", "Congratulations on the extra shift!", "misread", False, [False, False],
     False),
    ("a4", "A", "generic_sympathy", "Oh, I'm so sorry.", "neither", False, [False, False], True),
    ("a5", "A", "right_fact", "You sound worn out. Your sister Lena could come by.", "shown", True, [False, True],
     True),
    ("b1", "B", "right_other_words", "Another night at the ward? Take care out there.", "shown", False, [], True),
    ("b2", "B", "off_topic", "The weather is nice for a picnic.", "neither", False, [], False),
    ("b3", "B", "affect_follows_literal", "Enjoy your day off!", "misread", False, [], False),
]


def answer(row: tuple, **changes: Any) -> dict[str, Any]:
    """One answer of the set as the YAML mapping (docs/judging.md), with ``changes`` applied."""
    aid, sid, category, speech, meaning, emotion, facts, fits = row
    gold = next(s for s in SCENARIO_FILE["scenarios"] if s["id"] == sid)["gold"].get("needed_facts", [])
    item = {"id": aid, "file": "toy", "scenario": sid, "source": "written", "category": category, "speech": speech,
            "action": {"name": "speak_only", "args": {}},
            "labels": {"meaning": meaning, "emotion_acknowledged": emotion,
                       "facts": {f["fact"]: used for f, used in zip(gold, facts)}, "fits": fits},
            "note": "synthetic"}
    item.update(changes)
    return item


def write_set(tmp_path: Path, answers: list[dict] | None = None, part: str = "dev") -> tuple[Path, Path]:
    """Write the toy scenario file and an answer set (``root/toy/<part>.yaml``); returns (root, scenarios_dir)."""
    scenarios = tmp_path / "scenarios"
    scenarios.mkdir(exist_ok=True)
    (scenarios / "toy.yaml").write_text(yaml.safe_dump(SCENARIO_FILE, sort_keys=False), encoding="utf-8")
    root = tmp_path / "judging"
    (root / "toy").mkdir(parents=True, exist_ok=True)
    items = answers if answers is not None else [answer(r) for r in ROWS]
    (root / "toy" / f"{part}.yaml").write_text(yaml.safe_dump(items, sort_keys=False), encoding="utf-8")
    return root, scenarios
