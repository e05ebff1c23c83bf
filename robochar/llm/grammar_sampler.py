"""Grammar-constrained sampling that checks the grammar on the sampled token first, as llama.cpp's own tools do.

llama-cpp-python (0.3.x) puts the JSON-schema grammar into its sampler chain *before* top-k, so at every decoded
token the grammar is evaluated against all ~49k vocabulary entries (on SmolLM2-135M: 3-5 s of a 15 s call, measured
by ``benchmarks/turn.py``). llama.cpp's ``common_sampler_sample`` (used by ``llama-cli`` and ``llama-server``) does
it the other way: the chain without the grammar picks a token, the grammar checks only that token, and only when it
is rejected is the grammar applied to the whole vocabulary and the chain run again on what is left. The result is
always a token the grammar accepts; what changes is the distribution it is drawn from, exactly as in llama.cpp's
server (the first pass draws from the unconstrained top-k). Runs stay deterministic: same seed, same tokens.

:class:`FastGrammarLlama` is a ``llama_cpp.Llama`` whose sampler does this; everything else is unchanged.
"""

from __future__ import annotations

import ctypes
import math
from typing import Any

import numpy as np

import llama_cpp
from llama_cpp import Llama
from llama_cpp import _internals as internals

# llama_token_data is {int32 id; float logit; float p}, 12 bytes, no padding
_TOKEN_DATA = np.dtype([("id", np.int32), ("logit", np.float32), ("p", np.float32)])
assert _TOKEN_DATA.itemsize == ctypes.sizeof(llama_cpp.llama_token_data)


class GrammarCheckSampler:
    """A sampler chain plus a grammar, applied chain-first with a grammar check of the chosen token.

    Args:
        chain: The ``LlamaSampler`` chain without the grammar (penalties ... dist/greedy).
        model: The ``LlamaModel`` (its vocabulary tokenises the grammar's terminals).
        grammar: The ``LlamaGrammar`` the reply must match.
        n_vocab: Vocabulary size of the model.
        stats: Counters ``first_pass`` (tokens the grammar accepted as sampled) and ``resampled`` (tokens that
            needed the grammar over the whole vocabulary), incremented in place.
    """

    def __init__(self, chain: internals.LlamaSampler, model: Any, grammar: Any, n_vocab: int,
                 stats: dict[str, int] | None = None):
        self.chain = chain
        self.grammar = llama_cpp.llama_sampler_init_grammar(
            model.vocab, grammar._grammar.encode("utf-8"), grammar._root.encode("utf-8"))
        if not self.grammar:
            raise ValueError("llama.cpp could not parse the grammar made from the response schema")
        self.n_vocab = int(n_vocab)
        self._buffer = np.zeros(self.n_vocab, dtype=_TOKEN_DATA)  # shape (n_vocab,)
        self._ids = np.arange(self.n_vocab, dtype=np.int32)
        self._one = (llama_cpp.llama_token_data * 1)()
        self.stats = stats if stats is not None else {}
        self.stats.setdefault("first_pass", 0)
        self.stats.setdefault("resampled", 0)

    def _candidates(self, ctx: Any, idx: int) -> llama_cpp.llama_token_data_array:
        logits_ptr = llama_cpp.llama_get_logits_ith(ctx.ctx, idx)
        logits = np.ctypeslib.as_array(logits_ptr, shape=(self.n_vocab,))  # float32, shape (n_vocab,)
        self._buffer["id"] = self._ids
        self._buffer["logit"] = logits
        self._buffer["p"] = 0.0
        data = self._buffer.ctypes.data_as(ctypes.POINTER(llama_cpp.llama_token_data))
        return llama_cpp.llama_token_data_array(data=data, size=self.n_vocab, selected=-1, sorted=False)

    def _selected(self, array: llama_cpp.llama_token_data_array) -> int:
        if array.selected < 0 or array.selected >= array.size:
            raise RuntimeError("the sampler chain selected no token")
        return int(array.data[array.selected].id)

    def _grammar_accepts(self, token: int) -> bool:
        self._one[0].id, self._one[0].logit, self._one[0].p = token, 1.0, 0.0
        single = llama_cpp.llama_token_data_array(data=self._one, size=1, selected=-1, sorted=False)
        llama_cpp.llama_sampler_apply(self.grammar, ctypes.byref(single))
        return not math.isinf(self._one[0].logit)

    def sample(self, ctx: Any, idx: int) -> int:
        """Samples the next token from the logits at ``idx`` (negative: from the end), grammar-valid.

        Args:
            ctx: The ``LlamaContext``.
            idx: Index of the logits row, as for ``llama_sampler_sample``.

        Returns:
            The token id, already accepted by the chain and the grammar.
        """
        array = self._candidates(ctx, idx)
        llama_cpp.llama_sampler_apply(self.chain.sampler, ctypes.byref(array))
        token = self._selected(array)
        if self._grammar_accepts(token):
            self.stats["first_pass"] += 1
        else:
            self.stats["resampled"] += 1
            array = self._candidates(ctx, idx)
            llama_cpp.llama_sampler_apply(self.grammar, ctypes.byref(array))
            llama_cpp.llama_sampler_apply(self.chain.sampler, ctypes.byref(array))
            token = self._selected(array)
        llama_cpp.llama_sampler_accept(self.grammar, token)
        llama_cpp.llama_sampler_accept(self.chain.sampler, token)
        return token

    def close(self) -> None:
        """Frees the grammar sampler and the chain."""
        if self.grammar:
            llama_cpp.llama_sampler_free(self.grammar)
            self.grammar = None
        self.chain.close()

    def __del__(self) -> None:
        try:
            self.close()
        except Exception:  # noqa: BLE001  (interpreter shutdown)
            pass


class FastGrammarLlama(Llama):
    """``llama_cpp.Llama`` whose grammar is checked on the sampled token first (see the module docstring).

    ``grammar_stats`` counts, over the life of the object, the tokens accepted at the first pass and those that
    needed the full-vocabulary grammar pass.
    """

    grammar_stats: dict[str, int]

    def _init_sampler(self, *args: Any, grammar: Any = None, **kwargs: Any) -> Any:
        chain = super()._init_sampler(*args, grammar=None, **kwargs)
        if grammar is None:
            return chain
        if not hasattr(self, "grammar_stats"):
            self.grammar_stats = {"first_pass": 0, "resampled": 0}
        return GrammarCheckSampler(chain, self._model, grammar, self._n_vocab, self.grammar_stats)
