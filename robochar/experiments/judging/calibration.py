"""The null baseline of the embedding margin: its threshold is set on one half of a null set and its pass rate
measured on the other half, so the reported rate is not measured on the texts that set it.

The margin of a text for scenario *s* is cosine(text, gold intended meaning of *s*) - cosine(text, gold literal
meaning of *s*). Its null distribution is the same measure on texts that show no meaning of *s* but would pass a
careless margin: generic sympathetic, joyful and polite lines and neutral kitchen talk (``data/judging/null_lines.yaml``,
written for this baseline before any labelled answer), and the published answers (``reference`` speeches) of the
file's OTHER scenarios. Each text goes to the ``calibration`` or the ``held_out`` half by a fixed hash of its words.

The threshold is the smallest value that at most ``floor(rate * n)`` calibration margins exceed (never below
``JudgeConfig.min_margin``); the pass rate on the held-out half is reported beside it, with its n.
"""

from __future__ import annotations

import hashlib
import math
from dataclasses import asdict, dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from robochar import DATA_DIR
from robochar.util import yamlio
from robochar.experiments.world.scenarios import Scenario, ScenarioFile

NULL_LINES_FILE = DATA_DIR / "judging" / "null_lines.yaml"
NULL_GROUPS = ("generic_sympathy", "generic_joy", "polite", "neutral")


@lru_cache(maxsize=4)
def null_lines(path: str | Path = NULL_LINES_FILE) -> dict[str, tuple[str, ...]]:
    """The hand-written null lines by group (``generic_sympathy``, ``generic_joy``, ``polite``, ``neutral``).

    Raises:
        ValueError: A group is missing or empty (names it and the allowed groups).
    """
    raw = yamlio.safe_load(Path(path).read_text(encoding="utf-8")) or {}
    out = {}
    for group in NULL_GROUPS:
        lines = raw.get(group)
        if not isinstance(lines, list) or not lines or not all(isinstance(x, str) and x.strip() for x in lines):
            raise ValueError(f"{path}: group {group!r} must be a non-empty list of lines; groups: {list(NULL_GROUPS)}")
        out[group] = tuple(x.strip() for x in lines)
    return out


def half_of(text: str) -> str:
    """``calibration`` or ``held_out``: a fixed split by the SHA-1 of the lower-cased text."""
    digest = hashlib.sha1(" ".join(text.lower().split()).encode("utf-8")).hexdigest()
    return "held_out" if int(digest, 16) % 2 else "calibration"


@dataclass(frozen=True)
class Calibration:
    """The margin threshold of one scenario and how often null text of the held-out half passes it."""

    scenario_id: str
    threshold: float
    calibration_pass_rate: float
    calibration_n: int
    null_pass_rate: float  # on the held-out half
    null_n: int            # held-out half
    null_source: str

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def null_texts(sfile: ScenarioFile, scenario: Scenario) -> list[str]:
    """The null baseline's texts for ``scenario``: the hand-written null lines, then the other scenarios' reference
    speeches."""
    refs = [r.speech for s in sfile.scenarios if s.id != scenario.id for r in s.reference if r.speech.strip()]
    lines = [x for group in NULL_GROUPS for x in null_lines()[group]]
    return list(dict.fromkeys(lines + refs))


def threshold_for(null_margins: list[float], rate: float, floor: float) -> tuple[float, float]:
    """(threshold, measured pass rate): at most ``floor(rate * n)`` of the margins are ``> threshold``."""
    m = sorted(null_margins, reverse=True)
    if not m:
        return floor, 0.0
    k = math.floor(rate * len(m))
    thr = max(floor, m[k] if k < len(m) else m[-1])
    return thr, sum(x > thr for x in m) / len(m)


def margins(embedder: Any, texts: list[str], scenario: Scenario) -> list[float]:
    """cos(text, intended) - cos(text, literal) of each text (unit vectors from ``embedder``)."""
    if not texts:
        return []
    vecs = np.asarray(embedder(list(texts) + [scenario.gold.intended_meaning, scenario.gold.literal_meaning]))
    return [float(x) for x in vecs[:-2] @ vecs[-2] - vecs[:-2] @ vecs[-1]]


_CACHE: dict[tuple, Calibration] = {}


def calibrate(sfile: ScenarioFile, scenario: Scenario, embedder: Any, config: Any) -> Calibration:
    """The threshold of ``scenario``'s margin with ``embedder``, set on the calibration half and measured on the
    held-out half (cached per file, scenario, embedder and settings)."""
    key = (str(sfile.path), sfile.name, scenario.id, scenario.gold.intended_meaning, scenario.gold.literal_meaning,
           embedder, config.null_pass_rate, config.min_margin)
    if key not in _CACHE:
        texts = null_texts(sfile, scenario)
        cal = [t for t in texts if half_of(t) == "calibration"]
        held = [t for t in texts if half_of(t) == "held_out"]
        thr, cal_rate = threshold_for(margins(embedder, cal, scenario), config.null_pass_rate, config.min_margin)
        held_m = margins(embedder, held, scenario)
        held_rate = sum(x > thr for x in held_m) / len(held_m) if held_m else 0.0
        n_refs = len(texts) - sum(len(v) for v in null_lines().values())
        _CACHE[key] = Calibration(scenario_id=scenario.id, threshold=round(thr, 6),
                                  calibration_pass_rate=round(cal_rate, 6), calibration_n=len(cal),
                                  null_pass_rate=round(held_rate, 6), null_n=len(held_m),
                                  null_source=f"hand-written generic, polite and neutral lines + {n_refs} reference "
                                              f"speeches of the other scenarios, split in halves by hash")
    return _CACHE[key]
