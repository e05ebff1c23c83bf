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

from dataclasses import replace as dc_replace
from typing import Any

import numpy as np

from robochar.experiments.world.adaptation_days import (DEFAULT_TEMPLATES, Day, day_scenario_file, draw_kinds,
                                                        load_templates)
from robochar.experiments.world.adaptation_profile import (ADAPTATION_DIR, COMFORT_STYLES, EDIBLE, PEOPLE_DIR,
                                                           STYLE_DEFAULTS, WEEKDAYS, Change, Comfort, PersonProfile,
                                                           ProfileError, available_people, load_person, person_path,
                                                           template_kinds, words)
from robochar.experiments.world.adaptation_phrasing import (REMARK_KINDS, REMARKS_FILE, CuePhrasing, load_cues,
                                                            load_remarks, placeholders)
from robochar.experiments.world.human import Observation, Reaction, SimulatedHuman
from robochar.experiments.world.scenarios import Scenario

# Her profile lives in .adaptation_profile, the templates and days in .adaptation_days and her phrasings in
# .adaptation_phrasing; their names stay importable from here.
__all__ = ["ADAPTATION_DIR", "COMFORT_STYLES", "DEFAULT_TEMPLATES", "EDIBLE", "PEOPLE_DIR", "REMARKS_FILE",
           "REMARK_KINDS", "STYLE_DEFAULTS", "WEEKDAYS", "AdaptationPerson", "Change", "Comfort", "Day",
           "CuePhrasing", "PersonProfile", "ProfileError", "available_people", "day_scenario_file", "draw_kinds",
           "load_cues", "load_person", "load_remarks", "load_templates", "person_path", "template_kinds", "words"]


class AdaptationPerson(SimulatedHuman):
    """:class:`SimulatedHuman` with her day's profile swapped in each day (:meth:`start_day`), engagement carried
    over between days, and two things of her own:

    * an object she dislikes that is handed, served or shown to her counts as annoying (``annoyance``, 0.5 each);
    * after her words she says what she thinks of the drink or food she got (:meth:`remark`): that she dislikes it
      (always), that she likes it, that she would rather have the one she likes, or that she wanted one (each with
      the profile's ``remarks`` share, drawn by ``seed``). The remark is composed by the simulator from her profile
      (``Reaction.remark``, provenance ``profile``); the robot hears it as part of her words.

    Her remarks' phrases are ``remarks`` (:func:`load_remarks`, default ``data/adaptation/remarks.yaml``). With
    ``cues`` (:func:`load_cues`) her cue is a phrasing of its case drawn by a :class:`CuePhrasing` of its own
    (seeded from ``seed``, apart from ``rng``: every other draw stays what it is without it); without, the fixed cue.

    ``calls`` (``robochar.lead.CALLS``): ``all`` asks the LLM for her words every turn; ``needed`` does not when she
    makes a remark (her words about what she got say it): her line is then the composed one plus the remark
    (``words_skipped`` says why). The remark is drawn before her words then, from the same draws as with ``all``.
    """

    def __init__(self, first: Day, llm: Any = None, seed: int = 0, remarks_share: float = 0.7,
                 remarks: dict[str, list[str]] | None = None, cues: dict[str, list[str]] | None = None,
                 calls: str = "all", **kw: Any) -> None:
        from robochar.character import check_calls

        super().__init__(first.sfile, llm, action_space=first.sfile.action_space(), **kw)
        self.calls = check_calls(calls, "AdaptationPerson")
        self.rng = np.random.default_rng([seed, 31])
        self.remarks_share = remarks_share
        self.phrases = remarks or load_remarks()
        self.cue_phrasing = CuePhrasing(cues, seed) if cues else None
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

    def cue_text(self, kind: str, disengaged: bool) -> str:
        """The fixed cue, or with a cues file a phrasing of its case (:class:`CuePhrasing`)."""
        if self.cue_phrasing is None:
            return super().cue_text(kind, disengaged)
        return self.cue_phrasing.phrase(kind, disengaged)

    def _say(self, kind: str, x: str = "", y: str = "") -> str:
        """A phrase of ``kind`` filled in; without a ``y`` only among the phrases that do not use one (with
        data/adaptation/remarks.yaml every phrase of a kind said without ``y`` is such a phrase)."""
        options = [p for p in self.phrases[kind] if y or not {"y", "Y"} & set(placeholders(p))] or self.phrases[kind]
        phrase = options[int(self.rng.integers(len(options)))]
        x, y = words(x), words(y)
        return phrase.format(x=x, y=y, X=x[:1].upper() + x[1:], Y=y[:1].upper() + y[1:])

    def remark(self, scenario: Scenario, obs: Observation) -> str:
        """What she says about the drink or food she got (or wanted), from her profile that day; "" for none."""
        got = [o for o in self.objects_of(obs) if self.kind_of(o) in EDIBLE] if obs.arm_success is not False else []
        talk = bool(self.rng.random() < self.remarks_share)  # drawn every turn: the same draws for every robot
        disliked = [o for o in got if o in self.dislikes]
        if disliked:
            o = disliked[0]
            return self._say("gone_off" if o in self.liked_before else "disliked", x=o,
                             y=self._favourite(self.kind_of(o)) or "")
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
        """:meth:`SimulatedHuman.react`, then her remark (:meth:`remark`) after her words. With ``calls="needed"``
        the remark is drawn first (:meth:`SimulatedHuman.react` draws nothing of ``rng`` and changes nothing the
        remark reads, so the draws are the same) and, when she makes one, her words are not asked of the LLM."""
        if self.calls == "needed":
            said = self.remark(scenario, obs)
            reaction = super().react(scenario, obs, skip_words=(
                "calls=needed: her remark says what she thinks of what she got" if said else None))
        else:
            reaction = super().react(scenario, obs)
            said = self.remark(scenario, obs)
        if said:
            reaction = dc_replace(reaction, utterance=f"{reaction.utterance.rstrip()} {said}", remark=said)
        return reaction
