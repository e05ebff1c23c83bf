"""Surface realisation: the wordings of each planned speech act, filled from the reading, and the candidate speeches.

The wordings file (``data/voice.yaml``) lists, per speech act, wordings as ``"text | markers"``; a marker is a style
dimension of :mod:`robochar.expression.style`. :func:`candidates` overgenerates (PERSONAGE-OS, Mairesse and Walker
2007): each candidate takes the required acts, a number of the optional ones near the style's verbosity, one
wording per act, and may turn one sentence's full stop into an exclamation, open with a filler (hedge) or name the
person once. :mod:`robochar.expression.select` then keeps the candidate whose markers fit the trait levels best.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np

from robochar import DATA_DIR
from robochar.util import yamlio
from robochar.expression.content import Act
from robochar.expression.words import clean_clause, first_clause, words_of
from robochar.expression.style import Style, wording_fit
from robochar.expression.understanding import Reading, to_second_person

VOICE_FILE = DATA_DIR / "voice.yaml"
_SLOT = re.compile(r"\{(\w+)\}")
#: Emotion labels said as other adjectives ("gloomy" reads fine; "neutral" names no feeling).
_FEELING = {"neutral": "", "determined": "determined", "amused": "amused", "grateful": "touched",
            "confused": "confused", "surprised": "surprised"}


@dataclass(frozen=True)
class Wording:
    """One wording of a speech act: its text with slots, and its markers."""

    text: str
    markers: frozenset


@dataclass
class Sentence:
    """A realised sentence: the act it says, its text, its markers and the wording it was made from."""

    act: str
    text: str
    markers: set = field(default_factory=set)
    template: str = ""


def _parse(entry: str, where: str) -> Wording:
    text, _, tags = str(entry).partition("|")
    text = text.strip()
    if not text or text[-1] not in ".!?":
        raise ValueError(f"{VOICE_FILE.name}: {where}: wording {text!r} must end in '.', '!' or '?'")
    return Wording(text, frozenset(tags.split()))


@lru_cache(maxsize=4)
def load_voice(path: Path = VOICE_FILE) -> dict:
    """The wordings file, parsed: ``{"acts": {act: [Wording]} or {key: [Wording]}, "actions": {action: [...]},
    "requests": {action: verb phrase}, "fillers": [...]}``.

    Raises:
        ValueError: a missing section or a malformed wording (names the file, the act and the wording).
    """
    data = yamlio.safe_load(Path(path).read_text())
    for key in ("acts", "actions", "requests", "fillers"):
        if key not in data:
            raise ValueError(f"{Path(path).name}: missing section {key!r} (sections: acts, actions, requests, fillers)")
    out = {"acts": {}, "actions": {}, "requests": dict(data["requests"]), "fillers": list(data["fillers"])}
    for act, entries in data["acts"].items():
        if isinstance(entries, dict):
            out["acts"][act] = {k: [_parse(e, f"{act}.{k}") for e in v] for k, v in entries.items()}
        else:
            out["acts"][act] = [_parse(e, act) for e in entries or []]
    for action, entries in data["actions"].items():
        out["actions"][action] = [_parse(e, f"actions.{action}") for e in entries or []]
    return out


def _cap(s: str) -> str:
    return s[:1].upper() + s[1:] if s else s


#: Words that name what holds something ("ice_cream_bowl" is said as its description's "bowl of ice cream").
_HOLDERS = ("bowl", "box", "tin", "jar", "plate", "cup", "glass", "bottle", "bag", "pot", "tray", "basket", "mug")


def object_words(obj: str, reading: Reading) -> str:
    """An object in words, "your favourite X" when memory says the person likes it (and it is for them). A name
    that ends in a holder ("ice_cream_bowl") is said as its description says it ("bowl of ice cream")."""
    w = words_of(obj)
    last = obj.rsplit("_", 1)[-1]  # "plate", or the holder of "ice_cream_bowl"
    holder = last if "_" in obj else ""
    desc = re.sub(r"\b[\w-]+'s\s+|\bfavou?rite\s+", "", (reading.descriptions or {}).get(obj, ""))  # whose: memory
    m = re.search(rf"\b({holder}) of ([a-z][a-z ,'-]*?)\s*(?:[,.;(]|$)", desc.lower()) if holder in _HOLDERS else None
    if m and len(m.group(2).split()) <= 4:
        w = f"{m.group(1)} of {m.group(2).strip()}"
    elif last in _HOLDERS:
        return w  # a plate or a cup is nobody's favourite: what is in it may be
    return f"your favourite {w}" if w and obj in reading.liked and not reading.for_other else w


def slot_values(act: Act, reading: Reading, voice: dict) -> dict:
    """The slot values an act's wordings may use (a slot whose value is "" rules its wordings out)."""
    args = reading.args or {}
    values = {"feeling": _FEELING.get((reading.emotion or "").lower(), (reading.emotion or "").lower()),
              "topic": reading.topic, "when": reading.when, "state": act.slots.get("state", "")}
    for key, arg in (("obj", "object"), ("drink", "drink"), ("container", "container")):
        values[key] = object_words(str(args.get(arg, "")), reading) if args.get(arg) else ""
    if "obj" in act.slots:
        values["obj"] = object_words(act.slots["obj"], reading)
    if "topic" in act.slots:
        values["topic"] = act.slots["topic"]
    if "who" in act.slots:
        who, fact = act.slots["who"], act.slots.get("fact", "")
        values.update(who=who, fact=_cap(fact))
        pred = fact[len(who):].strip().rstrip(".") if fact.startswith(who + " ") else ""
        appos = re.match(r"(?:is|was) ((?:your|a|an|the|my) .+)$", pred)  # "is your grandson": an apposition
        values["appos"] = appos.group(1) if appos else ""
        values["pred"] = "" if appos else pred
    if "request" in act.slots:
        req = act.slots["request"]
        verb = voice["requests"].get(req.get("action"), "do that")
        req_args = {k: words_of(v) for k, v in (req.get("args") or {}).items()}
        values["request"] = _SLOT.sub(lambda m: req_args.get("object" if m.group(1) == "object" else m.group(1),
                                                             "it"), verb)
        reason = clean_clause(first_clause(act.slots.get("reason") or ""))
        values["reason"] = to_second_person(reason, reading.speaker)
    for key in list(values):
        values[_cap(key)] = _cap(values[key])
    return values


def _plural(words: str) -> bool:
    """An object named in the plural ("biscuits", "hearing aids"; not "glass", "bus")."""
    last = (words or "").split()[-1].lower() if words else ""
    return len(last) > 3 and last.endswith("s") and not last.endswith(("ss", "us", "is", "ys"))


def _fill(text: str, values: dict) -> str | None:
    missing = [m.group(1) for m in _SLOT.finditer(text) if not values.get(m.group(1))]
    if missing:
        return None
    obj = values.get("obj", "")
    if _plural(obj) and "{obj}" in text:  # agreement: "Here are the biscuits", "the biscuits are"
        text = text.replace("Here's the {obj}", "Here are the {obj}").replace("{obj} is", "{obj} are")
    text = _SLOT.sub(lambda m: values[m.group(1)], text)
    # "some your favourite tea" -> "your favourite tea": a possessive takes the determiner's place
    return re.sub(r"\b(?:(?:[Tt]he|[Aa]n?|[Ss]ome|[Oo]ne)(?: (?:warm|hot|cold|fresh|little|small|big|nice|cup of|"
                  r"glass of|bowl of|plate of|warm cup of))?|[Hh]ot|[Ww]arm|[Ff]resh) (?=[Yy]our favourite\b)", "", text)


def wordings(act: Act, reading: Reading, voice: dict) -> list[Sentence]:
    """Every usable realisation of ``act`` (its wordings whose slots are filled)."""
    if act.kind == "action":
        options = voice["actions"].get(reading.action, [])
        if reading.action == "pour" and reading.mood == "good":
            options = voice["actions"].get("pour_good", []) + options
    else:
        table = voice["acts"].get(act.kind)
        if isinstance(table, dict):
            options = table.get(act.slots.get("state", ""), table.get("default", []))
        else:
            options = table or []
    if act.kind in ("decline", "meaning_bad", "encourage", "encourage_nervous") and \
            not _usable(options, act, reading, voice):
        plain = voice["acts"].get(f"{act.kind}_plain", [])
        options = plain
    if act.kind == "link":
        linked = slot_values(act, reading, voice)
        if reading.topic and reading.mood in ("good", "bad"):
            options = voice["acts"].get(f"link_{reading.mood}", [])
        else:
            options = voice["acts"].get("link" if linked["pred"] else "link_appos" if linked["appos"]
                                        else "link_fact", [])
    if act.kind == "action" and reading.for_other:  # done for someone else: not "I'm making you ..."
        options = [w for w in options if not re.search(r"\byou\b|\byour\b", w.text, re.IGNORECASE)] or options
    options = [w for w in options if _suits(w, reading)]
    if reading.plain:  # the robot without emotion does not exclaim
        options = [w for w in options if not w.text.endswith("!")] or options
    values = slot_values(act, reading, voice)
    out = []
    for w in options:
        text = _fill(w.text, values)
        if text:
            out.append(Sentence(act.kind, _cap(text), set(w.markers), w.text))
    return out


#: Content tags of a wording (not style markers): ``cheer`` (chirpy: not for a person who is down or worn out),
#: ``liked`` (says the drink is the person's own: only when memory says they like it), ``fix`` (offers to sort the
#: problem out: not when the bad thing is already past, read from sarcasm).
CONTENT_TAGS = ("cheer", "liked", "fix")


def _suits(w: Wording, reading: Reading) -> bool:
    """Whether a wording's content tags fit the reading (:data:`CONTENT_TAGS`)."""
    if "cheer" in w.markers and (reading.mood == "bad" or reading.states):
        return False
    if "fix" in w.markers and reading.sarcasm:
        return False
    if "liked" in w.markers:
        drink = (reading.args or {}).get("drink") or (reading.args or {}).get("object")
        return bool(drink) and drink in reading.liked and not reading.for_other
    return True


def _usable(options, act: Act, reading: Reading, voice: dict) -> bool:
    values = slot_values(act, reading, voice)
    return any(_fill(w.text, values) for w in options)


#: Acts a hedging filler may open (a hesitant start fits sympathy or an answer, not a cheer or a greeting).
HEDGED_ACTS = ("feel_bad", "comfort", "meaning_bad", "encourage_nervous", "answer", "decline", "notice", "ask_what",
               "feel_good")


def decorate(sentences: list[Sentence], speaker: str, rng, voice: dict, *, excl: bool, hedge: bool,
             name: bool) -> list[Sentence]:
    """A copy of ``sentences`` with at most one full stop made an exclamation (``excl``), a filler before the first
    sentence (``hedge``) and the person's name in one short sentence (``name``)."""
    out = [Sentence(s.act, s.text, set(s.markers), s.template) for s in sentences]
    if not out:
        return out
    if excl:
        plain = [s for s in out if s.text.endswith(".") and "excl" not in s.markers]
        if plain:
            s = plain[int(rng.integers(len(plain)))]
            s.text, _ = s.text[:-1] + "!", s.markers.add("excl")
    starts = re.match(r"(oh|um|hm+|well|hi|hey|hello|good|welcome|there|wow|ha)\b", out[0].text.lower())
    oh_later = any(s.text.lower().startswith("oh") for s in out)
    if hedge and voice["fillers"] and not starts and out[0].act in HEDGED_ACTS and not out[0].text.endswith("!") \
            and not oh_later:
        filler = voice["fillers"][int(rng.integers(len(voice["fillers"])))]
        first = out[0].text
        keep = re.match(r"I\b|[A-Z][a-z]+\b(?!')", first) and first.split()[0] in ("I", "I'm", "I'll", "I've", "I'd")
        out[0].text = filler + (first if keep else first[:1].lower() + first[1:])
        out[0].markers.add("hedge")
    if name and speaker and not any(speaker in s.text for s in out):
        short = [s for s in out if len(s.text.split()) <= 8 and s.text[-1] in ".!?" and "{" not in s.text]
        if short:
            s = short[0]
            s.text = f"{s.text[:-1]}, {speaker}{s.text[-1]}"
            s.markers.add("name")
    return out


def candidates(acts: list[Act], reading: Reading, style: Style, rng, n: int, voice: dict | None = None,
               max_sentences: int | None = None, sharpness: float = 4.0) -> list[list[Sentence]]:
    """``n`` candidate speeches (lists of sentences), varied in the optional acts said, the wording of each act and
    the decorations. Wordings are drawn with a probability growing with how much the style favours them
    (``exp(sharpness * wording_fit)``), so the candidates cluster around the character without all being alike.
    An act without a usable wording is left out; care comes only after a joke (the jokes are about the situation or
    the robot, never the person: ``data/voice.yaml``)."""
    voice = voice or load_voice()
    options = [(a, wordings(a, reading, voice)) for a in acts]
    options = [(a, w) for a, w in options if w]
    teases = style.teases and not reading.plain
    if not teases:
        options = [(a, w) for a, w in options if not (a.kind.startswith("tease") or a.kind == "care")]
    optional = [i for i, (a, _) in enumerate(options) if not a.required]
    required = sum(1 for a, _ in options if a.required)
    target = style.verbosity * len(optional)
    care = {i for i, (a, _) in enumerate(options) if a.kind == "care"}
    tease = {i for i, (a, _) in enumerate(options) if a.kind.startswith("tease")}
    weights = []
    for a, ws in options:
        pool = [w for w in ws if teases or "tease" not in w.markers] or ws
        fit = np.array([wording_fit(w.markers, style) for w in pool])
        p = np.exp(sharpness * (fit - fit.max()))
        weights.append((pool, p / p.sum()))
    out, seen = [], set()
    feeling = not reading.plain  # the robot without emotion puts no feeling into its punctuation or fillers
    for _ in range(max(1, n) * 3):
        if len(out) >= n:
            break
        k = int(round(min(len(optional), max(0.0, target + float(rng.normal(0.0, 0.8))))))
        if max_sentences is not None:
            k = min(k, max(0, max_sentences - required))
        chosen = set(rng.permutation(optional)[:k].tolist()) if optional else set()
        if not chosen & tease:  # care follows a joke, never stands alone
            chosen -= care
        speech = []
        for i, (a, _) in enumerate(options):
            if a.required or i in chosen:
                pool, p = weights[i]
                speech.append(pool[int(rng.choice(len(pool), p=p))])
        speech = decorate(speech, reading.speaker, rng, voice,
                          excl=feeling and bool(rng.random() < style.rates["excl"]),
                          hedge=feeling and bool(rng.random() < style.rates["hedge"]),
                          name=bool(rng.random() < style.name_use))
        key = " ".join(s.text for s in speech)
        if key and key not in seen:
            seen.add(key)
            out.append(speech)
    return out
