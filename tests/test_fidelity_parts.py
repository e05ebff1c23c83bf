"""The behaviour measurement in parts: profiles in parallel processes give the same rows as one process, an
interrupted run resumes to the same rows, and a folder of other settings is refused."""

import json

import pytest

from robochar.fidelity.run import FidelityConfig, run_fidelity
from robochar.fidelity.run_behaviour import finished_profiles, part_dir
from robochar.fidelity.profiles import profile_grid
from robochar.trace import PROVENANCES

CONFIG = FidelityConfig(backend="first-option", n_profiles=8, n_situations=3, inventory=False, n_boot=50)


def _rows(run_dir):
    return [json.loads(line) for line in (run_dir / "behaviour_rows.jsonl").read_text().splitlines()]


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    run_dir = tmp_path_factory.mktemp("serial")
    return run_dir, run_fidelity(CONFIG, run_dir)


def test_two_processes_give_the_rows_of_one(serial, tmp_path):
    run_dir, result = serial
    parallel = run_fidelity(CONFIG, tmp_path, workers=2)
    assert _rows(tmp_path) == _rows(run_dir)
    assert len(_rows(run_dir)) == 8 * 3
    assert json.dumps(parallel["behaviour"]["traits"]) == json.dumps(result["behaviour"]["traits"])  # NaN-safe
    assert (tmp_path / "DONE").exists() and parallel["behaviour"]["turn_seconds"]["turns"] == 24


def test_an_interrupted_run_resumes_to_the_same_rows(serial, tmp_path):
    run_dir, _ = serial
    profiles = profile_grid(CONFIG.n_profiles, CONFIG.seed)
    run_fidelity(CONFIG, tmp_path)
    # interrupt: the last two profiles unfinished, one of them half-written
    for p in profiles[-2:]:
        (part_dir(tmp_path, p.name) / "DONE").unlink()
    (part_dir(tmp_path, profiles[-1].name) / "rows.jsonl").write_text("half a line")
    kept = (part_dir(tmp_path, profiles[0].name) / "trace.jsonl").stat().st_mtime_ns
    assert finished_profiles(tmp_path, profiles) == [p.name for p in profiles[:-2]]
    seen = []
    run_fidelity(CONFIG, tmp_path, resume=True, progress=lambda name, done, total: seen.append((name, done, total)))
    assert sorted(s[0] for s in seen) == sorted(p.name for p in profiles[-2:]) and seen[-1][1:] == (8, 8)
    assert _rows(tmp_path) == _rows(run_dir)
    assert (part_dir(tmp_path, profiles[0].name) / "trace.jsonl").stat().st_mtime_ns == kept


def test_resuming_a_folder_of_other_settings_names_the_fields(serial, tmp_path):
    run_dir, _ = serial
    with pytest.raises(ValueError, match="n_situations: stored 3, given 4"):
        run_fidelity(FidelityConfig(backend="first-option", n_profiles=8, n_situations=4, inventory=False,
                                    n_boot=50), run_dir, resume=True)
    with pytest.raises(ValueError, match="no config.json"):
        run_fidelity(CONFIG, tmp_path / "empty", resume=True)
    with pytest.raises(ValueError, match="workers must be an integer >= 1"):
        run_fidelity(CONFIG, tmp_path / "w", workers=0)


def test_a_recorded_copy_is_gzipped_and_summarises_to_the_same_numbers(serial, tmp_path):
    from robochar.fidelity.run import turn_seconds
    from robochar.fidelity.run_behaviour import read_jsonl, record_run, summarise_run

    run_dir, result = serial
    dest = record_run(run_dir, tmp_path / "recorded")
    profiles = profile_grid(CONFIG.n_profiles, CONFIG.seed)
    part = part_dir(dest, profiles[0].name)
    assert not (part / "trace.jsonl").exists() and (part / "trace.jsonl.gz").exists()
    assert read_jsonl(part / "trace.jsonl") == read_jsonl(part_dir(run_dir, profiles[0].name) / "trace.jsonl")
    recomputed = {k: result["behaviour"][k] for k in ("n_profiles", "n_turns", "traits")}
    assert json.dumps(summarise_run(dest)) == json.dumps(recomputed)  # NaN-safe
    assert turn_seconds(dest, profiles) == turn_seconds(run_dir, profiles)
    (part / "DONE").unlink()
    with pytest.raises(ValueError, match=f"profiles \\['{profiles[0].name}'\\]"):
        summarise_run(dest)
    with pytest.raises(ValueError, match="unfinished profiles"):
        record_run(dest, tmp_path / "again")


def test_speech_provenance_counts_every_turn_by_its_source(serial):
    from robochar.fidelity.run_behaviour import speech_provenance

    run_dir, _ = serial
    profiles = profile_grid(CONFIG.n_profiles, CONFIG.seed)
    counts = speech_provenance(run_dir, profiles)
    assert sum(counts.values()) == 8 * 3 and set(counts) <= set(PROVENANCES)
    traces = [json.loads(line)["trace"] for p in profiles
              for line in (part_dir(run_dir, p.name) / "trace.jsonl").read_text().splitlines()]
    assert counts.get("composed", 0) == sum(t["provenance"]["speech"] == "composed" for t in traces)


@pytest.mark.parametrize(("bad", "field", "bound"), [
    ({"items_per_trait": 0}, "items_per_trait", "greater than or equal to 1"),
    ({"items_per_trait": 25}, "items_per_trait", "less than or equal to 24"),
    ({"n_profiles": 7}, "n_profiles", "greater than or equal to 8"),
])
def test_config_out_of_range_names_the_field_and_its_bound(bad, field, bound):
    with pytest.raises(ValueError, match=f"(?s)FidelityConfig.*{field}.*{bound}"):
        FidelityConfig(**bad)


def test_config_as_written_to_the_recorded_run_folders_is_unchanged():
    from dataclasses import asdict

    from robochar import DATA_DIR

    assert asdict(FidelityConfig()) == {"backend": "local", "n_profiles": 30, "seed": 0, "items_per_trait": 24,
                                        "inventory": True, "behaviour": True, "n_situations": 0, "n_boot": 2000}
    for path in sorted((DATA_DIR / "fidelity" / "recorded").glob("*/config.json")):
        stored = json.loads(path.read_text(encoding="utf-8"))["config"]
        assert json.dumps(asdict(FidelityConfig(**stored))) == json.dumps(stored), path
