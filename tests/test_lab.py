"""robochar.lab: a live session on a scripted LLM with a real chromadb store and the real arm, and its widgets."""

from __future__ import annotations

import json

import pytest

from robochar.lab import LabConfig, LabSession, provenance
from robochar.perception import Perception

#: These tests exercise the LLM-written path with a scripted model (tests/test_lead.py and tests/test_voice.py test
#: the structure lead).
pytestmark = pytest.mark.usefixtures("llm_leads")

SARCASM = ("That went so well.", "Looks concerned and speaks in a dry and flat voice.")
HAPPY = ("I passed! I actually passed the fluids final!", "Beaming, bouncing on her toes.")
CUSTOM_TRAITS = {"openness": "High", "conscientiousness": "Low", "extraversion": "Medium-high",
                 "agreeableness": "High", "neuroticism": "Medium-low"}


def appraisal_reply(emotion: str) -> str:
    return json.dumps({"literal_meaning": "The exam went well.", "intended_meaning": "Her exam went badly.",
                       "human_emotion": emotion, "relevance_to_goals": "low", "relevance_to_human": "high",
                       "goal_congruence": "negative", "certainty": "medium", "agency": "circumstance",
                       "coping_potential": "medium", "controllability": "low", "urgency": "medium",
                       "norm_compatibility": "neutral"})


def action_reply(speech: str, action: dict | None = None) -> str:
    return json.dumps({"thought": "Her flat voice says the exam did not go well at all.",
                       "action": action or {"name": "slide_plate", "object": "ice_cream_bowl"}, "speech": speech})


def top_emotion(utterance: str, cues: str) -> str:
    from robochar.percept import Percept

    return Perception().perceive(Percept("Ella", utterance, cues)).emotion


SPEAK = {"name": "speak_only"}  # offered in every turn without an agreed offer; slide_plate to a person who seems down
# "I passed!" reads as relief, which a tea meets, and a seed memory proposes her favourite tea: offered alone
CELEBRATE = {"name": "brew_drink", "drink": "jasmine_tea"}


def replies_for(*turns) -> list[str]:
    """Appraisal and action replies for (percept, speech[, action]) turns."""
    out = []
    for (utterance, cues), speech, *action in turns:
        out += [appraisal_reply(top_emotion(utterance, cues)), action_reply(speech, *action)]
    return out


def session(tmp_path, **kw) -> LabSession:
    cfg = dict(robot="custom", traits=CUSTOM_TRAITS, name="Iris", backend="scripted", arm=False, meshcat=False,
               runs_dir=str(tmp_path), run_id="lab-test", seed=3)
    cfg.update(kw)
    return LabSession(LabConfig(**cfg))


def test_two_turns_show_perception_memories_mood_and_provenance(tmp_path):
    replies = replies_for((SARCASM, "Rough one? I saved you some ice cream for emergencies."),
                          (HAPPY, "That is wonderful news, I am so proud of you!", CELEBRATE))
    replies.append(json.dumps({"drop": [], "insight": "", "insight_evidence": []}))
    s = session(tmp_path, scripted_replies=replies)
    assert s.profile.traits.as_labels() == CUSTOM_TRAITS and s.profile.name == "Iris"
    first = s.turn(*SARCASM)
    assert first.perception["sarcasm"] is True and first.perception["cue_terms"]
    assert first.emotion["name"] and first.emotion["describe"].startswith(first.emotion["name"])
    assert first.action == {"name": "slide_plate", "args": {"object": "ice_cream_bowl"}, "fallback_reason": None}
    assert first.provenance == {"speech": "llm", "thought": "llm", "intended_meaning": "llm"}
    assert first.speech.startswith("Rough one?")
    # exam week's seed memories are retrieved, best first, with their score components
    scores = [m["score"] for m in first.memories]
    assert first.memories and scores == sorted(scores, reverse=True)
    assert all(m["id"].startswith("seed-") for m in first.memories)
    second = s.turn(*HAPPY)
    assert second.time == "Day 1 18:15" and not second.perception["sarcasm"]
    assert any(m["kind"] == "episodic" for m in second.memories)  # the first turn is now a memory
    assert [label for label, _ in s.mood_history] == ["baseline", "turn 1", "turn 2"]
    assert s.mood_history[1][1] != s.mood_history[0][1]

    rows = [json.loads(line) for line in (tmp_path / "lab-test" / "trace.jsonl").read_text().splitlines()]
    assert [r["step"]["speech"] for r in rows] == [first.speech, second.speech]
    config = json.loads((tmp_path / "lab-test" / "config.json").read_text())
    assert config["seed"] == 3 and config["git_sha"] and config["profile"]["name"] == "Iris"
    assert len((tmp_path / "lab-test" / "llm_calls.jsonl").read_text().splitlines()) == 4

    memories = s.memories()
    episodes = [m["id"] for m in memories if m["kind"] == "episodic" and m["id"].startswith("ep-")]
    assert len(episodes) == 2  # the two turns (the seed file has episodes of last semester too)
    s.reflect()
    assert s.reflections[0]["llm_calls"] >= 1
    removed = s.forget(episodes[0])
    assert episodes[0] in [r["id"] for r in removed]
    assert episodes[0] not in [m["id"] for m in s.memories()]
    with pytest.raises(ValueError, match="no memory with id 'nope'"):
        s.forget("nope")
    s.close()


def test_ablations_and_bad_settings(tmp_path):
    s = session(tmp_path, ablation="no_memory+no_emotion",
                scripted_replies=[json.dumps({"literal_meaning": "The exam went well.",
                                              "intended_meaning": "The exam went well.", "relevance_to_goals": "low",
                                              "relevance_to_human": "high", "goal_congruence": "positive",
                                              "certainty": "medium", "agency": "circumstance",
                                              "coping_potential": "medium", "controllability": "low",
                                              "urgency": "low", "norm_compatibility": "neutral"}),
                                  action_reply("Great to hear!", {"name": "speak_only"})])
    view = s.turn(*SARCASM)
    assert s.store is None and s.memories() == [] and view.memories == []
    assert view.perception == {} and view.emotion == {} and s.mood_history == []
    with pytest.raises(ValueError, match="no memory"):
        s.forget("x")
    with pytest.raises(ValueError, match="neuroticism"):
        session(tmp_path, traits={k: v for k, v in CUSTOM_TRAITS.items() if k != "neuroticism"})
    with pytest.raises(ValueError, match="Medium-high"):
        session(tmp_path, traits={**CUSTOM_TRAITS, "openness": "Huge"})
    with pytest.raises(ValueError, match="backend 'gpt' unknown; allowed: local"):
        LabConfig(backend="gpt")
    with pytest.raises(ValueError, match="no_memory"):
        LabConfig(ablation="no_brain")
    with pytest.raises(TypeError, match="utterance must be a str"):
        s.turn(None)


def test_provenance_from_the_trace_field_or_the_notes():
    step = {"notes": ["speech composed from structure: the LLM's text echoes the prompt"], "llm_calls": [],
            "appraisal": {"source": "llm"}}
    assert provenance(step) == {"speech": "composed", "thought": "llm", "intended_meaning": "llm"}
    step = {"notes": ["intended meaning read from perception: the LLM's ..."], "appraisal": {"source": "fallback"}}
    assert provenance(step)["intended_meaning"] == "fallback"
    given = {"speech": "fallback", "thought": "composed", "intended_meaning": "llm"}
    assert provenance({"provenance": given, "notes": [], "appraisal": {}}) == given


def test_widgets_drive_the_session_with_the_arm(tmp_path):
    from robochar.lab.app import LabApp

    app = LabApp(LabConfig(backend="scripted", runs_dir=str(tmp_path), meshcat=False,
                           scripted_replies=replies_for((SARCASM, "I saved you some ice cream."))))
    app.robot.value = "bella"
    assert app.traits["openness"].layout.display == "none"  # trait controls only for a custom robot
    app.start_button.click()
    assert app.session.profile.name == "Bella" and not app.say_button.disabled
    app.utterance.value, app.cues.value = SARCASM
    app.say_button.click()
    html = app.log.children[0].value
    assert "I saved you some ice cream." in html and "robochar-speech" in html and "LLM-written" in html
    assert app.session.views[0].arm["success"] is True  # the arm performed slide_plate
    assert "robochar-emotion" in app.status.value
    assert app.mood_img.value[:8] == b"\x89PNG\r\n\x1a\n" and len(app.mood_img.value) > 5_000  # the mood plot
    assert "seed-" in app.mem_list.value
    app.close()


def test_notebook_paths_are_the_project_roots_whatever_the_cwd(tmp_path, monkeypatch):
    from robochar import PROJECT_ROOT
    from robochar.util.paths import project_path, shown

    monkeypatch.chdir(tmp_path)
    assert project_path("runs/lab") == PROJECT_ROOT / "runs" / "lab"
    assert project_path(tmp_path / "x") == tmp_path / "x"
    assert shown(PROJECT_ROOT / "figures" / "a.png") == "figures/a.png"
    with pytest.raises(ValueError, match="give a path"):
        project_path("")
