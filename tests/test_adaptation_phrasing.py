"""The month's person with remarks and cues files of the user's choice (robochar.experiments.world.adaptation_phrasing):
the loaders refuse a bad file naming the field and the allowed values; with data/adaptation/cues2.yaml her cues vary
and are drawn by the seed from a stream of their own (every other draw, her remarks and her state stay what they are
without it); with no file set her text is today's; the month's config and command line take both files and record
them as relative paths."""

from __future__ import annotations

import json

import numpy as np
import pytest
import yaml

from robochar import DATA_DIR
from robochar.experiments.adaptation import AdaptationConfig, main, random_action, run_adaptation
from robochar.experiments.world.adaptation_phrasing import (CUE_FIELDS, REMARK_KINDS, REMARKS_FILE, load_cues,
                                                            load_remarks)
from robochar.experiments.world.adaptation_person import (AdaptationPerson, ProfileError, day_scenario_file,
                                                          load_person, load_templates)
from robochar.experiments.world.human_state import (CUE_KINDS, FIXED_CUES, HumanModelConfig, HumanState, Observation,
                                                    cue_kind, cues_for, feeling_words, fixed_cue)

REMARKS2 = DATA_DIR / "adaptation" / "remarks2.yaml"
CUES2 = DATA_DIR / "adaptation" / "cues2.yaml"
SPEECHES = ["", "Here you go.", "You've got this, Mara.", "That went so well!", "Calm down.", "Sorry, that's awful.",
            "Here is your coffee, I know you love it.", "Ha, a joke for you: the toaster retired."]


@pytest.fixture(scope="module")
def templates():
    return load_templates()


def _written(tmp_path, data) -> str:
    path = tmp_path / "phrasing.yaml"
    path.write_text(yaml.safe_dump(data, allow_unicode=True), encoding="utf-8")
    return str(path)


def _refused(loader, path) -> str:
    with pytest.raises(ValueError) as err:  # a ProfileError, which is a ValueError
        loader(path)
    assert isinstance(err.value, ProfileError) and str(path) in str(err.value)
    return str(err.value)


def test_the_files_load_and_bad_ones_are_refused_naming_the_field_and_the_allowed_values(tmp_path):
    remarks, cues = load_remarks(REMARKS2), load_cues(CUES2)
    assert list(remarks) == list(REMARK_KINDS) and all(remarks.values())
    assert list(cues) == list(CUE_FIELDS) == [*CUE_KINDS, "disengaged_suffix"] and all(cues.values())
    assert list(load_remarks()) == list(REMARK_KINDS)
    raw_r, raw_c = yaml.safe_load(REMARKS2.read_text()), yaml.safe_load(CUES2.read_text())
    allowed_r, allowed_c = ", ".join(REMARK_KINDS), ", ".join(CUE_FIELDS)

    msg = _refused(load_remarks, _written(tmp_path, {k: v for k, v in raw_r.items() if k != "want"}))
    assert "'want'" in msg and "missing" in msg and f"allowed: {allowed_r}" in msg
    msg = _refused(load_remarks, _written(tmp_path, {**raw_r, "hated": ["Ugh."]}))
    assert "'hated'" in msg and "unknown" in msg and allowed_r in msg
    msg = _refused(load_remarks, _written(tmp_path, {**raw_r, "liked": ["Oh, {z}. Lovely."]}))
    assert "'liked[0]'" in msg and "{z}" in msg and "{x}, {y}, {X}, {Y}" in msg
    msg = _refused(load_remarks, _written(tmp_path, {**raw_r, "rather": ["Next time {y, please."]}))
    assert "'rather[0]'" in msg and "{x}, {y}, {X}, {Y}" in msg
    msg = _refused(load_remarks, _written(tmp_path, {**raw_r, "want": ["Some {x} would be nice."]}))
    assert "'want[0]'" in msg and "{x}" in msg and "allowed placeholders for want: {y}, {Y}" in msg
    msg = _refused(load_remarks, _written(tmp_path, {**raw_r, "liked": ["I'd have had {y} anyway."]}))
    assert "'liked'" in msg and "{y}" in msg

    msg = _refused(load_cues, _written(tmp_path, {k: v for k, v in raw_c.items() if k != "relieved"}))
    assert "'relieved'" in msg and "missing" in msg and f"allowed: {allowed_c}" in msg
    msg = _refused(load_cues, _written(tmp_path, {**raw_c, "disengaged_suffix": []}))
    assert "'disengaged_suffix'" in msg and "missing or empty" in msg and allowed_c in msg
    msg = _refused(load_cues, _written(tmp_path, {**raw_c, "elated": ["Beams."]}))
    assert "'elated'" in msg and "unknown" in msg and allowed_c in msg
    msg = _refused(load_cues, _written(tmp_path, {**raw_c, "happier": "Brightens."}))
    assert "'happier'" in msg and "list" in msg
    msg = _refused(load_cues, _written(tmp_path, {**raw_c, "happier": ["Brightens.", 3]}))
    assert "'happier[1]'" in msg and "string" in msg
    msg = _refused(load_cues, _written(tmp_path, {**raw_c, "happier": ["Smiles at the {x}."]}))
    assert "'happier[0]'" in msg and "no placeholder" in msg and allowed_c in msg
    msg = _refused(load_cues, _written(tmp_path, ["Smiles."]))
    assert "mapping" in msg
    _refused(load_cues, str(tmp_path / "absent.yaml"))


def _observations(day, n: int, seed: int = 5) -> list[tuple]:
    """``n`` (scenario, observation) pairs of ``day``: random allowed actions, speeches of :data:`SPEECHES`."""
    rng = np.random.default_rng(seed)
    space, out = day.sfile.action_space(), []
    for i in range(n):
        sc = day.sfile.scenarios[i % len(day.sfile.scenarios)]
        action = random_action(space, day.sfile.percept(sc).scene_objects, rng)
        out.append((sc, Observation(speech=SPEECHES[int(rng.integers(len(SPEECHES)))], action=action["name"],
                                    args=action["args"], arm_success=bool(rng.random() > 0.1))))
    return out


def _month_reactions(templates, seed: int = 0, days: int = 12, per_day: int = 25, **kw) -> list:
    """Her reactions over ``days`` days of ``per_day`` synthetic turns (a few hundred state changes)."""
    person = load_person("mara", templates[0])
    first = day_scenario_file(person, *templates, day=1, n=4, seed=seed)
    human = AdaptationPerson(first, None, seed=seed, remarks_share=person.remarks, **kw)
    out = []
    for d in range(1, days + 1):
        day = first if d == 1 else day_scenario_file(person, *templates, day=d, n=4, seed=seed)
        human.start_day(day)
        out += [human.react(sc, obs) for sc, obs in _observations(day, per_day, seed=d)]
    return out


def _kind_of(cue: str, cues: dict[str, list[str]]) -> tuple[str, bool]:
    for kind in CUE_KINDS:
        for phrase in cues[kind]:
            if cue == phrase:
                return kind, False
            stem = phrase.removesuffix(".").rstrip()
            if any(cue == stem + end for end in cues["disengaged_suffix"]):
                return kind, True
    raise AssertionError(f"{cue!r} is no phrasing of the cues file")


def test_with_cues2_her_cues_vary_are_drawn_by_the_seed_and_touch_no_other_draw(templates):
    cues = load_cues(CUES2)
    plain = _month_reactions(templates)
    varied = _month_reactions(templates, cues=cues)
    assert len(varied) == 300
    fixed_texts = {fixed_cue(k, d) for k in CUE_KINDS for d in (False, True)}
    assert {r.cues for r in plain} <= fixed_texts
    distinct = {r.cues for r in varied}
    assert len(distinct) > len(CUE_KINDS) and not distinct & fixed_texts, len(distinct)
    # each cue is a phrasing of the case her state change shows (the fixed cue's case), disengaged alike
    for p, v in zip(plain, varied):
        kind, disengaged = _kind_of(v.cues, cues)
        assert fixed_cue(kind, disengaged) == p.cues
    # her own stream: everything but the cue is what it is without a cues file (state, words, remark)
    strip = lambda r: {k: v for k, v in r.to_dict().items() if k != "cues"}  # noqa: E731
    assert [strip(r) for r in plain] == [strip(r) for r in varied]
    # the same seed draws the same cues; another seed others
    assert [r.cues for r in _month_reactions(templates, days=3, cues=cues)] == [r.cues for r in varied[:75]]
    other = _month_reactions(templates, seed=1, days=3, cues=cues)
    assert [r.cues for r in other] != [r.cues for r in _month_reactions(templates, seed=1, days=3)]


def test_the_cue_stream_stands_where_it_would_whatever_the_robot_did(templates):
    """Two draws a turn whatever the case: a robot's answers change which phrasing she shows on that turn only."""
    person = load_person("mara", templates[0])
    day = day_scenario_file(person, *templates, day=1, n=4, seed=0)
    a, b = (AdaptationPerson(day, None, seed=0, cues=load_cues(CUES2)) for _ in range(2))
    turns = [(k, i % 3 == 0) for i, k in enumerate(CUE_KINDS * 3)]
    seen_a = [a.cue_text(k, d) for k, d in turns]
    seen_b = [b.cue_text(CUE_KINDS[(CUE_KINDS.index(k) + 4) % 9], not d) for k, d in turns]  # other robots, cases
    assert seen_a != seen_b
    assert a.cue_text("happier", False) == b.cue_text("happier", False)


def test_without_files_her_text_is_todays(templates):
    """No cues file: the fixed cue of :func:`cues_for` on every state change; the default remarks file given by path
    or left unset: the same remarks."""
    config, rng = HumanModelConfig(), np.random.default_rng(3)
    person = load_person("mara", templates[0])
    day = day_scenario_file(person, *templates, day=1, n=4, seed=0)
    human = AdaptationPerson(day, None, seed=0)
    seen = set()
    for _ in range(300):  # synthetic state changes over every case
        before = HumanState(float(rng.uniform(-1, 1)), float(rng.uniform()), float(rng.uniform()))
        after = HumanState(float(np.clip(before.valence + rng.normal(0, 0.4), -1, 1)), 0.5, float(rng.uniform()))
        comp = {"misread": float(rng.random() < 0.1), "tone_clash": 0.0, "annoyance": float(rng.random() < 0.2)}
        kind, disengaged = cue_kind(before, after, comp, config)
        assert human.cue_text(kind, disengaged) == cues_for(before, after, comp, config)
        seen.add(kind)
    assert seen == set(CUE_KINDS)
    assert FIXED_CUES["relieved"] == "Looks relieved and less concerned" and \
        fixed_cue("less_happy", True) == "Less happy, then disengaged."
    unset = _month_reactions(templates, days=3)
    given = _month_reactions(templates, days=3, remarks=load_remarks(REMARKS_FILE))
    assert [r.to_dict() for r in unset] == [r.to_dict() for r in given]
    assert any(r.remark for r in unset)


def test_remarks2_flows_and_a_y_phrase_waits_for_a_y(templates):
    person = load_person("mara", templates[0])
    day = day_scenario_file(person, *templates, day=1, n=4, seed=0)
    said = [r.remark for r in _month_reactions(templates, days=4, remarks=load_remarks(REMARKS2)) if r.remark]
    assert said and all("{" not in s and "  " not in s and " ." not in s for s in said)
    # a dislike said with nothing of its kind she likes: only the phrases without {y}
    human = AdaptationPerson(day, None, seed=0, remarks={**load_remarks(), "disliked": ["Could I have {y}? No {x}.",
                                                                                     "No {x}, thanks."]})
    human.likes = []
    sc = day.sfile.scenarios[0]
    obs = Observation(speech="", action="pour", args={"drink": "lemonade", "container": "glass"})
    assert {human.remark(sc, obs) for _ in range(20)} == {"No lemonade, thanks."}


def test_feeling_words_reads_another_phrasing(templates):
    cues = load_cues(CUES2)
    for kind in CUE_KINDS:
        for phrase in cues[kind]:
            words = feeling_words(phrase)
            assert words and not words.endswith(".") and words[0].islower() and words.split()[-1] in phrase
            if not phrase.startswith(("Looks ", "Still looks ")):
                assert words == phrase[0].lower() + phrase[1:-1]
    assert feeling_words("Brightens noticeably, then goes back to her book.") == \
        "brightens noticeably, then goes back to her book"
    assert feeling_words("Still looks troubled.") == "still troubled"
    assert feeling_words(fixed_cue("relieved", False)) == "relieved and less concerned"


def test_the_month_takes_both_files_and_records_them_relative(tmp_path, capsys):
    with pytest.raises(SystemExit):
        main(["--help"])
    help_text = capsys.readouterr().out
    assert "--remarks PATH" in help_text and "--cues PATH" in help_text
    cfg = AdaptationConfig(days=1, situations_per_day="2", backend="structure", arm=False, robot="random",
                           remarks_file="data/adaptation/remarks2.yaml", cues_file="data/adaptation/cues2.yaml",
                           runs_dir=str(tmp_path))
    assert cfg.run_id() == "adaptation-mara-random-structure-s0-d1-remarks_remarks2-cues_cues2"
    assert AdaptationConfig(days=1).run_id() == "adaptation-mara-full-local-s0-d1"
    run = run_adaptation(cfg)
    recorded = json.loads((run / "config.json").read_text())
    assert recorded["remarks_file"] == "data/adaptation/remarks2.yaml"
    assert recorded["cues_file"] == "data/adaptation/cues2.yaml"
    cues = load_cues(CUES2)
    for line in (run / "trace.jsonl").read_text().splitlines():
        _kind_of(json.loads(line)["human"]["cues"], cues)
    plain = run_adaptation(AdaptationConfig(days=1, situations_per_day="2", backend="structure", arm=False,
                                            robot="random", runs_dir=str(tmp_path)))
    recorded = json.loads((plain / "config.json").read_text())
    assert recorded["remarks_file"] == "data/adaptation/remarks.yaml" and recorded["cues_file"] is None
    bad = tmp_path / "bad_cues.yaml"
    bad.write_text("happier: [Smiles.]\n")
    with pytest.raises(ProfileError, match="missing or empty"):
        main(["--days", "1", "--backend", "structure", "--no-arm", "--people", "mara", "--robots", "random",
              "--seeds", "0", "--runs-dir", str(tmp_path / "bad"), "--cues", str(bad)])
    broken = tmp_path / "bad" / "adaptation-mara-random-structure-s0-d1-cues_bad_cues"
    assert "missing or empty" in (broken / "error.txt").read_text()  # refused before the run played a turn
    assert not (broken / "trace.jsonl").exists() and not (broken / "config.json").exists()
