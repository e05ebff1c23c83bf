"""Typed errors of the LLM layer. Raised, never returned as strings."""

from __future__ import annotations


class LLMOutputError(RuntimeError):
    """A reply still failed validation after the bounded repair attempts.

    Attributes:
        stage: The pipeline stage that asked (e.g. ``"appraisal"``).
        raw_text: The last raw reply of the model (also in the call log, with every earlier attempt).
        errors: Validation errors of the last attempt, one readable string per error.
        attempts: How many requests were made (1 + repairs).
    """

    def __init__(self, stage: str, raw_text: str, errors: list[str], attempts: int = 1) -> None:
        self.stage = stage
        self.raw_text = raw_text
        self.errors = list(errors)
        self.attempts = attempts
        shown = raw_text if len(raw_text) <= 300 else raw_text[:300] + "..."
        super().__init__(
            f"stage {stage!r}: reply invalid after {attempts} attempt(s): {'; '.join(self.errors)}; raw reply: {shown!r}"
        )


class ReplayMissError(LookupError):
    """The replay log holds no reply for this request (a replay never makes an answer up).

    Attributes:
        stage: Stage of the missing request.
        request_hash: Its request hash (see :func:`robochar.llm.hashing.request_hash`).
    """

    def __init__(self, stage: str, request_hash: str, log_path: str | None = None) -> None:
        self.stage = stage
        self.request_hash = request_hash
        self.log_path = log_path
        where = f" in {log_path}" if log_path else ""
        super().__init__(
            f"replay miss: no recorded reply for stage {stage!r}, request hash {request_hash}{where}; "
            "the prompt, stage or schema differs from the recorded run"
        )

    def __reduce__(self):
        # picklable with its fields, so a miss in a worker process reaches the sweep as itself
        return (type(self), (self.stage, self.request_hash, self.log_path))


class ScriptExhaustedError(RuntimeError):
    """The scripted backend was asked for more replies than it was given."""


class LLMBackendError(RuntimeError):
    """The chat model's server could not answer: unreachable, connection dropped, HTTP error, timeout.

    Raised by :class:`~robochar.llm.StructuredLLM` in place of the client library's own exception (kept as
    ``__cause__``), after the backend's transport retries. Unlike :class:`LLMOutputError` the pipeline never
    degrades around it: the run stops, its folder stays without ``DONE`` and the sweep redoes it.

    Attributes:
        stage: The stage that asked.
        backend: ``openai``, ``ollama``, ...
        base_url: The server address (``None``: the backend's default).
        reason: The underlying error, one line.
    """

    def __init__(self, stage: str, backend: str, base_url: str | None, reason: str) -> None:
        self.stage = stage
        self.backend = backend
        self.base_url = base_url
        self.reason = reason
        where = base_url or "its default address"
        super().__init__(f"stage {stage!r}: the {backend} server at {where} did not answer: {reason}")


class LLMTimeoutError(LLMBackendError):
    """A server call took longer than the configured limit (``LLMSettings.timeout_s``).

    Attributes:
        timeout_s: The limit, seconds (``None`` if unknown).
    """

    def __init__(self, stage: str, backend: str, base_url: str | None, reason: str,
                 timeout_s: float | None = None) -> None:
        self.timeout_s = timeout_s
        limit = f" (limit {timeout_s:g} s)" if timeout_s is not None else ""
        super().__init__(stage, backend, base_url, f"timed out{limit}: {reason}")
