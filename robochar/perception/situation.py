"""The situation of a turn, besides its sentiment: the dialogue act of the words and the person's bodily states.

Sentiment alone reads "Good evening." said on coming in as disappointment and "Could you get me something to eat?"
as determination. This reads what the turn *is*:

* the **act** of the utterance: ``greeting``, ``farewell``, ``thanks``, ``request``, ``question`` or ``statement``
  (patterns of ``data/perception/situation.yaml``, checked in the file's order; the first match wins);
* the **states** the words and the cues show: ``tired``, ``hungry``, ``thirsty``, ``cold``, ``unwell``,
  ``relieved`` (each state's terms, negation-aware, and the cosine of the cue and of the words to the state's
  prototype sentences, a back-off used only when no state's terms matched), with the state's typical valence and arousal and the words of what helps (``needs``), which
  grounding matches against the scene's objects.

The file was written a priori from general English, blind to the labelled cases it is scored on
(``data/perception/situation_testset.yaml``, ``tests/test_situation.py``). Its ``needs`` lists had taken in items of
the project's own stories (lemonade, milk, cocoa, chamomile, the allotment's cheese sandwich); they were rewritten in
general words (the file's header says how) and ``tests/test_situation.py`` checks them against every top-level
scenario file's objects.

Without cues, :class:`~robochar.perception.core.Perception` lets the situation move only the emotion category, and
only as far as the words head reads the words as neutral (``PerceptionConfig.plain_words_min``).
"""

from __future__ import annotations

import re
from dataclasses import asdict, dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Annotated

import numpy as np
from pydantic import Field

from robochar import DATA_DIR
from robochar.util import yamlio
from robochar.util.configs import config_dataclass

SITUATION_FILE = DATA_DIR / "perception" / "situation.yaml"
#: Dialogue acts, in the order the file's patterns are checked; "statement" when none matches.
ACTS = ("greeting", "farewell", "thanks", "request", "question", "statement")
#: Acts that carry no feeling of their own: said plainly, they are not read as an emotion.
PLAIN_ACTS = ("greeting", "farewell", "thanks", "request", "question")
_NEGATION = re.compile(r"\b(?:not|no|never|isn't|aren't|wasn't|don't|doesn't|didn't|hardly|n't)\s+(?:\w+\s+)?$", re.I)


def term_pattern(term: str) -> str:
    """Regex for a lexicon term: whole words, a trailing * matches any word ending, spaces match any whitespace."""
    star = term.endswith("*")
    body = re.escape(term.rstrip("*")).replace(r"\ ", r"\s+")
    return r"\b" + body + (r"[\w'-]*" if star else r"\b")


@config_dataclass
class SituationConfig:
    """Thresholds of the situation reading (set a priori, not tuned on any labelled case).

    Attributes:
        prototype_min: Least cosine of the cues (or the words) to one of a state's prototype sentences for the state
            to be read without any of its terms. all-MiniLM gives about 0.6-0.8 for paraphrases of a short sentence.
        path: The situation file.
    """

    prototype_min: Annotated[float, Field(gt=0.0, le=1.0)] = 0.6
    path: str = str(SITUATION_FILE)


@dataclass
class SituationReading:
    """What the turn is.

    Attributes:
        act: One of :data:`ACTS`.
        states: The states read, in the file's order.
        evidence: State -> what showed it (matched terms, or ``"~<prototype>"`` with its cosine).
        needs: The states' words of what helps (deduplicated, in order).
        valence, arousal: Mean typical valence and arousal of the states (None without states).
    """

    act: str = "statement"
    states: list[str] = field(default_factory=list)
    evidence: dict[str, list[str]] = field(default_factory=dict)
    needs: list[str] = field(default_factory=list)
    valence: float | None = None
    arousal: float | None = None

    @property
    def plain_act(self) -> bool:
        """The act is a greeting, farewell, thanks, request or question."""
        return self.act in PLAIN_ACTS

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict | None) -> "SituationReading":
        return cls(**(d or {}))


@lru_cache(maxsize=4)
def load_situation(path: str = str(SITUATION_FILE)) -> dict:
    """The situation file, checked: acts among :data:`ACTS`, every pattern compiles, every state complete.

    Raises:
        ValueError: Naming the file, the entry and the field.
    """
    data = yamlio.safe_load(Path(path).read_text(encoding="utf-8"))
    where = Path(path).name
    unknown = set(data.get("acts", {})) - set(ACTS)
    if unknown:
        raise ValueError(f"{where}: field 'acts': unknown acts {sorted(unknown)}; allowed: {list(ACTS)}")
    for key in ("acts", "states"):
        if not isinstance(data.get(key), dict) or not data[key]:
            raise ValueError(f"{where}: field {key!r}: a non-empty mapping is required")
    try:
        acts = {a: [re.compile(p, re.I) for p in data["acts"][a]] for a in ACTS if a in data["acts"]}
        not_requests = [re.compile(p, re.I) for p in data.get("not_requests") or []]
    except re.error as exc:
        raise ValueError(f"{where}: a pattern does not compile: {exc}") from exc
    states = {}
    for name, s in data["states"].items():
        missing = {"terms", "prototypes", "needs", "valence", "arousal"} - set(s)
        if missing:
            raise ValueError(f"{where}: state {name!r}: missing fields {sorted(missing)}")
        for f in ("valence", "arousal"):
            if not -1.0 <= float(s[f]) <= 1.0:
                raise ValueError(f"{where}: state {name!r}: field {f!r} must be in [-1, 1], got {s[f]!r}")
        states[name] = {"terms": [re.compile(term_pattern(t), re.I) for t in s["terms"]],
                        "not_terms": [re.compile(term_pattern(t), re.I) for t in s.get("not_terms") or []],
                        "prototypes": list(s["prototypes"]), "needs": list(s["needs"]),
                        "valence": float(s["valence"]), "arousal": float(s["arousal"])}
    try:
        leaving = [re.compile(p, re.I) for p in data.get("leaving_cues") or []]
    except re.error as exc:
        raise ValueError(f"{where}: field 'leaving_cues': a pattern does not compile: {exc}") from exc
    return {"acts": acts, "not_requests": not_requests, "states": states, "leaving": leaving}


def leaving_in(cues: str, situation: dict | None = None) -> str | None:
    """The words of ``cues`` that show the person leaving (the situation file's ``leaving_cues``; "not" or
    "without" just before cancels one), or None."""
    situation = situation or load_situation()
    for p in situation.get("leaving", []):
        for m in p.finditer(cues or ""):
            if not re.search(r"\b(?:not|without|never|no)\s+(?:\w+\s+)?$", (cues or "")[max(0, m.start() - 20):m.start()],
                             re.I):
                return m.group(0)
    return None


def act_of(utterance: str, situation: dict | None = None) -> str:
    """The dialogue act of ``utterance`` (one of :data:`ACTS`) from the words alone: the first act of the
    situation file (``situation``: :func:`load_situation`'s result; default the shipped file) with a matching
    pattern, "statement" when none matches. Needs no embedder: the robot without emotion reads it too."""
    text = " ".join((utterance or "").split())
    if not text:
        return "statement"
    situation = situation or load_situation()
    for act, patterns in situation["acts"].items():
        if act == "request" and any(p.search(text) for p in situation["not_requests"]):
            continue
        if any(p.search(text) for p in patterns):
            return act
    return "statement"


class SituationReader:
    """Reads the act and the states of a turn.

    Args:
        embedder: Object with ``embed(list[str]) -> (n, d)`` L2-normalised rows.
        config: Thresholds and the file.
    """

    def __init__(self, embedder, config: SituationConfig | None = None) -> None:
        self.config = config or SituationConfig()
        self._file = load_situation(self.config.path)
        self._embedder = embedder
        self._proto, self._owner = [], []
        for name, s in self._file["states"].items():
            self._proto += s["prototypes"]
            self._owner += [name] * len(s["prototypes"])
        self._proto_vecs = np.asarray(embedder.embed(self._proto), dtype=np.float32)  # (n_prototypes, d)

    def act(self, utterance: str) -> str:
        """The dialogue act of ``utterance`` (one of :data:`ACTS`)."""
        return act_of(utterance, self._file)

    def _terms(self, text: str, state: dict) -> list[str]:
        masked = text
        for p in state["not_terms"]:
            masked = p.sub(lambda m: "~" * len(m.group(0)), masked)
        found = []
        for p in state["terms"]:
            for m in p.finditer(masked):
                if not _NEGATION.search(masked[:m.start()]):
                    found.append(m.group(0).lower())
        return found

    def read(self, utterance: str, cues: str, vectors: dict[str, np.ndarray] | None = None) -> SituationReading:
        """The situation of one turn.

        Args:
            utterance: What the person said.
            cues: The non-verbal cues as text.
            vectors: Already computed embeddings of ``utterance`` / ``cues`` (text -> (d,)), to save a call.

        Returns:
            The act, the states with their evidence, the needs and the states' valence and arousal.
        """
        texts = [t for t in (utterance.strip(), cues.strip()) if t]
        vectors = dict(vectors or {})
        todo = [t for t in texts if t not in vectors]
        if todo:
            vectors.update(zip(todo, np.asarray(self._embedder.embed(todo), dtype=np.float32)))
        sims = {t: self._proto_vecs @ vectors[t] for t in texts}  # text -> (n_prototypes,)
        out = SituationReading(act=self.act(utterance))
        if out.act == "statement" and leaving_in(cues, self._file):  # words that say nothing more, cues of leaving
            out.act = "farewell"
        found = {name: [term for t in texts for term in self._terms(t, state)]
                 for name, state in self._file["states"].items()}
        if not any(found.values()):
            # A back-off for words the terms do not know (as the general resources are for the cue lexicon): the
            # state whose prototype sentence is nearest, if near enough. Only when no term of any state matched.
            best = max(((float(sims[t][i]), i) for t in texts for i in range(len(self._owner))), default=(0.0, -1))
            if best[0] >= self.config.prototype_min:
                found[self._owner[best[1]]] = [f"~{self._proto[best[1]]} ({best[0]:.2f})"]
        for name, state in self._file["states"].items():
            evidence = found[name]
            if evidence:
                out.states.append(name)
                out.evidence[name] = list(dict.fromkeys(evidence))
                out.needs += [n for n in state["needs"] if n not in out.needs]
        if out.states:
            out.valence = round(float(np.mean([self._file["states"][s]["valence"] for s in out.states])), 4)
            out.arousal = round(float(np.mean([self._file["states"][s]["arousal"] for s in out.states])), 4)
        return out
