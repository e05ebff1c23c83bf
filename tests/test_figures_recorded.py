"""Strict nbval on the notebooks with committed outputs, on the recorded embedded-model sweep in data/recorded.

The committed outputs (figure notebooks on data/recorded, notebook 01's Table I) are made by
``tools/refresh_notebook_outputs.py``; here each notebook is prepared with the same parameters (papermill, prepare
only), executed and compared by nbval without ``--nbval-lax``, volatile values sanitized by ``tests/nbval_sanitize.cfg``.
A changed number in a recorded run must make the comparison fail; the figures written must name exactly the
recorded runs, like the committed figures/manifest.json does.
"""

from __future__ import annotations

import importlib.util
import json
import re
import shutil
import subprocess
import sys
import zlib
from pathlib import Path

import nbformat
import papermill as pm
import pytest

from robochar import PROJECT_ROOT
from robochar.experiments.sweep import FIGURE_NOTEBOOKS, KERNEL

RECORDED = PROJECT_ROOT / "data" / "recorded"
COMMITTED_MANIFEST = PROJECT_ROOT / "figures" / "manifest.json"
SANITIZE = PROJECT_ROOT / "tests" / "nbval_sanitize.cfg"
_spec = importlib.util.spec_from_file_location("refresh_notebook_outputs",
                                               PROJECT_ROOT / "tools" / "refresh_notebook_outputs.py")
refresh = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(refresh)
needs_recording = pytest.mark.skipif(not any(RECORDED.glob("*/metrics.json")), reason="no recorded sweep")


def prepare(notebooks, tmp_path: Path, runs_dir: str) -> list[str]:
    prepared = []
    tmp_path.mkdir(parents=True, exist_ok=True)
    for nb in notebooks:
        target = tmp_path / Path(nb).name
        pm.execute_notebook(str(PROJECT_ROOT / nb), str(target), kernel_name=KERNEL, prepare_only=True,
                            parameters=refresh.parameters(nb, tmp_path, runs_dir))
        prepared.append(str(target))
    return prepared


def strict_nbval(paths: list[str]) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "pytest", "--nbval", "--nbval-sanitize-with", str(SANITIZE), "--nbval-kernel-name",
         KERNEL, "-p", "no:cacheprovider", "-q", *paths], cwd=PROJECT_ROOT, capture_output=True, text=True,
        timeout=900)


def test_committed_output_notebooks_store_their_outputs():
    for nb in refresh.committed_output_notebooks():
        cells = [c for c in nbformat.read(PROJECT_ROOT / nb, as_version=4).cells if c.cell_type == "code"]
        assert any(c.outputs for c in cells), f"{nb} has no stored outputs: run make notebook-outputs"
        assert all(c.execution_count for c in cells if c.outputs), nb


@pytest.mark.notebook
@needs_recording
def test_committed_outputs_pass_strict_nbval_on_the_recorded_sweep(tmp_path):
    prepared = prepare(refresh.committed_output_notebooks(), tmp_path, str(RECORDED))
    result = strict_nbval(prepared)
    assert result.returncode == 0, result.stdout[-4000:] + result.stderr[-2000:]
    assert "--nbval-lax" not in " ".join(result.args)

    out = tmp_path / "figures"
    manifest = json.loads((out / "manifest.json").read_text())
    committed = json.loads(COMMITTED_MANIFEST.read_text())
    recorded_ids = sorted(p.parent.name for p in RECORDED.glob("*/metrics.json"))
    for name, entry in manifest.items():
        for f in entry["files"]:
            assert (out / f).stat().st_size > 5000, f
        assert sorted(r["run_id"] for r in entry["runs"]) == sorted(
            r["run_id"] for r in committed[name]["runs"]), name
    assert sorted({r["run_id"] for e in manifest.values() for r in e["runs"]}) == recorded_ids
    # the recorded sweep's figures (the adaptation figures come from data/adaptation/runs: test_adaptation_recorded)
    assert set(manifest) == {k for k, e in committed.items() if e["notebook"] in refresh.committed_output_notebooks()}
    assert_same_figures(out, COMMITTED_MANIFEST.parent, manifest)


_PDF_STREAM = re.compile(rb"stream\r?\n(.*?)\r?\nendstream", re.S)
_PDF_NUMBER = re.compile(rb"-?\d+\.\d+|-?\d+")


def pdf_differences(ours: bytes, theirs: bytes, points: float = 0.01, limit: int = 5) -> list[str]:
    """Where two matplotlib PDFs draw differently: their streams (drawing commands, fonts, images) decompressed,
    equal except for numbers that differ by at most ``points`` (0.01 pt = 1/7200 inch, far below what can be seen).

    A value computed with the embedder moves by ~1e-7 between CPUs (runfolder.CROSS_MACHINE_TOLERANCE), and a
    marker drawn from it by ~5e-4 pt, which changes the compressed bytes; any visible change is still reported.
    """
    def streams(pdf: bytes) -> list[bytes]:
        out = []
        for match in _PDF_STREAM.finditer(pdf):
            try:
                out.append(zlib.decompress(match.group(1)))
            except zlib.error:
                out.append(match.group(1))
        return out or [pdf]

    a, b = streams(ours), streams(theirs)
    if len(a) != len(b):
        return [f"{len(a)} streams != {len(b)}"]
    found: list[str] = []
    for index, (x, y) in enumerate(zip(a, b)):
        if x == y:
            continue
        if _PDF_NUMBER.split(x) != _PDF_NUMBER.split(y):
            found.append(f"stream {index}: the drawing commands differ")
        else:
            moved = [(u, v) for u, v in zip(_PDF_NUMBER.findall(x), _PDF_NUMBER.findall(y))
                     if u != v and abs(float(u) - float(v)) > points]
            found += [f"stream {index}: {u.decode()} != {v.decode()}" for u, v in moved[:limit]]
        if len(found) >= limit:
            break
    return found[:limit]


def assert_same_figures(regenerated: Path, committed: Path, manifest: dict) -> None:
    """Every figure file of the manifest regenerated from the recorded runs equals the committed one: PNGs pixel by
    pixel, PDFs drawing command by drawing command (positions to 0.01 pt, see :func:`pdf_differences`), and the
    claims, metrics and quoted tables as text."""
    from matplotlib.image import imread

    compared = 0
    for name, entry in manifest.items():
        for f in entry["files"]:
            new, old = regenerated / f, committed / f
            assert old.is_file(), f"{f} is not committed: run robochar figures --runs-dir data/recorded"
            if f.endswith(".png"):
                a, b = imread(new), imread(old)
                assert a.shape == b.shape and (a == b).all(), f"{f}: pixels differ from the committed figure"
            elif f.endswith(".pdf"):
                differences = pdf_differences(new.read_bytes(), old.read_bytes())
                assert not differences, (f, differences)
            else:
                assert new.read_bytes() == old.read_bytes(), f"{f}: differs from the committed file"
            compared += 1
    for table in ("claims.md", "metrics_summary.md", "quoted.md"):
        if (regenerated / table).is_file():
            assert (regenerated / table).read_text() == (committed / table).read_text(), table
            compared += 1
    assert compared >= 2 * len(manifest)


def test_pdf_differences_ignore_float_noise_but_not_a_moved_mark():
    def pdf(commands: bytes) -> bytes:
        return b"%PDF-1.4\n1 0 obj\nstream\n" + zlib.compress(commands) + b"\nendstream\nendobj\n%%EOF\n"

    drawn = pdf(b"526.430503 68.223088 m\n529.430503 71.223088 l\nS")
    assert pdf_differences(pdf(b"526.430973 68.223088 m\n529.430973 71.223088 l\nS"), drawn) == []
    assert pdf_differences(pdf(b"526.530503 68.223088 m\n529.430503 71.223088 l\nS"), drawn) == [
        "stream 0: 526.530503 != 526.430503"]
    assert pdf_differences(pdf(b"526.430503 68.223088 m\n529.430503 71.223088 l\nf"), drawn) == [
        "stream 0: the drawing commands differ"]
    assert pdf_differences(drawn + pdf(b"0 0 m"), drawn) == ["2 streams != 1"]


@pytest.mark.notebook
@needs_recording
def test_a_changed_number_in_a_recorded_run_fails_strict_nbval(tmp_path):
    recorded = tmp_path / "recorded"
    shutil.copytree(RECORDED, recorded)
    run_dir = recorded / "exam_week-caleb-none-local-s0"
    metrics = json.loads((run_dir / "metrics.json").read_text())
    human = metrics["scenarios"]["II"]["human"]
    human["valence"] = round(float(human["valence"]) + 0.25, 6)
    (run_dir / "metrics.json").write_text(json.dumps(metrics, indent=2))
    rows = [json.loads(line) for line in (run_dir / "trace.jsonl").read_text().splitlines() if line.strip()]
    for row in rows:  # the same change where the figures re-read it: Ella's state in the trace
        if row["scenario_id"] == "II":
            row["human"]["state"]["valence"] = human["valence"]
    (run_dir / "trace.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows))
    nb = [n for n in FIGURE_NOTEBOOKS if "12_fig_affect" in n]
    untouched = strict_nbval(prepare(nb, tmp_path / "same", str(RECORDED)))
    assert untouched.returncode == 0, untouched.stdout[-3000:]
    perturbed = strict_nbval(prepare(nb, tmp_path / "changed", str(recorded)))
    assert perturbed.returncode != 0, perturbed.stdout[-3000:]
    assert " failed" in perturbed.stdout and "mismatch" in perturbed.stdout.lower(), perturbed.stdout[-3000:]
