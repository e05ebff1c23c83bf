"""robochar.util.yamlio reads YAML through libyaml: the same documents as PyYAML's pure-Python safe loader."""

from __future__ import annotations

import pytest
import yaml

from robochar import PROJECT_ROOT
from robochar.util import yamlio

YAML_FILES = sorted(p for folder in ("data", "robochar") for pattern in ("*.yaml", "*.yml")
                    for p in (PROJECT_ROOT / folder).rglob(pattern))


def test_libyaml_is_used_when_pyyaml_has_it():
    assert yamlio.SafeLoader is (yaml.CSafeLoader if yaml.__with_libyaml__ else yaml.SafeLoader)


@pytest.mark.parametrize("path", YAML_FILES, ids=lambda p: str(p.relative_to(PROJECT_ROOT)))
def test_every_project_yaml_file_reads_the_same_with_both_loaders(path):
    text = path.read_text(encoding="utf-8")
    assert yamlio.safe_load(text) == yaml.safe_load(text)


def test_the_yaml_files_are_found():
    names = {p.name for p in YAML_FILES}
    assert {"exam_week.yaml", "action_space.yaml"} <= names


def test_malformed_yaml_raises_a_yaml_error_with_its_line():
    with pytest.raises(yaml.YAMLError) as info:
        yamlio.safe_load("a: 1\nb: [2, 3\nc: 4\n")
    assert info.value.problem_mark is not None and info.value.problem_mark.line >= 1


def test_the_safe_loader_builds_no_python_objects():
    with pytest.raises(yaml.YAMLError):
        yamlio.safe_load("!!python/object/apply:os.system ['true']")
