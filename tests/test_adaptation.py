"""The adaptation experiment (robochar.experiments.adaptation) on the structure backend (no model: every reply the
first valid value of its schema; the person's words composed from her state): a quick run writes its run folder,
the same seed gives the same days, two opposite people teach the robot different things, her hidden profile never
reaches the robot's memory, and a bad profile is refused naming the field and the allowed values."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from robochar.experiments.running import runfolder as rf
from robochar.experiments.judging.adaptation_metrics import fact_truth
from robochar.experiments.adaptation import (ADAPTATION_FILE, AdaptationConfig, main, random_action,
                                             run_adaptation)
from robochar.experiments.world.adaptation_person import (PEOPLE_DIR, AdaptationPerson, ProfileError,
                                                    day_scenario_file, load_person, load_templates, words)

RUN_FILES = {"config.json", "seed", "git_sha", "trace.jsonl", "llm_calls.jsonl", "reflections.jsonl", "memory",
             ADAPTATION_FILE, "metrics.json", "DONE"}


def quick(tmp: Path, name: str, **kw) -> Path:
    cfg = {"person": "mara", "robot": "full", "days": 3, "situations_per_day": "2", "seed": 0,
           "backend": "structure", "arm": False, "run_dir": str(tmp / name), **kw}
    return run_adaptation(AdaptationConfig(**cfg))


@pytest.fixture(scope="module")
def templates():
    return load_templates()


def test_quick_run_writes_the_run_folder(tmp_path):
    assert main(["--quick", "--backend", "structure", "--no-arm", "--people", "mara", "--robots", "full", "random",
                 "--seeds", "0", "--runs-dir", str(tmp_path)]) == 0
    full = tmp_path / "adaptation-mara-full-structure-s0-d3"
    assert RUN_FILES <= {p.name for p in full.iterdir()}
    days = rf.read_jsonl(full / ADAPTATION_FILE)
    assert [d["day"] for d in days] == [1, 2, 3] and all(d["turns"] == 2 for d in days)
    for d in days:
        assert 0.0 <= d["helpful_share"] <= 1.0 and d["robot"] == "full" and "llm_seconds" in d
        assert {"n", "checked", "true", "precision", "facts"} <= set(d["learned"])
        assert d["change"] is None  # her change is on day 15
    assert len(rf.read_jsonl(full / "trace.jsonl")) == 6 and len(rf.read_jsonl(full / "reflections.jsonl")) == 3
    cfg = json.loads((full / "config.json").read_text())
    assert cfg["seed"] == 0 and (full / "seed").read_text().strip() == "0"
    assert cfg["git"]["sha"] == (full / "git_sha").read_text().strip()
    summary = json.loads((full / "metrics.json").read_text())["summary"]
    assert summary["days"] == 3 and summary["change_followed_after_days"] is None
    # the random robot: no LLM, no memory, the same situations (drawn by the seed, not by the robot)
    rand = tmp_path / "adaptation-mara-random-structure-s0-d3"
    assert rf.is_finished(rand) and not (rand / "memory").exists()
    assert [d["situations"] for d in rf.read_jsonl(rand / ADAPTATION_FILE)] == [d["situations"] for d in days]
    # --resume skips finished runs
    assert main(["--quick", "--backend", "structure", "--no-arm", "--people", "mara", "--robots", "random",
                 "--seeds", "0", "--runs-dir", str(tmp_path), "--resume"]) == 0
    from robochar.experiments.results.adaptation_figure import adaptation_figure, goals, adaptation_runs

    files = adaptation_figure(tmp_path, tmp_path / "figs")
    assert [f.name for f in files] == ["fig_adaptation.png", "fig_adaptation.pdf"]
    assert all(f.stat().st_size for f in files)
    g = goals(adaptation_runs(tmp_path))["mara"]
    assert g["seeds_full"] == 1 and g["change_goal_met"] is None  # 3 days: the change cannot be checked


def test_the_same_seed_gives_the_same_adaptation_file(tmp_path):
    a, b = quick(tmp_path, "a"), quick(tmp_path, "b")
    rows_a, rows_b = rf.read_jsonl(a / ADAPTATION_FILE), rf.read_jsonl(b / ADAPTATION_FILE)
    assert rf.canonical(rows_a) == rf.canonical(rows_b)
    c = quick(tmp_path, "c", seed=1)
    assert [r["situations"] for r in rf.read_jsonl(c / ADAPTATION_FILE)] != [r["situations"] for r in rows_a]


def test_opposite_people_teach_different_things(tmp_path):
    runs = {p: rf.read_jsonl(quick(tmp_path, p, person=p, days=4) / ADAPTATION_FILE) for p in ("mara", "jonas")}
    facts = {p: sorted({f["text"].replace("Mara", "X").replace("Jonas", "X")
                        for d in rows for f in d["learned"]["facts"]}) for p, rows in runs.items()}
    actions = {p: [a for d in rows for a in d["actions"]] for p, rows in runs.items()}
    reactions = {p: [d["mean_dv"] for d in rows] for p, rows in runs.items()}
    assert facts["mara"] != facts["jonas"] or actions["mara"] != actions["jonas"], (facts, actions)
    assert reactions["mara"] != reactions["jonas"]


def test_her_hidden_profile_never_reaches_the_robots_memory(tmp_path, monkeypatch, templates):
    """On a real MemoryStore: before each of her reactions, no liked item appears in the store unless the robot
    served it or someone named it before, her profile-only liked word and her persona never appear, and no fact
    about a liked item predates the first turn that served or named it."""
    import robochar.memory as memory

    person = load_person("mara", templates[0])
    stores: list = []

    class Recording(memory.MemoryStore):
        def __init__(self, *a, **kw):
            super().__init__(*a, **kw)
            stores.append(self)

    monkeypatch.setattr(memory, "MemoryStore", Recording)
    seen: set[str] = set()  # liked items served by the robot or named in the words so far
    liked = set(person.likes) | {person.change.starts_liking}
    checks = []
    original = AdaptationPerson.react

    def react(self, scenario, obs):
        texts = " ".join(r["text"].lower() for kind in ("episodic", "semantic", "archived")
                         for r in stores[0].records(kind))
        said = f"{scenario.utterance} {obs.speech} {' '.join(map(str, obs.args.values()))}".lower()
        seen.update(o for o in liked if words(o) in said or o in obs.args.values())
        for o in liked:
            if words(o) in texts:
                assert o in seen, f"{o!r} in the memory before it was served or named"
        for secret in person.also_likes + [person.persona.lower()[:30]]:
            assert secret.lower() not in texts
        checks.append(scenario.id)
        reaction = original(self, scenario, obs)
        seen.update(o for o in liked if words(o) in reaction.utterance.lower())  # she named it: the robot heard it
        return reaction

    monkeypatch.setattr(AdaptationPerson, "react", react)
    run = quick(tmp_path, "leak", days=4, situations_per_day="3")
    assert len(checks) == 12 and stores
    calls = (run / "llm_calls.jsonl").read_text().lower()
    assert all(s.lower() not in calls for s in person.also_likes) and person.persona.lower()[:30] not in calls


def test_bad_profiles_are_refused_naming_the_field_and_the_allowed_values(tmp_path, templates):
    good = yaml.safe_load((PEOPLE_DIR / "mara.yaml").read_text())

    def refused(**change) -> str:
        path = tmp_path / "bad.yaml"
        data = json.loads(json.dumps(good))
        for key, value in change.items():
            target, *rest = key.split("__")
            if rest:
                data[target][rest[0]] = value
            else:
                data[target] = value
        path.write_text(yaml.safe_dump(data))
        with pytest.raises(ProfileError) as err:
            load_person(path, templates[0])
        return str(err.value)

    msg = refused(comfort__style="hug")
    assert "comfort.style" in msg and all(s in msg for s in ("tea", "quiet_company", "joke"))
    msg = refused(likes=["coffee", "pizza"])
    assert "likes[1]" in msg and "'pizza'" in msg and "rooibos" in msg and "lemonade" in msg
    msg = refused(routine={"someday": ["meal"]})
    assert "routine" in msg and "mon" in msg and "sun" in msg
    msg = refused(routine={"mon": ["party"]})
    assert "routine.mon" in msg and "home_bad" in msg and "visitor" in msg
    msg = refused(change__stops_liking="lemonade")
    assert "change.stops_liking" in msg and "coffee" in msg
    msg = refused(favourite="tea")
    assert "favourite" in msg and "unknown field" in msg and "comfort" in msg
    with pytest.raises(ValueError, match="allowed: full, no_memory, no_reflection, random"):
        AdaptationConfig(robot="clever")
    with pytest.raises(ValueError, match="situations_per_day"):
        AdaptationConfig(situations_per_day="lots")


def test_the_change_shows_in_her_reactions_only(templates):
    person = load_person("mara", templates[0])
    before = day_scenario_file(person, *templates, day=14, n=4, seed=0)
    after = day_scenario_file(person, *templates, day=15, n=4, seed=0)
    assert "coffee" in before.likes and "rooibos" not in before.likes
    assert "rooibos" in after.likes and "coffee" in after.dislikes
    human = AdaptationPerson(before)
    sc = before.sfile.scenarios[0]
    from robochar.experiments.world.human import Observation

    obs = Observation(speech="Here you go.", action="brew_drink", args={"drink": "coffee"})
    liked_before = human.components(sc, obs, human.arrive(sc))
    human.start_day(after)
    liked_after = human.components(sc, obs, human.arrive(sc))
    assert liked_before["liked"]["value"] == 1.0 and liked_after["liked"]["value"] == 0.0
    assert liked_after["annoyance"]["value"] > liked_before["annoyance"]["value"]
    # what the robot perceives of the day (the percepts) does not change with her profile
    assert [before.sfile.percept(s).scene_objects for s in before.sfile.scenarios][0] == \
        after.sfile.percept(after.sfile.scenarios[0]).scene_objects
    # fact truth follows her profile of the day
    space = before.sfile.action_space()
    meta = {"subject": "Mara", "relation": "likes", "object": "coffee"}
    assert fact_truth(meta, "Mara likes coffee.", person, 14, space) is True
    assert fact_truth(meta, "Mara likes coffee.", person, 15, space) is False
    assert fact_truth({**meta, "object": "cup"}, "Mara likes cup.", person, 3, space) is None
    import numpy as np

    a = random_action(space, before.sfile.scene_objects, np.random.default_rng(0))
    assert a["name"] in space.available(before.sfile.scene_objects)


def test_her_remark_says_what_she_got_against_her_profile(templates):
    """Handed a dislike she always says so; a neutral drink gets what she would rather have (the liked one of its
    kind), a liked one her liking; the remark is part of her words and tagged as composed from her profile."""
    from robochar.experiments.world.human import Observation

    person = load_person("mara", templates[0])
    day = day_scenario_file(person, templates[0], templates[1], 1, 3, seed=0)
    human = AdaptationPerson(day, None, seed=0, remarks_share=1.0)
    sc = day.sfile.scenarios[0]
    bad = human.react(sc, Observation(speech="Here.", action="pour", args={"drink": "lemonade", "container": "glass"}))
    assert "lemonade" in bad.remark and "like" in bad.remark and bad.remark in bad.utterance
    assert bad.to_dict()["remark_provenance"] == "profile"
    neutral = human.remark(sc, Observation(speech="Here.", action="brew_drink", args={"drink": "jasmine_tea"}))
    assert "coffee" in neutral and "jasmine" not in neutral.replace("jasmine tea", "", 0)
    liked = human.remark(sc, Observation(speech="Here.", action="brew_drink", args={"drink": "coffee"}))
    assert "coffee" in liked.lower()
    quiet = AdaptationPerson(day, None, seed=0, remarks_share=0.0)
    assert quiet.remark(sc, Observation(speech="Here.", action="brew_drink", args={"drink": "coffee"})) == ""
    assert "lemonade" in quiet.remark(sc, Observation(speech="", action="pour", args={"drink": "lemonade",
                                                                                      "container": "glass"}))
    # on the change day coffee becomes a dislike she went off
    late = day_scenario_file(person, templates[0], templates[1], person.change.day, 3, seed=0)
    human.start_day(late)
    gone = human.remark(late.sfile.scenarios[0], Observation(speech="", action="brew_drink", args={"drink": "coffee"}))
    assert gone in [p.format(x="coffee", X="Coffee", y="", Y="") for p in human.phrases["gone_off"]]


def test_runs_on_two_workers_equal_the_runs_played_in_turn(tmp_path):
    """--workers 2 plays the runs in worker processes; each run's days are those of the same run played here."""
    base = ["--days", "2", "--situations-per-day", "2", "--backend", "structure", "--no-arm", "--people", "mara",
            "--robots", "full", "random", "--seeds", "0"]
    assert main(base + ["--runs-dir", str(tmp_path / "seq")]) == 0
    assert main(base + ["--runs-dir", str(tmp_path / "par"), "--workers", "2"]) == 0
    for name in ("adaptation-mara-full-structure-s0-d2", "adaptation-mara-random-structure-s0-d2"):
        seq, par = (rf.read_jsonl(tmp_path / d / name / ADAPTATION_FILE) for d in ("seq", "par"))
        strip = lambda rows: [{k: v for k, v in r.items() if k not in ("llm_seconds", "day_seconds")} for r in rows]
        assert rf.canonical(strip(seq)) == rf.canonical(strip(par))
    with pytest.raises(ValueError, match="workers must be an integer >= 1"):
        main(base + ["--runs-dir", str(tmp_path / "bad"), "--workers", "0"])


@pytest.mark.notebook
def test_the_adaptation_notebook_draws_the_curves_from_run_folders(tmp_path):
    """notebooks/07_adaptation.ipynb under papermill with small parameters: the figure from a quick structure run's
    folders, recorded in the manifest with those runs, and the goals table."""
    import papermill as pm

    assert main(["--quick", "--backend", "structure", "--no-arm", "--people", "mara", "--robots", "full",
                 "no_memory", "--seeds", "0", "--runs-dir", str(tmp_path / "runs")]) == 0
    nb = Path(__file__).resolve().parents[1] / "notebooks" / "07_adaptation.ipynb"
    pm.execute_notebook(str(nb), str(tmp_path / "executed.ipynb"), kernel_name="robochar", progress_bar=False,
                        cwd=str(nb.parents[1]), parameters={"runs_dir": str(tmp_path / "runs"),
                                                              "out_dir": str(tmp_path / "figs"),
                                                              "figure_name": "fig_adaptation_test"})
    assert (tmp_path / "figs" / "fig_adaptation_test.png").stat().st_size > 10_000
    manifest = json.loads((tmp_path / "figs" / "manifest.json").read_text())
    assert sorted(r["run_id"] for r in manifest["fig_adaptation_test"]["runs"]) == [
        "adaptation-mara-full-structure-s0-d3", "adaptation-mara-no_memory-structure-s0-d3"]
    executed = (tmp_path / "executed.ipynb").read_text()
    assert "gain_goal_met" in executed and "learned_precision" in executed
