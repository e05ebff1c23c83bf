"""Emotion families from appraisal values, personality scaling, the Mehrabian PAD baseline, mood decay and push."""

import math

import pytest

from robochar.appraisal import Appraisal
from robochar.emotion import (
    EMOTION_PAD,
    PAD,
    EmotionConfig,
    EmotionState,
    appraise_emotion,
    decay_mood,
    mood_baseline,
    push_mood,
)

TRAITS = ("openness", "conscientiousness", "extraversion", "agreeableness", "neuroticism")
MID = {t: 0.5 for t in TRAITS}


def appraisal(**kw):
    base = dict(relevance_goals=0.3, relevance_human=0.9, goal_congruence=-0.6, certainty=0.8, agency="circumstance",
                coping_potential=0.6, controllability=0.5, urgency=0.4, norm_compatibility=0.0,
                human_emotion="stressed", human_valence=-0.6, incongruity=0.0, sarcasm=False,
                literal_meaning="x", intended_meaning="x")
    base.update(kw)
    return Appraisal(**base)


# Mehrabian (1996): sign of d(P, A, D)/d(trait); S = 1 - N enters with a minus for neuroticism.
SIGNS = {
    "openness": (0, +1, +1),
    "conscientiousness": (0, 0, +1),
    "extraversion": (+1, 0, +1),
    "agreeableness": (+1, +1, -1),
    "neuroticism": (-1, +1, 0),
}


@pytest.mark.parametrize("trait", TRAITS)
def test_pad_baseline_direction_per_trait(trait):
    low = mood_baseline({**MID, trait: 0.0}).as_array()
    high = mood_baseline({**MID, trait: 1.0}).as_array()
    for axis, sign in zip(range(3), SIGNS[trait]):
        diff = high[axis] - low[axis]
        if sign == 0:
            assert diff == pytest.approx(0.0)
        else:
            assert math.copysign(1, diff) == sign and abs(diff) > 0.1, (trait, axis, diff)


def test_pad_baseline_reference_values():
    # Caleb (Table I): O High, C Medium-low, E High, A Medium-low, N Medium-low -> centred 1, -.5, 1, -.5, -.5; S = .5
    caleb = {"openness": 1.0, "conscientiousness": 0.25, "extraversion": 1.0, "agreeableness": 0.25, "neuroticism": 0.25}
    pad = mood_baseline(caleb)
    assert pad.pleasure == pytest.approx(0.21 * 1 + 0.59 * -0.5 + 0.19 * 0.5)
    assert pad.arousal == pytest.approx(0.15 * 1 + 0.30 * -0.5 - 0.57 * 0.5)
    assert pad.dominance == pytest.approx(0.25 * 1 + 0.17 * -0.5 + 0.60 * 1 - 0.32 * -0.5)
    assert mood_baseline(MID) == PAD(0.0, 0.0, 0.0)


def test_mood_decay_half_life_and_direction():
    base, mood = PAD(0.2, 0.0, 0.1), PAD(-0.6, 0.8, -0.5)
    half = decay_mood(mood, base, hours=6.0, half_life_hours=6.0)
    assert half.pleasure == pytest.approx(-0.2) and half.arousal == pytest.approx(0.4)
    assert decay_mood(mood, base, 0.0, 6.0) == mood
    far = decay_mood(mood, base, 240.0, 6.0)
    assert far.as_array() == pytest.approx(base.as_array(), abs=1e-6)
    with pytest.raises(ValueError, match="hours must be >= 0"):
        decay_mood(mood, base, -1.0, 6.0)


def test_emotion_pushes_mood_toward_its_pad_point():
    start = PAD(0.0, 0.0, 0.0)
    joy = EmotionState("joy", 1.0, pad=EMOTION_PAD["joy"])
    moved = push_mood(start, joy, 0.5)
    assert moved.pleasure == pytest.approx(0.2) and moved.dominance == pytest.approx(0.05)
    weak = push_mood(start, EmotionState("joy", 0.2, pad=EMOTION_PAD["joy"]), 0.5)
    assert 0 < weak.pleasure < moved.pleasure


def test_negative_human_state_gives_concern_and_distress_with_why():
    e = appraise_emotion(appraisal(), MID)
    assert e.name in {"concern", "distress"}
    assert e.candidates["concern"] > 0 and e.candidates["distress"] > 0
    assert "joy" not in e.candidates
    assert e.why["concern"]["terms"] == {"human_valence": -0.6, "relevance_human": 0.9}
    assert "because" in e.describe()


def test_neuroticism_amplifies_negative_emotions_only():
    a = appraisal()
    calm = appraise_emotion(a, {**MID, "neuroticism": 0.0})
    anxious = appraise_emotion(a, {**MID, "neuroticism": 1.0})
    assert anxious.candidates["distress"] > calm.candidates["distress"]
    good = appraisal(goal_congruence=0.8, human_valence=0.8)
    assert appraise_emotion(good, {**MID, "neuroticism": 1.0}).candidates["joy"] == \
        appraise_emotion(good, {**MID, "neuroticism": 0.0}).candidates["joy"]


def test_certainty_separates_joy_from_hope():
    sure = appraise_emotion(appraisal(goal_congruence=0.8, human_valence=0.5, certainty=1.0), MID)
    unsure = appraise_emotion(appraisal(goal_congruence=0.8, human_valence=0.5, certainty=0.1), MID)
    assert sure.candidates.get("hope", 0) == 0 and sure.candidates["joy"] > 0
    assert unsure.candidates["hope"] > unsure.candidates["joy"]


def test_relief_needs_a_remembered_negative_prospect():
    now_good = appraisal(goal_congruence=0.8, human_valence=0.7, certainty=0.9)
    assert "relief" in appraise_emotion(now_good, MID, previous_human_valence=-0.6).candidates
    assert "relief" not in appraise_emotion(now_good, MID, previous_human_valence=None).candidates
    now_bad = appraisal()
    assert "disappointment" in appraise_emotion(now_bad, MID, previous_human_valence=0.6).candidates


def test_agency_and_norms():
    pride = appraise_emotion(appraisal(agency="self", goal_congruence=0.9, norm_compatibility=1.0,
                                       human_valence=0.0), MID)
    assert "pride" in pride.candidates
    anger = appraise_emotion(appraisal(agency="human", norm_compatibility=-1.0, relevance_goals=0.9,
                                       controllability=0.0, human_valence=0.0), MID)
    assert "anger" in anger.candidates
    gratitude = appraise_emotion(appraisal(agency="human", goal_congruence=0.8, norm_compatibility=1.0,
                                           human_valence=0.5), MID)
    assert "gratitude" in gratitude.candidates


def test_sarcasm_amuses_the_playful_more_than_the_soothing():
    sarcastic = appraisal(incongruity=0.7, sarcasm=True, human_valence=-0.6)
    caleb = {"openness": 1.0, "conscientiousness": 0.25, "extraversion": 1.0, "agreeableness": 0.25,
             "neuroticism": 0.25}
    bella = {"openness": 0.5, "conscientiousness": 0.75, "extraversion": 0.5, "agreeableness": 1.0,
             "neuroticism": 0.75}
    c, b = appraise_emotion(sarcastic, caleb), appraise_emotion(sarcastic, bella)
    assert c.candidates["amusement"] > b.candidates["amusement"]
    assert b.candidates["concern"] > c.candidates["concern"]   # agreeableness drives empathy


def test_neutral_below_threshold_and_round_trip():
    flat = appraisal(goal_congruence=0.0, human_valence=0.0, relevance_human=0.0, relevance_goals=0.0)
    e = appraise_emotion(flat, MID, config=EmotionConfig(min_intensity=0.05))
    assert e.name == "neutral" and e.intensity == 0.0
    e2 = appraise_emotion(appraisal(), MID)
    assert EmotionState.from_dict(e2.to_dict()) == e2
    assert PAD.from_dict(PAD(0.1, -0.2, 0.3).to_dict()) == PAD(0.1, -0.2, 0.3)
    assert PAD(-0.5, 0.6, -0.4).label() == "anxious"
