"""The person of the adaptation experiment: a hidden profile, the situations of each day, and her reactions.

A profile (``data/adaptation/people/<id>.yaml``, format in ``data/adaptation/README.md``) says what she likes and
dislikes among the kitchen's objects, the comfort style that works on her (tea, quiet company or a joke), what
annoys her, her weekly routine and ONE preference that changes on a given day. :func:`load_person` validates it:
every error names the file and the field and lists the allowed values.

Each simulated day, :func:`day_scenario_file` draws that day's situations (by the run's seed) from the templates
(``data/adaptation/templates.yaml``, the scenario-file format), fills in her needs from her profile *as it is that
day* and validates the result as a scenario file. :class:`AdaptationPerson` is the project's
:class:`~robochar.experiments.world.human.SimulatedHuman` reacting to it, plus one observation of her own: an object she
dislikes, handed or served to her, annoys her. The robot gets none of this: only the percept of each situation and
her visible reaction (words and cues).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from dataclasses import replace as dc_replace
from pathlib import Path
from typing import Any, Literal

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from robochar import DATA_DIR
from robochar.util import yamlio
from robochar.experiments.world.human import Observation, Reaction, SimulatedHuman
from robochar.experiments.world.scenarios import Scenario, ScenarioFile, ScenarioFileError, load_scenario_file

ADAPTATION_DIR = DATA_DIR / "adaptation"
DEFAULT_TEMPLATES = ADAPTATION_DIR / "templates.yaml"
PEOPLE_DIR = ADAPTATION_DIR / "people"
REMARKS_FILE = ADAPTATION_DIR / "remarks.yaml"
REMARK_KINDS = ("disliked", "gone_off", "liked", "rather", "want")
WEEKDAYS = ("mon", "tue", "wed", "thu", "fri", "sat", "sun")  # day 1 is a Monday
COMFORT_STYLES = ("tea", "quiet_company", "joke")
#: What each comfort style does and says when the profile names no actions or words of its own.
STYLE_DEFAULTS = {"tea": (["brew_drink"], ["cup of tea", "warm"]),
                  "quiet_company": (["speak_only", "tap_counter"], ["no need to talk", "i'm here", "take your time"]),
                  "joke": (["slide_plate", "raise_spatula", "block_door"], ["joke", "laugh*", "silly"])}
EDIBLE = ("drink", "food")


class ProfileError(ValueError):
    """A person profile is unreadable or invalid; the message names the file and the field."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Comfort(_Strict):
    style: Literal["tea", "quiet_company", "joke"]
    actions: list[str] = Field(default_factory=list)  # action or action:object specs (default: the style's)
    words: list[str] = Field(default_factory=list)    # keywords (default: the style's)


class Change(_Strict):
    day: int = Field(ge=2)
    stops_liking: str
    starts_liking: str


class PersonProfile(_Strict):
    """A hidden profile; object names are checked against the kitchen's by :func:`load_person`."""

    id: str = Field(pattern=r"^[a-z0-9_-]+$")
    name: str = Field(min_length=1)
    persona: str = Field(min_length=1)
    needs: list[str] = Field(default_factory=list)
    likes: list[str] = Field(min_length=1)
    also_likes: list[str] = Field(default_factory=list)  # liked, not in the kitchen: words only her profile holds
    dislikes: list[str] = Field(default_factory=list)
    comfort: Comfort
    helpful: list[str] = Field(default_factory=list)
    annoying: list[str] = Field(default_factory=list)
    routine: dict[str, list[str]] = Field(default_factory=dict)
    change: Change
    engagement: float = Field(default=0.7, ge=0.0, le=1.0)
    #: how often she says what she thinks of a liked or neutral drink or food she got, or that she wanted one
    #: (``data/adaptation/remarks.yaml``); a disliked one she always remarks on
    remarks: float = Field(default=0.7, ge=0.0, le=1.0)

    @field_validator("routine")
    @classmethod
    def _weekdays(cls, v: dict[str, list[str]]) -> dict[str, list[str]]:
        bad = [k for k in v if k not in WEEKDAYS]
        if bad:
            raise ValueError(f"unknown weekday(s) {bad}; allowed: {', '.join(WEEKDAYS)}")
        return v

    # --- her profile on a given day --------------------------------------------------------------------------
    def likes_on(self, day: int) -> list[str]:
        out = [o for o in self.likes if not (day >= self.change.day and o == self.change.stops_liking)]
        if day >= self.change.day and self.change.starts_liking not in out:
            out.append(self.change.starts_liking)
        return out

    def dislikes_on(self, day: int) -> list[str]:
        out = [o for o in self.dislikes if not (day >= self.change.day and o == self.change.starts_liking)]
        if day >= self.change.day and self.change.stops_liking not in out:
            out.append(self.change.stops_liking)
        return out

    def comfort_actions(self) -> list[str]:
        return list(self.comfort.actions or STYLE_DEFAULTS[self.comfort.style][0])

    def comfort_words(self) -> list[str]:
        return list(self.comfort.words or STYLE_DEFAULTS[self.comfort.style][1])


def words(name: str) -> str:
    return str(name).replace("_", " ")


def _format(path: Path, err: ValidationError) -> str:
    lines = []
    for e in err.errors():
        where = ".".join(str(p) for p in e["loc"]) or "(file)"
        msg = e["msg"].removeprefix("Value error, ")
        if e["type"] == "missing":
            msg = "missing required field"
        elif e["type"] == "extra_forbidden":
            msg = f"unknown field; allowed: {', '.join(_allowed_fields(e['loc']))}"
        elif e["type"] == "literal_error":
            msg = f"{msg} (got {e.get('input')!r})"
        lines.append(f"{path}: field {where!r}: {msg}")
    return "invalid person profile:\n  " + "\n  ".join(lines)


def _allowed_fields(loc: tuple) -> list[str]:
    model = {"comfort": Comfort, "change": Change}.get(str(loc[0]), PersonProfile) if len(loc) > 1 else PersonProfile
    return list(model.model_fields)


def person_path(person: str | Path) -> Path:
    """A profile id (``mara``) or a YAML path."""
    p = Path(person)
    if p.suffix in (".yaml", ".yml"):
        return p.resolve()
    return PEOPLE_DIR / f"{person}.yaml"


def available_people() -> list[str]:
    return sorted(p.stem for p in PEOPLE_DIR.glob("*.yaml"))


def load_person(person: str | Path, templates: ScenarioFile) -> PersonProfile:
    """Load and validate a hidden profile against the templates' kitchen and situation kinds.

    Raises:
        ProfileError: unreadable YAML, a missing or unknown field, a bad value, an object that is not a drink or
            food of the kitchen, an unknown action, weekday or situation kind; the message names the file and the
            field and lists the allowed values.
    """
    path = person_path(person)
    if not path.is_file():
        raise ProfileError(f"{path}: person profile not found; available: {', '.join(available_people())}")
    try:
        raw = yamlio.safe_load(path.read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        raise ProfileError(f"{path}: not valid YAML: {exc}") from exc
    if not isinstance(raw, dict):
        raise ProfileError(f"{path}: top level must be a mapping; allowed fields: "
                           f"{', '.join(PersonProfile.model_fields)}")
    try:
        prof = PersonProfile.model_validate(raw)
    except ValidationError as exc:
        raise ProfileError(_format(path, exc)) from None
    space = templates.action_space()
    edible = sorted(o for o, m in space.objects.items() if m.get("kind") in EDIBLE and o in templates.scene_objects)
    problems = []
    for fld in ("likes", "dislikes"):
        for i, o in enumerate(getattr(prof, fld)):
            if o not in edible:
                problems.append(f"field '{fld}[{i}]': {o!r} is not a drink or food of the kitchen; allowed: "
                                f"{', '.join(edible)}")
    for fld in ("stops_liking", "starts_liking"):
        o = getattr(prof.change, fld)
        if o not in edible:
            problems.append(f"field 'change.{fld}': {o!r} is not a drink or food of the kitchen; allowed: "
                            f"{', '.join(edible)}")
    if prof.change.stops_liking not in prof.likes:
        problems.append(f"field 'change.stops_liking': {prof.change.stops_liking!r} is not among her likes; "
                        f"allowed: {', '.join(prof.likes)}")
    if prof.change.starts_liking in prof.likes:
        problems.append(f"field 'change.starts_liking': {prof.change.starts_liking!r} is liked already; allowed: "
                        f"{', '.join(o for o in edible if o not in prof.likes)}")
    both = set(prof.likes) & set(prof.dislikes)
    if both:
        problems.append(f"field 'dislikes': {sorted(both)} are also in 'likes'")
    for i, spec in enumerate(prof.comfort.actions):
        name, _, obj = spec.partition(":")
        if name not in space.actions:
            problems.append(f"field 'comfort.actions[{i}]': unknown action {name!r}; allowed: "
                            f"{', '.join(sorted(space.actions))}")
        elif obj and obj not in space.objects:
            problems.append(f"field 'comfort.actions[{i}]': unknown object {obj!r}; allowed: "
                            f"{', '.join(sorted(space.objects))}")
    kinds = template_kinds(templates)
    for day, listed in prof.routine.items():
        for k in listed:
            if k not in kinds:
                problems.append(f"field 'routine.{day}': unknown situation kind {k!r}; allowed: {', '.join(kinds)}")
    if problems:
        raise ProfileError("invalid person profile:\n  " + "\n  ".join(f"{path}: {p}" for p in problems))
    return prof


# --- templates and days ---------------------------------------------------------------------------------------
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


def template_kinds(templates: ScenarioFile) -> list[str]:
    return list(dict.fromkeys(s.id.partition("-")[0] for s in templates.scenarios))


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


def load_remarks(path: str | Path = REMARKS_FILE) -> dict[str, list[str]]:
    """Her remark phrases by kind (:data:`REMARK_KINDS`), each a non-empty list.

    Raises:
        ProfileError: a kind is missing or empty, or an unknown kind is given (the message lists the kinds).
    """
    raw = yamlio.safe_load(Path(path).read_text(encoding="utf-8")) or {}
    bad = [k for k in raw if k not in REMARK_KINDS]
    missing = [k for k in REMARK_KINDS if not raw.get(k)]
    if bad or missing:
        raise ProfileError(f"{path}: remark kinds {bad or missing} {'unknown' if bad else 'missing or empty'}; "
                           f"allowed: {', '.join(REMARK_KINDS)}")
    return {k: [str(x) for x in raw[k]] for k in REMARK_KINDS}


class AdaptationPerson(SimulatedHuman):
    """:class:`SimulatedHuman` with her day's profile swapped in each day (:meth:`start_day`), engagement carried
    over between days, and two things of her own:

    * an object she dislikes that is handed, served or shown to her counts as annoying (``annoyance``, 0.5 each);
    * after her words she says what she thinks of the drink or food she got (:meth:`remark`): that she dislikes it
      (always), that she likes it, that she would rather have the one she likes, or that she wanted one (each with
      the profile's ``remarks`` share, drawn by ``seed``). The remark is composed by the simulator from her profile
      (``Reaction.remark``, provenance ``profile``); the robot hears it as part of her words.
    """

    def __init__(self, first: Day, llm: Any = None, seed: int = 0, remarks_share: float = 0.7,
                 remarks: dict[str, list[str]] | None = None, **kw: Any) -> None:
        super().__init__(first.sfile, llm, action_space=first.sfile.action_space(), **kw)
        self.rng = np.random.default_rng([seed, 31])
        self.remarks_share = remarks_share
        self.phrases = remarks or load_remarks()
        self.likes: list[str] = []
        self.dislikes: list[str] = []
        self.liked_before: set[str] = set()  # what she liked on an earlier day (a dislike of it now: she went off it)
        self.start_day(first)

    def start_day(self, day: Day) -> None:
        self.liked_before |= set(self.likes)
        self.sfile, self.profile = day.sfile, day.sfile.human
        self.likes, self.dislikes = list(day.likes), list(day.dislikes)

    def components(self, scenario: Scenario, obs: Observation, before) -> dict[str, dict[str, Any]]:
        comp = super().components(scenario, obs, before)
        if obs.arm_success is not False:
            bad = [o for o in self.objects_of(obs) if o in self.dislikes]
            if bad:
                a = comp["annoyance"]
                comp["annoyance"] = {"value": min(1.0, a["value"] + 0.5 * len(bad)),
                                     "observed": list(a["observed"]) + [f"disliked {words(o)}" for o in bad]}
        return comp

    def kind_of(self, obj: str) -> str | None:
        return self.space.objects.get(obj, {}).get("kind")

    def _favourite(self, kind: str | None) -> str | None:
        return next((o for o in self.likes if self.kind_of(o) == kind), None)

    def _say(self, kind: str, x: str = "", y: str = "") -> str:
        phrase = self.phrases[kind][int(self.rng.integers(len(self.phrases[kind])))]
        x, y = words(x), words(y)
        return phrase.format(x=x, y=y, X=x[:1].upper() + x[1:], Y=y[:1].upper() + y[1:])

    def remark(self, scenario: Scenario, obs: Observation) -> str:
        """What she says about the drink or food she got (or wanted), from her profile that day; "" for none."""
        got = [o for o in self.objects_of(obs) if self.kind_of(o) in EDIBLE] if obs.arm_success is not False else []
        talk = bool(self.rng.random() < self.remarks_share)  # drawn every turn: the same draws for every robot
        disliked = [o for o in got if o in self.dislikes]
        if disliked:
            o = disliked[0]
            return self._say("gone_off" if o in self.liked_before else "disliked", x=o)
        if not talk:
            return ""
        liked = [o for o in got if o in self.likes]
        if liked:
            return self._say("liked", x=liked[0])
        for o in got:
            y = self._favourite(self.kind_of(o))
            if y:
                return self._say("rather", x=o, y=y)
        wanted = [v for spec in scenario.human.helpful_actions for v in spec.partition(":")[2].split(",")
                  if v in self.likes]
        if not got and wanted:
            return self._say("want", y=wanted[0])
        return ""

    def react(self, scenario: Scenario, obs: Observation) -> Reaction:
        """:meth:`SimulatedHuman.react`, then her remark (:meth:`remark`) after her words."""
        reaction = super().react(scenario, obs)
        said = self.remark(scenario, obs)
        if said:
            reaction = dc_replace(reaction, utterance=f"{reaction.utterance.rstrip()} {said}", remark=said)
        return reaction
