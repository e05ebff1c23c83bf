"""Structured replies by filling the schema: the JSON structure is written, only the values are decoded.

Under a JSON-schema grammar every token of a reply is decoded one at a time, including the ones the grammar leaves
no choice about: braces, the property names in their fixed order, quotes, colons and commas. On SmolLM2-135M about
half of an appraisal reply is such structure (measured on the recorded sweep: 152 tokens per reply, 77 in values).
Filling the schema instead appends the structure as prompt tokens, evaluated in one batch with the next value's
context, and decodes only each property's value under a grammar of that property's sub-schema (the technique of
guidance and SGLang's "jump-forward" decoding). The result is a JSON object with every property of the schema in
the schema's order, each value valid for its sub-schema; it is validated like any other reply.

A string enum (a ``Literal``: the appraisal's levels, the person's emotion) goes one step further: its opening
quote is written, a token is sampled under a grammar of the values still open, and as soon as one value is left its
rest and the closing quote are written too (``"circumstance"`` costs one sampled token instead of six and an end
token; ``very_negative`` / ``very_positive`` need two). After the opening quote, each sampled token is drawn from
the same distribution as under the value's own grammar, so what changes is how many tokens are decoded
(``jump_enums``).

Only top-level objects with ``properties`` are filled; any other schema returns ``None`` and the caller decodes
the whole reply under one grammar. Optional properties are always written (an array may be ``[]``).
"""

from __future__ import annotations

import json
import random
from dataclasses import dataclass, field
from typing import Any

from robochar.llm.budget import BudgetConfig, UnboundedSchemaError, schema_token_budget
from robochar.llm.local_pool import prime_prefix

__all__ = ["FillResult", "chat_prompt_tokens", "fill_schema", "fillable"]

_VALUE_TOKEN_CAP = 256  # tokens of one value when its sub-schema has no bound


@dataclass
class FillResult:
    """A filled reply and what it cost.

    Attributes:
        text: The JSON reply.
        prompt_tokens: Tokens of the chat prompt (without the structure appended).
        decoded_tokens: Tokens sampled for values (each is one decode step).
        forced_tokens: Structure tokens appended without sampling.
        finish_reason: ``"stop"``, or ``"length"`` when a value ran out of budget (the reply is then incomplete).
        values: Number of values decoded.
        reply_tokens: The reply's tokens as they were evaluated (structure and sampled values, then the closing
            brace), or ``[]`` when they do not spell ``text`` exactly.
    """

    text: str
    prompt_tokens: int
    decoded_tokens: int = 0
    forced_tokens: int = 0
    finish_reason: str = "stop"
    values: int = 0
    reply_tokens: list[int] = field(default_factory=list)


def fillable(schema: dict[str, Any] | None) -> bool:
    """Whether ``schema`` is an object with named properties (what :func:`fill_schema` fills)."""
    return bool(schema) and schema.get("type") == "object" and isinstance(schema.get("properties"), dict) \
        and bool(schema["properties"]) and "anyOf" not in schema and "oneOf" not in schema


_GRAMMAR_CACHE: dict[str, Any] = {}
#: llama-cpp-python's rule for one character of a JSON string (``PRIMITIVE_RULES["char"]`` of its
#: ``llama_grammar``): any character but ``"`` and ``\``, so raw control characters too, which JSON forbids.
UPSTREAM_CHAR = (r'''char ::= [^"\\] | "\\" (["\\/bfnrt] | '''
                 r'''"u" [0-9a-fA-F] [0-9a-fA-F] [0-9a-fA-F] [0-9a-fA-F])''')
#: What :func:`value_gbnf` puts in its place: the same rule without control characters and DEL.
STRICT_CHAR = (r'''char ::= [^"\\\x7F\x00-\x1F] | "\\" (["\\/bfnrt] | '''
               r'''"u" [0-9a-fA-F] [0-9a-fA-F] [0-9a-fA-F] [0-9a-fA-F])''')
_PERMISSIVE_CLASS = r'[^"\\]'  # the upstream character class; left anywhere in a grammar, strings are not strict


class GrammarPatchError(RuntimeError):
    """llama-cpp-python's JSON grammar no longer has the rule :func:`value_gbnf` makes strict."""


def value_gbnf(sub: dict[str, Any], defs: dict[str, Any]) -> str:
    """GBNF text of one JSON value of ``sub`` with an optional leading space (so the model may emit ``Ġ"``).

    Made by llama-cpp-python's ``json_schema_to_gbnf``, whose ``root`` becomes ``fill-value``, with its string
    character rule (:data:`UPSTREAM_CHAR`) replaced by :data:`STRICT_CHAR`.

    Args:
        sub: The value's JSON schema.
        defs: The whole schema's ``$defs`` (for ``$ref``), or empty.

    Returns:
        The grammar's text.

    Raises:
        ValueError: The grammar has no single root rule.
        GrammarPatchError: The grammar's ``char`` rule is not :data:`UPSTREAM_CHAR` (llama-cpp-python changed it),
            or the permissive character class is still in the grammar after the patch; the patch must be redone
            for the installed version rather than silently not applied.
    """
    from llama_cpp.llama_grammar import json_schema_to_gbnf

    schema = dict(sub)
    if defs:
        schema["$defs"] = defs
    lines = json_schema_to_gbnf(json.dumps(schema)).splitlines()
    roots = [i for i, line in enumerate(lines) if line.startswith("root ::=")]
    if len(roots) != 1:
        raise ValueError("the schema's grammar has no single root rule")
    lines[roots[0]] = "fill-value ::=" + lines[roots[0]][len("root ::="):]
    # JSON forbids raw control characters in strings; llama-cpp-python's bounded-string rule lets them through
    for i, line in enumerate(lines):
        if line.split("::=")[0].strip() == "char":
            if line != UPSTREAM_CHAR:
                raise GrammarPatchError(f"llama-cpp-python {_llama_cpp_version()} writes the JSON string character "
                                        f"rule as {line!r}, not {UPSTREAM_CHAR!r}: update robochar.llm.schema_fill's "
                                        f"patch (STRICT_CHAR) for this version")
            lines[i] = STRICT_CHAR
    if any(_PERMISSIVE_CLASS in line for line in lines):
        raise GrammarPatchError(f"llama-cpp-python {_llama_cpp_version()} puts the permissive string character class "
                                f"{_PERMISSIVE_CLASS} outside a 'char' rule: update robochar.llm.schema_fill's patch "
                                f"(STRICT_CHAR) for this version")
    lines.append('root ::= " "? fill-value')
    return "\n".join(lines)


def _llama_cpp_version() -> str:
    import llama_cpp

    return getattr(llama_cpp, "__version__", "(unknown version)")


def _value_grammar(sub: dict[str, Any], defs: dict[str, Any]) -> Any:
    """The ``LlamaGrammar`` of :func:`value_gbnf` (cached by schema)."""
    from llama_cpp import LlamaGrammar

    key = json.dumps(dict(sub, **({"$defs": defs} if defs else {})), sort_keys=True)
    if key not in _GRAMMAR_CACHE:
        _GRAMMAR_CACHE[key] = LlamaGrammar.from_string(value_gbnf(sub, defs), verbose=False)
    return _GRAMMAR_CACHE[key]


def _enum_literals(sub: dict[str, Any], defs: dict[str, Any]) -> list[str] | None:
    """The JSON texts of a string enum's values (``["\"low\"", ...]``), or ``None`` for any other sub-schema."""
    ref = sub.get("$ref")
    if isinstance(ref, str) and ref.startswith("#/$defs/"):
        sub = defs.get(ref.split("/")[-1], {})
    values = sub.get("enum") if "enum" in sub else ([sub["const"]] if "const" in sub else None)
    if not values or not all(isinstance(v, str) for v in values) or set(sub) - {"enum", "const", "type", "title",
                                                                                   "description"}:
        return None
    return [json.dumps(v) for v in values]


def _choice_grammar(suffixes: list[str]) -> Any:
    """A grammar matching exactly one of ``suffixes`` (the rest of each enum value still open)."""
    from llama_cpp import LlamaGrammar

    key = "choice\x00" + "\x00".join(suffixes)
    if key not in _GRAMMAR_CACHE:
        literals = " | ".join('"' + x.replace("\\", "\\\\").replace('"', '\\"') + '"' for x in suffixes)
        _GRAMMAR_CACHE[key] = LlamaGrammar.from_string(f"root ::= {literals}", verbose=False)
    return _GRAMMAR_CACHE[key]


def _sample_token(llama: Any, tokens: list[int], grammar: Any, sampling: dict[str, Any]) -> int:
    """One token after ``tokens`` under ``grammar``, drawn as ``create_completion`` draws it (same seed handling,
    same sampler settings), without evaluating it (it is evaluated with whatever is appended next)."""
    prime_prefix(llama, tokens)
    seed = sampling.get("seed")
    llama.set_seed(seed if seed is not None else random.Random(llama._seed).randint(0, 2**32))
    for token in llama.generate(tokens, temp=sampling.get("temperature", 0.8), top_p=sampling.get("top_p", 0.95),
                                repeat_penalty=sampling.get("repeat_penalty", 1.0), grammar=grammar):
        return int(token)
    raise RuntimeError("the model generated no token")


def _value_budget(sub: dict[str, Any], defs: dict[str, Any], budget: BudgetConfig) -> int:
    schema = dict(sub)
    if defs:
        schema["$defs"] = defs
    try:
        return schema_token_budget(schema, budget)
    except UnboundedSchemaError:
        return _VALUE_TOKEN_CAP


def fill_schema(llama: Any, prompt_tokens: list[int], schema: dict[str, Any], sampling: dict[str, Any],
                budget: BudgetConfig = BudgetConfig(), jump_enums: bool = True) -> FillResult | None:
    """Writes a reply to ``schema`` after ``prompt_tokens``, decoding only the property values.

    Args:
        llama: A ``llama_cpp.Llama`` (its KV cache keeps the prefix between values).
        prompt_tokens: The rendered chat prompt, tokenised (with the generation prompt).
        schema: The reply's JSON schema; see :func:`fillable`.
        sampling: ``temperature``, ``top_p``, ``repeat_penalty``, ``seed`` as for ``create_completion``.
        budget: Sizes each value's ``max_tokens`` from its sub-schema.
        jump_enums: A string enum's value is sampled only until one value is left, and the rest is written
            (jump-forward); False: it is decoded under its grammar like any other value.

    Returns:
        The filled reply, or ``None`` when ``schema`` is not fillable.
    """
    if not fillable(schema):
        return None
    defs = schema.get("$defs") or schema.get("definitions") or {}
    tokens = list(prompt_tokens)
    result = FillResult(text="", prompt_tokens=len(prompt_tokens))
    pieces: list[str] = []

    def force(text: str) -> None:
        new = llama.tokenize(text.encode("utf-8"), add_bos=False, special=False)
        tokens.extend(new)
        result.forced_tokens += len(new)
        pieces.append(text)

    for index, (name, sub) in enumerate(schema["properties"].items()):
        force(("{" if index == 0 else ", ") + json.dumps(name) + ":")
        literals = _enum_literals(sub, defs) if jump_enums else None
        if literals is not None:
            tokens = _fill_choice(llama, tokens, literals, sampling, result, pieces, force)
            result.values += 1
            continue
        start = len(tokens)
        prime_prefix(llama, tokens)
        out = llama.create_completion(prompt=tokens, grammar=_value_grammar(sub, defs),
                                      max_tokens=_value_budget(sub, defs, budget), stop=[], **sampling)
        choice = out["choices"][0]
        value = choice["text"]
        pieces.append(value)
        result.values += 1
        result.decoded_tokens += int(out["usage"]["completion_tokens"])
        evaluated = list(llama._input_ids[: llama.n_tokens])
        if evaluated[:start] == tokens and llama.detokenize(evaluated[start:]).decode("utf-8", "replace") == value:
            tokens = evaluated  # the value's sampled tokens, as they sit in the KV cache
        else:
            tokens.extend(llama.tokenize(value.encode("utf-8"), add_bos=False, special=False))
        if choice.get("finish_reason") == "length":
            result.finish_reason = "length"
            break
    if result.finish_reason == "stop":
        pieces.append("}")
    result.text = "".join(pieces)
    reply = tokens[len(prompt_tokens):]
    if result.finish_reason == "stop":
        reply = reply + llama.tokenize(b"}", add_bos=False, special=False)
    if llama.detokenize(reply).decode("utf-8", "replace") == result.text:
        result.reply_tokens = reply
    return result


def _fill_choice(llama: Any, tokens: list[int], literals: list[str], sampling: dict[str, Any], result: FillResult,
                 pieces: list[str], force: Any) -> list[int]:
    """Writes one of ``literals`` (JSON strings): the opening quote is forced, tokens are sampled under a grammar of
    the values still open until only one is left, and its rest is forced (jump-forward decoding of an enum)."""
    if len(literals) == 1:
        force(" " + literals[0])
        return tokens
    force(' "')
    written = '"'
    while True:
        open_values = [x for x in literals if x.startswith(written)]
        if written in open_values:
            return tokens
        if len(open_values) == 1:
            force(open_values[0][len(written):])
            return tokens
        token = _sample_token(llama, tokens, _choice_grammar([x[len(written):] for x in open_values]), sampling)
        text = llama.detokenize([token], prev_tokens=tokens).decode("utf-8", "replace")
        tokens.append(token)
        pieces.append(text)
        result.decoded_tokens += 1
        written += text


def chat_prompt_tokens(llama: Any, messages: list[dict[str, str]],
                       sampled: dict[str, list[int]] | None = None) -> list[int]:
    """The model's chat template applied to ``messages`` (with the generation prompt), tokenised as
    ``create_chat_completion`` does.

    Args:
        llama: The model.
        messages: ``{"role", "content"}`` dicts.
        sampled: Reply text -> the tokens the model sampled for it (:attr:`FillResult.reply_tokens`). An assistant
            message with such a text is given back as those tokens instead of the text re-tokenised, so a
            conversation continued after the model's own reply matches the KV cache token for token (the text
            around it is split at the chat template's special tokens, a clean token boundary)."""
    from llama_cpp.llama_chat_format import Jinja2ChatFormatter

    formatter = getattr(llama, "_robochar_formatter", None)
    if formatter is None:
        template = llama.metadata.get("tokenizer.chat_template")
        if not template:
            raise ValueError(f"{llama.model_path}: the GGUF has no chat template")
        eos, bos = llama.token_eos(), llama.token_bos()
        formatter = Jinja2ChatFormatter(template=template, eos_token=llama._model.token_get_text(eos) if eos >= 0
                                        else "", bos_token=llama._model.token_get_text(bos) if bos >= 0 else "",
                                        stop_token_ids=[eos])
        llama._robochar_formatter = formatter
    result = formatter(messages=messages)
    text, add_bos = result.prompt, not result.added_special
    spans: list[tuple[int, int, list[int]]] = []
    position = 0
    for message in messages if sampled else []:
        ids = sampled.get(message["content"]) if message["role"] == "assistant" else None
        at = text.find(message["content"], position) if ids else -1
        if at >= 0:
            spans.append((at, at + len(message["content"]), ids))
            position = at + len(message["content"])
    if not spans:
        return llama.tokenize(text.encode("utf-8"), add_bos=add_bos, special=True)
    tokens: list[int] = []
    position = 0
    for start, end, ids in spans:
        tokens += llama.tokenize(text[position:start].encode("utf-8"), add_bos=add_bos and not tokens, special=True)
        tokens += ids
        position = end
    return tokens + llama.tokenize(text[position:].encode("utf-8"), add_bos=False, special=True)
