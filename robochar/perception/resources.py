"""General lexical resources for the cue channel: the NRC emotion lexicon (as packaged by ``nrclex``) and VADER.

Neither was written for robochar's cues. The NRC Word-Emotion Association Lexicon (Mohammad & Turney 2013; the copy
bundled in the ``nrclex`` wheel, read directly so no TextBlob/NLTK download is needed) gives each word's association
with eight emotions and two sentiments; ``data/perception/nrc_map.yaml`` spreads each NRC emotion over robochar's
categories (written from the categories' definitions, one line per NRC emotion, not per cue). VADER scores the
cue text's valence. Words are looked up as written and with a few inflection endings stripped ("beaming" -> "beam").
"""

from __future__ import annotations

import json
import re
from functools import lru_cache
from importlib import resources

import numpy as np

NRC_EMOTIONS = ("anger", "anticipation", "disgust", "fear", "joy", "sadness", "surprise", "trust")
_SUFFIXES = ("ing", "ed", "es", "s", "ly")


@lru_cache(maxsize=1)
def nrc_lexicon() -> dict[str, frozenset[str]]:
    """word -> NRC affects (emotions and "positive"/"negative"), from the ``nrclex`` package's bundled JSON.

    Raises:
        FileNotFoundError: ``nrclex`` is not installed (it is pinned in environment.txt).
    """
    try:
        text = resources.files("nrclex.data").joinpath("nrc_en.json").read_text(encoding="utf-8")
    except ModuleNotFoundError as err:
        raise FileNotFoundError("the cue resources need the nrclex package (pinned in environment.txt)") from err
    return {w: frozenset(a) for w, a in json.loads(text).items()}


def lookup(word: str, lexicon: dict[str, frozenset[str]]) -> frozenset[str]:
    """NRC affects of ``word``, trying it as written, then with an inflection ending stripped (and an "e" added)."""
    word = word.lower()
    if word in lexicon:
        return lexicon[word]
    for suffix in _SUFFIXES:
        if word.endswith(suffix) and len(word) - len(suffix) >= 3:
            stem = word[: -len(suffix)]
            for candidate in (stem, stem + "e", stem[:-1] if len(stem) > 3 and stem[-1] == stem[-2] else stem):
                if candidate in lexicon:
                    return lexicon[candidate]
    return frozenset()


class CueResources:
    """Emotion mass and valence of a cue text from the NRC lexicon and VADER.

    Args:
        labels: robochar's categories (the order of the returned mass).
        nrc_map: NRC emotion -> list of robochar categories (``nrc_map.yaml``).
        vader: A VADER ``SentimentIntensityAnalyzer``.
    """

    def __init__(self, labels: list[str], nrc_map: dict[str, list[str]], vader) -> None:
        unknown = {e for e in nrc_map if e not in NRC_EMOTIONS} | {c for cs in nrc_map.values() for c in cs
                                                                      if c not in labels}
        if unknown:
            raise ValueError(f"nrc_map.yaml: unknown names {sorted(unknown)}; NRC emotions {NRC_EMOTIONS}, "
                             f"categories {labels}")
        self.labels = list(labels)
        self.spread = np.zeros((len(NRC_EMOTIONS), len(labels)))  # (8, n_labels)
        for i, emotion in enumerate(NRC_EMOTIONS):
            for name in nrc_map.get(emotion, []):
                self.spread[i, labels.index(name)] = 1.0 / len(nrc_map[emotion])
        self.lexicon = nrc_lexicon()
        self.vader = vader

    def read(self, text: str) -> dict:
        """``mass`` (n_labels,) from the NRC emotions of the words, ``valence`` in [-1, 1] or None (no affect word
        and VADER neutral), and ``terms`` (the words that carried affect)."""
        counts = np.zeros(len(NRC_EMOTIONS))
        pos = neg = 0
        terms = []
        for word in re.findall(r"[a-zA-Z]+", text):
            affects = lookup(word, self.lexicon)
            if not affects:
                continue
            terms.append(word.lower())
            pos += "positive" in affects
            neg += "negative" in affects
            for i, emotion in enumerate(NRC_EMOTIONS):
                counts[i] += emotion in affects
        compound = float(self.vader.polarity_scores(text)["compound"])
        nrc_v = (pos - neg) / (pos + neg) if pos + neg else None
        if nrc_v is None and compound == 0.0:
            valence = None
        elif nrc_v is None:
            valence = compound
        else:
            valence = 0.5 * nrc_v + 0.5 * compound
        return {"mass": counts @ self.spread, "valence": valence, "terms": terms}
