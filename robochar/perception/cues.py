"""The cue lexicon (``data/perception/cue_lexicon.yaml``) and its scan of a text.

The lexicon's emotion words, communicative signals (a thumbs-up), tone markers ("flat", "dry") and loudness markers
become regular expressions. A modifier before an emotion word changes how much it counts (the file's header says
how): a diminisher ("less concerned"), an intensifier ("very") or a sequence marker ("then").
:class:`~robochar.perception.core.Perception` reads a text's felt state with the scan, beside the MiniLM prototypes
and the general resources (:mod:`.resources`).
"""

from __future__ import annotations

import re

import numpy as np

from robochar.perception.situation import term_pattern


class CueLexicon:
    """The cue lexicon's terms as regular expressions, and the scan of a text with them.

    Args:
        lex: The parsed ``cue_lexicon.yaml``.
        labels: The emotion categories, in ``emotions.yaml``'s order.
        valences: (n_emotions,) each category's valence.

    Raises:
        ValueError: The lexicon names a category not in ``labels``.

    Attributes:
        entries: (regex, kind, payload) per term; kind is "emotion", "signal", "tone" or "arousal".
    """

    def __init__(self, lex: dict, labels: list[str], valences: np.ndarray) -> None:
        self.labels = labels
        self.valences = valences
        unknown = set(lex["emotions"]) - set(self.labels)
        if unknown:
            raise ValueError(f"cue_lexicon.yaml: unknown emotion categories {sorted(unknown)}; allowed: {self.labels}")
        entries: list[tuple[re.Pattern, str, object]] = []  # (regex, kind, payload)
        for label, terms in lex["emotions"].items():
            entries += [(re.compile(term_pattern(t), re.I), "emotion", label) for t in terms]
        entries += [(re.compile(term_pattern(t), re.I), "signal", float(v)) for t, v in lex["signals"].items()]
        entries += [(re.compile(term_pattern(t), re.I), "tone", v) for t, v in lex["tones"].items()]
        entries += [(re.compile(term_pattern(t), re.I), "arousal", float(v)) for t, v in lex["arousal"].items()]
        self.entries = entries
        mods = lex["modifiers"]
        self._mods = mods
        word = lambda terms: r"(?:" + "|".join(term_pattern(t) for t in terms) + r")"  # noqa: E731
        # A modifier right before the term, with at most one word in between ("less concerned", "not very happy").
        self._dim_re = re.compile(word(mods["diminishers"]) + r"\s+(?:\w+\s+)?$", re.I)
        self._int_re = re.compile(word(mods["intensifiers"]) + r"\s+(?:\w+\s+)?$", re.I)
        self._seq_re = re.compile(word(mods["sequence"]), re.I)

    def scan(self, text: str) -> dict:
        """Scan ``text``: emotion mass per category, signal valence, tone and arousal shifts, matched terms."""
        hits = []
        for regex, kind, payload in self.entries:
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
