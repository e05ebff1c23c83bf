"""Where the speech generator's words come from, and what they share with the evaluator's side.

* No 4-word sequence of the paper's own answers (the ``reference`` speeches of the exam week) occurs in a phrase
  file of the generator.
* The generator's phrase files and the word lists of the judge and of the simulated person live apart; the phrases
  they share are printed (``pytest -s``) and must stay within the list written in ``docs/voice.md`` ("What the
  generator and the evaluator share"): a new shared phrase fails here until a person has looked at it.
"""

from __future__ import annotations

import re
from pathlib import Path

import yaml

from robochar import DATA_DIR
from robochar.experiments import load_scenario_file

GENERATOR_FILES = [DATA_DIR / "voice.yaml", DATA_DIR / "expression.yaml"]
JUDGE_FILES = [DATA_DIR / "judging" / "lexicon.yaml", DATA_DIR / "judging" / "reaction_lexicon.yaml",
               DATA_DIR / "judging" / "null_lines.yaml"]
PERSON_FILES = [DATA_DIR / "human_reactions.yaml", DATA_DIR / "adaptation" / "remarks.yaml",
                DATA_DIR / "adaptation" / "templates.yaml"]
STORY_FILES = sorted((DATA_DIR / "scenarios").glob("*.yaml"))
DOC = Path(__file__).resolve().parents[1] / "docs" / "voice.md"


def _words(text: str) -> list[str]:
    return re.findall(r"[a-z]+(?:'[a-z]+)?", text.lower().replace("\u2019", "'"))


def _strings(node, keys: bool = True) -> list[str]:
    if isinstance(node, str):
        return [node]
    if isinstance(node, dict):
        return [s for v in node.values() for s in _strings(v, keys)] + \
            ([k for k in node if isinstance(k, str)] if keys else [])
    if isinstance(node, list):
        return [s for v in node for s in _strings(v)]
    return []


def _generator_texts() -> list[str]:
    out = []
    for f in GENERATOR_FILES:
        for s in _strings(yaml.safe_load(f.read_text()), keys=False):  # wordings, not the names of acts or actions
            out.append(s.split("|")[0])
    return out


def _ngrams(words: list[str], n: int) -> set[tuple]:
    return {tuple(words[i:i + n]) for i in range(len(words) - n + 1)}


def test_no_four_words_of_the_papers_answers_in_a_phrase_file():
    story = load_scenario_file(DATA_DIR / "scenarios" / "exam_week.yaml")
    refs = [r.speech for sc in story.scenarios for r in (sc.reference or [])]
    assert len(refs) == 20
    paper = set().union(*(_ngrams(_words(r), 4) for r in refs))
    found = []
    for text in _generator_texts():
        clean = re.sub(r"\{\w+\}", " ", text)
        found += [" ".join(g) for g in _ngrams(_words(clean), 4) & paper]
    assert not found, f"phrase files copy the paper's answers: {sorted(set(found))}"


def _evaluator_phrases() -> set[str]:
    out = set()
    for f in JUDGE_FILES + PERSON_FILES:
        if f.exists():
            out |= {" ".join(_words(s)) for s in _strings(yaml.safe_load(f.read_text())) if len(_words(s)) >= 2}
    for f in STORY_FILES:
        data = yaml.safe_load(f.read_text())
        human = data.get("human") or {}
        lists = [human.get(k) or [] for k in ("helpful", "annoying", "likes")]
        for sc in data.get("scenarios") or []:
            h = sc.get("human") or {}
            g = sc.get("gold") or {}
            lists += [h.get(k) or [] for k in ("helpful", "annoying", "misread")]
            lists += [g.get(k) or [] for k in ("meaning_keywords", "misreading_keywords", "emotion_keywords")]
        out |= {" ".join(_words(s.replace("*", ""))) for lst in lists for s in lst if len(_words(s)) >= 2}
    return {p for p in out if p}


def shared_phrases() -> list[str]:
    """Phrases of two or more words of the judge's and the simulated person's lists that occur in a wording."""
    texts = [" " + " ".join(_words(clause)) + " " for t in _generator_texts()
             for clause in re.split(r"[.!?,;:]", re.sub(r"\{\w+\}", " ", t))]
    return sorted(p for p in _evaluator_phrases() if any(f" {p} " in t for t in texts))


def test_generator_and_evaluator_share_only_the_phrases_written_down():
    shared = shared_phrases()
    print("\nphrases the generator shares with the judge's and the simulated person's lists:")
    for p in shared:
        print(f"  {p}")
    doc = DOC.read_text()
    section = doc.split("## What the generator and the evaluator share", 1)[1].split("\n## ", 1)[0]
    listed = set(re.findall(r"`([^`]+)`", section))
    assert set(shared) <= listed, f"shared but not in docs/voice.md: {sorted(set(shared) - listed)}"


def test_phrase_files_name_no_story_object():
    objects = set()
    for f in STORY_FILES:
        data = yaml.safe_load(f.read_text())
        objects |= {o for o in (data.get("objects") or {})}
    objects -= {"jasmine_tea", "sparkling_juice", "ice_cream_bowl", "student_id", "door"}  # built-in names
    text = " ".join(_generator_texts()).lower()
    named = sorted(o for o in objects if re.search(rf"\b{re.escape(o.replace('_', ' '))}\b", text))
    assert not named, f"the generator's phrases name a story's own objects: {named}"
