"""The committed fidelity runs of the embedded model: the inventory (data/fidelity/recorded/inventory-local-s0, the full
IPIP-NEO-120 on 30 profiles) and the behaviour (behaviour-local-s0, 30 profiles x every situation). Each is complete,
and its summary is what the scoring makes of its raw answers or observed rows (no LLM needed to check it)."""

import json

import pytest

from robochar import DATA_DIR
from robochar.fidelity.inventory import ORDERS
from robochar.fidelity.profiles import profile_grid
from robochar.fidelity.run_inventory import read_sheets, summarise_run
from robochar.personality import TRAITS

RUN = DATA_DIR / "fidelity" / "recorded" / "inventory-local-s0"
BEHAVIOUR = DATA_DIR / "fidelity" / "recorded" / "behaviour-local-s0"


def test_the_recorded_inventory_run_is_complete_and_its_summary_follows_from_its_answers():
    config = json.loads((RUN / "config.json").read_text(encoding="utf-8"))["config"]
    assert config["n_profiles"] >= 30 and config["items_per_trait"] == 24 and config["backend"] == "local"
    assert (RUN / "DONE").is_file()
    profiles = profile_grid(config["n_profiles"], config["seed"])
    listed = json.loads((RUN / "profiles.json").read_text(encoding="utf-8"))
    assert [p.name for p in profiles] == [p["name"] for p in listed]
    assert [p.traits.as_labels() for p in profiles] == [p["levels"] for p in listed]
    sheets = read_sheets(RUN / "inventory_answers.jsonl", profiles)
    assert all(len(sheet) == 120 and all(set(a) == set(ORDERS) for a in sheet.values()) for sheet in sheets)
    assert all(1.0 <= v <= 5.0 for sheet in sheets for a in sheet.values() for v in a.values())

    recorded = json.loads((RUN / "inventory.json").read_text(encoding="utf-8"))
    again = json.loads(json.dumps(summarise_run(RUN)))
    assert recorded["cost"]["answers"] == 2 * 120 * len(profiles)
    recorded.pop("cost")
    assert set(again["traits"]) == set(TRAITS)
    for trait in TRAITS:
        assert again["traits"][trait]["rho"] == pytest.approx(recorded["traits"][trait]["rho"], abs=1e-12)
        assert again["traits"][trait]["ci"] == pytest.approx(recorded["traits"][trait]["ci"], abs=1e-12)
    assert again == recorded


def test_a_sheet_missing_from_the_log_is_named(tmp_path):
    profiles = profile_grid(8, 0)
    log = tmp_path / "inventory_answers.jsonl"
    log.write_text(json.dumps({"profile": profiles[0].name, "order": "forward", "answers": {"0": 3.0}}) + "\n",
                   encoding="utf-8")
    with pytest.raises(ValueError, match=f"{profiles[0].name}.*reversed"):
        read_sheets(log, profiles)


def test_the_recorded_behaviour_run_is_complete_and_its_summary_follows_from_its_rows():
    from robochar.fidelity.behaviour import OBSERVABLES, load_situations
    from robochar.fidelity.run_behaviour import part_dir, read_jsonl, speech_provenance, summarise_run

    config = json.loads((BEHAVIOUR / "config.json").read_text(encoding="utf-8"))["config"]
    assert config["backend"] == "local" and config["n_profiles"] >= 30 and config["n_situations"] == 0
    assert config["behaviour"] and not config["inventory"] and (BEHAVIOUR / "DONE").is_file()
    profiles = profile_grid(config["n_profiles"], config["seed"])
    situations = load_situations()
    assert len(situations) >= 20
    rows = read_jsonl(BEHAVIOUR / "behaviour_rows.jsonl")
    assert [(r["profile"], r["situation"]) for r in rows] == [(p.name, k) for p in profiles
                                                             for k in range(len(situations))]
    assert all(set(OBSERVABLES) <= set(r) for r in rows)
    for p in profiles:
        part = part_dir(BEHAVIOUR, p.name)
        assert (part / "DONE").is_file() and read_jsonl(part / "rows.jsonl") == [r for r in rows
                                                                                  if r["profile"] == p.name]
        traces = read_jsonl(part / "trace.jsonl")
        assert [t["trace"]["action"]["name"] for t in traces] == [r["action"] for r in rows if r["profile"] == p.name]
        assert [t["trace"]["speech"] for t in traces] == [r["speech"] for r in rows if r["profile"] == p.name]
        calls = read_jsonl(part / "llm_calls.jsonl")
        assert {c["stage"] for c in calls} == {"appraisal", "action"}
        assert {c["backend"] for c in calls} == {"local"}
    assert sum(speech_provenance(BEHAVIOUR, profiles).values()) == len(rows)

    recorded = json.loads((BEHAVIOUR / "behaviour.json").read_text(encoding="utf-8"))
    again = summarise_run(BEHAVIOUR)
    assert recorded["n_turns"] == again["n_turns"] == len(rows)
    assert json.dumps(again["traits"]) == json.dumps(recorded["traits"])  # NaN-safe
