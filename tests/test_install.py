"""The package installs: a wheel built from the checkout carries data/ and the notebooks, installs into a fresh
virtual environment outside the checkout, and runs one turn there with the scripted backend.

The fresh venv gets robochar only from the wheel (``pip install --no-deps --no-index``). Its third-party packages
come from the shared venv through one ``.pth`` line naming that venv's site-packages: a plain path line (not a site
dir), so the shared venv's editable robochar finder is not loaded and the checkout is never on the path.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

from robochar import PROJECT_ROOT

#: What a user's install must find, inside the package (robochar/...).
CARRIED = ["data/action_space.yaml", "data/expression.yaml", "data/personalities/caleb.yaml",
           "data/scenarios/exam_week.yaml", "data/memories/exam_week_seed.yaml", "data/perception/cue_lexicon.yaml",
           "notebooks/02_interaction.ipynb", "prompts/llm_repair.txt"]

TURN = r'''
import json, sys
import robochar
from robochar.character import Character, CharacterConfig
from robochar.util.clock import SimTime
from robochar.llm import StructuredLLM, make_chat_model
from robochar.percept import Percept
from robochar.personality import load_personality

appraisal = {"literal_meaning": "The exam went well.", "intended_meaning": "The exam went badly.",
             "human_emotion": "disappointed", "relevance_to_goals": "low", "relevance_to_human": "high",
             "goal_congruence": "negative", "certainty": "medium", "agency": "circumstance",
             "coping_potential": "medium", "controllability": "low", "urgency": "medium",
             "norm_compatibility": "neutral"}
action = {"thought": "I detect frustration in her flat tone.",
          "action": {"name": "slide_plate", "object": "ice_cream_bowl"}, "speech": "For emergency mood repairs."}
llm = StructuredLLM(make_chat_model("scripted", replies=[json.dumps(appraisal), json.dumps(action)]), max_repairs=0)
character = Character(load_personality("Bella"), llm, config=CharacterConfig(memory=False), seed=0)
trace = character.step(Percept("Ella", "That went so well.", "Looks concerned and speaks in a dry and flat voice.",
                               time=SimTime(2, 15.0), scene_objects=["plate", "ice_cream_bowl", "teapot", "cup"]))
print(json.dumps({"package": robochar.__file__, "data_dir": str(robochar.DATA_DIR),
                  "action": trace.action.name, "calls_ok": [c["ok"] for c in trace.llm_calls],
                  "modules": sorted({m.__file__ for m in map(sys.modules.get, list(sys.modules))
                                     if m is not None and (getattr(m, "__name__", "") or "").startswith("robochar")
                                     and getattr(m, "__file__", None)})}))
'''


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("dist")
    proc = subprocess.run([sys.executable, "-m", "build", "--wheel", "--no-isolation", "--outdir", str(out)],
                          cwd=PROJECT_ROOT, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    (found,) = out.glob("robochar-*.whl")
    return found


@pytest.mark.slow
def test_the_wheel_carries_data_notebooks_metadata_and_the_command(wheel):
    with zipfile.ZipFile(wheel) as zf:
        names = set(zf.namelist())
        meta = zf.read(next(n for n in names if n.endswith(".dist-info/METADATA"))).decode()
        entry = zf.read(next(n for n in names if n.endswith(".dist-info/entry_points.txt"))).decode()
    for rel in CARRIED:
        assert f"robochar/{rel}" in names, rel
    data_files = {p.relative_to(PROJECT_ROOT / "data").as_posix() for p in (PROJECT_ROOT / "data").rglob("*")
                  if p.is_file() and "__pycache__" not in p.parts}
    assert {f"robochar/data/{f}" for f in data_files} <= names  # all of data/, layout kept
    assert not any(n.startswith(("data/", "tests/", "notebooks/")) for n in names)  # nothing at the top level
    assert "robochar = robochar.cli:main" in entry
    assert "License-Expression: MIT" in meta
    for requirement in ("Requires-Dist: langchain-core", "Requires-Dist: chromadb", "Provides-Extra: sim",
                        "Provides-Extra: lab", "Provides-Extra: test", 'extra == "sim"'):
        assert requirement in meta, requirement


@pytest.mark.slow
def test_installed_wheel_runs_a_turn_outside_the_checkout(wheel, tmp_path):
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True, timeout=120)
    python = venv / "bin" / "python"
    site = Path(subprocess.run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                               capture_output=True, text=True, check=True).stdout.strip())
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "ROBOCHAR_DATA_DIR", "VIRTUAL_ENV")}
    install = subprocess.run([sys.executable, "-m", "pip", "--python", str(python), "install", "--no-deps",
                              "--no-index", "--force-reinstall", "--quiet", str(wheel)], env=env, cwd=tmp_path,
                             capture_output=True, text=True, timeout=300)
    assert install.returncode == 0, install.stderr[-3000:]
    assert (site / "robochar" / "data" / "action_space.yaml").is_file()
    # after the install (else pip would see the shared venv's editable robochar as already installed)
    (site / "_shared_venv.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    away = tmp_path / "elsewhere"
    away.mkdir()
    proc = subprocess.run([str(python), "-c", TURN], cwd=away, env=env, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    result = json.loads(proc.stdout.strip().splitlines()[-1])
    assert Path(result["package"]).is_relative_to(venv) and Path(result["data_dir"]) == site / "robochar" / "data"
    assert all(Path(m).is_relative_to(venv) for m in result["modules"])  # nothing from the checkout
    assert result["action"] == "slide_plate" and result["calls_ok"] == [True, True]

    command = venv / "bin" / "robochar"
    shown = subprocess.run([str(command), "--help"], cwd=away, env=env, capture_output=True, text=True, timeout=120)
    assert shown.returncode == 0 and all(word in shown.stdout for word in ("paper", "run", "figures"))
    # a user's own data folder is one setting (ROBOCHAR_DATA_DIR)
    own = away / "my_data"
    own.mkdir()
    mine = subprocess.run([str(python), "-c", "import robochar; print(robochar.DATA_DIR)"], cwd=away,
                          env={**env, "ROBOCHAR_DATA_DIR": str(own)}, capture_output=True, text=True, timeout=120)
    assert mine.returncode == 0 and Path(mine.stdout.strip()) == own.resolve()
