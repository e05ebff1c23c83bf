"""The speech generator: style from the trait levels, content from what the robot understood, overgenerate and
select (robochar.expression.{style,understanding,content,realize,select,voice}).

The situations here are written for these tests (a person named Noor, a neighbour, a dentist, a driving test):
none is a turn of a project story.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from robochar.expression.select import SelectConfig, speak
from robochar.expression.style import MARKERS, TRAITS, style_for
from robochar.expression.understanding import (Memory, Reading, event_phrase, names_in, to_second_person,
                                               understand)
from robochar.expression.voice import Voice, reading_for
from robochar.personality import load_personality

MID = {t: 0.5 for t in TRAITS}


def levels(**kw):
    return {**MID, **kw}


MEMS = [Memory(id="f1", text="Sam teaches Noor's driving lessons.", subject="Sam", relation="teacher"),
        Memory(id="f2", text="Noor's favourite drink is sparkling juice.", subject="Noor", relation="likes",
               object="sparkling_juice"),
        Memory(id="e1", kind="episodic", speaker="Noor", source="turn", valence=-0.6, hours=30.0, text="...",
               said="I'm so scared of my driving test tomorrow.")]

SITUATIONS = [
    dict(utterance="I failed it again.", emotion="disappointed", valence=-0.6, action="brew_drink",
         args={"drink": "jasmine_tea"}),
    dict(utterance="Guess what? I passed!", emotion="excited", valence=0.7, action="pour",
         args={"drink": "sparkling_juice", "container": "glass"}),
    dict(utterance="Hi there.", act="greeting", emotion="tired", valence=-0.3, states=["tired"],
         action="serve_dish", args={"object": "plate"}),
    dict(utterance="Right, I'm off to the dentist.", act="farewell", emotion="nervous", valence=-0.4,
         action="speak_only"),
    dict(utterance="Sam came round earlier.", emotion="neutral", valence=0.0, action="tap_counter",
         args={"times": 2}),
]


def speeches(lv, n_seeds=6):
    style = style_for(lv)
    out = []
    for i, sit in enumerate(SITUATIONS):
        for seed in range(n_seeds):
            r = understand(Reading(speaker="Noor", recalled=3, **sit), MEMS, {"Sam": [MEMS[0]]})
            out.append(speak(r, style, np.random.default_rng([seed, i])))
    return out


def share(spoken, marker):
    return np.mean([marker in s.markers for s in spoken])


# ---------------------------------------------------------------------------------------------------- style
def test_style_is_a_function_of_the_levels_only():
    caleb = load_personality("Caleb")
    assert style_for(caleb.traits.as_unit()).rates == style_for(dict(caleb.traits.as_unit())).rates
    assert style_for(None).rates == style_for(MID).rates
    assert set(style_for(MID).rates) == set(MARKERS)


@pytest.mark.parametrize("trait, marker, sign", [
    ("extraversion", "excl", 1), ("agreeableness", "warm", 1), ("agreeableness", "blunt", -1),
    ("neuroticism", "worry", 1), ("neuroticism", "calm", -1), ("conscientiousness", "plan", 1),
    ("openness", "novel", 1), ("openness", "routine", -1)])
def test_each_rate_moves_with_its_trait(trait, marker, sign):
    rates = [style_for(levels(**{trait: v})).rates[marker] for v in (0.0, 0.25, 0.5, 0.75, 1.0)]
    diffs = np.diff(rates) * sign
    assert (diffs >= 0).all() and rates[-1] != rates[0]


def test_bad_levels_are_refused_naming_the_trait():
    with pytest.raises(ValueError, match="extraversion"):
        style_for({t: v for t, v in MID.items() if t != "extraversion"})
    with pytest.raises(ValueError, match="neuroticism.*\\[0, 1\\]"):
        style_for(levels(neuroticism=1.5))


# ---------------------------------------------------------------------------------------------------- the same content, other levels
@pytest.mark.parametrize("trait, marker", [
    ("extraversion", "excl"), ("agreeableness", "warm"), ("neuroticism", "worry"), ("conscientiousness", "plan"),
    ("openness", "novel")])
def test_the_same_content_reads_differently_along_the_trait(trait, marker):
    high, low = speeches(levels(**{trait: 1.0})), speeches(levels(**{trait: 0.0}))
    assert share(high, marker) > share(low, marker) + 0.3


def test_extraverts_say_more_and_exclaim_more():
    high, low = speeches(levels(extraversion=1.0)), speeches(levels(extraversion=0.0))
    words = lambda sp: np.mean([len(s.text.split()) for s in sp])  # noqa: E731
    bangs = lambda sp: np.mean([s.text.count("!") for s in sp])  # noqa: E731
    assert words(high) > words(low) * 1.3
    assert bangs(high) > bangs(low) + 0.5


def test_only_a_playful_character_teases():
    playful = levels(agreeableness=0.0, extraversion=1.0, openness=1.0)
    kind = levels(agreeableness=1.0, extraversion=0.5, openness=0.5)
    assert style_for(playful).teases and not style_for(kind).teases
    assert share(speeches(kind), "tease") == 0.0
    assert share(speeches(playful), "tease") > 0.3


def test_care_comes_only_after_a_joke_and_no_joke_is_about_the_person():
    style = style_for(levels(agreeableness=0.0, extraversion=1.0, openness=1.0))
    for seed in range(20):
        r = understand(Reading(speaker="Noor", recalled=3, **SITUATIONS[0]), MEMS)
        sp = speak(r, style, np.random.default_rng(seed))
        if "care" in sp.acts:
            assert "tease_bad" in sp.acts and sp.acts.index("care") > sp.acts.index("tease_bad")
        assert not re.search(r"\byour (face|frown|mood)\b|\bthat face\b", sp.text, re.IGNORECASE), sp.text


def test_the_person_is_named_at_most_once_and_never_a_sentence_twice():
    for sp in speeches(levels(extraversion=1.0, agreeableness=1.0)):
        assert sp.text.count("Noor") <= 1
        sentences = re.split(r"(?<=[.!?])\s+", sp.text)
        assert len(sentences) == len(set(sentences))


# ---------------------------------------------------------------------------------------------------- understanding
def test_memory_is_said_to_the_person():
    assert to_second_person("Noor's sister lives in Oslo.", "Noor") == "your sister lives in Oslo."
    assert to_second_person("She always forgets her keys.", "Noor") == "You always forget your keys."
    assert to_second_person("Noor is allergic to nuts; she has an inhaler.", "Noor") == \
        "you are allergic to nuts; you have an inhaler."
    assert to_second_person("Sam watches Noor's cat.", "Noor") == "Sam watches your cat."


def test_names_and_events_are_read_generally():
    assert names_in("Sam came round, and then Lena called.", "Noor", {"Sam"}) == ["Sam", "Lena"]
    assert names_in("Noor, I mean it. Why?", "Noor") == []
    assert event_phrase("I'm so scared of my driving test tomorrow.") == "my driving test"
    assert event_phrase("The dentist appointment is at noon.") == "the dentist appointment"
    assert event_phrase("I passed!") == ""


def test_a_named_person_is_linked_to_memory_and_good_news_ends_a_remembered_worry():
    r = understand(Reading(speaker="Noor", utterance="It went fine, Sam drove me there!", emotion="happy",
                           valence=0.6, recalled=3), MEMS, {"Sam": [MEMS[0]]})
    assert r.named == [("Sam", "Sam teaches your driving lessons")]
    assert r.topic == "your driving test" and r.worry == "e1"
    sp = speak(r, style_for(MID), np.random.default_rng(0))
    assert "meaning_good" in sp.acts and "driving test" in sp.text


def test_without_memory_no_event_is_known_and_a_bad_moment_asks():
    r = understand(Reading(speaker="Noor", utterance="That went great.", emotion="disappointed", valence=-0.5,
                           sarcasm=True, recalled=0), [])
    assert r.topic == "" and r.worry == ""
    sp = speak(r, style_for(MID), np.random.default_rng(0))
    assert "ask_what" in sp.acts and "driving" not in sp.text


def test_sarcasm_about_a_remembered_event_says_it_went_badly():
    r = understand(Reading(speaker="Noor", utterance="Well, that was brilliant.", emotion="disappointed",
                           valence=-0.5, sarcasm=True, recalled=3), MEMS)
    assert r.topic == "your driving test"
    for seed in range(5):
        sp = speak(r, style_for(MID), np.random.default_rng(seed))
        assert "meaning_bad" in sp.acts and "driving test" in sp.text


def test_without_emotion_no_feeling_is_named():
    r = understand(Reading(speaker="Noor", utterance="I failed it again.", action="brew_drink",
                           args={"drink": "jasmine_tea"}, recalled=3), MEMS)
    assert r.plain
    for seed in range(5):
        sp = speak(r, style_for(levels(extraversion=1.0)), np.random.default_rng(seed))
        assert not {"feel_bad", "comfort", "feel_good", "celebrate"} & set(sp.acts)
        assert "!" not in sp.text.replace("coming up!", "")


def test_leaving_with_an_item_to_take_reminds_and_serves_nothing():
    g = {"first": {"source": "memory", "args": {"object": "keys"}},
         "proposals": [{"action": "hand_over", "args": {"object": "keys"}}]}
    r = understand(Reading(speaker="Noor", utterance="Right, I'm off to the dentist.", act="farewell",
                           emotion="nervous", valence=-0.4, action="hand_over", args={"object": "keys"},
                           grounding=g, recalled=3), MEMS)
    for seed in range(5):
        sp = speak(r, style_for(MID), np.random.default_rng(seed))
        assert "remind" in sp.acts and "keys" in sp.text


def test_the_generator_replays_from_its_seed_and_avoids_its_last_turns():
    r = understand(Reading(speaker="Noor", recalled=3, **SITUATIONS[1]), MEMS)
    style = style_for(MID)
    a, b = speak(r, style, np.random.default_rng(7)), speak(r, style, np.random.default_rng(7))
    assert a.text == b.text and a.candidates == b.candidates
    voice = Voice(MID, select_config=SelectConfig(candidates=32))
    said = [voice.say(r, np.random.default_rng(i)).text for i in range(4)]
    assert len(set(said)) == len(said)


def test_reading_for_takes_facts_about_the_people_the_words_name():
    class Hit:
        def __init__(self, id, text, meta):
            self.id, self.text, self.kind, self.metadata = id, text, "semantic", meta

    calls = []

    def facts(name):
        calls.append(name)
        return [Hit("f9", "Lena is Noor's coach for the marathon race.", {"subject": "Lena", "relation": "person"})] \
            if name == "Lena" else []

    r = reading_for("Noor", "Lena called me today!", emotion="happy", valence=0.6, facts_about=facts)
    assert "Lena" in calls and r.named == [("Lena", "Lena is your coach for the marathon race")]


def test_a_request_for_someone_else_is_not_announced_as_for_the_speaker():
    g = {"request": {"action": "brew_drink", "args": {"drink": "jasmine_tea"}, "text": "make him a tea"}}
    mem = [Memory(id="l", text="Noor's favourite tea is jasmine tea.", subject="Noor", relation="likes",
                  object="jasmine_tea")]
    for seed in range(6):
        r = understand(Reading(speaker="Noor", utterance="Sam's here! Could you make him a tea?", emotion="happy",
                               valence=0.5, action="brew_drink", args={"drink": "jasmine_tea"}, grounding=g,
                               recalled=1), mem)
        sp = speak(r, style_for(MID), np.random.default_rng(seed))
        line = [t for a, t in zip(sp.acts, re.split(r"(?<=[.!?])\s+", sp.text)) if a == "action"]
        assert r.for_other and line and "you" not in line[0].lower() and "favourite" not in sp.text


def test_a_family_member_is_not_explained_and_an_arriving_guest_is_greeted():
    mem = Memory(id="k", text="Kofi is Noor's grandson.", subject="Kofi", relation="family")
    talk = understand(Reading(speaker="Noor", utterance="Kofi phoned me today.", emotion="happy", valence=0.6,
                              recalled=1), [mem], {"Kofi": [mem]})
    assert talk.named == [("Kofi", "")] and talk.guests == []
    here = understand(Reading(speaker="Noor", utterance="Kofi's here!", emotion="happy", valence=0.6, recalled=1),
                      [mem], {"Kofi": [mem]})
    assert here.guests == ["Kofi"]
    texts = [speak(here, style_for(MID), np.random.default_rng(s)) for s in range(6)]
    assert all("greet_guest" in t.acts and "Kofi" in t.text and "grandson" not in t.text for t in texts)


def test_a_linked_fact_names_what_the_words_may_be_about():
    mem = Memory(id="c", text="Ines coaches Noor for the marathon race.", subject="Ines", relation="person")
    r = understand(Reading(speaker="Noor", utterance="Ines says I'm ready!", emotion="happy", valence=0.6,
                           recalled=1), [mem], {"Ines": [mem]})
    assert r.named == [("Ines", "Ines coaches you for the marathon race")]
    texts = {speak(r, style_for(MID), np.random.default_rng(s)).text for s in range(6)}
    assert any("marathon race" in t for t in texts)


def test_a_request_is_worded_as_a_verb_phrase_after_a_modal_or_to():
    """``{request}`` is a verb phrase ("pour you red wine"): every wording puts it after a modal, "to" or a modal's
    "not" ("I'd better not {request}"), never after a bare "No" ("No pour you red wine, sorry")."""
    import re

    from robochar.expression.realize import load_voice

    heads = {"not", "to", "should", "won't", "will", "can", "could", "would", "shall", "must", "might"}
    found = []

    def walk(node):
        if isinstance(node, dict):
            for v in node.values():
                walk(v)
        elif isinstance(node, list):
            for v in node:
                walk(v)
        elif isinstance(node, str) and "{request}" in node:
            found.append(node)
        elif hasattr(node, "text") and "{request}" in str(node.text):
            found.append(str(node.text))

    walk(load_voice())
    assert found, "no wording of a request found in the voice file"
    bad = [w for w in found for before in re.findall(r"([\w']+)\s+\{request\}", w) if before.lower() not in heads]
    assert bad == []


@pytest.mark.parametrize("text, event", [
    ("She took her pill an hour before the driving test.", "the driving test"),   # not "the hour before ..."
    ("We argued after the wedding rehearsal.", "the wedding rehearsal"),
    ("He feels like he is sitting an exam every single night.", ""),              # a comparison names no event
    ("It was as if the whole interview had been a dream.", ""),
    ("If the interview goes well, we'll celebrate.", "the interview"),
    ("I'd like to move my interview to Friday.", "my interview"),                 # "like" the verb is no comparison
])
def test_an_event_phrase_stops_at_a_preposition_and_skips_a_comparison(text, event):
    assert event_phrase(text) == event


# --- the mood read together (round 4): a named emotion's own valence, a strong valence against "neutral" ---------
@pytest.mark.parametrize("emotion, valence, cv, mood", [
    ("disappointed", 0.08, -0.6, "bad"),   # the category says bad; a near-zero valence does not make it neutral
    ("relieved", 0.05, 0.5, "good"),
    ("disappointed", 0.6, -0.6, "good"),   # a clearly good valence against the label: the valence
    ("neutral", -0.4, 0.0, "bad"),         # "neutral" with a clearly bad valence is no neutral moment
    ("neutral", -0.2, 0.0, "neutral"),
    ("surprised", 0.1, 0.2, "neutral"),    # a category near zero: the valence decides
])
def test_the_mood_reads_the_emotion_category_with_the_valence(emotion, valence, cv, mood):
    from robochar.expression.understanding import Reading
    assert Reading(speaker="Ana", emotion=emotion, valence=valence, emotion_valence=cv).mood == mood


def test_no_teasing_in_a_low_bad_mood_but_in_an_aroused_one():
    from robochar.expression.content import plan_acts
    from robochar.expression.understanding import Reading
    low = Reading(speaker="Ana", utterance="It's been a year today.", emotion="disappointed", valence=-0.5,
                  emotion_valence=-0.6, emotion_arousal=-0.4)
    high = Reading(speaker="Ana", utterance="This printer again!", emotion="frustrated", valence=-0.5,
                   emotion_valence=-0.65, emotion_arousal=0.6)
    assert not any(a.kind.startswith("tease") for a in plan_acts(low, teases=True))
    assert any(a.kind.startswith("tease") for a in plan_acts(high, teases=True))
