"""schema_fill's value grammar: the strict-string patch applies to the installed llama-cpp-python, or fails loudly."""

from __future__ import annotations

import pytest

llama_grammar = pytest.importorskip("llama_cpp.llama_grammar")

from robochar.llm import schema_fill  # noqa: E402

STRING_SCHEMAS = [
    {"type": "string"},
    {"type": "string", "maxLength": 12},
    {"type": "array", "items": {"type": "string"}, "maxItems": 3},
    {"$ref": "#/$defs/Inner"},
]
DEFS = {"Inner": {"type": "object", "properties": {"say": {"type": "string"}}, "required": ["say"]}}


def test_the_installed_version_writes_the_rule_that_is_patched():
    assert llama_grammar.PRIMITIVE_RULES["char"].content == schema_fill.UPSTREAM_CHAR[len("char ::= "):]


@pytest.mark.parametrize("sub", STRING_SCHEMAS)
def test_strings_are_strict_in_the_installed_version(sub):
    text = schema_fill.value_gbnf(sub, DEFS if "$ref" in sub else {})
    assert schema_fill.STRICT_CHAR in text.splitlines()
    assert schema_fill.UPSTREAM_CHAR not in text
    assert text.splitlines()[-1] == 'root ::= " "? fill-value'


@pytest.mark.parametrize("sub", [{"type": "integer"}, {"type": "boolean"}, {"enum": ["low", "high"]}])
def test_a_grammar_without_strings_needs_no_patch(sub):
    text = schema_fill.value_gbnf(sub, {})
    assert "char ::=" not in text and "fill-value ::=" in text


def test_the_grammar_object_is_cached_per_schema():
    a = schema_fill._value_grammar({"type": "string", "maxLength": 7}, {})
    assert schema_fill._value_grammar({"maxLength": 7, "type": "string"}, {}) is a


@pytest.mark.parametrize(("rewrite", "what"), [
    (lambda line: line.replace("[^\"\\\\]", "[^\"\\\\\\x00-\\x1F]") if line.startswith("char ::=") else line,
     "string character rule"),                                   # upstream rewrote the rule
    (lambda line: line.replace("char", "str-char"), "permissive"),  # upstream renamed it
])
def test_a_changed_upstream_rule_raises_instead_of_passing_silently(monkeypatch, rewrite, what):
    real = llama_grammar.json_schema_to_gbnf
    monkeypatch.setattr(llama_grammar, "json_schema_to_gbnf",
                        lambda schema_json: "\n".join(map(rewrite, real(schema_json).splitlines())))
    with pytest.raises(schema_fill.GrammarPatchError, match=f"(?s){what}.*update robochar.llm.schema_fill"):
        schema_fill.value_gbnf({"type": "string"}, {})
