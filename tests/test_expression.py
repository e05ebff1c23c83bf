"""The text guard rejects what the small model echoes from its prompt; composition covers every action and emotion."""

import dataclasses

import numpy as np
import pytest

from robochar.actions import load_action_space
from robochar.emotion import EMOTION_PAD
from robochar.expression import (CopyGuardConfig, compose_meaning, compose_speech, compose_thought, content_segments,
                                 copied_fraction, cut_at_word, echo_fraction, is_copy, load_phrases, settle_texts,
                                 unusable_reason)
from robochar.prompts import render

PROMPT = render("action", percept='Ella: [Looks concerned and stressed.] "It\'s just too much."', note="",
                appraisal_line=render("action_appraisal", appraisal="Meaning: stressed."), affect=render("action_affect", emotion="concern (0.6)", mood="calm"),
                feel=render("action_feel").rstrip(), memories="(none)", speech_field=render("speech_field", speaker="Ella"),
                actions="- brew_drink(drink): Brew a hot drink.", speaker="Ella")

# Seen on the embedded SmolLM2-135M in a recorded sweep.
ECHOES = [
    "What you say to Ella, in your speaking style, one to three short sentences.",
    "Your thought process in the first person, two or three short sentences: what you detect in Ella.",
    "Reply with {",
    "}\n}\n\nThe most task-relevant first operation is to fetch a dish",
    "1082974356-jenkins.jpg",
    # Passed the guard in the recorded sweep of issue 9; they are instructions, not text.
    "your speech to Ella, one to three sentences:",
    "I will speak to Ella, in my speaking style.",
    "What the simulated person says next, one or two short sentences.",
    "Two or three sentences about what you detect",
]
REAL_SPEECH = [
    "Fluids is tough, but Mike's questions have patterns. You eat first.",
    "Tea first.",
    "For emergency mood repairs. You don't have to talk, Ella.",
]


@pytest.mark.parametrize("text", ECHOES)
def test_echoed_instructions_are_unusable(text):
    assert unusable_reason(text, PROMPT) is not None


@pytest.mark.parametrize("text", REAL_SPEECH)
def test_the_papers_own_lines_are_usable(text):
    assert unusable_reason(text, PROMPT) is None


def test_echo_fraction_counts_shared_ngrams():
    assert echo_fraction("a b c d e", "x a b c d e y", n=4) == 1.0
    assert echo_fraction("a b c d e", "a b c x d e", n=4) == 0.0
    assert echo_fraction("short", "short", n=4) == 0.0


def test_phrases_cover_every_action_and_emotion_family():
    from robochar.expression.realize import load_voice

    assert set(load_action_space().actions) <= set(load_voice()["actions"])   # a line, or [] for a silent action
    assert set(EMOTION_PAD) <= set(load_phrases()["feelings"])


def test_composed_speech_names_the_person_and_the_action_arguments():
    rng = np.random.default_rng(0)
    speech = compose_speech("Ella", "concern", "brew_drink", {"drink": "jasmine_tea"}, rng)
    assert "jasmine tea" in speech and unusable_reason(speech, PROMPT) is None
    named = [compose_speech("Ella", "concern", "brew_drink", {"drink": "jasmine_tea"}, np.random.default_rng(s),
                            human_emotion="stressed", valence=-0.5) for s in range(8)]
    assert any("Ella" in t for t in named) and all(t.count("Ella") <= 1 for t in named)


ROBOTIC = ["statement received", "acknowledged", "awaiting", "input", "detected", "executing", "procedure", "noted"]


@pytest.mark.parametrize("action", sorted(load_action_space().actions))
def test_the_emotionless_robot_composes_the_same_plain_speech(action):
    """Without emotion the same phrase set is used (the neutral opener), never a procedural status message."""
    space = load_action_space()
    args = {a: (spec.default if spec.default is not None else "plate") for a, spec in space.actions[action].arguments.items()}
    speech = compose_speech("Ella", None, action, args, np.random.default_rng(0))
    assert speech == compose_speech("Ella", "neutral", action, args, np.random.default_rng(0))
    assert not [w for w in ROBOTIC if w in speech.lower()], speech
    assert "literal" not in load_phrases()


def test_composed_thought_has_the_papers_shape():
    thought = compose_thought("Ella", "disappointed", True, "the exam went badly", "concern", 0.7,
                              "Brew a hot drink in the teapot.", ("agreeableness", "High"))
    assert thought.startswith("I detect that Ella is disappointed and the words are sarcastic")
    assert "strongly concern" in thought and "high agreeableness" in thought
    assert thought.endswith("I will brew a hot drink in the teapot.")
    plain = compose_thought("Ella", None, False, "Ella means what the words say: 'That went so well'", None, 0.0,
                            "Stir the pot.", ("agreeableness", "High"))
    assert plain.startswith("I understand Ella this way:") and plain.endswith("given my high agreeableness.")
    assert not [w for w in ROBOTIC if w in plain.lower()]


def test_composed_meaning_reads_sarcasm_and_takes_words_at_face_value_without_perception():
    assert compose_meaning("Ella", "That went so well.", "disappointed", True).startswith("sarcasm")
    assert "sarcasm" not in compose_meaning("Ella", "Mike curved me!", "excited", False)
    assert compose_meaning("Ella", "That went so well.", None, False) == "Ella means what the words say: 'That went so well'"


@pytest.mark.parametrize("limit", [10, 25, 37, 60, 200])
def test_a_cut_text_ends_at_a_word_boundary(limit):
    text = "I detect that Ella is disappointed and the words are sarcastic: the exam went badly."
    cut = cut_at_word(text, limit)
    assert len(cut) <= limit and text.startswith(cut)
    assert len(cut) == len(text) or not text[len(cut)].isalnum()  # the next character is not inside a word
    assert cut == text or cut[-1] not in " ,;:"


def test_settled_texts_keep_the_llms_usable_text_and_compose_the_rest():
    composed = {"speech": "Here is a cup of tea, Ella.", "thought": "Ella seems stressed; I brew tea."}
    speech = REAL_SPEECH[0] + " " + REAL_SPEECH[0]  # a looping reply: the repeat is dropped
    notes = []
    texts, provenance = settle_texts({"speech": speech, "thought": ECHOES[1]}, composed, PROMPT,
                                     {"speech": 40, "thought": 200}, notes)
    assert provenance == {"speech": "llm", "thought": "composed"}
    assert texts["thought"] == composed["thought"] and len(notes) == 1 and notes[0].startswith("thought composed")
    assert texts["speech"] == cut_at_word(REAL_SPEECH[0], 40) and len(texts["speech"]) <= 40
    texts, provenance = settle_texts({"speech": ECHOES[0]}, composed, PROMPT, {"speech": 180}, notes, failed=True)
    assert provenance == {"speech": "fallback"} and texts["speech"] == composed["speech"]


# ---- copies of the pipeline's composed readings (provenance "copied")
#: The readings of two recorded turns (embedded SmolLM2-135M), as their action prompts held them.
SARCASM_READINGS = ("Your appraisal: Meaning: sarcasm: 'That went so well' means the opposite; Ella is stressed The "
                    "words are sarcastic. Their emotion: stressed (valence -0.67). Goal congruence -0.60, relevance "
                    "to them 0.80, urgency 0.40, caused by circumstance.")
EMOTION_FIELD = "- human_emotion: the person's emotion, one of the candidates named at the end."
#: Recorded speeches that passed the guard but copy the readings of their prompt.
RECORDED_COPIES = [
    ("The words are sarcastic, and I'm not sure how to explain it.", SARCASM_READINGS),
    ("The person's emotion is stressed, their goal congruence is sarcasm and their mood is calm and happy.",
     f"{EMOTION_FIELD}\n{SARCASM_READINGS}\nYour mood: relaxed (pleasure +0.10, arousal -0.15, dominance +0.80)"),
]


@pytest.mark.parametrize("text,readings", RECORDED_COPIES)
def test_recorded_copies_of_the_readings_are_copies(text, readings):
    assert unusable_reason(text, readings) is None          # the echo guard lets them through
    assert copied_fraction(text, readings) >= CopyGuardConfig().max_copied_fraction
    assert is_copy(text, readings)


def test_topical_speech_in_its_own_words_is_not_a_copy():
    readings = "sarcasm: 'That went so well' means the opposite; Ella is stressed"
    for speech in ("Sorry the exam went badly, Ella. Tea?", "So the exam did not go well? Sit down, I'll make tea.",
                   "You sound stressed. Tea first, then we talk."):
        assert copied_fraction(speech, readings) == 0.0 and not is_copy(speech, readings), speech
    assert not is_copy("Sorry the exam went badly, Ella. Tea?", SARCASM_READINGS)


def test_stopword_only_overlaps_are_not_copies():
    readings = "It is what it is, and you are not the one who has to do it all on your own."
    for text in ("It is what it is.", "You are not alone, and it is not all on you.", "I am here for you."):
        assert copied_fraction(text, readings) == 0.0 and not is_copy(text, readings), text


def test_content_words_drop_stopwords_and_possessives_and_split_underscores():
    assert content_segments("The person's human_emotion: stressed (valence -0.67). Tea?") == [
        ["person", "human", "emotion", "stressed", "valence", "0.67"], ["tea"]]
    # n-grams never span a sentence end: "...sarcastic. Words..." shares nothing with "sarcastic words"
    assert copied_fraction("It is sarcastic. Words fail me.", "sarcastic words") == 0.0


def test_copy_bounds_are_configurable_and_others_are_not_counted():
    text, readings = RECORDED_COPIES[0]
    assert copied_fraction(text, readings) == pytest.approx(0.5)  # words sarcastic | sure explain
    assert not is_copy(text, readings, CopyGuardConfig(max_copied_fraction=0.6))
    assert not is_copy(text, readings, CopyGuardConfig(min_shared_ngrams=2))
    # a bigram also found where the LLM may take it from (a memory, the person's words) is not counted as copied
    assert not is_copy(text, readings, others="Ella said the words are sarcastic ones.")
    with pytest.raises(dataclasses.FrozenInstanceError):
        CopyGuardConfig().ngram = 3


def test_settled_texts_tag_a_copy_and_keep_it_as_written():
    composed = {"speech": "Here is a cup of tea, Ella.", "thought": "Ella seems stressed; I brew tea."}
    copy, _ = RECORDED_COPIES[0]
    notes = []
    texts, provenance = settle_texts({"speech": copy, "thought": "Tea will help her more than words now."},
                                     composed, PROMPT, {"speech": 180, "thought": 200}, notes,
                                     readings=SARCASM_READINGS)
    assert provenance == {"speech": "copied", "thought": "llm"} and texts["speech"] == copy
    assert notes == ["speech copies the pipeline's composed text (fraction 0.50)"]
    # without readings there is no copy check (the old behaviour)
    assert settle_texts({"speech": copy}, composed, PROMPT, {"speech": 180}, [])[1] == {"speech": "llm"}


def test_speech_narrating_about_the_person_is_composed_instead():
    from robochar.expression import settle_texts

    notes = []
    texts, prov = settle_texts({"speech": "She smiled at the person, and they said: 'I'm so glad you're here.'"},
                               {"speech": "Hi, Ella!"}, "prompt", {"speech": 200}, notes)
    assert prov["speech"] == "composed" and texts["speech"] == "Hi, Ella!"
    assert "narrates about the person" in notes[0]
    texts, prov = settle_texts({"speech": "I saved you some ice cream, Ella."}, {"speech": "Hi, Ella!"}, "prompt",
                               {"speech": 200}, [])
    assert prov["speech"] == "llm"
