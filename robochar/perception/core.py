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

This module holds the reader (:class:`Perception`) and the injection check. Its weights and thresholds are in
:mod:`.config`, what it returns in :mod:`.features`, the cue lexicon's scan in :mod:`.cues`.

Example:
    >>> features = Perception().perceive(percept)
    >>> features.sarcasm, features.emotion, round(features.valence, 2)
"""

from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path

import numpy as np

from robochar import DATA_DIR
from robochar.util import yamlio
from robochar.percept import Percept
from robochar.perception.config import MELD_SPREADS, PerceptionConfig
from robochar.perception.cues import CueLexicon
from robochar.perception.features import FLAGS, PerceptionFeatures
from robochar.perception.situation import SituationReader
from robochar.perception.words import MELD_EMOTIONS, SENTIMENTS

# The config, the features and their constants live in .config and .features; they stay importable from here.
__all__ = ["FLAGS", "MELD_SPREADS", "PERCEPTION_DIR", "Perception", "PerceptionConfig", "PerceptionFeatures",
           "get_perception", "injection_suspected"]

PERCEPTION_DIR = DATA_DIR / "perception"


@lru_cache(maxsize=4)
def _load_yaml(path: str) -> dict:
    with open(path, encoding="utf-8") as fh:
        return yamlio.safe_load(fh)


def category_valences(data_dir: Path | None = None) -> dict[str, float]:
    """Each emotion category's valence, its centre on the circumplex (``emotions.yaml``): what naming the category
    says of the person's mood ("disappointed" is a bad one whatever a near-zero valence reading says)."""
    emotions = _load_yaml(str(Path(data_dir or PERCEPTION_DIR) / "emotions.yaml"))["emotions"]
    return {name: float(e["valence"]) for name, e in emotions.items()}


def category_arousals(data_dir: Path | None = None) -> dict[str, float]:
    """Each emotion category's arousal, its centre on the circumplex (``emotions.yaml``): "frustrated" is an
    aroused bad mood, "disappointed" a low one."""
    emotions = _load_yaml(str(Path(data_dir or PERCEPTION_DIR) / "emotions.yaml"))["emotions"]
    return {name: float(e["arousal"]) for name, e in emotions.items()}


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
        self._lexicon = CueLexicon(_load_yaml(str(data_dir / "cue_lexicon.yaml")), self.labels, self.valences)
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

    # ----------------------------------------------------------------------------------------------- channels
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
        lex = self._lexicon.scan(text)
        p = self.config.embedding_weight * self._embedding_probs(text, vec)
        if lex["mass"].sum() > 0:
            p = p + self.config.lexicon_weight * lex["mass"] / lex["mass"].sum()
        lex["resource_valence"] = None
        if self._resources is not None and lex["mass"].sum() == 0:
            # A back-off: the general resources read cues whose words the curated lexicon does not know.
            # Communicative gestures (the lexicon's signals, e.g. a thumbs-up) belong to the words' channel, not the
            # felt state: the resources read the cue without them.
            felt_text = text
            for regex, kind, _ in self._lexicon.entries:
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
            emotion_terms = float(lex["mass"].sum()) + (
                float(self._lexicon.scan(utterance)["mass"].sum()) if utterance else 0.0)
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


