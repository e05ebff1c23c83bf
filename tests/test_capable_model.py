"""A capable model end to end without one (issue 37): an OpenAI-compatible server process on 127.0.0.1
(``tests/capable_llm_server.py``) answers the pipeline's requests with fitting replies written for the four
exam-week scenarios. With ``lead="llm"`` (the default for a server backend) every action the scene allows is offered,
the model's action and speech reach the trace unchanged with provenance ``llm``, and the judge credits them in the
LLM-written share."""

from __future__ import annotations

import subprocess
import sys
import time
from contextlib import contextmanager
from pathlib import Path

import pytest
from capable_llm_server import SCENES
from servers import requests_seen, stop

from robochar.experiments import RunConfig, load_run, run_experiment

HERE = Path(__file__).resolve().parent


@contextmanager
def capable_server(work: Path):
    port_file = work / "capable.port"
    proc = subprocess.Popen([sys.executable, str(HERE / "capable_llm_server.py"), str(port_file)])
    try:
        deadline = time.monotonic() + 30
        while not (port_file.is_file() and port_file.read_text().strip()):
            if proc.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError("capable server did not start")
            time.sleep(0.05)
        yield f"http://127.0.0.1:{port_file.read_text().strip()}/v1", port_file.with_name(port_file.name + ".requests")
    finally:
        stop(proc)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    work = tmp_path_factory.mktemp("capable")
    with capable_server(work) as (url, log):
        import os

        os.environ.setdefault("OPENAI_API_KEY", "none")
        cfg = RunConfig(robot="caleb", backend="openai", model="capable", base_url=url, arm=False,
                        runs_dir=str(work), judge_embeddings=False)
        folder = run_experiment(cfg)
        return load_run(folder), requests_seen(log)


def test_the_capable_models_replies_reach_the_trace_unchanged(run):
    data, requests = run
    rows = {r["scenario_id"]: r for r in data["trace"]}
    assert set(rows) == set(SCENES) and requests
    for sid, (_, _, action, _, speech) in SCENES.items():
        step = rows[sid]["step"]
        assert step["lead"] == "llm"
        assert step["speech"] == speech and step["provenance"]["speech"] == "llm", (sid, step["notes"])
        assert step["action"]["name"] == action["name"]
        assert step["action"]["args"] == {k: v for k, v in action.items() if k != "name"}
        assert step["provenance"]["action"] in ("llm", "first_offer")
        # every action the scene allows was offered, not grounding's one
        assert len(step["action_candidates"]) >= 10
        assert not any(n.startswith("grounding:") for n in step["notes"]), step["notes"]


def test_the_judge_credits_the_capable_models_answers_in_the_llm_written_share(run):
    data, _ = run
    metrics = data["metrics"]["scenarios"]
    for sid in SCENES:
        written = metrics[sid]["llm_written"]
        assert written is not None and written["action_fit"] > 0, (sid, written)
        assert written["score"] > 0
        assert metrics[sid]["provenance"]["speech"] == "llm"
