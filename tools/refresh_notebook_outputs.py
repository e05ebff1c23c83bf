"""Re-execute the notebooks whose outputs are committed, on the recorded sweep, and store those outputs in place.

``python tools/refresh_notebook_outputs.py`` (or ``make notebook-outputs``) runs, with the ``robochar`` kernel and the
project root as working directory:

* the figure notebooks (``notebooks/08_fig_components.ipynb``, ``notebooks/09_fig_overview.ipynb``,
  ``notebooks/1x_fig_*.ipynb``) on ``data/recorded``
  (their figures go to a temporary folder, the committed ``figures/`` are left alone);
* ``notebooks/01_personality_generation.ipynb`` with ``modes=[]`` (no LLM call): only its ``NBVAL_CHECK_OUTPUT`` cell
  (Table I) keeps an output, every ``NBVAL_IGNORE_OUTPUT`` cell is left empty.

Each notebook keeps its own cells (papermill's injected-parameters cell is dropped) and gets the fresh outputs, with
volatile metadata stripped (execution times, papermill's bookkeeping), so ``pytest --nbval`` (strict, with
``tests/nbval_sanitize.cfg``) on a notebook prepared with the same parameters checks every stored number and table.
Run it after re-recording ``data/recorded`` or changing a committed-output notebook, then commit the notebooks.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import nbformat  # noqa: E402

from robochar.experiments.sweep import FIGURE_NOTEBOOKS, KERNEL  # noqa: E402

RECORDED = "data/recorded"
TABLE_NOTEBOOK = "notebooks/01_personality_generation.ipynb"
#: Output keys that change between identical runs (nbval ignores metadata; this keeps the diff clean).
VOLATILE_CELL_METADATA = ("execution", "papermill", "collapsed", "scrolled")


def committed_output_notebooks() -> tuple[str, ...]:
    """The notebooks whose outputs are committed and checked strictly by nbval."""
    return (*FIGURE_NOTEBOOKS, TABLE_NOTEBOOK)


def parameters(notebook: str, tmp: Path, runs_dir: str = RECORDED) -> dict:
    """The papermill parameters a committed-output notebook is executed with (the tests use the same)."""
    if notebook == TABLE_NOTEBOOK:
        return {"modes": [], "backend": "local", "out_dir": str(tmp / "runs"), "run_id": "table1",
                "figures_dir": str(tmp / "figures")}
    return {"runs_dir": runs_dir, "out_dir": str(tmp / "figures")}


def _marked(cell, marker: str) -> bool:
    return any(line.strip().lstrip("#").strip() == marker for line in cell.source.splitlines()
               if line.strip().startswith("#"))


def merge_outputs(original, executed) -> "nbformat.NotebookNode":
    """The original notebook's cells with the executed notebook's outputs (matched by cell id), metadata stripped."""
    fresh = {c.get("id"): c for c in executed.cells if c.cell_type == "code"}
    count = 0
    for cell in original.cells:
        if cell.cell_type != "code":
            continue
        for key in VOLATILE_CELL_METADATA:
            cell.metadata.pop(key, None)
        run = fresh.get(cell.get("id"))
        keep = run is not None and not _marked(cell, "NBVAL_IGNORE_OUTPUT")
        outputs = [o for o in run.outputs if o.get("output_type") != "error"] if keep else []
        for o in outputs:
            o.pop("execution_count", None) if o.get("output_type") == "stream" else None
            if "metadata" in o:
                o["metadata"] = {}
        cell.outputs = outputs
        if outputs or keep:
            count += 1
            cell.execution_count = count  # nbval treats a reference cell without a count as unrun
            for o in outputs:
                if o.get("output_type") == "execute_result":
                    o["execution_count"] = count
        else:
            cell.execution_count = None
    return original


def refresh(notebook: str, runs_dir: str = RECORDED, write: bool = True) -> "nbformat.NotebookNode":
    """Execute ``notebook`` (repo-relative) on ``runs_dir`` and store its outputs in place (``write``)."""
    import papermill as pm

    src = ROOT / notebook
    with tempfile.TemporaryDirectory(prefix="robochar-refresh-") as tmp:
        tmp = Path(tmp)
        out = tmp / src.name
        pm.execute_notebook(str(src), str(out), kernel_name=KERNEL, cwd=str(ROOT), progress_bar=False,
                            parameters=parameters(notebook, tmp, runs_dir))
        merged = merge_outputs(nbformat.read(src, as_version=4), nbformat.read(out, as_version=4))
    if write:
        nbformat.write(merged, src)
    return merged


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("notebooks", nargs="*", help="repo-relative notebooks (default: every committed-output one)")
    ap.add_argument("--runs-dir", default=RECORDED, help="the recorded sweep the figure notebooks read")
    args = ap.parse_args(argv)
    from tqdm.auto import tqdm

    todo = args.notebooks or list(committed_output_notebooks())
    unknown = sorted(set(todo) - set(committed_output_notebooks()))
    if unknown:
        ap.error(f"not a committed-output notebook: {unknown}; allowed: {', '.join(committed_output_notebooks())}")
    for nb in tqdm(todo, desc="notebooks", unit="nb"):
        merged = refresh(nb, args.runs_dir)
        n = sum(bool(c.get("outputs")) for c in merged.cells if c.cell_type == "code")
        tqdm.write(f"{nb}: {n} cell(s) with stored outputs")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
