"""The LLM-written share credits the LLM's own choices only, and its score follows its outcomes (issue 37)."""

from __future__ import annotations

from robochar.experiments.judging.scores import _scenario_metrics, llm_chose_action, rescore
from robochar.experiments.judging.judge import JudgeConfig


def _outcome(fit: float) -> dict:
    return {"meaning_shown": True, "misread_hits": [], "emotion_acknowledged": True, "facts_used_rate": 1.0,
            "action_fit": fit, "fits": True, "score": round((1 + 1 + fit + 1) / 4, 6), "asks_to_explain": False,
            "affect_words": [], "speaks_as_person": False, "meaning_margin": 0.2, "meaning_hits": ["x"],
            "emotion_hits": ["y"], "facts_used": {"f": True}}


def _row(prov: str, offered: list[str]) -> dict:
    j = {"outcome": _outcome(1.0), "llm_written": _outcome(1.0), "provenance": {"speech": "llm"},
         "meaning_threshold": 0.1, "null_pass_rate": 0.0, "null_n": 0}
    return {"scenario_id": "I", "judgement": j, "judgement_structure_only": None,
            "step": {"action": {"name": offered[0], "args": {}}, "provenance": {"action": prov, "speech": "llm"},
                     "action_candidates": [[n, 1.0] for n in offered] + [["speak_only", 0.1]], "llm_calls": []}}


def test_a_first_offer_chosen_among_several_is_the_llms_choice():
    assert llm_chose_action(_row("first_offer", ["pour", "dance", "wave"])["step"])
    assert not llm_chose_action(_row("first_offer", ["pour"])["step"])  # the only offer (and speak_only)
    assert llm_chose_action(_row("llm", ["pour"])["step"])
    assert not llm_chose_action(_row("repaired", ["pour", "dance"])["step"])


def test_the_llm_written_score_is_recomputed_when_the_action_earns_nothing():
    free = _scenario_metrics(_row("first_offer", ["pour", "dance"]), None, None, JudgeConfig())["llm_written"]
    only = _scenario_metrics(_row("first_offer", ["pour"]), None, None, JudgeConfig())["llm_written"]
    assert free["action_fit"] == 1.0 and free["score"] == 1.0
    assert only["action_fit"] == 0.0 and only["score"] == rescore(only) == 0.75
