"""The reaction readers (rubric docs/reactions.md): the rule reader's order, negation and bare-politeness handling,
its lexicon's validation, that the committed agreement with the hand labels is what it computes; the LLM reader's
fixed rubric prompt, what it is shown, and its reply validation (a scripted chat model)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from robochar import DATA_DIR
from robochar.experiments.judging.reaction_agreement import (LabelledReactionsError, evaluate_reactions, load_reactions,
                                                     report_lines)
from robochar.experiments.judging.llm_reaction_reader import READER_STAGE, LLMReactionReader, reaction_messages
from robochar.experiments.judging.reaction_judge import (LABELS, ReactionLexiconError, load_reaction_lexicon,
                                                 read_reaction)
from robochar.llm import LLMOutputError, make_chat_model, read_call_log
from robochar.prompts import read, render

AGREEMENT = DATA_DIR / "judging" / "agreement"


@pytest.mark.parametrize("cues, words, label, rule", [
    # a cue of annoyance wins over polite words, and over a better cue
    ("Looks annoyed.", "Thanks, that's lovely.", "unhelpful", "cue_worse"),
    ("Smiles, then frowns.", "Okay.", "unhelpful", "cue_worse"),
    # words that correct what she got win over a better cue
    ("Looks happier.", "Thank you! Hm. I'd rather have tea.", "unhelpful", "words_reject"),
    ("Brightens a little.", "Some cocoa would be nice.", "unhelpful", "words_reject"),
    ("Relaxes.", "Okay.", "helpful", "cue_better"),
    ("Remains happy.", "Cocoa is my favourite.", "helpful", "words_welcome"),
    # bare politeness and no change: neither
    ("Remains happy.", "Yeah, okay. Thanks.", "neutral", "none"),
    ("Still looks concerned.", "", "neutral", "none"),
    # a negated welcome is no welcome
    ("Remains happy.", "That is not great.", "neutral", "none"),
])
def test_the_rubric_order_decides(cues, words, label, rule):
    r = read_reaction(cues, words)
    assert (r.label, r.rule) == (label, rule)
    assert r.helpful is (label == "helpful") and r.label in LABELS


def test_a_star_matches_any_ending_and_a_tilde_one_to_three_words():
    assert read_reaction("Laughing.", "").label == "helpful"
    assert read_reaction("Remains happy.", "Some hot buttered toast would be nice.").label == "unhelpful"
    assert read_reaction("Remains happy.", "Some of the very best hot toast would be nice.").label == "neutral"


def test_a_bad_lexicon_names_the_field(tmp_path):
    path = tmp_path / "lex.yaml"
    raw = (DATA_DIR / "judging" / "reaction_lexicon.yaml").read_text(encoding="utf-8")
    path.write_text(raw.replace("negation_window: 3", "negation_window: -1"), encoding="utf-8")
    with pytest.raises(ReactionLexiconError, match="negation_window"):
        load_reaction_lexicon(path)
    path.write_text("version: 1\ncues_worse: [annoyed]\n", encoding="utf-8")
    with pytest.raises(ReactionLexiconError, match="'cues_better' is missing; required"):
        load_reaction_lexicon(path)


def test_labelled_reactions_are_validated(tmp_path):
    with pytest.raises(LabelledReactionsError, match="allowed: dev, test, written, written2"):
        load_reactions("train")
    (tmp_path / "dev.yaml").write_text("- {id: a, situation: {}, robot: {}, reaction: {cues: x, words: y}, "
                                       "label: good}\n", encoding="utf-8")
    with pytest.raises(LabelledReactionsError, match="field 'label' is 'good'; allowed: helpful"):
        load_reactions("dev", tmp_path)
    assert all(it["label"] in LABELS for p in ("dev", "test", "written", "written2") for it in load_reactions(p))


@pytest.mark.parametrize("part", ["test", "written", "written2"])
def test_the_committed_agreement_is_what_the_current_reader_computes(part):
    """data/judging/agreement/reaction_v2_<part>.json (docs/reactions.md) is the current reader's verdict on the
    hand labels: a change to the reader or the lexicon fails here until it is scored again
    (python benchmarks/reactions.py --part <part> --out ...)."""
    saved = json.loads((AGREEMENT / f"reaction_v2_{part}.json").read_text(encoding="utf-8"))
    res = evaluate_reactions(load_reactions(part))
    again = json.loads(json.dumps({"reader": f"rule v{load_reaction_lexicon().version}", "parts": {part: res}},
                                  sort_keys=True))
    assert again == saved
    assert report_lines(part, res)[0] == f"part {part}: n = {res['n']}"


# --- the LLM reader (robochar/experiments/judging/llm_reaction_reader.py): prompt, reply validation, agreement plumbing ----

DOCS = Path(__file__).resolve().parents[1] / "docs" / "reactions.md"
ITEM = {"id": "t-1", "source": "SECRET_SOURCE", "category": "SECRET_CATEGORY", "label": "helpful",
        "note": "SECRET_NOTE", "situation": {"title": "Coming home tired", "her_words": "Long day.",
                                              "her_cues": "Drops her bag."},
        "robot": {"speech": "Sit down, I'll make cocoa.", "action": "brew_drink", "args": {"drink": "cocoa"},
                  "arm_did_it": True},
        "reaction": {"cues": "Her shoulders drop.", "words": "Oh, that's just the thing."}}


def _reply(label="helpful", **extra) -> str:
    return json.dumps({"reason": "Her shoulders drop and she welcomes the cocoa.", "label": label, **extra})


def test_the_readers_rubric_is_the_rubric_of_docs_reactions_md():
    section = re.search(r"^## The rubric[^\n]*\n(.*?)(?=^## |\Z)", DOCS.read_text(encoding="utf-8"), re.S | re.M)
    copy = re.search(r"<rubric>\n(.*?)\n</rubric>", read("reaction_system"), re.S)
    assert section and copy
    assert " ".join(copy.group(1).split()) == " ".join(section.group(1).split()), "reaction_system.txt drifted"
    assert render("reaction_system") == read("reaction_system")


def test_the_llm_reader_sees_what_a_labeller_reads_and_nothing_of_the_label():
    reader = LLMReactionReader(make_chat_model("scripted", replies=[_reply()]))
    r = reader.read_item(ITEM)
    assert (r.label, r.rule, r.evidence) == ("helpful", "llm", ("Her shoulders drop and she welcomes the cocoa.",))
    (call,) = reader.llm.calls
    assert call.stage == READER_STAGE
    system, user = (content for _, content in call.messages)
    assert "**helpful**" in system and "**unhelpful**" in system
    for shown in ("Coming home tired", "Long day.", "Drops her bag.", "Sit down, I'll make cocoa.",
                  "brew_drink(drink=cocoa)", "carried out by the arm: yes", "Her shoulders drop.",
                  "Oh, that's just the thing."):
        assert shown in user, shown
    assert "SECRET_" not in system + user


def test_a_bad_llm_reply_is_repaired_then_raises_the_typed_error_with_the_raw_text_logged(tmp_path):
    reader = LLMReactionReader(make_chat_model("scripted", replies=[_reply("great"), _reply("unhelpful")]),
                               call_log=tmp_path / "calls.jsonl")
    assert reader.read_item(ITEM).label == "unhelpful"
    assert [r["ok"] for r in read_call_log(tmp_path / "calls.jsonl")] == [False, True]
    bad = ["It helped!", _reply("yes"), _reply(extra=1)]
    reader = LLMReactionReader(make_chat_model("scripted", replies=bad), call_log=tmp_path / "bad.jsonl")
    with pytest.raises(LLMOutputError) as err:
        reader.read_item(ITEM)
    assert err.value.stage == READER_STAGE and err.value.raw_text == bad[-1]
    assert [r["raw"] for r in read_call_log(tmp_path / "bad.jsonl")] == bad
    with pytest.raises(KeyError, match="field 'reaction' is missing"):
        reaction_messages({"id": "x", "situation": {}, "robot": {}})
    with pytest.raises(ValueError, match="field 'backend' is 'gpt4'; allowed"):
        LLMReactionReader("gpt4")


def test_the_agreement_of_a_scripted_llm_reader_is_computed_from_its_labels():
    items = load_reactions("dev")[:6]
    replies = [_reply(it["label"]) for it in items[:3]] + [_reply("neutral")] * 3
    reader = LLMReactionReader(make_chat_model("scripted", replies=replies))
    res = evaluate_reactions(items, reader.read_item)
    assert [r["judged"] for r in res["items"]] == [it["label"] for it in items[:3]] + ["neutral"] * 3
    assert res["n"] == 6 and re.match(r"part dev: n = 6", report_lines("dev", res)[0])
