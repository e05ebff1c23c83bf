"""The KV state of a prompt's system message, kept on disk and shared by every process on the machine.

Inside one process the context pool (:mod:`robochar.llm.local_pool`) keeps each kind of prompt's prefix in the KV
cache between calls. A new process starts cold: the first call of each kind evaluates its whole system message
again (the turn prompt's profile and instructions, ~450 tokens; the simulated person's, ~190; the reflection's).
A sweep starts 15 processes with five distinct robot system messages and one person, so most of that work was done
before. :class:`PrefixStateCache` saves the KV state of a system message the first time it is evaluated, and a later
process that meets the same tokens loads it instead of evaluating them. The files are llama.cpp's own sequence-state
files (``llama_state_seq_save_file`` / ``llama_state_seq_load_file``, sequence 0), which store the tokens with the
state.

A token's KV depends only on the tokens before it, and llama.cpp gives the same values however the prompt is split
into batches and at any thread count (``tests/test_llm_local_cache.py``, ``tests/test_llm_local_decoding.py``), so a
loaded state is the state evaluation would give: replies do not change. The file name hashes everything else that
could change those values: the model file (size, modification time, path), llama-cpp-python's version and build
(``llama_print_system_info``), the context size and flash attention. The tokens a loaded file holds are compared
with the prompt's; a file that holds others (or that llama.cpp refuses) is not used.

The system message ends at the chat template's end-of-turn token (``<|im_end|>``, the embedded model's end of
sequence). With a template that ends turns otherwise, nothing is cached.
"""

from __future__ import annotations

import hashlib
import logging
import os
from pathlib import Path
from typing import Any

import numpy as np

from robochar.llm.local_pool import hold_exactly

__all__ = ["ENV_PREFIX_CACHE", "PrefixStateCache", "default_folder", "restore_stable_prefix", "stable_prefix_len"]

logger = logging.getLogger(__name__)

#: Environment variable: the folder of saved states, or ``off`` to keep none.
ENV_PREFIX_CACHE = "ROBOCHAR_LLM_PREFIX_CACHE"
#: Names the file format in :attr:`PrefixStateCache.identity` (files of another format get other names).
_FORMAT = "llama_state_seq_file"
#: A shorter system message is not worth a file (evaluating it costs less than reading one).
MIN_TOKENS = 64
#: State files kept per folder, the most recently used (each ~20 KB per token of system message: ~10 MB for 450).
MAX_FILES = 32


def default_folder() -> Path | None:
    """``$ROBOCHAR_LLM_PREFIX_CACHE`` (``off``: ``None``), else ``$XDG_CACHE_HOME/robochar/kv-prefix``
    (default ``~/.cache/robochar/kv-prefix``)."""
    value = os.environ.get(ENV_PREFIX_CACHE, "").strip()
    if value.lower() == "off":
        return None
    if value:
        return Path(value).expanduser()
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "robochar" / "kv-prefix"


def stable_prefix_len(llama: Any, tokens: list[int]) -> int:
    """Tokens of the prompt's system message: up to and including the first end-of-turn token (0: none found)."""
    eot = llama.token_eos()
    try:
        return tokens.index(eot) + 1
    except ValueError:
        return 0


class PrefixStateCache:
    """Saved KV states of system messages for one model and context configuration.

    Args:
        folder: Where the state files are kept (created when the first one is written).
        llama: A context of the model (its file, build and configuration name the files).
    """

    def __init__(self, folder: str | Path, llama: Any) -> None:
        import llama_cpp

        model = Path(llama.model_path)
        stat = model.stat()
        build = llama_cpp.llama_print_system_info()
        identity = [str(model.resolve()), stat.st_size, stat.st_mtime_ns, llama_cpp.__version__,
                    build.decode() if isinstance(build, bytes) else str(build), llama.n_ctx(),
                    bool(getattr(llama.context_params, "flash_attn", False)), _FORMAT]
        self.folder = Path(folder)
        self.identity = hashlib.sha256(repr(identity).encode()).hexdigest()[:16]

    def path(self, tokens: list[int]) -> Path:
        """The file of the state holding exactly ``tokens``."""
        digest = hashlib.sha256(self.identity.encode() + np.asarray(tokens, dtype=np.int32).tobytes())
        return self.folder / f"{digest.hexdigest()[:32]}.kv"

    def load(self, llama: Any, tokens: list[int]) -> bool:
        """Put the saved state of ``tokens`` into ``llama``'s KV cache (replacing what it held).

        Args:
            llama: The context to load into.
            tokens: The tokens the state must hold, exactly.

        Returns:
            True if loaded. False if there is no file (the context is then as it was), or if llama.cpp refuses the
            file or it holds other tokens (the context is then empty).
        """
        import ctypes

        import llama_cpp

        path = self.path(tokens)
        if not path.is_file():
            return False
        n = len(tokens)
        if not llama._ctx.kv_cache_seq_rm(-1, 0, -1):
            llama.reset()
        llama.n_tokens = 0
        stored = (llama_cpp.llama_token * n)()
        count = ctypes.c_size_t(0)
        read = llama_cpp.llama_state_seq_load_file(llama.ctx, os.fsencode(path), 0, stored, n, ctypes.byref(count))
        if read == 0 or count.value != n or list(stored) != [int(t) for t in tokens]:
            llama._ctx.kv_cache_seq_rm(-1, 0, -1)
            if read == 0:
                logger.warning("prefix cache: %s could not be loaded; evaluating the prompt instead", path.name)
            return False
        llama.input_ids[:n] = np.asarray(tokens, dtype=np.int32)
        llama.n_tokens = n
        try:
            os.utime(path)  # recently used: kept when the folder is pruned
        except OSError:
            pass
        return True

    def save(self, llama: Any, tokens: list[int]) -> Path | None:
        """Save ``llama``'s KV state, which must hold exactly ``tokens``.

        The file is written under a temporary name, then renamed, so another process never reads half a file.

        Args:
            llama: The context to save.
            tokens: The tokens it holds.

        Returns:
            The file, or None if llama.cpp could not write the state.

        Raises:
            ValueError: The context does not hold exactly ``tokens``.
            OSError: The folder or the file cannot be created.
        """
        import llama_cpp

        if llama.n_tokens != len(tokens) or [int(t) for t in llama.input_ids[:llama.n_tokens]] != list(tokens):
            raise ValueError("prefix cache: the context does not hold exactly the tokens to save")
        path = self.path(tokens)
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
        tmp.open("wb").close()  # an unwritable folder raises here (llama.cpp would only return 0)
        held = (llama_cpp.llama_token * len(tokens))(*tokens)
        if llama_cpp.llama_state_seq_save_file(llama.ctx, os.fsencode(tmp), 0, held, len(tokens)) == 0:
            tmp.unlink(missing_ok=True)
            return None
        tmp.replace(path)
        self.prune()
        return path

    def prune(self, keep: int | None = None) -> None:
        """Delete all but the ``keep`` (default :data:`MAX_FILES`) most recently used state files of the folder."""
        keep = MAX_FILES if keep is None else keep
        files = []
        for f in self.folder.glob("*.kv"):
            try:
                files.append((f.stat().st_mtime_ns, f))
            except OSError:
                continue
        for _, f in sorted(files, reverse=True)[keep:]:
            f.unlink(missing_ok=True)


def restore_stable_prefix(llama: Any, tokens: list[int], cache: PrefixStateCache | None) -> str:
    """Make ``llama``'s KV cache hold at least the system message of the prompt ``tokens``.

    Returns what happened: ``"cached"`` (the context already held it), ``"loaded"`` (from the cache), ``"saved"``
    (evaluated now and saved), or ``"none"`` (no cache, no system message of at least :data:`MIN_TOKENS`, or the
    prompt is no longer than it).
    """
    stable = stable_prefix_len(llama, tokens)
    if cache is None or stable < MIN_TOKENS or stable >= len(tokens) - 1:
        return "none"
    prefix = list(tokens[:stable])
    held = [int(t) for t in llama.input_ids[:llama.n_tokens]]
    if len(held) >= stable and held[:stable] == prefix:
        return "cached"
    if cache.load(llama, prefix):
        return "loaded"
    hold_exactly(llama, prefix)
    try:
        cache.save(llama, prefix)
    except OSError as err:  # a read-only or full disk: the call goes on without a saved state
        logger.warning("prefix cache: could not save a state in %s: %s", cache.folder, err)
        return "none"
    return "saved"
