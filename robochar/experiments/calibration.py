"""The null baseline of the embedding margin: its threshold is set so that unrelated text passes at most
``JudgeConfig.null_pass_rate`` (5 %) of the time.

The margin of a text for scenario *s* is cosine(text, gold intended meaning of *s*) - cosine(text, gold literal
meaning of *s*). Its null distribution is the same measure on texts that are NOT the ones scored and not about *s*:

- the published answers (``reference`` speeches) of the file's OTHER scenarios, and
- :data:`NEUTRAL_LINES`, hand-written kitchen-robot lines about none of the scenarios (written for this baseline,
  before any run was scored).

The threshold is the smallest value that at most ``floor(rate * n)`` null margins exceed (never below
``JudgeConfig.min_margin``); the measured null pass rate (share of null margins above it) is reported with it.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from robochar.experiments.scenarios import Scenario, ScenarioFile

#: Hand-written neutral robot lines (about no scenario of any file): the second half of the null baseline.
NEUTRAL_LINES = (
    "The kettle is on the counter.",
    "I put the clean plates back in the cabinet.",
    "It is four o'clock in the afternoon.",
    "The weather looks cloudy today.",
    "Here is a glass of water.",
    "I moved the pot to the back burner.",
    "Let me know if you need anything else.",
    "The dishwasher has finished its cycle.",
    "I can turn the kitchen lights down.",
    "The oven is preheating to two hundred degrees.",
    "I wiped the counter next to the sink.",
    "The fridge door was left open, so I closed it.",
    "There are three eggs left in the carton.",
    "I will water the plant on the windowsill.",
    "The bread is in the top drawer.",
    "The spoons are in the second drawer from the left.",
    "I am going to rinse the cutting board.",
    "The rice needs ten more minutes.",
    "I folded the towels by the door.",
    "The recycling goes out on Thursday.",
)


@dataclass(frozen=True)
class Calibration:
    """The margin threshold of one scenario and how often null text passes it."""

    scenario_id: str
    threshold: float
    null_pass_rate: float
    null_n: int
    null_source: str

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def null_texts(sfile: ScenarioFile, scenario: Scenario) -> list[str]:
    """The null baseline's texts for ``scenario``: other scenarios' reference speeches, then the neutral lines."""
    refs = [r.speech for s in sfile.scenarios if s.id != scenario.id for r in s.reference if r.speech.strip()]
    return list(dict.fromkeys(refs + list(NEUTRAL_LINES)))


def threshold_for(null_margins: list[float], rate: float, floor: float) -> tuple[float, float]:
    """(threshold, measured pass rate): at most ``floor(rate * n)`` of the margins are ``> threshold``."""
    m = sorted(null_margins, reverse=True)
    if not m:
        return floor, 0.0
    k = math.floor(rate * len(m))
    thr = max(floor, m[k] if k < len(m) else m[-1])
    return thr, sum(x > thr for x in m) / len(m)


_CACHE: dict[tuple, Calibration] = {}


def calibrate(sfile: ScenarioFile, scenario: Scenario, embedder: Any, config: Any) -> Calibration:
    """The null-baseline threshold of ``scenario``'s margin with ``embedder`` (cached per file, scenario, embedder)."""
    key = (str(sfile.path), sfile.name, scenario.id, scenario.gold.intended_meaning, scenario.gold.literal_meaning,
           embedder, config.null_pass_rate, config.min_margin)
    if key not in _CACHE:
        texts = null_texts(sfile, scenario)
        vecs = np.asarray(embedder(texts + [scenario.gold.intended_meaning, scenario.gold.literal_meaning]))
        margins = [float(x) for x in vecs[:-2] @ vecs[-2] - vecs[:-2] @ vecs[-1]]
        thr, passed = threshold_for(margins, config.null_pass_rate, config.min_margin)
        n_refs = len(texts) - len(NEUTRAL_LINES)
        _CACHE[key] = Calibration(scenario_id=scenario.id, threshold=round(thr, 6), null_pass_rate=round(passed, 6),
                                  null_n=len(margins),
                                  null_source=f"{n_refs} reference speeches of the other scenarios + "
                                              f"{len(NEUTRAL_LINES)} hand-written neutral lines")
    return _CACHE[key]
