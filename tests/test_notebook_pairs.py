"""Each paired notebook matches its jupytext script: the script is the notebook's source.

A notebook in ``notebooks/`` whose metadata pairs it with a percent script (``jupytext.formats`` =
``ipynb,py:percent``) is edited through ``notebooks/<name>.py``; ``jupytext --sync notebooks/<name>.py`` then
rewrites the notebook's cells and keeps its outputs and cell ids. These tests fail when one was changed without the
other: every cell's type, source and metadata (tags such as ``parameters``) must be equal, and so must the kernel.
"""

from __future__ import annotations

from pathlib import Path

import jupytext
import nbformat
import pytest

from robochar import PROJECT_ROOT

NOTEBOOKS = PROJECT_ROOT / "notebooks"
FORMATS = "ipynb,py:percent"
#: The notebooks whose source is a paired script (every notebook once built by a generator script).
PAIRED = ("01_personality_generation", "02_interaction", "05_talk_to_a_robot", "06_personality_fidelity",
          "07_adaptation", "08_fig_components", "09_fig_overview", "10_fig_table1", "11_fig_scenarios", "12_fig_affect", "13_fig_ablation",
          "14_fig_actions",
          "15_fig_claims")


def _formats(notebook: Path) -> str | None:
    return nbformat.read(notebook, as_version=4).metadata.get("jupytext", {}).get("formats")


def _cells(nb: nbformat.NotebookNode) -> list[tuple[str, str, dict]]:
    return [(cell.cell_type, cell.source, dict(cell.metadata)) for cell in nb.cells]


def test_the_pairs_are_exactly_the_scripts_in_notebooks():
    paired = sorted(p.stem for p in NOTEBOOKS.glob("*.ipynb") if _formats(p) is not None)
    scripts = sorted(p.stem for p in NOTEBOOKS.glob("*.py"))
    assert paired == scripts == sorted(PAIRED)
    assert all(_formats(NOTEBOOKS / f"{name}.ipynb") == FORMATS for name in PAIRED)


@pytest.mark.parametrize("name", PAIRED)
def test_notebook_cells_equal_its_script(name: str):
    notebook = nbformat.read(NOTEBOOKS / f"{name}.ipynb", as_version=4)
    script = jupytext.read(NOTEBOOKS / f"{name}.py")
    assert script.metadata["jupytext"]["formats"] == FORMATS
    assert script.metadata["kernelspec"] == notebook.metadata["kernelspec"]
    expected, actual = _cells(script), _cells(notebook)
    for index, (want, got) in enumerate(zip(expected, actual)):
        assert got == want, (f"notebooks/{name}.ipynb cell {index} differs from notebooks/{name}.py; edit the script "
                             f"and run `jupytext --sync notebooks/{name}.py`")
    assert len(actual) == len(expected), f"notebooks/{name}.ipynb and its script have different numbers of cells"


def test_a_changed_script_is_caught():
    """The comparison sees a one-character edit and a lost tag (it does not compare a notebook with itself)."""
    script = (NOTEBOOKS / "12_fig_affect.py").read_text(encoding="utf-8")
    notebook = nbformat.read(NOTEBOOKS / "12_fig_affect.ipynb", as_version=4)
    edited = jupytext.reads(script.replace('out_dir = "figures"', 'out_dir = "figure"'), fmt="py:percent")
    untagged = jupytext.reads(script.replace('# %% tags=["parameters"]', "# %%"), fmt="py:percent")
    assert _cells(jupytext.reads(script, fmt="py:percent")) == _cells(notebook)
    assert _cells(edited) != _cells(notebook) and _cells(untagged) != _cells(notebook)
