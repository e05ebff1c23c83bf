"""docs/ARCHITECTURE.md "Where to make a change": each row's file or folder exists and is what its loader reads."""

from __future__ import annotations

import fnmatch
import importlib
import inspect
import re
from pathlib import Path

import pytest

from robochar import PROJECT_ROOT

DOC = PROJECT_ROOT / "docs" / "ARCHITECTURE.md"


def rows() -> list[tuple[str, str, str]]:
    text = DOC.read_text(encoding="utf-8")
    block = text[text.index("<!-- changes:begin -->"):text.index("<!-- changes:end -->")]
    out = []
    for line in block.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 3 and cells[1].startswith("`"):
            edit = re.match(r"`([^`]+)`", cells[1]).group(1)
            reader = re.match(r"`([^`]+)`", cells[2]).group(1)
            out.append((cells[0], edit, reader))
    return out


def resolve(dotted: str):
    module, _, name = dotted.rpartition(".")
    return getattr(importlib.import_module(module), name)


def test_the_table_has_its_rows():
    assert len(rows()) >= 10


@pytest.mark.parametrize("what, edit, reader", rows(), ids=[r[0] for r in rows()])
def test_each_row_names_the_file_its_loader_reads(what, edit, reader):
    value = resolve(reader)
    pattern = "<" in edit
    target = PROJECT_ROOT / (edit.split("<")[0] if pattern else edit)
    assert target.exists(), f"{what}: {edit} does not exist"
    if isinstance(value, (str, Path)):
        loaded = (PROJECT_ROOT / value).resolve()
        if pattern:  # a folder of such files: the loader reads that folder (or a file in it)
            folder = target.resolve()
            read_folder = loaded.parent if loaded.suffix else loaded  # a default file of the folder, or the folder
            assert read_folder == folder, f"{what}: {reader} is {value}, not {edit}"
            assert list(folder.glob(re.sub(r"<[^>]+>", "*", Path(edit).name))), f"{what}: no {edit} in {folder}"
        else:
            assert loaded == target.resolve(), f"{what}: {reader} is {value}, not {edit}"
    elif inspect.isfunction(value):  # robochar.prompts.read: the templates beside its module
        assert Path(inspect.getfile(value)).parent.resolve() == target.resolve()
        assert value("action")  # and it reads one of them
    elif edit.endswith(".py"):  # a registry inside the module named
        assert Path(importlib.import_module(reader.rpartition(".")[0]).__file__).resolve() == target.resolve()
        assert value
    else:  # a list of files, each matching the pattern
        names = [Path(v).name for v in value]
        assert names and all((PROJECT_ROOT / v).is_file() for v in value)
        shape = Path(edit).name.replace("<nn>", "[0-9][0-9]").replace("<name>", "*")
        assert all(fnmatch.fnmatch(n, shape) for n in names), f"{what}: {names} do not match {edit}"
