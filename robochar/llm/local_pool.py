"""A small pool of llama.cpp contexts over one GGUF model, so that each kind of prompt keeps its prefix cached.

llama-cpp-python reuses the KV cache of the longest common token prefix between a request and the previous request
*of the same context*. With one context, the appraisal, action, reaction and reflection prompts of a turn evict each
other (their first tokens already differ), so every call evaluates its whole prompt again. The pool keeps
``n_slots`` contexts (each a ``llama_cpp.Llama``; the weights are memory-mapped once by the OS) and sends a request
to the context whose last request shares the longest text prefix with it: the appraisal prompt of turn 2 lands in
the context that holds the appraisal prompt of turn 1, and only the part after the stable prefix (system prompt,
profile, instructions) is evaluated. A request that shares less than ``min_reuse_chars`` with every context goes
to the least recently used one. Reuse does not change the output: llama.cpp computes each token's KV from the
tokens before it only (``tests/test_llm_local_cache.py`` checks identical replies cold and warm).

Per-call counters come from llama.cpp (``llama_perf_context``): prompt tokens evaluated and their time, decoded
tokens and their time; the rest of the call's wall time is sampling, the JSON-schema grammar and Python.

The process holds one pool per model file and context configuration (:func:`get_pool`), so every chat model of the
same configuration shares its contexts; :func:`loaded_models` lists the ones loaded.
"""

from __future__ import annotations

import os
import threading
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

__all__ = ["CallStats", "ContextPool", "PoolKey", "call_stats", "common_prefix_len", "default_threads", "get_pool",
           "hold_exactly", "live_threads", "loaded_models", "perf_counters", "prime_prefix"]

#: OpenMP threads that sleep instead of spinning while waiting. llama.cpp's OpenMP build spins by default, which
#: on a shared 2-core machine slowed decoding ~15x (0.8 vs 12.8 tokens/s measured); set before llama_cpp loads.
OMP_WAIT_POLICY = "PASSIVE"

#: Environment variable with the default number of llama.cpp threads (an explicit ``n_threads`` wins).
ENV_THREADS = "ROBOCHAR_LLM_THREADS"
DEFAULT_THREADS = 2


def default_threads() -> int:
    """llama.cpp threads when none are given: ``ROBOCHAR_LLM_THREADS`` if set, else 2 (this machine's cores).

    A reply does not depend on the thread count (``tests/test_llm_local_decoding.py``), so this is a speed setting:
    e.g. 1 per process when two processes share two cores.

    Raises:
        ValueError: The variable is set to something other than an integer >= 1.
    """
    raw = os.environ.get(ENV_THREADS, "").strip()
    if not raw:
        return DEFAULT_THREADS
    try:
        value = int(raw)
    except ValueError:
        value = 0
    if value < 1:
        raise ValueError(f"{ENV_THREADS} must be an integer >= 1 (llama.cpp threads), got {raw!r}")
    return value


#: Environment variable naming a file that holds the llama.cpp thread count to use from the next call on (one
#: integer). The sweep writes it when fewer runs are left than run at once, so the last runs take the cores the
#: finished ones gave back; unset: the thread count stays the one the model was loaded with.
ENV_THREADS_FILE = "ROBOCHAR_LLM_THREADS_FILE"


def live_threads(loaded: int) -> int:
    """The thread count for the next call: the integer in ``$ROBOCHAR_LLM_THREADS_FILE`` when that is set and holds
    one >= 1, else ``loaded``, the count the model was loaded with (also for a missing, empty or malformed file).
    The reply is the same at any thread count, so this is a speed setting only."""
    path = os.environ.get(ENV_THREADS_FILE, "").strip()
    if not path:
        return loaded
    try:
        value = int(Path(path).read_text(encoding="utf-8").strip())
    except (OSError, ValueError):
        return loaded
    return value if value >= 1 else loaded


@dataclass(frozen=True)
class PoolKey:
    """What identifies a pool: one model file with one context configuration.

    Attributes:
        model_path: Resolved GGUF path.
        n_ctx: Context window per context, tokens.
        n_threads: CPU threads (decode and batch).
        n_batch: Logical batch size of prompt evaluation, tokens.
        n_ubatch: Physical batch size, tokens.
        flash_attn: Use llama.cpp's flash attention.
        grammar_check_first: Check the grammar on the sampled token first and apply it to the whole vocabulary
            only when that token is rejected (:mod:`robochar.llm.grammar_sampler`); False: llama-cpp-python's
            chain, which applies the grammar to every vocabulary entry at every token.
    """

    model_path: str
    n_ctx: int
    n_threads: int
    n_batch: int = 512
    n_ubatch: int = 512
    flash_attn: bool = False
    grammar_check_first: bool = True


@dataclass
class CallStats:
    """What one local call cost, from llama.cpp's counters and the wall clock.

    Attributes:
        slot: Index of the context that served the call.
        prompt_tokens: Tokens of the rendered prompt.
        evaluated_tokens: Prompt tokens llama.cpp evaluated (the rest came from the KV cache).
        reused_tokens: ``prompt_tokens + forced_tokens - evaluated_tokens``.
        prompt_s: llama.cpp's prompt-evaluation time, seconds.
        completion_tokens: Tokens generated.
        decode_s: llama.cpp's time decoding the generated tokens, seconds.
        total_s: Wall time of the whole call, seconds.
        other_s: ``total_s - prompt_s - decode_s``: sampling, the grammar, tokenising, the chat template, Python.
        forced_tokens: Of ``completion_tokens``, those written by schema filling rather than decoded (they are
            evaluated in prompt batches and counted in ``evaluated_tokens``).
        n_threads: llama.cpp threads the call ran with (0: unknown).
    """

    slot: int
    prompt_tokens: int
    evaluated_tokens: int
    reused_tokens: int
    prompt_s: float
    completion_tokens: int
    decode_s: float
    total_s: float
    forced_tokens: int = 0
    n_threads: int = 0
    other_s: float = field(init=False)

    def __post_init__(self) -> None:
        self.other_s = max(0.0, self.total_s - self.prompt_s - self.decode_s)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def common_prefix_len(a: Sequence, b: Sequence) -> int:
    """Length of the longest common prefix of two strings (characters) or token lists."""
    n = min(len(a), len(b))
    if a[:n] == b[:n]:
        return n
    lo, hi = 0, n  # a[:lo] == b[:lo], a[:hi] != b[:hi]
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if a[:mid] == b[:mid]:
            lo = mid
        else:
            hi = mid
    return lo


def perf_counters(llama: Any) -> tuple[float, int, float, int]:
    """llama.cpp's counters of a context: (prompt ms, prompt tokens, decode ms, decoded tokens)."""
    import llama_cpp

    llama_cpp.llama_synchronize(llama.ctx)  # decoding is asynchronous; the timings are added on synchronisation
    data = llama_cpp.llama_perf_context(llama.ctx)
    return float(data.t_p_eval_ms), int(data.n_p_eval), float(data.t_eval_ms), int(data.n_eval)


@dataclass
class _Slot:
    llama: Any
    text: str = ""  # the last request of this context, as serialised messages
    tick: int = 0  # when it was last used (0: never)
    threads: int = 0  # llama.cpp threads it runs with now (0: as loaded)


class ContextPool:
    """Up to ``n_slots`` llama.cpp contexts of one model; a request goes to the one with the longest common prefix.

    Args:
        key: Model file and context configuration.
        n_slots: Contexts kept (created on first need; 1 reproduces a single shared context).
        min_reuse_chars: A shorter common prefix does not count as a match (the least recently used context is taken).
    """

    def __init__(self, key: PoolKey, n_slots: int = 4, min_reuse_chars: int = 64) -> None:
        if n_slots < 1:
            raise ValueError(f"n_slots must be >= 1, got {n_slots}")
        self.key, self.n_slots, self.min_reuse_chars = key, int(n_slots), int(min_reuse_chars)
        self.lock = threading.Lock()  # one call at a time: the CPU is the bottleneck anyway
        self.slots: list[_Slot] = []
        self._tick = 0
        self.prefix_states: dict[Path, Any] = {}  # folder -> the PrefixStateCache of this model there

    def load_context(self) -> Any:
        """A new ``llama_cpp.Llama`` with the pool's configuration (not part of the pool)."""
        os.environ.setdefault("OMP_WAIT_POLICY", OMP_WAIT_POLICY)
        from llama_cpp import Llama  # heavy import, only when a local model is first used

        from robochar.llm.grammar_sampler import FastGrammarLlama

        k = self.key
        model_class = FastGrammarLlama if k.grammar_check_first else Llama
        if not Path(k.model_path).is_file():
            raise FileNotFoundError(f"model file not found: {k.model_path}")
        return model_class(model_path=k.model_path, n_ctx=k.n_ctx, n_threads=k.n_threads, n_threads_batch=k.n_threads,
                     n_batch=k.n_batch, n_ubatch=k.n_ubatch, flash_attn=k.flash_attn, verbose=False)

    def first(self) -> Any:
        """The first context (loaded if needed): for callers that want a ``Llama`` (tokenizer, benchmarks)."""
        if not self.slots:
            self.slots.append(_Slot(self.load_context()))
        return self.slots[0].llama

    def clear(self) -> None:
        """Forget every context's KV cache (the next calls start cold); the contexts stay loaded."""
        with self.lock:
            for slot in self.slots:
                slot.llama.reset()
                slot.text, slot.tick = "", 0

    def choose(self, text: str) -> int:
        """Index of the context for a request whose serialised messages are ``text`` (creates one if needed)."""
        best, best_len = -1, -1
        for i, slot in enumerate(self.slots):
            n = common_prefix_len(slot.text, text)
            if n > best_len:
                best, best_len = i, n
        if best_len >= self.min_reuse_chars:
            return best
        if len(self.slots) < self.n_slots:
            self.slots.append(_Slot(self.load_context()))
            return len(self.slots) - 1
        return min(range(len(self.slots)), key=lambda i: self.slots[i].tick)

    @contextmanager
    def use(self, text: str) -> Iterator[tuple[int, Any]]:
        """Hold the pool's lock and the context chosen for ``text``; its perf counters are reset on entry and its
        thread count set to :func:`live_threads`.

        Args:
            text: The request's serialised messages (the prefix key).

        Yields:
            ``(slot index, llama_cpp.Llama)``.
        """
        import llama_cpp

        with self.lock:
            index = self.choose(text)
            slot = self.slots[index]
            self._tick += 1
            slot.text, slot.tick = text, self._tick
            threads = live_threads(self.key.n_threads)
            if threads != (slot.threads or self.key.n_threads):
                llama_cpp.llama_set_n_threads(slot.llama.ctx, threads, threads)
            slot.threads = threads
            llama_cpp.llama_perf_context_reset(slot.llama.ctx)
            yield index, slot.llama


_POOLS: dict[PoolKey, ContextPool] = {}
_POOLS_LOCK = threading.Lock()


def get_pool(model_path: str | Path, n_ctx: int, n_threads: int, *, n_batch: int = 512, n_ubatch: int = 512,
             flash_attn: bool = False, n_slots: int = 4, grammar_check_first: bool = True) -> ContextPool:
    """The process-wide :class:`~robochar.llm.local_pool.ContextPool` of a model and context configuration.

    Args:
        model_path: GGUF file.
        n_ctx: Context window in tokens (per context).
        n_threads: CPU threads.
        n_batch, n_ubatch: Logical and physical prompt batch sizes, tokens.
        flash_attn: llama.cpp flash attention.
        n_slots: Contexts the pool may hold (the first caller's value is kept).
        grammar_check_first: Grammar checked on the sampled token first (see ``PoolKey``).

    Returns:
        The pool (its contexts are loaded on first use).
    """
    key = PoolKey(str(Path(model_path).resolve()), int(n_ctx), int(n_threads), int(n_batch), int(n_ubatch),
                  bool(flash_attn), bool(grammar_check_first))
    with _POOLS_LOCK:
        if key not in _POOLS:
            _POOLS[key] = ContextPool(key, n_slots=n_slots)
        return _POOLS[key]


def loaded_models() -> list[tuple[str, int, int]]:
    """Keys (path, n_ctx, n_threads) of the models loaded in this process (a reload would add a key)."""
    return list(dict.fromkeys((k.model_path, k.n_ctx, k.n_threads) for k, pool in _POOLS.items() if pool.slots))


def call_stats(slot: int, llama: Any, usage: dict[str, Any] | None, total_s: float) -> CallStats:
    """The :class:`CallStats` of a call that just ran on ``llama`` (counters reset by :meth:`ContextPool.use`)."""
    t_p, n_p, t_e, n_e = perf_counters(llama)
    usage = usage or {}
    prompt = int(usage.get("prompt_tokens", n_p))
    forced = int(usage.get("forced_tokens", 0))  # structure appended by schema filling: evaluated as prompt batches
    import llama_cpp

    return CallStats(slot=slot, prompt_tokens=prompt, evaluated_tokens=n_p, reused_tokens=max(0, prompt + forced - n_p),
                     prompt_s=t_p / 1000.0, completion_tokens=int(usage.get("completion_tokens", n_e)),
                     decode_s=t_e / 1000.0, total_s=total_s, forced_tokens=forced,
                     n_threads=int(llama_cpp.llama_n_threads(llama.ctx)))


def prime_prefix(llama: Any, tokens: list[int]) -> None:
    """Leaves ``llama``'s KV cache holding exactly ``tokens[:-1]``, so the call that follows decodes the last
    prompt token on its own.

    llama.cpp's logits for a position differ in the last bits between a single-token decode and a position inside
    a batch; llama-cpp-python re-decodes the last token alone when the whole prompt is already cached, and in a
    batch otherwise. A cached and an uncached run could then sample different tokens from the same seed. Decoding
    the last prompt token alone every time makes the reply independent of what the context held before (the
    batches before it give the same values however they are split: tested in ``tests/test_llm_local_cache.py``).

    Args:
        llama: A ``llama_cpp.Llama``.
        tokens: The prompt the next completion will be given.
    """
    keep = len(tokens) - 1
    if keep <= 0:
        return
    hold_exactly(llama, tokens[:keep])


def hold_exactly(llama: Any, tokens: Sequence[int]) -> None:
    """Leave ``llama``'s KV cache holding exactly ``tokens``: the longest common prefix with what it holds is kept,
    the rest of the cache dropped, and the remaining tokens evaluated."""
    cached = [int(t) for t in llama.input_ids[: llama.n_tokens]]
    common = common_prefix_len(cached, list(tokens))
    if common < llama.n_tokens:
        if not llama._ctx.kv_cache_seq_rm(-1, common, -1):
            llama.reset()
            common = 0
        llama.n_tokens = common
    if common < len(tokens):
        llama.eval(list(tokens[common:]))
