"""The adaptation runs kept in data/adaptation/runs/ (tools/keep_adaptation_runs.py): each run's metrics are what
its days give, its trace holds every turn of its days, and the results table of docs/adaptation.md is what these
runs give now (a re-run that changes them fails until the page is regenerated)."""

from __future__ import annotations

import gzip
import json

import pytest

from robochar import PROJECT_ROOT
from robochar.experiments.results.adaptation_figure import adaptation_figure, adaptation_runs, fill_docs, main
from robochar.experiments.judging.adaptation_metrics import summarise

RUNS = PROJECT_ROOT / "data" / "adaptation" / "runs"
DOCS = PROJECT_ROOT / "docs" / "adaptation.md"


def kept_runs() -> list[dict]:
    return [r for sub in sorted(p for p in RUNS.iterdir() if p.is_dir()) for r in adaptation_runs(sub)]


@pytest.fixture(scope="module")
def runs():
    found = kept_runs()
    assert found, f"no kept adaptation runs under {RUNS}"
    return found


def test_each_kept_run_summary_is_what_its_days_give(runs):
    for r in runs:
        again = summarise(r["days"], r["summary"]["change_day"])
        assert again == r["summary"], r["config"]["run_id"]
        assert r["summary"]["days"] == r["config"]["days"]


def test_each_kept_trace_holds_every_turn_of_its_days(runs):
    for r in runs:
        with gzip.open(r["dir"] / "trace.jsonl.gz", "rt", encoding="utf-8") as f:
            rows = [json.loads(line) for line in f]
        assert len(rows) == sum(d["turns"] for d in r["days"])
        per_day = {}
        for x in rows:
            per_day.setdefault(x["time"]["day"], []).append(x["adaptation"]["helpful"])
        assert [sum(v) for _, v in sorted(per_day.items())] == [d["helpful"] for d in r["days"]]


def test_each_kept_turn_is_counted_by_the_reaction_reader_from_what_she_showed(runs):
    """A turn counts as helpful exactly when the current reaction reader reads her cues and words so
    (docs/reactions.md); her hidden valence change is kept beside it as ``state_better``. After a change to the
    reader, tools/rescore_adaptation_runs.py counts the kept runs again."""
    from robochar.experiments.judging.adaptation_metrics import reader_name
    from robochar.experiments.judging.reaction_judge import read_turn

    for r in runs:
        assert r["summary"]["reader"] == reader_name(), r["config"]["run_id"]
        with gzip.open(r["dir"] / "trace.jsonl.gz", "rt", encoding="utf-8") as f:
            for line in f:
                x = json.loads(line)
                reading = read_turn(x["human"])
                assert x["adaptation"]["helpful"] is reading.helpful and x["adaptation"]["reaction_read"] == \
                    reading.label, (r["config"]["run_id"], x["scenario_id"])
                assert x["adaptation"]["state_better"] is (x["adaptation"]["direction"] == "better")


def test_the_docs_results_table_is_what_the_kept_runs_give(runs):
    text = DOCS.read_text(encoding="utf-8")
    assert fill_docs(text, runs) == text, ("docs/adaptation.md is stale: python -m "
                                           "robochar.experiments.results.adaptation_figure --write-docs docs/adaptation.md")


def test_fill_docs_needs_its_block():
    with pytest.raises(ValueError, match="adaptation:begin results"):
        fill_docs("no block here", [])
    assert main(["--runs", str(RUNS)]) == 0


@pytest.mark.parametrize("name, sub", [("fig_adaptation", "structure"), ("fig_adaptation_local", "local")])
def test_the_committed_adaptation_figures_are_what_the_kept_runs_draw(tmp_path, name, sub):
    """figures/fig_adaptation (structure runs) and fig_adaptation_local (the embedded model's) are redrawn from the
    kept run folders alone, pixel for pixel (notebook 07 draws them with the same call)."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.image import imread

    files = adaptation_figure(RUNS / sub, tmp_path, name=name)
    png = next(f for f in files if f.suffix == ".png")
    committed = PROJECT_ROOT / "figures" / png.name
    assert committed.is_file(), f"{png.name} is not committed: run notebooks/07_adaptation.ipynb on {RUNS / sub}"
    a, b = imread(png), imread(committed)
    assert a.shape == b.shape and (a == b).all(), f"{png.name}: pixels differ from what the kept runs draw"


def test_a_kept_structure_run_is_what_the_committed_code_plays(tmp_path):
    """The kept structure runs were played from a tree whose uncommitted changes were not code (their config says
    ``dirty``): Mara's full robot, seed 0, played again now gives the same 28 days (timings aside)."""
    from robochar.experiments.adaptation import main as adaptation_main
    from robochar.experiments.running.runfolder import read_jsonl, run_differences

    kept = RUNS / "structure" / "adaptation-mara-full-structure-s0-d28"
    assert adaptation_main(["--days", "28", "--backend", "structure", "--no-arm", "--people", "mara", "--robots",
                            "full", "--seeds", "0", "--runs-dir", str(tmp_path)]) == 0
    timing = ("llm_seconds", "day_seconds")
    days = [[{k: v for k, v in d.items() if k not in timing} for d in read_jsonl(run / "adaptation.jsonl")]
            for run in (tmp_path / kept.name, kept)]
    assert len(days[0]) == 28 and run_differences(*days) == []


def test_one_seed_a_side_cannot_tell_the_no_memory_goal():
    """With one seed of each robot there is no interval: the non-overlap goal is undecided, not 'not met'."""
    from robochar.experiments.results.adaptation_figure import goals

    g = goals([r for r in adaptation_runs(RUNS / "local") if r["config"]["seed"] == 0])["mara"]
    assert g["seeds_full"] == 1 and g["seeds_no_memory"] == 1
    assert g["above_no_memory_goal_met"] is None and g["full_last_week"][1] is None
    structure = goals(adaptation_runs(RUNS / "structure"))["mara"]
    assert structure["seeds_full"] == 10 and structure["above_no_memory_goal_met"] in (True, False)


def test_no_runs_are_refused_and_the_docs_are_left_as_they_were(tmp_path, capsys):
    """``--runs`` naming a folder with no finished adaptation run is an error naming the field; the results block of
    the page given to ``--write-docs`` keeps what it had."""
    page = tmp_path / "page.md"
    page.write_text(DOCS.read_text(encoding="utf-8"), encoding="utf-8")
    with pytest.raises(SystemExit) as exit_:
        main(["--runs", str(tmp_path / "nothing"), "--write-docs", str(page)])
    assert exit_.value.code == 2 and "--runs: no finished adaptation run" in capsys.readouterr().err
    assert page.read_text(encoding="utf-8") == DOCS.read_text(encoding="utf-8")


def test_an_interval_of_shares_stays_within_what_a_share_can_be():
    """Two seeds give a t interval of +-12.7 standard errors: clipped to [0, 1], never a negative share."""
    from robochar.experiments.results.adaptation_figure import t_interval

    mean, low, high = t_interval([0.40, 0.70])
    assert mean == pytest.approx(0.55) and (low, high) == (0.0, 1.0)
    mean, low, high = t_interval([0.50, 0.52, 0.54, 0.56])
    assert 0.0 < low < mean < high < 1.0 and high - mean == pytest.approx(mean - low)
    assert t_interval([0.3]) == (0.3, None, None) and t_interval([]) == (None, None, None)


def test_rescoring_a_run_counted_by_this_reader_writes_nothing_and_bad_roots_are_refused(tmp_path, capsys):
    """tools/rescore_adaptation_runs.py leaves a run that the current reader counted byte for byte as it was, and
    refuses a missing folder or one with no finished run (exit 2, with the reason)."""
    import shutil
    import sys

    sys.path.insert(0, str(PROJECT_ROOT / "tools"))
    from rescore_adaptation_runs import main as rescore_main

    kept = RUNS / "structure" / "adaptation-mara-full-structure-s0-d28"
    root = tmp_path / "runs"
    shutil.copytree(kept, root / kept.name)
    before = {p.name: p.read_bytes() for p in (root / kept.name).iterdir()}
    assert rescore_main([str(root)]) == 0
    assert {p.name: p.read_bytes() for p in (root / kept.name).iterdir()} == before
    assert rescore_main([str(tmp_path / "nowhere")]) == 2
    (tmp_path / "empty").mkdir()
    assert rescore_main([str(tmp_path / "empty")]) == 2
    assert "no finished adaptation run" in capsys.readouterr().err


def test_the_curve_is_read_from_day_one_too():
    """The first three days' helpful share is the turns of days 1-3 pooled, and the goals say whether the last week
    is 0.25 above it (learning happens inside the first week, so the first week is already partly learned)."""
    from robochar.experiments.results.adaptation_figure import FIRST_DAYS, goals, t_interval

    runs = [r for r in adaptation_runs(RUNS / "structure") if r["config"]["person_id"] == "mara"
            and r["config"]["robot"] == "full"]
    shares = []
    for r in runs:
        first = r["days"][:FIRST_DAYS]
        shares.append(sum(d["helpful"] for d in first) / sum(d["turns"] for d in first))
    g = goals(adaptation_runs(RUNS / "structure"))["mara"]
    assert FIRST_DAYS == 3 and g["full_first_days"] == t_interval(shares)
    last = g["full_last_week"][0]
    assert g["gain_from_day_one_goal_met"] is (last >= g["full_first_days"][0] + 0.25)
