"""The month's person: her hidden profile (:class:`PersonProfile`) and its loading (:func:`load_person`).

A profile (``data/adaptation/people/<id>.yaml``, format in ``data/adaptation/README.md``) says what she likes and
dislikes among the kitchen's objects, the comfort style that works on her (tea, quiet company or a joke), what
annoys her, her weekly routine and ONE preference that changes on a given day (:meth:`PersonProfile.likes_on`,
:meth:`PersonProfile.dislikes_on`). :func:`load_person` validates it against the templates' kitchen and situation
kinds: every error names the file and the field and lists the allowed values.
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from robochar import DATA_DIR
from robochar.experiments.world.scenarios import ScenarioFile, read_mapping

ADAPTATION_DIR = DATA_DIR / "adaptation"
PEOPLE_DIR = ADAPTATION_DIR / "people"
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
    raw = read_mapping(path, ProfileError, "person profile",
                       f"; allowed fields: {', '.join(PersonProfile.model_fields)}",
                       lambda: f"; available: {', '.join(available_people())}")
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


def template_kinds(templates: ScenarioFile) -> list[str]:
    return list(dict.fromkeys(s.id.partition("-")[0] for s in templates.scenarios))
