"""The LLM call log: one JSON line per request (repairs included), and the per-call stats records."""

from __future__ import annotations

import json
import threading
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

__all__ = ["CallLog", "CallRecord", "read_call_log"]


@dataclass
class CallRecord:
    """One request to a chat model, as logged.

    Attributes:
        stage: Pipeline stage that asked (e.g. ``"appraisal"``).
        backend: ``local``, ``openai``, ``ollama``, ``scripted``, ``replay`` or the chat model's type.
        model: Model name or file.
        request_hash: Hash of (stage, messages, schema); the replay key.
        attempt: 0 for the first request, 1.. for repairs.
        schema_name: Title of the JSON schema of the expected reply.
        messages: The prompt as ``[role, content]`` pairs.
        raw: The raw reply text (``None`` if the backend raised).
        parsed: The validated object as JSON data, or ``None``.
        error: Why the reply was rejected (or the backend's exception), else ``None``.
        prompt_tokens: Prompt tokens reported by the backend (0 if unknown).
        completion_tokens: Completion tokens reported by the backend (0 if unknown).
        latency_s: Wall-clock seconds of the request.
        finish_reason: The backend's finish reason (``"stop"``, ``"length"``, ...), if reported.
        structured_output: How a server backend carried the schema (``json_schema``, ``json_mode``,
            ``function_calling``); ``None`` for in-process backends.
        n_threads: CPU threads the local model ran the request with (``None``: not a local call, or not known).
    """

    stage: str
    backend: str
    model: str
    request_hash: str
    attempt: int = 0
    schema_name: str | None = None
    messages: list[list[Any]] = field(default_factory=list)
    raw: str | None = None
    parsed: Any = None
    error: str | None = None
    prompt_tokens: int = 0
    completion_tokens: int = 0
    latency_s: float = 0.0
    finish_reason: str | None = None
    structured_output: str | None = None
    n_threads: int | None = None

    @property
    def ok(self) -> bool:
        """True when the reply validated."""
        return self.error is None and self.raw is not None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict (the call-log line), with ``ok`` included."""
        data = asdict(self)
        data["ok"] = self.ok
        return data

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> CallRecord:
        """Inverse of :meth:`to_dict` (unknown keys ignored)."""
        names = set(cls.__dataclass_fields__)
        return cls(**{key: value for key, value in data.items() if key in names})


class CallLog:
    """Append-only JSONL call log; a run folder holds one as ``llm_calls.jsonl``.

    Args:
        path: File to append to; parent folders are created. An existing log is appended to, never truncated.
    """

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._lock = threading.Lock()

    def append(self, record: CallRecord) -> None:
        """Write one record as a line (flushed immediately, so a crash loses nothing already asked)."""
        line = json.dumps(record.to_dict(), ensure_ascii=False, default=str)
        with self._lock, self.path.open("a", encoding="utf-8") as handle:
            handle.write(line + "\n")

    def records(self) -> list[CallRecord]:
        """All records in the log, in order."""
        return [CallRecord.from_dict(data) for data in read_call_log(self.path)]

    def __repr__(self) -> str:
        return f"CallLog({str(self.path)!r})"


def read_call_log(path: str | Path) -> list[dict[str, Any]]:
    """Read a JSONL call log into dicts.

    Args:
        path: The log file.

    Returns:
        One dict per line, in order.

    Raises:
        FileNotFoundError: No such file.
        ValueError: A line is not JSON (the message names the line number).
    """
    path = Path(path)
    rows = []
    with path.open(encoding="utf-8") as handle:
        for number, line in enumerate(handle, start=1):
            if not line.strip():
                continue
            try:
                rows.append(json.loads(line))
            except json.JSONDecodeError as err:
                raise ValueError(f"{path}:{number}: not a JSON line: {err}") from None
    return rows
