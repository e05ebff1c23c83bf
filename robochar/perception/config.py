"""The weights and thresholds of perception (:class:`PerceptionConfig`) and the ways it can spread the words head's
MELD emotions over robochar's categories (:data:`MELD_SPREADS`).
"""

from __future__ import annotations

from dataclasses import dataclass

from robochar.percept import MAX_UTTERANCE_CHARS

#: Ways of spreading the words head's MELD emotions over robochar's categories (``PerceptionConfig.words_emotion_spread``).
MELD_SPREADS = ("top", "reading")


@dataclass(frozen=True)
class PerceptionConfig:
    """Weights and thresholds of perception (all unitless).

    Attributes:
        lexicon_weight: Weight of the cue-lexicon distribution when the lexicon found emotion words in the cue.
        embedding_weight: Weight of the MiniLM prototype-similarity distribution.
        temperature: Softmax temperature over cosine similarities (smaller: sharper).
        cue_valence_weight: Share of the cues in the combined valence when cues are present (the words get the rest).
        valence_consistency_sigma: Width of the Gaussian that reweights emotion probabilities by how well each
            category's valence matches the combined valence.
        sarcasm_min_words_valence: Words must be at least this positive for sarcasm.
        sarcasm_tone_weight: Weight of flat/dry tone markers in the sarcasm score.
        sarcasm_threshold: Sarcasm score from which the percept is read as sarcastic.
        sarcasm_emotion: Category the intended meaning of sarcasm moves probability to.
        sarcasm_emotion_weight: Share of the probability moved there.
        exclamation_arousal: Arousal added per "!" in the words (capped by ``max_word_arousal``).
        max_word_arousal: Cap of the words' arousal.
        neutral_band: |valence| below this is "neu" in the three-class valence.
        top_k: Number of candidate emotions reported (and offered to the appraisal LLM).
        max_utterance_chars: Utterances are truncated to this length (flag ``truncated_utterance``).
        resources: Read cues with general lexical resources too (:mod:`.resources`: the NRC emotion lexicon and
            VADER) and embed each category's definition as an extra prototype.
        resource_weight: Weight of the NRC emotion distribution when the cue has NRC affect words and no term of
            the curated cue lexicon (the resources are a back-off for words the lexicon does not know). Set a priori.
        resource_valence_weight: Share of the resources' valence (NRC positive/negative words and VADER on the cue
            text) in the cue valence when they found any. Set a priori.
        words_head: Use the MELD-fitted words head (``data/perception/meld_head.npz``, :mod:`.words`).
        words_head_weight: Share of the head's sentiment (P(positive) - P(negative)) in the words' valence; VADER's
            compound gets the rest. Set a priori (not tuned on any data set).
        words_emotion_weight: Without cues, share of the head's emotion (spread over the categories by
            ``data/perception/meld_map.yaml``) in the emotion distribution read from the words. Chosen with
            ``words_emotion_spread`` on held-out MELD *train* dialogues (the best cell of
            ``tools/perception_settings.py``'s grid; MELD dev read only after the choice).
        words_emotion_spread: How a MELD emotion's mass is spread over its categories (one of
            :data:`MELD_SPREADS`): ``"top"``, all of it to the category the words' own reading (lexicon and
            prototypes) ranks highest among them; ``"reading"``, in proportion to that reading (equally where it gives
            them nothing). Chosen on held-out MELD *train* dialogues (``tools/perception_settings.py``).
        words_neutral_shrink: Without cues (the words are the only evidence), the words' valence is scaled by
            ``1 - words_neutral_shrink * P(neutral)`` of the words head: words the head reads as neutral carry little
            valence (0: off). Chosen on held-out MELD *train* dialogues; with cues the valence is unchanged.
        situation: Read the turn's dialogue act and bodily states too (:mod:`.situation`).
        plain_weight: When neither the words nor the cues hold an emotion term (and no sarcasm was read), share of
            the reading moved to what the situation says: a plain act (greeting, farewell, thanks, request,
            question) to ``neutral`` at valence 0, a bodily state to its typical valence and arousal (relief to
            ``relieved``, any other state to ``neutral``). Set a priori. This is the share with cues, or without the
            words head; for the words alone see ``plain_words_min``.
        plain_words_min: Without cues and with the words head (the words are the only evidence and the head has read
            them), the situation moves the emotion category only, by ``plain_weight`` times the head's P(neutral),
            and only when P(neutral) is at least this (from 0.5 on the head finds "no feeling" more likely than any
            feeling); the valence stays the words' (the head's reading of the same words, already scaled by
            P(neutral)). Without the gate the layer read every plain act of the words as neutral whatever they said
            ("What?!": a question, surprise): on MELD test 1,852 of 2,610 utterances neutral, gold 1,256 (issue 36).
            Set a priori at 0.5; on held-out MELD *train* dialogues (three splits, ``tools/perception_settings.py``)
            0, 0.3 and 0.5 all keep both macro-F1s at or above the layer off, 0.5 moving the fewest utterances to
            neutral; MELD dev read only after that choice. (Leaving the valence to the words came after dev had
            lost one utterance's sentiment; train cannot tell it from moving the valence too.) 0: no gate.
    """

    lexicon_weight: float = 0.65
    embedding_weight: float = 0.35
    temperature: float = 0.05
    cue_valence_weight: float = 0.7
    valence_consistency_sigma: float = 0.6
    sarcasm_min_words_valence: float = 0.3
    sarcasm_tone_weight: float = 0.5
    sarcasm_threshold: float = 0.25
    sarcasm_emotion: str = "disappointed"
    sarcasm_emotion_weight: float = 0.3
    exclamation_arousal: float = 0.15
    max_word_arousal: float = 0.6
    neutral_band: float = 0.15
    top_k: int = 3
    max_utterance_chars: int = MAX_UTTERANCE_CHARS
    resources: bool = True
    resource_weight: float = 0.35
    resource_valence_weight: float = 0.4
    words_head: bool = True
    words_head_weight: float = 0.8
    words_emotion_weight: float = 0.7
    words_emotion_spread: str = "top"
    words_neutral_shrink: float = 1.0
    situation: bool = True
    plain_weight: float = 0.6
    plain_words_min: float = 0.5
