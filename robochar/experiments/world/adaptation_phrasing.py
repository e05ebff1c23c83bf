"""How the month's person phrases what she says about her drink or food (remarks) and what she shows (cues).

Both come from YAML files of the user's choice (``--remarks PATH``, ``--cues PATH`` of
``python -m robochar.experiments.adaptation``; formats in ``data/adaptation/README.md``):

* a remarks file (default ``data/adaptation/remarks.yaml``; another: ``remarks2.yaml``) lists, for each of
  :data:`REMARK_KINDS`, the phrases she may say, with the placeholders ``{x}`` (what she got), ``{y}`` (what she
  would rather have) and ``{X}``, ``{Y}`` (the same, capitalised); :func:`load_remarks`.
* a cues file (none by default: the nine fixed cues of
  :func:`robochar.experiments.world.human_state.cues_for`; one: ``cues2.yaml``) lists, for each of the nine cue
  categories (:data:`~robochar.experiments.world.human_state.CUE_KINDS`), the phrasings she may show, and
  ``disengaged_suffix``, endings that replace a phrasing's final full stop when she disengages; :func:`load_cues`.
  :class:`CuePhrasing` draws one phrasing per turn from a random generator of its own, seeded from the run's seed.

Every error names the file and the field and lists the allowed values (:class:`ProfileError`, a ``ValueError``).
"""

from __future__ import annotations

import string
from pathlib import Path

import numpy as np

from robochar.util import yamlio
from robochar.experiments.world.adaptation_profile import ADAPTATION_DIR, ProfileError
from robochar.experiments.world.human_state import CUE_KINDS

REMARKS_FILE = ADAPTATION_DIR / "remarks.yaml"
REMARK_KINDS = ("disliked", "gone_off", "liked", "rather", "want")
PLACEHOLDERS = ("x", "y", "X", "Y")
#: The placeholders a remark kind may use: a ``want`` remark is said when she got nothing, so it has no ``{x}``.
KIND_PLACEHOLDERS = {k: ("y", "Y") if k == "want" else PLACEHOLDERS for k in REMARK_KINDS}
#: The kinds she may say with no ``{y}`` (nothing of the same kind that she likes that day, or a ``liked`` remark):
#: each needs a phrase without ``{y}``/``{Y}`` (she says one of those then).
WITHOUT_Y = ("disliked", "gone_off", "liked")
DISENGAGED_SUFFIX = "disengaged_suffix"
CUE_FIELDS = (*CUE_KINDS, DISENGAGED_SUFFIX)
#: The second number of the cue phrasings' generator's seed (``[seed, CUE_STREAM]``): a stream of its own, apart
#: from the person's (``[seed, 31]``), the random robot's (``[seed, 97]``) and the days' (``[seed, day, 7|11|13]``).
CUE_STREAM = 53


def placeholders(phrase: str) -> list[str]:
    """The placeholder names of a phrase (``"{X}? Seriously?"`` -> ``["X"]``).

    Raises:
        ValueError: a brace that opens or closes no placeholder (``str.format`` could not fill it).
    """
    return [name for _, name, _, _ in string.Formatter().parse(phrase) if name is not None]


def _read(path: str | Path, what: str) -> dict:
    try:
        raw = yamlio.safe_load(Path(path).read_text(encoding="utf-8"))
    except OSError as err:
        raise ProfileError(f"{path}: cannot read the {what} file ({err.strerror or err})") from None
    except Exception as err:  # a YAML syntax error
        raise ProfileError(f"{path}: not a valid YAML {what} file ({err})") from None
    if raw is None:
        raw = {}
    if not isinstance(raw, dict):
        raise ProfileError(f"{path}: a {what} file is a mapping of categories to lists of phrases "
                           f"(got {type(raw).__name__})")
    return raw


def _phrase_lists(path: str | Path, raw: dict, fields: tuple[str, ...], what: str) -> dict[str, list[str]]:
    """Every field of ``fields`` present as a non-empty list of non-empty strings, and no other field."""
    allowed = f"allowed: {', '.join(fields)}"
    unknown = [str(k) for k in raw if k not in fields]
    if unknown:
        raise ProfileError(f"{path}: {what} field(s) {', '.join(map(repr, unknown))} unknown; {allowed}")
    missing = [k for k in fields if not raw.get(k)]
    if missing:
        raise ProfileError(f"{path}: {what} field(s) {', '.join(map(repr, missing))} missing or empty; each must be "
                           f"a non-empty list of phrases; {allowed}")
    out = {}
    for k in fields:
        if not isinstance(raw[k], list):
            raise ProfileError(f"{path}: field {k!r} must be a list of phrases (got {type(raw[k]).__name__}); "
                               f"{allowed}")
        for i, x in enumerate(raw[k]):
            if not isinstance(x, str) or not x.strip():
                raise ProfileError(f"{path}: field '{k}[{i}]' must be a non-empty string (got {x!r})")
        out[k] = list(raw[k])
    return out


def load_remarks(path: str | Path = REMARKS_FILE) -> dict[str, list[str]]:
    """Her remark phrases by kind (:data:`REMARK_KINDS`), each a non-empty list of strings whose placeholders are
    those of :data:`KIND_PLACEHOLDERS`.

    Raises:
        ProfileError: a kind is missing, empty or unknown, a phrase is not a string, a phrase has a placeholder its
            kind does not fill or a stray brace, or a kind of :data:`WITHOUT_Y` has no phrase without ``{y}`` (the message names the file and the field and lists the
            allowed values).
    """
    phrases = _phrase_lists(path, _read(path, "remarks"), REMARK_KINDS, "remark")
    for kind, items in phrases.items():
        allowed = KIND_PLACEHOLDERS[kind]
        for i, phrase in enumerate(items):
            try:
                bad = [n for n in placeholders(phrase) if n not in allowed]
            except ValueError as err:
                raise ProfileError(f"{path}: field '{kind}[{i}]': {err} in {phrase!r}; write a literal brace as "
                                   f"{{{{ or }}}}; allowed placeholders: "
                                   f"{', '.join('{' + p + '}' for p in allowed)}") from None
            if bad:
                raise ProfileError(f"{path}: field '{kind}[{i}]': placeholder(s) "
                                   f"{', '.join('{' + b + '}' for b in bad)} unknown in {phrase!r}; allowed "
                                   f"placeholders for {kind}: {', '.join('{' + p + '}' for p in allowed)}")
        if kind in WITHOUT_Y and all({"y", "Y"} & set(placeholders(p)) for p in items):
            raise ProfileError(f"{path}: field {kind!r}: every phrase uses {{y}} or {{Y}}, but she may say a {kind} "
                               f"remark with nothing she would rather have; add a phrase with only {{x}}, {{X}}")
    return phrases


def load_cues(path: str | Path) -> dict[str, list[str]]:
    """Her cue phrasings by category (:data:`CUE_FIELDS`: the nine of
    :data:`~robochar.experiments.world.human_state.CUE_KINDS` and ``disengaged_suffix``), each a non-empty list of
    strings. A cue is shown as written: it takes no placeholder.

    Raises:
        ProfileError: a category is missing, empty or unknown, a phrasing is not a string or has a placeholder (the
            message names the file and the field and lists the allowed categories).
    """
    cues = _phrase_lists(path, _read(path, "cues"), CUE_FIELDS, "cue")
    for kind, items in cues.items():
        for i, phrase in enumerate(items):
            try:
                found = placeholders(phrase)
            except ValueError as err:
                found = [str(err)]
            if found or "{" in phrase or "}" in phrase:
                raise ProfileError(f"{path}: field '{kind}[{i}]': a cue takes no placeholder or brace (got "
                                   f"{phrase!r}); allowed categories: {', '.join(CUE_FIELDS)}")
    return cues


class CuePhrasing:
    """Draws her cue's phrasing of a category from a cues file (:func:`load_cues`).

    Its generator is its own (``default_rng([seed, CUE_STREAM])``) and it draws exactly two numbers every turn
    (the phrasing's and the ending's), whatever the category: a robot's answers change which phrasing she shows,
    never any other draw of the run (her remarks, the days) nor where this stream stands on a later turn.

    Args:
        cues: The phrasings by category (:func:`load_cues`).
        seed: The run's seed.
    """

    def __init__(self, cues: dict[str, list[str]], seed: int = 0) -> None:
        self.cues = cues
        self.rng = np.random.default_rng([seed, CUE_STREAM])

    def phrase(self, kind: str, disengaged: bool) -> str:
        """A phrasing of ``kind`` (one of ``CUE_KINDS``), its final full stop replaced by a ``disengaged_suffix``
        entry when she disengages."""
        u, v = self.rng.random(2)
        options = self.cues[kind]
        text = options[int(u * len(options))].strip()
        if disengaged:
            ends = self.cues[DISENGAGED_SUFFIX]
            text = text.removesuffix(".").rstrip() + ends[int(v * len(ends))]
        return text
