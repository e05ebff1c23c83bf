"""The text guard rejects what the small model echoes from its prompt; composition covers every action and emotion."""

import numpy as np
import pytest

from robochar.actions import load_action_space
from robochar.emotion import EMOTION_PAD
from robochar.expression import (compose_speech, compose_thought, echo_fraction, load_phrases,
                                 meaning_from_perception, unusable_reason)
from robochar.prompts import render

PROMPT = render("action", percept='Ella: [Looks concerned and stressed.] "It\'s just too much."', note="",
                appraisal="Meaning: stressed.", emotion="concern (0.6)", mood="calm", memories="(none)",
                actions="- brew_drink(drink): Brew a hot drink.", speaker="Ella")

# Seen on the embedded SmolLM2-135M in a recorded sweep.
ECHOES = [
    "What you say to Ella, in your speaking style, one to three short sentences.",
    "Your thought process in the first person, two or three short sentences: what you detect in Ella.",
    "Reply with {",
    "}\n}\n\nThe most task-relevant first operation is to fetch a dish",
    "1082974356-jenkins.jpg",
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
    phrases = load_phrases()
    assert set(load_action_space().actions) <= set(phrases["actions"])
    assert set(EMOTION_PAD) <= set(phrases["openers"])


def test_composed_speech_names_the_person_and_the_action_arguments():
    rng = np.random.default_rng(0)
    speech = compose_speech("Ella", "concern", "brew_drink", {"drink": "jasmine_tea"}, rng)
    assert "Ella" in speech and "jasmine tea" in speech and unusable_reason(speech, PROMPT) is None
    literal = compose_speech("Ella", None, "fetch", {"object": "plate"}, rng, literal=True)
    assert literal.startswith("Statement received.") and "fetch" in literal


def test_composed_thought_has_the_papers_shape():
    thought = compose_thought("Ella", "disappointed", True, "the exam went badly", "concern", 0.7,
                              "Brew a hot drink in the teapot.", ("agreeableness", "High"))
    assert thought.startswith("I detect that Ella is disappointed and the words are sarcastic")
    assert "strongly concern" in thought and "high agreeableness" in thought
    assert thought.endswith("I will brew a hot drink in the teapot.")
    log = compose_thought("Ella", None, False, "", None, 0.0, "Stir the pot.", None, literal=True,
                          literal_meaning="That went so well.")
    assert log.startswith("Detected auditory input: That went so well.")


def test_meaning_from_perception_reads_sarcasm():
    assert meaning_from_perception("Ella", "That went so well.", "disappointed", True).startswith("sarcasm")
    assert "sarcasm" not in meaning_from_perception("Ella", "Mike curved me!", "excited", False)
