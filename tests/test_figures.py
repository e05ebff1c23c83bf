"""The figure notebooks, executed by papermill on recorded run folders: every figure as PNG + PDF, the claims
table, and a README that names the runs that made each; the figure helpers (whole words, composed marks, the
paper's answer beside each robot's)."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import pytest
from test_experiments import fake_run

from robochar import PROJECT_ROOT
from robochar.experiments.results import figures as F
from robochar.experiments.running.runfolder import find_runs
from robochar.experiments.sweep import FIGURE_NOTEBOOKS, SweepConfig, run_figure_notebooks

ROBOTS = (("adam", "none"), ("bella", "none"), ("caleb", "no_memory"))
SCENARIOS = ["III", "IV"]
RECORDED = PROJECT_ROOT / "data" / "recorded"


@pytest.fixture(scope="module")
def runs_dir(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("runs")
    for robot, ablation in ROBOTS:
        fake_run(root, robot=robot, ablation=ablation, scenarios=SCENARIOS)
    (root / "unfinished").mkdir()  # a broken run folder: figures skip it
    (root / "unfinished" / "trace.jsonl").write_text("{}\n")
    return root


def test_figure_data_comes_from_the_run_folders(runs_dir):
    runs = find_runs(runs_dir)
    assert len(runs) == 3
    assert list(F.group_runs(runs)) == ["Adam", "Bella", "Caleb (no memory)"]
    df = F.metrics_frame(runs)
    assert len(df) == 3 * 2
    for r in runs:
        for sid, m in r["metrics"]["scenarios"].items():
            row = df[(df.run_id == r["config"]["run_id"]) & (df.scenario == sid)].iloc[0]
            assert row.valence == m["human"]["valence"] and row.action == m["action"]
            assert row["ran.meaning_shown"] == m["ran"]["meaning_shown"]
    nomem = df[df.label == "Caleb (no memory)"]
    assert nomem["internal.facts_retrieved"].isna().all()  # no memory stage: not applicable, not 0
    t1 = F.table_one(runs)
    assert list(t1["Robot"]) == ["Adam", "Bella"]  # ablated robots are not rows of Table I
    assert t1.set_index("Robot").loc["Bella", "Agreeableness"] == "High"  # Table I
    assert t1.set_index("Robot").loc["Adam", "Extra Specification"] == "Calm, Structured, Efficient"


@pytest.mark.notebook
def test_figure_notebooks_write_every_figure(runs_dir, tmp_path, capfd):
    out = tmp_path / "figures"
    executed = run_figure_notebooks(SweepConfig(runs_dir=str(runs_dir), out_dir=str(out)), workers=2)  # 2 at once
    # the kernels' stderr is this process's: no "Kernel is running over TCP without encryption" per notebook
    assert "without encryption" not in capfd.readouterr().err
    assert [Path(p).name for p in executed] == [Path(nb).name for nb in FIGURE_NOTEBOOKS]
    expected = ["fig1_overview", "fig2_components", "table1_personalities", "fig6_scenario_III", "fig7_scenario_IV", "own_affect",
                "own_ablation", "own_internal_diagnostics", "own_actions", "own_claims"]
    for name in expected:
        for ext in ("png", "pdf"):
            f = out / f"{name}.{ext}"
            assert f.is_file() and f.stat().st_size > 5000, f
    manifest = json.loads((out / "manifest.json").read_text())
    assert list(manifest) == sorted(expected)  # every notebook's entry, whichever finished first
    run_ids = sorted(r["config"]["run_id"] for r in find_runs(runs_dir))
    assert sorted(r["run_id"] for r in manifest["fig6_scenario_III"]["runs"]) == run_ids
    assert sorted(r["run_id"] for r in manifest["fig2_components"]["runs"]) == run_ids  # its columns' runs
    assert manifest["fig1_overview"]["runs"] == [] and manifest["fig1_overview"]["paper"].startswith("Fig. 1")
    assert manifest["own_claims"]["paper"] == F.PROJECT_OWN and manifest["fig7_scenario_IV"]["paper"].startswith("Fig. 7")
    readme = (out / "README.md").read_text()
    assert all(f"## {name}" in readme for name in expected) and all(f"`{rid}`" in readme for rid in run_ids)
    assert "schema-fake" in readme  # says plainly which model made them
    claims = (out / "claims.md").read_text()
    assert claims.count("\n| ") >= 5 and "inconclusive" in claims  # one seed: nothing can be claimed
    assert "(n=" in (out / "metrics_summary.md").read_text()


def _record_many(out: str, runs_dir: str, prefix: str, n: int) -> None:
    runs = find_runs(Path(runs_dir))
    for i in range(n):
        F.record_figure(out, f"{prefix}{i:02d}", runs, "test", f"caption {prefix}{i}", [Path(f"{prefix}{i:02d}.png")])


def test_figures_recorded_from_several_processes_at_once_are_all_kept(runs_dir, tmp_path):
    import multiprocessing

    ctx = multiprocessing.get_context("spawn")
    procs = [ctx.Process(target=_record_many, args=(str(tmp_path), str(runs_dir), prefix, 15)) for prefix in "abc"]
    for p in procs:
        p.start()
    for p in procs:
        p.join(120)
        assert p.exitcode == 0
    manifest = json.loads((tmp_path / F.MANIFEST).read_text())
    expected = sorted(f"{prefix}{i:02d}" for prefix in "abc" for i in range(15))
    assert list(manifest) == expected  # no read-modify-write lost another process's entry; sorted by name
    readme = (tmp_path / "README.md").read_text()
    assert all(f"## {name}" in readme for name in expected)


def test_no_figure_module_switches_the_matplotlib_backend():
    import robochar.experiments

    root = Path(robochar.experiments.__file__).parent  # the figure code; notebooks show figures inline
    offenders = [str(p) for p in root.rglob("*.py") if "matplotlib.use(" in p.read_text(encoding="utf-8")]
    assert not offenders


def test_no_thought_is_cut_mid_word():
    assert F.whole_words("I will slide a plate or a bo") == "I will slide a plate or a \u2026"
    assert F.whole_words("She is upset.") == "She is upset."
    cut = F.whole_words("This makes me feel strongly amusement, given my high openness. I will sli")
    assert cut.endswith("I will \u2026") and "sli" not in cut.split()


def _seeded(run: dict, scores: dict[int, float], words: dict[int, str], sid: str) -> list[dict]:
    """Copies of ``run`` as seeds with the given judge scores and Ella's words in scenario ``sid``."""
    out = []
    for seed, score in scores.items():
        r = copy.deepcopy(run)
        r["config"]["seed"] = seed
        row = next(t for t in r["trace"] if t["scenario_id"] == sid)
        row["judgement"]["outcome"]["score"] = score
        row["human"]["utterance"] = words[seed]
        out.append(r)
    return out


def _figure_text(fig) -> str:
    from matplotlib.text import Text

    return "\n".join(t.get_text() for t in fig.findobj(Text))


def test_scenario_panel_shows_the_median_outcome_seed_its_reaction_and_the_papers_row(runs_dir):
    import matplotlib.pyplot as plt

    from robochar.experiments.results import fig_scenarios as S
    from robochar.experiments.results.metrics import scenario_file_of

    adam = next(r for r in find_runs(runs_dir) if r["config"]["robot"] == "adam")
    words = {0: "Seed zero words.", 1: "Seed one words.", 2: "Seed two words."}
    runs = _seeded(adam, {0: 0.9, 1: -0.25, 2: 0.5}, words, "III")
    (col,) = S.panel_columns(runs, "III")
    assert col.run["config"]["seed"] == 2 and col.n_seeds == 3  # scores 0.9, -0.25, 0.5: the median is seed 2's
    assert [r["config"]["seed"] for r, _ in col.others] == [0, 1]
    ref = S.reference_for(col.run, scenario_file_of(col.run).get("III"))
    assert ref is not None and ref.action.name == "brew_drink" and ref.thought  # the paper's Adam brews jasmine tea
    cells = S.cell_segments(col, ref)
    reaction = " ".join(t for t, _ in cells["reaction"])
    assert words[2] in reaction and words[0] not in reaction  # the shown seed's own words
    h = col.row["human"]
    assert f"{h['before']['valence']:+.2f} \u2192 {h['state']['valence']:+.2f}" in reaction
    judge = " ".join(t for t, _ in cells["judge"])
    assert "score +0.50" in judge and "s0 +0.90" in judge and "s1 -0.25" in judge
    paper = " ".join(t for t, _ in cells["paper"])
    assert all(part in paper for part in (ref.thought, ref.speech, ref.reaction, ref.reaction_cues))
    fig = S.scenario_panel(runs, "III")
    drawn = " ".join(_figure_text(fig).split())
    plt.close(fig)
    assert "seed 2 (median of 3 seeds)" in drawn and words[2] in drawn and words[0] not in drawn
    assert " ".join(ref.thought.split()) in drawn  # the paper's thought, whole, in the bottom row
    # ties: the lowest seed among equal median scores
    tied = S.panel_columns(_seeded(adam, {0: 0.1, 1: 0.4, 2: 0.4}, words, "III"), "III")[0]
    assert tied.run["config"]["seed"] == 1  # two seeds have the median score: the lower one


def test_scenario_panel_marks_composed_and_copied_text(runs_dir):
    from robochar.experiments.results import fig_scenarios as S

    run = next(r for r in find_runs(runs_dir) if r["config"]["robot"] == "adam")
    row = next(t for t in run["trace"] if t["scenario_id"] == "III")
    for thought, speech, said in (("copied", "composed", "composed"), ("llm", "llm", "llm")):
        marked = {**row, "step": {**row["step"], "provenance": {"speech": speech, "thought": thought,
                                                                 "intended_meaning": "llm", "action": "llm"}},
                  "human": {**row["human"], "utterance_provenance": said}}
        cells = S.cell_segments(S.Column("Adam", run, marked, [], 1))
        (t_text, t_style), (s_text, s_style) = cells["thought"][0], cells["speech"][0]
        assert t_text.startswith(F.COPIED_MARK) == (thought == "copied")
        assert (t_style == S.NOT_OWN) == (thought != "llm")
        assert s_text.startswith(F.COMPOSED_MARK) == (speech == "composed") and (s_style == S.NOT_OWN) == (
            speech != "llm")
        words = next(seg for seg in cells["reaction"] if row["human"]["utterance"] in seg[0])
        assert words[0].startswith(F.COMPOSED_MARK) == (said == "composed") and (words[1] == S.NOT_OWN) == (
            said == "composed")


def test_fig2_columns_come_from_the_runs_and_stand_beside_the_papers_expectation(runs_dir):
    """Fig. 2 on the fake sweep (Adam, Bella, Caleb without memory): only the robots that ran, in the expectation
    file's order, each cell read from that robot's trace, the expectation row drawn."""
    import matplotlib.pyplot as plt

    from robochar.experiments.results import fig_components as C

    expectations = C.load_expectations()
    assert expectations["scenario"] == "III"
    assert [c["robot"] for c in expectations["columns"]] == ["caleb", "caleb+no_emotion", "caleb+no_memory",
                                                               "bella", "adam"]
    runs = find_runs(runs_dir)
    cols = C.components_columns(runs, expectations)
    assert [c["label"] for c in cols] == ["Caleb (no memory)", "Bella", "Adam"]  # no full Caleb ran here
    for col in cols:
        step = col["shown"][1]["step"]
        assert col["shown"][1]["scenario_id"] == "III"
        assert col["texts"]["action"].startswith(C.action_text(step))
        assert col["texts"]["emotion"].startswith(f"feels {step['emotion']['name']}")
    nomem = cols[0]["texts"]
    assert nomem["memory"].startswith("off: nothing retrieved") and "none \u00d71" in nomem["memory"]
    fig = C.components_figure(runs, expectations)
    texts = [t.get_text().replace("\n", " ") for ax in fig.axes for t in ax.texts]
    wanted = {c["robot"]: c["expectation"] for c in expectations["columns"]}
    for key in ("caleb+no_memory", "bella", "adam"):
        assert any(" ".join(wanted[key].split()[:4]) in t for t in texts), key  # the paper's expectation row
    assert len(fig.axes) == len(C.ROWS) * 3
    plt.close(fig)
    other_story = {**expectations, "scenario_file": "birthday"}
    assert C.components_columns(runs, other_story) == []  # another story's Scenario III is not the paper's
    with pytest.raises(ValueError, match="played scenario"):
        C.components_figure([r for r in runs if r["config"]["robot"] == "adam"],
                            {"scenario": "III", "columns": [{"robot": "caleb", "expectation": "x"}]})


def test_fig2_shows_a_representative_seed_and_counts_the_others():
    from robochar.experiments.results import fig_components as C

    def row(action, emotion, speech_from="llm", seed=0):
        step = {"action": {"name": action, "args": {}}, "emotion": emotion and {"name": emotion, "intensity": 0.5},
                "perception": {}, "appraisal": {}, "retrieved": [], "speech": f"said {seed}.",
                "provenance": {"speech": speech_from, "thought": "llm", "intended_meaning": "llm", "action": "llm"},
                "switches": {"memory": True, "emotion": emotion is not None}}
        return {"config": {"seed": seed}}, {"step": step}

    rows = [row("tap_counter", "concern", seed=0), row("brew_drink", "concern", "composed", 1),
            row("brew_drink", "concern", seed=2)]
    assert C.representative(rows) == 1  # the first seed with the most common action and emotion
    texts = C.cell_texts(rows, "expected")
    assert texts["action"].startswith("brew_drink() [llm]")
    assert "brew_drink() \u00d72, tap_counter() \u00d71" in texts["action"]
    assert texts["speech"].startswith("[composed] \u201csaid 1") and "composed \u00d71" in texts["speech"]
    assert texts["paper"] == "expected" and texts["perception"].startswith("off:")
    off = C.cell_texts([row("fetch", None)], "e")
    assert off["emotion"].startswith("off: no emotion") and "in 1 seed: off \u00d71" in off["emotion"]


@pytest.mark.skipif(not any((Path(__file__).parents[1] / "data" / "recorded").glob("*/DONE")),
                    reason="no recorded sweep")
def test_fig2_on_the_recorded_sweep_has_five_robots_of_three_seeds_each():
    import matplotlib.pyplot as plt

    from robochar import PROJECT_ROOT
    from robochar.experiments.results import fig_components as C

    runs = find_runs(PROJECT_ROOT / "data" / "recorded")
    cols = C.components_columns(runs)
    assert [c["label"] for c in cols] == ["Caleb", "Caleb (no emotion)", "Caleb (no memory)", "Bella", "Adam"]
    for col in cols:
        assert sorted(r["config"]["seed"] for r, _ in col["rows"]) == [0, 1, 2]
        actions = [C.action_text(t["step"]) for _, t in col["rows"]]
        for action in set(actions):  # the count names every seed's action as the trace has it
            assert f"{action} \u00d7{actions.count(action)}" in col["texts"]["action"]
    no_emotion = cols[1]["texts"]
    assert no_emotion["perception"].startswith("off:") and no_emotion["emotion"].startswith("off: no emotion")
    assert cols[2]["texts"]["memory"].startswith("off: nothing retrieved")
    fig = C.components_figure(runs)
    assert len(fig.axes) == len(C.ROWS) * 5
    grey = [t for ax in fig.axes for t in ax.texts if t.get_text().startswith("[composed]")]
    assert grey and all(t.get_color() == "0.45" for t in grey)  # the pipeline's own text is marked and grey
    plt.close(fig)


@pytest.mark.skipif(not any(RECORDED.glob("*/trace.jsonl")), reason="no recorded sweep")
def test_recorded_panels_show_each_robots_median_outcome_seed():
    import statistics

    from robochar.experiments.results import fig_scenarios as S

    runs = find_runs(RECORDED)
    for sid in ("I", "II", "III", "IV"):
        for col in S.panel_columns(runs, sid):
            scores = [S.outcome_of(t)["score"] for _, t in [(col.run, col.row), *col.others]]
            assert len(scores) == 3 and S.outcome_of(col.row)["score"] == statistics.median_low(scores), sid
            median = [r["config"]["seed"] for r, t in [(col.run, col.row), *col.others]
                      if S.outcome_of(t)["score"] == statistics.median_low(scores)]
            assert col.run["config"]["seed"] == min(median), (sid, col.label)
