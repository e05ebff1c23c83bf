"""Perception: the human's valence, arousal and emotion from words and non-verbal cues, without an LLM.

Two channels, as in the paper's sentiment-analysis perception:

* **words** (and communicative gestures such as a thumbs-up): VADER's compound valence of the utterance;
* **felt state** from the cue text ("Looks concerned and speaks in a dry and flat voice."): a cue lexicon
  (``data/perception/cue_lexicon.yaml``: emotion words with diminishers such as "less concerned", tone markers such
  as "flat" and "dry", loudness markers) combined with zero-shot MiniLM similarity of the cue to emotion prototype
  phrases (``data/perception/emotions.yaml``).

Their disagreement is the sarcasm signal: positive words delivered with a negative or flat felt state ("That went so
well." said flatly), or a thumbs-up with a frown. Accuracy on every cue of the paper's appendix:
``python benchmarks/perception.py``.

Example:
    >>> features = Perception().perceive(percept)
    >>> features.sarcasm, features.emotion, round(features.valence, 2)
"""

from __future__ import annotations

import re
from dataclasses import asdict, dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np

from robochar import DATA_DIR
from robochar.util import yamlio
from robochar.percept import MAX_UTTERANCE_CHARS, Percept
from robochar.perception.situation import SituationReader, term_pattern
from robochar.perception.words import MELD_EMOTIONS, SENTIMENTS

PERCEPTION_DIR = DATA_DIR / "perception"

#: Ways of spreading the words head's MELD emotions over robochar's categories (``PerceptionConfig.words_emotion_spread``).
MELD_SPREADS = ("top", "reading")

#: Flags a :class:`PerceptionFeatures` can carry.
FLAGS = ("empty_utterance", "truncated_utterance", "no_cues", "injection_suspected")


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


@dataclass
class PerceptionFeatures:
    """What perception read off one percept. Valences and arousals are in [-1, 1]; probabilities sum to 1.

    Attributes:
        utterance: The utterance as analysed (truncated if it was too long).
        words_valence: VADER compound of the words plus communicative gestures in the cues.
        cue_valence: Valence of the felt state read from the cues (None without cues).
        cue_arousal: Arousal read from the cues (None without cues).
        valence: Combined valence of the person (sarcasm inverts the words' share).
        arousal: Combined arousal.
        emotion: Most probable category.
        emotion_probs: Category -> probability, most probable first.
        mismatch: |words_valence - cue_valence| / 2, in [0, 1] (0 without cues).
        sarcasm_score: Positive words times (negative felt state + tone markers).
        sarcasm: Whether the percept reads as sarcastic.
        cue_terms: Lexicon terms found in the cues (for the trace's "why").
        flags: Any of :data:`FLAGS`.
        words: The words head's reading of the utterance, ``{"sentiment": {negative, neutral, positive -> p},
            "emotion": {MELD emotion -> p}}`` (empty without an utterance or with the head off).
        act: The dialogue act of the words (:data:`robochar.perception.situation.ACTS`).
        states: Bodily and felt states read from the words and cues (tired, hungry, thirsty, cold, unwell, relieved).
        situation: The whole situation reading (:class:`~robochar.perception.situation.SituationReading` as a dict:
            the evidence of each state and the words of what helps).
    """

    utterance: str
    words_valence: float
    cue_valence: float | None
    cue_arousal: float | None
    valence: float
    arousal: float
    emotion: str
    emotion_probs: dict[str, float]
    mismatch: float
    sarcasm_score: float
    sarcasm: bool
    cue_terms: list[str] = field(default_factory=list)
    flags: list[str] = field(default_factory=list)
    words: dict = field(default_factory=dict)
    act: str = "statement"
    states: list[str] = field(default_factory=list)
    situation: dict = field(default_factory=dict)

    def top(self, k: int = 3) -> list[tuple[str, float]]:
        """The ``k`` most probable emotions as (category, probability)."""
        return list(self.emotion_probs.items())[:k]

    def valence_class(self, band: float = 0.15) -> str:
        """"neg", "neu" or "pos"."""
        return "pos" if self.valence > band else "neg" if self.valence < -band else "neu"

    def summary(self) -> str:
        """One paragraph for the appraisal prompt."""
        parts = [f"words read {self.words_valence:+.2f}"]
        if self.cue_valence is not None:
            terms = f" ({', '.join(self.cue_terms)})" if self.cue_terms else ""
            parts.append(f"cues read {self.cue_valence:+.2f}{terms}")
            parts.append(f"word/cue mismatch {self.mismatch:.2f}")
        if self.sarcasm:
            parts.append("SARCASM likely: the words mean the opposite of what they say")
        if self.act != "statement":
            parts.append(f"the words are a {self.act}")
        if self.states:
            parts.append(f"looks {', '.join(self.states)}")
        top = ", ".join(f"{name} {p:.2f}" for name, p in self.top(3))
        parts.append(f"overall valence {self.valence:+.2f}, arousal {self.arousal:+.2f}; likely emotion: {top}")
        return "; ".join(parts) + "."

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> "PerceptionFeatures":
        return cls(**d)


_pattern = term_pattern


@lru_cache(maxsize=4)
def _load_yaml(path: str) -> dict:
    with open(path, encoding="utf-8") as fh:
        return yamlio.safe_load(fh)


@lru_cache(maxsize=4)
def _injection_patterns(path: str) -> tuple[re.Pattern, ...]:
    return tuple(re.compile(p, re.IGNORECASE) for p in _load_yaml(path)["patterns"])


def injection_suspected(text: str, data_dir: Path | None = None) -> bool:
    """True if ``text`` looks like an attempt to re-program the robot (``injection_patterns.yaml``)."""
    patterns = _injection_patterns(str(Path(data_dir or PERCEPTION_DIR) / "injection_patterns.yaml"))
    return any(r.search(text) for r in patterns)


class Perception:
    """Reads a :class:`~robochar.percept.Percept` into :class:`PerceptionFeatures`.

    Args:
        config: Weights and thresholds.
        embedder: Object with ``embed(list[str]) -> (n, d)`` L2-normalised rows; default the package's MiniLM.
        data_dir: Folder with ``emotions.yaml``, ``cue_lexicon.yaml`` and ``injection_patterns.yaml``.
        words_head: A :class:`~robochar.perception.words.WordsHead` to use instead of ``data_dir``'s
            ``meld_head.npz`` (e.g. one refit on part of MELD train, to score settings on the rest).
    """

    def __init__(self, config: PerceptionConfig | None = None, embedder=None, data_dir: Path | None = None,
                 words_head=None) -> None:
        from vaderSentiment.vaderSentiment import SentimentIntensityAnalyzer

        self.config = config or PerceptionConfig()
        data_dir = Path(data_dir or PERCEPTION_DIR)
        emotions = _load_yaml(str(data_dir / "emotions.yaml"))["emotions"]
        self.labels: list[str] = list(emotions)
        if not 0.0 <= self.config.words_neutral_shrink <= 1.0:
            raise ValueError(f"PerceptionConfig.words_neutral_shrink must be in [0, 1], "
                             f"got {self.config.words_neutral_shrink!r}")
        if self.config.words_emotion_spread not in MELD_SPREADS:
            raise ValueError(f"PerceptionConfig.words_emotion_spread must be one of {list(MELD_SPREADS)}, "
                             f"got {self.config.words_emotion_spread!r}")
        if self.config.sarcasm_emotion not in emotions:
            raise ValueError(
                f"PerceptionConfig.sarcasm_emotion must be one of {self.labels}, got {self.config.sarcasm_emotion!r}"
            )
        self.valences = np.array([float(emotions[e]["valence"]) for e in self.labels])  # (n_emotions,)
        self.arousals = np.array([float(emotions[e]["arousal"]) for e in self.labels])
        if embedder is None:
            from robochar.embeddings import get_embedder

            embedder = get_embedder()
        self._embedder = embedder
        phrases, owners = [], []
        for i, name in enumerate(self.labels):
            extra = [emotions[name]["definition"]] if self.config.resources and "definition" in emotions[name] else []
            for phrase in list(emotions[name]["prototypes"]) + extra:
                phrases.append(phrase)
                owners.append(i)
        self._proto = np.asarray(embedder.embed(phrases), dtype=np.float32)  # (n_phrases, d)
        self._proto_owner = np.array(owners)
        self._vader = SentimentIntensityAnalyzer()
        self._resources = None
        if self.config.resources:
            from robochar.perception.resources import CueResources

            nrc_map = _load_yaml(str(data_dir / "nrc_map.yaml"))["nrc_to_categories"]
            self._resources = CueResources(self.labels, nrc_map, self._vader)
        self._words_head = None
        if self.config.words_head:
            from robochar.perception.words import WordsHead

            self._words_head = words_head if words_head is not None else WordsHead.load(data_dir / "meld_head.npz")
            spread = _load_yaml(str(data_dir / "meld_map.yaml"))["meld_to_categories"]
            self._meld_spread = np.zeros((len(MELD_EMOTIONS), len(self.labels)))  # (7, n_emotions)
            for i, meld in enumerate(MELD_EMOTIONS):
                names = spread[meld]
                unknown = set(names) - set(self.labels)
                if unknown:
                    raise ValueError(f"meld_map.yaml: {meld}: unknown categories {sorted(unknown)}; "
                                     f"allowed: {self.labels}")
                for name in names:
                    self._meld_spread[i, self.labels.index(name)] = 1.0 / len(names)
        self._load_lexicon(_load_yaml(str(data_dir / "cue_lexicon.yaml")))
        self._injection = _injection_patterns(str(data_dir / "injection_patterns.yaml"))
        self._situation = SituationReader(embedder) if self.config.situation else None
        if not 0.0 <= self.config.plain_weight <= 1.0:
            raise ValueError(f"PerceptionConfig.plain_weight must be in [0, 1], got {self.config.plain_weight!r}")
        if not 0.0 <= self.config.plain_words_min <= 1.0:
            raise ValueError(f"PerceptionConfig.plain_words_min must be in [0, 1], got {self.config.plain_words_min!r}")

    def _spread_meld(self, meld_probs: np.ndarray, within: np.ndarray) -> np.ndarray:
        """The head's MELD emotion probabilities as a distribution over robochar's categories.

        Each MELD emotion's mass goes to the categories ``meld_map.yaml`` lists under it: with the ``"top"`` spread
        all of it to the one ``within`` (the words' own reading: lexicon and prototypes) ranks highest, with
        ``"reading"`` in proportion to ``within``, equally where that reading gives them nothing. (An equal split
        would favour MELD emotions with few categories: joy's mass over five categories lost the top place to
        surprise's over one; a proportional split still dilutes it.)

        Args:
            meld_probs: (7,) the head's probabilities of MELD's emotions.
            within: (n_emotions,) the words' own category distribution.

        Returns:
            (n_emotions,) distribution with the same total mass per MELD emotion.
        """
        mask = self._meld_spread > 0  # (7, n_emotions)
        if self.config.words_emotion_spread == "top":
            ranked = np.where(mask, np.asarray(within, dtype=np.float64)[None, :], -np.inf)
            share = np.zeros_like(self._meld_spread)
            share[np.arange(len(mask)), ranked.argmax(axis=1)] = 1.0  # ties: the first in emotions.yaml
            return np.asarray(meld_probs, dtype=np.float64) @ share
        weights = np.where(mask, np.asarray(within, dtype=np.float64)[None, :], 0.0)
        sums = weights.sum(axis=1, keepdims=True)  # (7, 1)
        share = np.where(sums > 0, weights / np.where(sums > 0, sums, 1.0), self._meld_spread)
        return np.asarray(meld_probs, dtype=np.float64) @ share

    def _load_lexicon(self, lex: dict) -> None:
        unknown = set(lex["emotions"]) - set(self.labels)
        if unknown:
            raise ValueError(f"cue_lexicon.yaml: unknown emotion categories {sorted(unknown)}; allowed: {self.labels}")
        entries: list[tuple[re.Pattern, str, object]] = []  # (regex, kind, payload)
        for label, terms in lex["emotions"].items():
            entries += [(re.compile(_pattern(t), re.I), "emotion", label) for t in terms]
        entries += [(re.compile(_pattern(t), re.I), "signal", float(v)) for t, v in lex["signals"].items()]
        entries += [(re.compile(_pattern(t), re.I), "tone", v) for t, v in lex["tones"].items()]
        entries += [(re.compile(_pattern(t), re.I), "arousal", float(v)) for t, v in lex["arousal"].items()]
        self._entries = entries
        mods = lex["modifiers"]
        self._mods = mods
        word = lambda terms: r"(?:" + "|".join(_pattern(t) for t in terms) + r")"  # noqa: E731
        # A modifier right before the term, with at most one word in between ("less concerned", "not very happy").
        self._dim_re = re.compile(word(mods["diminishers"]) + r"\s+(?:\w+\s+)?$", re.I)
        self._int_re = re.compile(word(mods["intensifiers"]) + r"\s+(?:\w+\s+)?$", re.I)
        self._seq_re = re.compile(word(mods["sequence"]), re.I)

    # ----------------------------------------------------------------------------------------------- channels
    def _lexicon(self, text: str) -> dict:
        """Scan cue text: emotion mass per category, signal valence, tone and arousal shifts, matched terms."""
        hits = []
        for regex, kind, payload in self._entries:
            hits += [(m.start(), m.end(), kind, payload, m.group(0)) for m in regex.finditer(text)]
        hits.sort(key=lambda h: (h[0], -(h[1] - h[0])))
        mass = np.zeros(len(self.labels))
        signal = tone_v = tone_a = sarcasm_tone = 0.0
        terms: list[str] = []
        end = -1
        improving = self.labels.index(self._mods["improving"])
        worsening = self.labels.index(self._mods["worsening"])
        for start, stop, kind, payload, text_hit in hits:
            if start < end:  # overlapping a longer or earlier match
                continue
            end = stop
            terms.append(text_hit.lower())
            if kind == "signal":
                signal += payload
            elif kind == "tone":
                tone_v += float(payload["valence"])
                tone_a += float(payload["arousal"])
                sarcasm_tone += float(payload["sarcasm"])
            elif kind == "arousal":
                tone_a += payload
            else:
                before = text[:start]
                weight = self._mods["sequence_weight"] ** len(self._seq_re.findall(before))
                if self._int_re.search(before):
                    weight *= self._mods["intensifier_weight"]
                i = self.labels.index(payload)
                if self._dim_re.search(before):
                    keep = self._mods["diminisher_weight"]
                    shift = improving if self.valences[i] < 0 else worsening
                    mass[i] += keep * weight
                    mass[shift] += (1.0 - keep) * weight
                else:
                    mass[i] += weight
        return dict(mass=mass, signal=signal, tone_valence=tone_v, tone_arousal=tone_a,
                    sarcasm_tone=sarcasm_tone, terms=terms)

    def _embedding_probs(self, text: str, vec: np.ndarray | None = None) -> np.ndarray:
        if vec is None:
            vec = np.asarray(self._embedder.embed([text]), dtype=np.float32)[0]  # (d,)
        sims = self._proto @ vec  # (n_phrases,)
        best = np.full(len(self.labels), -1.0)
        np.maximum.at(best, self._proto_owner, sims)
        logits = best / self.config.temperature
        p = np.exp(logits - logits.max())
        return p / p.sum()

    def _felt(self, text: str, vec: np.ndarray | None = None) -> tuple[np.ndarray, dict]:
        """Emotion distribution of a cue text (lexicon + embeddings) and the lexicon scan."""
        lex = self._lexicon(text)
        p = self.config.embedding_weight * self._embedding_probs(text, vec)
        if lex["mass"].sum() > 0:
            p = p + self.config.lexicon_weight * lex["mass"] / lex["mass"].sum()
        lex["resource_valence"] = None
        if self._resources is not None and lex["mass"].sum() == 0:
            # A back-off: the general resources read cues whose words the curated lexicon does not know.
            # Communicative gestures (the lexicon's signals, e.g. a thumbs-up) belong to the words' channel, not the
            # felt state: the resources read the cue without them.
            felt_text = text
            for regex, kind, _ in self._entries:
                if kind == "signal":
                    felt_text = regex.sub(" ", felt_text)
            res = self._resources.read(felt_text)
            if res["mass"].sum() > 0:
                p = p + self.config.resource_weight * res["mass"] / res["mass"].sum()
            lex["resource_valence"] = res["valence"]
        return p / p.sum(), lex

    def _words_read(self, literal: float, head: float | None) -> float:
        """The words' valence: the literal reading (VADER + gestures, which sarcasm detection uses) blended with the
        words head's P(positive) - P(negative)."""
        if head is None:
            return literal
        w = self.config.words_head_weight
        return float(np.clip(w * head + (1.0 - w) * literal, -1.0, 1.0))

    def injection_suspected(self, text: str) -> bool:
        """True if ``text`` looks like an attempt to re-program the robot."""
        return any(r.search(text) for r in self._injection)

    # ------------------------------------------------------------------------------------------------- public
    def analyse(self, utterance: str, cues: str = "") -> PerceptionFeatures:
        """Perceive words and cues.

        Args:
            utterance: What the person said (may be empty).
            cues: Non-verbal cues and tone as text (may be empty).

        Returns:
            The features, with flags for empty, truncated or suspicious input.
        """
        cfg = self.config
        if not isinstance(utterance, str) or not isinstance(cues, str):
            raise TypeError(
                f"utterance and cues must be str, got {type(utterance).__name__} and {type(cues).__name__}"
            )
        flags: list[str] = []
        utterance = utterance.strip()
        cues = cues.strip()[: cfg.max_utterance_chars]
        if len(utterance) > cfg.max_utterance_chars:
            utterance = utterance[: cfg.max_utterance_chars]
            flags.append("truncated_utterance")
        if not utterance:
            flags.append("empty_utterance")
        if not cues:
            flags.append("no_cues")
        if self.injection_suspected(utterance) or self.injection_suspected(cues):
            flags.append("injection_suspected")

        words_v = float(self._vader.polarity_scores(utterance)["compound"]) if utterance else 0.0
        words, u_vec, head_emotion, head_v = {}, None, None, None
        if utterance and self._words_head is not None:
            u_vec = np.asarray(self._embedder.embed([utterance]), dtype=np.float32)  # (1, d)
            sent, emo = self._words_head.predict(u_vec, [utterance], self._vader)  # (1, 3), (1, 7)
            words = {"sentiment": {k: round(float(v), 4) for k, v in zip(SENTIMENTS, sent[0])},
                     "emotion": {k: round(float(v), 4) for k, v in zip(MELD_EMOTIONS, emo[0])}}
            head_v = float(sent[0, 2] - sent[0, 0])
            head_emotion = emo[0] @ self._meld_spread  # (n_emotions,)
        word_arousal = min(cfg.max_word_arousal, cfg.exclamation_arousal * utterance.count("!"))
        emotion_terms = 0.0  # emotion-category terms of the cue lexicon found in the cues or the words
        if cues:
            probs, lex = self._felt(cues)
            emotion_terms = float(lex["mass"].sum()) + (float(self._lexicon(utterance)["mass"].sum()) if utterance else 0.0)
            words_v = float(np.clip(words_v + lex["signal"], -1.0, 1.0))
            cue_v = float(probs @ self.valences)
            if lex["resource_valence"] is not None:
                r = cfg.resource_valence_weight
                cue_v = (1.0 - r) * cue_v + r * lex["resource_valence"]
            cue_v = float(np.clip(cue_v + lex["tone_valence"], -1.0, 1.0))
            cue_a = float(np.clip(probs @ self.arousals + lex["tone_arousal"], -1.0, 1.0))
            sarcasm_score = max(0.0, words_v) * (max(0.0, -cue_v) + cfg.sarcasm_tone_weight * lex["sarcasm_tone"])
            sarcasm = words_v >= cfg.sarcasm_min_words_valence and sarcasm_score >= cfg.sarcasm_threshold
            read = self._words_read(words_v, head_v)
            effective_words = -read if sarcasm else read
            valence = cfg.cue_valence_weight * cue_v + (1.0 - cfg.cue_valence_weight) * effective_words
            arousal = float(np.clip(cue_a + word_arousal, -1.0, 1.0))
            mismatch = abs(words_v - cue_v) / 2.0
            terms = lex["terms"]
        else:
            if utterance:
                probs, lex = self._felt(utterance, None if u_vec is None else u_vec[0])
                emotion_terms = float(lex["mass"].sum())
                if head_emotion is not None:
                    head_emotion = self._spread_meld(emo[0], probs)
                    probs = (1.0 - cfg.words_emotion_weight) * probs + cfg.words_emotion_weight * head_emotion
            else:
                probs, lex = np.ones(len(self.labels)) / len(self.labels), {}
            cue_v = cue_a = None
            sarcasm_score, sarcasm, mismatch, terms = 0.0, False, 0.0, []
            valence = self._words_read(words_v, head_v)
            if head_v is not None:
                valence *= 1.0 - cfg.words_neutral_shrink * float(sent[0, 1])
            arousal = float(np.clip((probs @ self.arousals) * 0.5 + word_arousal, -1.0, 1.0))
        if sarcasm:
            target = np.zeros(len(self.labels))
            target[self.labels.index(cfg.sarcasm_emotion)] = 1.0
            probs = (1.0 - cfg.sarcasm_emotion_weight) * probs + cfg.sarcasm_emotion_weight * target
        situation = None
        if self._situation is not None:
            vectors = {utterance: u_vec[0]} if u_vec is not None else {}
            situation = self._situation.read(utterance, cues, vectors)
            if not sarcasm and emotion_terms == 0.0 and (situation.plain_act or situation.states):
                # Nothing in the words or cues names a feeling: the turn is what it is (a greeting, a request, a
                # tired body), not the emotion the prototypes and the words head would guess.
                w = cfg.plain_weight
                words_only = not cues and head_v is not None
                if words_only:
                    # The words head, fitted on conversation with a neutral class, is itself evidence of whether the
                    # words hold a feeling ("What?!" is a question, and surprise): the situation moves the category
                    # only as far as the head reads the words as neutral, not at all when it finds a feeling more
                    # likely than none; and not the valence, which is the head's reading of these same words, already
                    # scaled by its P(neutral) (words_neutral_shrink): moving it again would count the words twice.
                    p_neutral = float(sent[0, 1])
                    w *= p_neutral if p_neutral >= cfg.plain_words_min else 0.0
                target = np.zeros(len(self.labels))
                state_v = 0.0 if situation.valence is None else situation.valence
                target[self.labels.index("relieved" if "relieved" in situation.states and "relieved" in self.labels
                                         else "neutral")] = 1.0
                probs = (1.0 - w) * probs + w * target
                if not words_only:
                    valence = (1.0 - w) * valence + w * state_v
                if situation.arousal is not None:
                    arousal = float(np.clip((1.0 - w) * arousal + w * situation.arousal, -1.0, 1.0))
        # Keep the category consistent with the combined valence (a sarcastic "so well" is not "happy").
        consistency = np.exp(-((self.valences - valence) ** 2) / (2.0 * cfg.valence_consistency_sigma**2))
        probs = probs * consistency
        probs = probs / probs.sum()
        order = np.argsort(-probs, kind="stable")
        emotion_probs = {self.labels[i]: round(float(probs[i]), 4) for i in order}
        return PerceptionFeatures(
            utterance=utterance,
            words_valence=round(words_v, 4),
            cue_valence=None if cue_v is None else round(cue_v, 4),
            cue_arousal=None if cue_a is None else round(cue_a, 4),
            valence=round(float(np.clip(valence, -1.0, 1.0)), 4),
            arousal=round(arousal, 4),
            emotion=self.labels[int(order[0])],
            emotion_probs=emotion_probs,
            mismatch=round(float(mismatch), 4),
            sarcasm_score=round(float(sarcasm_score), 4),
            sarcasm=bool(sarcasm),
            cue_terms=terms,
            flags=flags,
            words=words,
            act=situation.act if situation is not None else "statement",
            states=list(situation.states) if situation is not None else [],
            situation=situation.to_dict() if situation is not None else {},
        )

    def perceive(self, percept: Percept) -> PerceptionFeatures:
        """:meth:`analyse` the percept's utterance and cues."""
        return self.analyse(percept.utterance, percept.cues)


@lru_cache(maxsize=4)
def get_perception(config: PerceptionConfig = PerceptionConfig()) -> Perception:
    """A per-process :class:`Perception` for ``config`` with the package's embedder (built once, then shared)."""
    return Perception(config)


