"""nbval on the figure notebooks, pointed at the recorded embedded-model sweep in data/recorded.

The notebooks are parameterized with papermill (prepare only), then executed and checked by nbval; the figures
they write must name exactly the recorded runs, like the committed figures/manifest.json does.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import papermill as pm
import pytest

from robochar import PROJECT_ROOT
from robochar.experiments.sweep import FIGURE_NOTEBOOKS, KERNEL

RECORDED = PROJECT_ROOT / "data" / "recorded"
COMMITTED_MANIFEST = PROJECT_ROOT / "figures" / "manifest.json"


@pytest.mark.notebook
@pytest.mark.skipif(not any(RECORDED.glob("*/metrics.json")), reason="no recorded sweep in data/recorded")
def test_figure_notebooks_pass_nbval_on_the_recorded_sweep(tmp_path):
    out = tmp_path / "figures"
    prepared = []
    for nb in FIGURE_NOTEBOOKS:
        target = tmp_path / Path(nb).name
        pm.execute_notebook(str(PROJECT_ROOT / nb), str(target), kernel_name=KERNEL, prepare_only=True,
                            parameters={"runs_dir": str(RECORDED), "out_dir": str(out)})
        prepared.append(str(target))
    result = subprocess.run(
        [sys.executable, "-m", "pytest", "--nbval-lax", "--nbval-kernel-name", KERNEL, "-p", "no:cacheprovider",
         "-q", *prepared], cwd=PROJECT_ROOT, capture_output=True, text=True, timeout=900)
    assert result.returncode == 0, result.stdout[-4000:] + result.stderr[-2000:]

    manifest = json.loads((out / "manifest.json").read_text())
    committed = json.loads(COMMITTED_MANIFEST.read_text())
    recorded_ids = sorted(p.parent.name for p in RECORDED.glob("*/metrics.json"))
    for name, entry in manifest.items():
        for f in entry["files"]:
            assert (out / f).stat().st_size > 5000, f
        assert sorted(r["run_id"] for r in entry["runs"]) == sorted(
            r["run_id"] for r in committed[name]["runs"]), name
    assert sorted({r["run_id"] for e in manifest.values() for r in e["runs"]}) == recorded_ids
    assert set(manifest) == set(committed)
