"""The LLM layer: one factory for chat models, typed structured calls, a JSONL call log and exact replay.

Example:
    >>> from robochar.llm import make_chat_model, StructuredLLM, CallLog
    >>> llm = StructuredLLM(make_chat_model("local"), call_log=CallLog("runs/x/llm_calls.jsonl"))
    >>> obj = llm.call(stage="appraisal", schema=Appraisal, messages=[...])      # doctest: +SKIP

See docs/llm.md for backends, the call-log format, replay and the reply budget.
"""

import os

from robochar.llm.local import OMP_WAIT_POLICY

# Must be set before llama.cpp's OpenMP runtime loads (see robochar.llm.local.OMP_WAIT_POLICY); users may override.
os.environ.setdefault("OMP_WAIT_POLICY", OMP_WAIT_POLICY)

from robochar.llm.budget import BudgetConfig, UnboundedSchemaError, max_json_chars, schema_token_budget
from robochar.llm.calllog import CallLog, CallRecord, read_call_log
from robochar.llm.errors import (LLMBackendError, LLMOutputError, LLMTimeoutError, ReplayMissError,
                                 ScriptExhaustedError)
from robochar.llm.factory import BACKENDS, LLMSettings, make_chat_model
from robochar.llm.hashing import request_hash
from robochar.llm.local import ChatLlamaCppLocal, embedded_model_path, loaded_models
from robochar.llm.structured import StructuredLLM, backend_and_model, parse_reply

__all__ = [
    "BACKENDS",
    "BudgetConfig",
    "CallLog",
    "CallRecord",
    "ChatLlamaCppLocal",
    "LLMBackendError",
    "LLMOutputError",
    "LLMSettings",
    "LLMTimeoutError",
    "ReplayMissError",
    "ScriptExhaustedError",
    "StructuredLLM",
    "UnboundedSchemaError",
    "backend_and_model",
    "embedded_model_path",
    "loaded_models",
    "make_chat_model",
    "max_json_chars",
    "parse_reply",
    "read_call_log",
    "request_hash",
    "schema_token_budget",
]
