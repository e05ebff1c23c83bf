"""Through the real pipeline (Character, run folder, metrics) with a scripted LLM: a robot whose speech is fluent
but wrong (it celebrates the sarcastic "That went so well.") scores below one whose speech reads it, and no better
than the structure-only reference robot of the same run."""

from __future__ import annotations

import pytest
from test_experiments import TEXTS, SchemaChatModel

from robochar.experiments import RunConfig, load_run, run_experiment

WRONG = "Wow, that is great news! Congratulations, you nailed it. Let's celebrate tonight!"
RIGHT = "Sounds like it didn't go well. I'm sorry, that is disappointing. You don't have to talk."


def scripted_run(tmp_path, speech: str, name: str) -> dict:
    chat = SchemaChatModel(texts={**TEXTS, "speech": speech})
    cfg = RunConfig(robot="bella", scenarios=["III"], arm=False, runs_dir=str(tmp_path), run_dir=str(tmp_path / name),
                    backend="scripted", judge_embeddings=False, lead="llm")  # the scripted "LLM" writes the speech
    return load_run(run_experiment(cfg, chat=chat))


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("scripted")
    return scripted_run(tmp, WRONG, "wrong"), scripted_run(tmp, RIGHT, "right")


def test_fluent_but_wrong_speech_scores_below_the_right_one(runs):
    wrong, right = (r["metrics"]["scenarios"]["III"] for r in runs)
    assert wrong["action"] == right["action"]  # the same pipeline, the same action: only the words differ
    if wrong["provenance"]["speech"] != "llm" and wrong["provenance"]["speech"] != "unknown":
        pytest.fail(f"the guard replaced the scripted speech: {wrong['provenance']}")
    assert wrong["ran"]["misread"] and not right["ran"]["misread"]
    assert wrong["ran"]["meaning_value"] == -1.0 and right["ran"]["meaning_value"] == 1.0
    assert wrong["ran"]["score"] < right["ran"]["score"]


def test_fluent_but_wrong_speech_is_no_better_than_structure_only(runs):
    wrong = runs[0]["metrics"]["scenarios"]["III"]
    if wrong["structure_only"] is None:
        pytest.skip("this pipeline does not trace the structure-only texts yet (step['structure_only'])")
    assert wrong["ran"]["score"] <= wrong["structure_only"]["score"]
