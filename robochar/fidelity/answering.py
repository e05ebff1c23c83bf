"""Answering inventory items in character: the profile as the system prompt, each item a 1-5 constrained choice.

Two answerers with one interface, ``answer(profile, items, order) -> {item index: answer in [1, 5]}``:

* :class:`LocalChoiceScorer` (the local llama.cpp backend, default the embedded SmolLM2-135M): one forward pass per
  item reads the next-token probabilities of the five option digits after the chat prompt; the answer is their
  expected value (renormalised over the five digits) and the argmax is kept too. The prompt's shared prefix (system
  prompt, instructions, the option list in the given order) is evaluated once per (profile, order) and kept in the
  KV cache; each item then costs only its own ~20 tokens.
* :class:`StructuredChoiceAnswerer` (any backend, e.g. a user's OpenAI-compatible model): a constrained one-token
  reply through :class:`robochar.llm.StructuredLLM` (closed choice 1..5).

Prompts: ``robochar/prompts/fidelity_inventory_system.txt`` and ``fidelity_inventory_item.txt``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from langchain_core.messages import HumanMessage, SystemMessage
from pydantic import BaseModel

from robochar.fidelity.inventory import OPTIONS, ORDERS, Item
from robochar.prompts import render

_ITEM_SLOT = "\u0000ITEM\u0000"


def option_lines(order: str) -> str:
    """The five options as prompt lines in ``order`` ("1 = very inaccurate" ... or reversed)."""
    if order not in ORDERS:
        raise ValueError(f"order must be one of {ORDERS}, got {order!r}")
    names = OPTIONS if order == "forward" else tuple(reversed(OPTIONS))
    return "\n".join(f"{i} = {name}" for i, name in enumerate(names, start=1))


def inventory_messages(profile, order: str, statement: str) -> list:
    """System (the profile) and user (instructions, options in ``order``, the statement) messages."""
    system = render("fidelity_inventory_system", name=profile.name, profile=profile.to_prompt())
    user = render("fidelity_inventory_item", name=profile.name, options=option_lines(order), statement=statement)
    return [SystemMessage(system), HumanMessage(user)]


@dataclass
class AnswerStats:
    """Cost of the answers given so far.

    Attributes:
        items: Item answers produced.
        prefix_tokens: Tokens of shared prefixes evaluated (local scorer).
        item_tokens: Tokens evaluated per item in total (local scorer).
        seconds: Wall time spent answering.
        option_mass: Per answer, the probability mass the model put on the five digits (local scorer).
        argmax: Per (item index, order), the most probable digit (local scorer).
    """

    items: int = 0
    prefix_tokens: int = 0
    item_tokens: int = 0
    seconds: float = 0.0
    option_mass: list[float] = field(default_factory=list)
    argmax: dict = field(default_factory=dict)

    def seconds_per_item(self) -> float:
        return self.seconds / self.items if self.items else float("nan")


class LocalChoiceScorer:
    """Next-token option probabilities on a llama.cpp model (see the module docstring).

    Args:
        model_path: GGUF file (default: the embedded SmolLM2-135M-Instruct).
        n_ctx: Context window, tokens.
        n_threads: CPU threads (``None``: ``ROBOCHAR_LLM_THREADS``, else 2).
    """

    backend = "local"

    def __init__(self, model_path: str | None = None, n_ctx: int = 2048, n_threads: int | None = None) -> None:
        from llama_cpp.llama_chat_format import Jinja2ChatFormatter

        from robochar.llm.local import default_threads, embedded_model_path, get_llama

        n_threads = n_threads or default_threads()
        self.model_path = str(model_path or embedded_model_path())
        self._llama, self._lock = get_llama(self.model_path, n_ctx, n_threads)
        llama = self._llama
        template = llama.metadata.get("tokenizer.chat_template")
        if not template:
            raise ValueError(f"{self.model_path}: the GGUF file has no tokenizer.chat_template")
        text = llama._model.token_get_text  # llama-cpp-python has no public token-text accessor
        self._format = Jinja2ChatFormatter(template=template, eos_token=text(llama.token_eos()),
                                           bos_token=text(llama.token_bos()))
        self._digits = []
        for digit in "12345":
            ids = llama.tokenize(digit.encode(), add_bos=False, special=False)
            if len(ids) != 1:
                raise ValueError(f"{self.model_path}: the option {digit!r} is not one token ({ids})")
            self._digits.append(ids[0])
        self.model_name = self.model_path.rsplit("/", 1)[-1]
        self.stats = AnswerStats()

    def _split_prompt(self, profile, order: str) -> tuple[list[int], str]:
        messages = inventory_messages(profile, order, _ITEM_SLOT)
        roles = {"system": "system", "human": "user"}
        prompt = self._format(messages=[{"role": roles[m.type], "content": m.content} for m in messages]).prompt
        head, tail = prompt.split(_ITEM_SLOT)
        if not head.endswith("\n"):
            raise ValueError("fidelity_inventory_item: the statement must start a new line (clean token boundary)")
        return self._llama.tokenize(head.encode(), add_bos=False, special=True), tail

    def _expected(self) -> tuple[float, float, int]:
        """Expected option value, the five digits' share of the probability mass, and the argmax digit, read from
        the logits of the last evaluated token."""
        llama = self._llama
        logits = np.ctypeslib.as_array(llama._ctx.get_logits_ith(-1), shape=(llama.n_vocab(),)).astype(np.float64)
        full = np.exp(logits - logits.max())
        p = full[self._digits] / full[self._digits].sum()
        return float(p @ np.arange(1, 6)), float(full[self._digits].sum() / full.sum()), int(np.argmax(p)) + 1

    def answer_uncached(self, profile, item: Item, order: str) -> float:
        """The same answer as :meth:`answer` from a full, uncached evaluation of the prompt (a check of the cache)."""
        llama = self._llama
        with self._lock:
            prefix, tail = self._split_prompt(profile, order)
            suffix = llama.tokenize((item.statement() + tail).encode(), add_bos=False, special=True)
            llama.reset()
            llama.eval(prefix + suffix)
            value = self._expected()[0]
            llama.reset()
        return value

    def answer(self, profile, items: list[Item], order: str) -> dict[int, float]:
        """Expected option value (1..5) of each item under ``profile`` with the options in ``order``."""
        llama = self._llama
        start = time.perf_counter()
        out: dict[int, float] = {}
        with self._lock:
            prefix, tail = self._split_prompt(profile, order)
            llama.reset()
            llama.eval(prefix)  # the shared prefix, once; its KV cache is kept for every item
            self.stats.prefix_tokens += len(prefix)
            for item in items:
                llama.n_tokens = len(prefix)  # drop the previous item (eval removes KV cells past n_tokens)
                suffix = llama.tokenize((item.statement() + tail).encode(), add_bos=False, special=True)
                llama.eval(suffix)
                value, mass, top = self._expected()
                self.stats.option_mass.append(mass)
                out[item.index] = value
                self.stats.argmax[(profile.name, item.index, order)] = top
                self.stats.item_tokens += len(suffix)
            llama.reset()
        self.stats.items += len(items)
        self.stats.seconds += time.perf_counter() - start
        return out


class _Answer(BaseModel):
    answer: Literal[1, 2, 3, 4, 5]


class StructuredChoiceAnswerer:
    """One constrained reply per item through a :class:`robochar.llm.StructuredLLM` (any backend).

    Args:
        llm: The structured LLM; its call log records every item.
    """

    def __init__(self, llm) -> None:
        self.llm = llm
        self.backend = llm.backend
        self.model_name = llm.model
        self.stats = AnswerStats()

    def answer(self, profile, items: list[Item], order: str) -> dict[int, float]:
        """The chosen option (1..5) of each item under ``profile`` with the options in ``order``."""
        start = time.perf_counter()
        out = {}
        for item in items:
            reply = self.llm.call("fidelity_inventory", _Answer, inventory_messages(profile, order, item.statement()))
            out[item.index] = float(reply.answer)
        self.stats.items += len(items)
        self.stats.seconds += time.perf_counter() - start
        return out
