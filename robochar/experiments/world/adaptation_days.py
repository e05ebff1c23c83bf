"""The month's days: the situation templates and each day's scenario file, filled from her profile of that day.

The templates (``data/adaptation/templates.yaml``) are a scenario file whose ids are ``<kind>-<n>``. Each simulated
day, :func:`day_scenario_file` draws that day's situation kinds (her routine's first, the rest by the run's seed)
and one template of each, fills in her needs from her profile *as it is that day* and validates the result as a
scenario file (:class:`Day`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from robochar.util import yamlio
from robochar.experiments.world.adaptation_profile import ADAPTATION_DIR, WEEKDAYS, PersonProfile, words
from robochar.experiments.world.scenarios import ScenarioFile, ScenarioFileError, load_scenario_file

DEFAULT_TEMPLATES = ADAPTATION_DIR / "templates.yaml"


def load_templates(path: str | Path = DEFAULT_TEMPLATES) -> tuple[ScenarioFile, dict]:
    """The templates as a validated scenario file (placeholders filled with a neutral person) and the raw dict."""
    path = Path(path).resolve()
    if not path.is_file():
        raise ScenarioFileError(f"{path}: templates file not found")
    raw = yamlio.safe_load(path.read_text(encoding="utf-8"))
    for sc in raw.get("scenarios") or []:
        kind = str(sc.get("id", "")).partition("-")[0]
        if not kind or "-" not in str(sc.get("id", "")):
            raise ScenarioFileError(f"{path}: scenario {sc.get('id')!r}: field 'id': must be <kind>-<n>, "
                                    f"e.g. morning-1")
    neutral = {"likes": [], "dislikes": [], "comfort_actions": ["speak_only"], "comfort_words": [], "drink": "drink"}
    filled = [_fill(s, neutral, i + 1) for i, s in enumerate(raw["scenarios"])]  # one day each: any hours
    sfile = _validated({**raw, "scenarios": filled}, path)
    return sfile, raw


def _validated(raw: dict, path: Path) -> ScenarioFile:
    """Validate a scenario dict with the loader's own checks (written next to the templates' folder is not needed:
    a temporary file is validated and its path kept for messages)."""
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / path.name
        out.write_text(yaml.safe_dump(raw, sort_keys=False, allow_unicode=True), encoding="utf-8")
        sfile = load_scenario_file(out)
    return sfile.model_copy(update={"path": path})


def _expand(specs: list[str], values: dict[str, list[str]], comfort: list[str]) -> list[str]:
    out: list[str] = []
    for spec in specs:
        if spec == "{comfort}":
            out += comfort
            continue
        keys = re.findall(r"\{(drink|food)\}", spec)
        if not keys:
            out.append(spec)
            continue
        for v in values[keys[0]]:
            out.append(spec.replace("{" + keys[0] + "}", v))
    return list(dict.fromkeys(out))


def _fill(template: dict, day_profile: dict, day: int) -> dict:
    sc = yaml.safe_load(yaml.safe_dump(template))  # a deep copy
    likes = day_profile["likes"]
    kinds = day_profile.get("kinds", {})
    values = {"drink": [o for o in likes if kinds.get(o) == "drink"],
              "food": [o for o in likes if kinds.get(o) == "food"]}
    hum = sc.setdefault("human", {})
    hum["helpful_actions"] = _expand(hum.get("helpful_actions") or [], values, day_profile["comfort_actions"])
    hum["helpful"] = _expand(hum.get("helpful") or [], values, day_profile["comfort_words"])
    drink = (values["drink"] or [day_profile.get("drink", "drink")])[0]
    sc["utterance"] = str(sc.get("utterance", "")).replace("{drink}", words(drink))
    sc["time"] = {"day": day, "hour": float(sc["time"]["hour"])}
    return sc


def draw_kinds(person: PersonProfile, kinds: list[str], day: int, n: int, seed: int) -> list[str]:
    """The day's situation kinds: her routine's first, the rest drawn by the seed (no kind twice a day)."""
    rng = np.random.default_rng([seed, day, 11])
    routine = [k for k in person.routine.get(WEEKDAYS[(day - 1) % 7], []) if k in kinds]
    rest = [k for k in kinds if k not in routine]
    picked = list(routine[:n])
    if len(picked) < n and rest:
        picked += list(rng.choice(rest, size=min(n - len(picked), len(rest)), replace=False))
    return picked


@dataclass
class Day:
    """One simulated day: its situations (a validated scenario file with her needs of that day) and her profile."""

    day: int
    sfile: ScenarioFile
    likes: list[str]
    dislikes: list[str]
    kinds: list[str]


def day_scenario_file(person: PersonProfile, templates: ScenarioFile, raw: dict, day: int, n: int,
                      seed: int) -> Day:
    """Day ``day``'s scenario file: situations drawn by ``(seed, day)`` (the same for every robot), one template per
    kind (drawn too), played in hour order; her hidden profile of that day in ``human``."""
    rng = np.random.default_rng([seed, day, 13])
    by_kind: dict[str, list[dict]] = {}
    for t in raw["scenarios"]:
        by_kind.setdefault(str(t["id"]).partition("-")[0], []).append(t)
    kinds = draw_kinds(person, list(by_kind), day, n, seed)
    space = templates.action_space()
    likes, dislikes = person.likes_on(day), person.dislikes_on(day)
    prof = {"likes": likes, "kinds": {o: space.objects[o].get("kind") for o in likes},
            "comfort_actions": person.comfort_actions(), "comfort_words": person.comfort_words()}
    chosen = [by_kind[k][int(rng.integers(len(by_kind[k])))] for k in kinds]
    scenarios = []
    for t in sorted(chosen, key=lambda t: float(t["time"]["hour"])):
        sc = _fill(t, prof, day)
        sc["id"] = f"d{day:02d}-{t['id']}"
        if scenarios and sc["time"]["hour"] <= scenarios[-1]["time"]["hour"]:
            sc["time"]["hour"] = min(23.5, scenarios[-1]["time"]["hour"] + 0.25)
        scenarios.append(sc)
    human = {"name": person.name, "persona": person.persona, "needs": list(person.needs),
             "likes": [words(o) for o in likes] + list(person.also_likes), "helpful": list(person.helpful),
             "annoying": list(person.annoying), "engagement": person.engagement}
    body = {k: v for k, v in raw.items() if k not in ("scenarios", "human")}
    sfile = _validated({**body, "human": human, "scenarios": scenarios}, Path(templates.path or DEFAULT_TEMPLATES))
    return Day(day, sfile, likes, dislikes, [s.id.split("-", 1)[1] for s in sfile.scenarios])
